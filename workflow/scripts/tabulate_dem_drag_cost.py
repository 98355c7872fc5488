"""figures/dem_drag_cost.md: every run of the drag in the DEM, what it cost, what its length
bought (U's standard error) and whether U had settled, from data/dem/drag/runs.csv."""

from pathlib import Path

from common.markdown import document, fmt, measured
from common.tables import log_to, read_csv

log_to(snakemake)
runs = read_csv(snakemake.input.runs)
header = ["run", "grains", "measured [s]", "engine [s]", "µs per grain-step", "U [cm/s]", "relative SE of F/U",
          "drift [SE]"]
rows = [[r["run"], int(r["n_grains"]), fmt(r["samples"] * r["sample_every_s"]), fmt(r["wall_s"]),
         fmt(1e6 * r["wall_s"] / r["grain_steps"]), measured(r["U"], r["U_err"]),
         "—" if r["force_dyn"] == 0 else fmt(r["zeta_err"] / abs(r["zeta"])), fmt(r["drift_sigma"])]
        for _, r in runs.iterrows()]
total_s = float(runs["wall_s"].sum())
about = [f"Written by rule `tabulate_dem_drag_cost` from `{snakemake.input.runs}`; do not edit (docs/dem-drag.md).",
         f"The sweep so far: {len(runs)} runs, {fmt(total_s / 3600.0)} hours of engine time on one core, "
         f"{fmt(1e6 * total_s / float(runs['grain_steps'].sum()))} µs per grain-step over all of them.",
         "Engine: LAMMPS's wall time on one core of this shared machine, which other jobs shared (a noisy clock: "
         "the µs per grain-step of one box moved by a factor of several with the machine's load). U: its standard "
         "error the larger of the blocks' and the autocorrelation's (src/brazilnut/dem/drag.py); a run's relative "
         "SE of F/U is about (2 m_F / (ζ t))^½ / (U / v_th). Drift: U of the measurement's second half minus the "
         "first's, in their combined SE."]
Path(snakemake.output[0]).write_text(document("The drag on the intruder in the DEM: cost of every run", about, header,
                                              rows), encoding="utf-8")
