"""The DEM stage through Snakemake: `all` never schedules the engine, a tiny bed runs end to end
through the same rules in a scratch copy (the real engine, well under a minute), and a bed
the measurement cannot use stops the workflow with one line before any job starts."""

import os
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "workflow"))
from workflow_helpers import ROOT, copy_workflow, planned_jobs, snakemake  # noqa: E402

ENGINE_RULES = {"simulate_dem", "measure_dem", "collect_dem", "dem"}

#: What data/dem/runs.csv must hold for every run (the DEM stage's contract).
RUN_COLUMNS = ["run", "geometry", "D", "phi", "seed", "e", "friction", "r_F", "rho", "f_hz", "Gamma", "n_grains",
               "sim_time_s", "dt_s", "rise_velocity_cm_s", "rise_velocity_err", "T_far_erg", "T_far_err", "nu_far",
               "nu_far_err", "T_shell_erg", "T_shell_err", "nu_shell", "nu_shell_err", "T_intruder_erg",
               "T_intruder_err", "lammps_version", "input", "wall_s"]


def set_dem(tree, change, validation=None):
    """Rewrite the dem: block of the copy's config (a --configfile would merge into it), and
    the dem_validation: block's geometries (default: those of the new dem: block)."""
    path = tree / "config" / "config.yaml"
    text = path.read_text()
    config = yaml.safe_load(text)
    change(config["dem"])
    config["dem_validation"]["geometries"] = validation or list(config["dem"]["geometries"])
    blocks = {key: config[key] for key in ("dem", "dem_validation")}
    path.write_text(text[: text.index("\ndem:")] + "\n" + yaml.safe_dump(blocks, sort_keys=False))


def tiny(dem):
    dem["defaults"].update(width=16, depth=12, sim_time_s=1.0, settle_time_s=0.1)
    dem["geometries"] = {"2d": {"phi": [2.0], "seeds": [1, 2]}}
    dem["scan"]["points"] = [[10.0, 2.5]]
    dem["scan"].update(phi=2.0, sim_time_s=0.5)


def test_all_never_schedules_an_engine_job_even_with_checkout_file_times(tmp_path):
    tree = copy_workflow(tmp_path / "wf")
    # a fresh clone's file times are checkout times, in any order: make every file "new"
    for i, path in enumerate(sorted(p for p in tree.rglob("*") if p.is_file())):
        os.utime(path, (1.9e9 + i % 7, 1.9e9 + i % 7))
    jobs = planned_jobs(snakemake(tree, "-n", "--cores", "1", "all"))
    assert jobs, "the dry run planned nothing: the check would pass vacuously"
    assert not ENGINE_RULES & set(jobs), jobs
    assert {"plot_dem_rise", "plot_dem_fields", "plot_dem_cost", "evaluate_dem_validation", "plot_dem_validation"} <= set(jobs)
    # and the engine is what `dem` would schedule
    assert {"simulate_dem", "measure_dem"} <= set(planned_jobs(snakemake(tree, "-n", "--cores", "1", "dem")))


@pytest.fixture(scope="module")
def tiny_sweep(tmp_path_factory):
    tree = copy_workflow(tmp_path_factory.mktemp("dem") / "wf")
    set_dem(tree, tiny)
    done = snakemake(tree, "--cores", "2", "dem")
    return tree, done


def test_tiny_sweep_runs_the_engine_end_to_end_and_publishes_every_column(tiny_sweep):
    tree, _ = tiny_sweep
    runs = pd.read_csv(tree / "data" / "dem" / "runs.csv")
    assert sorted(runs["run"]) == ["2d_phi2_s1", "2d_phi2_s2", "scan_f10_G2.5_phi2_s1"]
    missing = [c for c in RUN_COLUMNS if c not in runs]
    assert not missing, missing
    main = runs[runs["geometry"] == "2d"]
    for column in ("n_grains", "dt_s", "T_far_erg", "T_shell_erg", "T_intruder_erg", "nu_far", "nu_shell", "wall_s",
                   "rise_velocity_cm_s", "rise_velocity_err", "T_far_err", "nu_far_err"):
        values = main[column].to_numpy(float)
        assert np.all(np.isfinite(values)), column
        if column != "rise_velocity_cm_s":  # a velocity may be negative; sizes, times and errors not
            assert np.all(values >= 0), column
    assert (main["n_grains"] > 100).all() and (main["n_grains"] < 300).all()
    assert (0 < main["nu_far"]).all() and (main["nu_far"] < 0.91).all()  # below hexagonal packing
    assert main["lammps_version"].str.contains("2025").all()
    for run in runs["run"]:
        assert (tree / "data" / "dem" / "inputs" / f"in.{run}").exists()
        traj = pd.read_csv(tree / "data" / "dem" / "trajectories" / f"{run}.csv")
        assert {"t", "z_phase0", "z_mean", "surface", "T_far", "nu_shell"} <= set(traj)
        assert (tree / "data" / "dem" / "trajectories" / f"{run}.start.csv").exists()
    profiles = pd.read_csv(tree / "data" / "dem" / "profiles.csv")
    assert set(profiles["run"]) == set(runs["run"]) and {"h", "T", "nu"} <= set(profiles)


