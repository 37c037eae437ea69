"""GW-BASIC number semantics as pcbasic 2.0.8 implements them, for ``arithmetic="mbf"``.

This model exists to compare the port with the oracle (pcbasic running the transcribed
``legacy/sources/PONTOON.BAS``) operation for operation. It does not re-implement Microsoft
Binary Format: every operation is delegated to pcbasic's own number classes
(``pcbasic.basic.values``), so that it rounds exactly as the emulator does:

* doubles are MBF (56-bit significand, pcbasic's rounding of + - * /);
* an integer and a single combine to a single, anything with a double to a double;
* ``SQR`` is computed in single precision, and ``x ^ n`` with an integer n in single precision by
  repeated squaring, unless pcbasic runs with ``--double`` (``double_math=True`` here);
* ``VAL`` and ``INPUT #`` read a number of at most 7 digits as a single ("3.2" becomes
  3.200000047683716 in a double variable), one with more digits, a ``D`` exponent or ``#`` as a
  double;
* an integer assignment rounds half away from zero;
* division by zero and overflow print "Division by zero" / "Overflow" on the screen and go on
  with the largest MBF number (GW-BASIC's soft errors);
* PRINT and PRINT USING use pcbasic's decimal conversion.
"""
from __future__ import annotations

import struct
from fractions import Fraction
from typing import Any

from pcbasic.basic.values import numbers as pn
from pcbasic.basic.values import values as pv

from legacy.basic import Arith, BasicError, _parse_mask

__all__ = ["MBF", "M"]


class _SoftErrors:
    """pcbasic's FloatErrorHandler: Overflow and Division by zero are messages, not stops."""

    def __init__(self, arith: "MBF"):
        self.arith = arith

    def handle(self, e: Exception):
        if isinstance(e, ZeroDivisionError):
            self.arith.soft_message("Division by zero")
        elif isinstance(e, OverflowError):
            self.arith.soft_message("Overflow")
        else:
            raise BasicError("Illegal function call")
        if e.args and isinstance(e.args[0], pn.Float):
            return e.args[0]
        return pn.Single(None, self.arith.values).from_bytes(pn.Single.pos_max)


class M:
    """A pcbasic number (Integer, Single or Double) with Python operators."""

    __slots__ = ("v", "a")

    def __init__(self, v, a: "MBF"):
        self.v, self.a = v, a

    def _o(self, x):
        return self.a.value(x)

    def __add__(self, x):
        return M(pv.add(self.v, self._o(x)), self.a)

    def __radd__(self, x):
        return M(pv.add(self._o(x), self.v), self.a)

    def __sub__(self, x):
        return M(pv.sub(self.v, self._o(x)), self.a)

    def __rsub__(self, x):
        return M(pv.sub(self._o(x), self.v), self.a)

    def __mul__(self, x):
        return M(pv.mul(self.v, self._o(x)), self.a)

    def __rmul__(self, x):
        return M(pv.mul(self._o(x), self.v), self.a)

    def __truediv__(self, x):
        return M(pv.div(self.v, self._o(x)), self.a)

    def __rtruediv__(self, x):
        return M(pv.div(self._o(x), self.v), self.a)

    def __pow__(self, n):
        return M(pv.pow(self.v, self._o(n)), self.a)

    def __neg__(self):
        return M(pv.neg(self.v), self.a)

    def __abs__(self):
        return M(pv.abs_([self.v]), self.a)

    def __eq__(self, x):
        return pv._bool_eq(self.v, self._o(x))

    def __ne__(self, x):
        return not pv._bool_eq(self.v, self._o(x))

    def __gt__(self, x):
        return pv._bool_gt(self.v, self._o(x))

    def __lt__(self, x):
        return pv._bool_gt(self._o(x), self.v)

    def __ge__(self, x):
        return not pv._bool_gt(self._o(x), self.v)

    def __le__(self, x):
        return not pv._bool_gt(self.v, self._o(x))

    __hash__ = None

    def __repr__(self):
        return f"M({self.v!r})"


def _fraction(v) -> Fraction:
    """The exact value of a pcbasic number."""
    if isinstance(v, pn.Integer):
        return Fraction(v.to_int())
    b = bytes(v.to_bytes())
    exp = b[-1] - v._bias
    if b[-1] == 0:
        return Fraction(0)
    man = struct.unpack(v._intformat, b[:-1] + b"\0")[0]
    neg = bool(man & v._signmask)
    man |= v._signmask
    q = Fraction(man) * Fraction(2) ** exp
    return -q if neg else q


