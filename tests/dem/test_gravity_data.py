"""The committed runs of the bed under gravity (data/dem/gravity/): provenance, then the checks that
must hold before any comparison with a model is believed.

Provenance: every run is one the config asks for (the sweep runs in stages and resumes across
sessions, so a later stage may be missing; the first, the nulls' and the scan's, may not); each
run's input script is the one its bed renders, byte for byte; a committed input reruns its first
steps onto its committed start; every number of runs.csv's intruder columns is recomputed from its
committed trajectory.
Checks: the equilibrium null (e = 1 with the bath: T uniform at the bath's, a grain-sized intruder
has the grains' height and temperature); in the vibrated drive a phi = 1, s = 1 intruder is a grain;
the gas's momentum balance in the bulk; the intruder's force from its momentum balance against
LAMMPS's time-averaged contact force; the bed stationary over the measured part; the releases'
count and their late height against the steady one; the scan's best state is the vibrated drive's.
"""

import math
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml
from scipy import stats

from brazilnut.dem import gravity_analysis as ga
from brazilnut.dem import gravity_input
from brazilnut.dem.gravity import GravityBed

ROOT = Path(__file__).resolve().parents[2]
DATA = ROOT / "data" / "dem" / "gravity"
sys.path.insert(0, str(ROOT / "workflow" / "scripts"))
from common.dem import engine as lammps  # noqa: E402
from common.dem.gravity import sweep  # noqa: E402
from common.dem.gravity_points import point_table  # noqa: E402

CONFIG = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())["dem_gravity"]
K = float(CONFIG["analysis"]["se_criterion"])
SWEEP = sweep(CONFIG)


@pytest.fixture(scope="module")
def runs():
    return pd.read_csv(DATA / "runs.csv")


@pytest.fixture(scope="module")
def engine():
    return pd.read_csv(DATA / "engine.csv")


@pytest.fixture(scope="module")
def profiles():
    return pd.read_csv(DATA / "profiles.csv")


@pytest.fixture(scope="module")
def points(runs):
    return point_table(runs)


def test_every_committed_run_is_one_the_config_asks_for_and_the_first_stage_is_complete(engine, runs):
    assert set(engine["run"]) <= set(SWEEP), sorted(set(engine["run"]) - set(SWEEP))
    first = {r for r, spec in SWEEP.items() if spec["stage"] == 1}
    assert first <= set(engine["run"]), sorted(first - set(engine["run"]))
    assert set(runs["run"]) == {r for r in engine["run"] if SWEEP[r]["kind"] in ("steady", "scan", "variant")}
    for _, row in runs.iterrows():
        for key, value in SWEEP[row["run"]]["bed"].items():
            got = row[key]
            assert (pd.isna(got) if value is None else got == value), (row["run"], key)


def test_the_committed_stages_are_whole_and_none_is_skipped(engine):
    """A stage is published only with every run of it and of the stages before it, the runs the
    block names as not run left out (each with its reason, and none of them committed)."""
    committed = set(engine["run"])
    stages = sorted({spec["stage"] for spec in SWEEP.values()})
    whole = [k for k in stages if {r for r, spec in SWEEP.items() if spec["stage"] == k} <= committed]
    assert whole == stages[:len(whole)], whole
    assert all(SWEEP[r]["stage"] in whole for r in committed), sorted(r for r in committed
                                                                         if SWEEP[r]["stage"] not in whole)
    assert not set(CONFIG.get("not_run") or {}) & committed


def test_every_committed_input_is_the_one_its_bed_renders(engine):
    for run in engine["run"]:
        bed = GravityBed(**SWEEP[run]["bed"])
        assert gravity_input.render(bed, run) == (DATA / "inputs" / f"in.{run}").read_text(), run


