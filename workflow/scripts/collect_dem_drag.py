"""The drag's tables: the committed runs the sweep still asks for, and every new run's summary,
U in windows and autocorrelation, one table each, in the sweep's order."""

from common.dem.scene import collect_tables, write_table

snakemake = globals()["snakemake"]
names = ("runs", "relaxation", "correlations")
tables = collect_tables(names, {n: getattr(snakemake.input, n) for n in names}, snakemake.input.committed,
                        snakemake.params.keep, snakemake.params.order)
for name, table in tables.items():
    write_table(table, getattr(snakemake.output, name))
