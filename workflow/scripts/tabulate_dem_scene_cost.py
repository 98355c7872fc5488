"""figures/dem_scene_cost.md: every run of the paper's scene in the DEM, what it cost and
whether it had relaxed, from data/dem/scene/runs.csv."""

from pathlib import Path

from common.markdown import document, fmt
from common.tables import log_to, read_csv

log_to(snakemake)
runs = read_csv(snakemake.input.runs)
header = ["run", "grains", "steps", "engine [s]", "µs per grain-step", "measurement / engine", "drift [SE]"]
rows = [[r["run"], int(r["n_grains"]), fmt(r["grain_steps"] / (r["n_grains"] + (r["intruder"] != "none"))),
         fmt(r["wall_s"]), fmt(1e6 * r["wall_s"] / r["grain_steps"]), fmt(r["measure_s"] / r["wall_s"]),
         fmt(r["drift_sigma"])] for _, r in runs.iterrows()]
total_s = float(runs["wall_s"].sum())
per_step = 1e6 * total_s / float(runs["grain_steps"].sum())
share = runs["measure_s"] / runs["wall_s"]
about = [f"Written by rule `tabulate_dem_scene_cost` from `{snakemake.input.runs}`; do not edit (docs/dem-scene.md).",
         f"The sweep so far: {len(runs)} runs, {fmt(total_s / 3600.0)} hours of engine time, {fmt(per_step)} µs per "
         f"grain-step over all of them; the measurement costs {fmt(share.min())} to {fmt(share.max())} of its run's "
         "engine time.",
         "Engine: LAMMPS's wall time on one core of this shared machine (a noisy clock: ratios within one run mean "
         "more than seconds). Measurement: reading the dump and reducing it to radial sums, frame by frame. Drift: "
         "the second half of the measurement's T_shell/T(r0) minus the first's, in their combined standard errors."]
Path(snakemake.output[0]).write_text(document("The paper's scene in the DEM: cost and relaxation of every run", about,
                                              header, rows), encoding="utf-8")
