"""figures/dem_gravity_friction.md: the intruder's friction measured in the bed under gravity, from
data/dem/gravity/friction.csv."""

from pathlib import Path

from common.dem.gravity_points import maybe
from common.markdown import document, fmt
from common.tables import log_to, read_csv

log_to(snakemake)
table = read_csv(snakemake.input.friction)
header = ["run", "drive", "φ", "s", "height [d]", "F [dyn]", "⟨v_x⟩ [cm/s]", "drift / thermal", "γ [g/s]"]
rows = [[r["run"], r["drive"], fmt(r["phi"], 3), fmt(r["s"], 3), fmt(r["height_d"], 3), fmt(r["push_dyn"], 3),
         maybe(r["v_drift"], r["v_drift_err"]), maybe(r["v_drift_over_thermal"]), maybe(r["gamma"], r["gamma_err"])]
        for _, r in table.iterrows()]
about = [f"Written by rule `tabulate_dem_gravity_friction` from `{snakemake.input.friction}`; do not edit "
         "(docs/dem-gravity.md).",
         "The intruder's height held, its horizontal motion free, a horizontal force F on it: γ = F / <v_x>, in the "
         "vibrated drive relative to the grains (which carry the opposite force); drift / thermal: <v_x> over the "
         "spread of its v_x."]
Path(snakemake.output[0]).write_text(document("The bed under gravity in the DEM: the intruder's friction", about,
                                              header, rows), encoding="utf-8")
