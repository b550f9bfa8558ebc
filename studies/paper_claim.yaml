# Why our comparison differs from the paper's (-13 % wheel height, -7 % wheel acceleration
# for the eccentric): the factors are the unknowns that decide it (issue 10, item 7).
# Every combination (a full factorial, written out as a list design because one level of
# the reference spring sets three keys together):
#   bump (scenario.road.ramp_mm): 400 = the `leyni` bench (contact kept), 50 = `leyni_sharp`
#     (the tire lifts off); the rest of the course is the same.
#   reference rate change: as shipped (67.1 mm shock compression, WT 144 mm, never reached on
#     the bumps: 60.9 / 62.2 mm at most), or 60.5 mm (WT 130 mm), reached on both bumps. At
#     60.5 mm rate2 and preload were refitted once, offline, with the project's minimax fit
#     (suspension.kinetostatics.fit.fit(eccentric, reference with rate_change_mm = 60.5,
#     vary=(spring.rate2_N_per_mm, spring.preload_mm), span=0.7), rate1 kept at the public
#     85 N/mm), rounded: rate2 154.8 N/mm, preload 16.9 mm, max WL error 3.79 % (the paper's
#     bound is 3.8 %; the shipped level is 2.98 %). 60.5 mm is as far into the bump range
#     as the 3.8 % bound allows with rate1 fixed: 60.0 mm already needs 3.88 %.
#   eccentric unsprung mass (eccentric.masses.wheel_kg): +0 or +3 kg at the wheel.
#   eccentric damper: the same curve (the paper), `match: wheel` (the reference's damping at
#     the wheel, k = LR_ecc / LR_ref at sag), or the same curve x 1.5.
# `suspension claim` turns the table into the README block between <!-- paper_claim -->
# markers (Delta % by suspension.core.delta against the reference at the same point, the
# refitted pair's WL error from the stored curves, and the road-holding responses).
description: The paper's -13 % / -7 % claim against the unknowns that decide it (damper, rate change, unsprung mass, bump).
suspensions: [reference, eccentric]
scenario: leyni
design:
  method: list
  rows:
    - {scenario.road.ramp_mm: 400.0, reference.spring.rate_change_mm: 67.1, reference.spring.rate2_N_per_mm: 209.5, reference.spring.preload_mm: 17.4, eccentric.masses.wheel_kg: 14.7, eccentric.damper.match: none, eccentric.damper.scale: 1.0}
    - {scenario.road.ramp_mm: 400.0, reference.spring.rate_change_mm: 67.1, reference.spring.rate2_N_per_mm: 209.5, reference.spring.preload_mm: 17.4, eccentric.masses.wheel_kg: 14.7, eccentric.damper.match: wheel, eccentric.damper.scale: 1.0}
    - {scenario.road.ramp_mm: 400.0, reference.spring.rate_change_mm: 67.1, reference.spring.rate2_N_per_mm: 209.5, reference.spring.preload_mm: 17.4, eccentric.masses.wheel_kg: 14.7, eccentric.damper.match: none, eccentric.damper.scale: 1.5}
    - {scenario.road.ramp_mm: 400.0, reference.spring.rate_change_mm: 67.1, reference.spring.rate2_N_per_mm: 209.5, reference.spring.preload_mm: 17.4, eccentric.masses.wheel_kg: 17.7, eccentric.damper.match: none, eccentric.damper.scale: 1.0}
    - {scenario.road.ramp_mm: 400.0, reference.spring.rate_change_mm: 67.1, reference.spring.rate2_N_per_mm: 209.5, reference.spring.preload_mm: 17.4, eccentric.masses.wheel_kg: 17.7, eccentric.damper.match: wheel, eccentric.damper.scale: 1.0}
    - {scenario.road.ramp_mm: 400.0, reference.spring.rate_change_mm: 67.1, reference.spring.rate2_N_per_mm: 209.5, reference.spring.preload_mm: 17.4, eccentric.masses.wheel_kg: 17.7, eccentric.damper.match: none, eccentric.damper.scale: 1.5}
    - {scenario.road.ramp_mm: 400.0, reference.spring.rate_change_mm: 60.5, reference.spring.rate2_N_per_mm: 154.8, reference.spring.preload_mm: 16.9, eccentric.masses.wheel_kg: 14.7, eccentric.damper.match: none, eccentric.damper.scale: 1.0}
    - {scenario.road.ramp_mm: 400.0, reference.spring.rate_change_mm: 60.5, reference.spring.rate2_N_per_mm: 154.8, reference.spring.preload_mm: 16.9, eccentric.masses.wheel_kg: 14.7, eccentric.damper.match: wheel, eccentric.damper.scale: 1.0}
    - {scenario.road.ramp_mm: 400.0, reference.spring.rate_change_mm: 60.5, reference.spring.rate2_N_per_mm: 154.8, reference.spring.preload_mm: 16.9, eccentric.masses.wheel_kg: 14.7, eccentric.damper.match: none, eccentric.damper.scale: 1.5}
    - {scenario.road.ramp_mm: 400.0, reference.spring.rate_change_mm: 60.5, reference.spring.rate2_N_per_mm: 154.8, reference.spring.preload_mm: 16.9, eccentric.masses.wheel_kg: 17.7, eccentric.damper.match: none, eccentric.damper.scale: 1.0}
    - {scenario.road.ramp_mm: 400.0, reference.spring.rate_change_mm: 60.5, reference.spring.rate2_N_per_mm: 154.8, reference.spring.preload_mm: 16.9, eccentric.masses.wheel_kg: 17.7, eccentric.damper.match: wheel, eccentric.damper.scale: 1.0}
    - {scenario.road.ramp_mm: 400.0, reference.spring.rate_change_mm: 60.5, reference.spring.rate2_N_per_mm: 154.8, reference.spring.preload_mm: 16.9, eccentric.masses.wheel_kg: 17.7, eccentric.damper.match: none, eccentric.damper.scale: 1.5}
    - {scenario.road.ramp_mm: 50.0, reference.spring.rate_change_mm: 67.1, reference.spring.rate2_N_per_mm: 209.5, reference.spring.preload_mm: 17.4, eccentric.masses.wheel_kg: 14.7, eccentric.damper.match: none, eccentric.damper.scale: 1.0}
    - {scenario.road.ramp_mm: 50.0, reference.spring.rate_change_mm: 67.1, reference.spring.rate2_N_per_mm: 209.5, reference.spring.preload_mm: 17.4, eccentric.masses.wheel_kg: 14.7, eccentric.damper.match: wheel, eccentric.damper.scale: 1.0}
    - {scenario.road.ramp_mm: 50.0, reference.spring.rate_change_mm: 67.1, reference.spring.rate2_N_per_mm: 209.5, reference.spring.preload_mm: 17.4, eccentric.masses.wheel_kg: 14.7, eccentric.damper.match: none, eccentric.damper.scale: 1.5}
    - {scenario.road.ramp_mm: 50.0, reference.spring.rate_change_mm: 67.1, reference.spring.rate2_N_per_mm: 209.5, reference.spring.preload_mm: 17.4, eccentric.masses.wheel_kg: 17.7, eccentric.damper.match: none, eccentric.damper.scale: 1.0}
    - {scenario.road.ramp_mm: 50.0, reference.spring.rate_change_mm: 67.1, reference.spring.rate2_N_per_mm: 209.5, reference.spring.preload_mm: 17.4, eccentric.masses.wheel_kg: 17.7, eccentric.damper.match: wheel, eccentric.damper.scale: 1.0}
    - {scenario.road.ramp_mm: 50.0, reference.spring.rate_change_mm: 67.1, reference.spring.rate2_N_per_mm: 209.5, reference.spring.preload_mm: 17.4, eccentric.masses.wheel_kg: 17.7, eccentric.damper.match: none, eccentric.damper.scale: 1.5}
    - {scenario.road.ramp_mm: 50.0, reference.spring.rate_change_mm: 60.5, reference.spring.rate2_N_per_mm: 154.8, reference.spring.preload_mm: 16.9, eccentric.masses.wheel_kg: 14.7, eccentric.damper.match: none, eccentric.damper.scale: 1.0}
    - {scenario.road.ramp_mm: 50.0, reference.spring.rate_change_mm: 60.5, reference.spring.rate2_N_per_mm: 154.8, reference.spring.preload_mm: 16.9, eccentric.masses.wheel_kg: 14.7, eccentric.damper.match: wheel, eccentric.damper.scale: 1.0}
    - {scenario.road.ramp_mm: 50.0, reference.spring.rate_change_mm: 60.5, reference.spring.rate2_N_per_mm: 154.8, reference.spring.preload_mm: 16.9, eccentric.masses.wheel_kg: 14.7, eccentric.damper.match: none, eccentric.damper.scale: 1.5}
    - {scenario.road.ramp_mm: 50.0, reference.spring.rate_change_mm: 60.5, reference.spring.rate2_N_per_mm: 154.8, reference.spring.preload_mm: 16.9, eccentric.masses.wheel_kg: 17.7, eccentric.damper.match: none, eccentric.damper.scale: 1.0}
    - {scenario.road.ramp_mm: 50.0, reference.spring.rate_change_mm: 60.5, reference.spring.rate2_N_per_mm: 154.8, reference.spring.preload_mm: 16.9, eccentric.masses.wheel_kg: 17.7, eccentric.damper.match: wheel, eccentric.damper.scale: 1.0}
    - {scenario.road.ramp_mm: 50.0, reference.spring.rate_change_mm: 60.5, reference.spring.rate2_N_per_mm: 154.8, reference.spring.preload_mm: 16.9, eccentric.masses.wheel_kg: 17.7, eccentric.damper.match: none, eccentric.damper.scale: 1.5}
execution: {timeout_s: 900}
# The paper does not say which acceleration peak its 7 % is: |a|, the upward and the downward one.
responses: [wheel_height_above_r0_max_mm, wheel_rise_max_mm, wheel_acc_max_ms2, wheel_acc_up_max_ms2, wheel_acc_down_max_ms2, spring_rate2_travel_max_mm, tire_load_min_N, tire_load_dlc, liftoff_s]
