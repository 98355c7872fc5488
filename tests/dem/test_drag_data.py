"""The committed drag runs (data/dem/drag/): provenance, then the nulls that must hold before the
drag they measure is believed.

Provenance: every run is one the config asks for (the sweep runs in stages and resumes across
sessions; the first stage may not be missing), each row regenerates its input script byte for
byte, and a committed input reruns its first steps onto its committed start.
Nulls, each point against z = 3 standard errors (with some twenty points, 2 SE would fail one by
chance; the z-scores' sum of squares is held to its chi-square range as well): with F = 0 the
intruder does not drift; across the force it does not drift; at e = 1 the Einstein estimate is
the drag and the intruder has the grains' temperature; the force's momentum leaves through the
bath's drag; U has settled (its two halves agree).
"""

import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml
from scipy import stats

from brazilnut.dem import gas_input

ROOT = Path(__file__).resolve().parents[2]
DATA = ROOT / "data" / "dem" / "drag"
sys.path.insert(0, str(ROOT / "workflow" / "scripts"))
from common.confront.drag import MODEL_COLUMNS, exponents, point_table, with_models  # noqa: E402
from common.dem.drag import BOX_KEYS, box_from_row, sweep  # noqa: E402
from rerun_check import rerun_first_steps  # noqa: E402

CONFIG = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
SWEEP = sweep(CONFIG["dem_drag"], CONFIG["dem_scene"]["defaults"])
Z = 3.0


@pytest.fixture(scope="module")
def runs():
    return pd.read_csv(DATA / "runs.csv")


@pytest.fixture(scope="module")
def points(runs):
    return point_table(runs)


def held_to_their_errors(z, what):
    """Each |z| <= Z, and sum z^2 within the 99.9 % range of chi-square with len(z) degrees of freedom."""
    z = np.asarray(z, float)
    assert len(z) >= 3, what
    assert np.all(np.abs(z) <= Z), (what, np.round(z, 2))
    lo, hi = stats.chi2.ppf([0.0005, 0.9995], len(z))
    assert lo <= float(np.sum(z**2)) <= hi, (what, float(np.sum(z**2)), lo, hi)


def test_every_committed_run_is_one_the_config_asks_for_and_the_first_stage_is_complete(runs):
    assert set(runs["run"]) <= set(SWEEP), sorted(set(runs["run"]) - set(SWEEP))
    first = {r for r, spec in SWEEP.items() if spec["stage"] == 1}
    assert first <= set(runs["run"]), sorted(first - set(runs["run"]))
    for _, row in runs.iterrows():
        for k, v in SWEEP[row["run"]]["box"].items():
            got = row["nu_set" if k == "nu" else k]
            assert (pd.isna(got) if v is None else got == v), (row["run"], k)


def test_every_run_row_is_its_input_script_regenerated_from_the_row(runs):
    assert set(BOX_KEYS) <= set(runs.columns)
    for _, row in runs.iterrows():
        box = box_from_row(row)
        assert gas_input.render(box, row["run"], block="dem_drag") == (ROOT / row["input"]).read_text(), row["run"]
        assert row["n_grains"] == box.n_grains


def test_every_measurement_carries_a_positive_error(runs):
    for column in ("U_err", "U_perp_err", "v_bath_err", "T_I_err", "D_I_err", "nu_near_err", "T_near_err"):
        assert (runs[column] > 0).all(), column
    pushed = runs[runs["force_dyn"] != 0]
    assert (pushed["zeta_err"] > 0).all() and (pushed["U"] > 0).all()


def test_without_a_force_the_intruder_does_not_drift(points):
    null = points[np.isfinite(points["U_null"])]
    held_to_their_errors(null["U_null"] / null["U_null_err"], "U at F = 0")


def test_across_the_force_the_intruder_does_not_drift(runs):
    held_to_their_errors(runs["U_perp"] / runs["U_perp_err"], "U across the force")


