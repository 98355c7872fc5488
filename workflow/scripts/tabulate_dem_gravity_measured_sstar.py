"""figures/dem_gravity_measured_sstar.md: s*, where the intruder's mean height crosses the grains',
per (D, drive, phi, e), from figures/dem_gravity_measured_sstar.csv."""

from pathlib import Path

from common.dem.gravity_points import maybe
from common.markdown import document, fmt
from common.tables import log_to, read_csv

log_to(snakemake)
table = read_csv(snakemake.input.sstar)
header = ["D", "drive", "e", "φ", "s values", "bracket", "s*"]
rows = [[int(r["D"]), r["drive"], fmt(r["e"], 3), fmt(r["phi"], 3), int(r["s_values"]), r["bracket"],
         maybe(r["s_star_dem"], r["s_star_dem_err"])]
        for _, r in table.iterrows()]
about = [f"Written by rule `tabulate_dem_gravity_measured_sstar` from `{snakemake.input.sstar}`; do not edit "
         "(docs/dem-gravity.md).",
         "s*: linear in log s between the two neighbouring judged points (neither condensed nor floor-driven) whose "
         "z_rel changes sign from above the grains to below, its error from theirs; bracket: those two s, or where "
         "every judged point lies."]
Path(snakemake.output[0]).write_text(document("The bed under gravity in the DEM: s*", about, header, rows),
                                     encoding="utf-8")
