# Rear tire 190/55 ZR17 for the multibody bench (see shared DOMAIN.md, "Tire").
# Radial spring-damper on a 2D tandem-cam enveloping contact (Schmeitz 2004, as used by
# PAC2002), Magic Formula pure longitudinal slip. Keys carry their units.
radius_m: 0.320
vertical:
  stiffness_N_per_m: 160000.0
  damping_N_s_per_m: 200.0
contact:
  model: tandem
  cam_a_m: 0.320
  cam_b_m: 0.320
  cam_exponent: 1.8
  cam_spacing_m: 0.09
  table_step_mm: 1.0
magic_formula:
  Fz0_N: 1600.0
  pcx1: 1.6064
  pdx1: 1.3548
  pkx1: 25.939
  pkx2: -4.2327
  pkx3: 0.0
  pex1: 0.0
slip:
  min_speed_m_per_s: 1.0
sources:
  radius_m: DOMAIN (rim 215.9 mm + sidewall 104.5 mm)
  vertical.stiffness_N_per_m: estimate for a 190 section (DOMAIN, Sharp et al. 2004 order of magnitude)
  vertical.damping_N_s_per_m: DOMAIN (Sharp et al. 2004 order of magnitude)
  contact.model: tandem-cam enveloping (PAC2002); single_point for comparison
  contact.cam_a_m: DOMAIN (a = b ~ R0)
  contact.cam_b_m: DOMAIN (a = b ~ R0)
  contact.cam_exponent: DOMAIN (c ~ 1.8)
  contact.cam_spacing_m: DOMAIN (ls ~ 0.09 m)
  contact.table_step_mm: this project (tabulation of the cam envelope; exact at the grid points)
  magic_formula.Fz0_N: Evangelou 2004, table 9.1-9.3 (180/55 ZR17 rear)
  magic_formula.pcx1: Evangelou 2004
  magic_formula.pdx1: Evangelou 2004
  magic_formula.pkx1: Evangelou 2004
  magic_formula.pkx2: Evangelou 2004
  magic_formula.pkx3: not given, 0
  magic_formula.pex1: not given, 0
  slip.min_speed_m_per_s: this project (slip ratio regularised below this speed)