def test_at_e_one_the_einstein_estimate_is_the_drag(points):
    elastic = points[np.isclose(points["e"], 1.0) & np.isfinite(points["einstein_ratio"])]
    held_to_their_errors((elastic["einstein_ratio"] - 1) / elastic["einstein_ratio_err"], "zeta_einstein / zeta")


def test_at_e_one_the_free_intruder_has_the_grains_temperature(points):
    elastic = points[np.isclose(points["e"], 1.0) & np.isfinite(points["T_I_over_T_near"])]
    held_to_their_errors((elastic["T_I_over_T_near"] - 1) / elastic["T_I_over_T_near_err"], "T_I / T near")


def test_the_forces_momentum_leaves_through_the_baths_drag(runs):
    """<v_bath> = F damp / M_bath: the Langevin drag on the bath balances the force (the interior's
    momentum is steady); M_bath = m_F times the bath's mean count of grains. Judged on the runs whose
    bath draws its noise from another stream than seed 4 (the next test)."""
    fair = runs[runs["seed"] != BIASED_RUN_SEED]
    held_to_their_errors((fair["v_bath"] - fair["v_bath_expected"]) / fair["v_bath_err"], "the bath's drift")


#: The bath of a run of seed s draws its Langevin noise with seed s + 3 (brazilnut.dem.gas_input).
#: LAMMPS's random stream of seed 4 (the first force's run of every point) carries a net force along
#: +x: its bath drifts at +0.3 to +0.45 cm/s in 3D with no force on the intruder. Reproduced here
#: outside the sweep: the phi = 2 box of seed 1 with the bath's seed 40 does not drift, that of seed 2
#: with the bath's seed 4 does (docs/dem-drag.md). U is measured relative to the bath, which removes it.
BIASED_RUN_SEED = 1


def test_the_baths_noise_of_seed_four_pushes_it_along_x(runs):
    """The anomaly the previous test leaves out, kept visible: the 3D runs of seed 1 without a force
    drift along +x (every one above 0, their z-scores' mean beyond 3)."""
    null = runs[(runs["seed"] == BIASED_RUN_SEED) & (runs["force_dyn"] == 0) & (runs["D"] == 3)]
    z = null["v_bath"] / null["v_bath_err"]
    assert len(null) >= 4 and (null["v_bath"] > 0).all() and z.mean() > 3, z.tolist()


def test_the_drift_has_settled_when_the_measurement_starts(runs):
    """The two halves of every run's U agree within 4 combined SE (as the scene's relaxation test)."""
    assert (runs["drift_sigma"].abs() < 4).all(), runs.loc[runs["drift_sigma"].abs() >= 4, ["run", "drift_sigma"]]


def test_a_committed_input_reruns_its_first_steps(runs, tmp_path):
    """The first START_STEPS of a 3D run, rerun now, against the committed start (the melt; the
    force acts later, which the tiny sweep of test_workflow_dem_drag.py runs end to end)."""
    row = runs[runs["D"] == 3].iloc[0]
    rerun_first_steps(ROOT / row["input"], DATA / "starts" / f"{row['run']}.start.csv", row["run"], tmp_path)


def test_in_the_papers_scene_the_3d_drag_grows_faster_than_6_pi_mu_r_I(points):
    """What docs/errata.md's row on (drag) in the paper's scene states: at r0 = 2 r_I, nu = 0.25, e = 1,
    the exponent of zeta in phi exceeds 6 pi mu r_I's (fitted the same way) by more than 2 of its SE."""
    series = with_models(points[(points["D"] == 3) & np.isclose(points["nu_set"], 0.25) & np.isclose(points["e"], 1.0)
                                & np.isclose(points["r0_ratio"], 2.0)], 2.0).sort_values("phi")
    assert len(series) >= 3
    fits = exponents(series, MODEL_COLUMNS)
    beta, err = fits["zeta"]
    assert beta - fits["zeta_paper"][0] > 2 * err, (fits["zeta"], fits["zeta_paper"])
