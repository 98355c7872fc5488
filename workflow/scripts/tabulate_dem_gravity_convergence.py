"""figures/dem_gravity_convergence.csv and .md: the bed under gravity's convergence study, each
variant against its point's default run, from data/dem/gravity/runs.csv."""

from pathlib import Path

import numpy as np

from common.dem.gravity import write_table
from common.dem.gravity_points import convergence_table, maybe
from common.markdown import document, fmt
from common.tables import log_to, read_csv

log_to(snakemake)
table = convergence_table(read_csv(snakemake.input.runs))
write_table(table, snakemake.output.csv)


def shifted(r, column):
    if not np.isfinite(r[column]):
        return "—"
    return f"{maybe(r[column], r[column + '_err'])} ({fmt(r[column + '_shift_sigma'], 2)} SE)"


header = ["variant", "drive", "φ", "s", "z_rel [d]", "z_rel, default", "T_I/T_F", "T_I/T_F, default", "ν bulk",
          "ν bulk, default", "T bulk [erg]", "T bulk, default", "z_F [d]", "z_F, default"]
rows = [[r["variant"], r["drive"], fmt(r["phi"], 3), fmt(r["s"], 3), shifted(r, "z_rel_d"),
         maybe(r["z_rel_d_default"], r["z_rel_d_err_default"]), shifted(r, "T_ratio"),
         maybe(r["T_ratio_default"], r["T_ratio_err_default"]), shifted(r, "nu_bulk"),
         maybe(r["nu_bulk_default"], r["nu_bulk_err_default"]), shifted(r, "T_bulk_erg"),
         maybe(r["T_bulk_erg_default"], r["T_bulk_erg_err_default"]), maybe(r["z_F_d"]), maybe(r["z_F_d_default"])]
        for _, r in table.iterrows()]
about = [f"Written by rule `tabulate_dem_gravity_convergence` from `{snakemake.input.runs}`; do not edit "
         "(docs/dem-gravity.md).",
         "Each variant changes one key at one point (seed 1 of both): kn10 the stiffness × 10, dt_half the timestep "
         "/ 2, wide the box twice as wide with twice the grains, slow the bath's coupling twice as slow. In brackets "
         "the shift from the default in combined standard errors."]
Path(snakemake.output.md).write_text(document("The bed under gravity in the DEM: convergence", about, header, rows),
                                     encoding="utf-8")
