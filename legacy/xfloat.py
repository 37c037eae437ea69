"""x87 extended-precision arithmetic, bit-exact and platform-independent (issue 4, thesis appendix H).

Why this exists
---------------
Appendix H (thesis text lines 4967-5190) is the printed output of PONTOON (appendix G) compiled by
QuickBASIC and run on an x87 FPU. Measured while planning issue 4: plain IEEE double arithmetic
reproduces at most 293 of its 300 printed fields, and GW-BASIC's Microsoft Binary Format double (as
pcbasic emulates it) also at most 293. What reproduces all 300 is the x87 model:

* every arithmetic operation inside an expression (``+ - * /`` and ``SQR``) is rounded to a 64-bit
  significand (the x87 extended format, precision control "extended", round to nearest even);
* every assignment to a DEFDBL variable (``A = ...``, ``K(I, J) = ...``) rounds the expression's
  value to IEEE double (53 bits, round to nearest even): a double rounding, 64 then 53 bits, which
  is the point of this module: it is not the same as rounding once to 53 bits;
* an unsuffixed literal of at most 7 digits, such as ``.0976`` in PONTOON line 326, is a *single
  precision* constant (24-bit significand) in both QuickBASIC and GW-BASIC, and enters the
  expression as that single value, exactly.

``numpy.longdouble`` is the x87 format on x86-64 Linux only (it is plain double on Windows and
128-bit quad on AArch64), so the arithmetic is done here with Python integers: a value is
``m * 2**e`` with a 64-bit integer significand, each operation is computed exactly and rounded
once. The result is the same bits on every platform. ``tests/test_xfloat.py`` checks it against
``numpy.longdouble`` where (and only where) that is the x87 format.

Not modelled: x87 denormals and the extended exponent limit (values in PONTOON stay far inside
it; overflow raises :class:`OverflowError`), and exceptions flags.
"""
from __future__ import annotations

import math
from fractions import Fraction
from numbers import Rational

__all__ = ["X", "round_to_bits", "to_single", "single_literal", "double_round"]

#: bits of significand of the x87 extended format (explicit integer bit included)
EXT_BITS = 64
#: IEEE double: 53-bit significand, smallest subnormal 2**-1074, largest finite < 2**1024
DBL_BITS, DBL_LSB_MIN, DBL_EMAX = 53, -1074, 1024
#: IEEE single: 24-bit significand, smallest subnormal 2**-149, largest finite < 2**128
SGL_BITS, SGL_LSB_MIN, SGL_EMAX = 24, -149, 128
#: x87 extended exponent range (no denormals modelled): values below 2**-16382 flush to zero
EXT_EMAX, EXT_EMIN = 16384, -16382


def _round_scaled(n: int, e: int, bits: int, lsb_min: int | None = None,
                  sticky: bool = False) -> tuple[int, int]:
    """Round the exact value ``n * 2**e`` (plus a tiny amount of the same sign when ``sticky``)
    to ``bits`` significant bits, round half to even; the result's last bit may not lie below
    ``2**lsb_min`` (subnormals). Returns ``(m, e)`` with ``|m| < 2**bits``."""
    if n == 0:
        return 0, 0
    neg = n < 0
    a = -n if neg else n
    lsb = e + a.bit_length() - bits          # exponent of the last kept bit
    if lsb_min is not None and lsb < lsb_min:
        lsb = lsb_min
    k = lsb - e                              # bits to drop
    if k <= 0:
        if sticky:
            raise ValueError("sticky rounding needs at least one extra bit")
        return (-a if neg else a), e
    q = a >> k
    r = a - (q << k)
    half = 1 << (k - 1)
    if r > half or (r == half and (sticky or (q & 1))):
        q += 1
    if q.bit_length() > bits:                # carried into a new bit
        q >>= 1
        lsb += 1
    return (-q if neg else q), lsb


def round_to_bits(value: Rational | float | int, bits: int, lsb_min: int | None = None) -> Fraction:
    """``value`` (exact rational) rounded to ``bits`` significant bits, half to even."""
    q = Fraction(value)
    if q == 0:
        return Fraction(0)
    num, den = q.numerator, q.denominator
    # scale so that the integer quotient has at least bits+2 bits, then round with a sticky bit
    shift = bits + 2 + den.bit_length() - abs(num).bit_length()
    shift = max(shift, 0)
    quo, rem = divmod(abs(num) << shift, den)
    m, e = _round_scaled(quo, -shift, bits, lsb_min, sticky=rem != 0)
    m = -m if num < 0 else m
    return Fraction(m) * Fraction(2) ** e


