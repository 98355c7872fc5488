# The models of the intruder under gravity (brazilnut.intruder: paper, weight, archimedes,
# nonequipartition, and this project's enskog) at every committed point of the bed under gravity,
# the figure dem_gravity and its points table (docs/dem-gravity.md, "What the run shows").
# Committed data only (data/dem/gravity/, the measured points figures/dem_gravity_measured*.csv),
# so `all` never runs the engine. Included by the Snakefile with the block `dem_gravity:`.

# The models at one run's measured scene, and the points, the groups and the figure's tables built on them.
GRAVITY_MODELS_MODULE = ["workflow/scripts/common/confront/gravity_scene.py",
                         "workflow/scripts/common/confront/gravity.py"]


rule evaluate_dem_gravity:
    """Each model at each run's measured scene: signs, z_rel, F_c/(m_I g), T_I/T, u_s at the
    release points; s* per (D, drive, phi, e) and the least model; the models' F_c(z), P(z) and
    z(t) for the figure."""
    input:
        LIBRARY,
        runs=f"{GRAVITY_DATA}/runs.csv",
        profiles=f"{GRAVITY_DATA}/profiles.csv",
        releases=f"{GRAVITY_DATA}/releases.csv",
        friction=f"{GRAVITY_DATA}/friction.csv",
        points="figures/dem_gravity_measured.csv",
        sstar="figures/dem_gravity_measured_sstar.csv",
        trajectories=_gravity_steady_trajectories(),
        module=GRAVITY_MODELS_MODULE,
        data=GRAVITY_ANALYSIS,  # the bed's measurement modules it reads constants and the estimator from
        points_module="workflow/scripts/common/dem/gravity_points.py",
        tables=TABLES,
    output:
        table=report("figures/dem_gravity.csv", caption="../report/dem_gravity_data.rst", category="Plotted data"),
        sstar="figures/dem_gravity_sstar.csv",
        forces="results/dem_gravity_forces.csv",
        releases="results/dem_gravity_release_models.csv",
    params:
        analysis=GRAVITY["analysis"],
    log:
        "logs/evaluate/dem_gravity.log",
    conda:
        ENV
    script:
        "../scripts/evaluate_dem_gravity.py"


rule tabulate_dem_gravity_points:
    """figures/dem_gravity_points.md: every point's DEM numbers beside each model's, and s* with
    the least model per (D, drive, phi, e)."""
    input:
        table="figures/dem_gravity.csv",
        sstar="figures/dem_gravity_sstar.csv",
        module=GRAVITY_MODELS_MODULE,
        tables=TABLES,
        markdown=MARKDOWN,
    output:
        "figures/dem_gravity_points.md",
    log:
        "logs/tabulate/dem_gravity_points.log",
    conda:
        ENV
    script:
        "../scripts/tabulate_dem_gravity_points.py"


rule plot_dem_gravity:
    input:
        table="figures/dem_gravity.csv",
        sstar="figures/dem_gravity_sstar.csv",
        forces="results/dem_gravity_forces.csv",
        releases="results/dem_gravity_release_models.csv",
        profiles=f"{GRAVITY_DATA}/profiles.csv",
        module=GRAVITY_MODELS_MODULE,
        style=STYLE,
        tables=TABLES,
        plotting=PLOTTING,
    output:
        png=report("figures/dem_gravity.png", caption="../report/dem_gravity.rst", category="DEM"),
        pdf="figures/dem_gravity.pdf",
    log:
        "logs/plot/dem_gravity.log",
    conda:
        ENV
    script:
        "../scripts/plot_dem_gravity.py"


rule tabulate_dem_gravity_sstar:
    """figures/dem_gravity_sstar.md: s*, the DEM's and each model's, and the least model, per
    (D, drive, phi, e)."""
    input:
        sstar="figures/dem_gravity_sstar.csv",
        module=GRAVITY_MODELS_MODULE,
        tables=TABLES,
        markdown=MARKDOWN,
    output:
        "figures/dem_gravity_sstar.md",
    params:
        k=GRAVITY["analysis"]["se_criterion"],
    log:
        "logs/tabulate/dem_gravity_sstar.log",
    conda:
        ENV
    script:
        "../scripts/tabulate_dem_gravity_sstar.py"


rule tabulate_dem_gravity_friction:
    """figures/dem_gravity_friction.csv and .md: the intruder's friction measured in the bed, in 3D
    beside the paper's Stokes friction 6 pi mu r_I at the same height (its drag, Eq. (drag))."""
    input:
        LIBRARY,
        GRAVITY_MODELS_MODULE,
        friction=f"{GRAVITY_DATA}/friction.csv",
        runs=f"{GRAVITY_DATA}/runs.csv",
        profiles=f"{GRAVITY_DATA}/profiles.csv",
        tables=TABLES,
        markdown=MARKDOWN,
    output:
        csv="figures/dem_gravity_friction.csv",
        md="figures/dem_gravity_friction.md",
    log:
        "logs/tabulate/dem_gravity_friction.log",
    conda:
        ENV
    script:
        "../scripts/tabulate_dem_gravity_friction.py"
