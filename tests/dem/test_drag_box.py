"""The drag's boxes and sweep, no engine: the keys a drag run adds to the scene's box, the script
they write, and the runs the config's dem_drag: block asks for."""

from pathlib import Path

import numpy as np
import pytest
import yaml

from brazilnut.dem import gas_input
from brazilnut.dem.gas import GasBox
from common.dem.drag import read_series, sweep

ROOT = Path(__file__).resolve().parents[2]
CONFIG = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
BASE = dict(D=3, phi=4.0, e=1.0, nu=0.25, intruder="free", seed=1)


@pytest.mark.parametrize("change, key", [
    (dict(intruder="held", force_dyn=100.0), "force_dyn"),
    (dict(intruder="none", force_dyn=100.0), "force_dyn"),
    (dict(intruder="none", series_every_s=1e-4), "series_every_s"),
    (dict(series_every_s=0.01), "series_every_s"),          # coarser than a frame (0.004 s)
    (dict(series_every_s=1e-9), "series_every_s"),          # finer than a timestep
    (dict(force_dyn=float("nan")), "force_dyn"),
])
def test_a_drag_key_the_engine_cannot_honour_is_refused_naming_it(change, key):
    with pytest.raises(ValueError, match=key):
        GasBox(**{**BASE, **change})


def test_a_box_without_force_or_series_writes_no_drag_line():
    script = gas_input.render(GasBox(**BASE), "x")
    assert "addforce" not in script and "series" not in script and "ave/time" not in script


@pytest.mark.parametrize("D", [2, 3])
def test_the_force_acts_on_the_intruder_before_enforce2d_and_the_series_has_its_columns(D):
    box = GasBox(**{**BASE, "D": D, "nu": 0.34 if D == 2 else 0.25}, force_dyn=123.5, series_every_s=1e-4)
    lines = gas_input.render(box, "x", block="dem_drag").splitlines()
    push = [i for i, line in enumerate(lines) if "addforce" in line]
    assert len(push) == 1 and lines[push[0]].split()[1:5] == ["push", "intruder", "addforce", "123.5"]
    if D == 2:
        assert push[0] < max(i for i, line in enumerate(lines) if "enforce2d" in line)
    series = next(line for line in lines if "ave/time" in line)
    names = gas_input.SERIES_COLUMNS[D]
    assert series.split()[7:7 + len(names)] == ["v_" + n for n in names]
    assert f"ave/time {box.series_steps} 1 {box.series_steps}" in series  # instantaneous samples
    assert "block dem_drag:" in "\n".join(lines)


def test_a_series_file_as_lammps_writes_it_is_read_column_by_column(tmp_path):
    path = tmp_path / "series.x"
    path.write_text("# Time-averaged data for fix series\n# TimeStep v_vix v_viy v_viz v_vbx v_vby v_vbz v_nb\n"
                    "27 1.5 -2 3 0.25 0.5 -0.75 400\n54 4 5 6 -1 -2 -3 401\n")
    steps, v_I, v_b, nb = read_series(path, 3)
    assert list(steps) == [27, 54]
    np.testing.assert_array_equal(v_I, [[1.5, -2, 3], [4, 5, 6]])
    np.testing.assert_array_equal(v_b, [[0.25, 0.5, -0.75], [-1, -2, -3]])
    np.testing.assert_array_equal(nb, [400, 401])
    with pytest.raises(ValueError, match="columns"):
        read_series(path, 2)


def test_the_sweep_runs_every_force_of_every_point_with_its_own_seed_in_the_scenes_box():
    runs = sweep(CONFIG["dem_drag"], CONFIG["dem_scene"]["defaults"])
    for name, spec in runs.items():
        box = spec["box"]
        GasBox(**box)  # every box of the committed config can be run
        assert spec["point"] == (box["D"], box["phi"], box["e"], box["nu"], box["r0_ratio"])
        for key in ("kn", "T_set_erg", "thermostat_damp_s", "margin", "dt_fraction"):
            assert box[key] == CONFIG["dem_scene"]["defaults"][key], (name, key)
        assert box["series_every_s"] == CONFIG["dem_drag"]["defaults"]["series_every_s"]
    by_point = {}
    for spec in runs.values():
        by_point.setdefault(spec["point"], []).append(spec["box"])
    for point, boxes in by_point.items():
        assert len({b["seed"] for b in boxes}) == len(boxes), point
        if point[-1] == 2.0:  # every point of the paper's r0 has its null and two forces at least
            forces = sorted(b["force_dyn"] for b in boxes)
            assert forces[0] == 0.0 and len(forces) >= 3, point
    stages = [spec["stage"] for spec in runs.values()]
    assert stages == sorted(stages)


def test_a_point_with_a_length_per_force_must_name_one_for_each_and_a_run_asked_twice_is_refused():
    block = {"defaults": {"series_every_s": 1e-4}, "seed": 1,
             "points": {"a": {"D": 2, "phi": 2.0, "nu": 0.34, "e": 1.0, "r0_ratio": 2.0, "forces": [0.0, 1.0],
                              "sim_time_s": [0.5]}}}
    with pytest.raises(ValueError, match="sim_time_s"):
        sweep(block, CONFIG["dem_scene"]["defaults"])
    block["points"]["a"]["sim_time_s"] = [0.5, 0.7]
    runs = sweep(block, CONFIG["dem_scene"]["defaults"])
    assert [spec["box"]["sim_time_s"] for spec in runs.values()] == [0.5, 0.7]
    block["points"]["b"] = dict(block["points"]["a"])
    with pytest.raises(ValueError, match="twice"):
        sweep(block, CONFIG["dem_scene"]["defaults"])
