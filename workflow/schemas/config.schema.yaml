$schema: "https://json-schema.org/draft/2020-12/schema"
description: >
  Scenes of every figure (config/config.yaml). The ranges are those brazilnut.Scene
  enforces (tests/workflow/test_workflow_config.py checks that they agree). A scene key
  is a number or a non-empty list of numbers; the bounds below apply to numbers only and
  so to a scalar and to every item of a list alike.
type: object
additionalProperties: false
required: [fig1_profiles, fig2_tau, fig3_velocity, fig4_height, fig5_settling]
properties:
  fig1_profiles: {$ref: "#/$defs/figure"}
  fig2_tau: {$ref: "#/$defs/figure"}
  fig3_velocity: {$ref: "#/$defs/figure"}
  fig4_height: {$ref: "#/$defs/figure"}
  fig5_settling: {$ref: "#/$defs/figure"}
  evidence: {$ref: "#/$defs/evidence"}
  methods: {$ref: "#/$defs/methods"}
  dem: {$ref: "#/$defs/dem"}
  dem_validation: {$ref: "#/$defs/dem_validation"}
  dem_scene: {$ref: "#/$defs/dem_scene"}
  dem_cooling: {$ref: "#/$defs/dem_cooling"}
  dem_drag: {$ref: "#/$defs/dem_drag"}
  dem_gravity: {$ref: "#/$defs/dem_gravity"}

