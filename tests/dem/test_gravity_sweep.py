"""The sweep the ``dem_gravity:`` block asks for (common.dem.gravity.sweep), on small blocks built
here: which runs a point's seeds make and in which stage, and the runs the block names as not run."""

import sys
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "workflow" / "scripts"))
from common.dem.gravity import not_run, run_name, sweep  # noqa: E402

DEFAULTS = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())["dem_gravity"]["defaults"]


def block(**group):
    return {"defaults": DEFAULTS, "drives": {}, "seeds": [1], "close_seeds": [1, 2, 3],
            "points": {"g": {"D": 2, "drive": "bath", "e": 0.85, "s": {2: [0.1, 0.2, 1.0]}, "stage": 2, **group}}}


def stages(runs):
    return {name: spec["stage"] for name, spec in runs.items()}


def name(s, seed):
    return run_name(2, "bath", 2.0, s, 0.85, seed)


def test_a_point_has_one_seed_and_a_close_point_its_further_seeds_in_the_close_stage():
    got = stages(sweep(block(close={2: [0.2]}, close_stage=3)))
    assert got == {name(0.1, 1): 2, name(0.2, 1): 2, name(1.0, 1): 2, name(0.2, 2): 3, name(0.2, 3): 3}


def test_a_close_point_added_later_takes_its_further_seeds_in_its_own_stage():
    got = stages(sweep(block(close={2: [0.2]}, close_stage=3, close_added={2: [0.1]}, close_added_stage=4)))
    assert got[name(0.1, 2)] == got[name(0.1, 3)] == 4
    assert got[name(0.2, 2)] == got[name(0.2, 3)] == 3
    assert got[name(0.1, 1)] == got[name(0.2, 1)] == 2  # the first seed stays where it ran
    # without its own stage an added point's seeds come with the close ones
    got = stages(sweep(block(close={2: [0.2]}, close_stage=3, close_added={2: [0.1]})))
    assert got[name(0.1, 2)] == 3


def test_a_run_named_not_run_leaves_the_sweep_and_keeps_its_reason():
    b = {**block(), "not_run": {name(1.0, 1): "the engine loses a grain"}}
    runs = sweep(b)
    assert name(1.0, 1) not in runs and name(0.2, 1) in runs
    assert not_run(b) == {name(1.0, 1): "the engine loses a grain"}


@pytest.mark.parametrize("entry, says", [
    ({run_name(2, "bath", 3.0, 1.0, 0.85, 1): "why"}, "is not a run of the sweep"),
    ({run_name(2, "bath", 2.0, 1.0, 0.85, 1): ""}, "needs its reason"),
    ({run_name(2, "bath", 2.0, 1.0, 0.85, 1): None}, "needs its reason"),
])
def test_a_not_run_entry_naming_no_run_or_without_a_reason_is_refused(entry, says):
    with pytest.raises(ValueError, match=says):
        sweep({**block(), "not_run": entry})
