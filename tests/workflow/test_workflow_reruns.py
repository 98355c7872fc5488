"""Rerun behaviour: an up-to-date tree reruns nothing, and editing one parameter reruns
exactly the jobs that use it (Snakemake's params trigger: each evaluation job's params
carry only the scene keys its quantity depends on). Also: those claims of independence
hold for the library, and the other Snakemake entry points (lint, report, slurm) work."""

import numpy as np
import pandas as pd
import pytest
from numpy.testing import assert_allclose

from brazilnut import SCENE_KEYS, Scene, temperature_profiles, temperature_ratio
from workflow_helpers import PAPER, planned_jobs, snakemake



def plan(tree, *config):
    args = ["-n", "--cores", "2", "paper"] + (["--config", *config] if config else [])
    return planned_jobs(snakemake(tree, *args))


def test_an_up_to_date_tree_reruns_nothing(built):
    done = snakemake(built, "-n", "--cores", "2", "paper")
    assert planned_jobs(done) == {}
    assert "Nothing to be done" in done.stdout + done.stderr


def test_changing_g_for_fig4_reruns_fig4_and_never_the_fig2_tau_job(built):
    assert plan(built, "fig4_height={scene: {g: 200.0}}") == {"height": 1, "plot_fig4_height": 1, "paper": 1}


def test_changing_g_T0_rho_r_F_of_the_tau_figure_redraws_it_without_rerunning_tau(built):
    jobs = plan(built, "fig2_tau={scene: {g: 981.0, T0: 1.0e+6, rho: 7.8, r_F: 0.3}}")
    assert jobs == {"plot_fig2_tau": 1, "paper": 1}


def test_changing_g_everywhere_reruns_the_dynamics_and_no_tau_or_profile_job(built):
    overrides = [f"{figure}={{scene: {{g: 981.0}}}}" for figure in PAPER]
    jobs = plan(built, *overrides)
    assert jobs == {"velocity": 1, "height": 1, "settling": 1, "paper": 1,
                    **{f"plot_{figure}": 1 for figure in PAPER}}


def test_changing_a_key_tau_depends_on_reruns_the_tau_job(built):
    assert plan(built, "fig2_tau={scene: {N: 10000.0}}") == {"tau": 1, "plot_fig2_tau": 1, "paper": 1}


def test_profiles_rerun_for_T0_but_not_for_rho(built):
    assert plan(built, "fig1_profiles={scene: {T0: 1.0e+7}}") == {"profiles": 1, "plot_fig1_profiles": 1, "paper": 1}
    assert plan(built, "fig1_profiles={scene: {rho: 7.8}}") == {"plot_fig1_profiles": 1, "paper": 1}


# The evaluation CSVs (results/) hold exactly the scene keys their job depended on; the
# keys missing from them are claims that the quantity does not depend on that key.
PERTURBED = {"r_F": 0.37, "rho": 7.8, "T0": 4.5e7, "g": 981.0, "e": 0.6, "nu": 0.2, "N": 900.0, "r0_ratio": 3.0}


@pytest.mark.parametrize("figure", ["fig1_profiles", "fig2_tau"])
def test_keys_an_evaluation_job_does_not_take_do_not_change_its_numbers(built, figure):
    results = pd.read_csv(built / "results" / f"{figure}.csv")
    omitted = [k for k in SCENE_KEYS if k not in results]
    assert omitted, f"{figure} depends on every key"
    assert {"fig2_tau": ["r_F", "rho", "T0", "g"], "fig1_profiles": ["rho", "g"]}[figure] == omitted
    for (D, field), rows in results.groupby(["D", "field"]):
        base = {k: rows[k].to_numpy(float) for k in SCENE_KEYS[1:] if k in rows}
        for key in omitted:
            scenes = [Scene(D=int(D), **base, **{k: v for k, v in extra.items() if k not in base})
                      for extra in ({}, {key: PERTURBED[key]})]
            if figure == "fig2_tau":
                values = [temperature_ratio(s, field=field) for s in scenes]
            else:
                values = [np.concatenate(temperature_profiles(s, rows["r"].to_numpy(), field=field)) for s in scenes]
            assert_allclose(values[1], values[0], rtol=1e-13, atol=0, err_msg=f"{figure}: {key}")


def test_tau_does_change_with_the_keys_it_takes():
    base = dict(D=2, e=0.83, nu=0.34, phi=4.0, N=5000.0, r0_ratio=2.0)
    tau = temperature_ratio(Scene(**base))
    for key in ["e", "nu", "phi", "N", "r0_ratio"]:
        assert temperature_ratio(Scene(**dict(base, **{key: PERTURBED.get(key, 8.0)}))) != tau, key


def test_lint_is_clean(built):
    done = snakemake(built, "--lint")
    assert "Congratulations, your workflow is in a good condition!" in done.stdout + done.stderr


def test_report_has_every_figure_with_its_caption_and_parameters(built):
    snakemake(built, "--report", "report.html", "paper")
    html = (built / "report.html").read_text(errors="replace")
    for figure in PAPER:
        assert f"{figure}.png" in html, figure
    for caption in ["Fig. 1 of the paper", "Fig. 2 of the paper", "Fig. 3 of the paper",
                    "Fig. 4 of the paper", "Fig. 5 of the paper", "phi_c = 3.3"]:
        assert caption in html, caption
    assert "r0_ratio" in html and "126000000.0" in html  # the parameters, rendered into the captions


def test_slurm_profile_dry_run_plans_every_job(built):
    local = planned_jobs(snakemake(built, "-n", "--forceall", "--cores", "2"))
    slurm = snakemake(built, "-n", "--forceall", "--profile", "profiles/slurm")
    assert planned_jobs(slurm) == local and local["tau"] == 1 and sum(local.values()) >= 11
    assert "mem_mb=4000" in slurm.stdout + slurm.stderr  # the profile's per-rule resources reach the tau job