def to_single(value: Rational | float | int) -> float:
    """The IEEE single-precision value nearest to ``value`` (exact, no detour through double)."""
    q = round_to_bits(value, SGL_BITS, SGL_LSB_MIN)
    if abs(q) >= 2 ** SGL_EMAX:
        raise OverflowError(f"{value!r} overflows single precision")
    return float(q)   # exact: a single is a double


def single_literal(text: str) -> float:
    """An unsuffixed BASIC literal of at most 7 digits (``".0976"``) as the single it denotes.

    Both GW-BASIC and QuickBASIC type a literal without ``#``/``D`` and with at most 7 digits as
    single precision; the decimal is rounded directly to 24 bits (correct rounding)."""
    return to_single(Fraction(text.strip()))


def double_round(value: Rational | float | int) -> float:
    """``value`` rounded once to IEEE double, half to even (float() of a Fraction does this)."""
    q = Fraction(value)
    r = round_to_bits(q, DBL_BITS, DBL_LSB_MIN)
    if abs(r) >= 2 ** DBL_EMAX:
        raise OverflowError(f"{value!r} overflows double precision")
    return float(r)


class X:
    """A value of the x87 extended format: ``m * 2**e`` with ``|m| < 2**64``.

    Arithmetic with another ``X``, a Python ``int`` or a ``float`` (taken exactly) computes the
    exact result and rounds it once to 64 bits. ``to_double()`` rounds to IEEE double, as an
    ``FSTP m64real`` does when BASIC assigns to a double variable. Comparisons are exact.
    """

    __slots__ = ("m", "e")

    def __init__(self, m: int = 0, e: int = 0):
        if m == 0:
            self.m, self.e = 0, 0
            return
        m, e = _round_scaled(m, e, EXT_BITS)
        if e + abs(m).bit_length() > EXT_EMAX:
            raise OverflowError("x87 extended overflow")
        if e + abs(m).bit_length() <= EXT_EMIN:      # below the normal range: flush to zero
            m, e = 0, 0
        self.m, self.e = m, e

    # ---- construction and conversion -------------------------------------------------------
    @classmethod
    def of(cls, value: "X | float | int | Fraction") -> "X":
        """``value`` as an X: exact for int, float and for rationals with a 64-bit significand;
        other rationals are rounded (half even)."""
        if isinstance(value, X):
            return value
        if isinstance(value, bool):
            value = int(value)
        if isinstance(value, int):
            return cls(value, 0)
        if isinstance(value, float):
            if not math.isfinite(value):
                raise OverflowError(f"{value!r} is not a finite number")
            num, den = value.as_integer_ratio()
            return cls(num, 1 - den.bit_length())   # den is a power of two
        q = Fraction(value)
        r = round_to_bits(q, EXT_BITS)
        return cls(r.numerator, 1 - r.denominator.bit_length())

    def to_fraction(self) -> Fraction:
        """The exact value."""
        return Fraction(self.m) * Fraction(2) ** self.e

    def to_double(self) -> float:
        """Rounded to IEEE double (round half to even, subnormals kept): BASIC's assignment."""
        if self.m == 0:
            return 0.0
        m, e = _round_scaled(self.m, self.e, DBL_BITS, DBL_LSB_MIN)
        if m != 0 and e + abs(m).bit_length() > DBL_EMAX:
            raise OverflowError("double overflow")
        return math.ldexp(m, e) if m else (-0.0 if self.m < 0 else 0.0)

    def stored(self) -> "X":
        """The X holding ``to_double()``: what a double variable keeps after an assignment."""
        return X.of(self.to_double())

    def __float__(self) -> float:
        return self.to_double()

    def __repr__(self) -> str:
        return f"X({self.m}, {self.e})"

    def __str__(self) -> str:
        return repr(float(self.to_fraction()))

    # ---- arithmetic (each result rounded once to 64 bits) -----------------------------------
    @staticmethod
    def _coerce(other) -> "X | None":
        if isinstance(other, X):
            return other
        if isinstance(other, (int, float, Fraction)):
            return X.of(other)
        return None

    def __add__(self, other):
        o = self._coerce(other)
        if o is None:
            return NotImplemented
        if self.m == 0:
            return o
        if o.m == 0:
            return self
        if self.e <= o.e:
            return X(self.m + (o.m << (o.e - self.e)), self.e)
        return X((self.m << (self.e - o.e)) + o.m, o.e)

    __radd__ = __add__

    def __neg__(self) -> "X":
        r = X.__new__(X)
        r.m, r.e = -self.m, self.e
        return r

    def __pos__(self) -> "X":
        return self

    def __abs__(self) -> "X":
        return -self if self.m < 0 else self

    def __sub__(self, other):
        o = self._coerce(other)
        if o is None:
            return NotImplemented
        return self + (-o)

    def __rsub__(self, other):
        o = self._coerce(other)
        if o is None:
            return NotImplemented
        return o + (-self)

    def __mul__(self, other):
        o = self._coerce(other)
        if o is None:
            return NotImplemented
        return X(self.m * o.m, self.e + o.e)

    __rmul__ = __mul__

    def __truediv__(self, other):
        o = self._coerce(other)
        if o is None:
            return NotImplemented
        if o.m == 0:
            raise ZeroDivisionError("Division by zero")
        if self.m == 0:
            return X(0)
        a, b = abs(self.m), abs(o.m)
        shift = EXT_BITS + 2 + b.bit_length() - a.bit_length()
        shift = max(shift, 0)
        quo, rem = divmod(a << shift, b)
        m, e = _round_scaled(quo, self.e - o.e - shift, EXT_BITS, sticky=rem != 0)
        return X(-m if (self.m < 0) != (o.m < 0) else m, e)

    def __rtruediv__(self, other):
        o = self._coerce(other)
        if o is None:
            return NotImplemented
        return o / self

    def __pow__(self, n):
        """Integer power by repeated squaring, each product rounded to 64 bits (as pcbasic's
        ``_ipow_int`` does for MBF); PONTOON only uses ``L ^ 2``, ``L ^ 3`` and ``10 ^ 6``."""
        if not isinstance(n, int):
            return NotImplemented
        if n < 0:
            return X(1) / (self ** (-n))
        if n == 0:
            return X(1)
        if n == 1:
            return self
        if n % 2 == 0:
            h = self ** (n // 2)
            return h * h
        h = self ** ((n - 1) // 2)
        return (h * h) * self

    def sqrt(self) -> "X":
        """FSQRT: the square root correctly rounded to 64 bits."""
        if self.m < 0:
            raise ValueError("Illegal function call: SQR of a negative number")
        if self.m == 0:
            return X(0)
        m, e = self.m, self.e
        if e % 2:
            m, e = m << 1, e - 1
        extra = 2 * (EXT_BITS + 2) - m.bit_length()   # enough bits for a 66-bit root
        extra += extra % 2
        if extra > 0:
            m, e = m << extra, e - extra
        root = math.isqrt(m)
        rm, re = _round_scaled(root, e // 2, EXT_BITS, sticky=root * root != m)
        return X(rm, re)

    # ---- exact comparisons ----------------------------------------------------------------
    def _cmp(self, other) -> int:
        o = self._coerce(other)
        if o is None:
            raise TypeError(f"cannot compare X with {type(other).__name__}")
        if self.e <= o.e:
            diff = self.m - (o.m << (o.e - self.e))
        else:
            diff = (self.m << (self.e - o.e)) - o.m
        return (diff > 0) - (diff < 0)

    def __eq__(self, other):
        if self._coerce(other) is None:
            return NotImplemented
        return self._cmp(other) == 0

    def __ne__(self, other):
        if self._coerce(other) is None:
            return NotImplemented
        return self._cmp(other) != 0

    def __lt__(self, other):
        return self._cmp(other) < 0

    def __le__(self, other):
        return self._cmp(other) <= 0

    def __gt__(self, other):
        return self._cmp(other) > 0

    def __ge__(self, other):
        return self._cmp(other) >= 0

    def __hash__(self):
        return hash(self.to_fraction())

    def __bool__(self) -> bool:
        return self.m != 0

    def floor(self) -> int:
        """INT(): the largest integer not above the value (exact)."""
        if self.e >= 0:
            return self.m << self.e
        return self.m >> (-self.e)       # arithmetic shift floors negatives
