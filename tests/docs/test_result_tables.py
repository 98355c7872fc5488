"""The result tables the docs show (every figures/*.md but the claims table) are written by a
rule from a CSV: every number in a committed table is the one its CSV gives, to the digits the
table prints, and every row of the CSV it tabulates is there once.

What each column means is stated here, in SPECS, independently of the scripts that write the
tables: a column the script fills from the wrong CSV column, a table left stale after its CSV
moved, or a row dropped, fails. Tolerance: a printed number is its value rounded to the digits
shown, so it may differ from the CSV's by half a unit in its last digit, and no more (1e-9 of
that half unit is allowed on top: the decimal bound itself is not exact in binary).
"""

import math
import re
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

ROOT = Path(__file__).resolve().parents[2]
# figures/claims.md and the README's findings (figures/findings.md, tests/docs/test_findings.py)
# are prose with tables of their own, checked apart
GENERATED = sorted(p.stem for p in (ROOT / "figures").glob("*.md") if p.name not in ("claims.md", "findings.md"))


def ratios(fields):
    return fields[fields["kind"] == "ratios"]


def convergence_beds(fields):
    """The 2D periodic beds at the 2d sweep's largest phi: the convergence study's beds."""
    means = ratios(fields)
    phi = means.loc[means["geometry"] == "2d", "phi"].max()
    return means[(means["phi"] == phi) & (means["D"] == 2) & (means["sides"] == "periodic")]


def seed_mean(column):
    """A measured cell: the seed mean and its standard error."""
    return lambda r: (r[column], r[f"{column}_sem"])


def map_counts(grid):
    """The stability map's points per method, field and D by status, and the largest relative
    error of those that have one."""
    count = lambda status: ("status", lambda s: int((s == status).sum()))
    return grid.groupby(["method", "field", "D"]).agg(
        ok=count("ok"), inaccurate=count("inaccurate"), failed=count("failed"), largest=("rel_error", "max")).reset_index()


def ladder_map_counts(grid):
    """The ladder's stability map: points per level and D by status (its own count, not the script's)."""
    count = lambda status: ("status", lambda s: int((s == status).sum()))
    return grid.groupby(["level", "D"]).agg(ok=count("ok"), inaccurate=count("inaccurate"), failed=count("failed"),
                                            refused=count("refused")).reset_index()

LADDER_LEVELS = ("paper", "exact", "density", "surface", "inelastic")  # the ladder's order, cheapest first


def ladder_points(table, k=2.0):
    """figures/model_ladder.csv as one row per point: each level's z of the shell ratio and
    chi^2/dof (ring; T2 also inner), the least level within k SE (shell ratio: |z| <= k;
    profiles: chi^2/dof of T1 and T2 below the k-SE quantile of chi^2_dof/dof; inner: T2's),
    the levels that did not run, and the core flag of figures/dem_scene.csv."""
    from scipy import stats

    key = ["D", "phi", "e", "nu_set", "variant"]
    p = stats.norm.cdf(k) - stats.norm.cdf(-k)
    passes = lambda chi2, dof: bool(np.isfinite(chi2) and dof > 0 and chi2 <= stats.chi2.ppf(p, dof) / dof)
    scene = pd.read_csv(ROOT / "figures" / "dem_scene.csv").drop_duplicates(subset=key).set_index(key)["condensed"]
    rows = []
    for point, part in table.groupby(key, sort=False):
        ring = part[part["boundary"] == "ring"].set_index("level")
        inner = part[part["boundary"] == "inner"].set_index("level")
        row = dict(zip(key, point), shell_ratio_dem=ring["shell_ratio_dem"].iloc[0],
                   shell_ratio_err=ring["shell_ratio_err"].iloc[0], core="condensed" if scene.loc[point] else "fluid")
        least = {"shell": "", "profiles": "", "inner": ""}
        ran = [lv for lv in LADDER_LEVELS if ring.loc[lv, "status"] == "ok"]
        for lv in LADDER_LEVELS:
            r, i = ring.loc[lv], inner.loc[lv]
            ok = r["status"] == "ok"
            z = (r["shell_ratio_model"] - r["shell_ratio_dem"]) / r["shell_ratio_err"] if ok else np.nan
            row.update({f"{lv} z": z, f"{lv} T1": r["chi2_T1"], f"{lv} T2": r["chi2_T2"],
                        f"{lv} inner": i["chi2_T2"] if i["status"] == "ok" else np.nan})
            if ok and not least["shell"] and abs(z) <= k:
                least["shell"] = lv
            if ok and not least["profiles"] and passes(r["chi2_T1"], r["dof_T1"]) and passes(r["chi2_T2"], r["dof_T2"]):
                least["profiles"] = lv
            if i["status"] == "ok" and not least["inner"] and passes(i["chi2_T2"], i["dof_T2"]):
                least["inner"] = lv
        none = "none of " + ", ".join(ran) if ran else "none"
        row.update({f"least {name}": lv or none for name, lv in least.items()})
        row["not run"] = ", ".join(f"{lv} ({ring.loc[lv, 'status']})" for lv in LADDER_LEVELS if lv not in ran) or "—"
        rows.append(row)
    return pd.DataFrame(rows)


