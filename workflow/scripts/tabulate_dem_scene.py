"""figures/dem_scene_summary.md: the tables docs/dem-scene.md shows, written from the run's CSVs
(figures/dem_scene.csv, data/dem/scene/runs.csv), never by hand. Every number is printed to
4 significant digits from one cell of those CSVs (tests/dem/test_scene_tables.py checks it)."""

from pathlib import Path

import numpy as np
import pandas as pd

from common.tables import log_to, read_csv

DIGITS = 4


def g(x) -> str:
    return "—" if not np.isfinite(x) else f"{x:.{DIGITS}g}"


def markdown(frame: pd.DataFrame) -> list[str]:
    head = "| " + " | ".join(frame.columns) + " |"
    rule = "|" + "---|" * len(frame.columns)
    body = ["| " + " | ".join(g(v) if isinstance(v, (float, np.floating)) else str(v) for v in row) + " |"
            for row in frame.itertuples(index=False)]
    return [head, rule, *body]


log_to(snakemake)
table = read_csv(snakemake.input.data)
runs = read_csv(snakemake.input.runs)
exact = table[(table["field"] == "exact") & (table["expansion"] == "corrected")]
lin = table[(table["field"] == "linearised") & (table["expansion"] == "corrected")].set_index(
    ["D", "nu_set", "e", "phi", "variant"])
printed = table[(table["field"] == "exact") & (table["expansion"] == "printed")].set_index(
    ["D", "nu_set", "e", "phi", "variant"])
rows = []
for _, r in exact.sort_values(["D", "nu_set", "variant", "e", "phi"]).iterrows():
    key = (r["D"], r["nu_set"], r["e"], r["phi"], r["variant"])
    rows.append({"D": int(r["D"]), "nu_set": r["nu_set"], "e": r["e"], "phi": r["phi"], "variant": r["variant"],
                 "seeds": f"{int(r['seeds_case1'])}+{int(r['seeds_case2'])}", "nu_r0": r["nu"],
                 "shell_ratio_dem": r["shell_ratio_dem"], "shell_ratio_err": r["shell_ratio_err"],
                 "model_exact": r["shell_ratio_model"], "model_linearised": lin.loc[key, "shell_ratio_model"],
                 "model_N_region": r["shell_ratio_model_N_region"], "model_N5000": r["shell_ratio_model_N5000"],
                 "deficit_dem": r["deficit_dem"], "deficit_err": r["deficit_err"],
                 "alpha_dT_corrected": r["alpha_dT_model"], "alpha_dT_printed": printed.loc[key, "alpha_dT_model"],
                 "T_intruder_over_T_r0": r["T_intruder_over_T_r0"], "lambda_F_fit": r["lambda_F_fit"],
                 "lambda_F_model": r["lambda_F_model"]})
points = pd.DataFrame(rows)
runs = runs.assign(us_per_grain_step=1e6 * runs["wall_s"] / runs["grain_steps"],
                   measure_fraction=runs["measure_s"] / runs["wall_s"])
cost = (runs.groupby(["D", "phi", "variant"], sort=True)
        .agg(runs=("run", "size"), grains=("n_grains", "mean"), engine_s=("wall_s", "sum"),
             us_per_grain_step=("us_per_grain_step", "mean"), measure_fraction_max=("measure_fraction", "max"))
        .reset_index())
cost["D"] = cost["D"].astype(int)
cost["runs"] = cost["runs"].astype(int)
total = {"runs": len(runs), "engine_s": float(runs["wall_s"].sum()),
         "us": float(1e6 * runs["wall_s"].sum() / runs["grain_steps"].sum()),
         "measure": float(runs["measure_fraction"].max()),
         "drift": float(np.abs(runs["drift_sigma"]).max()), "drift2": float(np.mean(np.abs(runs["drift_sigma"]) > 2))}
lines = ["# The paper's scene in the DEM: generated tables", "",
         f"Written by rule `tabulate_dem_scene` from `{snakemake.input.data}` and `{snakemake.input.runs}`; "
         "do not edit. Shown in docs/dem-scene.md.", "",
         "## Points (exact field, corrected C unless named; DEM: seeds' mean and standard error)", "",
         "Shell ratio: <T>shell,1 / <T>shell,2 over r_I + r_F < r < r0. The model's with N = the box's grains, "
         "and (model_N_region, model_N5000) with N = n V(r0) and the paper's N = 5000. Deficit: 1 − "
         "(ν_shell,1/ν_shell,2) / (the same at e = 1).", "",
         *markdown(points), "",
         "## Engine cost", "",
         f"{total['runs']} runs, {g(total['engine_s'])} s of engine time, {g(total['us'])} µs per grain-step "
         f"overall; the measurement costs at most {g(total['measure'])} of its run's engine time.", "",
         *markdown(cost), "",
         "## Relaxation", "",
         f"The two halves of each run's measurement differ by at most {g(total['drift'])} combined SE "
         f"(T_shell / T_r0); a fraction {g(total['drift2'])} of the runs beyond 2 SE.", ""]
Path(snakemake.output[0]).write_text("\n".join(lines), encoding="utf-8")
