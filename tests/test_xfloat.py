"""legacy.xfloat: the x87 extended model of QuickBASIC's arithmetic (issue 4, appendix H).

The reference is the hardware: on x86-64 Linux ``numpy.longdouble`` is the x87 80-bit format
(64-bit significand, round to nearest even). That check is valid only there and is skipped
elsewhere; the other tests use exact rationals and need no hardware.
"""
from __future__ import annotations

import struct
from fractions import Fraction

import numpy as np
import pytest
from hypothesis import given, strategies as st

from legacy.xfloat import X, double_round, round_to_bits, single_literal, to_single

X87 = np.finfo(np.longdouble).nmant == 63
needs_x87 = pytest.mark.skipif(not X87, reason="numpy.longdouble is not the x87 80-bit format here")

finite = st.floats(allow_nan=False, allow_infinity=False, min_value=-1e300, max_value=1e300)
moderate = st.floats(allow_nan=False, allow_infinity=False, min_value=-1e30, max_value=1e30)


def ld(x: X) -> np.longdouble:
    """The X as a numpy longdouble (exact: both have a 64-bit significand)."""
    return np.ldexp(np.longdouble(x.m), x.e) if x.m else np.longdouble(0)


def lds(x: float) -> np.longdouble:
    return np.longdouble(x)


@needs_x87
@given(a=moderate, b=moderate, c=moderate)
def test_operations_match_x87_longdouble(a, b, c):
    xa, xb, xc = X.of(a), X.of(b), X.of(c)
    la, lb, lc = lds(a), lds(b), lds(c)
    assert ld(xa * xb + xc) == la * lb + lc
    assert ld(xa - xb * xc) == la - lb * lc
    if b != 0:
        assert ld(xa / xb) == la / lb
        assert ld(xa / xb - xc) == la / lb - lc
    if a >= 0:
        assert ld(xa.sqrt()) == np.sqrt(la)


@needs_x87
@given(a=moderate, b=moderate)
def test_double_rounding_on_assignment_matches_x87(a, b):
    """Extended product then a store to double: the FSTP m64 of an x87."""
    got = (X.of(a) * X.of(b)).to_double()
    want = float(np.float64(lds(a) * lds(b)))
    assert got == want


@given(a=finite, b=finite)
def test_operations_are_exact_rationals_rounded_to_64_bits(a, b):
    fa, fb = Fraction(a), Fraction(b)
    assert (X.of(a) + X.of(b)).to_fraction() == round_to_bits(fa + fb, 64)
    assert (X.of(a) * X.of(b)).to_fraction() == round_to_bits(fa * fb, 64)
    if b != 0:
        assert (X.of(a) / X.of(b)).to_fraction() == round_to_bits(fa / fb, 64)


@given(a=st.floats(min_value=0, max_value=1e300, allow_nan=False, allow_infinity=False))
def test_sqrt_is_correctly_rounded(a):
    r = X.of(a).sqrt().to_fraction()
    # r is the 64-bit value nearest to sqrt(a): its neighbours bracket sqrt(a) from farther away
    if a == 0:
        assert r == 0
        return
    ulp = Fraction(2) ** (X.of(a).sqrt().e)
    fa = Fraction(a)
    assert (r - ulp / 2) ** 2 <= fa <= (r + ulp / 2) ** 2


@given(a=finite, b=finite)
def test_comparisons_are_exact(a, b):
    assert (X.of(a) < X.of(b)) == (a < b)
    assert (X.of(a) == X.of(b)) == (a == b)
    assert (X.of(a) >= b) == (a >= b)


def test_double_rounding_differs_from_single_rounding():
    """1 + 2**-53 + 2**-64 : rounding once to 53 bits gives 1 + 2**-52, but the x87 first rounds
    to 64 bits (a tie at 53 bits: 1 + 2**-53), which then rounds to even, to 1.0."""
    exact = Fraction(1) + Fraction(1, 2 ** 53) + Fraction(1, 2 ** 65)
    assert double_round(exact) == 1 + 2.0 ** -52
    x = X.of(1.0) + X.of(2.0 ** -53) + X.of(2.0 ** -65)
    assert x.to_fraction() == 1 + Fraction(1, 2 ** 53)     # 2**-65 is below half an x87 ulp
    assert x.to_double() == 1.0


def test_single_literals_are_24_bit_values():
    v = single_literal(".0976")
    assert v == struct.unpack("<f", struct.pack("<f", 0.0976))[0]
    assert v != 0.0976
    assert single_literal(".000001") == to_single(Fraction(1, 10 ** 6))
    assert single_literal(".5") == 0.5


def test_single_rounding_goes_directly_from_decimal():
    """A decimal halfway between two singles after a detour through double must not double-round:
    1 + 2**-24 + 2**-60 (exactly representable as a decimal) rounds up to 1 + 2**-23."""
    q = 1 + Fraction(1, 2 ** 24) + Fraction(1, 2 ** 60)
    assert to_single(q) == 1 + 2.0 ** -23
    assert to_single(float(q)) == 1.0     # via double: the 2**-60 is lost, then a tie to even


def test_to_double_keeps_subnormals_and_rejects_overflow():
    assert (X.of(2.0 ** -1000) * X.of(2.0 ** -70)).to_double() == 2.0 ** -1070
    with pytest.raises(OverflowError):
        (X.of(1e300) * X.of(1e300)).to_double()
    with pytest.raises(ZeroDivisionError):
        X.of(1.0) / 0


def test_power_is_repeated_multiplication():
    assert (X.of(12.0) ** 3).to_double() == 1728.0
    x = X.of(0.6)
    assert (x ** 3).to_fraction() == ((x * x) * x).to_fraction()
    assert (X.of(10) ** 6) == 10 ** 6
    assert X.of(-2.5).floor() == -3 and X.of(2.5).floor() == 2
