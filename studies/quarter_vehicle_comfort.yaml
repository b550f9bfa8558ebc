# Ride comfort on the Leyni course with the frame free (the quarter_vehicle scenario): the
# reference, the eccentric, and the eccentric with the reference's damping at the wheel
# (damper.match: wheel). The eccentric's comfort gain over the reference comes from its lower
# damping at the wheel (its higher lever ratio at sag): beside the matched eccentric it shows.
# `suspension claim quarter_vehicle_comfort` writes the block of docs/explanations/ride-comfort.md.
description: Frame comfort on the Leyni course, frame free, both suspensions and the eccentric with the damping matched at the wheel.
suspensions:
  reference: reference
  eccentric: eccentric
  eccentric_match_wheel: {template: eccentric, set: {damper.match: wheel}}
scenario: quarter_vehicle
execution: {timeout_s: 900}
responses: [frame_acc_wk_rms_ms2, frame_vdv_ms175, frame_mtvv_ms2, tire_load_dlc, wheel_acc_max_ms2]
