# The bed under gravity in the DEM, shared definitions (workflow/rules/dem_gravity.smk runs the
# engine and tabulates): the sweep the config's `dem_gravity:` block asks for, checked bed by bed
# at parse time, what data/dem/gravity/ already holds (the sweep resumes from it), and the sources
# each kind of job depends on.

sys.path.insert(0, str(Path(workflow.basedir, "workflow/scripts")))
from common.dem.gravity import sweep as gravity_sweep  # noqa: E402

GRAVITY = config["dem_gravity"]
try:
    GRAVITY_RUNS = gravity_sweep(GRAVITY)
except ValueError as _error:  # a not_run entry naming no run of the sweep, or without its reason
    print(f"Config error: {_error}.", file=sys.stderr)
    sys.exit(1)
GRAVITY_DATA = "data/dem/gravity"


def _check_gravity_beds():
    """Every bed of the sweep, built once at parse time: one LAMMPS cannot be asked for (e outside
    (0, 1], phi < 1, a box narrower than two intruders, an intruder held within the floor's reach,
    more grains than the initial lattice holds) stops here with one line naming the key."""
    from brazilnut.dem.gravity import GravityBed

    for run, spec in GRAVITY_RUNS.items():
        try:
            GravityBed(**spec["bed"])
        except (ValueError, TypeError) as error:
            print(f"Config error: dem_gravity (run {run}): {error}.", file=sys.stderr)
            sys.exit(1)


def _gravity_committed():
    """Runs already in data/dem/gravity/engine.csv (every kind of run has a row there): the sweep
    resumes, it never reruns them (to rerun one, delete its rows from the tables there)."""
    path = Path(GRAVITY_DATA, "engine.csv")
    if not path.exists():
        return set()
    import pandas as pd

    return set(pd.read_csv(path, usecols=["run"])["run"])


_check_gravity_beds()
GRAVITY_COMMITTED = _gravity_committed()
_GRAVITY_SOURCES = Path(LIBRARY[0]).parent / "dem"
# What a run's engine job depends on (its bed, input script and the frames' reduction); what its
# measurement depends on besides. Editing the analysis re-measures the runs whose reduced frames
# are in results/ (this machine's), never re-simulates; a committed run is not re-measured.
GRAVITY_ENGINE = [str(_GRAVITY_SOURCES / n) for n in ("__init__.py", "gravity.py", "gravity_input.py", "gas.py",
                                                      "gas_input.py", "bed.py")] + [
    "workflow/scripts/common/dem/engine.py"]
GRAVITY_ANALYSIS = [str(_GRAVITY_SOURCES / "gravity_analysis.py"), "workflow/scripts/common/dem/gravity.py",
                    "workflow/scripts/common/dem/scene.py"]


def gravity_runs(stage=None):
    """Runs of the sweep (of one stage and those before it, or all), in the config's order."""
    return [r for r, spec in GRAVITY_RUNS.items() if stage is None or spec["stage"] <= int(stage)]


def gravity_pending(stage):
    """The stage's runs (and its predecessors') that data/dem/gravity/ does not hold yet."""
    return [r for r in gravity_runs(stage) if r not in GRAVITY_COMMITTED]


GRAVITY_STAGES = sorted({spec["stage"] for spec in GRAVITY_RUNS.values()})
GRAVITY_TABLES = ("runs", "profiles", "releases", "friction", "engine")


def _gravity_publish_inputs(stage):
    runs = gravity_pending(stage)
    return dict(
        **{name: f"results/dem_gravity/stage{stage}/{name}.csv" for name in GRAVITY_TABLES},
        inputs=expand("results/dem_gravity/inputs/in.{r}", r=runs),
        starts=expand("results/dem_gravity/starts/{r}.start.csv", r=runs),
        trajectories=expand("results/dem_gravity/trajectories/{r}.csv", r=runs),
        common=GRAVITY_ANALYSIS,
    )


def _gravity_steady_trajectories():
    """The committed trajectories of the steady runs of seed 1 (the figure's coarse F_c(z))."""
    import pandas as pd

    runs = pd.read_csv(f"{GRAVITY_DATA}/runs.csv", usecols=["run", "kind", "seed"])
    first = runs[(runs["kind"] == "steady") & (runs["seed"] == runs["seed"].min())]["run"]
    return [f"{GRAVITY_DATA}/trajectories/{r}.csv" for r in first]
