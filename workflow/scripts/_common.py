"""What every workflow script shares: scene grids, tidy CSVs, the style, deterministic saves.

Scripts run under Snakemake's `script:` directive, which puts this directory on sys.path.
"""

import itertools
import sys

import numpy as np
import pandas as pd

SCENE_KEYS = ("D", "e", "nu", "phi", "N", "r0_ratio", "r_F", "rho", "T0", "g")
VARIANTS = ("field", "expansion")  # string columns: a library keyword each
AXES = ("t", "r")  # the independent variable, where a figure has one
FLOAT_FORMAT = "%.17g"  # round-trip precision: every row recomputes from its own scene

# No timestamps or software versions in the files, so two builds give the same bytes.
PNG_METADATA = {"Software": None}
PDF_METADATA = {"CreationDate": None, "Producer": None, "Creator": None}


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
    """The plotted table: every row with the full scene, in the column order of the README.

    Keys the evaluation did not depend on are not in its table; they are added here (every
    combination of their values, as the evaluation would have swept them).
    """
    for key in SCENE_KEYS:
        if key not in table:
            table = table.merge(pd.DataFrame({key: values(scene[key])}), how="cross")
    first = list(SCENE_KEYS) + [key for key in VARIANTS + AXES if key in table]
    return table[first + [key for key in table if key not in first]]


def start_figure(snakemake, **subplots):
    """A figure in the committed style (snakemake.input.style), whatever the user's matplotlibrc."""
    import matplotlib

    matplotlib.use("agg")
    matplotlib.rc_file(snakemake.input.style)
    import matplotlib.pyplot as plt

    return plt.subplots(**subplots)


def save(fig, table, snakemake):
    """Write the figure's PNG, PDF and CSV byte for byte reproducibly."""
    # Lay the figure out once: the layout engine would otherwise rerun for every save.
    fig.get_layout_engine().execute(fig)
    fig.set_layout_engine("none")
    fig.savefig(snakemake.output.png, metadata=PNG_METADATA)
    fig.savefig(snakemake.output.pdf, metadata=PDF_METADATA)
    write_csv(table, snakemake.output.csv)


def number(x):
    """x for a label: 0.83, 5000, or 3 x 10^7 for large and small magnitudes."""
    if x != 0 and not 1e-3 <= abs(x) < 1e5:
        mantissa, exponent = f"{x:.3e}".split("e")
        mantissa = mantissa.rstrip("0").rstrip(".")
        return rf"${mantissa} \times 10^{{{int(exponent)}}}$"
    return f"{x:g}"


def label_scene(scene, keys):
    """'e = 0.83, nu = 0.34, ...' for those of keys that hold one value in scene (a title line)."""
    symbols = {"D": "D", "e": "e", "nu": r"\nu", "phi": r"\phi", "N": "N", "r0_ratio": "r_0/r_I",
               "r_F": "r_F", "rho": r"\rho", "T0": "T_0", "g": "g"}
    units = {"r_F": " cm", "rho": r" g cm$^{-3}$", "T0": " erg", "g": r" cm s$^{-2}$"}
    return ", ".join(f"${symbols[k]}$ = {number(scene[k])}{units.get(k, '')}"
                     for k in keys if not isinstance(scene[k], (list, dict)))
