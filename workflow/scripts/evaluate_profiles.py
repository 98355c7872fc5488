"""T1(r) and T2(r) [erg] on r_points evenly spaced radii 0 <= r <= r0, per scene and field."""

from brazilnut import temperature_profiles

from common.tables import evaluate, grid, log_to, write_csv

log_to(snakemake)
options = snakemake.params.options
rows = grid(snakemake.params.scene, field=options["field"], x={"start": 0.0, "stop": 1.0, "num": options["r_points"]})


def profiles(scene, rows, field):
    r = rows["x"].to_numpy() * scene.r0
    return (r, *temperature_profiles(scene, r, field=field))


table = evaluate(rows, profiles, ["r", "T1", "T2"]).drop(columns="x")
write_csv(table, snakemake.output[0])
