"""Apparent threshold phi against observation time (figures/observation_threshold, Sec. V).

Each row: the observation time, detection height, variant, the apparent threshold and its
flags, and the full scene with phi = phi_apparent (so z(observation_s) = detection_cm can be
recomputed from the row; phi is nan where no phi of the search interval reaches it).
"""

import numpy as np

from brazilnut import Scene
from brazilnut.threshold import apparent_threshold

from common.tables import log_to, write_csv, detection_heights, log_range, scalar_scene, tidy

log_to(snakemake)
block = snakemake.params.block
phi = block["scene"]["phi"]  # the search interval {start: 1, stop: phi_max, num: n_scan}
base = scalar_scene(block["scene"], phi=1.0)
times = np.union1d(log_range(block["observation_s"]), [float(block["duran_observation_s"])])
heights = detection_heights(block["detection"], base["r_F"])
h = np.array([cm for _, cm in heights])

rows = []
for field in block["field"]:
    for expansion in block["expansion"]:
        res = apparent_threshold(Scene(**base), times[:, None], h[None, :], field, expansion,
                                 phi_max=float(phi["stop"]), n_scan=int(phi["num"]))
        for i, t in enumerate(times):
            for j, (label, cm) in enumerate(heights):
                rows.append({**base, "phi": res.phi[i, j], "field": field, "expansion": expansion,
                             "observation_s": t, "detection": label, "detection_cm": cm,
                             "phi_apparent": res.phi[i, j], "bounded": bool(res.bounded[i, j]),
                             "found": bool(res.found[i, j]), "phi_search_max": float(phi["stop"]),
                             "n_scan": int(phi["num"])})
write_csv(tidy(rows), snakemake.output[0])
