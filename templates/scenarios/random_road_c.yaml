# Quarter vehicle (frame free vertically, as in quarter_vehicle) on a random ISO 8608
# class C road: displacement PSD Gd(n) = Gd(n0) (n/n0)^-2 with n0 = 0.1 cycles/m and the
# class's geometric-mean Gd(n0) (A 16e-6, B 64e-6, C 256e-6 m^3). Our choices:
#   length 200 m -> 8 s at 90 km/h, 24 s at 30 km/h: >= 10 body periods (1.3 Hz) even at
#                   90 km/h, so one run's Wk RMS is a stable estimate (its spread over
#                   road seeds is what design.replicates measures);
#   run-in 10 m  -> flat road first, >= 0.4 s at 90 km/h; the profile fades in over 2 m;
#   dx 50 mm     -> 7 vertices over the shortest ISO 8608 wavelength (0.35 m), 2 over the
#                   ~110 mm contact patch, whose cams filter anything shorter. Against 10 mm
#                   (same road: the phases do not depend on dx), class C, eccentric: Wk RMS
#                   -0.2 % at 90 km/h and -0.9 % at 30 km/h, VDV -0.2/-0.8 %, DLC -0.6/-1.4 %,
#                   shock travel -0.1 %, the same for both suspensions; and the tire's
#                   cam tables, built once per road, cost 1.5 s instead of 10 s.
# The seed is the study's base seed: design.replicates derives one road per replicate.
kind: quarter_vehicle
description: Quarter vehicle at 60 km/h over 200 m of ISO 8608 class C random road.
speed_kmh: 60.0
road:
  kind: iso8608
  class: C
  seed: 2631
  length_m: 200.0
  run_in_m: 10.0
  dx_m: 0.05