class MBF(Arith):
    """GW-BASIC as pcbasic runs it (see the module docstring)."""

    name = "mbf"
    int_round_half_even = False
    soft_division_by_zero = True
    negative_subscript = "Illegal function call"

    def __init__(self, double_math: bool = False):
        super().__init__()
        self.name = "mbf-double" if double_math else "mbf"
        self.values = pv.Values(None, double_math)
        self.values.set_handler(_SoftErrors(self))
        self.screen = None        # the Device soft error messages go to
        self._ints: dict[int, Any] = {}
        self._zero = M(pv.to_double(self.value(0)), self)

    def soft_message(self, text: str) -> None:
        if self.screen is not None:
            self.screen.print(text)
        else:
            self.messages.append(text)

    # conversions ------------------------------------------------------------------------
    def value(self, x):
        """A pcbasic value for an operand (M, Python int or float)."""
        if isinstance(x, M):
            return x.v
        if isinstance(x, bool):
            x = int(x)
        if isinstance(x, int):
            # pcbasic's operators clone before they modify, so constants can be shared
            c = self._ints.get(x)
            if c is None:
                if -32768 <= x <= 32767:
                    c = pn.Integer(None, self.values).from_int(x)
                else:
                    c = pn.Double(None, self.values).from_int(x)
                self._ints[x] = c
            return c
        if isinstance(x, float):
            s = pn.Single(None, self.values).from_value(x)
            if _fraction(s) == Fraction(x):
                return s
            return pn.Double(None, self.values).from_value(x)
        raise TypeError(f"cannot use {type(x).__name__} in an MBF expression")

    def num(self, v):
        return v if isinstance(v, M) else M(self.value(v), self)

    def store(self, v):
        if isinstance(v, M) and isinstance(v.v, pn.Double):
            return v
        if type(v) is int and v == 0:
            return self._zero
        return M(pv.to_double(self.value(v)), self)

    def lit(self, text):
        cache = self.__dict__.setdefault("_lits", {})
        if text not in cache:
            # the tokeniser's conversion (pcbasic's own decimal to MBF single)
            cache[text] = M(self.values.from_repr(text.encode("ascii"), allow_nonnum=False), self)
        return cache[text]

    def exact(self, v):
        if isinstance(v, M):
            return _fraction(v.v)
        return Fraction(v)

    def read_number(self, text: str):
        raw = text.encode("latin-1", "replace")
        v = self.values.from_repr(raw, allow_nonnum=True)
        return M(pv.to_double(v), self)

    # functions --------------------------------------------------------------------------
    def sqr(self, v):
        x = self.value(v)
        if pv._bool_gt(pn.Integer(None, self.values).from_int(0), x):
            raise BasicError("Illegal function call")
        return M(pv.sqr_([x]), self)

    def int_(self, v):
        return M(pv.int_([self.value(v)]), self)

    def div(self, a, b):
        return self.num(a) / b

    def cint(self, v):
        if isinstance(v, int):
            r = v
        else:
            x = self.value(v)
            if isinstance(x, pn.Integer):
                r = x.to_int()
            else:
                r = x.to_int()       # pcbasic: round to nearest, halves away from zero
        if not -32768 <= r <= 32767:
            raise BasicError("Overflow")
        return int(r)

    # text ---------------------------------------------------------------------------------
    def text(self, v):
        if isinstance(v, int):
            return f"{v:d}" if v < 0 else f" {v:d}"
        return self.value(v).to_str(True, False).decode("latin-1")

    def using(self, mask: str, v):
        """pcbasic's PRINT USING for a plain numeric field (devices/formatter.py)."""
        prefix, before, after, suffix = _parse_mask(mask)
        width = before + (after + 1 if after >= 0 else 0)
        value = self.value(v).to_float()
        neg = value.is_negative()
        valstr = "-" if neg else ""
        value = value.clone().iabs()
        valstr += value.to_str_fixed(max(after, 0), after >= 0, False).decode("latin-1")
        if len(valstr) < width:
            if valstr.startswith("."):
                valstr = "0" + valstr
            elif valstr.startswith("-."):
                valstr = "-0" + valstr[1:]
        if len(valstr) > width:
            valstr = "%" + valstr
        else:
            valstr = valstr.rjust(width)
        return prefix + valstr + suffix
