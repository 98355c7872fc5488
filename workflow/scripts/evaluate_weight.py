"""u_s against phi with the intruder's weight omitted (as printed) and included, phi_w of each
curve, and z(t) with the weight at one scene (figures/weight; docs/errata.md, (Eqmov)).

One row per point: column `curve` is "settling" (u_s at the row's phi; t and z empty) or
"height" (z at time t, and the u_s it tends to). phi_w is the curve's: the smallest phi of its
range with alpha Delta T = 1 - nu (brazilnut.threshold.weight_threshold), on every row of a
weight-included curve, empty where the curve has no such crossing and on weight-omitted
curves (without the weight nothing changes sign). Height rows carry the phi_w of their
scene's u_s curve.
"""

import numpy as np

from brazilnut import Scene, height, settling_velocity
from brazilnut.threshold import weight_threshold

from common.tables import log_to, scalar_scene, tidy, values, write_csv

log_to(snakemake)
block = snakemake.params.block
nan = float("nan")
rows, phi_w = [], {}
for name, spec in block["scenes"].items():
    phis = np.array(values(spec["phi"]), dtype=float)
    base = scalar_scene(spec, phi=1.0)
    scene = Scene(**{**base, "phi": phis})
    for field in block["field"]:
        for expansion in block["expansion"]:
            w = weight_threshold(Scene(**base), field, expansion, float(phis.min()), float(phis.max()))
            phi_w[name, field, expansion] = w.phi if w.found and not w.bounded else nan
            for weight in block["weight"]:
                u_s = np.broadcast_to(settling_velocity(scene, field, expansion, weight), phis.shape)
                rows += [{**base, "phi": p, "field": field, "expansion": expansion, "weight": weight,
                          "scene_name": name, "curve": "settling", "t": nan, "u_s": u, "z": nan,
                          "phi_w": phi_w[name, field, expansion] if weight == "included" else nan}
                         for p, u in zip(phis, u_s)]

h = block["height"]
t = np.array(values(h["t"]), dtype=float)
base = scalar_scene(block["scenes"][h["scene"]], phi=1.0)
for phi in h["phi"]:
    scene = Scene(**{**base, "phi": float(phi)})
    for field in block["field"]:
        for expansion in block["expansion"]:
            u_s = float(settling_velocity(scene, field, expansion, "included"))
            z = height(scene, t, field, expansion, "included")
            rows += [{**base, "phi": float(phi), "field": field, "expansion": expansion, "weight": "included",
                      "scene_name": h["scene"], "curve": "height", "t": ti, "u_s": u_s, "z": zi,
                      "phi_w": phi_w[h["scene"], field, expansion]} for ti, zi in zip(t, z)]
write_csv(tidy(rows), snakemake.output[0])
