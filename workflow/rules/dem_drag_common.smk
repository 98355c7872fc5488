# The drag on the intruder in the DEM, shared definitions (workflow/rules/dem_drag.smk runs the
# engine and draws): the sweep the config's `dem_drag:` block asks for (boxes of the scene, the
# `dem_scene:` block's defaults under its own), checked box by box at parse time, what
# data/dem/drag/ already holds (the sweep resumes from it), and the sources each job depends on.

sys.path.insert(0, str(Path(workflow.basedir, "workflow/scripts")))
from common.dem.drag import DATA as DRAG_DATA  # noqa: E402
from common.dem.drag import sweep as drag_sweep  # noqa: E402

DRAG = config["dem_drag"]
try:
    DRAG_RUNS = drag_sweep(DRAG, config["dem_scene"]["defaults"])
except ValueError as error:
    print(f"Config error: {error}.", file=sys.stderr)
    sys.exit(1)


def _check_drag_boxes():
    """Every box of the sweep, built once at parse time: a box LAMMPS cannot be asked for (a force
    on no free intruder, a series coarser than a frame, r0 + margin beyond half the box, ...)
    stops here with one line naming the key."""
    from brazilnut.dem.gas import GasBox

    for run, spec in DRAG_RUNS.items():
        try:
            GasBox(**spec["box"])
        except ValueError as error:
            print(f"Config error: dem_drag (run {run}): {error}.", file=sys.stderr)
            sys.exit(1)


_check_drag_boxes()
_DRAG_SOURCES = Path(LIBRARY[0]).parent / "dem"
# What a run's engine job depends on (its box, input script, the frame reduction), and what its
# measurement depends on besides: editing the analysis re-measures the runs whose sums and series
# are in results/ (this machine's), never re-simulates; a committed run is not re-measured.
DRAG_ENGINE = [str(_DRAG_SOURCES / n) for n in ("__init__.py", "gas.py", "gas_input.py", "analysis.py", "radial.py")] + [
    "workflow/scripts/common/dem/engine.py", "workflow/scripts/common/dem/drag.py", "workflow/scripts/common/dem/scene.py"]
DRAG_ANALYSIS = [str(_DRAG_SOURCES / n) for n in ("drag.py", "gas_analysis.py")] + [
    "workflow/scripts/common/dem/drag.py", "workflow/scripts/common/dem/scene.py"]


def drag_runs(stage=None):
    """Runs of the sweep (of one stage and those before it, or all), in the sweep's order."""
    return [r for r, spec in DRAG_RUNS.items() if stage is None or spec["stage"] <= int(stage)]


def _drag_committed():
    """Runs already in data/dem/drag/runs.csv: the sweep resumes, it never reruns them (to rerun
    one, delete its row there)."""
    path = Path(DRAG_DATA, "runs.csv")
    if not path.exists():
        return set()
    import pandas as pd

    return set(pd.read_csv(path, usecols=["run"])["run"])


DRAG_COMMITTED = _drag_committed()


def drag_pending(stage):
    """The stage's runs (and its predecessors') that data/dem/drag/ does not hold yet."""
    return [r for r in drag_runs(stage) if r not in DRAG_COMMITTED]


def _drag_publish_inputs(stage):
    runs = drag_pending(stage)
    return dict(
        runs=f"results/dem_drag/stage{stage}/runs.csv",
        relaxation=f"results/dem_drag/stage{stage}/relaxation.csv",
        correlations=f"results/dem_drag/stage{stage}/correlations.csv",
        inputs=expand("results/dem_drag/inputs/in.{r}", r=runs),
        starts=expand("results/dem_drag/starts/{r}.start.csv", r=runs),
        common=DRAG_ANALYSIS,
    )