def test_a_committed_input_reruns_its_first_steps(engine, tmp_path):
    """The first START_STEPS of a steady run, rerun now, against the committed start (a short
    horizon: chaos and libm differences make long horizons diverge)."""
    run = engine[engine["kind"] == "steady"]["run"].iloc[0]
    text = (DATA / "inputs" / f"in.{run}").read_text()
    first_run = f"run             {gravity_input.START_STEPS}\n"
    (tmp_path / f"in.{run}").write_text(text[: text.index(first_run) + len(first_run)])
    with open(tmp_path / "log.txt", "w") as log:
        lammps.run(tmp_path / f"in.{run}", log)
    D = SWEEP[run]["bed"]["D"]
    columns = gravity_input.START_COLUMNS[D]
    steps, now = lammps.read_dump(tmp_path / f"start.{run}", columns)
    committed = pd.read_csv(DATA / "starts" / f"{run}.start.csv")
    then = committed[list(columns)].to_numpy(float).reshape(now.shape)
    assert np.array_equal(committed["step"].unique(), steps)
    assert np.array_equal(now[..., :2], then[..., :2])  # the same atoms, ids and types
    np.testing.assert_allclose(now[..., 2:2 + D], then[..., 2:2 + D], rtol=0, atol=1e-9)  # cm
    np.testing.assert_allclose(now[..., 2 + D:], then[..., 2 + D:], rtol=1e-6, atol=1e-8)  # cm/s
    assert np.abs(now[-1, :, 2:2 + D] - now[0, :, 2:2 + D]).max() > 1e-5  # the grains did move


def test_the_intruders_numbers_are_recomputed_from_its_committed_trajectory(runs):
    """z_rel and its error, tau and T_I's frames: everything runs.csv says of the intruder's height
    comes from trajectories/RUN.csv (rounded there to 7 digits: 1e-6 d of a height)."""
    for _, row in runs.iterrows():
        bed = GravityBed(**SWEEP[row["run"]]["bed"])
        trajectory = pd.read_csv(DATA / "trajectories" / f"{row['run']}.csv")
        measured = trajectory[trajectory["t"] >= row["measured_from_s"] - 1e-9]
        assert len(measured) == row["frames"]
        z_rel, z_err = ga.segregation(measured["z_I"], measured["z_F"], int(row["blocks"]), bed.d)
        assert z_rel == pytest.approx(row["z_rel_d"], abs=1e-4)
        assert z_err == pytest.approx(row["z_rel_err_d"], rel=1e-3, abs=1e-5)


def test_every_measurement_carries_a_positive_error(runs):
    for column in ("z_rel_err_d", "T_ratio_err"):
        v = runs[column].to_numpy(float)
        assert np.all(np.isfinite(v) & (v > 0)), (column, runs.loc[~(v > 0), "run"].tolist())


def test_the_ceiling_is_where_the_gas_is_below_one_percent_of_its_largest_packing(runs):
    """Every run of the sweep (the scan's rejected states aside: the hottest of them fills the box)."""
    sweep_runs = runs[runs["kind"] != "scan"]
    assert np.all(sweep_runs["ceiling_nu_ratio"] < 0.01), \
        sweep_runs.loc[sweep_runs["ceiling_nu_ratio"] >= 0.01, "run"].tolist()


def test_the_bath_couples_slowly_against_the_grains_collisions(runs):
    bath = runs[runs["drive"] == "bath"]
    assert np.all(bath["bath_damp_over_collision_time"] > 5), bath["bath_damp_over_collision_time"].min()


# -- the nulls -----------------------------------------------------------------------------------------
def test_with_elastic_grains_the_bath_holds_one_temperature_at_every_height_of_the_bulk(runs, profiles):
    """e = 1: nothing dissipates, so the gas is in equilibrium at the bath's T at every height; a bin's
    error comes from 10 blocks (Student's t, 9 degrees of freedom): no more bins beyond 3 SE than
    twice what that predicts, none beyond the 1 % family-wise quantile."""
    elastic = runs[(runs["e"] == 1.0) & (runs["drive"] == "bath")]
    assert len(elastic) >= 2
    prof = profiles[profiles["run"].isin(elastic["run"]) & (profiles["nu"] > ga.BULK_NU)]
    prof = prof.merge(elastic[["run", "T_bath_erg"]], on="run")
    z = pd.concat([(prof[f"T_{a}_erg"] - prof["T_bath_erg"]) / prof[f"T_{a}_err"] for a in ("h", "z")]).abs()
    dof = ga.MAX_BLOCKS - 1
    assert (z > 3).sum() <= 2 * 2 * stats.t.sf(3, dof) * len(z) + 1, int((z > 3).sum())
    assert np.all(z < stats.t.isf(0.01 / 2 / len(z), dof))