def _ladder_number(column):
    return lambda r: r[column]


SUMMARY_MEASURED = {"rise velocity [cm/s]": seed_mean("rise_velocity_cm_s"), "climb [d]": seed_mean("climb_d"),
                    "T_far [erg]": seed_mean("T_far_erg"), "ν_far": seed_mean("nu_far"),
                    "T_shell/T_far": seed_mean("shell_T_ratio")}

def scene_points(table):
    """figures/dem_scene.csv's points (exact field, corrected C) with the linearised field's
    shell ratio and the printed C's alpha Delta T of the same point beside them."""
    key = ["D", "nu_set", "e", "phi", "variant"]
    pick = lambda field, form: table[(table["field"] == field) & (table["expansion"] == form)]
    lin = pick("linearised", "corrected")[key + ["shell_ratio_model"]].rename(columns={"shell_ratio_model": "lin"})
    printed = pick("exact", "printed")[key + ["alpha_dT_model"]].rename(columns={"alpha_dT_model": "printed"})
    return pick("exact", "corrected").merge(lin, on=key).merge(printed, on=key)


def gravity_flags(r):
    """A measured point's flags cell: condensed, floor_driven, then "not fluid" (bulk packing outside
    0.1-0.35), comma-separated, or "—" for none."""
    named = [k for k in ("condensed", "floor_driven") if bool(r[k])] + ([] if bool(r["fluid"]) else ["not fluid"])
    return ", ".join(named) or "—"


def pair(column, error):
    return lambda r: (r[column], r[error])


GRAVITY_POINT = {"D": "D", "drive": "drive", "e": "e", "φ": "phi", "s": "s"}
GRAVITY_MODELS = ("paper", "weight", "archimedes", "nonequipartition", "enskog")  # the least-model order


def gravity_sign(sign):
    """+ above the grains, − below, 0 neither."""
    return {1: "+", -1: "−", 0: "0"}[int(sign)]


def gravity_least(value, note):
    """A least-model cell: the model (or "none"), and the group's note in brackets."""
    text = value if isinstance(value, str) and value else "none"
    return f"{text} ({note})" if isinstance(note, str) and note else text


