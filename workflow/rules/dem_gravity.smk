# The bed under gravity in the DEM (config block `dem_gravity:`): one LAMMPS job per run, a bed
# of grains over a floor (a Langevin bath on the grains, or a vibrated floor) with one intruder.
# `make dem-gravity` runs what is missing, stage by stage, and publishes into data/dem/gravity/;
# the tables below read only data/dem/gravity/, so `all` never runs the engine.
# See docs/dem-gravity.md.

wildcard_constraints:
    gravity_run="|".join(map(re.escape, GRAVITY_RUNS)) or "(?!)",


rule simulate_dem_gravity:
    """LAMMPS on one bed; the gas's dump reduced chunk by chunk to height sums, then deleted."""
    input:
        GRAVITY_ENGINE,
    output:
        reduced="results/dem_gravity/reduced/{gravity_run}.npz",
        trajectory="results/dem_gravity/trajectories/{gravity_run}.csv",
        start="results/dem_gravity/starts/{gravity_run}.start.csv",
        input="results/dem_gravity/inputs/in.{gravity_run}",
        facts="results/dem_gravity/facts/{gravity_run}.json",
    params:
        bed=lambda w: GRAVITY_RUNS[w.gravity_run]["bed"],
    threads: GRAVITY["engine"]["ranks"]
    resources:
        mem_mb=2000,
    log:
        "logs/dem_gravity/simulate/{gravity_run}.log",
    conda:
        ENV
    script:
        "../scripts/simulate_dem_gravity.py"


rule measure_dem_gravity:
    """What the run measured: its summary row (steady, scan, variant and friction runs), its
    height profiles (steady kinds), and its engine row (every kind)."""
    input:
        GRAVITY_ANALYSIS,
        reduced="results/dem_gravity/reduced/{gravity_run}.npz",
        trajectory="results/dem_gravity/trajectories/{gravity_run}.csv",
        facts="results/dem_gravity/facts/{gravity_run}.json",
    output:
        summary="results/dem_gravity/summaries/{gravity_run}.csv",
        profile="results/dem_gravity/profiles/{gravity_run}.csv",
        engine="results/dem_gravity/engine/{gravity_run}.csv",
    params:
        spec=lambda w: GRAVITY_RUNS[w.gravity_run],
        analysis=GRAVITY["analysis"],
    log:
        "logs/dem_gravity/measure/{gravity_run}.log",
    conda:
        ENV
    script:
        "../scripts/measure_dem_gravity.py"


rule collect_dem_gravity:
    """The committed runs and every new run's rows, one table each; the releases' mean z(t) and
    u(t) from every release run's trajectory and its point's steady height."""
    input:
        summaries=lambda w: expand("results/dem_gravity/summaries/{r}.csv", r=gravity_pending(w.stage)),
        profiles=lambda w: expand("results/dem_gravity/profiles/{r}.csv", r=gravity_pending(w.stage)),
        engine=lambda w: expand("results/dem_gravity/engine/{r}.csv", r=gravity_pending(w.stage)),
        trajectories=lambda w: expand("results/dem_gravity/trajectories/{r}.csv", r=gravity_pending(w.stage)),
        committed=[f"{GRAVITY_DATA}/{n}.csv" for n in GRAVITY_TABLES] if GRAVITY_COMMITTED else [],
        # the committed trajectories of the runs kept (the releases' mean z(t) is rebuilt from them)
        kept_trajectories=[p for r in GRAVITY_RUNS if r in GRAVITY_COMMITTED
                           and os.path.exists(p := f"{GRAVITY_DATA}/trajectories/{r}.csv")],
        common=GRAVITY_ANALYSIS,
    output:
        **{name: f"results/dem_gravity/stage{{stage}}/{name}.csv" for name in GRAVITY_TABLES},
    params:
        # every committed run the sweep still asks for, of any stage: publishing an early stage
        # again must not drop the later stages' runs
        keep=[r for r in GRAVITY_RUNS if r in GRAVITY_COMMITTED],
        pending=lambda w: gravity_pending(w.stage),
        runs=GRAVITY_RUNS,
        analysis=GRAVITY["analysis"],
    wildcard_constraints:
        stage=r"\d+",
    log:
        "logs/dem_gravity/collect{stage}.log",
    conda:
        ENV
    script:
        "../scripts/collect_dem_gravity.py"


