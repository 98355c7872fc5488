"""The paper's scene in the DEM: run names, the sweep the config asks for, the committed data.

data/dem/scene/runs.csv        one row per run: its box, what it measured (with errors), provenance
data/dem/scene/profiles.csv    T(r), nu(r) per run
data/dem/scene/relaxation.csv  T_shell / T_r0 in consecutive windows from the melt on, per run
data/dem/scene/inputs/         in.RUN, the LAMMPS input scripts as they ran
data/dem/scene/starts/         RUN.start.csv: the first steps of a few atoms (the rerun check)

A point is (D, phi, e, nu_set, variant); each point runs case 1 (the intruder, free or held)
and case 2 (no intruder) for every seed. Variants change one key of the box; ``held`` shares
the case-2 runs of the point without it.
"""

from __future__ import annotations

import math
import shutil
from pathlib import Path

import numpy as np
import pandas as pd

FLOAT_FORMAT = "%.17g"  # round trip: a run's row regenerates its box (and its input) exactly

#: Keys of a GasBox the config's ``dem_scene:`` block sets (over its ``defaults``).
BOX_KEYS = ("kn", "friction", "r_F", "rho", "T_set_erg", "thermostat_damp_s", "thermostat_zero", "margin", "box_d",
            "r0_ratio",
            "dt_fraction", "melt_s", "sim_time_s", "measured_from_s", "frame_every_s")

#: The variant of the sweep's own runs (a free intruder, every key at its default).
DEFAULT_VARIANT = "free"


def run_name(D: int, phi: float, e: float, nu: float, variant: str, intruder: str, seed: int) -> str:
    """``3d_phi4_e0.85_nu0.25_free_s1``; a variant's case 2 is ``..._kn10_none_s1``, the
    default's ``..._none_s1`` (shared with the held intruder)."""
    stem = f"{D}d_phi{phi:g}_e{e:g}_nu{nu:g}"
    if intruder == "none":
        tag = "none" if variant in (DEFAULT_VARIANT, "held") else f"{variant}_none"
    else:
        tag = variant if variant in (DEFAULT_VARIANT, "held") else f"{variant}_{intruder}"
    return f"{stem}_{tag}_s{seed}"


def sweep(block: dict) -> dict:
    """Every run the ``dem_scene:`` block asks for, in the order of its stages:
    name -> {"point": (D, phi, e, nu, variant), "stage": int, "box": GasBox keyword arguments}."""
    defaults = block["defaults"]
    seeds = [int(s) for s in block["seeds"]]
    runs: dict = {}

    def add(D, phi, e, nu, variant, changes, stage):
        intruder = "held" if variant == "held" else "free"
        for seed in seeds:
            for case in (intruder, "none"):
                name = run_name(D, phi, e, nu, variant, case, seed)
                keys = {k: defaults[k] for k in BOX_KEYS if k in defaults}
                keys.update({k: v for k, v in changes.items() if k != "intruder"})
                box = {"D": int(D), "phi": float(phi), "e": float(e), "nu": float(nu), "intruder": case,
                       "seed": seed, **keys}
                if name in runs:
                    runs[name]["stage"] = min(runs[name]["stage"], stage)
                    continue
                point_variant = DEFAULT_VARIANT if (case == "none" and variant == "held") else variant
                runs[name] = {"point": (int(D), float(phi), float(e), float(nu), point_variant), "stage": stage,
                              "box": box}

    for group in block["points"].values():
        for phi in group["phi"]:
            for e in (group["e"] if isinstance(group["e"], list) else [group["e"]]):
                add(group["D"], phi, e, group["nu"], DEFAULT_VARIANT, {}, int(group.get("stage", 1)))
    for variant, changes in block["variants"].items():
        changes = dict(changes)
        stage = int(changes.pop("stage", 2))
        at = changes.pop("at", block["variants_at"])  # a variant may sit at a point of its own
        add(at["D"], at["phi"], at["e"], at["nu"], variant, changes, stage)
    return runs


def write_table(table: pd.DataFrame, path) -> None:
    table.to_csv(path, index=False, float_format=FLOAT_FORMAT, lineterminator="\n")


def seed_mean(values) -> tuple[float, float, int]:
    """Mean over seeds, its standard error (std / sqrt(n); NaN for one seed), and n."""
    v = np.asarray(values, float)
    v = v[np.isfinite(v)]
    if not len(v):
        return math.nan, math.nan, 0
    return float(v.mean()), (float(v.std(ddof=1) / math.sqrt(len(v))) if len(v) > 1 else math.nan), len(v)


def publish_run_files(paths, folder, runs, prefix="", suffix="") -> None:
    """Copy the new runs' files (named prefix + run + suffix) into ``folder``, and remove the
    files there of runs not in ``runs`` (ones the config stopped asking for)."""
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    for path in paths:
        shutil.copyfile(path, folder / Path(path).name)
    for path in folder.glob(f"{prefix}*{suffix}"):
        if path.name.removeprefix(prefix).removesuffix(suffix) not in runs:
            path.unlink()


def publish_tables(runs_csv, tables: dict, inputs, starts, data_dir) -> None:
    """Write a sweep's tables into ``data_dir`` (runs.csv and each of ``tables``, name -> path of
    data_dir/name.csv) and add the new runs' inputs and starts; the files of a run the tables no
    longer hold (one the config stopped asking for) go. runs.csv is written last: its presence
    means the rest is there."""
    data_dir = Path(data_dir)
    data_dir.mkdir(parents=True, exist_ok=True)
    runs = set(pd.read_csv(runs_csv)["run"])
    publish_run_files(inputs, data_dir / "inputs", runs, prefix="in.")
    publish_run_files(starts, data_dir / "starts", runs, suffix=".start.csv")
    for name, path in tables.items():
        shutil.copyfile(path, data_dir / f"{name}.csv")
    shutil.copyfile(runs_csv, data_dir / "runs.csv")


def publish(runs_csv, profiles_csv, relaxation_csv, inputs, starts, data_dir) -> None:
    """Write the scene's tables into data/dem/scene/ (:func:`publish_tables`)."""
    publish_tables(runs_csv, {"profiles": profiles_csv, "relaxation": relaxation_csv}, inputs, starts, data_dir)


def collect_tables(names, new: dict, committed, keep, order) -> dict:
    """A sweep's tables: for each of ``names``, the committed table's rows of the runs in ``keep``
    (committed: paths named NAME.csv) and the new runs' tables (new[name]: their paths), in the
    sweep's ``order`` (run names). Returns name -> table (empty parts dropped)."""
    keep, rank = set(keep), {r: i for i, r in enumerate(order)}
    old = {Path(path).name.removesuffix(".csv"): pd.read_csv(path) for path in committed}
    out = {}
    for name in names:
        parts = [pd.read_csv(p) for p in new[name]]
        if name in old:
            parts.insert(0, old[name][old[name]["run"].isin(keep)])
        filled = [part for part in parts if len(part)]
        table = pd.concat(filled or parts[:1], ignore_index=True)
        out[name] = table.iloc[table["run"].map(rank).argsort(kind="stable")]
    return out