# table -> the CSV, its rows the table shows, the key columns that find a table row's CSV row,
# and what every other column is: text, a number, or a measurement (value, standard error).
SPECS = {
    "dem_summary": dict(
        csv="figures/dem_fields.csv", rows=ratios, key={"bed": "geometry", "φ": "phi"},
        text={"sides": lambda r: r["sides"]},
        number={"D": lambda r: r["D"], "kn [10⁶ dyn/cm]": lambda r: r["kn"] / 1e6, "dt [t_c]": lambda r: r["dt_fraction"],
                "seeds": lambda r: r["n_seeds"]},
        measured={**SUMMARY_MEASURED, "1 − ν_shell/ν_far": seed_mean("density_deficit"),
                  "T_intruder/T_far": seed_mean("intruder_T_ratio")}),
    "dem_convergence": dict(
        csv="figures/dem_fields.csv", rows=convergence_beds, key={"bed": "geometry"}, text={},
        number={"kn [10⁶ dyn/cm]": lambda r: r["kn"] / 1e6, "dt [t_c]": lambda r: r["dt_fraction"],
                "seeds": lambda r: r["n_seeds"]},
        measured=SUMMARY_MEASURED),
    "dem_cost": dict(
        csv="figures/dem_cost.csv", rows=lambda t: t,
        key={"bed": "geometry", "seeds": "n_seeds", "fraction of the run": "time_fraction"}, text={},
        number={"φ": lambda r: r["phi"], "simulated [s]": lambda r: r["sim_time_used_s"],
                "grain-steps": lambda r: r["grain_steps"], "core minutes": lambda r: r["wall_s"] / 60.0,
                "its relative SE": None},  # two columns of this name: checked in test_cost_relative_errors
        measured={"rise velocity [cm/s]": lambda r: (r["rise_velocity_cm_s"], r["rise_velocity_sem"]),
                  "T_far [erg]": lambda r: (r["T_far_erg"], r["T_far_sem"])}),
    "speed_accuracy": dict(
        csv="figures/speed_accuracy.csv", rows=lambda t: t,
        key={"quantity": "quantity", "method": "method", "setting": "setting"},
        text={"worst at": lambda r: r["worst_at"]},
        number={"worst relative error": lambda r: r["rel_error"], "failures": lambda r: r["failures"],
                "scenes": lambda r: r["n_scenes"]},
        measured={}),
    "stability_map": dict(
        csv="figures/stability_map.csv", rows=map_counts, key={"method": "method", "field": "field", "D": "D"}, text={},
        number={"ok": lambda r: r["ok"], "inaccurate": lambda r: r["inaccurate"], "failed": lambda r: r["failed"],
                "largest relative error": lambda r: r["largest"]},
        measured={}),
    "model_ladder_stability": dict(
        csv="figures/model_ladder_stability.csv", rows=ladder_map_counts, key={"level": "level", "D": "D"}, text={},
        number={s: (lambda r, s=s: r[s]) for s in ("ok", "inaccurate", "failed", "refused")},
        measured={}),
    "dem_scene_points": dict(
        csv="figures/dem_scene.csv", rows=scene_points,
        key={"D": "D", "ν asked": "nu_set", "e": "e", "φ": "phi", "variant": "variant"},
        text={"seeds": lambda r: f"{int(r['seeds_case1'])}+{int(r['seeds_case2'])}"},
        number={"ν(r0)": lambda r: r["nu"], "model": lambda r: r["shell_ratio_model"],
                "model, linearised": lambda r: r["lin"], "model, N = n V(r0)": lambda r: r["shell_ratio_model_N_region"],
                "model, N = 5000": lambda r: r["shell_ratio_model_N5000"], "αΔT": lambda r: r["alpha_dT_model"],
                "αΔT, printed C": lambda r: r["printed"], "λ_F model [1/cm]": lambda r: r["lambda_F_model"]},
        measured={"shell ratio": lambda r: (r["shell_ratio_dem"], r["shell_ratio_err"]),
                  "deficit": lambda r: (r["deficit_dem"], r["deficit_err"]),
                  "T_intruder/T(r0)": lambda r: (r["T_intruder_over_T_r0"], r["T_intruder_over_T_r0_err"]),
                  "λ_F fitted [1/cm]": lambda r: (r["lambda_F_fit"], r["lambda_F_fit_err"])}),
    "model_ladder_points": dict(
        csv="figures/model_ladder.csv", rows=ladder_points,
        key={"D": "D", "ν asked": "nu_set", "e": "e", "φ": "phi", "variant": "variant"},
        text={"core": lambda r: r["core"], "least level: shell ratio": lambda r: r["least shell"],
              "least level: profiles": lambda r: r["least profiles"],
              "least level: case 2, inner": lambda r: r["least inner"], "not run": lambda r: r["not run"]},
        number={f"{lv}: {name}": _ladder_number(f"{lv} {col}") for lv in LADDER_LEVELS
                for name, col in (("z", "z"), ("χ²/dof T1", "T1"), ("χ²/dof T2", "T2"), ("χ²/dof T2, inner", "inner"))},
        measured={"shell ratio, DEM": lambda r: (r["shell_ratio_dem"], r["shell_ratio_err"])}),
    "dem_scene_cost": dict(
        csv="data/dem/scene/runs.csv", rows=lambda t: t, key={"run": "run"}, text={},
        number={"grains": lambda r: r["n_grains"],
                "steps": lambda r: r["grain_steps"] / (r["n_grains"] + (r["intruder"] != "none")),
                "engine [s]": lambda r: r["wall_s"], "µs per grain-step": lambda r: 1e6 * r["wall_s"] / r["grain_steps"],
                "measurement / engine": lambda r: r["measure_s"] / r["wall_s"], "drift [SE]": lambda r: r["drift_sigma"]},
        measured={}),
    "cooling": dict(
        csv="figures/cooling.csv", rows=lambda t: t, key={"D": "D", "ν": "nu", "e": "e", "kn [dyn/cm]": "kn"}, text={},
        number={"N": lambda r: r["N"], "seeds": lambda r: r["seeds"], "T0 [erg]": lambda r: r["T0"],
                "ζ_enskog [1/s]": lambda r: r["zeta_enskog"], "ζ_inelastic [1/s]": lambda r: r["zeta_inelastic"]},
        measured={"ζ_dem [1/s]": lambda r: (r["zeta_dem"], r["zeta_dem_err"]),
                  "ζ_dem / ζ_enskog": lambda r: (r["zeta_dem"] / r["zeta_enskog"] if r["zeta_enskog"] > 0 else math.nan,
                                                 r["zeta_dem_err"] / r["zeta_enskog"] if r["zeta_enskog"] > 0 else math.nan),
                  "ζ(kn max) − ζ [1/s]": lambda r: (r["zeta_stiff_minus_this"], r["zeta_stiff_minus_this_err"]),
                  "(ζ(kn max) − ζ) / ζ(kn max)": lambda r: (r["share_of_stiff"], r["share_of_stiff_err"]),
                  "ζ_dem / ζ_inelastic": lambda r: (r["zeta_dem"] / r["zeta_inelastic"] if r["zeta_inelastic"] > 0 else math.nan,
                                                    r["zeta_dem_err"] / r["zeta_inelastic"] if r["zeta_inelastic"] > 0 else math.nan),
                  # the hard-grain limit of the two stiffnesses (common/dem/cooling.py with_hard_limit), on the stiffest row
                  "ζ_hard / ζ_enskog": lambda r: (r["zeta_hard"] / r["zeta_enskog"], r["zeta_hard_err"] / r["zeta_enskog"]),
                  "ζ_hard / ζ_inelastic": lambda r: (r["zeta_hard"] / r["zeta_inelastic"], r["zeta_hard_err"] / r["zeta_inelastic"])}),
    "dem_drag_points": dict(
        csv="figures/dem_drag.csv", rows=lambda t: t, key={"point": "point"},
        text={"least model": lambda r: r["least_model"]},
        number={"D": lambda r: r["D"], "ν asked": lambda r: r["nu_set"], "e": lambda r: r["e"], "φ": lambda r: r["phi"],
                "r0/r_I": lambda r: r["r0_ratio"], "forces": lambda r: r["forces"], "ν box": lambda r: r["nu_box"],
                "ν near": lambda r: r["nu_near"],
                "T near [erg]": lambda r: r["T_near_erg"], "U/v_th max": lambda r: r["U_max_over_vth"],
                "Re max": lambda r: r["Re_max"], "linearity [SE]": lambda r: r["linearity_sigma"],
                "U at F = 0 [SE]": lambda r: r["U_null"] / r["U_null_err"], "6πμr_I": lambda r: r["zeta_paper"],
                "4πμr_I": lambda r: r["zeta_slip"], "kinetic": lambda r: r["zeta_kinetic"],
                "kinetic at ν box": lambda r: r["zeta_kinetic_box"],
                "kinetic ∥ slip": lambda r: r["zeta_parallel"], "6πμr_I, inelastic μ": lambda r: r["zeta_paper_inelastic"],
                "m_I/ζ [ms]": lambda r: 1e3 * r["m_I_g"] / r["zeta"], "t0 φ^(D−1) [ms]": lambda r: 1e3 * r["tau_paper_s"]},
        measured={"ζ [g/s]": lambda r: (r["zeta"], r["zeta_err"]),
                  "ζ, smallest F": lambda r: (r["zeta_low"], r["zeta_low_err"]),
                  "ζ, largest F": lambda r: (r["zeta_high"], r["zeta_high_err"]),
                  "ζ_Einstein / ζ_lab": lambda r: (r["zeta_einstein"] / r["zeta_lab"],
                                                   r["zeta_einstein"] / r["zeta_lab"] * math.hypot(
                                                       r["zeta_einstein_err"] / r["zeta_einstein"],
                                                       r["zeta_lab_err"] / r["zeta_lab"])),
                  "ζ_lab [g/s]": lambda r: (r["zeta_lab"], r["zeta_lab_err"]),
                  "T_I / T near": lambda r: (r["T_I_over_T_near"], r["T_I_over_T_near_err"]),
                  "c (bath)": lambda r: (r["c_bath"], r["c_bath_err"])}),
    "dem_drag_cost": dict(
        csv="data/dem/drag/runs.csv", rows=lambda t: t, key={"run": "run"}, text={},
        number={"grains": lambda r: r["n_grains"], "measured [s]": lambda r: r["samples"] * r["sample_every_s"],
                "engine [s]": lambda r: r["wall_s"], "µs per grain-step": lambda r: 1e6 * r["wall_s"] / r["grain_steps"],
                "relative SE of F/U": lambda r: r["U_err"] / r["U"] if r["force_dyn"] != 0 else math.nan,
                "drift [SE]": lambda r: r["drift_sigma"]},
        measured={"U [cm/s]": lambda r: (r["U"], r["U_err"])}),
    "dem_gravity_measured": dict(
        csv="figures/dem_gravity_measured.csv", rows=lambda t: t, key=GRAVITY_POINT, text={"flags": gravity_flags},
        number={"seeds": lambda r: r["seeds"], "ν at intruder": lambda r: r["nu_at_intruder"],
                "ν bulk": lambda r: r["nu_bulk"], "T bulk [erg]": lambda r: r["T_bulk_erg"]},
        measured={"z_rel [d]": pair("z_rel_d", "z_rel_err_d"), "T_I/T_F": pair("T_ratio", "T_ratio_err")}),
    "dem_gravity_measured_sstar": dict(
        csv="figures/dem_gravity_measured_sstar.csv", rows=lambda t: t,
        key={"D": "D", "drive": "drive", "e": "e", "φ": "phi"}, text={"bracket": lambda r: r["bracket"]},
        number={"s values": lambda r: r["s_values"]}, measured={"s*": pair("s_star_dem", "s_star_dem_err")}),
    # the models against the bed under gravity (common/confront/gravity.py)
    "dem_gravity_points": dict(
        csv="figures/dem_gravity.csv", rows=lambda t: t, key=GRAVITY_POINT,
        text={"flags": lambda r: r["flags"] if isinstance(r["flags"], str) and r["flags"] else "—",
              "signs: DEM; " + ", ".join(GRAVITY_MODELS): lambda r: gravity_sign(r["sign_dem"]) + "; " + ", ".join(
                  gravity_sign(r[f"sign_{m}"]) for m in GRAVITY_MODELS)},
        number={"seeds": lambda r: r["seeds"], "T_I/T nonequipartition": lambda r: r["T_ratio_nonequipartition"],
                **{f"z_rel {m} [d]": (lambda m: lambda r: r[f"z_rel_d_{m}"])(m)
                   for m in ("archimedes", "nonequipartition", "enskog")},
                **{f"u_s {m} [cm/s]": (lambda m: lambda r: r[f"u_s_{m}"])(m) for m in GRAVITY_MODELS[1:]}},
        measured={"z_rel [d]": pair("z_rel_d", "z_rel_err_d"), "T_I/T_F": pair("T_ratio", "T_ratio_err"),
                  "u_s [cm/s]": pair("u_s", "u_s_err")}),
    "dem_gravity_sstar": dict(
        csv="figures/dem_gravity_sstar.csv", rows=lambda t: t, key={"D": "D", "drive": "drive", "e": "e", "φ": "phi"},
        text={"bracket": lambda r: r["bracket"],
              "least (the library's four)": lambda r: gravity_least(r["least_library"], r["least_note"]),
              "least (with enskog)": lambda r: gravity_least(r["least"], r["least_note"])},
        number={"s judged": lambda r: r["judged_s"],
                **{f"s* {m}": (lambda m: lambda r: r[f"s_star_{m}"])(m) for m in GRAVITY_MODELS[1:]}},
        measured={"s* DEM": pair("s_star_dem", "s_star_dem_err")}),
    "dem_gravity_releases": dict(
        csv="data/dem/gravity/releases.csv", rows=lambda t: t.drop_duplicates("run"), key={"run": "run"},
        text={"drive": lambda r: r["drive"]},
        number={"φ": lambda r: r["phi"], "s": lambda r: r["s"], "releases": lambda r: r["releases"],
                "hold [d]": lambda r: r["hold_d"], "window from [s]": lambda r: r["window_lo_s"],
                "window to [s]": lambda r: r["window_hi_s"]},
        measured={"steady ⟨z_I⟩ [d]": pair("z_steady_d", "z_steady_err_d"), "late z [d]": pair("z_late_d", "z_late_err_d"),
                  "u_s [cm/s]": pair("u_s", "u_s_err")}),
    "dem_gravity_friction": dict(
        csv="figures/dem_gravity_friction.csv", rows=lambda t: t, key={"run": "run"}, text={"drive": lambda r: r["drive"]},
        number={"D": lambda r: r["D"], "φ": lambda r: r["phi"], "s": lambda r: r["s"], "height [d]": lambda r: r["height_d"],
                "F [dyn]": lambda r: r["push_dyn"], "drift / thermal": lambda r: r["v_drift_over_thermal"],
                "6πμr_I [g/s]": lambda r: r["stokes_friction"]},
        measured={"⟨v_x⟩ [cm/s]": pair("v_drift", "v_drift_err"), "γ [g/s]": pair("gamma", "gamma_err"),
                  "γ / 6πμr_I": lambda r: (r["gamma"] / r["stokes_friction"], r["gamma_err"] / r["stokes_friction"])}),
    "dem_gravity_convergence": dict(
        csv="figures/dem_gravity_convergence.csv", rows=lambda t: t, key={"variant": "variant"},
        text={"drive": lambda r: r["drive"]},
        number={"φ": lambda r: r["phi"], "s": lambda r: r["s"], "z_F [d]": lambda r: r["z_F_d"],
                "z_F, default": lambda r: r["z_F_d_default"]},
        measured={**{head: pair(col, f"{col}_err") for head, col in (("z_rel [d]", "z_rel_d"), ("T_I/T_F", "T_ratio"),
                                                                    ("ν bulk", "nu_bulk"), ("T bulk [erg]", "T_bulk_erg"))},
                  **{f"{head}, default": pair(f"{col}_default", f"{col}_err_default")
                     for head, col in (("z_rel", "z_rel_d"), ("T_I/T_F", "T_ratio"), ("ν bulk", "nu_bulk"),
                                       ("T bulk", "T_bulk_erg"))}}),
    "dem_gravity_cost": dict(
        csv="data/dem/gravity/engine.csv", rows=lambda t: t, key={"run": "run"}, text={"kind": lambda r: r["kind"]},
        number={"grains": lambda r: r["n_grains"], "simulated [s]": lambda r: r["simulated_s"],
                "steps": lambda r: r["steps"], "engine [s]": lambda r: r["wall_s"],
                "µs per grain-step": lambda r: 1e6 * r["wall_s"] / r["grain_steps"],
                "reduction / engine": lambda r: r["measure_s"] / r["wall_s"]},
        measured={}),
    "dem_scan": dict(
        csv="data/dem/runs.csv", rows=lambda t: t[t["geometry"].str.startswith("scan_")], key={"run": "run"},
        text={},
        number={"f [Hz]": lambda r: r["f_hz"], "Γ": lambda r: r["Gamma"], "φ": lambda r: r["phi"],
                "simulated [s]": lambda r: r["sim_time_s"], "climb [d]": lambda r: r["rise_height_cm"] / (2 * r["r_F"])},
        measured={"rise velocity [cm/s]": lambda r: (r["rise_velocity_cm_s"], r["rise_velocity_err"])}),
}


