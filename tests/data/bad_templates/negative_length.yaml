# a template with a negative eccentric arm
extends: eccentric
description: bad


geometry:
  FG_mm: -8.8
