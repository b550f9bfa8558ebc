"""By-value keys: 1, 1.0 and True stay apart, and nothing with a -0.0 in it is remembered."""
from __future__ import annotations

from suspension.core.value_keys import negative_zero, value_key


def test_negative_zero_is_found_among_equal_zeros_of_other_types():
    assert not negative_zero((0.0, 0, False, "0", 1.0))
    assert negative_zero((0, False, 0.0, -0.0))
    assert not negative_zero(("a", 2.5))


def test_keys_keep_types_apart_and_refuse_negative_zero():
    assert value_key(1) != value_key(1.0) != value_key(True)
    assert value_key(-0.0) is None and value_key(0.0) is not None
    assert value_key({"a": 0.0, "b": False}) is not None
    assert value_key({"a": -0.0, "b": 1}) is None
    assert value_key({"a": 1}) != value_key({"a": 1.0})


def test_memo_remembers_by_value_starts_over_at_its_limit_and_never_keys_a_negative_zero():
    from suspension.core.value_keys import Memo

    calls = []
    memo = Memo(2)

    def compute(v):
        calls.append(v)
        return len(calls)

    assert memo.get({"a": 1.0}, lambda: compute(1)) == memo.get({"a": 1.0}, lambda: compute(1)) == 1
    assert memo.get({"a": 1}, lambda: compute(2)) == 2           # 1 and 1.0 stay apart
    assert memo.get({"a": -0.0}, lambda: compute(3)) == 3        # computed, not remembered
    assert memo.get({"a": -0.0}, lambda: compute(4)) == 4
    memo.get({"a": 2.0}, lambda: compute(5))                     # a third entry: the memo starts over
    assert memo.get({"a": 1.0}, lambda: compute(6)) == 6