# ---------------------------------------------------------------- reading a table back
NUMBER = re.compile(r"^[+-]?\d+(?:\.(\d+))?(?:e([+-]?\d+))?$")


def number(text):
    """A printed number and half a unit of its last digit: '0.245' -> (0.245, 0.0005)."""
    m = NUMBER.match(text.strip())
    assert m, f"not a number: {text!r}"
    decimals, exponent = len(m.group(1) or ""), int(m.group(2) or 0)
    return float(text), 0.5 * 10.0 ** (exponent - decimals)


def measurement(text):
    """'x ± se (+z SE)' -> ((x, half unit), (se, half unit) or None, (z, half unit) or None)."""
    m = re.match(r"^(\S+)(?: ± (\S+))?(?: \((\S+) SE\))?$", text.strip())
    assert m, f"not a measurement: {text!r}"
    return tuple(number(g) if g else None for g in m.groups())


def close(printed, value):
    x, half = printed
    return abs(x - float(value)) <= half * (1 + 1e-9)


def markdown_table(path):
    """The header and the rows (lists of cells) of the one table in a generated .md file."""
    lines = [l for l in path.read_text(encoding="utf-8").splitlines() if l.startswith("|")]
    split = lambda l: [c.strip() for c in l.strip().strip("|").split("|")]
    assert re.fullmatch(r"\|(---\|)+", lines[1]), f"{path.name}: the second table line is not the header rule"
    return split(lines[0]), [split(l) for l in lines[2:]]


