"""Rise velocity u(t) [cm/s] per scene, field, expansion and time t [s] (Fig. 3)."""

from brazilnut import rise_velocity

from common.tables import evaluate, grid, log_to, write_csv

log_to(snakemake)
options = snakemake.params.options
rows = grid(snakemake.params.scene, field=options["field"], expansion=options["expansion"], t=options["t"])


def velocity(scene, rows, field, expansion):
    return rise_velocity(scene, rows["t"].to_numpy(), field=field, expansion=expansion)


write_csv(evaluate(rows, velocity, ["u"]), snakemake.output[0])
