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

# Evidence (docs/evidence.md; workflow/rules/evidence.smk): the threshold argument, sensitivity,
# model error and the claims table figures/claims.md. Experimental data (fixed files, not
# parameters): data/README.md; Fig. 4 and Fig. 5 overlay their points when they have rows.
evidence:
  observation_threshold:
    scene:                 # Fig. 5 caption: aluminium, r_F = 0.75 cm, e = 0.85, nu = 0.25,
      D: 2                 #   N = 5e3, g = 100 cm/s^2, r0 = 2 r_I, T0 = 126e6 erg (the scene of
      e: 0.85              #   Duran et al.'s comparison); D = 2 as the experiment
      nu: 0.25
      phi: {start: 1.0, stop: 20.0, num: 256}  # searched interval: phi >= 1 (an intruder is at
      N: 5000.0                                #   least a grain) up to stop; num log-spaced scan points
      r0_ratio: 2.0        # r0 = 2 r_I
      r_F: 0.75            # cm
      rho: 2.7             # g/cm^3, aluminium
      T0: 126.0e+6         # erg
      g: 100.0             # cm/s^2
    field: [linearised, exact]
    expansion: [printed, corrected]
    observation_s: {start: 60.0, stop: 36000.0, num: 61}  # s, log-spaced: 1 minute to 10 hours
    detection:             # assumed: the paper does not say how large a rise Duran et al. could see
      cm: [1.0]
      grain_diameters: [1.0]   # one grain diameter = 2 r_F
    phi_c: 3.3             # Duran et al.'s threshold (Sec. V; data/duran1994_facts.yaml)
    duran_observation_s: 3600.0  # "not ... any upward motion after one hour" (Sec. V); added to the times

  sensitivity:
    scene:                 # Fig. 5 caption (as above); r0_ratio and N are the values the other
      D: 2                 #   sweep holds fixed
      e: 0.85
      nu: 0.25
      phi: {start: 1.0, stop: 16.0, num: 151}
      N: 5000.0            # the paper's N = 5e3
      r0_ratio: 2.0        # the paper's r0 = 2 r_I
      r_F: 0.75
      rho: 2.7
      T0: 126.0e+6
      g: 100.0
    vary:                  # one at a time: r0_ratio at the scene's N, then N at its r0_ratio
      r0_ratio: [1.5, 2.0, 3.0, 5.0]
      N: [1000.0, 5000.0, 20000.0, 100000.0]
    field: [linearised]
    expansion: [printed, corrected]

  model_error:
    scene:                 # Fig. 3 caption values (those of fig2_tau), e and phi swept, both D
      D: [2, 3]
      e: {start: 0.3, stop: 0.99, num: 36}
      nu: 0.34
      phi: {start: 1.0, stop: 16.0, num: 61}
      N: 5000.0
      r0_ratio: 2.0
      r_F: 0.1
      rho: 2.7
      T0: 30.0e+6
      g: 100.0
    expansion: [printed]   # u_s_rel_diff does not depend on C(nu)
    contours: [0.01, 0.1]  # 1 % and 10 %

  weight:                  # the intruder's weight and the fluid's Archimedes force, left out of (Eqmov)
    scenes:                #   (docs/errata.md; docs/weight.md): u_s against phi at each scene, weight
      fig5_2d:             #   omitted (as printed) and included, and phi_w of each curve (searched on its phi)
        D: 2               # Fig. 5 caption (Duran et al.'s comparison), as fig5_settling
        e: 0.85
        nu: 0.25
        phi: {start: 1.0, stop: 16.0, num: 151}
        N: 5000.0
        r0_ratio: 2.0
        r_F: 0.75
        rho: 2.7
        T0: 126.0e+6
        g: 100.0
      fig3_2d:             # Fig. 3 caption (and Fig. 4's: the same parameters), D = 2
        D: 2
        e: 0.83
        nu: 0.34
        phi: {start: 1.0, stop: 16.0, num: 151}
        N: 5000.0
        r0_ratio: 2.0
        r_F: 0.1
        rho: 2.7
        T0: 30.0e+6
        g: 100.0
      fig3_3d:             # Fig. 3 caption in D = 3 (printed C = corrected C there)
        D: 3
        e: 0.83
        nu: 0.34
        phi: {start: 1.0, stop: 16.0, num: 151}
        N: 5000.0
        r0_ratio: 2.0
        r_F: 0.1
        rho: 2.7
        T0: 30.0e+6
        g: 100.0
    field: [linearised]
    expansion: [printed, corrected]
    weight: [omitted, included]
    height:                # z(t) with the weight included, at one of the scenes above
      scene: fig3_2d       # Fig. 4's scene
      phi: [2.0, 4.0, 8.0]
      t: {start: 0.0, stop: 120.0, num: 241}   # s; Fig. 4's times

  claims:                  # thresholds of the verdicts (each printed in the table with its criterion)
    near_unity: 0.05                 # "very close to unity": |tau - 1| <= 0.05
    elastic_limit_e: [0.9, 0.99, 0.999, 0.9999, 0.99999, 0.999999, 1.0]
    elastic_limit_tolerance: 1.0e-4  # tau - 1 at the last e < 1
    dilute_nu: 1.0e-8                # nu -> 0 of C(nu)
    dilute_tolerance: 1.0e-6
    linearisation_tolerance: 0.1     # |u_s lin / exact - 1| <= 10 %
    phi_peak_search_max: 60.0        # where u_s peaks, searched on 1 <= phi <= this
    order_of_magnitude_decades: 1.0  # |log10(z_model / z_measured)| (Cooke)
    fit_chi2_max: 2.0                # "fits well": chi^2 / n with error bars ...
    fit_rel_rms_max: 0.3             # ... or rms relative deviation without
    close_to_zero_grain_diameters: 1.0  # "very close to zero": z(60 s) < one grain diameter
    threshold_tolerance: 0.2         # apparent threshold at duran_observation_s within 20 % of phi_c
    alpha_dT_small: 0.1              # beyond this, the first order of Eq. (vol) is off
    sensitivity_phi: [4.0, 8.0, 16.0]  # phi at which the sensitivity summary compares u_s


