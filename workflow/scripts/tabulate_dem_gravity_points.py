"""figures/dem_gravity_points.md: every measured point of the bed under gravity beside each model's
numbers at its runs' scenes, from figures/dem_gravity.csv (common/confront/gravity.py)."""

from pathlib import Path

from common.confront.gravity import sign_symbol
from common.confront.gravity_scene import HYDROSTATIC, MODELS
from common.dem.gravity_points import maybe
from common.markdown import document, fmt
from common.tables import log_to, read_csv

log_to(snakemake)
table = read_csv(snakemake.input.table)
VELOCITY = [m for m in MODELS if m != "paper"]
header = (["D", "drive", "e", "φ", "s", "seeds", "flags", "z_rel [d]", "signs: DEM; " + ", ".join(MODELS)]
          + [f"z_rel {m} [d]" for m in HYDROSTATIC] + ["T_I/T_F", "T_I/T nonequipartition", "u_s [cm/s]"]
          + [f"u_s {m} [cm/s]" for m in VELOCITY])
rows = [[int(p["D"]), p["drive"], fmt(p["e"], 3), fmt(p["phi"], 3), fmt(p["s"], 3), int(p["seeds"]),
         p["flags"] if isinstance(p["flags"], str) and p["flags"] else "—",
         maybe(p["z_rel_d"], p["z_rel_err_d"]),
         sign_symbol(p["sign_dem"]) + "; " + ", ".join(sign_symbol(p[f"sign_{m}"]) for m in MODELS)]
        + [maybe(p[f"z_rel_d_{m}"]) for m in HYDROSTATIC]
        + [maybe(p["T_ratio"], p["T_ratio_err"]), maybe(p["T_ratio_nonequipartition"]), maybe(p["u_s"], p["u_s_err"])]
        + [maybe(p[f"u_s_{m}"]) for m in VELOCITY]
        for _, p in table.iterrows()]
about = [f"Written by rule `tabulate_dem_gravity_points` from `{snakemake.input.table}`; do not edit "
         "(docs/dem-gravity.md, \"What the run shows\").",
         "DEM: the point's seeds' mean ± its standard error (figures/dem_gravity_measured.csv). Models at each seed's "
         "measured scene, averaged over seeds: the hydrostatic ones' (archimedes, nonequipartition, enskog) z_rel from "
         "their steady height distribution in the run's measured gas; signs: + above the grains, − below, 0 neither "
         "(the DEM's: beyond 2 SE; paper's and weight's: of their net force at the intruder's height). T_I/T_F: the "
         "DEM's, horizontal; the model's, the intruder's collisional balance of its drive. u_s: the DEM's release "
         "window; the models' over the same heights with the friction measured in the bed (— where not measured). "
         "A condensed or floor-driven point is kept and not judged."]
Path(snakemake.output[0]).write_text(document("The intruder under gravity: the DEM's points against the models", about,
                                              header, rows), encoding="utf-8")
