"""figures/model_error: |linearised / exact - 1| of tau and u_s over (phi, e), 1 % and 10 % contours."""

import numpy as np
from matplotlib.colors import LogNorm

from common.plotting import label_scene, save, start_figure
from common.tables import log_to, read_csv, tidy

log_to(snakemake)
table = tidy(read_csv(snakemake.input.data))
scene = snakemake.params.scene
levels = snakemake.params.contours
dims = sorted(table["D"].unique())
fig, axes = start_figure(snakemake, nrows=len(dims), ncols=2, sharex=True, sharey=True, figsize=(11.0, 4.2 * len(dims)),
                         squeeze=False)
norm = LogNorm(1e-5, 10.0)
for row, D in zip(axes, dims):
    part = table[table["D"] == D]
    phi = np.sort(part["phi"].unique())
    e = np.sort(part["e"].unique())
    for ax, column, what in zip(row, ["rel_diff", "u_s_rel_diff"], [r"$\tau$", r"$u_s$ (= of $\Delta T$)"]):
        grid = part.pivot_table(index="e", columns="phi", values=column).reindex(index=e, columns=phi)
        err = np.abs(grid.to_numpy()).clip(1e-5, 10.0)
        mesh = ax.pcolormesh(phi, e, err, norm=norm, cmap="viridis", shading="nearest", rasterized=True)
        lines = ax.contour(phi, e, err, levels=levels, colors=["w", "k"][: len(levels)] if len(levels) <= 2 else "k",
                           linewidths=1.2)
        ax.clabel(lines, fmt={lv: f"{100 * lv:g} %" for lv in levels}, fontsize=8)
        ax.set_title(f"D = {D}: |linearised / exact $-$ 1| of {what}")
        fig.colorbar(mesh, ax=ax, label="relative difference")
    row[0].set_ylabel("restitution coefficient $e$")
for ax in axes[-1]:
    ax.set_xlabel(r"size ratio $\phi = r_I / r_F$")
fig.suptitle("Error of the linearisation Eq. (eqw) against the exact field $U = T^{3/2}$\n"
             + label_scene(scene, ["nu", "N", "r0_ratio", "r_F", "rho", "T0", "g"]), fontsize=10)
save(fig, table, snakemake)
