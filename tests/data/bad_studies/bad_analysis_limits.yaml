suspensions: [eccentric]
scenario: leyni
analysis:
  constraints:
    kin_max_eror_pct: "<= 3.8"
    wheel_acc_max_ms2: "below 300"
    tire_load_min_N: ">= damper.stroke_mm"
    liftoff_s: "0.1 .. 0.05"
  limits: {}
