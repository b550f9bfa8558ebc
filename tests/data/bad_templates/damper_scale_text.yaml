# damper.scale is a number
extends: reference
damper:
  scale: double
