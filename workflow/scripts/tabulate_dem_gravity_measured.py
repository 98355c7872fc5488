"""figures/dem_gravity_measured.csv and .md: the bed under gravity's measured points over seeds
(common/dem/gravity_points.py), what the models' comparison reads; and
figures/dem_gravity_measured_sstar.csv, s* per (D, drive, phi, e); from data/dem/gravity/."""

from pathlib import Path

from common.dem.gravity import write_table
from common.dem.gravity_points import flags, maybe, point_table, s_star_table
from common.markdown import document, fmt
from common.tables import log_to, read_csv

log_to(snakemake)
points = point_table(read_csv(snakemake.input.runs), read_csv(snakemake.input.releases))
write_table(points, snakemake.output.csv)
write_table(s_star_table(points), snakemake.output.sstar)
header = ["D", "drive", "e", "φ", "s", "seeds", "z_rel [d]", "T_I/T_F", "ν at intruder", "ν bulk", "T bulk [erg]",
          "flags"]
rows = [[int(p["D"]), p["drive"], fmt(p["e"], 3), fmt(p["phi"], 3), fmt(p["s"], 3), int(p["seeds"]),
         maybe(p["z_rel_d"], p["z_rel_err_d"]), maybe(p["T_ratio"], p["T_ratio_err"]),
         maybe(p["nu_at_intruder"]), maybe(p["nu_bulk"]), maybe(p["T_bulk_erg"]), flags(p) or "—"]
        for _, p in points.iterrows()]
about = [f"Written by rule `tabulate_dem_gravity_measured` from `{snakemake.input.runs}`; do not edit "
         "(docs/dem-gravity.md). Its numbers, and more of them, are in figures/dem_gravity_measured.csv.",
         "z_rel = <z_I> - <z_F> in grain diameters (the intruder's mean height above the grains'); T_I/T_F from the "
         "horizontal velocities, the gas's at the intruder's heights; ν at the intruder: the gas's packing over its "
         "height distribution; ν bulk: the grain-weighted packing; T bulk: the packing-weighted T_h of the bulk. "
         "Errors: the larger of the seeds' spread and the runs' own block errors. A condensed or floor-driven point "
         "is kept and not judged."]
Path(snakemake.output.md).write_text(document("The bed under gravity in the DEM: the measured points", about, header,
                                              rows), encoding="utf-8")
