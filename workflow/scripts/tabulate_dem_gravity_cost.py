"""figures/dem_gravity_cost.md: every run of the bed under gravity, what it cost, from
data/dem/gravity/engine.csv (every kind of run)."""

from pathlib import Path

from common.markdown import document, fmt
from common.tables import log_to, read_csv

log_to(snakemake)
engine = read_csv(snakemake.input.engine)
header = ["run", "kind", "grains", "simulated [s]", "steps", "engine [s]", "µs per grain-step", "reduction / engine"]
rows = [[r["run"], r["kind"], int(r["n_grains"]), fmt(r["simulated_s"]), fmt(r["steps"]), fmt(r["wall_s"]),
         fmt(1e6 * r["wall_s"] / r["grain_steps"]), fmt(r["measure_s"] / r["wall_s"])] for _, r in engine.iterrows()]
by_kind = engine.groupby("kind")["wall_s"].sum() / 3600.0
total_h = float(engine["wall_s"].sum()) / 3600.0
per_step = 1e6 * float(engine["wall_s"].sum()) / float(engine["grain_steps"].sum())
about = [f"Written by rule `tabulate_dem_gravity_cost` from `{snakemake.input.engine}`; do not edit "
         "(docs/dem-gravity.md).",
         f"The sweep so far: {len(engine)} runs, {fmt(float(engine['simulated_s'].sum()))} s simulated, "
         f"{fmt(total_h)} hours of engine time ("
         + ", ".join(f"{kind} {fmt(h)}" for kind, h in by_kind.items()) + f"), {fmt(per_step)} µs per grain-step.",
         "Engine: LAMMPS's wall time on one core of this shared machine (a noisy clock: other jobs shared the core; "
         "ratios within one run mean more than seconds). Reduction: reading the dump and the histograms and reducing "
         "the gas's frames to height sums."]
Path(snakemake.output[0]).write_text(document("The bed under gravity in the DEM: cost of every run", about, header, rows),
                                     encoding="utf-8")
