"""Cross-check of the interval functions against MPFR (gmpy2), used in tests only.

For random intervals, the exact value of the function at random points (MPFR at
256 bits) must lie in the interval result; for monotone functions the bounds
must also be within two floats of MPFR's correctly rounded values at the
interval's ends (tightness).
"""

from __future__ import annotations

import math

import gmpy2
import pytest
from funis import _core
from hypothesis import given, settings
from hypothesis import strategies as st

UNARY = {
    "exp": (gmpy2.exp, (-30, 30)),
    "log": (gmpy2.log, (1e-6, 1e6)),
    "sqrt": (gmpy2.sqrt, (0, 1e6)),
    "sin": (gmpy2.sin, (-20, 20)),
    "cos": (gmpy2.cos, (-20, 20)),
    "tan": (gmpy2.tan, (-1.5, 1.5)),
    "asin": (gmpy2.asin, (-1, 1)),
    "acos": (gmpy2.acos, (-1, 1)),
    "atan": (gmpy2.atan, (-100, 100)),
    "sinh": (gmpy2.sinh, (-20, 20)),
    "cosh": (gmpy2.cosh, (-20, 20)),
    "tanh": (gmpy2.tanh, (-10, 10)),
    "asinh": (gmpy2.asinh, (-1e3, 1e3)),
    "acosh": (gmpy2.acosh, (1, 1e3)),
}
MONOTONE = {"exp", "log", "sqrt", "asin", "acos", "atan", "sinh", "tanh", "asinh", "acosh"}


def interval_in(lo_bound: float, hi_bound: float):
    return st.tuples(
        st.floats(lo_bound, hi_bound, allow_nan=False), st.floats(lo_bound, hi_bound, allow_nan=False),
        st.floats(0, 1), st.floats(0, 1),
    ).map(lambda t: (min(t[0], t[1]), max(t[0], t[1]), t[2], t[3]))


def exact_contains(f, result, x: float) -> bool:
    with gmpy2.context(precision=256):
        v = f(gmpy2.mpfr(x))
        return gmpy2.mpfr(result[0]) <= v <= gmpy2.mpfr(result[1])


@pytest.mark.parametrize("name", sorted(UNARY))
def test_unary_functions_contain_the_exact_value(name: str) -> None:
    f, (lo, hi) = UNARY[name]

    @settings(max_examples=300, deadline=None)
    @given(interval_in(lo, hi))
    def check(t) -> None:
        a, b, s, _ = t
        result = _core.interval_op(name, [(a, b)])
        assert result is not None
        for x in (a, b, a + s * (b - a)):
            x = min(max(x, a), b)
            assert exact_contains(f, result, x), f"{name}({x!r}) not in {result}"
        if name in MONOTONE:
            # Tightness: within two floats of the correctly rounded end values.
            with gmpy2.context(precision=53):
                low, high = sorted([float(f(gmpy2.mpfr(a))), float(f(gmpy2.mpfr(b)))])
            two_down = math.nextafter(math.nextafter(low, -math.inf), -math.inf)
            two_up = math.nextafter(math.nextafter(high, math.inf), math.inf)
            assert two_down <= result[0] and result[1] <= two_up, f"{name}[{a!r}, {b!r}] = {result} vs [{low!r}, {high!r}]"

    check()


@settings(max_examples=500, deadline=None)
@given(interval_in(-1e6, 1e6), interval_in(-1e6, 1e6), st.sampled_from(["add", "sub", "mul", "div"]))
def test_arithmetic_contains_the_exact_value(x, y, op: str) -> None:
    ops = {"add": lambda p, q: p + q, "sub": lambda p, q: p - q, "mul": lambda p, q: p * q,
           "div": lambda p, q: p / q}
    result = _core.interval_op(op, [(x[0], x[1]), (y[0], y[1])])
    p = min(max(x[0] + x[2] * (x[1] - x[0]), x[0]), x[1])
    q = min(max(y[0] + y[2] * (y[1] - y[0]), y[0]), y[1])
    if op == "div" and q == 0:
        return
    with gmpy2.context(precision=256):
        v = ops[op](gmpy2.mpfr(p), gmpy2.mpfr(q))
        assert gmpy2.mpfr(result[0]) <= v <= gmpy2.mpfr(result[1])


@settings(max_examples=500, deadline=None)
@given(interval_in(-10, 10), interval_in(-10, 10))
def test_atan2_contains_the_exact_value(y, x) -> None:
    result = _core.interval_op("atan2", [(y[0], y[1]), (x[0], x[1])])
    p = min(max(y[0] + y[2] * (y[1] - y[0]), y[0]), y[1]) + 0.0
    q = min(max(x[0] + x[2] * (x[1] - x[0]), x[0]), x[1])
    if p == 0 and q == 0:
        return
    with gmpy2.context(precision=256):
        v = gmpy2.atan2(gmpy2.mpfr(p), gmpy2.mpfr(q))
        assert gmpy2.mpfr(result[0]) <= v <= gmpy2.mpfr(result[1])


def test_unknown_operation_is_refused_and_empty_results_are_none() -> None:
    import funis

    with pytest.raises(funis.InvalidArgumentError, match="frobnicate"):
        _core.interval_op("frobnicate", [(0.0, 1.0)])
    assert _core.interval_op("sqrt", [(-2.0, -1.0)]) is None
