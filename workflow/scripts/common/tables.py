"""Scene tables: config values as rows of scenes, the library evaluated on them, tidy CSVs.

Scripts run under Snakemake's `script:` directive, which puts workflow/scripts on sys.path,
so they import this module as `common.tables`.
"""

import itertools
import sys

import numpy as np
import pandas as pd

from brazilnut import SCENE_KEYS

VARIANTS = ("field", "expansion", "weight")  # string columns: a library keyword each
AXES = ("t", "r")  # the independent variable, where a figure has one
FLOAT_FORMAT = "%.17g"  # round-trip precision: every row recomputes from its own scene


def log_to(snakemake):
    """Send warnings and errors of this job to its log file."""
    sys.stderr = open(snakemake.log[0], "w")


def values(spec):
    """A config value as a list: a number, a list, or a range {start, stop, num} (ends included)."""
    if isinstance(spec, dict):
        return list(np.linspace(spec["start"], spec["stop"], spec["num"]))
    return list(spec) if isinstance(spec, list) else [spec]


def grid(scene, **columns):
    """One row per combination of the values of scene's keys and of the further columns."""
    table = {key: values(scene[key]) for key in SCENE_KEYS if key in scene}
    table.update({key: values(spec) for key, spec in columns.items()})
    return pd.DataFrame(list(itertools.product(*table.values())), columns=list(table))


def evaluate(rows, quantity, names):
    """Evaluate quantity(scene, rows, **variants) group by group and add its results as columns.

    A group shares D and the variant keywords (field, expansion); its scene holds the
    group's other scene columns as arrays, so the library evaluates it in one call.
    """
    from brazilnut import Scene

    by = ["D"] + [key for key in VARIANTS if key in rows]
    results = pd.DataFrame(index=rows.index, columns=list(names), dtype=float)
    for key, group in rows.groupby(by, sort=False):
        keywords = dict(zip(by, key))
        D = int(keywords.pop("D"))
        scene = Scene(D=D, **{k: group[k].to_numpy(float) for k in SCENE_KEYS if k in group and k != "D"})
        out = quantity(scene, group, **keywords)
        for name, column in zip(names, out if len(names) > 1 else [out]):
            results.loc[group.index, name] = np.broadcast_to(column, len(group))
    return pd.concat([rows, results], axis=1)


def write_csv(table, path):
    table.to_csv(path, index=False, float_format=FLOAT_FORMAT, lineterminator="\n")


def read_csv(path):
    """A CSV written by write_csv, every float back bit for bit (pandas >= 3 parses floats exactly)."""
    return pd.read_csv(path)


def with_scene(table, scene):
    """The plotted table: every row with the full scene, in the order of SCENE_KEYS.

    Keys the evaluation did not depend on are not in its table; they are added here (every
    combination of their values, as the evaluation would have swept them).
    """
    for key in SCENE_KEYS:
        if key not in table:
            table = table.merge(pd.DataFrame({key: values(scene[key])}), how="cross")
    first = list(SCENE_KEYS) + [key for key in VARIANTS + AXES if key in table]
    return table[first + [key for key in table if key not in first]]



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
    """DataFrame with the scene columns first, then the variants, then the rest (SCENE_KEYS' order)."""
    table = pd.DataFrame(rows) if not isinstance(rows, pd.DataFrame) else rows
    first = [k for k in SCENE_KEYS + VARIANTS if k in table]
    return table[first + [k for k in table if k not in first]]
