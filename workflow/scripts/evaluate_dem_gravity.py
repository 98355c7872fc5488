"""The models of the intruder under gravity at every committed point of the bed under gravity
(common/confront/gravity.py): figures/dem_gravity.csv (one row per point), figures/dem_gravity_sstar.csv
(s* and the least model per (D, drive, phi, e)), and for the figure the models' F_c(z), P(z) in each
run's gas and their z(t) from each release's hold height."""

from pathlib import Path

from common.confront import gravity as cg
from common.tables import log_to, read_csv, write_csv

log_to(snakemake)
inp = snakemake.input
runs, profiles = read_csv(inp.runs), read_csv(inp.profiles)
releases, friction = read_csv(inp.releases), read_csv(inp.friction)
points, sstar = read_csv(inp.points), read_csv(inp.sstar)
k, margin = float(snakemake.params.analysis["se_criterion"]), float(snakemake.params.analysis["force_margin_d"])
table = cg.evaluate(runs, profiles, points, releases, friction, margin)
write_csv(table, snakemake.output.table)
write_csv(cg.least_models(table, cg.thresholds(runs, profiles, table, sstar), k), snakemake.output.sstar)
trajectories = {Path(p).stem: read_csv(p) for p in inp.trajectories}
write_csv(cg.forces_table(runs, profiles, trajectories), snakemake.output.forces)
write_csv(cg.release_curves_table(runs, profiles, releases, friction), snakemake.output.releases)
