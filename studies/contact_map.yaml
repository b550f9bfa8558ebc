# Where does the Leyni bench keep tire contact? Ramp length (ramp up = ramp down, 30 mm
# high, 100 mm top) x bench speed for both suspensions, and at 45 km/h the spring rates
# at -10 % and +10 % (the reference's two rates together). `suspension report contact_map`
# draws tire_load_min_N over the static tire load per suspension with the 15 % line; the
# shortest ramp that keeps >= 15 % at 45 km/h for both suspensions at all three spring
# rates is the ramp of the shipped `leyni` scenario (README, "Multibody on the Leyni bench").
# Based on `leyni_sharp` so that changing `leyni` leaves this map's run ids alone.
description: Tire contact over ramp length x speed (and +-10 % spring rate at 45 km/h), both suspensions.
suspensions: [reference, eccentric]
scenario: leyni_sharp
design:
  method: list
  rows:
    - {scenario.road.ramp_mm: 50.0, scenario.speed_kmh: 30.0, reference.spring.rate1_N_per_mm: 85.0, reference.spring.rate2_N_per_mm: 209.5, eccentric.spring.rate_N_per_mm: 90.4}
    - {scenario.road.ramp_mm: 100.0, scenario.speed_kmh: 30.0, reference.spring.rate1_N_per_mm: 85.0, reference.spring.rate2_N_per_mm: 209.5, eccentric.spring.rate_N_per_mm: 90.4}
    - {scenario.road.ramp_mm: 200.0, scenario.speed_kmh: 30.0, reference.spring.rate1_N_per_mm: 85.0, reference.spring.rate2_N_per_mm: 209.5, eccentric.spring.rate_N_per_mm: 90.4}
    - {scenario.road.ramp_mm: 300.0, scenario.speed_kmh: 30.0, reference.spring.rate1_N_per_mm: 85.0, reference.spring.rate2_N_per_mm: 209.5, eccentric.spring.rate_N_per_mm: 90.4}
    - {scenario.road.ramp_mm: 350.0, scenario.speed_kmh: 30.0, reference.spring.rate1_N_per_mm: 85.0, reference.spring.rate2_N_per_mm: 209.5, eccentric.spring.rate_N_per_mm: 90.4}
    - {scenario.road.ramp_mm: 400.0, scenario.speed_kmh: 30.0, reference.spring.rate1_N_per_mm: 85.0, reference.spring.rate2_N_per_mm: 209.5, eccentric.spring.rate_N_per_mm: 90.4}
    - {scenario.road.ramp_mm: 450.0, scenario.speed_kmh: 30.0, reference.spring.rate1_N_per_mm: 85.0, reference.spring.rate2_N_per_mm: 209.5, eccentric.spring.rate_N_per_mm: 90.4}
    - {scenario.road.ramp_mm: 500.0, scenario.speed_kmh: 30.0, reference.spring.rate1_N_per_mm: 85.0, reference.spring.rate2_N_per_mm: 209.5, eccentric.spring.rate_N_per_mm: 90.4}
    - {scenario.road.ramp_mm: 600.0, scenario.speed_kmh: 30.0, reference.spring.rate1_N_per_mm: 85.0, reference.spring.rate2_N_per_mm: 209.5, eccentric.spring.rate_N_per_mm: 90.4}
    - {scenario.road.ramp_mm: 50.0, scenario.speed_kmh: 45.0, reference.spring.rate1_N_per_mm: 85.0, reference.spring.rate2_N_per_mm: 209.5, eccentric.spring.rate_N_per_mm: 90.4}
    - {scenario.road.ramp_mm: 100.0, scenario.speed_kmh: 45.0, reference.spring.rate1_N_per_mm: 85.0, reference.spring.rate2_N_per_mm: 209.5, eccentric.spring.rate_N_per_mm: 90.4}
    - {scenario.road.ramp_mm: 200.0, scenario.speed_kmh: 45.0, reference.spring.rate1_N_per_mm: 85.0, reference.spring.rate2_N_per_mm: 209.5, eccentric.spring.rate_N_per_mm: 90.4}
    - {scenario.road.ramp_mm: 300.0, scenario.speed_kmh: 45.0, reference.spring.rate1_N_per_mm: 85.0, reference.spring.rate2_N_per_mm: 209.5, eccentric.spring.rate_N_per_mm: 90.4}
    - {scenario.road.ramp_mm: 350.0, scenario.speed_kmh: 45.0, reference.spring.rate1_N_per_mm: 85.0, reference.spring.rate2_N_per_mm: 209.5, eccentric.spring.rate_N_per_mm: 90.4}
    - {scenario.road.ramp_mm: 400.0, scenario.speed_kmh: 45.0, reference.spring.rate1_N_per_mm: 85.0, reference.spring.rate2_N_per_mm: 209.5, eccentric.spring.rate_N_per_mm: 90.4}
    - {scenario.road.ramp_mm: 450.0, scenario.speed_kmh: 45.0, reference.spring.rate1_N_per_mm: 85.0, reference.spring.rate2_N_per_mm: 209.5, eccentric.spring.rate_N_per_mm: 90.4}
    - {scenario.road.ramp_mm: 500.0, scenario.speed_kmh: 45.0, reference.spring.rate1_N_per_mm: 85.0, reference.spring.rate2_N_per_mm: 209.5, eccentric.spring.rate_N_per_mm: 90.4}
    - {scenario.road.ramp_mm: 600.0, scenario.speed_kmh: 45.0, reference.spring.rate1_N_per_mm: 85.0, reference.spring.rate2_N_per_mm: 209.5, eccentric.spring.rate_N_per_mm: 90.4}
    - {scenario.road.ramp_mm: 50.0, scenario.speed_kmh: 60.0, reference.spring.rate1_N_per_mm: 85.0, reference.spring.rate2_N_per_mm: 209.5, eccentric.spring.rate_N_per_mm: 90.4}
    - {scenario.road.ramp_mm: 100.0, scenario.speed_kmh: 60.0, reference.spring.rate1_N_per_mm: 85.0, reference.spring.rate2_N_per_mm: 209.5, eccentric.spring.rate_N_per_mm: 90.4}
    - {scenario.road.ramp_mm: 200.0, scenario.speed_kmh: 60.0, reference.spring.rate1_N_per_mm: 85.0, reference.spring.rate2_N_per_mm: 209.5, eccentric.spring.rate_N_per_mm: 90.4}
    - {scenario.road.ramp_mm: 300.0, scenario.speed_kmh: 60.0, reference.spring.rate1_N_per_mm: 85.0, reference.spring.rate2_N_per_mm: 209.5, eccentric.spring.rate_N_per_mm: 90.4}
    - {scenario.road.ramp_mm: 350.0, scenario.speed_kmh: 60.0, reference.spring.rate1_N_per_mm: 85.0, reference.spring.rate2_N_per_mm: 209.5, eccentric.spring.rate_N_per_mm: 90.4}
    - {scenario.road.ramp_mm: 400.0, scenario.speed_kmh: 60.0, reference.spring.rate1_N_per_mm: 85.0, reference.spring.rate2_N_per_mm: 209.5, eccentric.spring.rate_N_per_mm: 90.4}
    - {scenario.road.ramp_mm: 450.0, scenario.speed_kmh: 60.0, reference.spring.rate1_N_per_mm: 85.0, reference.spring.rate2_N_per_mm: 209.5, eccentric.spring.rate_N_per_mm: 90.4}
    - {scenario.road.ramp_mm: 500.0, scenario.speed_kmh: 60.0, reference.spring.rate1_N_per_mm: 85.0, reference.spring.rate2_N_per_mm: 209.5, eccentric.spring.rate_N_per_mm: 90.4}
    - {scenario.road.ramp_mm: 600.0, scenario.speed_kmh: 60.0, reference.spring.rate1_N_per_mm: 85.0, reference.spring.rate2_N_per_mm: 209.5, eccentric.spring.rate_N_per_mm: 90.4}
    - {scenario.road.ramp_mm: 50.0, scenario.speed_kmh: 45.0, reference.spring.rate1_N_per_mm: 76.5, reference.spring.rate2_N_per_mm: 188.55, eccentric.spring.rate_N_per_mm: 81.36}
    - {scenario.road.ramp_mm: 100.0, scenario.speed_kmh: 45.0, reference.spring.rate1_N_per_mm: 76.5, reference.spring.rate2_N_per_mm: 188.55, eccentric.spring.rate_N_per_mm: 81.36}
    - {scenario.road.ramp_mm: 200.0, scenario.speed_kmh: 45.0, reference.spring.rate1_N_per_mm: 76.5, reference.spring.rate2_N_per_mm: 188.55, eccentric.spring.rate_N_per_mm: 81.36}
    - {scenario.road.ramp_mm: 300.0, scenario.speed_kmh: 45.0, reference.spring.rate1_N_per_mm: 76.5, reference.spring.rate2_N_per_mm: 188.55, eccentric.spring.rate_N_per_mm: 81.36}
    - {scenario.road.ramp_mm: 350.0, scenario.speed_kmh: 45.0, reference.spring.rate1_N_per_mm: 76.5, reference.spring.rate2_N_per_mm: 188.55, eccentric.spring.rate_N_per_mm: 81.36}
    - {scenario.road.ramp_mm: 400.0, scenario.speed_kmh: 45.0, reference.spring.rate1_N_per_mm: 76.5, reference.spring.rate2_N_per_mm: 188.55, eccentric.spring.rate_N_per_mm: 81.36}
    - {scenario.road.ramp_mm: 450.0, scenario.speed_kmh: 45.0, reference.spring.rate1_N_per_mm: 76.5, reference.spring.rate2_N_per_mm: 188.55, eccentric.spring.rate_N_per_mm: 81.36}
    - {scenario.road.ramp_mm: 500.0, scenario.speed_kmh: 45.0, reference.spring.rate1_N_per_mm: 76.5, reference.spring.rate2_N_per_mm: 188.55, eccentric.spring.rate_N_per_mm: 81.36}
    - {scenario.road.ramp_mm: 600.0, scenario.speed_kmh: 45.0, reference.spring.rate1_N_per_mm: 76.5, reference.spring.rate2_N_per_mm: 188.55, eccentric.spring.rate_N_per_mm: 81.36}
    - {scenario.road.ramp_mm: 50.0, scenario.speed_kmh: 45.0, reference.spring.rate1_N_per_mm: 93.5, reference.spring.rate2_N_per_mm: 230.45, eccentric.spring.rate_N_per_mm: 99.44}
    - {scenario.road.ramp_mm: 100.0, scenario.speed_kmh: 45.0, reference.spring.rate1_N_per_mm: 93.5, reference.spring.rate2_N_per_mm: 230.45, eccentric.spring.rate_N_per_mm: 99.44}
    - {scenario.road.ramp_mm: 200.0, scenario.speed_kmh: 45.0, reference.spring.rate1_N_per_mm: 93.5, reference.spring.rate2_N_per_mm: 230.45, eccentric.spring.rate_N_per_mm: 99.44}
    - {scenario.road.ramp_mm: 300.0, scenario.speed_kmh: 45.0, reference.spring.rate1_N_per_mm: 93.5, reference.spring.rate2_N_per_mm: 230.45, eccentric.spring.rate_N_per_mm: 99.44}
    - {scenario.road.ramp_mm: 350.0, scenario.speed_kmh: 45.0, reference.spring.rate1_N_per_mm: 93.5, reference.spring.rate2_N_per_mm: 230.45, eccentric.spring.rate_N_per_mm: 99.44}
    - {scenario.road.ramp_mm: 400.0, scenario.speed_kmh: 45.0, reference.spring.rate1_N_per_mm: 93.5, reference.spring.rate2_N_per_mm: 230.45, eccentric.spring.rate_N_per_mm: 99.44}
    - {scenario.road.ramp_mm: 450.0, scenario.speed_kmh: 45.0, reference.spring.rate1_N_per_mm: 93.5, reference.spring.rate2_N_per_mm: 230.45, eccentric.spring.rate_N_per_mm: 99.44}
    - {scenario.road.ramp_mm: 500.0, scenario.speed_kmh: 45.0, reference.spring.rate1_N_per_mm: 93.5, reference.spring.rate2_N_per_mm: 230.45, eccentric.spring.rate_N_per_mm: 99.44}
    - {scenario.road.ramp_mm: 600.0, scenario.speed_kmh: 45.0, reference.spring.rate1_N_per_mm: 93.5, reference.spring.rate2_N_per_mm: 230.45, eccentric.spring.rate_N_per_mm: 99.44}
execution: {timeout_s: 900}
responses: [tire_load_min_ratio, tire_load_min_N, liftoff_s, wheel_acc_max_ms2]
