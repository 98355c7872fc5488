"""The figure check's tolerances (config/figure_check.yaml, docs/figure-checks.md) on the real
figures: the noise another CPU makes passes, a real change fails.

(a) The committed figures as another machine would build them: every closed-form float moved
    by up to 64 ulps, every solver's error by up to its method's measured spread between CPUs
    (at least a factor 4) and its value by up to that error, the statuses those errors carry across the stability map's threshold flipped,
    rounding-dependent text changed, the pixels of a contour moved and every PDF's bytes
    changed. Every figure passes, and the report shows each difference with its size.
(b) fig5_settling at e = 0.8 instead of 0.85: fig5_settling and claims (which quotes it, in its
    table and in the glance table of figures/claims/glance.rst) fail;
    fig2_tau, rebuilt beside them at its own scene, passes, and so does every other figure.
(c) fig3_velocity at g one part in a million higher: fig3_velocity fails, on its velocities.
(b) and (c) are built twice: as this machine is, and as a CPU with numpy's baseline instruction
set only would build them (common/figure_check/cpu.py), so that the emulated build of CI's figure
check keeps the power to see a change.

(b) and (c) build only the figures concerned, in a copy of the workflow whose figures/ holds
the committed ones (Snakemake may run only the rules of the figures rebuilt): seconds, where
building every figure takes a minute.
"""

import shutil

import numpy as np
import pandas as pd
import pytest
from PIL import Image

from common import figure_check as fd
from common.figure_check import cpu as cpu_emulation
from common.tables import write_csv
from workflow_helpers import ROOT, copy_workflow, snakemake

FIGURES = ROOT / "figures"
TOLERANCES = fd.load(ROOT / "config" / "figure_check.yaml")

# Rounding between two CPUs as seen (docs/figure-checks.md): closed-form values by 2e-16 to
# 2e-15 relative (1 to about 20 ulps), solver errors by up to each method's measured spread (half
# its factor in config/figure_check.yaml: up to 71 times for shooting), 25 to 59 pixels of
# model_error's contours. The synthetic machine below goes as far or further.
ULPS = 64
ERROR_FACTOR = 4.0  # the least an error moves by here, where its method's spread is smaller
OK_RTOL = 1e-8  # the stability map's `ok` threshold (workflow/rules/methods.smk, STABILITY ok_rtol)
CONTOUR_PIXELS, CONTOUR_SHIFT = 60, 60  # pixels moved, by up to this much per channel (0-255)


def closed_form_noise(values, scale, rng):
    """Each nonzero float moved by up to ULPS ulps of |value| + scale (the scale of the numbers
    a difference was taken of); an exact 0 (u and z at t = 0) stays exact on every machine."""
    steps = rng.integers(-ULPS, ULPS + 1, len(values))
    moved = values + steps * np.spacing(np.abs(values) + scale)
    return np.where((values == 0) | ~np.isfinite(values), values, moved)


def another_machine(table, tolerance, rng):
    """The table as another CPU would write it, each column moved as rounding moves its kind."""
    out = table.copy()
    factors = {}
    for name in table.columns:
        rule, column = tolerance.rule(name), table[name]
        if rule.kind == "error":
            spread = np.maximum(ERROR_FACTOR, rule.factors(table) / 2.0)  # the measured spread
            factors[name] = np.exp(rng.uniform(-1, 1, len(table)) * np.log(spread))
            out[name] = column * factors[name]
        elif rule.kind == "shown":
            out[name] = (column.to_numpy()[np.roll(np.arange(len(column)), 1)] if not pd.api.types.is_float_dtype(column)
                         else column * rng.uniform(0.5, 2.0, len(column)))  # another scene, another timing
        elif pd.api.types.is_float_dtype(column) and rule.kind == "number":
            out[name] = closed_form_noise(column.to_numpy(float), rule.atol / rule.rtol if rule.rtol else 0.0, rng)
    for name in table.columns:
        rule = tolerance.rule(name)
        if rule.kind == "approximate":  # a value moves by up to its (new or old) error
            error = np.fmax(table[rule.error], out[rule.error]).fillna(0).clip(upper=0.5).to_numpy()
            out[name] = table[name] * (1 + rng.uniform(-1, 1, len(table)) * error)
        elif rule.kind == "status":  # the errors carried across the map's threshold
            error = out[rule.error]
            graded = table[name].isin(["ok", "inaccurate"]) & error.notna()
            out.loc[graded, name] = np.where(error[graded] <= OK_RTOL, "ok", "inaccurate")
    return out


def moved_pixels(path, rng):
    """A PNG whose contour pixels moved, as model_error's did between two CPUs."""
    image = np.asarray(Image.open(path).convert("RGBA")).copy()
    rows, cols = rng.integers(0, image.shape[0], CONTOUR_PIXELS), rng.integers(0, image.shape[1], CONTOUR_PIXELS)
    shift = rng.integers(-CONTOUR_SHIFT, CONTOUR_SHIFT + 1, (CONTOUR_PIXELS, 3))
    image[rows, cols, :3] = np.clip(image[rows, cols, :3].astype(int) + shift, 0, 255)
    Image.fromarray(image, "RGBA").save(path)


def test_the_committed_stability_map_splits_ok_from_inaccurate_at_the_threshold_used_here():
    table = pd.read_csv(FIGURES / "stability_map.csv")
    graded = table[table["rel_error"].notna()]
    assert (graded.loc[graded["status"] == "ok", "rel_error"] <= OK_RTOL).all()
    assert (graded.loc[graded["status"] == "inaccurate", "rel_error"] > OK_RTOL).all()


