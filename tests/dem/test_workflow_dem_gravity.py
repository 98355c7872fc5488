"""The bed under gravity through Snakemake: `all` never schedules its engine, a tiny sweep (2D, a
few dozen grains, a steady run, a release run, a friction run and a scan state: seconds) runs
end to end through the same rules in a scratch copy and publishes every table and column the
stage promises, and a bed the engine cannot be asked for stops the workflow with one line
naming its key before any job starts."""

import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "workflow"))
from workflow_helpers import copy_workflow, planned_jobs, snakemake  # noqa: E402

ENGINE_RULES = {"simulate_dem_gravity", "measure_dem_gravity", "collect_dem_gravity", "dem_gravity",
                "dem_gravity_stage"}
#: What data/dem/gravity/runs.csv must hold for every steady run (the stage's contract).
RUN_COLUMNS = ["run", "D", "drive", "phi", "s", "e", "seed", "r_F", "measured_from_s", "z_rel_d", "z_rel_err_d",
               "T_ratio", "T_ratio_err", "nu_at_intruder", "condensed", "floor_driven", "nu_bulk", "T_bulk_erg",
               "collision_time_s", "bath_damp_s", "tau_z_s", "fluid", "stationary", "input"]
PROFILE_COLUMNS = ["run", "z_cm", "nu", "T_h_erg", "T_z_erg", "p_zz", "weight_above", "P_intruder", "vz2_intruder",
                   "F_c_balance", "F_c_balance_err", "F_c_lammps", "F_c_lammps_err"]
RELEASE_COLUMNS = ["run", "D", "drive", "phi", "s", "e", "t_s", "z_mean_d", "z_se_d", "u_mean", "u_se", "releases",
                   "u_s", "u_s_err", "z_steady_d", "z_late_d"]


def set_gravity(tree, change):
    """Rewrite the copy's dem_gravity: block (a --configfile would merge into it)."""
    path = tree / "config" / "config.yaml"
    text = path.read_text()
    config = yaml.safe_load(text)
    change(config["dem_gravity"])
    start = text.index("\ndem_gravity:")
    rest = text[start + 1:]
    after = rest.find("\n# ", 1)  # the block ends where the next commented block begins (or the file)
    tail = rest[after:] if after >= 0 else ""
    path.write_text(text[:start] + "\n" + yaml.safe_dump({"dem_gravity": config["dem_gravity"]}, sort_keys=False) + tail)


def tiny(block):
    block["defaults"].update(n_grains=40, width_d=12.0, ceiling_d=40.0, warmup_s=0.1, sim_time_s=0.3, chunk_s=0.05,
                             frame_every_s=0.005, releases=2, release_s=0.05, return_s=0.02, rest_s=0.02)
    block["seeds"] = [1]
    block["close_seeds"] = [1]
    block.pop("scan", None)
    block.pop("not_run", None)
    block["points"] = {"2d": {"D": 2, "drive": "bath", "e": 0.9, "s": {2: [0.5]}, "stage": 1}}
    block["releases"] = {"2d": {"D": 2, "drive": "bath", "e": 0.9, "at": {2: [{"s": 0.5, "hold_d": 6.0}]}, "stage": 1}}
    block["friction"] = {"2d": {"D": 2, "drive": "vibrated", "e": 0.9, "phi": 2.0, "s": 0.5, "heights_d": [8.0],
                                "stage": 1}}
    block["variants"] = {}


def test_all_never_schedules_the_gravity_engine(tmp_path):
    tree = copy_workflow(tmp_path / "wf")
    jobs = planned_jobs(snakemake(tree, "-n", "--cores", "1", "all"))
    assert not ENGINE_RULES & set(jobs), jobs


@pytest.fixture(scope="module")
def tiny_bed(tmp_path_factory):
    tree = copy_workflow(tmp_path_factory.mktemp("gravity") / "wf")
    set_gravity(tree, tiny)
    snakemake(tree, "--cores", "1", "results/dem_gravity/published_stage1")
    return tree


def test_a_tiny_sweep_runs_the_engine_end_to_end_and_publishes_every_table(tiny_bed):
    data = tiny_bed / "data" / "dem" / "gravity"
    runs = pd.read_csv(data / "runs.csv")
    assert list(runs["run"]) == ["2d_bath_phi2_s0.5_e0.9_seed1"]
    missing = [c for c in RUN_COLUMNS if c not in runs]
    assert not missing, missing
    for column in ("z_F_d", "nu_bulk", "T_bulk_erg", "z_rel_err_d", "T_ratio", "collision_time_s"):
        values = runs[column].to_numpy(float)
        assert np.all(np.isfinite(values) & (values > 0)), column
    profiles = pd.read_csv(data / "profiles.csv")
    assert set(profiles["run"]) == set(runs["run"]) and not [c for c in PROFILE_COLUMNS if c not in profiles]
    engine = pd.read_csv(data / "engine.csv")
    assert set(engine["kind"]) == {"steady", "release", "friction"}
    for run in engine["run"]:
        assert (data / "inputs" / f"in.{run}").exists() and (data / "starts" / f"{run}.start.csv").exists()
        trajectory = pd.read_csv(data / "trajectories" / f"{run}.csv")
        assert list(trajectory.columns) == ["t", "z_I", "v_z", "v_x", "z_F"]
    releases = pd.read_csv(data / "releases.csv")
    assert not [c for c in RELEASE_COLUMNS if c not in releases]
    assert (releases["releases"] == 2).all() and releases["z_mean_d"].iloc[0] == pytest.approx(6.0, abs=1e-4)
    friction = pd.read_csv(data / "friction.csv")
    assert len(friction) == 1 and np.isfinite(friction["gamma"]).all()


