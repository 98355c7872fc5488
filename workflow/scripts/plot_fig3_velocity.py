"""Fig. 3: rise velocity u(t), one panel per form of C(nu), one colour per phi."""

from _common import label_scene, log_to, read_csv, save, start_figure, with_scene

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
            ax.plot(curve["t"] * 1e3, curve["u"], color=f"C{i}", linestyle=field_style.get(field, ":"),
                    label=f"φ = {phi:g}" + (f", {field}" if panel["field"].nunique() > 1 else ""))
    ax.set(xlabel="time t [ms]", ylabel="rise velocity u(t) [cm/s]", title=f"{form} C(ν)",
           xlim=(0, panel["t"].max() * 1e3), ylim=(0, None))
    ax.legend(loc="lower right", bbox_to_anchor=(1.0, 0.07))
fig.suptitle("Intruder rise velocity (Fig. 3):\n" + label_scene(scene, ["D", "e", "nu", "N", "r0_ratio", "r_F", "rho", "T0", "g"]))
save(fig, table, snakemake)
