# Reference rear suspension, Ducati Multistrada MY2010 class: shock straight between
# frame (A) and swing arm (C), dual-rate spring.
# RECONSTRUCTION: the paper gives none of these numbers. Geometry, rates, rate
# change and preload were chosen (a minimax fit against the eccentric template
# with Table 1 values, then rounded) so that the paper's claim holds: the
# eccentric approximates this curve within 3.8 % over the travel. The first rate
# is the public 85 N/mm Ohlins figure. Frame coordinates: x forward, y up,
# origin at the swing-arm pivot, mm.
kind: reference
description: Reference suspension (Multistrada MY2010 class), reconstructed; dual-rate spring.
frame:
  A_x_mm: -212.0
  A_y_mm: 269.0
swingarm:
  length_mm: 541.0
  C_x_mm: -253.0
  C_y_mm: -32.0
travel:
  wo_extended_mm: -101.0
  wheel_travel_mm: 170.0
spring:
  rate1_N_per_mm: 85.0
  rate2_N_per_mm: 209.5
  rate_change_mm: 67.1
  preload_mm: 17.4
  gas_force_N: 84.5
damper:
  curve: damper
  stroke_mm: 82.0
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
material:
  name: Avional 14 (Al 2014-T6)
  E_MPa: 72500.0
  yield_MPa: 345.0
  density_kg_per_m3: 2800.0
structure:
  safety_factor_min: 3.0
links:
  swingarm: {section: rect, depth_mm: 110.0, width_mm: 60.0, wall_mm: 4.0}
  shock: {section: round, depth_mm: 46.0, width_mm: 0.0, wall_mm: 3.0, mass_kg: 2.1}
sources:
  frame.A_x_mm: reconstruction (fit to the paper's 3.8 % claim)
  frame.A_y_mm: reconstruction
  swingarm.length_mm: estimate, DOMAIN 0.55-0.60 m class (same arm as the eccentric)
  swingarm.C_x_mm: reconstruction
  swingarm.C_y_mm: reconstruction
  travel.wo_extended_mm: same swing arm as the eccentric
  travel.wheel_travel_mm: estimate, ~170 mm for the model class (DOMAIN)
  spring.rate1_N_per_mm: public figure, Ohlins 85 N/mm (DOMAIN)
  spring.rate2_N_per_mm: reconstruction
  spring.rate_change_mm: reconstruction (WT ~143 mm)
  spring.preload_mm: reconstruction
  spring.gas_force_N: paper Table 1 (same damper)
  damper.curve: estimate (templates/curves/damper.csv), same curve in both models as in the paper
  damper.stroke_mm: estimate (79.6 mm used over the travel)
  damper.scale: this project (1, the curve as given)
  damper.match: paper section 3 (none, the same damper in both models)
  stops.topout_rate_N_per_mm: estimate
  stops.bumpstop_rate_N_per_mm: estimate
  masses.wheel_kg: DOMAIN (14.7 kg)
  masses.wheel_inertia_kg_m2: DOMAIN (0.638 kg m^2)
  masses.swingarm_kg: DOMAIN (8-10 kg)
  masses.swingarm_cg_from_pivot_mm: estimate
  masses.swingarm_inertia_kg_m2: estimate
  vehicle.wheelbase_mm: DOMAIN (1530 mm, owner report)
  vehicle.mass_kg: DOMAIN (~217 kg ready to ride)
  vehicle.cg_from_rear_mm: estimate (Eq. 2 total 2700 N)
  vehicle.payload_kg: estimate (rider, passenger, luggage)
  vehicle.payload_from_rear_mm: estimate
  vehicle.cg_height_mm: estimate, DOMAIN ~600-700 mm laden with rider (unverified), midpoint
  chain.front_teeth: DOMAIN (15 T, ducati.ms forum "Tales of the Front Sprocket")
  chain.rear_teeth: DOMAIN (40 T, 2010-2014 1200, owner reports, unverified)
  chain.pitch_mm: DOMAIN (525 chain, 15.875 mm)
  chain.sprocket_x_mm: estimate, DOMAIN ~60-80 mm ahead of the pivot, midpoint
  chain.sprocket_y_mm: estimate, DOMAIN ~0-30 mm above the pivot, midpoint
  tire: DOMAIN (190/55 ZR17 rear)
  material.name: paper section 2.3 (Avional 14, Ducati's usual alloy)
  material.E_MPa: paper section 2.3
  material.yield_MPa: paper section 2.3
  material.density_kg_per_m3: estimate (2014 aluminium alloy, ~2800 kg/m^3)
  structure.safety_factor_min: paper section 2.3 (safety factors greater than 3)
  links.swingarm.section: estimate (box section; stresses only, mass from masses.swingarm_kg)
  links.swingarm.depth_mm: estimate (single-sided cast arm, ~110 mm deep at the shock bracket)
  links.swingarm.width_mm: estimate
  links.swingarm.wall_mm: estimate
  links.shock.mass_kg: estimate (the same damper and spring as the eccentric's two damper bodies, 1.2 + 0.9 kg)
  links.shock.section: estimate (shock body as one tube A-C)
  links.shock.depth_mm: estimate (46 mm, Ohlins-class body)
  links.shock.width_mm: unused for a round section
  links.shock.wall_mm: estimate
