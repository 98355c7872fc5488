"""Fig. 2: tau = T1(0)/T2(0) against phi, one panel per dimension, one colour per e."""

from common.plotting import label_scene, log_axis, save, start_figure
from common.tables import log_to, read_csv, with_scene

log_to(snakemake)
scene = snakemake.params.scene
table = with_scene(read_csv(snakemake.input.data), scene)
dims = table["D"].unique()
fig, axes = start_figure(snakemake, layout="fixed", ncols=len(dims), squeeze=False)
field_style = {"linearised": "-", "exact": "--"}

for ax, D in zip(axes[0], dims):
    panel = table[table["D"] == D]
    for i, (e, by_e) in enumerate(panel.groupby("e", sort=False)):
        for field, curve in by_e.groupby("field", sort=False):
            ax.plot(curve["phi"], curve["tau"], color=f"C{i}", linestyle=field_style.get(field, ":"),
                    label=f"e = {e:g}, {field}")
    ax.axhline(1.0, color="0.4", linewidth=0.8)
    ax.set(yscale="log", xlabel=r"size ratio φ = $r_I / r_F$", ylabel="τ = T₁(0) / T₂(0)",
           title=f"D = {D}", xlim=(panel["phi"].min(), panel["phi"].max()))
    log_axis(ax.yaxis, powers=False)
axes[0, 0].legend(ncols=2, loc="upper left")
fig.suptitle("Non-equipartition τ (Fig. 2); its caption gives no parameters, these are Fig. 3's:" + "\n"
             + label_scene(scene, ["nu", "N", "r0_ratio", "r_F", "rho", "T0", "g"]))
save(fig, table, snakemake)
