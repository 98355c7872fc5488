"""The paper's scene through Snakemake: `all` never schedules its engine, a tiny sweep (2D,
three short runs of a few dozen grains: seconds) runs end to end through the same rules in a
scratch copy and publishes every column, and a box the engine cannot be asked for stops the
workflow with one line naming its key before any job starts."""

import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "workflow"))
from workflow_helpers import copy_workflow, planned_jobs, set_block, snakemake  # noqa: E402

ENGINE_RULES = {"simulate_dem_scene", "measure_dem_scene", "collect_dem_scene", "dem_scene", "dem_scene_stage"}
#: What data/dem/scene/runs.csv must hold for every run (the scene's contract).
RUN_COLUMNS = ["run", "D", "phi", "e", "nu_set", "nu_box", "kn", "friction", "T_set_erg", "intruder", "seed",
               "n_grains", "box_cm", "r_I_cm", "r0_cm", "dt_s", "sim_time_s", "measured_from_s", "T_r0_erg",
               "T_r0_err", "nu_r0", "nu_r0_err", "T_shell_erg", "T_shell_err", "nu_shell", "nu_shell_err",
               "T_intruder_erg", "T_intruder_err", "wall_s", "lammps_version", "input"]


def set_scene(tree, change):
    set_block(tree, "dem_scene", change)


def tiny(block):
    block["defaults"].update(sim_time_s=0.15, measured_from_s=0.07, melt_s=0.02)
    block["seeds"] = [1]
    block["points"] = {"2d": {"D": 2, "nu": 0.34, "e": 0.9, "phi": [2.0], "stage": 1}}
    block["variants_at"] = {"D": 2, "phi": 2.0, "e": 0.9, "nu": 0.34}
    block["variants"] = {"held": {"stage": 1}}


def test_all_never_schedules_the_scenes_engine(tmp_path):
    tree = copy_workflow(tmp_path / "wf")
    jobs = planned_jobs(snakemake(tree, "-n", "--cores", "1", "all"))
    assert {"evaluate_dem_scene", "plot_dem_scene"} <= set(jobs), jobs
    assert not ENGINE_RULES & set(jobs), jobs


@pytest.fixture(scope="module")
def tiny_scene(tmp_path_factory):
    tree = copy_workflow(tmp_path_factory.mktemp("scene") / "wf")
    set_scene(tree, tiny)
    snakemake(tree, "--cores", "2", "results/dem_scene/published_stage1")
    return tree


def test_a_tiny_sweep_runs_the_engine_end_to_end_and_publishes_every_column(tiny_scene):
    runs = pd.read_csv(tiny_scene / "data" / "dem" / "scene" / "runs.csv")
    assert sorted(runs["run"]) == ["2d_phi2_e0.9_nu0.34_free_s1", "2d_phi2_e0.9_nu0.34_held_s1",
                                   "2d_phi2_e0.9_nu0.34_none_s1"]
    missing = [c for c in RUN_COLUMNS if c not in runs]
    assert not missing, missing
    for column in ("T_r0_erg", "T_shell_erg", "nu_r0", "nu_shell", "wall_s", "T_r0_err", "T_shell_err"):
        values = runs[column].to_numpy(float)
        assert np.all(np.isfinite(values) & (values > 0)), column
    assert np.all(np.abs(runs["nu_box"] - 0.34) < 0.01)
    for run in runs["run"]:
        assert (tiny_scene / "data" / "dem" / "scene" / "inputs" / f"in.{run}").exists()
        assert (tiny_scene / "data" / "dem" / "scene" / "starts" / f"{run}.start.csv").exists()
    profiles = pd.read_csv(tiny_scene / "data" / "dem" / "scene" / "profiles.csv")
    assert set(profiles["run"]) == set(runs["run"])


def test_the_tiny_sweeps_figure_is_drawn_from_what_it_published(tiny_scene):
    snakemake(tiny_scene, "--cores", "1", "figures/dem_scene.png", "--allowed-rules", "evaluate_dem_scene",
              "plot_dem_scene")
    table = pd.read_csv(tiny_scene / "figures" / "dem_scene.csv")
    assert set(table["variant"]) == {"free", "held"}
    assert len(table) == 2 * 2 * 2  # (free, held) x (linearised, exact) x (printed, corrected)


@pytest.mark.parametrize("change, key", [
    (lambda b: b["defaults"].update(box_d=6.0), "box_d"),
    (lambda b: b["points"]["3d_fig5_core"].update(nu=0.6), "nu"),
    (lambda b: b["points"]["3d_fig5_core"].update(e=1.5), "e"),
    (lambda b: b["points"]["3d_fig5_core"].update(phi=[0.5]), "phi"),
    (lambda b: b["defaults"].update(thermostat_damp_s=5.0), "thermostat_damp_s"),
])
def test_a_box_the_engine_cannot_be_asked_for_stops_the_workflow_naming_its_key(tmp_path, change, key):
    tree = copy_workflow(tmp_path / "wf")
    set_scene(tree, change)
    out = snakemake(tree, "-n", "--cores", "1", "all", check=False)
    assert out.returncode != 0
    errors = [ln for ln in out.stderr.splitlines() if ln.startswith("Config error")]
    assert len(errors) == 1 and f"{key} = " in errors[0], out.stderr[-2000:]