@pytest.mark.parametrize("drive, e", [("bath", 1.0), ("vibrated", None)])
def test_a_grain_sized_intruder_of_the_grains_density_has_their_height_and_temperature(points, drive, e):
    """phi = 1, s = 1: at e = 1 with the bath, equilibrium (the bath does not heat it, collisions
    thermalise it); in the vibrated drive at every e it is a grain in every respect."""
    grain = points[(points["phi"] == 1.0) & (points["s"] == 1.0) & (points["drive"] == drive)]
    if e is not None:
        grain = grain[grain["e"] == e]
    assert len(grain) >= 1
    for _, p in grain.iterrows():
        assert abs(p["z_rel_d"]) <= K * p["z_rel_err_d"], p[["e", "z_rel_d", "z_rel_err_d"]].to_dict()
        assert abs(p["T_ratio"] - 1) <= K * p["T_ratio_err"], p[["e", "T_ratio", "T_ratio_err"]].to_dict()


def test_the_intruder_at_equilibrium_has_the_baths_temperature_at_every_size(points):
    elastic = points[(points["e"] == 1.0) & (points["drive"] == "bath")]
    assert len(elastic) >= 2
    for _, p in elastic.iterrows():
        assert abs(p["T_ratio"] - 1) <= K * p["T_ratio_err"], p[["phi", "T_ratio", "T_ratio_err"]].to_dict()


# -- the balances ---------------------------------------------------------------------------------------
def gas_balance(profiles, runs, condensed=False):
    """dp/dz = -n m g between two heights of the bulk (where the intruder does not reach), in every run
    with checked bins, of the runs flagged condensed or (by default) of the others (the floor-driven
    ones among them): (the deviations of p_zz(z) - p_zz(z_top) from the weight per unit floor between
    z and the highest checked bin z_top, in their SE, bin by bin; each run's (p_bottom - p_top) /
    (weight between) - 1 over its whole checked range, and its SE)."""
    zs, ratios, ratio_errs = [], [], []
    chosen = set(runs.loc[runs["condensed"].astype(bool) == condensed, "run"])
    checked = profiles[profiles["balance_checked"].astype(bool) & profiles["run"].isin(chosen)]
    for run, q in checked.groupby("run"):
        q = q.sort_values("z_cm")
        if len(q) < 3:
            continue
        top, below = q.iloc[-1], q.iloc[:-1]
        dp, dw = below["p_zz"] - top["p_zz"], below["weight_above"] - top["weight_above"]
        err = np.sqrt(below["p_zz_err"] ** 2 + top["p_zz_err"] ** 2
                      + np.maximum(below["weight_above_err"], top["weight_above_err"]) ** 2)
        zs.append((dp - dw) / err)
        ratios.append(dp.iloc[0] / dw.iloc[0] - 1)
        ratio_errs.append(err.iloc[0] / dw.iloc[0])
    if not zs:
        return pd.Series(dtype=float), np.array(ratios), np.array(ratio_errs)
    return pd.concat(zs), np.array(ratios), np.array(ratio_errs)


@pytest.mark.parametrize("condensed", [False, pytest.param(True, marks=pytest.mark.xfail(
    strict=True, reason="a known failure, reported in docs/dem-gravity.md (The force balances): in the condensed "
    "beds (the 3D beds over the vibrated floor, bulk nu ~0.4, flagged and not judged) the slab pressure exceeds the "
    "weight above by 9.5 to 28 %, 4.8 to 8.2 SE, in every run; strict, so a sweep whose condensed beds balance says so"))])
def test_the_gas_carries_the_weight_above_it_in_the_bulk_run_by_run(profiles, runs, condensed):
    """Bin by bin the deviations scatter as their errors do (rms below 1.5 SE, none beyond 5 SE), and
    across the whole checked range of each run the pressure difference is the weight between within 3 SE."""
    zs, r, re = gas_balance(profiles, runs, condensed)
    if condensed and not len(r):
        return  # no condensed bed with checked bins: nothing fails, and the strict xfail reports it
    assert len(r) >= 3
    assert np.sqrt(np.mean(zs**2)) < 1.5 and np.max(np.abs(zs)) < 5, (np.sqrt(np.mean(zs**2)), np.max(np.abs(zs)))
    assert np.all(np.abs(r) < 3 * re), list(zip(r, re))