$defs:
  not_nan:
    # YAML has .nan and JSON Schema's bounds cannot catch it: every comparison with NaN is
    # false, so NaN passes them all. No real number is both <= 0 and > 0; NaN alone passes
    # both, so only NaN matches the schema under "not" and fails here.
    not: {type: number, maximum: 0, exclusiveMinimum: 0}
  positive:
    exclusiveMinimum: 0
    maximum: 1.7976931348623157e+308   # finite: inf is above the largest float
    $ref: "#/$defs/not_nan"

  figure:
    type: object
    additionalProperties: false
    required: [quantity, scene, field]
    properties:
      quantity:
        description: "the quantity the evaluation job computes: profiles, tau, velocity, height or settling"
        enum: [profiles, tau, velocity, height, settling]
      scene: {$ref: "#/$defs/scene"}
      field:
        description: "a non-empty list of temperature fields: linearised, exact"
        type: array
        minItems: 1
        uniqueItems: true
        items: {enum: [linearised, exact]}
      expansion:
        description: "a non-empty list of forms of C(nu): printed, corrected"
        type: array
        minItems: 1
        uniqueItems: true
        items: {enum: [printed, corrected]}
      t:
        description: "times t [s]: {start, stop, num} with 0 <= start < stop < inf and num >= 2"
        $ref: "#/$defs/range"
        properties:
          start: {minimum: 0}
          stop: {exclusiveMinimum: 0}
      r_points:
        description: "points per temperature profile: an integer >= 2"
        type: integer
        minimum: 2
      phi_c:
        description: "a size ratio to mark on the plot: 0 < phi_c < inf"
        type: number
        $ref: "#/$defs/positive"
    allOf:
      - if: {properties: {quantity: {enum: [velocity, height]}}}
        then: {required: [expansion, t]}
      - if: {properties: {quantity: {const: settling}}}
        then: {required: [expansion]}
      - if: {properties: {quantity: {const: profiles}}}
        then: {required: [r_points]}

  range:
    type: object
    additionalProperties: false
    required: [start, stop, num]
    properties:
      start: {type: number, $ref: "#/$defs/not_nan", maximum: 1.7976931348623157e+308}
      stop: {type: number, $ref: "#/$defs/not_nan", maximum: 1.7976931348623157e+308}
      num: {type: integer, minimum: 2}

  scene:
    description: "a scene: all ten Scene keys D, e, nu, phi, N, r0_ratio, r_F, rho, T0, g"
    type: object
    additionalProperties: false
    required: [D, e, nu, phi, N, r0_ratio, r_F, rho, T0, g]
    properties:
      D:
        description: "dimension D: 2 or 3"
        type: [integer, array]
        minimum: 2
        maximum: 3
        minItems: 1
        uniqueItems: true
        items: {type: integer, minimum: 2, maximum: 3}
      e:
        description: "restitution coefficient e: 0 < e <= 1"
        type: [number, array]
        $ref: "#/$defs/e"
        minItems: 1
        items: {type: number, $ref: "#/$defs/e"}
      nu:
        description: >-
          packing fraction nu: 0 < nu < close packing, pi/(2 sqrt 3) = 0.9068996821171089 for
          D = 2 and pi/(3 sqrt 2) = 0.7404804896930609 for D = 3
        type: [number, array]
        $ref: "#/$defs/nu"
        minItems: 1
        items: {type: number, $ref: "#/$defs/nu"}
      phi:
        description: "size ratio phi = r_I/r_F: 0 < phi < inf; a number, a list or {start, stop, num}"
        type: [number, array, object]
        $ref: "#/$defs/phi"
        minItems: 1
        items: {type: number, $ref: "#/$defs/positive"}
      N:
        description: "number of small grains N: 0 < N < inf"
        type: [number, array]
        $ref: "#/$defs/positive"
        minItems: 1
        items: {type: number, $ref: "#/$defs/positive"}
      r0_ratio:
        description: "r0_ratio = r0/r_I: 1 < r0_ratio < inf"
        type: [number, array]
        $ref: "#/$defs/r0_ratio"
        minItems: 1
        items: {type: number, $ref: "#/$defs/r0_ratio"}
      r_F:
        description: "small-grain radius r_F [cm]: 0 < r_F < inf"
        type: [number, array]
        $ref: "#/$defs/positive"
        minItems: 1
        items: {type: number, $ref: "#/$defs/positive"}
      rho:
        description: "material density rho [g/cm^3]: 0 < rho < inf"
        type: [number, array]
        $ref: "#/$defs/positive"
        minItems: 1
        items: {type: number, $ref: "#/$defs/positive"}
      T0:
        description: "boundary granular temperature T0 [erg]: 0 < T0 < inf"
        type: [number, array]
        $ref: "#/$defs/positive"
        minItems: 1
        items: {type: number, $ref: "#/$defs/positive"}
      g:
        description: "gravity g [cm/s^2]: 0 < g < inf"
        type: [number, array]
        $ref: "#/$defs/positive"
        minItems: 1
        items: {type: number, $ref: "#/$defs/positive"}
    allOf:
      # nu below close packing in D = 3 as well, if any D of the scene is 3.
      - if:
          required: [D]
          properties: {D: {anyOf: [{const: 3}, {type: array, contains: {const: 3}}]}}
        then:
          properties:
            nu:
              exclusiveMaximum: 0.7404804896930609
              items: {exclusiveMaximum: 0.7404804896930609}

  e:
    exclusiveMinimum: 0
    maximum: 1
    $ref: "#/$defs/not_nan"
  nu:
    exclusiveMinimum: 0
    exclusiveMaximum: 0.9068996821171089
    $ref: "#/$defs/not_nan"
  r0_ratio:
    exclusiveMinimum: 1
    maximum: 1.7976931348623157e+308
    $ref: "#/$defs/not_nan"
  phi:
    $ref: "#/$defs/positive"
    properties:
      start: {description: "first value of the phi range: 0 < start < inf", type: number, $ref: "#/$defs/positive"}
      stop: {description: "last value of the phi range: 0 < stop < inf", type: number, $ref: "#/$defs/positive"}
      num: {description: "number of values of the phi range: an integer >= 2", type: integer, minimum: 2}
    additionalProperties: false
    required: [start, stop, num]

  # ---- evidence (docs/evidence.md; workflow/rules/evidence.smk) -------------------------------
  evidence:
    description: "the evidence figures and the claims table"
    type: object
    additionalProperties: false
    required: [observation_threshold, sensitivity, model_error, weight, claims]
    properties:
      observation_threshold:
        type: object
        additionalProperties: false
        required: [scene, field, expansion, observation_s, detection, phi_c, duran_observation_s]
        properties:
          scene:
            $ref: "#/$defs/evidence_scene"
            properties:
              phi:
                description: "the search interval of phi: {start: 1.0, stop, num} with 1 < stop < inf and num >= 2 scan points"
                type: object
                additionalProperties: false
                required: [start, stop, num]
                properties:
                  start: {const: 1.0}
                  stop: {type: number, exclusiveMinimum: 1, maximum: 1.7976931348623157e+308}
                  num: {type: integer, minimum: 2}
          field: {$ref: "#/$defs/evidence_fields"}
          expansion: {$ref: "#/$defs/evidence_expansions"}
          observation_s:
            description: "observation times [s]: {start, stop, num}, num log-spaced values, 0 < start < stop < inf"
            $ref: "#/$defs/range"
            properties:
              start: {exclusiveMinimum: 0}
              stop: {exclusiveMinimum: 0}
          detection:
            description: "detection heights: {cm: [...], grain_diameters: [...]}, each value > 0"
            type: object
            additionalProperties: false
            minProperties: 1
            properties:
              cm: {type: array, minItems: 1, items: {type: number, $ref: "#/$defs/positive"}}
              grain_diameters: {type: array, minItems: 1, items: {type: number, $ref: "#/$defs/positive"}}
          phi_c:
            description: "Duran et al.'s threshold to mark: 0 < phi_c < inf"
            type: number
            $ref: "#/$defs/positive"
          duran_observation_s:
            description: "Duran et al.'s observation time [s] (one hour): 0 < t < inf"
            type: number
            $ref: "#/$defs/positive"
      sensitivity:
        type: object
        additionalProperties: false
        required: [scene, vary, field, expansion]
        properties:
          scene:
            $ref: "#/$defs/evidence_scene"
            properties:
              phi:
                description: "size ratios phi: a list or {start, stop, num}, every value > 0"
                type: [array, object]
                $ref: "#/$defs/phi"
                minItems: 1
                items: {type: number, $ref: "#/$defs/positive"}
          vary:
            description: "the choices varied one at a time: {r0_ratio: [values > 1], N: [values > 0]}"
            type: object
            additionalProperties: false
            minProperties: 1
            properties:
              r0_ratio: {type: array, minItems: 1, items: {type: number, $ref: "#/$defs/r0_ratio"}}
              N: {type: array, minItems: 1, items: {type: number, $ref: "#/$defs/positive"}}
          field: {$ref: "#/$defs/evidence_fields"}
          expansion: {$ref: "#/$defs/evidence_expansions"}
      model_error:
        type: object
        additionalProperties: false
        required: [scene, expansion, contours]
        properties:
          scene: {$ref: "#/$defs/evidence_sweep_scene"}
          expansion: {$ref: "#/$defs/evidence_expansions"}
          contours:
            description: "relative differences to draw as contours: a list of numbers > 0"
            type: array
            minItems: 1
            items: {type: number, $ref: "#/$defs/positive"}
      weight:
        type: object
        additionalProperties: false
        required: [scenes, field, expansion, weight, height]
        properties:
          scenes:
            description: "the scenes of the u_s curves: {name: scene}, each with all ten Scene keys, one value each but phi"
            type: object
            minProperties: 1
            additionalProperties: {$ref: "#/$defs/evidence_scene"}
          field: {$ref: "#/$defs/evidence_fields"}
          expansion: {$ref: "#/$defs/evidence_expansions"}
          weight:
            description: "a non-empty list of forms of (Eqmov): omitted (as printed), included"
            type: array
            minItems: 1
            uniqueItems: true
            items: {enum: [omitted, included]}
          height:
            description: "z(t) with the weight: {scene: a name of scenes, phi: [values > 0], t: {start, stop, num}}"
            type: object
            additionalProperties: false
            required: [scene, phi, t]
            properties:
              scene: {description: "the name of one of weight.scenes", type: string}
              phi: {type: array, minItems: 1, items: {type: number, $ref: "#/$defs/positive"}}
              t: {$ref: "#/$defs/figure/properties/t"}
      claims:
        description: "thresholds of the claims table's criteria (each printed next to its criterion)"
        type: object
        additionalProperties: false
        required: [near_unity, elastic_limit_e, elastic_limit_tolerance, dilute_nu, dilute_tolerance,
                   linearisation_tolerance, phi_peak_search_max, order_of_magnitude_decades, fit_chi2_max,
                   fit_rel_rms_max, close_to_zero_grain_diameters, threshold_tolerance, alpha_dT_small,
                   sensitivity_phi]
        properties:
          near_unity: {type: number, $ref: "#/$defs/positive"}
          elastic_limit_e: {type: array, minItems: 2, items: {type: number, $ref: "#/$defs/e"}}
          elastic_limit_tolerance: {type: number, $ref: "#/$defs/positive"}
          dilute_nu: {type: number, $ref: "#/$defs/nu", maximum: 0.7404804896930610}
          dilute_tolerance: {type: number, $ref: "#/$defs/positive"}
          linearisation_tolerance: {type: number, $ref: "#/$defs/positive"}
          phi_peak_search_max: {type: number, exclusiveMinimum: 1, maximum: 1.7976931348623157e+308}
          order_of_magnitude_decades: {type: number, $ref: "#/$defs/positive"}
          fit_chi2_max: {type: number, $ref: "#/$defs/positive"}
          fit_rel_rms_max: {type: number, $ref: "#/$defs/positive"}
          close_to_zero_grain_diameters: {type: number, $ref: "#/$defs/positive"}
          threshold_tolerance: {type: number, $ref: "#/$defs/positive"}
          alpha_dT_small: {type: number, $ref: "#/$defs/positive"}
          sensitivity_phi: {type: array, minItems: 1, items: {type: number, $ref: "#/$defs/positive"}}
  # ---- the model against the DEM (workflow/rules/dem_validation.smk) -------------------------------------
  dem_validation:
    description: "the model at the DEM runs' measured scenes and the claims against them"
    type: object
    additionalProperties: false
    required: [geometries, band_sigma, detection_grain_diameters, phi_max, shape_reference_phi, se_criterion,
               fit_chi2_max]
    properties:
      geometries:
        description: "DEM geometries to confront (names of dem.geometries): a non-empty list of names"
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: string}
      band_sigma: {description: "band half-width in errors of T_far and nu_far: 0 <= band_sigma < inf",
                   type: number, minimum: 0, maximum: 1.7976931348623157e+308}
      detection_grain_diameters: {description: "detection height in grain diameters: 0 < value < inf",
                                  type: number, $ref: "#/$defs/positive"}
      phi_max: {description: "upper end of the threshold search: 1 < phi_max < inf", type: number,
                exclusiveMinimum: 1, maximum: 1.7976931348623157e+308}
      shape_reference_phi: {description: "phi of the D = 2 shape normalisation: 0 < phi < inf", type: number,
                            $ref: "#/$defs/positive"}
      se_criterion: {description: "criteria's tolerance in combined standard errors: 0 < value < inf",
                     type: number, $ref: "#/$defs/positive"}
      fit_chi2_max: {description: "chi^2 / n of 'fits well': 0 < value < inf", type: number,
                     $ref: "#/$defs/positive"}
  evidence_scene:
    description: "a scene of one value per key (phi aside): all ten Scene keys"
    $ref: "#/$defs/scene"
    properties:
      D: {description: "dimension D: 2 or 3, a single value", type: integer}
      e: {description: "restitution coefficient e: a single number, 0 < e <= 1", type: number}
      nu: {description: "packing fraction nu: a single number below close packing", type: number}
      N: {description: "number of small grains N: a single number, 0 < N < inf", type: number}
      r0_ratio: {description: "r0_ratio = r0/r_I: a single number, 1 < r0_ratio < inf", type: number}
      r_F: {description: "small-grain radius r_F [cm]: a single number, 0 < r_F < inf", type: number}
      rho: {description: "material density rho [g/cm^3]: a single number, 0 < rho < inf", type: number}
      T0: {description: "boundary granular temperature T0 [erg]: a single number, 0 < T0 < inf", type: number}
      g: {description: "gravity g [cm/s^2]: a single number, 0 < g < inf", type: number}
  evidence_fields:
    description: "a non-empty list of temperature fields: linearised, exact"
    type: array
    minItems: 1
    uniqueItems: true
    items: {enum: [linearised, exact]}
  evidence_expansions:
    description: "a non-empty list of forms of C(nu): printed, corrected"
    type: array
    minItems: 1
    uniqueItems: true
    items: {enum: [printed, corrected]}
  evidence_sweep_scene:
    description: "a scene: all ten Scene keys; e, like phi, may also be a range {start, stop, num}"
    type: object
    additionalProperties: false
    required: [D, e, nu, phi, N, r0_ratio, r_F, rho, T0, g]
    properties:
      D: {$ref: "#/$defs/scene/properties/D"}
      e:
        description: "restitution coefficient e: 0 < e <= 1; a number, a list or {start, stop, num}"
        anyOf:
          - {$ref: "#/$defs/scene/properties/e"}
          - $ref: "#/$defs/range"
            properties:
              start: {$ref: "#/$defs/e"}
              stop: {$ref: "#/$defs/e"}
      nu: {$ref: "#/$defs/scene/properties/nu"}
      phi: {$ref: "#/$defs/scene/properties/phi"}
      N: {$ref: "#/$defs/scene/properties/N"}
      r0_ratio: {$ref: "#/$defs/scene/properties/r0_ratio"}
      r_F: {$ref: "#/$defs/scene/properties/r_F"}
      rho: {$ref: "#/$defs/scene/properties/rho"}
      T0: {$ref: "#/$defs/scene/properties/T0"}
      g: {$ref: "#/$defs/scene/properties/g"}
    allOf:
      - {$ref: "#/$defs/scene/allOf/0"}

  # ---- methods (docs/methods.md; workflow/rules/methods.smk) ---------------------------------
  methods:
    description: "the scenes of the speed/accuracy chart and the stability map"
    type: object
    additionalProperties: false
    required: [speed_accuracy, stability_map]
    properties:
      speed_accuracy:
        type: object
        additionalProperties: false
        required: [scene, field]
        properties:
          scene: {$ref: "#/$defs/scene"}
          field: {$ref: "#/$defs/evidence_fields"}
      stability_map:
        type: object
        additionalProperties: false
        required: [scene, field, grid]
        properties:
          scene: {$ref: "#/$defs/scene"}
          field: {$ref: "#/$defs/evidence_fields"}
          grid:
            description: "the map's logarithmic grid: one_minus_e and phi as {start, stop, num}, ends included"
            type: object
            additionalProperties: false
            required: [one_minus_e, phi]
            properties:
              one_minus_e:
                description: "1 - e: {start, stop, num} with 0 < start < stop < 1"
                $ref: "#/$defs/range"
                properties:
                  start: {exclusiveMinimum: 0, exclusiveMaximum: 1}
                  stop: {exclusiveMinimum: 0, exclusiveMaximum: 1}
              phi:
                description: "size ratio phi: {start, stop, num} with 0 < start < stop < inf"
                $ref: "#/$defs/range"
                properties:
                  start: {exclusiveMinimum: 0}
                  stop: {exclusiveMinimum: 0}
      ladder_stability:
        description: "the ladder's stability map (workflow/rules/ladder_stability.smk)"
        type: object
        additionalProperties: false
        required: [scene, levels, grid, rtol]
        properties:
          scene: {$ref: "#/$defs/scene"}
          levels:
            description: "numerical levels of brazilnut.ladder: density, surface, inelastic"
            type: array
            minItems: 1
            items: {enum: [density, surface, inelastic]}
          grid:
            description: "lists of phi (> 0), e (0 < e <= 1) and nu (0 < nu < close packing in 3D) values"
            type: object
            additionalProperties: false
            required: [phi, e, nu]
            properties:
              phi: {type: array, minItems: 1, items: {type: number, exclusiveMinimum: 0}}
              e: {type: array, minItems: 1, items: {type: number, exclusiveMinimum: 0, maximum: 1}}
              nu: {type: array, minItems: 1, items: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 0.7404804896930609}}
          rtol: {description: "ok: within rtol of a solve at twice the degree, 0 < rtol < 1", type: number,
                 exclusiveMinimum: 0, exclusiveMaximum: 1}

  # ---- DEM stage (workflow/rules/dem.smk) ---------------------------------------------
  # Types and ranges here; brazilnut.dem.Bed checks what depends on several keys (the bed
  # large enough for phi, the timestep below the stable limit) when the workflow is parsed.
  dem_bed:
    type: object
    properties:
      D: {description: "dimension of the bed: 2 or 3", enum: [2, 3]}
      e: {description: "normal restitution coefficient: 0 < e <= 1", type: number, exclusiveMinimum: 0, maximum: 1}
      contact: {description: "normal contact model of pair_style granular: hooke", enum: [hooke]}
      kn: {description: "normal stiffness [dyn/cm]: 0 < kn < inf", type: number, $ref: "#/$defs/positive"}
      tangential: {description: "tangential model: linear_history or linear_nohistory", enum: [linear_history, linear_nohistory]}
      kt_ratio: {description: "k_t / k_n: 0 < kt_ratio <= 1", type: number, exclusiveMinimum: 0, maximum: 1}
      friction: {description: "Coulomb friction coefficient: 0 <= friction < inf", type: number, minimum: 0, maximum: 1.0e+300}
      r_F: {description: "mean grain radius [cm]: 0 < r_F < inf", type: number, $ref: "#/$defs/positive"}
      rho: {description: "material density [g/cm^3]: 0 < rho < inf", type: number, $ref: "#/$defs/positive"}
      polydispersity: {description: "relative half-width of the diameters: 0 <= p < 0.5", type: number, minimum: 0, exclusiveMaximum: 0.5}
      width: {description: "cell width in grain diameters: an integer >= 1", type: integer, minimum: 1}
      depth: {description: "layers of grains poured: an integer >= 1", type: integer, minimum: 1}
      sides: {description: "side boundary: periodic or walls", enum: [periodic, walls]}
      floor: {description: "floor: rough (glued grains) or flat", enum: [rough, flat]}
      f_hz: {description: "drive frequency [Hz]: 0 < f < inf", type: number, $ref: "#/$defs/positive"}
      Gamma: {description: "dimensionless acceleration A (2 pi f)^2 / g: Gamma > 1", type: number, exclusiveMinimum: 1, maximum: 1.0e+300}
      sim_time_s: {description: "vibrated time [s]: 0 < t < inf", type: number, $ref: "#/$defs/positive"}
      settle_time_s: {description: "settling time before the drive [s]: 0 <= t < inf", type: number, minimum: 0, maximum: 1.0e+300}
      dt_fraction: {description: "timestep / binary contact time: 0 < dt_fraction < stable limit (about 0.64)", type: number, $ref: "#/$defs/positive"}
      frames_per_period: {description: "frames at fixed phases per drive period: an integer >= 2", type: integer, minimum: 2}
      lattice_spacing: {description: "poured lattice spacing in largest grain diameters: >= 1", type: number, minimum: 1, maximum: 1.0e+300}
      g: {description: "gravity [cm/s^2]: 0 < g < inf", type: number, $ref: "#/$defs/positive"}
  dem:
    description: "the DEM stage: engine, default bed, geometries (each with phi and seeds), analysis"
    type: object
    additionalProperties: false
    required: [engine, defaults, geometries, analysis]
    properties:
      engine:
        type: object
        additionalProperties: false
        required: [ranks]
        properties:
          ranks: {description: "MPI ranks per run: an integer >= 1", type: integer, minimum: 1}
      defaults:
        $ref: "#/$defs/dem_bed"
        unevaluatedProperties: false
        required: [D, e, contact, kn, tangential, kt_ratio, friction, r_F, rho, polydispersity, width, depth,
                   sides, floor, f_hz, Gamma, sim_time_s, settle_time_s, dt_fraction, frames_per_period,
                   lattice_spacing, g]
      geometries:
        description: "named beds: each overrides keys of defaults and lists phi and seeds"
        type: object
        minProperties: 1
        propertyNames: {pattern: "^[A-Za-z0-9]+(_[A-Za-z0-9]+)*$"}
        additionalProperties:
          type: object
          required: [phi, seeds]
          $ref: "#/$defs/dem_bed"
          unevaluatedProperties: false
          properties:
            phi: {description: "intruder size ratios: a non-empty list of numbers >= 1", type: array, minItems: 1, uniqueItems: true, items: {type: number, minimum: 1, maximum: 1.0e+300}}
            seeds: {description: "seeds: a non-empty list of distinct positive integers", type: array, minItems: 1, uniqueItems: true, items: {type: integer, minimum: 1}}
      scan:
        description: "the (f, Gamma) scan that chose the drive: phi, seed, sim_time_s, points [[f_hz, Gamma], ...]"
        type: object
        additionalProperties: false
        required: [phi, seed, sim_time_s, points]
        properties:
          phi: {description: "the scanned intruder's phi: >= 1", type: number, minimum: 1, maximum: 1.0e+300}
          seed: {description: "seed: a positive integer", type: integer, minimum: 1}
          sim_time_s: {description: "vibrated time [s]: 0 < t < inf", type: number, $ref: "#/$defs/positive"}
          points:
            description: "pairs [f_hz, Gamma] with f > 0 and Gamma > 1"
            type: array
            minItems: 1
            items: {type: array, minItems: 2, maxItems: 2, prefixItems: [{type: number, exclusiveMinimum: 0}, {type: number, exclusiveMinimum: 1}]}
      analysis:
        type: object
        additionalProperties: false
        required: [transient_s, r0_ratio]
        properties:
          transient_s: {description: "start of the measured part [s]: 0 <= t < inf", type: number, minimum: 0, maximum: 1.0e+300}
          r0_ratio: {description: "r0 / r_I of the shell and far regions: 1 < r0_ratio < inf", type: number, exclusiveMinimum: 1, maximum: 1.0e+300}
  # ---- the paper's scene in the DEM (workflow/rules/dem_scene.smk) -------------------------------------
  # The keys' ranges are GasBox's (src/brazilnut/dem/gas.py), which checks every run at parse time.
  dem_scene:
    description: "the paper's scene in the DEM: engine, default box, seeds, analysis, points, variants"
    type: object
    additionalProperties: false
    required: [engine, defaults, seeds, analysis, points, variants_at, variants]
    properties:
      engine:
        type: object
        additionalProperties: false
        required: [ranks]
        properties:
          ranks: {description: "MPI ranks per run: an integer >= 1", type: integer, minimum: 1}
      defaults:
        type: object
        additionalProperties: false
        required: [kn, friction, r_F, rho, T_set_erg, thermostat_damp_s, thermostat_zero, margin, box_d, r0_ratio, dt_fraction,
                   melt_s, sim_time_s, measured_from_s, frame_every_s]
        properties:
          kn: {type: number}
          friction: {type: number}
          r_F: {type: number}
          rho: {type: number}
          T_set_erg: {type: number}
          thermostat_damp_s: {type: number}
          thermostat_zero: {type: boolean}
          margin: {type: number}
          box_d: {type: [number, "null"]}
          r0_ratio: {type: [number, "null"]}
          dt_fraction: {type: number}
          melt_s: {type: number}
          sim_time_s: {type: number}
          measured_from_s: {type: number}
          frame_every_s: {type: number}
      seeds: {description: "seeds: a non-empty list of distinct positive integers", type: array, minItems: 1, uniqueItems: true, items: {type: integer, minimum: 1}}
      analysis:
        type: object
        additionalProperties: false
        required: [blocks, relaxation_window_s, se_criterion]
        properties:
          blocks: {description: "blocks of frames per run: an integer >= 2", type: integer, minimum: 2}
          relaxation_window_s: {type: number, exclusiveMinimum: 0}
          se_criterion: {description: "the claims' tolerance in combined standard errors: > 0", type: number, exclusiveMinimum: 0}
      points:
        description: "named groups of points: D, nu, e (a number or a list), phi (a list), stage"
        type: object
        minProperties: 1
        additionalProperties:
          type: object
          additionalProperties: false
          required: [D, nu, e, phi]
          properties:
            D: {enum: [2, 3]}
            nu: {type: number}
            e: {type: [number, array]}
            phi: {type: array, minItems: 1, items: {type: number}}
            stage: {type: integer, minimum: 1}
      variants_at:
        type: object
        additionalProperties: false
        required: [D, phi, e, nu]
        properties:
          D: {enum: [2, 3]}
          phi: {type: number}
          e: {type: number}
          nu: {type: number}
      variants:
        description: "named variants at variants_at: each changes keys of defaults (held: the intruder not integrated)"
        type: object
        additionalProperties: {type: object}

  # ---- the bed under gravity in the DEM (workflow/rules/dem_gravity.smk) ---------------------------------
  # The keys' ranges are GravityBed's (src/brazilnut/dem/gravity.py), which checks every run at parse time.
  dem_gravity:
    description: "the bed under gravity in the DEM: engine, default bed, drives, seeds, analysis, scan, points, releases, friction, variants"
    type: object
    additionalProperties: false
    required: [engine, defaults, drives, seeds, analysis, points]
    properties:
      engine:
        type: object
        additionalProperties: false
        required: [ranks]
        properties:
          ranks: {description: "MPI ranks per run: an integer >= 1", type: integer, minimum: 1}
      defaults:
        description: "every key of a bed but its point (D, drive, phi, s, e), seed and mode"
        type: object
        additionalProperties: false
        required: [n_grains, width_d, ceiling_d, r_F, rho, g, kn, dt_fraction, T_bath_erg, bath_damp_s, Gamma, f_hz,
                   warmup_s, sim_time_s, frame_every_s, chunk_s, force_every, hold_d, releases, release_s, return_s,
                   rest_s, push_g]
        properties:
          n_grains: {type: integer}
          width_d: {type: number}
          ceiling_d: {type: number}
          r_F: {type: number}
          rho: {type: number}
          g: {type: number}
          kn: {type: number}
          dt_fraction: {type: number}
          T_bath_erg: {type: number}
          bath_damp_s: {type: number}
          Gamma: {type: number}
          f_hz: {type: number}
          warmup_s: {type: number}
          sim_time_s: {type: number}
          frame_every_s: {type: number}
          chunk_s: {type: number}
          force_every: {type: integer}
          hold_d: {type: [number, "null"]}
          releases: {type: integer}
          release_s: {type: number}
          return_s: {type: number}
          rest_s: {type: number}
          push_g: {type: number}
      drives:
        description: "per drive (bath, vibrated), keys of defaults it changes"
        type: object
        additionalProperties: false
        properties:
          bath: {type: object}
          vibrated: {type: object}
      seeds: {description: "seeds: a non-empty list of distinct positive integers", type: array, minItems: 1, uniqueItems: true, items: {type: integer, minimum: 1}}
      close_seeds: {description: "the seeds of the points where the verdict is close", type: array, minItems: 1, uniqueItems: true, items: {type: integer, minimum: 1}}
      not_run:
        description: "runs of the sweep the engine cannot complete at the bed's contact parameters: run name -> why (a non-empty string)"
        type: object
        additionalProperties: {type: string, minLength: 1}
      analysis:
        type: object
        additionalProperties: false
        required: [se_criterion, force_margin_d, release_window]
        properties:
          se_criterion: {description: "verdicts' tolerance in combined standard errors: > 0", type: number, exclusiveMinimum: 0}
          force_margin_d: {description: "grain diameters above the floor's reach + r_I where the force balance is judged: >= 0", type: number, minimum: 0}
          release_window: {description: "u_s's window: fractions 0 <= lo < hi <= 1 of the way to the steady height", type: array, minItems: 2, maxItems: 2, items: {type: number, minimum: 0, maximum: 1}}
      scan:
        type: object
        additionalProperties: false
        required: [at, states]
        properties:
          at: {type: object}
          keys: {type: object}
          states: {type: array, minItems: 1, items: {type: object, required: [Gamma, f_hz]}}
          stage: {type: integer, minimum: 1}
      points:
        description: "named groups: D, drive, e, s (phi -> list of s), close (phi -> the s run with close_seeds), keys, stage"
        type: object
        minProperties: 1
        additionalProperties:
          type: object
          additionalProperties: false
          required: [D, drive, e, s]
          properties:
            D: {enum: [2, 3]}
            drive: {enum: [bath, vibrated]}
            e: {type: number}
            s: {type: object}
            close: {type: object}
            keys: {type: object}
            stage: {type: integer, minimum: 1}
            close_stage: {description: "the stage of the close points' further seeds (default: stage)", type: integer, minimum: 1}
            close_added: {description: "phi -> the s found nearest s* after close was run, also run with close_seeds", type: object}
            close_added_stage: {description: "the stage of close_added's further seeds (default: close_stage)", type: integer, minimum: 1}
      releases:
        description: "named groups of release points: D, drive, e, at (phi -> list of {s, hold_d, ...}), keys, stage"
        type: object
        additionalProperties:
          type: object
          additionalProperties: false
          required: [D, drive, e, at]
          properties:
            D: {enum: [2, 3]}
            drive: {enum: [bath, vibrated]}
            e: {type: number}
            at: {type: object}
            keys: {type: object}
            stage: {type: integer, minimum: 1}
      friction:
        description: "named friction points: D, drive, e, phi, s, heights_d (the intruder's centre), keys, stage"
        type: object
        additionalProperties:
          type: object
          additionalProperties: false
          required: [D, drive, e, phi, s, heights_d]
          properties:
            D: {enum: [2, 3]}
            drive: {enum: [bath, vibrated]}
            e: {type: number}
            phi: {type: number}
            s: {type: number}
            heights_d: {type: array, minItems: 1, items: {type: number}}
            keys: {type: object}
            stage: {type: integer, minimum: 1}
      variants:
        description: "named variants (the convergence study): at (D, drive, phi, s, e), the keys they change, stage"
        type: object
        additionalProperties:
          type: object
          required: [at]

  # ---- the homogeneous cooling state in the DEM (workflow/rules/dem_cooling.smk) ----------------------
  # The keys' ranges are CoolingBox's (src/brazilnut/dem/cooling.py), which checks every run at parse time.
  dem_cooling:
    description: "the homogeneous cooling state in the DEM: engine, default box, seeds, analysis, points"
    type: object
    additionalProperties: false
    required: [engine, defaults, seeds, analysis, points]
    properties:
      engine:
        type: object
        additionalProperties: false
        required: [ranks]
        properties:
          ranks: {description: "MPI ranks per run: an integer >= 1", type: integer, minimum: 1}
      defaults:
        type: object
        additionalProperties: false
        required: [n_grains, kn, friction, r_F, rho, T_set_erg, thermostat_damp_s, dt_fraction, melt_s, sim_time_s,
                   length_factor, samples]
        properties:
          n_grains: {description: "grains per box: an integer >= 1000", type: integer, minimum: 1000}
          kn: {type: number}
          friction: {type: number}
          r_F: {type: number}
          rho: {type: number}
          T_set_erg: {type: number}
          thermostat_damp_s: {type: number}
          dt_fraction: {type: number}
          melt_s: {type: number}
          sim_time_s: {type: [number, "null"]}
          length_factor: {type: number}
          samples: {type: integer}
      seeds: {description: "seeds: at least three distinct positive integers", type: array, minItems: 3, uniqueItems: true, items: {type: integer, minimum: 1}}
      analysis:
        type: object
        additionalProperties: false
        required: [T_end_fraction, se_criterion]
        properties:
          T_end_fraction: {description: "the fit's window, T > T_end_fraction T0: 0 < it < 1", type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
          se_criterion: {description: "agreement in combined standard errors: > 0", type: number, exclusiveMinimum: 0}
      points:
        description: "named groups of points: D, nu, e (a list), kn (a list, optional), and keys of defaults"
        type: object
        minProperties: 1
        additionalProperties:
          type: object
          required: [D, nu, e]
          properties:
            D: {enum: [2, 3]}
            nu: {type: number}
            e: {type: array, minItems: 1, items: {type: number}}
            kn: {type: array, minItems: 1, items: {type: number}}

  # ---- the drag on the intruder in the DEM (workflow/rules/dem_drag.smk) ------------------------------
  # A run's box is the scene's (dem_scene: defaults) under these keys; GasBox (src/brazilnut/dem/gas.py)
  # checks every run at parse time.
  dem_drag:
    description: "the drag on the intruder in the DEM: engine, keys of a box over the scene's defaults, seed, analysis, points"
    type: object
    additionalProperties: false
    required: [engine, defaults, seed, analysis, points]
    properties:
      engine:
        type: object
        additionalProperties: false
        required: [ranks]
        properties:
          ranks: {description: "MPI ranks per run: an integer >= 1", type: integer, minimum: 1}
      defaults:
        description: "keys of a box (GasBox) over the scene's defaults"
        type: object
        propertyNames: {enum: [kn, friction, r_F, rho, T_set_erg, thermostat_damp_s, thermostat_zero, margin, box_d,
                               dt_fraction, melt_s, sim_time_s, measured_from_s, frame_every_s, series_every_s]}
        required: [series_every_s]
      seed: {description: "the first force's seed: a positive integer", type: integer, minimum: 1}
      analysis:
        type: object
        additionalProperties: false
        required: [blocks, cutoff_factor, window_s, se_criterion]
        properties:
          blocks: {description: "blocks per run: an integer >= 2", type: integer, minimum: 2}
          cutoff_factor: {description: "the autocorrelation's cutoff in its correlation times: > 0", type: number, exclusiveMinimum: 0}
          window_s: {type: number, exclusiveMinimum: 0}
          se_criterion: {description: "the claims' tolerance in combined standard errors: > 0", type: number, exclusiveMinimum: 0}
      points:
        description: "named points: D, phi, nu, e, r0_ratio, forces (a list, dyn), sim_time_s (a number or one per force), stage"
        type: object
        minProperties: 1
        additionalProperties:
          type: object
          required: [D, phi, nu, e, r0_ratio, forces]
          properties:
            D: {enum: [2, 3]}
            phi: {type: number}
            nu: {type: number}
            e: {type: number}
            r0_ratio: {type: number}
            forces: {type: array, minItems: 1, items: {type: number}}
            sim_time_s: {type: [number, array]}
            stage: {type: integer, minimum: 1}
