"""Intruder height z(t) [cm] per scene, field, expansion and time t [s] (Fig. 4)."""

from brazilnut import height

from common.tables import evaluate, grid, log_to, write_csv

log_to(snakemake)
options = snakemake.params.options
rows = grid(snakemake.params.scene, field=options["field"], expansion=options["expansion"], t=options["t"])


def z(scene, rows, field, expansion):
    return height(scene, rows["t"].to_numpy(), field=field, expansion=expansion)


write_csv(evaluate(rows, z, ["z"]), snakemake.output[0])
