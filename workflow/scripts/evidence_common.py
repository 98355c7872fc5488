"""What the evidence scripts share (issue 5): their config's ranges, detection heights,
scenes and tidy tables. The pipeline's _common.py does CSV writing, style and saving."""

import numpy as np
import pandas as pd

from _common import SCENE_KEYS, values

VARIANT_KEYS = ("field", "expansion")


def log_range(spec):
    """{start, stop, num}: num values evenly spaced in log between start and stop (ends exact)."""
    out = np.geomspace(float(spec["start"]), float(spec["stop"]), int(spec["num"]))
    out[0], out[-1] = float(spec["start"]), float(spec["stop"])
    return out


def detection_heights(spec, r_F):
    """[(label, height_cm)] from {cm: [...], grain_diameters: [...]}; a grain diameter is 2 r_F."""
    out = [(f"{h:g} cm", float(h)) for h in spec.get("cm", [])]
    out += [(f"{k:g} grain diameter{'s' if k != 1 else ''}", float(k) * 2.0 * float(r_F))
            for k in spec.get("grain_diameters", [])]
    return out


def scalar_scene(scene, **override):
    """The scene's keys as scalars (a config scene whose keys are numbers), with overrides."""
    out = {}
    for key in SCENE_KEYS:
        value = override.get(key, scene[key])
        if isinstance(value, (list, dict)):
            raise ValueError(f"scene key {key} = {value!r}: this evidence figure needs a single value")
        out[key] = int(value) if key == "D" else float(value)
    return out


def tidy(rows):
    """DataFrame with the scene columns first, then the variants, then the rest (README order)."""
    table = pd.DataFrame(rows) if not isinstance(rows, pd.DataFrame) else rows
    first = [k for k in SCENE_KEYS + VARIANT_KEYS if k in table]
    return table[first + [k for k in table if k not in first]]


__all__ = ["log_range", "detection_heights", "scalar_scene", "tidy", "values", "SCENE_KEYS"]
