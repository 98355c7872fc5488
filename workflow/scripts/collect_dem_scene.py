"""Every scene run's summary row into one table, its profiles and relaxation into two more."""

import pandas as pd

from common.dem_scene_data import write_table

snakemake = globals()["snakemake"]
for name in ("runs", "profiles", "relaxation"):
    parts = [pd.read_csv(p) for p in getattr(snakemake.input, name)]
    write_table(pd.concat(parts, ignore_index=True), getattr(snakemake.output, name))