def test_rounding_noise_of_another_cpu_on_every_figure_is_within_tolerance(tmp_path):
    rng = np.random.default_rng(20031)
    new = tmp_path / "figures"
    shutil.copytree(FIGURES, new)
    for csv in sorted(new.glob("*.csv")):
        write_csv(another_machine(pd.read_csv(csv), TOLERANCES.of(csv.stem), rng), csv)
    for png in sorted(new.glob("*.png")):
        moved_pixels(png, rng)
    for pdf in sorted(new.glob("*.pdf")):
        pdf.write_bytes(pdf.read_bytes().replace(b"%%EOF", b"% another machine\n%%EOF"))
    # the map's recoloured cells and the chart's moved timings: far beyond the RMS tolerance
    for name in ("stability_map", "speed_accuracy"):
        image = np.asarray(Image.open(new / f"{name}.png").convert("RGBA")).copy()
        image[100:160, 100:180, :3] = (255, 176, 0)
        Image.fromarray(image, "RGBA").save(new / f"{name}.png")

    checks = {c.name: c for c in fd.compare_figures(FIGURES, new, TOLERANCES)}
    assert set(checks) == {p.relative_to(FIGURES).with_suffix("").as_posix() for p in FIGURES.rglob("*")
                           if p.is_file() and not any(part.startswith(".") for part in p.relative_to(FIGURES).parts)}
    failed = {name: c.summary() for name, c in checks.items() if not c.passed}
    assert not failed, failed
    # and the report still shows every difference, with its size
    for name, check in checks.items():
        # text only (claims, its tables, the docs' tables, and the glance's records, claims/glance.csv:
        # the table's words and deciding numbers as text): identical here
        if set(check.files) <= {".md", ".rst"} or name == "claims/glance":
            assert check.status == fd.IDENTICAL, name
            continue
        if set(check.files) <= {".csv", ".md"} and pd.read_csv(FIGURES / f"{name}.csv").empty:
            assert check.status == fd.IDENTICAL, name  # a table with no rows yet has no number to move
            continue
        assert check.status == fd.WITHIN_TOLERANCE, name
        if ".png" in check.files:  # a drawn figure; a table's CSV (cooling) has its .md beside it instead
            assert check.files[".png"].rms > 0 and check.files[".pdf"].status == fd.CHANGED, name
        csv = check.files[".csv"]
        if any(pd.api.types.is_float_dtype(t) for t in pd.read_csv(FIGURES / f"{name}.csv").dtypes):
            assert csv.columns and all(c.changed_rows for c in csv.columns), name
            assert check.worst().startswith(csv.worst().name), name
    status = {c.name: c for c in checks["stability_map"].files[".csv"].columns}["status"]
    assert status.changed_rows >= 4 and status.beyond_rows == 0  # flips rounding made, not counted
    assert any("shown, not compared" in n for n in checks["stability_map"].notes)


CPUS = ["native", "baseline"]


def build_with_override(tree, override, rules, figures, extra=(), cpu="native"):
    """figures (and extra targets) rebuilt with a --config override in a copy of the workflow
    whose figures/ holds the committed ones, as CPU `cpu` would build them; Snakemake may run
    only `rules`, so the figures not rebuilt stay the committed files and are read as they are."""
    copy_workflow(tree)
    shutil.copytree(FIGURES, tree / "figures")
    targets = [f"figures/{f}.{ext}" for f in figures for ext in ("csv", "png", "pdf")] + list(extra)
    for target in targets:
        (tree / target).unlink()
    env, _ = cpu_emulation.environment(cpu)
    snakemake(tree, "--cores", "2", "--config", override, "--allowed-rules", *rules, "--", *targets, env=env)
    return {c.name: c for c in fd.compare_figures(FIGURES, tree / "figures", TOLERANCES)}


@pytest.mark.parametrize("cpu", CPUS)
def test_fig5_settling_at_e_0_8_is_beyond_tolerance_with_claims_and_not_fig2_tau(tmp_path, cpu):
    checks = build_with_override(tmp_path / "tree", "fig5_settling={scene: {e: 0.8}}",
                                 ["settling", "plot_fig5_settling", "tau", "plot_fig2_tau", "tabulate_claims"],
                                 ["fig5_settling", "fig2_tau"], ["figures/claims.md"], cpu=cpu)
    # claims quotes fig5's u_s, and so does its glance table for the report (figures/claims/glance.rst)
    assert {name for name, c in checks.items() if not c.passed} == {"fig5_settling", "claims", "claims/glance"}
    fig5 = {c.name: c for c in checks["fig5_settling"].files[".csv"].columns}
    assert fig5["u_s"].beyond_rows == len(pd.read_csv(FIGURES / "fig5_settling.csv"))  # every velocity, not only e
    assert checks["fig5_settling"].files[".png"].rms > 10 * TOLERANCES.default.png_rms
    assert checks["claims"].status == fd.TEXT_CHANGED
    assert checks["fig2_tau"].passed, checks["fig2_tau"].summary()  # rebuilt beside it, at its own scene


@pytest.mark.parametrize("cpu", CPUS)
def test_fig3_velocity_with_g_one_part_in_a_million_higher_is_beyond_tolerance(tmp_path, cpu):
    checks = build_with_override(tmp_path / "tree", "fig3_velocity={scene: {g: 100.0001}}",
                                 ["velocity", "plot_fig3_velocity"], ["fig3_velocity"], cpu=cpu)
    assert {name for name, c in checks.items() if not c.passed} == {"fig3_velocity"}
    columns = {c.name: c for c in checks["fig3_velocity"].files[".csv"].columns}
    assert columns["u"].beyond_rows > 0 and columns["u"].max_rel == pytest.approx(1e-6, rel=0.01)
    assert columns["u"].of_tolerance > 1e5  # a millionth is five orders of magnitude beyond 1e-12
