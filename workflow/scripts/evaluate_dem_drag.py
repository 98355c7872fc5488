"""The drag models at every point of the committed drag sweep (common/confront/drag.py): the point
table with its models, the r0 -> infinity limits and each phi series' exponents."""

import pandas as pd

from common.confront.drag import evaluate
from common.tables import log_to, write_csv

log_to(snakemake)
runs = pd.read_csv(snakemake.input.runs)
table = evaluate(runs, float(snakemake.params.se))
if table.empty:
    raise SystemExit(f"{snakemake.input.runs}: no point with a run")
write_csv(table, snakemake.output.table)