# The model against the DEM (docs/dem-validation.md; workflow/rules/dem_validation.smk):
# the library at each DEM run's measured scene (T0 = T_far, nu = nu_far, N = grains of the bed,
# r0 = the shell the DEM measured in) and the claims table's section "Against the DEM". Needs the
# blocks dem: (the committed data/dem/) and evidence: (the claims table).
dem_validation:
  geometries: [2d, 2d_kn10, 2d_walls, 2d_dt_half, 2d_kn_double, 2d_kn_quad, 2d_kn30, 3d, 3d_kn10]
  band_sigma: 1.0          # the model's band: T0 and nu at the measured values +- this many errors
  detection_grain_diameters: 1.0  # "it rose": a climb of one grain diameter within the run
  phi_max: 20.0            # the model's apparent threshold is searched on 1 <= phi <= phi_max
  shape_reference_phi: 4.0 # D = 2: u_s(phi) / u_s(phi = 4), model and DEM alike
  se_criterion: 2.0        # the criteria's tolerance, in combined standard errors
  fit_chi2_max: 2.0        # "fits well": chi^2 / n over the variant's phi (as evidence.claims)
# Methods (docs/methods.md; workflow/rules/methods.smk): the scenes of the speed/accuracy chart and
# of the stability map. The methods' own settings (tolerances swept, repeats, work caps)
# are in methods.smk; the scenes are here and checked by the schema like every other.
methods:
  speed_accuracy:
    scene:                 # the paper's range: Fig. 3 caption values, both D, e over Fig. 2's
      D: [2, 3]            #   0.5 ... 0.99 and phi over 1.5 ... 16; the chart's worst error
      e: [0.5, 0.83, 0.99] #   is taken over these 18 scenes and both fields
      nu: 0.34
      phi: [1.5, 4.0, 16.0]
      N: 5000.0
      r0_ratio: 2.0
      r_F: 0.1
      rho: 2.7
      T0: 30.0e+6
      g: 100.0
    field: [linearised, exact]
  stability_map:
    scene:                 # Fig. 3 caption values with N = 1e6, so that lambda_I <
      D: [2, 3]            #   lambda_F over the whole grid; e and phi stated here are the
      e: 0.83              #   caption's, and the map replaces them by the grid below
      nu: 0.34
      phi: 4.0
      N: 1.0e+6
      r0_ratio: 2.0
      r_F: 0.1
      rho: 2.7
      T0: 30.0e+6
      g: 100.0
    field: [linearised, exact]
    grid:                  # both logarithmic, ends included
      one_minus_e: {start: 1.0e-12, stop: 0.7, num: 8}
      # phi up to 2000 (the map must reach 1000 at least): in 3D xi_I / xi_F ~ (phi/2)^2 / (sqrt(2) N)
      # reaches 1 (lambda_I = lambda_F, Delta T changes sign) at phi ~ 2380 for N = 1e6
      phi: {start: 1.1, stop: 2000.0, num: 8}
  ladder_stability:        # the ladder's numerical levels (brazilnut.ladder.solver_status) on a
    scene:                 #   (phi, e, nu) grid over the scene's ranges, both D; the grid's
      D: [2, 3]            #   values replace e, nu and phi here; ring boundary, free intruder
      e: 0.85
      nu: 0.25
      phi: 4.0
      N: 5000.0
      r0_ratio: 2.0
      r_F: 0.1
      rho: 2.7
      T0: 30.0e+6
      g: 100.0
    levels: [density, surface, inelastic]
    grid:                  # lists; coarse so that the map runs in about a minute on one core
      phi: [1.1, 3.0, 8.0, 16.0]
      e: [0.5, 0.75, 0.9, 1.0]
      nu: [0.05, 0.18, 0.32, 0.45]
    rtol: 1.0e-8           # ok: T and nu within rtol of a solve at twice the Chebyshev degree

