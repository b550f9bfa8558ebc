# damper.scale must be a positive number
extends: eccentric
damper:
  scale: 0
