"""Settling velocity u_s [cm/s] per scene, field and expansion (Fig. 5)."""

from brazilnut import settling_velocity

from common.tables import evaluate, grid, log_to, write_csv

log_to(snakemake)
options = snakemake.params.options
rows = grid(snakemake.params.scene, field=options["field"], expansion=options["expansion"])


def u_s(scene, rows, field, expansion):
    return settling_velocity(scene, field=field, expansion=expansion)


write_csv(evaluate(rows, u_s, ["u_s"]), snakemake.output[0])
