suspensions: [eccentric]
scenario: random_road_a
design:
  replicates: 2
uncertainty:
  samples: 8
  seed: 1
  inputs:
    scenario.road.kind: {normal: 1}
    scenario.speed_kph: {normal: 1}
  limits: [kin_max_error_pct]
