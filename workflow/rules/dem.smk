# DEM stage: a vibrated bed measured by LAMMPS (config block `dem:`), one job per
# (geometry, phi, seed). `snakemake dem` runs the sweep and publishes its summaries into
# data/dem/; the figures read data/dem/ only, which no rule of `all` produces, so `all`
# never schedules an engine job (on a fresh clone too). See README, "The DEM stage".

import re

sys.path.insert(0, str(Path(workflow.basedir, "workflow/scripts")))
from common.dem_data import publish, sweep  # noqa: E402

DEM = config["dem"]
DEM_RUNS = sweep(DEM)


def _check_beds():
    """Every bed of the sweep, built once at parse time: a bed the measurement cannot use
    (too small for its phi, a timestep above the stable limit, ...) stops the run here,
    with one line naming the key, before any engine starts."""
    from brazilnut.dem import Bed

    for run, (geometry, keys) in DEM_RUNS.items():
        try:
            Bed(**keys)
        except ValueError as error:
            print(f"Config error: dem.geometries.{geometry} (run {run}): {error}.", file=sys.stderr)
            sys.exit(1)


_check_beds()
_DEM_SOURCES = Path(LIBRARY[0]).parent / "dem"
# What a run's engine job depends on (the bed and its input script), and what its
# measurement depends on besides: editing the analysis re-measures, never re-simulates.
DEM_ENGINE = [str(_DEM_SOURCES / n) for n in ("__init__.py", "bed.py", "lammps_input.py")] + [
    "workflow/scripts/common/lammps.py"
]
DEM_ANALYSIS = [str(_DEM_SOURCES / "analysis.py"), "workflow/scripts/common/dem_data.py"]


def dem_bed(wildcards):
    return DEM_RUNS[wildcards.run][1]


def dem_minutes(wildcards, attempt):
    """Run time to ask a cluster for: grain-steps at 1 us each (about 3x this machine's cost)."""
    from brazilnut.dem import Bed

    bed = Bed(**dem_bed(wildcards))
    grains = (bed.width_cm / bed.spacing) ** (bed.D - 1) * bed.depth
    steps = bed.settle_time_s / bed.dt + bed.periods * bed.steps_per_period
    return int(10 + grains * steps * 1e-6 / 60 * attempt)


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
    run:
        publish(input.runs, input.profiles, input.trajectories, input.starts, input.inputs, "data/dem")


localrules:
    collect_dem,
    dem,
