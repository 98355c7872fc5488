# Scenes of every figure: Trujillo & Herrmann, Physica A 330 (2003) 519
# (shared/paper/trujillo-herrmann-2003.tex; figure captions at its \label{fig1}..{fig5}).
#
# One block per figure, named after the figure (its outputs are figures/<name>.png|pdf|csv).
#   quantity: what the evaluation job computes (a rule of workflow/rules/evaluate.smk).
#   scene:    all ten Scene keys, CGS units, no defaults:
#               D (2 or 3), e, nu, phi = r_I/r_F, N, r0_ratio = r0/r_I,
#               r_F [cm], rho [g/cm^3], T0 [erg], g [cm/s^2].
#             Any key may be a list: the figure evaluates every combination.
#             phi may also be a range {start, stop, num} (num evenly spaced values, ends included).
#   field:     temperature field, linearised (the paper's Eq. (eqw)) and/or exact (U = T^{3/2}).
#   expansion: C(nu) of Appendix B, printed and/or corrected (from the equation of state).
# YAML reads 30e6 as text: write floats with a dot and a signed exponent, 30.0e+6.
# Override with --configfile my.yaml (merged over this file) or, for single values,
#   --config 'fig4_height={scene: {g: 200.0}}'.

fig1_profiles:
  quantity: profiles
  scene:                 # Fig. 3 caption (the Fig. 1 caption is a schematic without values)
    D: 2
    e: 0.83
    nu: 0.34
    phi: [2.0, 4.0, 8.0] # a few intruder sizes
    N: 5000.0
    r0_ratio: 2.0        # r0 = 2 r_I
    r_F: 0.1             # cm
    rho: 2.7             # g/cm^3, aluminium
    T0: 30.0e+6          # erg
    g: 100.0             # cm/s^2 (T1, T2 do not depend on it; kept for the full scene)
  field: [linearised, exact]
  r_points: 201          # points per profile, evenly spaced on 0 <= r <= r0

fig2_tau:
  quantity: tau
  scene:                 # The Fig. 2 caption gives no parameters: Fig. 3 caption values, e swept
    D: [2, 3]            # one panel per dimension
    e: [0.5, 0.7, 0.83, 0.9, 0.99]  # "nearly constant and very close to unity when e = 0.99"
    nu: 0.34
    phi: {start: 1.0, stop: 16.0, num: 151}
    N: 5000.0
    r0_ratio: 2.0
    r_F: 0.1             # tau does not depend on r_F, rho, T0 or g (the tau job never sees them)
    rho: 2.7
    T0: 30.0e+6
    g: 100.0
  field: [linearised, exact]

fig3_velocity:
  quantity: velocity
  scene:                 # Fig. 3 caption: aluminium, r_F = 0.1 cm, e = 0.83, nu = 0.34,
    D: 2                 #   N = 5e3, g = 100 cm/s^2, r0 = 2 r_I, T0 = 30e6 erg; D = 2 as the experiments
    e: 0.83
    nu: 0.34
    phi: [2.0, 4.0, 6.0, 8.0]
    N: 5000.0
    r0_ratio: 2.0
    r_F: 0.1
    rho: 2.7
    T0: 30.0e+6
    g: 100.0
  field: [linearised]
  expansion: [printed, corrected]
  t: {start: 0.0, stop: 1.0e-3, num: 201}  # s; about 5 relaxation times t0 phi of the largest phi

fig4_height:
  quantity: height
  scene:                 # Fig. 4 caption: the same parameters as Fig. 3
    D: 2
    e: 0.83
    nu: 0.34
    phi: [2.0, 4.0, 6.0, 8.0]
    N: 5000.0
    r0_ratio: 2.0
    r_F: 0.1
    rho: 2.7
    T0: 30.0e+6
    g: 100.0
  field: [linearised]
  expansion: [printed, corrected]
  t: {start: 0.0, stop: 120.0, num: 241}   # s; Sec. V argues from phi = 2 "after one minute"

fig5_settling:
  quantity: settling
  scene:                 # Fig. 5 caption: aluminium, r_F = 0.75 cm, e = 0.85, nu = 0.25,
    D: 2                 #   N = 5e3, g = 100 cm/s^2, r0 = 2 r_I, T0 = 126e6 erg
    e: 0.85
    nu: 0.25
    phi: {start: 1.0, stop: 16.0, num: 151}
    N: 5000.0
    r0_ratio: 2.0
    r_F: 0.75
    rho: 2.7
    T0: 126.0e+6
    g: 100.0
  field: [linearised]
  expansion: [printed, corrected]
  phi_c: 3.3             # Duran et al.'s size threshold, marked on the plot (Sec. V)
