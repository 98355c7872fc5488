# DEM figures, drawn from the committed data in data/dem/ (written by `snakemake dem`); no
# rule produces data/dem/, so drawing them never runs the engine.

DEM_DATA = "data/dem"
DEM_TRAJECTORIES = sorted(str(p) for p in Path(DEM_DATA, "trajectories").glob("*.csv") if not p.name.endswith(".start.csv"))


rule plot_dem_rise:
    input:
        runs=f"{DEM_DATA}/runs.csv",
        trajectories=DEM_TRAJECTORIES,
        style=STYLE,
        tables=TABLES,
        plotting=PLOTTING,
        dem=DEM_ANALYSIS,
    output:
        png=report("figures/dem_rise.png", caption="../report/dem_rise.rst", category="DEM"),
        pdf="figures/dem_rise.pdf",
        csv=report("figures/dem_rise.csv", caption="../report/data.rst", category="Plotted data"),
    log:
        "logs/plot/dem_rise.log",
    conda:
        ENV
    script:
        "../scripts/plot_dem_rise.py"


rule plot_dem_fields:
    input:
        runs=f"{DEM_DATA}/runs.csv",
        profiles=f"{DEM_DATA}/profiles.csv",
        style=STYLE,
        tables=TABLES,
        plotting=PLOTTING,
        dem=DEM_ANALYSIS,
    output:
        png=report("figures/dem_fields.png", caption="../report/dem_fields.rst", category="DEM"),
        pdf="figures/dem_fields.pdf",
        csv=report("figures/dem_fields.csv", caption="../report/data.rst", category="Plotted data"),
    log:
        "logs/plot/dem_fields.log",
    conda:
        ENV
    script:
        "../scripts/plot_dem_fields.py"


rule plot_dem_cost:
    input:
        runs=f"{DEM_DATA}/runs.csv",
        trajectories=DEM_TRAJECTORIES,
        style=STYLE,
        tables=TABLES,
        plotting=PLOTTING,
        dem=DEM_ANALYSIS,
    output:
        png=report("figures/dem_cost.png", caption="../report/dem_cost.rst", category="DEM"),
        pdf="figures/dem_cost.pdf",
        csv=report("figures/dem_cost.csv", caption="../report/data.rst", category="Plotted data"),
    log:
        "logs/plot/dem_cost.log",
    conda:
        ENV
    script:
        "../scripts/plot_dem_cost.py"
