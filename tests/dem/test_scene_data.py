"""The committed runs of the paper's scene (data/dem/scene/): provenance, then the nulls that
must hold before any comparison with the model is believed.

Provenance: every run is one the config asks for (the sweep runs in stages and resumes
across sessions, so a later stage may be missing; the first, the nulls' and the default
point's, may not), each row regenerates its input script byte for byte, and a committed
input reruns its first steps onto its committed start.
Nulls: with e = 1 nothing dissipates, so T(r) = T(r0) everywhere, the shell ratio is 1 and a
free intruder has the grains' temperature (equipartition); a grain-sized intruder (phi = 1)
changes nothing; the bath holds T_set when nothing dissipates.
"""

import math
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml
from scipy import stats

from brazilnut.dem import gas_input
from brazilnut.dem.gas import DRAG_KEYS, GasBox

ROOT = Path(__file__).resolve().parents[2]
DATA = ROOT / "data" / "dem" / "scene"
sys.path.insert(0, str(ROOT / "workflow" / "scripts"))
from common.confront.scene import point_table  # noqa: E402
from common.dem.scene import BOX_KEYS, sweep  # noqa: E402
from rerun_check import rerun_first_steps  # noqa: E402

CONFIG = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())["dem_scene"]
K = float(CONFIG["analysis"]["se_criterion"])
SWEEP = sweep(CONFIG)


@pytest.fixture(scope="module")
def runs():
    return pd.read_csv(DATA / "runs.csv")


@pytest.fixture(scope="module")
def points(runs):
    return point_table(runs)


def box_of(row) -> GasBox:
    keys = {k: row[k] for k in (*BOX_KEYS, "phi", "e", "intruder")}
    for k in ("box_d", "r0_ratio"):
        keys[k] = None if pd.isna(keys[k]) else float(keys[k])
    return GasBox(D=int(row["D"]), nu=float(row["nu_set"]), seed=int(row["seed"]), **keys)


def test_the_run_table_names_every_key_of_a_box():
    from dataclasses import fields

    assert set(BOX_KEYS) == {f.name for f in fields(GasBox)} - {"D", "phi", "e", "nu", "intruder", "seed", *DRAG_KEYS}


def test_every_committed_run_is_one_the_config_asks_for_and_the_first_stage_is_complete(runs):
    assert set(runs["run"]) <= set(SWEEP), sorted(set(runs["run"]) - set(SWEEP))
    first = {r for r, spec in SWEEP.items() if spec["stage"] == 1}
    assert first <= set(runs["run"]), sorted(first - set(runs["run"]))
    for _, row in runs.iterrows():
        spec = SWEEP[row["run"]]
        for k, v in spec["box"].items():
            got = row["nu_set" if k == "nu" else k]
            assert (pd.isna(got) if v is None else got == v), (row["run"], k)


def test_every_run_row_is_its_input_script_regenerated_from_the_row(runs):
    for _, row in runs.iterrows():
        box = box_of(row)
        assert gas_input.render(box, row["run"]) == (ROOT / row["input"]).read_text(), row["run"]
        assert row["n_grains"] == box.n_grains and row["nu_box"] == box.nu_box


def test_every_measurement_carries_a_positive_error_and_a_profile(runs):
    for column in ("T_r0_err", "nu_r0_err", "T_shell_err", "nu_shell_err", "T_shell_over_T_r0_err"):
        v = runs[column].to_numpy(float)
        assert np.all(np.isfinite(v) & (v > 0)), (column, runs.loc[~(v > 0), "run"].tolist())
    free = runs[runs["intruder"] == "free"]
    assert np.all(free["T_intruder_err"] > 0)
    assert runs.loc[runs["intruder"] != "free", "T_intruder_erg"].isna().all()
    profiles = pd.read_csv(DATA / "profiles.csv")
    assert set(profiles["run"]) == set(runs["run"])


def test_the_shell_has_reached_its_steady_state_when_the_measurement_starts(runs):
    """The two halves of each run's measurement agree (T_shell / T_r0, in their combined errors);
    with ~150 runs a few beyond 2 SE are chance, beyond 4 SE is a drift. A core that condenses
    (a limit of the scene, flagged in the claims table) need not settle within the run: a run
    that drifts must belong to such a point."""
    table = point_table(runs, pd.read_csv(DATA / "profiles.csv"))
    condensed = table[table["condensed"]]
    in_condensed = np.zeros(len(runs), bool)
    for _, p in condensed.iterrows():
        in_condensed |= ((runs["D"] == p["D"]) & (runs["phi"] == p["phi"]) & (runs["e"] == p["e"])
                         & (runs["nu_set"] == p["nu_set"])).to_numpy()
    z = runs["drift_sigma"].to_numpy(float)
    drifting = np.abs(z) >= 4
    assert not np.any(drifting & ~in_condensed), runs.loc[drifting & ~in_condensed, "run"].tolist()
    assert np.mean(np.abs(z[~in_condensed]) > 2) < 0.15


