$schema: "https://json-schema.org/draft/2020-12/schema"
description: Study configuration of the cornering pipeline (config/config.yaml).
type: object
additionalProperties: false
definitions:
  grid:
    type: string
    pattern: '^\s*-?[0-9.]+\s*:\s*-?[0-9.]+\s*:\s*-?[0-9.]+\s*$'
    description: a grid "start:stop:step" of three numbers
  vehicle_id:
    type: string
    pattern: '^[A-Za-z0-9_][A-Za-z0-9_.-]*$'
    description: a vehicle id (file name without .yaml, letters, digits, _ . -)
  name:
    type: string
    pattern: '^[A-Za-z0-9_]+$'
    description: a name of letters, digits and _
  number:
    type: number
    description: a number
  positive:
    type: number
    exclusiveMinimum: 0
    description: a number > 0
  radii:
    type: array
    minItems: 1
    items: {$ref: "#/definitions/positive"}
    description: a non-empty list of radii > 0 (m)
  point:
    type: object
    additionalProperties: false
    required: [x, y, z]
    properties:
      x: {$ref: "#/definitions/number"}
      y: {$ref: "#/definitions/number"}
      z: {$ref: "#/definitions/positive"}
  body:
    type: object
    additionalProperties: false
    required: [mass, x, y, z]
    properties:
      mass: {$ref: "#/definitions/positive"}
      x: {$ref: "#/definitions/number"}
      y: {$ref: "#/definitions/number"}
      z: {$ref: "#/definitions/positive"}
      I:
        type: array
        items: {type: number, minimum: 0}
        minItems: 3
        maxItems: 3
        description: three principal inertias >= 0 (kg m^2)
  geometry:
    type: string
    enum: [thesis, exact]
  equations:
    type: string
    enum: [printed, appendix]
  label:
    type: string
    minLength: 1
    description: a non-empty label
  advisor_run:
    type: object
    additionalProperties: false
    required: [vehicle, targets]
    description: one advisor run, {vehicle, targets, free, fixed, ranges, spread, method, front,
      uncertainty_draws}
    properties:
      vehicle: {$ref: "#/definitions/vehicle_id"}
      targets:
        type: object
        minProperties: 1
        description: "a mapping metric -> one of {change: -20%}, {at_least: X}, {at_most: X},
          {not_worse: true}"
      free:
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: string}
        description: a list of distinct design parameters
        # solver.studies.advisor.DEFAULT_FREE (tests/test_advisor_pipeline.py keeps them equal)
        default: [p, a_n, epsilon_deg, m_f, m_r, b_r, h_r, e_f, l_z, r_f, r_r, t_f, t_r]
      fixed:
        type: array
        uniqueItems: true
        items: {type: string}
        default: []
        description: a list of design parameters that must not move
      ranges:
        type: object
        default: {}
        additionalProperties:
          type: array
          items: {type: number}
          minItems: 2
          maxItems: 2
          description: "[lower, upper] in the parameter's unit"
      spread:
        type: number
        exclusiveMinimum: 0
        exclusiveMaximum: 1
        default: 0.15
        description: a relative spread in (0, 1); the bounds are base x (1 -+ spread) cut by the
          usual range
      method: {enum: [slsqp, differential_evolution], default: slsqp}
      uncertainty_draws:
        type: integer
        minimum: 0
        default: 32
        description: an integer >= 0, the draws of the check across the uncertainty (0 = no check)
      front:
        type: object
        additionalProperties: false
        default: {}
        properties:
          metrics:
            type: array
            minItems: 2
            maxItems: 2
            items: {type: string}
            default: [max_lateral_accel_g_R10, torque_gradient_Nm_per_g_V50]
            description: two designer metric names with a better direction
          population: {type: integer, minimum: 8, default: 80, description: an integer >= 8}
          generations: {type: integer, minimum: 1, default: 60, description: an integer >= 1}
