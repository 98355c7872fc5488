"""tau = T1(0)/T2(0) per scene and field (Fig. 2); the scene has only the keys tau depends on."""

from brazilnut import temperature_ratio

from common.tables import evaluate, grid, log_to, write_csv

log_to(snakemake)
rows = grid(snakemake.params.scene, field=snakemake.params.options["field"])
table = evaluate(rows, lambda scene, rows, field: temperature_ratio(scene, field=field), ["tau"])
write_csv(table, snakemake.output[0])