def test_tiny_sweep_shows_progress_in_its_log(tiny_sweep):
    tree, _ = tiny_sweep
    log = (tree / "logs" / "dem" / "simulate" / "2d_phi2_s1.log").read_text()
    assert "S/CPU" in log and "CPULeft" in log  # simulated time, steps per second, time left
    assert log.count("\n") > 20


def test_dem_figures_and_tables_draw_from_the_published_data(tiny_sweep):
    tree, _ = tiny_sweep
    targets = [f"figures/dem_{name}.{ext}" for name in ("rise", "fields", "cost") for ext in ("png", "pdf", "csv")]
    targets += [f"figures/dem_{table}.md" for table in ("summary", "convergence", "cost", "scan")]
    jobs = planned_jobs(snakemake(tree, "-n", "--cores", "1", *targets))
    assert not ENGINE_RULES & set(jobs)
    snakemake(tree, "--cores", "2", *targets)
    for target in targets:
        assert (tree / target).stat().st_size > 0
    cost = pd.read_csv(tree / "figures" / "dem_cost.csv")
    assert set(cost["n_seeds"]) == {2}


def test_the_model_against_the_dem_draws_from_the_published_data(tiny_sweep):
    """One phi only: the figure and the claims section still build (no variant has a phi sweep)."""
    tree, _ = tiny_sweep
    targets = [f"figures/dem_validation.{ext}" for ext in ("png", "pdf", "csv")] + ["figures/claims.md"]
    assert not ENGINE_RULES & set(planned_jobs(snakemake(tree, "-n", "--cores", "1", *targets)))
    snakemake(tree, "--cores", "2", *targets)
    table = pd.read_csv(tree / "figures" / "dem_validation.csv")
    assert sorted(set(table["run"])) == ["2d_phi2_s1", "2d_phi2_s2"] and len(table) == 8
    assert "## Against the DEM" in (tree / "figures" / "claims.md").read_text()


def test_a_validation_variant_the_sweep_lacks_stops_the_workflow_with_one_line(tmp_path):
    tree = copy_workflow(tmp_path / "wf")
    set_dem(tree, tiny, validation=["2d", "2d_nope"])
    done = snakemake(tree, "-n", "--cores", "1", "all", check=False)
    assert done.returncode != 0
    lines = [l for l in done.stderr.splitlines() if "Config error" in l]
    assert lines == ["Config error: dem_validation.geometries: 2d_nope not among dem.geometries (2d)."], done.stderr


def test_a_bed_too_small_for_its_phi_stops_the_workflow_with_one_line(tmp_path):
    tree = copy_workflow(tmp_path / "wf")
    set_dem(tree, lambda dem: dem["geometries"]["2d"].update(phi=[1.0, 9.0]))
    done = snakemake(tree, "-n", "--cores", "1", "dem", check=False)
    assert done.returncode != 0
    lines = [line for line in done.stderr.splitlines() if line.startswith("Config error")]
    assert len(lines) == 1, done.stderr
    assert "dem.geometries.2d" in lines[0] and "width" in lines[0] and "phi = 9" in lines[0]


def test_gamma_at_most_one_is_refused_by_the_schema_before_any_job(tmp_path):
    tree = copy_workflow(tmp_path / "wf")
    set_dem(tree, lambda dem: dem["defaults"].update(Gamma=1.0))
    done = snakemake(tree, "-n", "--cores", "1", "dem", check=False)
    assert done.returncode != 0
    assert "Config error: dem.defaults.Gamma = 1.0" in done.stderr and "Gamma > 1" in done.stderr
