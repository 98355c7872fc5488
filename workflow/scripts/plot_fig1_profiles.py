"""Fig. 1: the regions with (a) and without (b) the intruder, to scale, and T1(r), T2(r) in them."""

import numpy as np
from matplotlib.patches import Circle

from common.plotting import label_scene, number, save, start_figure
from common.tables import log_to, read_csv, with_scene

log_to(snakemake)
scene = snakemake.params.scene
table = with_scene(read_csv(snakemake.input.data), scene)
phis = table["phi"].unique()
fig, axes = start_figure(snakemake, layout="fixed", nrows=2, ncols=len(phis), squeeze=False, height_ratios=[1, 1.6])
scale = 10.0 ** np.floor(np.log10(table[["T1", "T2"]].to_numpy().max()))
field_colour = {"linearised": "C0", "exact": "C1"}

for column, phi in enumerate(phis):
    rows = table[table["phi"] == phi]
    r_F = rows["r_F"].iloc[0]
    r_I, r0 = phi * r_F, rows["r0_ratio"].iloc[0] * phi * r_F

    top = axes[0, column]
    for centre, label, intruder in ((-1.15 * r0, "(a) with intruder", True), (1.15 * r0, "(b) without", False)):
        top.add_patch(Circle((centre, 0), r0, facecolor="0.9", edgecolor="0.3", linestyle="--"))
        if intruder:
            top.add_patch(Circle((centre, 0), r_I, facecolor="0.45", edgecolor="0.2"))
        top.add_patch(Circle((centre + 0.53 * r0, 0.53 * r0), r_F, facecolor="C0", edgecolor="none"))
        top.text(centre, -1.12 * r0, label, ha="center", va="top", fontsize=9)
    top.set(xlim=(-2.4 * r0, 2.4 * r0), ylim=(-1.45 * r0, 1.1 * r0), aspect="equal", xlabel="x [cm]",
            title=rf"φ = {phi:g}: $r_I$ = {r_I:g} cm, r₀ = {r0:g} cm")
    top.grid(False)

    bottom = axes[1, column]
    bottom.axvspan(0, r_I, color="0.9", zorder=0)
    for field, curve in rows.groupby("field", sort=False):
        colour = field_colour.get(field)
        bottom.plot(curve["r"], curve["T1"] / scale, color=colour, label=f"T₁ (intruder), {field}")
        bottom.plot(curve["r"], curve["T2"] / scale, color=colour, linestyle="--", label=f"T₂ (no intruder), {field}")
    bottom.set(xlim=(0, r0), xlabel="r [cm]")
    bottom.text(0.5 * r_I, 0.02, "intruder", transform=bottom.get_xaxis_transform(), ha="center", fontsize=8)

axes[0, 0].set_ylabel("y [cm]")
axes[1, 0].set_ylabel(f"granular temperature T [{number(scale)} erg]")
axes[1, -1].legend(loc="upper left")
fig.suptitle("Regions of Fig. 1 to scale (small grain of radius $r_F$ in blue) and their temperatures:\n"
             + label_scene(scene, ["D", "e", "nu", "N", "r0_ratio", "r_F", "rho", "T0", "g"]))
save(fig, table, snakemake)
