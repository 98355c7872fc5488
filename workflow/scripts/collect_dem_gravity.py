"""The bed's tables: the committed runs the sweep still asks for and every new run's rows, one
table each, in the sweep's order; releases.csv from every release run's trajectory and the
steady height of its point (the mean <z_I> of its steady runs over seeds)."""

from pathlib import Path

import pandas as pd

from brazilnut.dem.gravity import GravityBed
from common.dem.gravity import release_table, steady_height, write_table

snakemake = globals()["snakemake"]
keep, specs = set(snakemake.params.keep), snakemake.params.runs
order = {r: i for i, r in enumerate(specs)}
committed = {Path(p).stem: pd.read_csv(p) for p in snakemake.input.committed}
new = {"summaries": [pd.read_csv(p) for p in snakemake.input.summaries],
       "profiles": [pd.read_csv(p) for p in snakemake.input.profiles if Path(p).stat().st_size > 1],
       "engine": [pd.read_csv(p) for p in snakemake.input.engine]}


def merged(name, parts):
    old = committed.get(name)
    parts = ([old[old["run"].isin(keep)]] if old is not None and len(old) else []) + [p for p in parts if len(p)]
    if not parts:
        return pd.DataFrame(columns=["run"])
    table = pd.concat(parts, ignore_index=True)
    return table.iloc[table["run"].map(order).argsort(kind="stable")].reset_index(drop=True)


def of_kind(kinds):
    return [p for p in new["summaries"] if p["kind"].iloc[0] in kinds]


runs = merged("runs", of_kind(("steady", "scan", "variant")))
friction = merged("friction", of_kind(("friction",)))
profiles = merged("profiles", new["profiles"])
engine = merged("engine", new["engine"])

new_trajectories = {Path(p).stem: p for p in snakemake.input.trajectories}
trajectories = {Path(p).stem: p for p in snakemake.input.kept_trajectories} | new_trajectories
window = snakemake.params.analysis["release_window"]
parts = []
for run in engine["run"]:
    spec = specs[run]
    if spec["kind"] != "release":
        continue
    bed = GravityBed(**spec["bed"])
    z_steady, z_steady_err = steady_height(runs, bed)
    table = release_table(bed, pd.read_csv(trajectories[run]),
                          z_steady, z_steady_err, window)
    scene = {k: getattr(bed, k) for k in ("D", "drive", "phi", "s", "e", "seed", "n_grains", "width_d", "kn", "e",
                                           "T_bath_erg", "bath_damp_s", "Gamma", "f_hz", "r_F", "rho", "g")}
    parts.append(pd.concat([pd.DataFrame({"run": run, **scene}, index=table.index), table], axis=1))
releases = pd.concat(parts, ignore_index=True) if parts else pd.DataFrame(columns=["run"])
out = snakemake.output
for name, table in (("runs", runs), ("profiles", profiles), ("releases", releases), ("friction", friction),
                    ("engine", engine)):
    write_table(table, getattr(out, name))
Path(snakemake.log[0]).write_text(f"{len(runs)} runs, {len(friction)} friction runs, {len(parts)} release points, "
                                  f"{len(engine)} engine rows\n")