def table_and_csv(name):
    spec = SPECS[name]
    header, cells = markdown_table(ROOT / "figures" / f"{name}.md")
    source = spec["rows"](pd.read_csv(ROOT / spec["csv"]))
    return spec, header, cells, source


def csv_row(spec, header, cells, source):
    """The one CSV row a table row shows, found by the table's key columns: the same text, and
    of the numbers within rounding the nearest (a key printed "1" is 1, not 0.75)."""
    pick, distance = np.ones(len(source), dtype=bool), np.zeros(len(source))
    for head, column in spec["key"].items():
        cell = cells[header.index(head)]
        if not pd.api.types.is_numeric_dtype(source[column]):
            pick &= (source[column] == cell).to_numpy()
        else:
            x, half = number(cell)
            off = np.abs(source[column].to_numpy(float) - x) / half
            pick &= off <= 1 + 1e-9
            distance += off
    nearest = pick & (distance == distance[pick].min()) if pick.any() else pick
    assert nearest.sum() == 1, f"{dict(zip(header, cells))}: {nearest.sum()} CSV rows match its key"
    return source[nearest].iloc[0]


# ---------------------------------------------------------------- the checks
def test_every_generated_table_is_checked_here_and_written_by_its_rule():
    assert GENERATED, "no generated tables in figures/"
    assert set(GENERATED) == set(SPECS), "a generated table without a check here, or a check without its table"
    rules = "\n".join(p.read_text() for p in (ROOT / "workflow" / "rules").glob("*.smk"))
    for name in GENERATED:
        rule = re.search(rf"^rule tabulate_{name}:\n(.*?)(?=^rule |\Z)", rules, re.M | re.S)
        assert rule, f"no rule tabulate_{name}"
        assert f'"figures/{name}.md"' in rule.group(1), f"rule tabulate_{name} does not name figures/{name}.md"
        assert f"../scripts/tabulate_{name}.py" in rule.group(1)


