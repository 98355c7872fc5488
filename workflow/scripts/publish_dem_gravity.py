"""Publish the bed's sweep into data/dem/gravity/, what the tables and figures are drawn from."""

from pathlib import Path

from common.dem.gravity import TABLES, publish

snakemake = globals()["snakemake"]
i = snakemake.input
publish({name: getattr(i, name) for name in TABLES}, i.inputs, i.starts, i.trajectories, "data/dem/gravity")
Path(snakemake.log[0]).write_text(f"published {len(i.inputs)} new runs into data/dem/gravity/\n")
