"""figures/stability_map: each method's status for Delta T on the (phi, 1 - e) grid, per D and field."""

import numpy as np
import pandas as pd
from matplotlib.colors import ListedColormap
from matplotlib.patches import Patch

from common.plotting import save, start_figure
from common.tables import log_to, read_csv

log_to(snakemake)
table = pd.concat([read_csv(path) for path in snakemake.input.data], ignore_index=True)
STATUS = {"ok": 0, "inaccurate": 1, "failed": 2}
COLORS = ["#4daf4a", "#ffb000", "#d62728"]
methods = list(snakemake.params.methods)
panels = list(dict.fromkeys(zip(table["D"], table["field"])))


def edges(centres):
    """Cell edges in log space around logarithmically spaced centres."""
    c = np.log10(np.asarray(centres))
    mid = (c[1:] + c[:-1]) / 2
    return 10 ** np.concatenate([[c[0] - (mid[0] - c[0])], mid, [c[-1] + (c[-1] - mid[-1])]])


fig, axes = start_figure(snakemake, nrows=len(methods), ncols=len(panels), squeeze=False,
                         figsize=(3.0 * len(panels), 2.3 * len(methods) + 0.8), sharex=True, sharey=True)
for i, method in enumerate(methods):
    for j, (D, field) in enumerate(panels):
        ax = axes[i, j]
        rows = table[(table["method"] == method) & (table["D"] == D) & (table["field"] == field)]
        grid = rows.pivot(index="one_minus_e", columns="phi", values="status").sort_index().sort_index(axis=1)
        codes = grid.replace(STATUS).to_numpy(float)
        ax.pcolormesh(edges(grid.columns), edges(grid.index), codes, cmap=ListedColormap(COLORS),
                      vmin=-0.5, vmax=2.5, edgecolors="white", linewidth=0.5)
        ax.set(xscale="log", yscale="log")
        ax.grid(False)
        counts = rows["status"].value_counts()
        ax.set_title(f"{method}, D = {D}, {field}\n" + ", ".join(f"{counts.get(s, 0)} {s}" for s in STATUS),
                     fontsize=7.5)
        if i == len(methods) - 1:
            ax.set_xlabel(r"$\phi = r_I / r_F$")
        if j == 0:
            ax.set_ylabel(r"$1 - e$")
scene = table.iloc[0]
fig.legend(handles=[Patch(color=c, label=s) for s, c in zip(STATUS, COLORS)], loc="outside lower center", ncols=3,
           fontsize=9)
settings = "; ".join(f"{m}: " + (", ".join(f"{k}={v}" for k, v in o.items()) or "-")
                     for m, o in snakemake.params.methods.items() if o)
fig.suptitle(rf"Stability of $\Delta T = T_1(0) - T_2(0)$: ok = relative error $\leq$ {snakemake.params.ok_rtol:g} "
             rf"vs 50-digit mpmath (or the correctly signed 0 beyond float64's range)" "\n"
             rf"Fig. 3 scene, N = {scene['N']:g}, $\nu$ = {scene['nu']:g}, $r_0 = {scene['r0_ratio']:g} r_I$; {settings}",
             fontsize=9)
first = ["method", "field", "D", "e", "phi", "status", "rel_error"]
table = table.sort_values(["method", "field", "D", "one_minus_e", "phi"], kind="stable")
save(fig, table[first + [c for c in table if c not in first]], snakemake)