rule dem_gravity:
    """Run the whole sweep and publish it into data/dem/gravity/."""
    input:
        **_gravity_publish_inputs(max(GRAVITY_STAGES)),
    log:
        "logs/dem_gravity/publish.log",
    conda:
        ENV
    script:
        "../scripts/publish_dem_gravity.py"


rule dem_gravity_stage:
    """Run the sweep's stages up to {stage} and publish them (the nulls and the vibrated drive's
    scan first, then the e = 0.85 sweep, the seeds and releases, the rest)."""
    input:
        unpack(lambda w: _gravity_publish_inputs(int(w.stage))),
    output:
        touch("results/dem_gravity/published_stage{stage}"),
    wildcard_constraints:
        stage=r"\d+",
    log:
        "logs/dem_gravity/publish{stage}.log",
    conda:
        ENV
    script:
        "../scripts/publish_dem_gravity.py"


localrules:
    collect_dem_gravity,
    dem_gravity,
    dem_gravity_stage,


# ---- tables from the committed data only (so `all` never runs the engine) ----
rule tabulate_dem_gravity_cost:
    """figures/dem_gravity_cost.md: every run's engine time, cost per grain-step, and the sweep's."""
    input:
        engine=f"{GRAVITY_DATA}/engine.csv",
        tables=TABLES,
        markdown=MARKDOWN,
    output:
        "figures/dem_gravity_cost.md",
    log:
        "logs/tabulate/dem_gravity_cost.log",
    conda:
        ENV
    script:
        "../scripts/tabulate_dem_gravity_cost.py"


rule tabulate_dem_gravity_measured:
    """figures/dem_gravity_measured.csv and .md: each measured point (D, drive, phi, s, e) over its
    seeds, with its flags and the releases' u_s (what the models' comparison reads); s* per (D,
    drive, phi, e) in figures/dem_gravity_measured_sstar.csv."""
    input:
        runs=f"{GRAVITY_DATA}/runs.csv",
        releases=f"{GRAVITY_DATA}/releases.csv",
        module="workflow/scripts/common/dem/gravity_points.py",
        tables=TABLES,
        markdown=MARKDOWN,
    output:
        csv="figures/dem_gravity_measured.csv",
        sstar="figures/dem_gravity_measured_sstar.csv",
        md="figures/dem_gravity_measured.md",
    log:
        "logs/tabulate/dem_gravity_measured.log",
    conda:
        ENV
    script:
        "../scripts/tabulate_dem_gravity_measured.py"


rule tabulate_dem_gravity_measured_sstar:
    """figures/dem_gravity_measured_sstar.md: s* per (D, drive, phi, e) with its bracket."""
    input:
        sstar="figures/dem_gravity_measured_sstar.csv",
        tables=TABLES,
        markdown=MARKDOWN,
    output:
        "figures/dem_gravity_measured_sstar.md",
    log:
        "logs/tabulate/dem_gravity_measured_sstar.log",
    conda:
        ENV
    script:
        "../scripts/tabulate_dem_gravity_measured_sstar.py"


rule tabulate_dem_gravity_releases:
    """figures/dem_gravity_releases.md: each release point's u_s and its late height."""
    input:
        releases=f"{GRAVITY_DATA}/releases.csv",
        tables=TABLES,
        markdown=MARKDOWN,
    output:
        "figures/dem_gravity_releases.md",
    log:
        "logs/tabulate/dem_gravity_releases.log",
    conda:
        ENV
    script:
        "../scripts/tabulate_dem_gravity_releases.py"


rule tabulate_dem_gravity_convergence:
    """figures/dem_gravity_convergence.csv and .md: each variant against its point's default."""
    input:
        runs=f"{GRAVITY_DATA}/runs.csv",
        module="workflow/scripts/common/dem/gravity_points.py",
        tables=TABLES,
        markdown=MARKDOWN,
    output:
        csv="figures/dem_gravity_convergence.csv",
        md="figures/dem_gravity_convergence.md",
    log:
        "logs/tabulate/dem_gravity_convergence.log",
    conda:
        ENV
    script:
        "../scripts/tabulate_dem_gravity_convergence.py"