@pytest.mark.parametrize("name", sorted(SPECS))
def test_every_row_of_the_csv_is_in_the_table_once(name):
    spec, header, cells, source = table_and_csv(name)
    assert len(cells) == len(source), f"{name}: {len(cells)} table rows for {len(source)} CSV rows"
    found = [csv_row(spec, header, row, source).name for row in cells]
    assert sorted(found) == sorted(source.index)


@pytest.mark.parametrize("name", sorted(SPECS))
def test_every_number_in_the_table_is_the_one_its_csv_gives(name):
    spec, header, cells, source = table_and_csv(name)
    checked = set(spec["key"]) | set(spec["text"]) | set(spec["number"]) | set(spec["measured"]) | {"against"}
    assert set(header) <= checked, f"{name}: columns nobody checks: {set(header) - checked}"
    for row in cells:
        r = csv_row(spec, header, row, source)
        for head, value in spec["text"].items():
            assert row[header.index(head)] == value(r), (name, head)
        for head, value in spec["number"].items():
            if value is not None:
                if row[header.index(head)] == "—":  # printed for a value that does not exist
                    assert not np.isfinite(value(r)), (name, r.name, head)
                    continue
                assert close(number(row[header.index(head)]), value(r)), (name, r.get("geometry", r.name), head)
        for head, value in spec["measured"].items():
            x, se = value(r)
            if row[header.index(head)] == "—":
                assert not np.isfinite(x), (name, r.name, head)
                continue
            printed, printed_se, _ = measurement(row[header.index(head)])
            assert close(printed, x), (name, r.get("geometry", r.name), head)
            if printed_se is None:
                assert not (np.isfinite(se) and se > 0), f"{name} {head}: an error the table does not show"
            else:
                assert close(printed_se, se), (name, r.get("geometry", r.name), head, "standard error")


