# Novel rear suspension: constant-rate spring, eccentric link EFG in the shock head.
# Paper Table 1 for the mechanism and the spring; frame-side placements are this
# project's own choice (the paper does not give them): chosen so that the Table 1
# mechanism moves over 170 mm of travel with a crank-rod transmission angle of at
# least 24 deg and a lever ratio of ~2.3 at static sag (see README, "Templates").
# Frame coordinates: x forward, y up, origin at the swing-arm pivot, mm.
kind: eccentric
description: Novel suspension of the paper (Table 1), Multistrada-class frame placements.
geometry:
  CH_mm: 57.0
  DH_mm: 36.2
  DE_mm: 258.4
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
  rate_N_per_mm: 90.4
  preload_mm: 24.0
  gas_force_N: 84.5
damper:
  curve: damper
  stroke_mm: 78.0
  scale: 1.0
  match: none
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
  cg_height_mm: 650.0
chain:
  front_teeth: 15
  rear_teeth: 40
  pitch_mm: 15.875
  sprocket_x_mm: 70.0
  sprocket_y_mm: 15.0
tire: rear_190_55_17
limits:
  transmission_min_deg: 20.0
material:
  name: Avional 14 (Al 2014-T6)
  E_MPa: 72500.0
  yield_MPa: 345.0
  density_kg_per_m3: 2800.0
structure:
  safety_factor_min: 3.0
links:
  swingarm: {section: rect, depth_mm: 110.0, width_mm: 60.0, wall_mm: 4.0}
  rod: {section: round, depth_mm: 14.0, width_mm: 0.0, wall_mm: 0.0}
  eccentric: {section: rect, depth_mm: 26.0, width_mm: 12.0, wall_mm: 0.0}
  damper_lower: {section: round, depth_mm: 40.0, width_mm: 0.0, wall_mm: 5.0, mass_kg: 1.2}
  damper_upper: {section: round, depth_mm: 46.0, width_mm: 0.0, wall_mm: 3.0, mass_kg: 0.9}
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
  damper.scale: this project (1, the curve as given)
  damper.match: paper section 3 (none, the same damper in both models)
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
  vehicle.cg_height_mm: estimate, DOMAIN ~600-700 mm laden with rider (unverified), midpoint
  chain.front_teeth: DOMAIN (15 T, ducati.ms forum "Tales of the Front Sprocket")
  chain.rear_teeth: DOMAIN (40 T, 2010-2014 1200, owner reports, unverified)
  chain.pitch_mm: DOMAIN (525 chain, 15.875 mm)
  chain.sprocket_x_mm: estimate, DOMAIN ~60-80 mm ahead of the pivot, midpoint
  chain.sprocket_y_mm: estimate, DOMAIN ~0-30 mm above the pivot, midpoint
  tire: DOMAIN (190/55 ZR17 rear)
  limits.transmission_min_deg: this project (customary linkage minimum)
  material.name: paper section 2.3 (Avional 14, Ducati's usual alloy)
  material.E_MPa: paper section 2.3
  material.yield_MPa: paper section 2.3
  material.density_kg_per_m3: estimate (2014 aluminium alloy, ~2800 kg/m^3)
  structure.safety_factor_min: paper section 2.3 (safety factors greater than 3)
  links.swingarm.section: estimate (box section; stresses only, mass from masses.swingarm_kg)
  links.swingarm.depth_mm: estimate (single-sided cast arm, ~110 mm deep at the shock bracket)
  links.swingarm.width_mm: estimate
  links.swingarm.wall_mm: estimate
  links.rod.section: this project (solid round rod; buckling governs, safety factor 5.6 at full bump)
  links.rod.depth_mm: this project (14 mm; sized by `suspension check`)
  links.rod.width_mm: unused for a round section
  links.rod.wall_mm: this project (solid)
  links.eccentric.section: this project (plate, Fig. 7 render)
  links.eccentric.depth_mm: this project (26 mm arm around 10-12 mm pins; sized by `suspension check`)
  links.eccentric.width_mm: this project (12 mm plate)
  links.eccentric.wall_mm: this project (solid)
  links.damper_lower.section: estimate (damper body as an Avional tube, as the paper checks every component in it)
  links.damper_lower.depth_mm: estimate (40 mm body with the rod clevis D)
  links.damper_lower.width_mm: unused for a round section
  links.damper_lower.wall_mm: estimate
  links.damper_lower.mass_kg: estimate (steel damper body with oil and the spring's lower half; not an Avional part)
  links.damper_upper.mass_kg: estimate (piston rod, head and the spring's upper half)
  links.damper_upper.section: estimate (damper upper body as a tube)
  links.damper_upper.depth_mm: estimate (46 mm, Ohlins-class body)
  links.damper_upper.width_mm: unused for a round section
  links.damper_upper.wall_mm: estimate
