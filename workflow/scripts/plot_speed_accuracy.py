"""figures/speed_accuracy: seconds per scene against worst relative error, tau and z, Pareto front marked."""

import numpy as np

from common.plotting import save, start_figure
from common.tables import log_to, read_csv

log_to(snakemake)
table = read_csv(snakemake.input.data)
EPS_FLOOR = 1e-17  # a relative error of exactly 0 is drawn here (log axes)


def pareto(rows):
    """True where no other point is both at least as fast and at least as accurate (and better in one)."""
    s, r = rows["seconds"].to_numpy(), rows["rel_error"].to_numpy()
    return np.array([not np.any((s <= s[i]) & (r <= r[i]) & ((s < s[i]) | (r < r[i]))) for i in range(len(rows))])


table["pareto"] = False
for quantity, rows in table.groupby("quantity", sort=False):
    table.loc[rows.index, "pareto"] = pareto(rows)

fig, axes = start_figure(snakemake, ncols=2, squeeze=False, figsize=(12.0, 6.5))
markers = "osD^vP*Xh<>"
methods = list(dict.fromkeys(table["method"]))
palette = ["#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22",
           "#17becf"]  # one colour per method (the style's cycle has 8)
style = {m: (palette[i % len(palette)], markers[i % len(markers)]) for i, m in enumerate(methods)}
titles = {"tau": r"$\tau = T_1(0)/T_2(0)$", "z": r"intruder height $z(t)$"}
for ax, (quantity, rows) in zip(axes[0], table.groupby("quantity", sort=False)):
    y = rows["rel_error"].clip(lower=EPS_FLOOR)
    for method, group in rows.groupby("method", sort=False):
        color, marker = style[method]
        gy = y[group.index]
        ax.plot(group["seconds"], gy, marker=marker, color=color, linestyle="-", linewidth=0.8,
                markersize=6, label=method)
        for (_, r), yy in zip(group.iterrows(), gy):
            if r["setting"] != "-":
                ax.annotate(r["setting"], (r["seconds"], yy), textcoords="offset points", xytext=(4, 3),
                            fontsize=6.5, color=color)
    front = rows[rows["pareto"]].sort_values("seconds")
    ax.step(front["seconds"], y[front.index], where="post", color="k", linestyle="--", linewidth=1.0, zorder=0)
    ax.scatter(front["seconds"], y[front.index], s=160, facecolors="none", edgecolors="k", linewidths=1.0,
               zorder=3, label="Pareto front (circled)")
    ax.axhline(1e-6, color="0.5", linewidth=0.8, linestyle=":")
    ax.text(ax.get_xlim()[0], 1e-6, " 1e-6", va="bottom", fontsize=7, color="0.4")
    ax.set(xscale="log", yscale="log", xlabel="seconds per scene (median of repeats)",
           ylabel="worst relative error vs 50-digit mpmath", title=titles.get(quantity, quantity))
    ax.legend(fontsize=7.5, loc="upper center", bbox_to_anchor=(0.5, -0.13), ncols=4)
fig.suptitle("Speed against accuracy over the paper's range (D = 2, 3; e = 0.5 to 0.99; phi = 1.5 to 16; "
             "both fields); timings vary by machine", fontsize=10)
first = ["quantity", "method", "setting", "seconds", "rel_error", "pareto"]
save(fig, table[first + [c for c in table if c not in first]], snakemake)
