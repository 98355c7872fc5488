"""u_s against phi with r0_ratio, then N, varied one at a time (figures/sensitivity).

The paper fixes r0 = 2 r_I and N = 5000 without a physical reason; each row varies one of
them (column `varied`) and keeps the other at the scene's value. `alpha_DeltaT` and
`region_fits` (the region of Fig. 1, Omega_D r0^D / D, inside the bed volume V = N / n) are
kept for the claims table's consistency flags.
"""

import numpy as np

from brazilnut import Scene, settling_velocity
from brazilnut.motion import density_contrast

from common.tables import log_to, values, write_csv, scalar_scene, tidy

log_to(snakemake)
block = snakemake.params.block
phis = np.array(values(block["scene"]["phi"]), dtype=float)
base = scalar_scene(block["scene"], phi=1.0)

rows = []
for varied, choices in block["vary"].items():
    for value in choices:
        scene = Scene(**{**base, varied: float(value), "phi": phis})
        fits = scene.region_volume <= scene.V
        for field in block["field"]:
            for expansion in block["expansion"]:
                u_s = settling_velocity(scene, field, expansion)
                a_dT = density_contrast(scene, field, expansion)
                for k, phi in enumerate(phis):
                    rows.append({**base, varied: float(value), "phi": phi, "field": field,
                                 "expansion": expansion, "varied": varied, "u_s": u_s[k],
                                 "alpha_DeltaT": a_dT[k], "region_fits": bool(fits[k])})
write_csv(tidy(rows), snakemake.output[0])