def test_cost_relative_errors_are_the_standard_errors_over_the_means():
    spec, header, cells, source = table_and_csv("dem_cost")
    where = [i for i, h in enumerate(header) if h == "its relative SE"]
    assert [header[i - 1] for i in where] == ["rise velocity [cm/s]", "T_far [erg]"]
    for row in cells:
        r = csv_row(spec, header, row, source)
        assert close(number(row[where[0]]), r["rise_velocity_sem"] / abs(r["rise_velocity_cm_s"]))
        assert close(number(row[where[1]]), r["T_far_sem"] / abs(r["T_far_erg"]))


def test_convergence_shifts_are_differences_from_the_coarser_bed_in_combined_standard_errors():
    """Each bed but the coarsest is compared with a bed that differs from it in kn or in the
    timestep alone and is coarser (lower kn, or a longer step); the bracket is
    (x - x_against) / sqrt(se^2 + se_against^2)."""
    spec, header, cells, source = table_and_csv("dem_convergence")
    by_bed = source.set_index("geometry")
    compared = 0
    for row in cells:
        r = csv_row(spec, header, row, source)
        against = row[header.index("against")]
        if against == "—":
            assert r["kn"] == source["kn"].min() and r["dt_fraction"] == source["dt_fraction"].max()
            continue
        ref = by_bed.loc[against]
        softer = r["dt_fraction"] == ref["dt_fraction"] and ref["kn"] < r["kn"]
        longer = r["kn"] == ref["kn"] and ref["dt_fraction"] > r["dt_fraction"]
        assert softer or longer, f"{r['geometry']} against {against}: not a coarser bed differing in one key"
        for head, value in spec["measured"].items():
            (x, se), (x0, se0) = value(r), value(ref)
            _, _, z = measurement(row[header.index(head)])
            assert z is not None and close(z, (x - x0) / math.hypot(se, se0)), (r["geometry"], head)
            compared += 1
    assert compared, "no bed compared with another"


def test_the_gravity_convergence_shifts_are_the_variants_differences_in_combined_standard_errors():
    """The bracket after each variant's value is (x - x_default) / sqrt(se^2 + se_default^2)."""
    spec, header, cells, source = table_and_csv("dem_gravity_convergence")
    for row in cells:
        r = csv_row(spec, header, row, source)
        for head, column in (("z_rel [d]", "z_rel_d"), ("T_I/T_F", "T_ratio"), ("ν bulk", "nu_bulk"),
                             ("T bulk [erg]", "T_bulk_erg")):
            if row[header.index(head)] == "—":
                continue
            _, _, z = measurement(row[header.index(head)])
            shift = (r[column] - r[f"{column}_default"]) / math.hypot(r[f"{column}_err"], r[f"{column}_err_default"])
            assert z is not None and close(z, shift), (r["variant"], head)