# The DEM stage (workflow/rules/dem.smk; `snakemake dem` or `make dem` runs it, `all` only
# draws its committed data in data/dem/). A vibrated bed of inelastic beads with one
# intruder, measured by LAMMPS: not Duran et al.'s experiment, a simulation of one.
# `defaults` holds every bed key; each geometry overrides some and lists its phi and seeds
# (one run, one Snakemake job, per phi and seed). CGS units.
dem:
  engine:
    ranks: 1               # MPI ranks per run (mpiexec from the mpich wheel); threads of the job
  defaults:
    D: 2
    e: 0.85                # Fig. 5 material: aluminium beads, e = 0.85 (grain-grain and grain-wall)
    contact: hooke         # LAMMPS pair_style granular normal model, damping coeff_restitution
    kn: 1.0e+6             # dyn/cm; overlap under a 14-layer column ~1e-3 d, at 50 cm/s ~2 % of d
    tangential: linear_history
    kt_ratio: 0.2857142857142857  # k_t = (2/7) k_n
    friction: 0.5          # Coulomb friction coefficient (aluminium on aluminium is 0.4-1)
    r_F: 0.1               # cm, 2 mm beads (the Fig. 3 caption's r_F)
    rho: 2.7               # g/cm^3, aluminium
    polydispersity: 0.1    # diameters uniform on d (1 -+ 0.1): no crystal in 2D
    width: 24              # grains; >= 4 r0 = 8 r_I (16 at phi = 4)
    depth: 14              # layers poured; >= 3 intruder diameters (12 at phi = 4)
    sides: periodic        # no side walls: no wall-driven convection
    floor: rough           # a layer of grains glued to the vibrated floor
    f_hz: 10.0             # chosen from the scan below (docs/dem.md): the fastest
    Gamma: 2.5             #   climb of the phi = 4 intruder; Gamma = A (2 pi f)^2 / g (A = 3.1 d)
    sim_time_s: 5.0        # vibrated time, after settle_time_s of settling (the rise takes ~2 s)
    settle_time_s: 0.3
    dt_fraction: 0.05      # dt = 0.05 binary contact times (20 steps per contact)
    frames_per_period: 8   # frames at fixed phases 0, 1/8, ... of the drive
    lattice_spacing: 1.05  # poured lattice, in largest grain diameters (>= 1: no overlaps)
    g: 981.0
  geometries:
    2d:                    # the paper's geometry (Figs. 3-5, Duran's and Cooke's cells)
      phi: [1.0, 1.5, 2.0, 3.0, 4.0]
      seeds: [1, 2, 3, 4, 5]
    2d_walls:              # the Hele-Shaw experiments had walls: how much convection adds
      sides: walls
      phi: [4.0]
      seeds: [1, 2, 3, 4, 5]
    2d_dt_half:            # convergence: half the timestep (against 2d at phi = 4)
      dt_fraction: 0.025
      phi: [4.0]
      seeds: [1, 2, 3]
    2d_kn_double:          # convergence: twice the stiffness
      kn: 2.0e+6
      phi: [4.0]
      seeds: [1, 2, 3, 4, 5]
    2d_kn_quad:            # convergence: four times the stiffness (doubling it failed the test)
      kn: 4.0e+6
      phi: [4.0]
      seeds: [1, 2, 3, 4, 5]
    2d_kn30:               # convergence: thirty times the stiffness (T_far still fell at 1e7)
      kn: 3.0e+7
      phi: [4.0]
      seeds: [1, 2, 3, 4, 5]
    2d_kn10:               # the phi sweep again at ten times the stiffness (doubling and
      kn: 1.0e+7           #   quadrupling it moved T_far and the rise with no plateau)
      phi: [1.0, 1.5, 2.0, 3.0, 4.0]
      seeds: [1, 2, 3, 4, 5]
    3d:                    # only in D = 3 does the model's u_s have consistent units; a small
      D: 3                 #   periodic box (8 x 8 grains, 8 layers: ~290 grains) and phi <= 2,
      width: 8             #   so that the sweep fits in its time (docs/dem.md)
      depth: 8
      sim_time_s: 4.0
      phi: [1.0, 1.5, 2.0]
      seeds: [1, 2, 3]
    3d_kn10:               # the 3D box again at ten times the stiffness (as 2d_kn10)
      D: 3
      kn: 1.0e+7
      width: 8
      depth: 8
      sim_time_s: 4.0
      phi: [1.0, 1.5, 2.0]
      seeds: [1, 2, 3]
  scan:                    # how f and Gamma were chosen: the phi = 4 intruder's rise, one seed
    phi: 4.0               #   each, at these (f [Hz], Gamma), the other keys as in defaults
    seed: 1
    sim_time_s: 3.0
    points: [[7.0, 1.5], [7.0, 2.5], [10.0, 2.0], [10.0, 2.5], [10.0, 3.0], [15.0, 2.0], [15.0, 2.5], [20.0, 3.0]]
  analysis:
    transient_s: 0.2       # measured from here on (two periods of start-up)
    r0_ratio: 2.0          # r0 = 2 r_I, the paper's: far = beyond r0, shell = r_I < r < r0

