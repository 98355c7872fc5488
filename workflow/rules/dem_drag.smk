# The drag on the intruder in the DEM (config block `dem_drag:`): one LAMMPS job per run, the
# paper's scene with a constant force on the free intruder. `snakemake results/dem_drag/published_stageN`
# (make dem-drag) runs what is missing, stage by stage, and publishes into data/dem/drag/; the
# figure dem_drag reads only data/dem/drag/, so `all` never runs the engine. See docs/dem-drag.md.

wildcard_constraints:
    drag_run="|".join(map(re.escape, DRAG_RUNS)) or "(?!)",


rule simulate_dem_drag:
    """LAMMPS on one box; its dump reduced frame by frame to radial sums, its series kept."""
    input:
        DRAG_ENGINE,
    output:
        sums="results/dem_drag/sums/{drag_run}.npz",
        series="results/dem_drag/series/{drag_run}.npz",
        start="results/dem_drag/starts/{drag_run}.start.csv",
        input="results/dem_drag/inputs/in.{drag_run}",
        facts="results/dem_drag/facts/{drag_run}.json",
    params:
        box=lambda w: DRAG_RUNS[w.drag_run]["box"],
    threads: DRAG["engine"]["ranks"]
    resources:
        mem_mb=2000,
    log:
        "logs/dem_drag/simulate/{drag_run}.log",
    conda:
        ENV
    script:
        "../scripts/simulate_dem_drag.py"


rule measure_dem_drag:
    """What the run measured: U, T_I, D_I, the shell next to the intruder; U in windows."""
    input:
        DRAG_ANALYSIS,
        sums="results/dem_drag/sums/{drag_run}.npz",
        series="results/dem_drag/series/{drag_run}.npz",
        facts="results/dem_drag/facts/{drag_run}.json",
    output:
        summary="results/dem_drag/summaries/{drag_run}.csv",
        relaxation="results/dem_drag/relaxation/{drag_run}.csv",
        correlation="results/dem_drag/correlations/{drag_run}.csv",
    params:
        box=lambda w: DRAG_RUNS[w.drag_run]["box"],
        analysis=DRAG["analysis"],
    log:
        "logs/dem_drag/measure/{drag_run}.log",
    conda:
        ENV
    script:
        "../scripts/measure_dem_drag.py"


rule collect_dem_drag:
    """The committed runs and every new run's summary, windows and autocorrelation, one table each."""
    input:
        runs=lambda w: expand("results/dem_drag/summaries/{r}.csv", r=drag_pending(w.stage)),
        relaxation=lambda w: expand("results/dem_drag/relaxation/{r}.csv", r=drag_pending(w.stage)),
        correlations=lambda w: expand("results/dem_drag/correlations/{r}.csv", r=drag_pending(w.stage)),
        committed=[f"{DRAG_DATA}/{n}.csv" for n in ("runs", "relaxation", "correlations")] if DRAG_COMMITTED else [],
        common=DRAG_ANALYSIS,
    output:
        runs="results/dem_drag/stage{stage}/runs.csv",
        relaxation="results/dem_drag/stage{stage}/relaxation.csv",
        correlations="results/dem_drag/stage{stage}/correlations.csv",
    params:
        # every committed run the sweep still asks for, of any stage: publishing an early stage
        # again must not drop the later stages' runs
        keep=[r for r in DRAG_RUNS if r in DRAG_COMMITTED],
        order=list(DRAG_RUNS),
    wildcard_constraints:
        stage=r"\d+",
    log:
        "logs/dem_drag/collect{stage}.log",
    conda:
        ENV
    script:
        "../scripts/collect_dem_drag.py"


rule dem_drag_stage:
    """Run the sweep's stages up to {stage} and publish them into data/dem/drag/."""
    input:
        unpack(lambda w: _drag_publish_inputs(int(w.stage))),
    output:
        touch("results/dem_drag/published_stage{stage}"),
    wildcard_constraints:
        stage=r"\d+",
    log:
        "logs/dem_drag/publish{stage}.log",
    conda:
        ENV
    script:
        "../scripts/publish_dem_drag.py"


localrules:
    collect_dem_drag,
    dem_drag_stage,


# ---- the models against the drag: committed data only (so `all` never runs the engine) ----
DRAG_MODULES = ["workflow/scripts/common/confront/drag.py", "workflow/scripts/common/dem/drag.py"]


rule evaluate_dem_drag:
    """Every model at each point's measured shell; the slopes, nulls, Einstein ratios, r0 limits."""
    input:
        LIBRARY,
        DRAG_MODULES,
        runs=f"{DRAG_DATA}/runs.csv",
        tables=TABLES,
    output:
        table="results/dem_drag.csv",
    params:
        se=DRAG["analysis"]["se_criterion"],
    log:
        "logs/evaluate/dem_drag.log",
    conda:
        ENV
    script:
        "../scripts/evaluate_dem_drag.py"


rule plot_dem_drag:
    input:
        data="results/dem_drag.csv",
        runs=f"{DRAG_DATA}/runs.csv",
        style=STYLE,
        tables=TABLES,
        plotting=PLOTTING,
    output:
        png=report("figures/dem_drag.png", caption="../report/dem_drag.rst", category="DEM"),
        pdf="figures/dem_drag.pdf",
        csv=report("figures/dem_drag.csv", caption="../report/data.rst", category="Plotted data"),
    params:
        se=DRAG["analysis"]["se_criterion"],
    log:
        "logs/plot/dem_drag.log",
    conda:
        ENV
    script:
        "../scripts/plot_dem_drag.py"


rule tabulate_dem_drag_points:
    """figures/dem_drag_points.md: each point's DEM and model numbers (docs/dem-drag.md)."""
    input:
        data="figures/dem_drag.csv",
        tables=TABLES,
        markdown=MARKDOWN,
    output:
        "figures/dem_drag_points.md",
    log:
        "logs/tabulate/dem_drag_points.log",
    conda:
        ENV
    script:
        "../scripts/tabulate_dem_drag_points.py"


rule tabulate_dem_drag_cost:
    """figures/dem_drag_cost.md: every run's engine time, what its length bought, its drift."""
    input:
        runs=f"{DRAG_DATA}/runs.csv",
        tables=TABLES,
        markdown=MARKDOWN,
    output:
        "figures/dem_drag_cost.md",
    log:
        "logs/tabulate/dem_drag_cost.log",
    conda:
        ENV
    script:
        "../scripts/tabulate_dem_drag_cost.py"
