# eccentric_optimum with the damper free: damper.scale multiplies the reference's damper curve
# (1 in eccentric_optimum, as in the paper). Same constraints and objectives; see that file.
# The paper's question with the loop closed: which eccentric geometry and spring (Table 1's
# variables, CH DH DE EF FG omega, K and preload) give the lowest peak wheel acceleration and
# wheel height above r0 on the contact-keeping Leyni bench (400 mm ramps), with the reference's damper, while the wheel-load curve stays
# within the paper's 3.8 % of the reference's, every link keeps a safety factor of 3, the sag
# stays between 30 and 60 % of the travel, the shock stays inside its stroke and the tire keeps
# at least 270 N (a tenth of the static load) on the road.
# Bounds a few % around Table 1: the wheel-load curve is that sensitive (a random sample of this
# box meets the cheap constraints 1 time in 30; NSGA-II's constrained domination climbs towards
# them, and a trial that breaks them is rejected by the kinetostatics, without a multibody run).
description: As eccentric_optimum, with the damper's force scale free (damper.scale 0.7-1.5), 6000 trials.
suspensions: [reference, eccentric]
scenario: leyni
optimize:
  variables:
    eccentric.geometry.CH_mm: {low: 55.5, high: 58.5}
    eccentric.geometry.DH_mm: {low: 35.5, high: 37.5}
    eccentric.geometry.DE_mm: {low: 257.0, high: 259.5}
    eccentric.geometry.EF_mm: {low: 41.0, high: 44.0}
    eccentric.geometry.FG_mm: {low: 8.0, high: 9.6}
    eccentric.geometry.omega_deg: {low: 82.0, high: 88.0}
    eccentric.spring.rate_N_per_mm: {low: 87.0, high: 94.0}
    eccentric.spring.preload_mm: {low: 21.0, high: 27.0}
    eccentric.damper.scale: {low: 0.7, high: 1.5}
  objectives: {wheel_acc_max_ms2: min, wheel_height_above_r0_max_mm: min}
  constraints:
    kin_max_error_pct: "<= 3.8"
    safety_factor_worst: ">= 3"
    sag_travel_pct: "30 .. 60"
    shock_travel_max_mm: "<= damper.stroke_mm"
    tire_load_min_N: ">= 270"
  trials: 6000
  seed: 1
  sampler: nsga2
  population: 50
responses: [wheel_acc_max_ms2, wheel_height_above_r0_max_mm]
execution: {timeout_s: 120}
