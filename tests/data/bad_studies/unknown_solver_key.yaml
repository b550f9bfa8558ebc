suspensions: [eccentric]
scenario: leyni
solver: {step_s: 0.0005}
design:
  factors:
    solver.step: [0.001, 0.0005]
