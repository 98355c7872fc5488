"""Publish the drag's sweep into data/dem/drag/, what the figure dem_drag is drawn from."""

from pathlib import Path

from common.dem.drag import DATA, publish

snakemake = globals()["snakemake"]
i = snakemake.input
publish(i.runs, i.relaxation, i.correlations, i.inputs, i.starts, DATA)
Path(snakemake.log[0]).write_text(f"published {len(i.inputs)} runs into {DATA}/\n")