def test_elastic_grains_give_one_temperature_everywhere(runs, points):
    """e = 1: the shell ratio is 1 within its errors at every elastic point, and every run's
    T(r) / T(r0) inside r0 is 1 bin by bin. A bin's error comes from 10 blocks, so its
    deviation in SE follows Student's t with 9 degrees of freedom, over some 600 bins: no more
    bins beyond 3 SE than twice what that predicts, and none beyond the 1 % family-wise quantile
    (a temperature that is not T0 puts most bins of a profile beyond 3 SE)."""
    elastic = points[points["e"] == 1.0]
    assert len(elastic) >= 2
    for _, p in elastic.iterrows():
        assert abs(p["shell_ratio_dem"] - 1) <= K * p["shell_ratio_err"], p.to_dict()
    profiles = pd.read_csv(DATA / "profiles.csv").merge(runs[["run", "e", "T_r0_erg", "T_r0_err", "r0_cm"]], on="run")
    inside = profiles[(profiles["e"] == 1.0) & (profiles["r_hi_cm"] <= profiles["r0_cm"] + 1e-9)]
    z = ((inside["T_erg"] - inside["T_r0_erg"]) / np.hypot(inside["T_err"], inside["T_r0_err"])).abs()
    dof = int(CONFIG["analysis"]["blocks"]) - 1
    assert (z > 3).sum() <= 2 * 2 * stats.t.sf(3, dof) * len(z), inside.loc[z > 3, ["run", "r_cm"]].to_dict("records")
    worst = stats.t.isf(0.01 / 2 / len(z), dof)
    assert np.all(z < worst), inside.loc[z >= worst, ["run", "r_cm"]].to_dict("records")


def test_a_free_intruder_among_elastic_grains_has_their_temperature(points):
    elastic = points[(points["e"] == 1.0) & (points["intruder"] == "free") & (points["variant"] == "free")]
    assert len(elastic) >= 2
    for _, p in elastic.iterrows():
        assert abs(p["T_intruder_over_T_r0"] - 1) <= K * p["T_intruder_over_T_r0_err"], p.to_dict()


def test_a_bath_whose_noise_sums_to_zero_freezes_the_centre_of_mass_and_cools_a_heavy_intruder(points):
    """LAMMPS's `zero yes` (the bath's random forces summed to zero each step) leaves the box's
    centre-of-mass motion with drag and no noise: it freezes, and an intruder carrying a large
    share of the box's mass (45 % in the 2D phi = 4 box) loses that share of its temperature.
    Why the scene's bath has `zero no`: this is the failure the default avoids."""
    frozen = points[(points["variant"] == "bath_zero_2d")]
    assert len(frozen) == 1
    p = frozen.iloc[0]
    assert 1 - p["T_intruder_over_T_r0"] > K * p["T_intruder_over_T_r0_err"], p.to_dict()
    # the grains are not affected (each carries 1/N of the mass): their shell is still at T(r0)
    assert abs(p["shell_ratio_dem"] - 1) <= K * p["shell_ratio_err"], p.to_dict()


def test_a_grain_sized_intruder_changes_nothing(points):
    """phi = 1, a tagged grain with r0 = 4 r_I: the shell ratio is 1 within its errors (the
    model's phi = 1 value differs from 1: one of its flagged defects)."""
    grain = points[points["phi"] == 1.0]
    assert len(grain) >= 1
    for _, p in grain.iterrows():
        assert abs(p["shell_ratio_dem"] - 1) <= K * p["shell_ratio_err"], p.to_dict()


def test_the_bath_holds_its_temperature_where_nothing_dissipates(runs):
    """Case 2 at e = 1: the outermost ring of the profile (the bath) is at T_set within errors."""
    profiles = pd.read_csv(DATA / "profiles.csv")
    case2 = runs[(runs["intruder"] == "none") & (runs["e"] == 1.0)]
    assert len(case2) >= 3
    for _, row in case2.iterrows():
        outer = profiles[profiles["run"] == row["run"]].iloc[-2:]
        z = (outer["T_erg"] - row["T_set_erg"]) / outer["T_err"]
        assert np.all(np.abs(z) < 4), (row["run"], outer[["r_cm", "T_erg", "T_err"]].to_dict("records"))


def test_a_committed_input_reruns_its_first_steps(runs, tmp_path):
    """The first START_STEPS of a 3D case-1 run, rerun now, against the committed start."""
    row = runs[(runs["D"] == 3) & (runs["intruder"] == "free")].iloc[0]
    rerun_first_steps(ROOT / row["input"], DATA / "starts" / f"{row['run']}.start.csv", row["run"], tmp_path)
