"""figures/dem_gravity_friction.csv and .md: the intruder's friction measured in the bed under
gravity (data/dem/gravity/friction.csv, every column of it), in 3D beside the paper's Stokes
friction 6 pi mu r_I at the same height (common/confront/gravity_scene.py: stokes_friction, the gas
there its point's steady run's: nu_local, T_local_erg)."""

from pathlib import Path

from common.confront.gravity_scene import friction_scenes, stokes_friction
from common.dem.gravity_points import maybe
from common.markdown import document, fmt
from common.dem.gravity import write_table
from common.tables import log_to, read_csv

log_to(snakemake)
table = read_csv(snakemake.input.friction)
scenes = friction_scenes(table, read_csv(snakemake.input.runs), read_csv(snakemake.input.profiles))
header = ["run", "D", "drive", "φ", "s", "height [d]", "F [dyn]", "⟨v_x⟩ [cm/s]", "drift / thermal", "γ [g/s]",
          "6πμr_I [g/s]", "γ / 6πμr_I"]
out = table.copy()
out["nu_local"] = [local.nu if local is not None else float("nan") for _, local in scenes]
out["T_local_erg"] = [local.T_erg if local is not None else float("nan") for _, local in scenes]
out["stokes_friction"] = [stokes_friction(local) if local is not None else float("nan") for _, local in scenes]
out["gamma_over_stokes"] = out["gamma"] / out["stokes_friction"]
out["gamma_over_stokes_err"] = out["gamma_err"] / out["stokes_friction"]
write_table(out, snakemake.output.csv)
rows = [[f["run"], int(f["D"]), f["drive"], fmt(f["phi"], 3), fmt(f["s"], 3), fmt(f["height_d"], 3),
         fmt(f["push_dyn"], 3), maybe(f["v_drift"], f["v_drift_err"]), maybe(f["v_drift_over_thermal"]),
         maybe(f["gamma"], f["gamma_err"]), maybe(f["stokes_friction"]),
         maybe(f["gamma_over_stokes"], f["gamma_over_stokes_err"])] for _, f in out.iterrows()]
about = [f"Written by rule `tabulate_dem_gravity_friction` from `{snakemake.input.friction}`; do not edit "
         "(docs/dem-gravity.md).",
         "The intruder's height held, its horizontal motion free, a horizontal force F on it: γ = F / <v_x>, in the "
         "vibrated drive relative to the grains (which carry the opposite force); drift / thermal: <v_x> over the "
         "spread of its v_x.",
         "6πμr_I: the paper's Stokes friction (Eq. (drag)) with its Enskog viscosity at the gas's ν and T at the height "
         "(the point's steady run, seed 1; the ratio's error is γ's alone); in 2D — (the paper's 2D drag has no "
         "friction's units, docs/errata.md)."]
Path(snakemake.output.md).write_text(document("The bed under gravity in the DEM: the intruder's friction", about,
                                              header, rows), encoding="utf-8")
