"""figures/dem_gravity_sstar.md: s* per (D, drive, phi, e), the DEM's and each model's, and the least
model that gets the sign at every s and s* within the criterion's SE, from figures/dem_gravity_sstar.csv."""

from pathlib import Path

from common.confront.gravity_scene import LIBRARY_MODELS, MODELS
from common.dem.gravity_points import maybe
from common.markdown import document, fmt
from common.tables import log_to, read_csv

log_to(snakemake)
table = read_csv(snakemake.input.sstar)
k = snakemake.params.k
SSTAR = [m for m in MODELS if m != "paper"]
header = (["D", "drive", "e", "φ", "s judged", "bracket", "s* DEM"] + [f"s* {m}" for m in SSTAR]
          + ["least (the library's four)", "least (with enskog)"])


def least(value, note):
    text = value if isinstance(value, str) and value else "none"
    return f"{text} ({note})" if isinstance(note, str) and note else text


rows = [[int(r["D"]), r["drive"], fmt(r["e"], 3), fmt(r["phi"], 3), int(r["judged_s"]), r["bracket"],
         maybe(r["s_star_dem"], r["s_star_dem_err"])] + [maybe(r[f"s_star_{m}"]) for m in SSTAR]
        + [least(r["least_library"], r["least_note"]), least(r["least"], r["least_note"])]
        for _, r in table.iterrows()]
about = [f"Written by rule `tabulate_dem_gravity_sstar` from `{snakemake.input.sstar}`; do not edit "
         "(docs/dem-gravity.md, \"What the run shows\").",
         "s*: the density ratio where the intruder's mean height crosses the grains'. The DEM's: interpolated in log s "
         "between the two judged points whose z_rel changes sign, its SE propagated from theirs (bracket: those s, or "
         "which side all lie on). A model's: in the gas of the runs at those s (without a crossing, at the s whose "
         "z_rel is nearest zero in SE), the hydrostatic models' from their z_rel, weight's a + ν at the intruder; "
         "the paper's has none. The least model: the first of " + ", ".join(LIBRARY_MODELS) + " (and then enskog, "
         f"this project's) whose sign agrees with the DEM's at every judged s (the DEM's z_rel not beyond {fmt(k)} SE "
         f"on the other side) and, where the DEM has an s*, whose s* lies within {fmt(k)} SE of it."]
Path(snakemake.output[0]).write_text(document("The intruder under gravity: s* and the least model", about, header,
                                              rows), encoding="utf-8")
