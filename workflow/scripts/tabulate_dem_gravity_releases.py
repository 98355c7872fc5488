"""figures/dem_gravity_releases.md: each release point of the bed under gravity, its u_s and where its
late z(t) ends against the steady <z_I>, from data/dem/gravity/releases.csv."""

from pathlib import Path

from common.dem.gravity_points import maybe
from common.markdown import document, fmt
from common.tables import log_to, read_csv

log_to(snakemake)
table = read_csv(snakemake.input.releases).drop_duplicates("run")
header = ["run", "drive", "φ", "s", "releases", "hold [d]", "steady ⟨z_I⟩ [d]", "late z [d]", "window from [s]",
          "window to [s]", "u_s [cm/s]"]
rows = [[r["run"], r["drive"], fmt(r["phi"], 3), fmt(r["s"], 3), int(r["releases"]), fmt(r["hold_d"], 3),
         maybe(r["z_steady_d"], r["z_steady_err_d"]), maybe(r["z_late_d"], r["z_late_err_d"]),
         maybe(r["window_lo_s"]), maybe(r["window_hi_s"]), maybe(r["u_s"], r["u_s_err"])] for _, r in table.iterrows()]
about = [f"Written by rule `tabulate_dem_gravity_releases` from `{snakemake.input.releases}`; do not edit "
         "(docs/dem-gravity.md).",
         "The intruder held at rest at the hold height while the bed warms up, released, carried back and released "
         "again: late z, the mean height over the last quarter of the release window; u_s, the slope of the mean "
         "z(t) over the window where it covers 20 % to 70 % of the way from the hold height to the steady <z_I> of "
         "the same point, its error by the jackknife over releases."]
Path(snakemake.output[0]).write_text(document("The bed under gravity in the DEM: the releases", about, header, rows),
                                     encoding="utf-8")
