"""figures/sensitivity: u_s against phi, r0_ratio varied at the scene's N, then N at its r0_ratio."""

from common.plotting import label_scene, number, save, start_figure
from common.tables import log_to, read_csv, tidy

log_to(snakemake)
table = tidy(read_csv(snakemake.input.data))
scene = snakemake.params.scene
varied = list(dict.fromkeys(table["varied"]))
fig, axes = start_figure(snakemake, ncols=len(varied), sharey=True, figsize=(11.0, 5.5), squeeze=False)
styles = {"printed": "-", "corrected": "--"}
symbol = {"r0_ratio": r"$r_0/r_I$", "N": "$N$"}
fixed = {"r0_ratio": "N", "N": "r0_ratio"}

for ax, key in zip(axes[0], varied):
    part = table[table["varied"] == key]
    for i, (value, by_value) in enumerate(part.groupby(key, sort=True)):
        for (field, form), curve in by_value.groupby(["field", "expansion"], sort=False):
            fits = curve["region_fits"].to_numpy(bool)
            ax.plot(curve["phi"], curve["u_s"].where(fits), color=f"C{i}", linestyle=styles.get(form, ":"),
                    label=f"{symbol[key]} = {number(value)}, {form} C($\\nu$)")
            if not fits.all():
                ax.plot(curve["phi"], curve["u_s"].where(~fits), color="0.6", linestyle=":")
    other = fixed[key]
    ax.set(yscale="log", xlabel=r"size ratio $\phi = r_I / r_F$",
           title=f"{symbol[key]} varied at {symbol[other]} = {number(scene[other])} ({part['field'].iloc[0]} field)")
    ax.legend(loc="best", fontsize=8, ncol=2)
axes[0][0].set_ylabel(r"settling velocity $u_s$ [cm/s]")
fig.suptitle("Sensitivity of $u_s$ to the paper's unmotivated choices $r_0 = 2 r_I$, $N = 5000$ (Fig. 5 parameters)\n"
             + label_scene(scene, ["D", "e", "nu", "r_F", "rho", "T0", "g"]), fontsize=10)
save(fig, table, snakemake)
