# The paper's own comparison (section 3, Fig. 10-11): the reference and the eccentric
# suspension on the Leyni bench, 45 km/h over four 30 mm bumps, one run each.
description: Paper's Leyni bench comparison, reference vs eccentric, one point each.
suspensions: [reference, eccentric]
scenario: leyni
outputs: {timeseries: true}
execution: {timeout_s: 900}
tags: [nightly, paper]