def test_a_tiny_sweep_resumes_and_its_tables_are_drawn_from_what_it_published(tiny_bed):
    jobs = planned_jobs(snakemake(tiny_bed, "-n", "--cores", "1", "results/dem_gravity/published_stage1",
                                  "--forcerun", "dem_gravity_stage"))
    assert not {"simulate_dem_gravity", "measure_dem_gravity"} & set(jobs), jobs
    snakemake(tiny_bed, "--cores", "1", "figures/dem_gravity_cost.md", "figures/dem_gravity_measured.md",
              "--allowed-rules", "tabulate_dem_gravity_cost", "tabulate_dem_gravity_measured")
    measured = pd.read_csv(tiny_bed / "figures" / "dem_gravity_measured.csv")
    assert len(measured) == 1 and measured["seeds"].iloc[0] == 1
    assert "2d_bath_phi2_s0.5_e0.9_release_seed1" in (tiny_bed / "figures" / "dem_gravity_cost.md").read_text()


@pytest.mark.parametrize("change, key", [
    (lambda b: b["defaults"].update(width_d=3.0), "width_d"),
    (lambda b: b["points"]["2d_grain"].update(e=1.5), "e"),
    (lambda b: b["points"]["2d_grain"].update(s={0.5: [1.0]}), "phi"),
    (lambda b: b["defaults"].update(n_grains=100000), "n_grains"),
])
def test_a_bed_the_engine_cannot_be_asked_for_stops_the_workflow_naming_its_key(tmp_path, change, key):
    tree = copy_workflow(tmp_path / "wf")
    set_gravity(tree, change)
    out = snakemake(tree, "-n", "--cores", "1", "all", check=False)
    assert out.returncode != 0
    errors = [ln for ln in out.stderr.splitlines() if ln.startswith("Config error")]
    assert len(errors) == 1 and f"{key} = " in errors[0], out.stderr[-2000:]


def test_a_tiny_3d_bed_runs_in_lammps_and_every_measurement_is_finite(tmp_path):
    """The 3D paths (the vertical axis z, two horizontal velocities, the 3D stress columns) through
    the engine and the measurement, in a few seconds: a column of 250 grains and a phi = 2 intruder."""
    sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "workflow" / "scripts"))
    from brazilnut.dem import gravity_input
    from brazilnut.dem.gravity import GravityBed
    from common.dem import engine
    from common.dem.gravity import measure_steady, read_chunk_means, read_histograms, reduce_gas, trajectory_table

    bed = GravityBed(D=3, drive="bath", phi=2.0, s=0.3, e=0.9, seed=1, n_grains=250, width_d=8.0, ceiling_d=30.0,
                     warmup_s=0.05, sim_time_s=0.15, chunk_s=0.025)
    (tmp_path / "in.t").write_text(gravity_input.render(bed, "t"))
    with open(tmp_path / "log.txt", "w") as log:
        engine.run(tmp_path / "in.t", log)
    trajectory = trajectory_table(bed, tmp_path / "traj.t")
    assert list(trajectory.columns) == ["t", "z_I", "v_z", "v_x", "v_y", "z_F"]
    sums, frames = reduce_gas(bed, tmp_path / "dump.t", engine.iter_dump)
    assert np.all(frames > 0) and sums["c"].sum() == pytest.approx(250 * frames.sum())
    summary, profile = measure_steady(bed, sums, frames, read_histograms(tmp_path / "fhist.t")[1],
                                      read_histograms(tmp_path / "zhist.t")[1], read_chunk_means(tmp_path / "floor.t"),
                                      trajectory, 1.0)
    for key in ("z_rel_d", "T_ratio", "nu_bulk", "T_bulk_erg", "T_z_bulk_erg", "collision_time_s"):
        assert np.isfinite(summary[key]), key
    assert np.isfinite(profile["nu"]).all() and (profile["nu"] >= 0).all()


@pytest.mark.parametrize("entry, says", [
    ({"2d_bath_phi9_s1_e0.85_seed1": "a reason"}, "is not a run of the sweep"),
    ({"2d_grain_phi1": "a reason"}, "is not a run of the sweep"),
])
def test_a_not_run_entry_naming_no_run_of_the_sweep_stops_the_workflow(tmp_path, entry, says):
    tree = copy_workflow(tmp_path / "wf")
    set_gravity(tree, lambda b: b.setdefault("not_run", {}).update(entry))
    out = snakemake(tree, "-n", "--cores", "1", "all", check=False)
    assert out.returncode != 0
    errors = [ln for ln in out.stderr.splitlines() if ln.startswith("Config error")]
    assert len(errors) == 1 and "not_run" in errors[0] and says in errors[0], out.stderr[-2000:]