required: [vehicles_dir, maps]
properties:
  vehicles_dir:
    type: string
    minLength: 1
    description: a directory of vehicle files
  maps:
    type: object
    additionalProperties: false
    required: [roll_deg, radius_m]
    properties:
      roll_deg: {$ref: "#/definitions/grid"}
      radius_m: {$ref: "#/definitions/grid"}
      chart_speed_kmh:
        type: array
        items: {type: number, minimum: 0}
        minItems: 2
        maxItems: 2
        default: [0, 120]
        description: a speed axis [min, max] in km/h
      geometry: {$ref: "#/definitions/geometry", default: exact}
      equations: {$ref: "#/definitions/equations", default: printed}
  line_radii_m: {$ref: "#/definitions/radii", default: [50, 150]}
  comparison_radii_m: {$ref: "#/definitions/radii", default: [10, 50, 150]}
  # The corners of the designer metrics (solver/studies/design_metrics.py, docs/MODEL.md
  # "Designer metrics"): the dashboard, Table 5.1, the uncertainty and the tornado read them.
  metrics:
    type: object
    additionalProperties: false
    properties:
      speeds_kmh:
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: number, exclusiveMinimum: 0, maximum: 300, description: "a speed in km/h, 0 < V <= 300"}
        default: [30, 50, 80]
      lateral_accels_g:
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: number, exclusiveMinimum: 0, maximum: 1.5, description: "a lateral acceleration in g, 0 < a_y <= 1.5"}
        default: [0.1, 0.2, 0.3]
      limit_radii_m: {$ref: "#/definitions/radii", default: [10, 50]}
      line_radius_m: {$ref: "#/definitions/positive", default: 50}
      roll_corners:
        type: array
        items:
          type: object
          additionalProperties: false
          required: [radius_m, roll_deg]
          properties:
            radius_m: {$ref: "#/definitions/positive"}
            roll_deg: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 90, description: "a roll angle in deg, 0 < roll < 90"}
        default: [{radius_m: 30, roll_deg: 15}]
    default: {}
  comparison:
    type: object
    additionalProperties: false
    properties:
      enabled: {type: boolean, default: true}
      empty: {type: boolean, default: true}
    default: {}
  perturbation:
    type: object
    additionalProperties: false
    required: [base, parameters, factors]
    properties:
      enabled: {type: boolean, default: true}
      base: {$ref: "#/definitions/vehicle_id"}
      parameters:
        type: array
        items:
          type: string
          enum: [p, epsilon, a_n, r_f, r_r, m_f, m_r, C_lambda_f, C_lambda_r, C_lambda_f_decoupled, C_lambda_r_decoupled]
        uniqueItems: true
      factors:
        type: array
        items: {$ref: "#/definitions/positive"}
        description: a list of factors > 0
      extra_factors:
        type: object
        propertyNames:
          enum: [p, epsilon, a_n, r_f, r_r, m_f, m_r, C_lambda_f, C_lambda_r, C_lambda_f_decoupled, C_lambda_r_decoupled]
        additionalProperties:
          type: array
          items: {$ref: "#/definitions/positive"}
        default: {}
  powertrain:
    type: object
    additionalProperties: false
    required: [base, bodies, battery_mass, positions, variants]
    properties:
      enabled: {type: boolean, default: true}
      base: {$ref: "#/definitions/vehicle_id"}
      bodies:
        type: object
        propertyNames: {$ref: "#/definitions/name"}
        additionalProperties: {$ref: "#/definitions/body"}
      battery_mass: {$ref: "#/definitions/positive"}
      positions:
        type: object
        propertyNames: {$ref: "#/definitions/name"}
        additionalProperties:
          type: array
          items: {$ref: "#/definitions/point"}
      hub_motor_spin_inertia:
        type: [number, "null"]
        exclusiveMinimum: 0
        default: null
        description: a spin inertia > 0 (kg m^2) or null
      variants:
        type: object
        propertyNames: {$ref: "#/definitions/name"}
        additionalProperties:
          type: object
          additionalProperties: false
          required: [label]
          properties:
            label: {$ref: "#/definitions/label"}
            remove: {type: array, items: {$ref: "#/definitions/name"}, default: []}
            add: {type: array, items: {$ref: "#/definitions/name"}, default: []}
            batteries: {type: [string, "null"], default: null}
  posture:
    type: object
    additionalProperties: false
    required: [base, hip_x, hip_z, moving_fraction, variants]
    properties:
      enabled: {type: boolean, default: true}
      base: {$ref: "#/definitions/vehicle_id"}
      hip_x: {$ref: "#/definitions/number"}
      hip_z: {$ref: "#/definitions/positive"}
      moving_fraction:
        type: number
        exclusiveMinimum: 0
        maximum: 1
        description: a fraction in (0, 1]
      speed_check:
        type: object
        additionalProperties: false
        properties:
          roll_deg: {type: number, minimum: 0, exclusiveMaximum: 90, description: "a roll angle in [0, 90) deg"}
          radius_m: {$ref: "#/definitions/positive"}
        default: {roll_deg: 15, radius_m: 30}
      variants:
        type: object
        propertyNames: {$ref: "#/definitions/name"}
        additionalProperties:
          type: object
          additionalProperties: false
          required: [label, pitch_deg, lean_deg]
          properties:
            label: {$ref: "#/definitions/label"}
            pitch_deg: {type: number, minimum: -90, maximum: 90, description: "an angle in [-90, 90] deg"}
            lean_deg: {type: number, minimum: -90, maximum: 90, description: "an angle in [-90, 90] deg"}
  camber:
    type: object
    additionalProperties: false
    required: [base, bank_deg]
    properties:
      enabled: {type: boolean, default: true}
      base: {$ref: "#/definitions/vehicle_id"}
      bank_deg: {type: number, exclusiveMinimum: -45, exclusiveMaximum: 45, description: "a bank angle in (-45, 45) deg"}
      roll_deg: {$ref: "#/definitions/grid"}
      sweep_deg: {$ref: "#/definitions/grid"}
  options:
    type: object
    additionalProperties: false
    required: [vehicles, runs]
    properties:
      enabled: {type: boolean, default: true}
      vehicles: {type: array, items: {$ref: "#/definitions/vehicle_id"}}
      runs:
        type: array
        items:
          type: object
          additionalProperties: false
          required: [geometry, equations]
          properties:
            geometry: {$ref: "#/definitions/geometry"}
            equations: {$ref: "#/definitions/equations"}
  reproduction:
    type: object
    additionalProperties: false
    required: [calibration_vehicle, calibration_phi10_deg]
    properties:
      enabled: {type: boolean, default: true}
      calibration_vehicle: {$ref: "#/definitions/vehicle_id"}
      calibration_phi10_deg: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 90, description: "a roll angle in (0, 90) deg"}
      vehicles: {type: array, items: {$ref: "#/definitions/vehicle_id"}, default: [], description: "vehicle ids"}
      speed_check:
        type: object
        additionalProperties: false
        required: [roll_deg, radius_m]
        properties:
          roll_deg: {type: number, exclusiveMinimum: -90, exclusiveMaximum: 90}
          radius_m: {type: number, exclusiveMinimum: 0}
        default: {roll_deg: 15, radius_m: 30}
  measurements_dir:
    type: string
    default: config/measurements
    description: a folder of measurement files <vehicle_id>/<test>.csv (model against measurement)
  calibration:
    type: object
    additionalProperties: false
    default: {}
    description: the fit of each vehicle that has measurement files (solver/studies/fitting.py)
    properties:
      parameters:
        type: object
        minProperties: 1
        description: vehicle keys to fit (or N0 for N0_f = N0_r), each with bounds [low, high]
        additionalProperties:
          type: array
          items: {type: number}
          minItems: 2
          maxItems: 2
          description: bounds [low, high] of a fitted parameter
        default: {N0_f: [20.0, 2000.0], N0_r: [20.0, 2000.0], C_phi_f: [0.0, 0.2], t0_f: [0.0, 0.05], M1_f: [0.0, 0.1]}
      weights:
        type: object
        description: weight of each measured output in the fit (0 leaves it out)
        additionalProperties: {type: number, minimum: 0, description: "a weight >= 0"}
        default: {roll_deg: 1.0, steer_deg: 1.0, steering_torque_Nm: 1.0}
      scales:
        type: object
        description: standard deviation assumed for an output where a file has no <output>_sd column
        additionalProperties: {type: number, exclusiveMinimum: 0, description: "a standard deviation > 0"}
        default: {roll_deg: 0.5, steer_deg: 0.1, steering_torque_Nm: 1.0}
  limits:
    type: object
    additionalProperties: false
    description: the exact limits of the validation chapter (results/tables/limits.csv)
    default: {}
    properties:
      vehicle:
        $ref: "#/definitions/vehicle_id"
        default: grand_king
        description: "the vehicle whose tyres are thinned (if absent from vehicles_dir: its first file)"
      whipple_roll_deg: {$ref: "#/definitions/positive", default: 0.2}
      whipple_speeds_mps:
        type: array
        minItems: 1
        items: {$ref: "#/definitions/positive"}
        default: [2.0, 3.0, 4.5, 6.0, 8.0, 10.0]
        description: a non-empty list of speeds > 0 (m/s)
      thin_radius_m: {$ref: "#/definitions/positive", default: 50.0}
      thin_roll_deg:
        type: array
        minItems: 1
        items: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 90}
        default: [5.0, 10.0, 15.0, 20.0, 25.0]
        description: a non-empty list of roll angles in (0, 90) deg
  sensitivity:
    type: object
    additionalProperties: false
    description: global sensitivity of the handling outputs (issue 9)
    properties:
      enabled: {type: boolean, default: true}
      base: {$ref: "#/definitions/vehicle_id", default: grand_king}
      parameters:
        type: array
        minItems: 2
        uniqueItems: true
        items: {type: string}
        description: a list of at least two distinct numeric vehicle parameters, the tensor
          scales I_f_scale / I_r_scale (each body's moments and product times one factor) or
          the crown radii t_f / t_r (t = r - rho; rho follows the sampled r and t)
        # every continuous vehicle and tyre parameter a designer chooses; a tyre is its wheel
        # radius r and crown radius t, each varied on its own (rho = r - t follows); each body's
        # inertia moments vary as one tensor (solver.studies.sensitivity.TENSOR_SCALES): one by
        # one they break the triangle inequality in 42 % of the samples
        default: [m_f, m_r, I_f_scale, I_r_scale, I_wf, I_wr, p, a_n, epsilon_deg, r_f, r_r,
                  t_f, t_r, b_r, h_r, e_f, l_z, mu_f, f_w_f, f_w_r, C_lambda_scale_f,
                  C_lambda_scale_r, C_phi_f, C_phi_r, t0_f, t0_r, M1_f, M1_r]
      spread:
        type: number
        exclusiveMinimum: 0
        exclusiveMaximum: 1
        default: 0.2
        description: a relative spread in (0, 1); the bounds are nominal x (1 -+ spread)
          intersected with the vehicle schema's usual range (x-usual) of each key
      ranges:
        type: object
        default: {}
        additionalProperties:
          type: array
          items: {type: number}
          minItems: 2
          maxItems: 2
          description: "[lower, upper] in the parameter's unit"
      outputs:
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: string}
        description: a list of designer metric names (docs/MODEL.md, "Designer metrics"),
          such as max_lateral_accel_g_R10 or torque_gradient_Nm_per_g_V50
        # the thesis's phi10 and corner, the page-one metrics; not the steering ratio, whose
        # variance a few samples near the delta = 0 line carry (no reliable indices)
        default: [phi10_deg, max_lateral_accel_g_R10, torque_Nm_R30_phi15,
                  torque_gradient_Nm_per_g_V50, steer_gradient_deg_per_g_V50,
                  delta0_speed_kmh_R50]
      sample_size: {type: integer, minimum: 8, default: 1024, description: "a power of two >= 8"}
      chunks: {type: integer, minimum: 1, default: 4, description: an integer >= 1}
      seed: {type: integer, minimum: 0, default: 2009}
      confidence: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1, default: 0.95}
      bootstrap_resamples: {type: integer, minimum: 10, default: 200}
      phi10_resolution_deg: {$ref: "#/definitions/positive", default: 0.01}
      morris_trajectories: {type: integer, minimum: 2, default: 20}
      morris_levels: {type: integer, minimum: 2, default: 4}
      tornado_spread:
        type: number
        exclusiveMinimum: 0
        exclusiveMaximum: 1
        default: 0.2
        description: a relative spread in (0, 1)
  report:
    type: object
    additionalProperties: false
    properties:
      # one colour range per difference quantity for the whole report; a key not given keeps
      # the default of workflow/scripts/lib/report/scales.py (where each is argued)
      scales:
        type: object
        additionalProperties: false
        properties:
          d_tau: {$ref: "#/definitions/positive"}
          d_inv_xi: {$ref: "#/definitions/positive"}
          d_roll: {$ref: "#/definitions/positive"}
        default: {}
    default: {}
  uncertainty:
    type: object
    additionalProperties: false
    description: intervals on the designer metrics (issue 22)
    properties:
      enabled: {type: boolean, default: true}
      vehicles:
        type: array
        uniqueItems: true
        items: {$ref: "#/definitions/vehicle_id"}
        default: []
        description: vehicle file ids (empty = every vehicle file, with its rider)
      draws: {type: integer, minimum: 16, maximum: 65536, default: 256, description: "an integer from 16 to 65536"}
      seed: {type: integer, minimum: 0, default: 2009}
      tyre_spread:
        type: number
        exclusiveMinimum: 0
        exclusiveMaximum: 1
        default: 0.1
        description: a relative spread in (0, 1) of each Magic Formula coefficient and C_phi
    default: {}
  placement:
    type: object
    additionalProperties: false
    description: battery-pack placement over a package envelope (issue 9)
    properties:
      enabled: {type: boolean, default: true}
      variants:
        type: array
        minItems: 1
        items: {$ref: "#/definitions/name"}
        default: [ev, hybrid_a, hybrid_b]
      envelope:
        type: object
        additionalProperties: false
        required: [x, z]
        properties:
          x: {type: array, items: {type: number}, minItems: 2, maxItems: 2,
              description: "[lower, upper] (m)"}
          z: {type: array, items: {type: number}, minItems: 2, maxItems: 2,
              description: "[lower, upper] (m)"}
          y: {type: array, items: {type: number}, minItems: 2, maxItems: 2,
              description: "[lower, upper] (m)"}
      grid_points: {type: integer, minimum: 2, default: 11}
      seed: {type: integer, minimum: 0, default: 2009}
      front_share:
        type: array
        items: {type: number, minimum: 0, maximum: 1}
        minItems: 2
        maxItems: 2
        default: [0.33, 0.40]
        description: "[lower, upper] static front-load share in [0, 1]"
  aero:
    type: object
    additionalProperties: false
    description: issue 14, a vehicle with air against none (solver/studies/aero.py)
    required: [air]
    properties:
      enabled: {type: boolean, default: true}
      base: {$ref: "#/definitions/vehicle_id", default: grand_king}
      air:
        type: object
        additionalProperties: false
        required: [CxA, CzA, b_a, h_a]
        description: the aerodynamic vehicle keys of the study (solver/vehicle/vehicle.schema.yaml)
        properties:
          CxA: {type: number, minimum: 0, description: "a drag area C_x A (m^2) >= 0"}
          CzA: {type: number, minimum: 0, description: "a lift area C_z A (m^2) >= 0"}
          b_a: {type: number, description: "the pressure centre ahead of the rear contact (m)"}
          h_a: {type: number, minimum: 0, description: "a pressure-centre height (m) >= 0 (not below the ground)"}
          aero_front_share: {type: number, minimum: 0, maximum: 1, description: "a front share of the air in [0, 1]"}
      air_density_kg_m3: {$ref: "#/definitions/positive", default: 1.2}
      speed_kmh: {$ref: "#/definitions/grid", default: "10:120:5"}
      radius_m: {$ref: "#/definitions/grid", default: "10:300:10"}
      check:
        type: object
        additionalProperties: false
        description: "the one state reported in full, {speed_kmh, radius_m}; the default (0.28 g)
          is inside every tabled vehicle's envelope with and without air (an invalid state is
          reported as such, never given a torque)"
        default: {speed_kmh: 60, radius_m: 100}
        properties:
          speed_kmh: {$ref: "#/definitions/positive"}
          radius_m: {$ref: "#/definitions/positive"}
  accel:
    type: object
    additionalProperties: false
    description: issue 14, steering torque and its parts against longitudinal acceleration
    properties:
      enabled: {type: boolean, default: true}
      base: {$ref: "#/definitions/vehicle_id", default: grand_king}
      radius_m: {$ref: "#/definitions/positive", default: 50}
      accel_mps2: {$ref: "#/definitions/grid", default: "-4:2:0.25"}
      speeds_kmh:
        type: array
        minItems: 1
        maxItems: 6
        items: {$ref: "#/definitions/positive"}
        default: [30, 40, 50]
        description: one to six speeds > 0 (km/h)
      report_accel_mps2:
        type: array
        minItems: 1
        items: {type: number}
        default: [-3, 0, 1.5]
        description: the accelerations (m/s^2) whose torque parts the chapter tabulates
  advisor:
    type: object
    additionalProperties: false
    description: the design advisor (issue 23), the smallest design change that meets targets
    properties:
      enabled: {type: boolean, default: true}
      seed: {type: integer, minimum: 0, default: 2009}
      runs:
        type: object
        # none by default: a config without the block runs no advisor (config/config.yaml
        # carries the default run)
        default: {}
        additionalProperties: {$ref: "#/definitions/advisor_run"}
    default: {}
  stability:
    type: object
    additionalProperties: false
    # no default: a config without the block runs no stability study (config/config.yaml has it)
    description: issue 26, the linearised modes (solver/studies/stability/, docs/MODEL.md §14)
    properties:
      enabled: {type: boolean, default: true}
      speeds_kmh:
        $ref: "#/definitions/grid"
        default: "20:140:5"
      vehicles:
        type: array
        items: {$ref: "#/definitions/vehicle_id"}
        default: []
        description: a list of vehicle file ids (empty or left out, every vehicle file)
      steer_damping_Nms:
        type: [number, "null"]
        minimum: 0
        default: null
        description: a steer damping (N m s/rad) >= 0, or null for each vehicle's c_delta
      turn:
        type: object
        additionalProperties: false
        default: {}
        description: the steady turns linearised, {vehicle, roll_deg, hold}
        properties:
          vehicle: {$ref: "#/definitions/vehicle_id"}
          roll_deg:
            type: array
            items: {type: number}
            default: []
            description: a list of roll angles (deg), each > 0 and at most the vehicle's phi10
          hold: {enum: [torque, speed], default: torque}
      placement_speed_kmh:
        type: [number, "null"]
        exclusiveMinimum: 0
        default: null
        description: a speed (km/h) > 0 at which to map the placement envelope's weave damping, or null for no map