# The paper's own scene (Fig. 1) in the DEM (docs/dem-scene.md; workflow/rules/dem_scene.smk):
# a periodic box with no gravity, no wall, no drive; the grains beyond r0 of its centre in a
# Langevin bath at T_set, inside r0 only collisions. Each point runs case 1 (the intruder at
# the centre) and case 2 (no intruder, its hole filled at the same nu) for every seed.
# `make dem-scene` runs what is missing (hours: stage by stage, resumable) and publishes
# data/dem/scene/; `all` only draws the committed data.
dem_scene:
  engine:
    ranks: 1               # MPI ranks per run
  defaults:                # every key of a box (src/brazilnut/dem/gas.py, GasBox)
    kn: 1.0e+7             # dyn/cm: a contact overlaps ~1 % of d at the bath's thermal speed
    friction: 0.0          # smooth grains, the kinetic theory's (a variant tries 0.5)
    r_F: 0.1               # cm (the Fig. 3 caption's)
    rho: 2.7               # g/cm^3, aluminium
    T_set_erg: 100.0       # erg: thermal speed sqrt(T/m_F) = 94 cm/s; T(r)/T0 does not depend on it
    thermostat_damp_s: 0.002  # s: Langevin velocity relaxation, ~7 mean free times at T_set
    thermostat_zero: false # LAMMPS's `zero yes` freezes the box's centre of mass (variant bath_zero_2d)
    margin: 3.0            # grain diameters from r0 to the nearest box face
    box_d: null            # null: the smallest box with the margin, 2 (r0 + margin d)
    r0_ratio: null         # null: the paper's r0 = 2 r_I (4 r_I at phi = 1, whose 2 r_I is contact)
    dt_fraction: 0.05      # dt = 0.05 binary contact times
    melt_s: 0.05           # s of elastic melt of the initial lattice, every grain in the bath
    sim_time_s: 1.3        # s of the inelastic scene after the melt
    measured_from_s: 0.3   # s since the first step (the shell is steady by 0.1 s: relaxation.csv)
    frame_every_s: 0.004   # s between frames (~10 collision times: nearly independent)
  seeds: [1, 2, 3]
  analysis:
    blocks: 10             # contiguous blocks of frames for a run's own standard errors
    relaxation_window_s: 0.05  # T_shell / T_r0 in windows of this length, from the melt on
    se_criterion: 2.0      # the claims' tolerance, in combined standard errors
  points:                  # stage: the sweep runs stage 1 first (nulls and the default point)
    3d_fig5_core: {D: 3, nu: 0.25, e: 0.85, phi: [1.0, 4.0], stage: 1}   # Fig. 5's nu and e
    3d_elastic_core: {D: 3, nu: 0.25, e: 1.0, phi: [4.0], stage: 1}      # the null: e = 1
    2d_fig3: {D: 2, nu: 0.34, e: 0.83, phi: [2.0, 4.0, 8.0], stage: 1}  # Fig. 3's, in 2D
    2d_elastic: {D: 2, nu: 0.34, e: 1.0, phi: [2.0, 4.0, 8.0], stage: 1}  # the density's null, every 2D phi
    3d_fig5: {D: 3, nu: 0.25, e: 0.85, phi: [2.0, 3.0, 6.0], stage: 2}
    3d_elastic: {D: 3, nu: 0.25, e: 1.0, phi: [2.0], stage: 2}
    3d_restitution: {D: 3, nu: 0.25, e: [0.5, 0.83, 0.95, 0.99], phi: [4.0], stage: 2}
    3d_fig3: {D: 3, nu: 0.34, e: 0.83, phi: [2.0, 4.0], stage: 2}       # Fig. 3's nu and e
    3d_fig5_large: {D: 3, nu: 0.25, e: 0.85, phi: [8.0], stage: 3}      # ~5000 grains
    3d_elastic_large: {D: 3, nu: 0.25, e: 1.0, phi: [8.0], stage: 3}
  variants_at: {D: 3, phi: 4.0, e: 0.85, nu: 0.25}   # the convergence study's point
  variants:                # each changes one key; each within 2 combined SE of the default?
    bath_zero_2d:          # the bath's noise summed to zero: the 2D intruder (45 % of the box's
      thermostat_zero: true  #   mass) loses its share of the frozen centre-of-mass motion
      at: {D: 2, phi: 4.0, e: 1.0, nu: 0.34}
      stage: 1
    held: {stage: 2}       # the intruder not integrated (shares the default's case 2)
    bath_slow: {thermostat_damp_s: 0.004, stage: 2}
    bath_fast: {thermostat_damp_s: 0.001, stage: 2}
    dt_half: {dt_fraction: 0.025, stage: 2}
    friction: {friction: 0.5, stage: 2}
    kn10: {kn: 1.0e+8, stage: 3}
    margin2: {margin: 6.0, stage: 3}

