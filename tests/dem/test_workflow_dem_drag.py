"""The drag's runs through Snakemake: `all` never schedules their engine, a tiny sweep (2D, two
short runs of a few dozen grains: seconds) runs end to end through the same rules in a scratch
copy and publishes every column, and a box the engine cannot be asked for stops the workflow
with one line naming its key before any job starts."""

import sys
from pathlib import Path

import pandas as pd
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "workflow"))
from workflow_helpers import copy_workflow, planned_jobs, set_block, snakemake  # noqa: E402

ENGINE_RULES = {"simulate_dem_drag", "measure_dem_drag", "collect_dem_drag", "dem_drag_stage"}
#: What data/dem/drag/runs.csv must hold for every run (the drag's contract, docs/dem-drag.md).
RUN_COLUMNS = ["run", "D", "phi", "nu_set", "e", "r0_ratio", "force_dyn", "seed", "T_set_erg", "kn", "n_grains",
               "U", "U_err", "U_perp", "U_perp_err", "v_bath", "v_bath_err", "v_bath_expected", "zeta", "zeta_err",
               "T_I_erg", "T_I_err", "nu_near", "nu_near_err", "T_near_erg", "T_near_err", "D_I", "D_I_err",
               "cutoff_s", "tau_v_s", "zeta_einstein", "zeta_einstein_err", "drift_sigma", "wall_s",
               "lammps_version", "input"]


def set_drag(tree, change):
    set_block(tree, "dem_drag", change)


def tiny(block):
    block["defaults"].update(melt_s=0.02, measured_from_s=0.04, frame_every_s=0.01)
    block["points"] = {"2d": {"D": 2, "phi": 2.0, "nu": 0.34, "e": 1.0, "r0_ratio": 2.0, "forces": [0.0, 300.0],
                              "sim_time_s": 0.25, "stage": 1}}


def test_all_never_schedules_the_drags_engine(tmp_path):
    tree = copy_workflow(tmp_path / "wf")
    jobs = planned_jobs(snakemake(tree, "-n", "--cores", "1", "all"))
    assert {"evaluate_dem_drag", "plot_dem_drag", "tabulate_dem_drag_points", "tabulate_dem_drag_cost"} <= set(jobs), jobs
    assert not ENGINE_RULES & set(jobs), jobs


@pytest.fixture(scope="module")
def tiny_drag(tmp_path_factory):
    tree = copy_workflow(tmp_path_factory.mktemp("drag") / "wf")
    for path in (tree / "data" / "dem" / "drag").glob("*.csv"):  # the copy's sweep starts empty
        path.unlink()
    set_drag(tree, tiny)
    snakemake(tree, "--cores", "1", "results/dem_drag/published_stage1")
    return tree


def test_a_tiny_sweep_runs_the_engine_end_to_end_and_publishes_every_column(tiny_drag):
    data = tiny_drag / "data" / "dem" / "drag"
    runs = pd.read_csv(data / "runs.csv")
    assert list(runs["run"]) == ["2d_phi2_e1_nu0.34_r2_F0_s1", "2d_phi2_e1_nu0.34_r2_F300_s2"]
    missing = [c for c in RUN_COLUMNS if c not in runs.columns]
    assert not missing, missing
    assert runs[[c for c in RUN_COLUMNS if c not in ("zeta", "zeta_err")]].notna().all().all()
    for run in runs["run"]:
        assert (data / "inputs" / f"in.{run}").exists() and (data / "starts" / f"{run}.start.csv").exists()
    # the force pushes: U > 0 at F = 300 dyn (U ~ 0.3 v_th: several times its error in 0.2 s)
    pushed = runs.set_index("run").loc["2d_phi2_e1_nu0.34_r2_F300_s2"]
    assert pushed["U"] > 2 * pushed["U_err"], (pushed["U"], pushed["U_err"])
    assert set(pd.read_csv(data / "correlations.csv")["run"]) == {"2d_phi2_e1_nu0.34_r2_F0_s1"}
    assert set(pd.read_csv(data / "relaxation.csv")["run"]) == set(runs["run"])


def test_a_published_sweep_resumes_without_running_the_engine_again(tiny_drag):
    jobs = planned_jobs(snakemake(tiny_drag, "-n", "--cores", "1", "results/dem_drag/published_stage1",
                                  "--forcerun", "dem_drag_stage"))
    assert not {"simulate_dem_drag", "measure_dem_drag"} & set(jobs), jobs


@pytest.mark.parametrize("change, key", [
    (lambda b: b["points"]["3d_phi2"].update(forces=[0.0, 100.0], sim_time_s=[1.0]), "sim_time_s"),
    (lambda b: b["defaults"].update(series_every_s=0.1), "series_every_s"),
    (lambda b: b["points"]["3d_phi2"].update(r0_ratio=1.2), "r0_ratio"),
])
def test_a_box_the_engine_cannot_be_asked_for_stops_the_workflow_naming_its_key(tmp_path, change, key):
    tree = copy_workflow(tmp_path / "wf")
    set_drag(tree, change)
    done = snakemake(tree, "-n", "--cores", "1", "results/dem_drag/published_stage1", check=False)
    assert done.returncode != 0
    errors = [line for line in done.stderr.splitlines() if line.startswith("Config error")]
    assert len(errors) == 1 and key in errors[0], done.stderr[-2000:]
