"""Linearised against exact temperature field over (phi, e), D = 2 and 3 (figures/model_error).

rel_diff = tau_linearised / tau_exact - 1; u_s_rel_diff the same for u_s (which is
alpha Delta T g tau_r: alpha and tau_r are the same in both fields, so u_s_rel_diff is the
relative difference of Delta T and does not depend on the form of C(nu); the u_s columns
use the expansion of the row).
"""

from brazilnut import settling_velocity, temperature_ratio

from common.tables import evaluate, grid, log_to, write_csv, tidy

log_to(snakemake)
block = snakemake.params.block
rows = grid(block["scene"], expansion=block["expansion"])


def both_fields(scene, rows, expansion):
    tau_l, tau_e = temperature_ratio(scene, "linearised"), temperature_ratio(scene, "exact")
    u_l = settling_velocity(scene, "linearised", expansion)
    u_e = settling_velocity(scene, "exact", expansion)
    return tau_l, tau_e, tau_l / tau_e - 1.0, u_l, u_e, u_l / u_e - 1.0


names = ["tau_linearised", "tau_exact", "rel_diff", "u_s_linearised", "u_s_exact", "u_s_rel_diff"]
write_csv(tidy(evaluate(rows, both_fields, names)), snakemake.output[0])
