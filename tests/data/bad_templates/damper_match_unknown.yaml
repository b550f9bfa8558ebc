# damper.match knows none and wheel
extends: eccentric
damper:
  match: shaft
