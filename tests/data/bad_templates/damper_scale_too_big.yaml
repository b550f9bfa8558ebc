# damper.scale has an upper bound
extends: eccentric
damper:
  scale: 25
