# Novel rear suspension: constant-rate spring, eccentric link EFG in the shock head.
# Paper Table 1 for the mechanism and the spring; frame-side placements are this
# project's own choice (the paper does not give them): chosen so that the Table 1
# mechanism moves over 170 mm of travel with a crank-rod transmission angle of at
# least 24 deg and a lever ratio of ~2.3 at static sag (see docs/explanations/model.md, "Templates").
# Frame coordinates: x forward, y up, origin at the swing-arm pivot, mm.
kind: eccentric
description: Novel suspension of the paper (Table 1), Multistrada-class frame placements.
geometry:
  CH_mm: 57.0
  DH_mm: 36.2
  EF_mm: 42.2
  FG_mm: 8.8
  omega_deg: 85.1
  branch: 1
frame:
  F_x_mm: -334.0
  F_y_mm: 305.0
swingarm:
  length_mm: 541.0
  C_x_mm: -261.0
  C_y_mm: -2.0
travel:
  wo_extended_mm: -101.0
  wheel_travel_mm: 170.0
spring:
  preload_mm: 24.0
  gas_force_N: 84.5
damper:
  curve: damper
  stroke_mm: 78.0
stops:
  topout_rate_N_per_mm: 5000.0
  bumpstop_rate_N_per_mm: 2000.0
masses:
  wheel_kg: 14.7
  wheel_inertia_kg_m2: 0.638
  swingarm_kg: 9.0
  swingarm_cg_from_pivot_mm: 250.0
  swingarm_inertia_kg_m2: 0.22
vehicle:
  wheelbase_mm: 1530.0
  mass_kg: 217.0
  cg_from_rear_mm: 796.8
  payload_kg: 200.0
  payload_from_rear_mm: 220.0
tire: rear_190_55_17
limits:
  transmission_min_deg: 20.0
sources:
  geometry.CH_mm: paper Table 1
  geometry.DH_mm: paper Table 1
  geometry.DE_mm: paper Table 1
  geometry.EF_mm: paper Table 1
  geometry.FG_mm: paper Table 1
  geometry.omega_deg: paper Table 1
  geometry.branch: this project (the closure that makes the curve progressive)
  frame.F_x_mm: this project's placement (paper gives none)
  frame.F_y_mm: this project's placement (paper gives none)
  swingarm.length_mm: estimate, DOMAIN 0.55-0.60 m class; this project's placement
  swingarm.C_x_mm: this project's placement (paper gives none)
  swingarm.C_y_mm: this project's placement (paper gives none)
  travel.wo_extended_mm: this project's placement (swing arm -10.8 deg at full extension)
  travel.wheel_travel_mm: estimate, ~170 mm for the model class (DOMAIN)
  spring.rate_N_per_mm: paper Table 1
  spring.preload_mm: paper Table 1
  spring.gas_force_N: paper Table 1
  damper.curve: estimate (templates/curves/damper.csv), same curve in both models as in the paper
  damper.stroke_mm: estimate (72.7 mm used over the travel)
  stops.topout_rate_N_per_mm: estimate (stiff, keeps the force law continuous)
  stops.bumpstop_rate_N_per_mm: estimate
  masses.wheel_kg: DOMAIN (BikeSim-style big sports set, 14.7 kg)
  masses.wheel_inertia_kg_m2: DOMAIN (0.638 kg m^2)
  masses.swingarm_kg: DOMAIN (8-10 kg)
  masses.swingarm_cg_from_pivot_mm: estimate
  masses.swingarm_inertia_kg_m2: estimate (uniform bar m L^2/12 ~ 0.22)
  vehicle.wheelbase_mm: DOMAIN (1530 mm, owner report)
  vehicle.mass_kg: DOMAIN (~217 kg ready to ride)
  vehicle.cg_from_rear_mm: estimate (48 % of the vehicle weight on the rear; Eq. 2 total 2700 N)
  vehicle.payload_kg: estimate (rider 85 + passenger 75 + luggage 40 kg)
  vehicle.payload_from_rear_mm: estimate (Eq. 2 total 2700 N, paper section 3)
  tire: DOMAIN (190/55 ZR17 rear)
  limits.transmission_min_deg: this project (customary linkage minimum)