# The homogeneous cooling state in the DEM (workflow/rules/dem_cooling.smk, docs/dem-cooling.md):
# a periodic box of grains, no bath, no intruder, melted elastically at the scene's T_set and then
# cooling at restitution e from T0 = T_set; Haff's law fitted to T(t) against Eq. (gammaF)'s rate.
# `make dem-cooling` runs what data/dem/cooling/ lacks and publishes it there.
dem_cooling:
  engine:
    ranks: 1               # MPI ranks per run (the sweep runs one job at a time on one core)
  defaults:                # every key of a box (src/brazilnut/dem/cooling.py, CoolingBox)
    n_grains: 2000         # >= 1000; the sweep's 87 runs cost ~4e9 grain-steps, ~15 min at the
                           #   0.15-0.3 us per grain-step measured here (a 3D box of 12.8-16 d,
                           #   2D of 68 d: small against clustering's scale over a few collisions)
    kn: 1.0e+7             # dyn/cm, the scene's (a list per point sweeps it: x 10 the soft contact's share)
    friction: 0.0          # smooth grains, the kinetic theory's
    r_F: 0.1               # cm, the scene's
    rho: 2.7               # g/cm^3, the scene's
    T_set_erg: 100.0       # erg, the scene's bath temperature: the melt's and T0
    thermostat_damp_s: 0.002  # s, the scene's bath coupling, for the melt only
    dt_fraction: 0.05      # the scene's dt in contact times (so kn x 10 runs dt / sqrt(10), as its kn10 variant)
    melt_s: 0.02           # s of elastic melt in the bath: ~40 collisions a grain at nu = 0.25
    sim_time_s: null       # null: the rule below; the e = 1 nulls, which do not cool, set their own
    length_factor: 1.2     # the run: 1.2 x the time Haff's law at (gammaF)'s rate takes to 0.3 T0,
                           #   so the fit's window (T > 0.3 T0) is whole if the DEM cools up to
                           #   1.2 x slower; e = 0.99 then runs ~25 x longer than e = 0.85
    samples: 200           # T(t) samples over a run (thermo lines of the grains' kinetic energy)
  seeds: [1, 2, 3]
  analysis:
    T_end_fraction: 0.3    # the fit keeps the samples with T > 0.3 T0 (before clustering)
    se_criterion: 2.0      # agreement within 2 combined standard errors, as the scene's claims
  points:                  # each: D, nu, e (a list), kn (a list, or the default); other keys override defaults
    3d_nu0.25: {D: 3, nu: 0.25, e: [0.5, 0.85, 0.95, 0.99], kn: [1.0e+7, 1.0e+8]}
    3d_nu0.34: {D: 3, nu: 0.34, e: [0.5, 0.85, 0.95, 0.99], kn: [1.0e+7, 1.0e+8]}
    2d_nu0.34: {D: 2, nu: 0.34, e: [0.5, 0.85, 0.95, 0.99], kn: [1.0e+7, 1.0e+8]}
    3d_elastic: {D: 3, nu: 0.25, e: [1.0], sim_time_s: 0.05}   # the null: no cooling, zeta = 0
    2d_elastic: {D: 2, nu: 0.34, e: [1.0], sim_time_s: 0.05}   #   (longer than the e = 0.95 runs, shorter than most e = 0.99 ones)

# The drag on the intruder in the DEM (workflow/rules/dem_drag.smk, docs/dem-drag.md): the paper's
# scene (the dem_scene: block's box and defaults) with a constant force F along +x on the free
# intruder (LAMMPS's fix addforce) and a dense series of its velocity; zeta = F / U, and at F = 0
# the Einstein estimate T_I / D_I. `make dem-drag` runs what data/dem/drag/ lacks, stage by stage.
dem_drag:
  engine:
    ranks: 1               # MPI ranks per run (one job at a time on one core: --cores 1)
  defaults:                # over dem_scene's defaults (T_set, kn, the bath, margin and dt are the scene's)
    melt_s: 0.05           # s of elastic melt (whole frames: 0.06 s); the force starts at its end
    measured_from_s: 0.16  # s since the first step: U is steady 0.1 s after the force starts (relaxation.csv)
    frame_every_s: 0.02    # s between frames, for the shell next to the intruder only (nu_near, T_near)
    series_every_s: 1.0e-4 # s between samples of the intruder's velocity: m_I / zeta is 2 to 20 ms
  seed: 1                  # the i-th force of a point runs with seed + i
  analysis:
    blocks: 10             # contiguous blocks for the means' errors (the larger of theirs and the
                           #   autocorrelation's, src/brazilnut/dem/drag.py)
    cutoff_factor: 10.0    # the velocity autocorrelation integrated to 10 of its own correlation times
    window_s: 0.05         # U in windows of this length from the force's start (relaxation.csv)
    se_criterion: 2.0      # the claims' tolerance, in combined standard errors
  points:                  # name: D, phi, nu, e, r0_ratio, forces [dyn] (0 is the null and the Einstein
                           #   run), sim_time_s after the melt (a list: one per force), stage; forces
                           #   for U ~ 0.05, 0.1 (and 0.15) of the thermal speed, 94 cm/s, at the
                           #   drag a 1 s trial measured; one run's relative SE of U is sqrt(2 m_F /
                           #   (zeta t)) / (U / v_th): ~8 % a point here (figures/dem_drag_cost.md)
    3d_phi2: {D: 3, phi: 2.0, nu: 0.25, e: 1.0, r0_ratio: 2.0, forces: [0.0, 220.0, 440.0], sim_time_s: 4.1, stage: 1}
    3d_phi3: {D: 3, phi: 3.0, nu: 0.25, e: 1.0, r0_ratio: 2.0, forces: [0.0, 380.0, 760.0], sim_time_s: 2.4, stage: 3}
    3d_phi4: {D: 3, phi: 4.0, nu: 0.25, e: 1.0, r0_ratio: 2.0, forces: [0.0, 560.0, 1130.0, 1700.0], sim_time_s: 2.6, stage: 1}
    3d_phi6: {D: 3, phi: 6.0, nu: 0.25, e: 1.0, r0_ratio: 2.0, forces: [0.0, 1010.0, 2020.0], sim_time_s: 1.6, stage: 1}
    3d_phi8: {D: 3, phi: 8.0, nu: 0.25, e: 1.0, r0_ratio: 2.0, forces: [0.0, 1600.0, 3200.0], sim_time_s: 1.1, stage: 1}
    2d_phi2: {D: 2, phi: 2.0, nu: 0.34, e: 1.0, r0_ratio: 2.0, forces: [0.0, 120.0, 240.0], sim_time_s: 8.1, stage: 1}
    2d_phi4: {D: 2, phi: 4.0, nu: 0.34, e: 1.0, r0_ratio: 2.0, forces: [0.0, 100.0, 200.0], sim_time_s: 8.1, stage: 1}
    2d_phi8: {D: 2, phi: 8.0, nu: 0.34, e: 1.0, r0_ratio: 2.0, forces: [0.0, 190.0, 380.0], sim_time_s: 5.1, stage: 1}
    2d_phi2_e0.83: {D: 2, phi: 2.0, nu: 0.34, e: 0.83, r0_ratio: 2.0, forces: [0.0, 120.0, 240.0], sim_time_s: 8.1, stage: 1}
    2d_phi4_e0.83: {D: 2, phi: 4.0, nu: 0.34, e: 0.83, r0_ratio: 2.0, forces: [0.0, 100.0, 200.0], sim_time_s: 8.1, stage: 1}
    2d_phi8_e0.83: {D: 2, phi: 8.0, nu: 0.34, e: 0.83, r0_ratio: 2.0, forces: [0.0, 190.0, 380.0, 95.0], sim_time_s: [5.1, 5.1, 5.1, 10.1], stage: 1}  # its shell is cold (T ~ 25 erg): 380 dyn is 0.2 of its thermal speed
    # the bath's share: r0 = 4 r_I and 6 r_I at phi = 4 (U ~ 0.1 and 0.15 v_th: the big boxes'
    # SE bought by the larger force, linear at r0 = 2 r_I up to 0.15), then r0 = 4 r_I at phi = 2
    3d_phi4_r4: {D: 3, phi: 4.0, nu: 0.25, e: 1.0, r0_ratio: 4.0, forces: [0.0, 950.0, 1420.0], sim_time_s: [0.6, 1.6, 1.6], stage: 2}
    3d_phi4_r6: {D: 3, phi: 4.0, nu: 0.25, e: 1.0, r0_ratio: 6.0, forces: [1300.0], sim_time_s: 1.4, stage: 2}
    3d_nu0.1: {D: 3, phi: 4.0, nu: 0.1, e: 1.0, r0_ratio: 2.0, forces: [0.0, 210.0, 420.0], sim_time_s: 2.6, stage: 3}
    3d_nu0.34: {D: 3, phi: 4.0, nu: 0.34, e: 1.0, r0_ratio: 2.0, forces: [0.0, 1080.0, 2160.0], sim_time_s: 1.6, stage: 3}
    3d_e0.85_phi2: {D: 3, phi: 2.0, nu: 0.25, e: 0.85, r0_ratio: 2.0, forces: [0.0, 210.0, 420.0], sim_time_s: 3.1, stage: 3}
    3d_e0.85_phi4: {D: 3, phi: 4.0, nu: 0.25, e: 0.85, r0_ratio: 2.0, forces: [0.0, 530.0, 1060.0], sim_time_s: 1.6, stage: 3}
    3d_phi2_r4: {D: 3, phi: 2.0, nu: 0.25, e: 1.0, r0_ratio: 4.0, forces: [0.0, 190.0, 380.0], sim_time_s: 2.0, stage: 3}

