"""Fig. 4: intruder height z(t) over two minutes, one panel per form of C(nu), one colour per phi."""

from _common import label_scene, log_to, read_csv, save, start_figure, with_scene
from evidence_overlay import overlay_cooke

log_to(snakemake)
scene = snakemake.params.scene
table = with_scene(read_csv(snakemake.input.data), scene)
forms = table["expansion"].unique()
fig, axes = start_figure(snakemake, layout="fixed", ncols=len(forms), squeeze=False)
field_style = {"linearised": "-", "exact": "--"}

for ax, form in zip(axes[0], forms):
    panel = table[table["expansion"] == form]
    for i, (phi, by_phi) in enumerate(panel.groupby("phi", sort=False)):
        for field, curve in by_phi.groupby("field", sort=False):
            ax.plot(curve["t"], curve["z"], color=f"C{i}", linestyle=field_style.get(field, ":"),
                    label=f"φ = {phi:g}" + (f", {field}" if panel["field"].nunique() > 1 else ""))
    ax.axvline(60.0, color="0.4", linewidth=0.8, linestyle=":")
    ax.text(60.0, 0.98, " one minute", transform=ax.get_xaxis_transform(), va="top", fontsize=8)
    ax.set(xlabel="time t [s]", ylabel="intruder height z(t) [cm]", title=f"{form} C(ν)",
           xlim=(0, panel["t"].max()), ylim=(0, None))
    overlay_cooke(ax, snakemake.input.points, t_max=panel["t"].max())  # Cooke et al.'s heights, or a note
    ax.legend(loc="upper left")
fig.suptitle("Intruder height (Fig. 4):\n" + label_scene(scene, ["D", "e", "nu", "N", "r0_ratio", "r_F", "rho", "T0", "g"]))
save(fig, table, snakemake)