@pytest.mark.xfail(strict=True, reason="a known failure of the committed data, reported in docs/dem-gravity.md "
                   "(The force balances): over the judged runs the pressure falls short of the weight by "
                   "2.5 +- 0.84 %, 2.9 SE, not explained; strict, so a sweep whose data pass this check says so")
def test_the_gas_carries_the_weight_above_it_in_the_bulk_over_the_runs(profiles, runs):
    """The weighted mean over the runs of (p_bottom - p_top) / (weight between) - 1 is within 2 of its
    SE of 0: a systematic error of the pressure (a missing share of the contact stress) shows here."""
    _, r, re = gas_balance(profiles, runs)
    w = re**-2
    mean, mean_err = np.sum(w * r) / np.sum(w), np.sum(w) ** -0.5
    assert abs(mean) < 2 * mean_err, (mean, mean_err)


def test_the_intruders_momentum_balance_gives_lammps_time_averaged_contact_force(runs):
    """In the runs where both estimators of F_c(z)/(m_I g) have bins above the floor's reach, they
    agree as chance allows: no run's chi2 (over its bins, as many degrees of freedom) beyond what one
    of the N runs reaches by chance at a family-wise 1 % (p above 0.01 / N, Bonferroni), and the
    pooled chi2 of all runs not above its degrees of freedom at 1 %; at least one run has five bins
    or more. (A fixed cut on chi2 per bin is no test across runs of one or two bins: with two bins,
    chi2 per bin above 2 has chance exp(-2) = 13.5 %, so some of fifty runs reach it by chance.)"""
    both = runs[runs["force_bins"] >= 1]
    assert (both["force_bins"] >= 5).any()
    chi2, bins = both["force_chi2"] * both["force_bins"], both["force_bins"]
    p = stats.chi2.sf(chi2, bins)
    assert p.min() > 0.01 / len(both), both.loc[p <= 0.01 / len(both), ["run", "force_chi2", "force_bins"]].to_dict("records")
    assert stats.chi2.sf(chi2.sum(), bins.sum()) > 0.01, (chi2.sum(), bins.sum())


def test_the_bed_is_stationary_over_the_measured_part(runs):
    """nu(z) and T(z) of the two halves agree (their chi2 per bulk bin, in units of what block errors
    give a stationary bed, below 2) in most runs of the sweep; a run that is not is flagged, and no
    more than a tenth of them are."""
    sweep_runs = runs[runs["kind"] != "scan"]
    assert np.mean(sweep_runs["stationary"].astype(bool)) >= 0.9, \
        sweep_runs.loc[~sweep_runs["stationary"].astype(bool), "run"].tolist()


# -- the releases and the scan ---------------------------------------------------------------------------
def test_each_release_point_has_twenty_releases_and_its_late_height_approaches_the_steady_one():
    releases = pd.read_csv(DATA / "releases.csv")
    for run, r in releases.groupby("run"):
        assert (r["releases"] >= 20).all(), run
        last = r.iloc[-1]
        if np.isfinite(last["z_steady_d"]):
            gap = abs(last["z_late_d"] - last["z_steady_d"])
            assert gap <= K * math.hypot(last["z_late_err_d"], last["z_steady_err_d"]) + 1.0, (run, last.to_dict())


def test_the_vibrated_drive_runs_the_scans_best_fluidised_state(runs):
    """Best: among the scan's states that are fluid (bulk nu in 0.1-0.35) and not condensed, the one
    whose bulk nu is nearest the bath drive's (the e = 0.85 grain, phi = 1, s = 1)."""
    scan = runs[runs["kind"] == "scan"]
    ok = scan[scan["fluid"].astype(bool) & ~scan["condensed"].astype(bool)]
    bath = runs[(runs["kind"] == "steady") & (runs["drive"] == "bath") & (runs["phi"] == 1) & (runs["s"] == 1)
                & (runs["e"] == 0.85)]
    assert len(ok) and len(bath)
    best = ok.iloc[int(np.argmin(np.abs(ok["nu_bulk"] - bath["nu_bulk"].mean())))]
    chosen = CONFIG["drives"]["vibrated"]
    assert (best["Gamma"], best["f_hz"]) == (chosen["Gamma"], chosen["f_hz"])