# The bed under gravity in the DEM (workflow/rules/dem_gravity.smk, docs/dem-gravity.md): grains
# over a floor under gravity, periodic sideways, one intruder of size ratio phi and density ratio s,
# driven by a Langevin bath on the grains (bath) or a vibrated floor (vibrated). `make dem-gravity`
# runs what data/dem/gravity/ lacks, stage by stage, and publishes it there; `all` only tabulates it.
dem_gravity:
  engine:
    ranks: 1               # MPI ranks per run (the sweep runs one job at a time on one core)
  defaults:                # every key of a bed (src/brazilnut/dem/gravity.py, GravityBed)
    n_grains: 300          # 2D: the bath's bed then spans nu ~ 0.38 at the floor to 0.1 at ~18 d
                           #   (its grain-weighted bulk nu ~ 0.21, inside the fluid range 0.1-0.35)
    width_d: 40.0          # grain diameters, periodic (a variant doubles it, with twice the grains)
    ceiling_d: 100.0       # the gas there is ~0.2 % of its largest packing (runs.csv: ceiling_nu_ratio)
    r_F: 0.05              # cm (d = 0.1 cm)
    rho: 2.7               # g/cm^3
    g: 981.0               # cm/s^2
    kn: 5.0e+5             # dyn/cm: two grains meeting at the bath's thermal speed overlap ~1.2 % of d
    dt_fraction: 0.05      # dt = 0.05 binary contact times (a variant halves it)
    T_bath_erg: 3.0        # erg: the bulk settles at ~1.3 erg, T/(m_F g) ~ 9 d (bath drive)
    bath_damp_s: 0.05      # s: ~10 collision times of the bulk (runs.csv: bath_damp_over_collision_time)
    Gamma: 40.0            # the vibrated floor (drives: vibrated overrides; the scan varies both)
    f_hz: 80.0
    warmup_s: 1.0          # s before the measured part (the bed relaxes in ~0.3 s; trajectories show it)
    sim_time_s: 9.0        # s in all: 8 s measured
    frame_every_s: 0.005   # s between frames of the trajectory and of the gas
    chunk_s: 0.5           # s: the gas's sums and LAMMPS's force histograms per chunk
    force_every: 4         # steps between samples of the grains' contact force on the intruder
    hold_d: null           # null: the intruder starts just clear of the floor's reach
    releases: 20
    release_s: 0.6
    return_s: 0.1
    rest_s: 0.2
    push_g: 0.05
  drives:                  # keys per drive over the defaults
    bath: {}
    vibrated: {Gamma: 40.0, f_hz: 80.0}   # the scan's best state: fluid, not condensed, bulk nu nearest the bath's
  seeds: [1]
  close_seeds: [1, 2, 3]   # where the verdict is close: the s nearest s*, and s = 1 where its first seed's z_rel
                           #   was within 5 SE of 0 (phi = 1; at phi >= 2 it was beyond 6 SE, or floor-driven)
  not_run:                 # runs the engine cannot complete at these contact parameters (docs/dem-gravity.md)
    2d_vibrated_phi6_s1_e0.85_seed1: >-
      LAMMPS lost a grain 6.24 s in: the intruder (216 grain masses) came down at 125 cm/s on a grain
      lying on the floor and, through the Hookean contact at kn, pressed it out through the floor
  analysis:
    se_criterion: 2.0      # verdicts within 2 combined standard errors
    force_margin_d: 1.0    # the intruder's force balance is judged above the floor's reach + r_I + 1 d
    release_window: [0.2, 0.7]  # u_s over the part of the mean z(t) covering 20 % to 70 % of the way to <z_I>
  scan:                    # the vibrated drive's short scan: a grain-sized intruder at each (Gamma, f)
    at: {D: 2, phi: 1.0, s: 1.0, e: 0.85}
    keys: {sim_time_s: 5.0}
    states:
      - {Gamma: 20.0, f_hz: 30.0}
      - {Gamma: 20.0, f_hz: 50.0}
      - {Gamma: 20.0, f_hz: 80.0}
      - {Gamma: 40.0, f_hz: 30.0}
      - {Gamma: 40.0, f_hz: 50.0}
      - {Gamma: 40.0, f_hz: 80.0}
    stage: 1
  points:                  # each: D, drive, e, s (phi -> the s values), close (phi -> the s run with close_seeds)
    2d_bath_elastic:       # the equilibrium null: e = 1 with the bath (a grain, and a phi = 4 intruder light and heavy);
      {D: 2, drive: bath, e: 1.0, s: {1: [1.0], 4: [0.038, 1.0]}, close: {1: [1.0]}, stage: 1,
       keys: {ceiling_d: 150.0}}  # the elastic gas at T_bath is twice as tall: the ceiling higher
    2d_grain:              # a phi = 1, s = 1 intruder: a grain the bath does not heat (the baseline)
      {D: 2, drive: bath, e: 0.85, s: {1: [1.0]}, close: {1: [1.0]}, stage: 1}
    2d_grain_vibrated:     # a phi = 1, s = 1 intruder: a grain in every respect
      {D: 2, drive: vibrated, e: 0.85, s: {1: [1.0]}, close: {1: [1.0]}, stage: 1}
    2d_bath:               # Fig. 5's e; s = 1 and four values bracketing s* (short trials placed s* near the middle)
      D: 2
      drive: bath
      e: 0.85
      s: {1: [0.55, 0.75, 1.0, 1.25, 1.7], 2: [0.09, 0.13, 0.2, 0.3, 1.0], 3: [0.032, 0.046, 0.07, 0.1, 1.0],
          4: [0.018, 0.026, 0.038, 0.055, 1.0], 6: [0.012, 0.018, 0.027, 0.04, 1.0]}
      close: {1: [1.0, 0.75], 2: [0.2], 3: [0.07], 4: [0.038], 6: [0.027]}  # s = 1 at phi >= 2: one seed resolved it
      close_added: {4: [0.055]}  # stages 2-3 put s* nearer this s than the short trials' (figures/dem_gravity_sstar.md)
      stage: 2
      close_stage: 3       # the close points' seeds 2 and 3
      close_added_stage: 4
    2d_vibrated:
      D: 2
      drive: vibrated
      e: 0.85
      s: {1: [0.4, 0.7, 1.0, 1.4, 2.0], 2: [0.08, 0.12, 0.17, 0.25, 1.0], 3: [0.045, 0.065, 0.09, 0.13, 1.0],
          4: [0.06, 0.09, 0.13, 0.19, 1.0], 6: [0.04, 0.06, 0.09, 0.14, 1.0]}
      close: {1: [1.0, 1.4], 2: [0.17], 3: [0.09], 4: [0.13], 6: [0.09]}
      close_added: {2: [0.25], 3: [0.065], 4: [0.06], 6: [0.06]}  # the s nearest the s* stages 2-3 measured
      stage: 2
      close_stage: 3
      close_added_stage: 4
    2d_bath_e0.95:         # less dissipation at two phi: s = 1 and the two s nearest s*
      {D: 2, drive: bath, e: 0.95, s: {2: [0.13, 0.2, 1.0], 4: [0.026, 0.038, 1.0]}, stage: 5,
       close: {2: [0.2], 4: [0.038]}, close_stage: 6}  # seeds 2-3 at the s nearest the s* stage 5 measured
    2d_vibrated_e0.95:     # and at s = 1, phi = 4, whose one seed left the sign unresolved; at e = 0.95 the
                           #   vibrated gas is five times hotter than at 0.85 (T ~ 5 erg, a scale height ~ 37 d)
                           #   and filled the 100 d box (10-20 % of its largest packing at the ceiling); at
                           #   250 d the phi = 4, s = 1 gas (T ~ 8 erg, over an intruder the floor throws) still
                           #   reached 1.0 % there: 400 d
      {D: 2, drive: vibrated, e: 0.95, s: {2: [0.12, 0.17, 1.0], 4: [0.09, 0.13, 1.0]}, stage: 5,
       close: {2: [0.12], 4: [1.0]}, close_stage: 6, keys: {ceiling_d: 400.0}}
    3d_bath:               # 3D: a column 16 d wide (two phi = 4 intruders), 2500 grains; s = 1 and one light s
      {D: 3, drive: bath, e: 0.85, s: {2: [0.2, 1.0], 4: [0.1, 1.0]}, stage: 7,
       keys: {n_grains: 2500, width_d: 16.0, sim_time_s: 6.0}}
    3d_vibrated:           # the 2D scan's state (no 3D scan: its flags say whether it holds)
      {D: 3, drive: vibrated, e: 0.85, s: {2: [0.2, 1.0], 4: [0.1, 1.0]}, stage: 7,
       keys: {n_grains: 2500, width_d: 16.0, sim_time_s: 6.0}}
  releases:                # each phi: s = 1 held high (it falls), the lightest s held just clear of the floor (it rises)
    2d_bath_heavy:
      {D: 2, drive: bath, e: 0.85, stage: 3, keys: {release_s: 0.5},
       at: {1: [{s: 1.0, hold_d: 25.0}], 2: [{s: 1.0, hold_d: 25.0}], 3: [{s: 1.0, hold_d: 25.0}],
            4: [{s: 1.0, hold_d: 25.0}], 6: [{s: 1.0, hold_d: 25.0}]}}
    2d_vibrated_heavy:
      {D: 2, drive: vibrated, e: 0.85, stage: 3, keys: {release_s: 0.5},
       at: {1: [{s: 1.0, hold_d: 25.0}], 2: [{s: 1.0, hold_d: 25.0}], 3: [{s: 1.0, hold_d: 25.0}],
            4: [{s: 1.0, hold_d: 25.0}], 6: [{s: 1.0, hold_d: 25.0}]}}
    2d_bath_light:         # with the bath the light intruders climb at a few cm/s: 0.8 s left them short of their
                           #   steady height (the late-height check failed at phi = 2, by 15 d); 2 s
      {D: 2, drive: bath, e: 0.85, stage: 4, keys: {release_s: 2.0},
       at: {1: [{s: 0.55}], 2: [{s: 0.09}], 3: [{s: 0.032}], 4: [{s: 0.018}], 6: [{s: 0.012}]}}
    2d_vibrated_light:
      {D: 2, drive: vibrated, e: 0.85, stage: 4, keys: {release_s: 0.8},
       at: {1: [{s: 0.4}], 2: [{s: 0.08}], 3: [{s: 0.045}], 4: [{s: 0.06}], 6: [{s: 0.04}]}}
    3d_bath_heavy:         # 3D: the s = 1 falls, with the bath only: the 3D bed over the vibrated floor is
                           #   condensed (bulk nu ~0.4, stage 7), not judged. A 3D release run costs ~17 min
                           #   of a core; a light one would need ~2 s per release (the phi = 4, s = 0.1
                           #   intruder took ~1.7 s to climb from the floor in its steady run): ~1 h
      {D: 3, drive: bath, e: 0.85, stage: 8, keys: {release_s: 0.5, n_grains: 2500, width_d: 16.0},
       at: {2: [{s: 1.0, hold_d: 25.0}], 4: [{s: 1.0, hold_d: 25.0}]}}
  friction:                # the intruder held at each height (its centre, in d), pushed sideways by 0.05 m_I g
    2d_bath: {D: 2, drive: bath, e: 0.85, phi: 4.0, s: 1.0, heights_d: [5.0, 12.0, 20.0], keys: {sim_time_s: 6.0}, stage: 5}
    2d_vibrated: {D: 2, drive: vibrated, e: 0.85, phi: 4.0, s: 1.0, heights_d: [5.0, 12.0, 20.0], keys: {sim_time_s: 6.0},
                  stage: 5}
    3d_bath: {D: 3, drive: bath, e: 0.85, phi: 4.0, s: 1.0, heights_d: [5.0, 12.0, 20.0],
              keys: {sim_time_s: 6.0, n_grains: 2500, width_d: 16.0}, stage: 8}
  variants:                # the convergence study, each changing one key at one point (an intruder off the floor)
    bath_kn10: {at: {D: 2, drive: bath, phi: 3.0, s: 0.1, e: 0.85}, kn: 5.0e+6, stage: 6}
    bath_dt_half: {at: {D: 2, drive: bath, phi: 3.0, s: 0.1, e: 0.85}, dt_fraction: 0.025, stage: 6}
    bath_wide: {at: {D: 2, drive: bath, phi: 3.0, s: 0.1, e: 0.85}, width_d: 80.0, n_grains: 600, stage: 6}
    bath_slow: {at: {D: 2, drive: bath, phi: 3.0, s: 0.1, e: 0.85}, bath_damp_s: 0.1, stage: 6}
    vibrated_kn10: {at: {D: 2, drive: vibrated, phi: 3.0, s: 0.13, e: 0.85}, kn: 5.0e+6, stage: 6}
    vibrated_dt_half: {at: {D: 2, drive: vibrated, phi: 3.0, s: 0.13, e: 0.85}, dt_fraction: 0.025, stage: 6}
    vibrated_wide: {at: {D: 2, drive: vibrated, phi: 3.0, s: 0.13, e: 0.85}, width_d: 80.0, n_grains: 600, stage: 6}
