"""One rule for differences between suspensions."""
import doctest
import math

import numpy as np
import pandas as pd
import pytest

import suspension.core.delta as delta
from suspension.core.delta import delta_pct, delta_table


def test_docstring_example_runs():
    assert doctest.testmod(delta).failed == 0


def test_delta_against_the_same_point_and_nan_where_undefined():
    runs = pd.DataFrame({"point": [1, 0, 0, 1, 2], "suspension": ["eccentric", "reference", "eccentric",
                                                                   "reference", "eccentric"],
                         "liftoff_s": [0.1, 0.0, 0.05, 0.08, 0.2], "rise_mm": [30.0, 40.0, 44.0, 20.0, 1.0]})
    d = delta_table(runs, ["liftoff_s", "rise_mm"], by="point")
    assert d.index.equals(runs.index)
    assert d.loc[0, "rise_mm"] == pytest.approx(50.0) and d.loc[2, "rise_mm"] == pytest.approx(10.0)
    assert math.isnan(d.loc[2, "liftoff_s"])      # reference 0: no relative change
    assert np.isnan(d.loc[4, ["liftoff_s", "rise_mm"]].astype(float)).all()  # point 2 has no reference row
    assert d.loc[1, "rise_mm"] == 0.0
    assert delta_pct(1.0, 0.0) != delta_pct(1.0, 0.0)  # NaN


def test_two_reference_rows_at_a_point_is_an_error():
    runs = pd.DataFrame({"suspension": ["reference", "reference"], "x": [1.0, 2.0]})
    with pytest.raises(ValueError, match="more than one 'reference' row"):
        delta_table(runs, ["x"])
