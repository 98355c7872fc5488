# DEM stage: a vibrated bed measured by LAMMPS (config block `dem:`), one job per
# (geometry, phi, seed). `snakemake dem` runs the sweep and publishes its summaries into
# data/dem/; the figures read data/dem/ only, which no rule of `all` produces, so `all`
# never schedules an engine job (on a fresh clone too). See docs/dem.md.

wildcard_constraints:
    run="|".join(map(re.escape, DEM_RUNS)) or "(?!)",


rule simulate_dem:
    """LAMMPS on one bed: its input script, frames at fixed phases, the first steps, facts."""
    input:
        DEM_ENGINE,
    output:
        frames="results/dem/frames/{run}.npz",
        start="results/dem/trajectories/{run}.start.csv",
        input="results/dem/inputs/in.{run}",
        facts="results/dem/facts/{run}.json",
    params:
        bed=dem_bed,
    threads: DEM["engine"]["ranks"]
    resources:
        runtime=dem_minutes,
        mem_mb=2000,
    log:
        "logs/dem/simulate/{run}.log",
    conda:
        ENV
    script:
        "../scripts/simulate_dem.py"


rule measure_dem:
    """What the run measured: summary row, z(t) and local fields per window, T(h), nu(h)."""
    input:
        DEM_ANALYSIS,
        frames="results/dem/frames/{run}.npz",
        facts="results/dem/facts/{run}.json",
    output:
        summary="results/dem/summaries/{run}.csv",
        trajectory="results/dem/trajectories/{run}.csv",
        profile="results/dem/profiles/{run}.csv",
    params:
        bed=dem_bed,
        geometry=lambda w: DEM_RUNS[w.run][0],
        analysis=DEM["analysis"],
    log:
        "logs/dem/measure/{run}.log",
    conda:
        ENV
    script:
        "../scripts/measure_dem.py"


rule collect_dem:
    """Every run's summary in one table, every profile in another."""
    input:
        summaries=expand("results/dem/summaries/{run}.csv", run=DEM_RUNS),
        profiles=expand("results/dem/profiles/{run}.csv", run=DEM_RUNS),
        common=DEM_ANALYSIS,
    output:
        runs="results/dem/runs.csv",
        profiles="results/dem/profiles.csv",
    log:
        "logs/dem/collect.log",
    conda:
        ENV
    script:
        "../scripts/collect_dem.py"


rule dem:
    """Run the sweep and publish it into data/dem/ (what the DEM figures are drawn from)."""
    input:
        runs="results/dem/runs.csv",
        profiles="results/dem/profiles.csv",
        trajectories=expand("results/dem/trajectories/{run}.csv", run=DEM_RUNS),
        starts=expand("results/dem/trajectories/{run}.start.csv", run=DEM_RUNS),
        inputs=expand("results/dem/inputs/in.{run}", run=DEM_RUNS),
        common=DEM_ANALYSIS,
    log:
        "logs/dem/publish.log",
    conda:
        ENV
    script:
        "../scripts/publish_dem.py"


localrules:
    collect_dem,
    dem,
