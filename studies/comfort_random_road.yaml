# Ride comfort on random roads: both suspensions on the quarter vehicle (frame free) over
# 200 m of ISO 8608 road, classes A-C (smooth to average) at 30, 60 and 90 km/h. Ten
# replicate roads per point, replicate k on the same road for every suspension, class and
# speed (common random numbers): the paired Δ % cancels the road-to-road spread. The class
# only scales the road (same phases), so the classes differ by the roughness alone.
# eccentric_match_wheel is the eccentric with the reference's damping at the wheel
# (damper.match: wheel): beside the eccentric as shipped it shows how much of the comfort
# Δ is the eccentric's lower wheel damping (its higher lever ratio at sag) and not its curve.
description: Ride comfort of both suspensions (and the eccentric with the damping matched at the wheel) on ISO 8608 class A-C roads at 30-90 km/h, 10 replicate roads.
suspensions:
  reference: reference
  eccentric: eccentric
  eccentric_match_wheel: {template: eccentric, set: {damper.match: wheel}}
scenario: random_road_b
# 2 ms on the rough road (default 1 ms, made for sharp bumps): against 0.5 ms, class C at
# 90 km/h moves Wk RMS by 0.09 %, VDV 0.13 %, DLC 0.17 %, shock travel 0.04 %, at 40 % of
# the 1 ms cost (README, "Ride comfort on random roads"). The peak wheel acceleration
# (-0.9 %) is not a response here.
solver: {bump_step_s: 0.002}
design:
  method: full_factorial
  replicates: 10
  # Speed outermost, fastest first: its runs are the cheapest, so a study interrupted
  # half-way (Ctrl-C keeps every finished run) already covers every class.
  factors:
    scenario.speed_kmh: [90, 60, 30]
    scenario.road.class: [A, B, C]
outputs: {spectra: true}
execution: {timeout_s: 600}
responses: [frame_acc_wk_rms_ms2, frame_vdv_ms175, tire_load_dlc, shock_travel_max_mm]
