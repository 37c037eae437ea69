"""The BASIC semantics that PONTOON and PONTINPUT1 (thesis appendices F, G) rely on.

Two dialects matter (see legacy/quirks/PONTOON.md):

* **QuickBASIC on an x87** -- what produced Appendix H. Double variables are IEEE doubles;
  expressions are evaluated with 64-bit-significand intermediates (:mod:`legacy.xfloat`), rounded
  to double on assignment; ``VAL`` and ``INPUT #`` read a decimal straight into a double;
  assigning a non-integer to an integer variable rounds half to even (the x87 ``FISTP``;
  Microsoft KB Q28855: "CINT and Integer Assignments Round x.5 to Nearest Even Integer" in
  QuickBASIC 4.x, where MBF BASICs round x.5 up). PRINT writes a double in fixed point whenever
  16 digits suffice (QuickBASIC 4.5 help, "PRINT Statement Details": 1.1D-15 prints
  .0000000000000011, 1.1D-16 prints 1.1D-16), the same rule as GW-BASIC's below. Not known for
  QuickBASIC and taken from GW-BASIC: PRINT USING's rounding (to 16 digits first, then half up to
  the mask), the text of INPUT # fields, and that a non-number reads as 0.
  ``arithmetic="x87"`` (the default) models it; ``arithmetic="ieee"`` is the same dialect with
  plain IEEE double intermediates (for measuring how much the x87 matters).
* **GW-BASIC as pcbasic 2.0.8 emulates it** -- the oracle. Doubles are Microsoft Binary Format;
  ``VAL`` and ``INPUT #`` give *single* precision for a number of at most 7 digits (``3.2`` is read
  as 3.200000047683716 into a double variable); ``SQR`` is single precision; an integer
  assignment rounds half away from zero; division by zero prints "Division by zero" and goes
  on with the largest MBF number. ``arithmetic="mbf"`` models it with pcbasic's own MBF
  number classes (:mod:`legacy.mbf`); ``arithmetic="mbf-double"`` is pcbasic with
  ``--double`` (GW-BASIC's /D: SQR and ``^`` in double precision).

Measured with pcbasic 2.0.8 (``pcbasic X.BAS --interface=none --quit=True`` with a piped stdin):
``I = 2.5`` gives 3, ``I = -2.5`` gives -3, ``CINT(2.5)`` 3; ``PRINT USING "#####.#####"``
prints -0.000015 as ``   -0.00002``, -1E-8 as ``   -0.00000`` (the sign of a value that rounds
to zero is kept), 478846.40625 as ``%478846.40625``; ``"#.##"`` prints -.5 as ``-.50`` and .5 as
``0.50`` (a leading zero only where a digit position is free); ``PRINT 1#/3`` gives
``.3333333333333333`` (16 digits), 1D+15 ``1000000000000000``, 1D+16 ``1D+16``, 1D-16
``.0000000000000001``, 1D-17 ``1D-17``; numbers print with a leading blank or ``-`` and a trailing
blank; ``PRINT a, b`` pads to 14-column zones; files end lines with CR LF and get a Ctrl-Z at
CLOSE; ``INPUT #`` ends a number at a blank, comma or CR and then swallows blanks up to and
including a following comma or CR LF; a non-number read by ``INPUT #`` into a numeric variable
gives 0; reading past the end is "Input past end".
"""
from __future__ import annotations

import math
from decimal import ROUND_HALF_EVEN, ROUND_HALF_UP, Decimal, localcontext
from fractions import Fraction
from typing import Any, Iterator

from legacy.xfloat import X, single_literal

__all__ = ["BasicError", "Arith", "X87", "IEEE", "arith_for", "Array", "Device", "SeqFile",
           "COMMA", "SEMI", "format_number", "format_using", "parse_number_prefix",
           "basic_for"]


class BasicError(RuntimeError):
    """A BASIC run-time error ("Subscript out of range in 185"): the original stops there."""

    def __init__(self, message: str, line: int | None = None):
        self.message, self.line = message, line
        super().__init__(message if line is None else f"{message} in {line}")


# ------------------------------------------------------------------------------------------
# decimal text of numbers
# ------------------------------------------------------------------------------------------

def parse_number_prefix(text: str) -> tuple[Fraction, int, bool] | None:
    """The number at the start of ``text`` as BASIC's VAL reads it: blanks skipped anywhere,
    optional sign, digits with one point, optional E/D exponent; stops at the first other
    character. Returns (value, significant digits, D-exponent or # seen), or None when no
    digit is found (VAL gives 0)."""
    s = text.replace(" ", "").replace("\t", "")
    i, neg = 0, False
    if i < len(s) and s[i] in "+-":
        neg, i = s[i] == "-", i + 1
    point, exp10, mant, ndig, zeros = False, 0, 0, 0, 0
    seen = False
    while i < len(s):
        c = s[i]
        if c.isdigit():
            seen = True
            mant = mant * 10 + int(c)
            if point:
                exp10 -= 1
            if mant:
                ndig += 1
                zeros = zeros + 1 if (point and c == "0") else 0
        elif c == "." and not point:
            point = True
        else:
            break
        i += 1
    is_double = False
    if seen and i < len(s) and s[i] in "EeDd":
        is_double = s[i] in "Dd"
        j = i + 1
        eneg = False
        if j < len(s) and s[j] in "+-":
            eneg, j = s[j] == "-", j + 1
        e = 0
        while j < len(s) and s[j].isdigit():
            e, j = e * 10 + int(s[j]), j + 1
        exp10 += -e if eneg else e
        i = j
    elif seen and i < len(s) and s[i] == "#":
        is_double = True
    if not seen:
        return None
    value = Fraction(mant) * Fraction(10) ** exp10
    return (-value if neg else value), ndig - zeros, is_double


def _digits16(value: Fraction | float) -> tuple[int, int] | None:
    """``value`` rounded to 16 significant decimal digits, half even: (mantissa, exp10) with
    mantissa having no trailing zeros; None for zero."""
    q = Fraction(value)
    if q == 0:
        return None
    with localcontext() as ctx:      # a binary fraction has an exact decimal: enough precision
        ctx.prec = 2000
        d = Decimal(q.numerator) / Decimal(q.denominator)
        e = d.adjusted()
        r = d.scaleb(-e + 15).quantize(Decimal(1), rounding=ROUND_HALF_EVEN)
    m = int(abs(r))
    if m >= 10 ** 16:           # rounding carried into a 17th digit
        m //= 10
        e += 1
    exp10 = e - 15
    while m % 10 == 0:
        m //= 10
        exp10 += 1
    return (-m if q < 0 else m), exp10


def format_number(value: Fraction | float, digits: int = 16, exp_char: str = "D") -> str:
    """PRINT's text of a double: sign or blank, at most 16 significant digits, no leading zero,
    fixed notation unless that needs more than 17 digit places (then ``1.5D+17``); no trailing
    blank (PRINT adds it). The 16-digit rounding is correct rounding (half even)."""
    dm = _digits16(value)
    if dm is None:
        return " 0"
    m, exp10 = dm
    sign = "-" if m < 0 else " "
    ds = str(abs(m))
    top = exp10 + len(ds) - 1            # exponent of the first digit
    if top > digits - 1 or len(ds) - top > digits + 1:
        body = ds[0] + ("." + ds[1:] if len(ds) > 1 else "")
        body += f"{exp_char}{'-' if top < 0 else '+'}{abs(top):02d}"
    else:
        point = top + 1                  # digits before the point
        if point >= len(ds):
            body = ds + "0" * (point - len(ds))
        elif point > 0:
            body = ds[:point] + "." + ds[point:]
        else:
            body = "." + "0" * (-point) + ds
    return sign + body


def _parse_mask(mask: str) -> tuple[str, int, int, str]:
    """A PRINT USING mask with one numeric field: (prefix text, digits before the point,
    digits after it or -1 for no point, suffix text)."""
    start = min((i for i in (mask.find("#"), mask.find(".#")) if i >= 0), default=-1)
    if start < 0:
        raise ValueError(f"PRINT USING mask {mask!r} has no numeric field")
    i = start
    before = 0
    while i < len(mask) and mask[i] == "#":
        before, i = before + 1, i + 1
    after = -1
    if i < len(mask) and mask[i] == ".":
        after, i = 0, i + 1
        while i < len(mask) and mask[i] == "#":
            after, i = after + 1, i + 1
    return mask[:start], before, after, mask[i:]


def format_using(mask: str, value: Fraction | float) -> str:
    """``PRINT USING mask; value`` for a mask like ``"#####"`` or ``"#####.#####"``.

    The number is first rounded to 16 significant digits (PRINT's decimal form), then to the
    mask's decimals, half up (as pcbasic does). A ``-`` takes a digit position; a leading ``0``
    is printed before the point only where a position is free; a number too wide for the field
    is printed whole after a ``%``. The sign of a value that rounds to zero is kept."""
    prefix, before, after, suffix = _parse_mask(mask)
    q = Fraction(value)
    neg = q < 0
    dm = _digits16(q)
    d = Decimal(0) if dm is None else Decimal(abs(dm[0])).scaleb(dm[1])
    places = max(after, 0)
    with localcontext() as ctx:          # a huge number keeps all its digits (as pcbasic does)
        ctx.prec = 2000
        r = d.quantize(Decimal(1).scaleb(-places), rounding=ROUND_HALF_UP)
    text = f"{r:f}"
    int_part, _, frac_part = text.partition(".")
    if int_part == "0":
        int_part = ""
    width_needed = len(int_part) + (1 if neg else 0)
    if int_part == "" and width_needed < before:
        int_part = "0"
    body = ("-" if neg else "") + int_part + ("." + frac_part if after >= 0 else "")
    field_width = before + (after + 1 if after >= 0 else 0)
    if len(body) > field_width:
        body = "%" + body
    else:
        body = body.rjust(field_width)
    return prefix + body + suffix


# ------------------------------------------------------------------------------------------
# arithmetic models
# ------------------------------------------------------------------------------------------

class Arith:
    """What a dialect does with numbers. Subclasses: :class:`X87`, :class:`IEEE`, and
    :class:`legacy.mbf.MBF`. Values "in expressions" are of the model's working type; ``store``
    is an assignment to a DEFDBL variable and returns the stored value in the working type."""

    name = "abstract"
    #: half-even (QuickBASIC, x87 FISTP) or half away from zero (GW-BASIC)
    int_round_half_even = True
    #: False: division by zero is the run-time error "Division by zero" (QuickBASIC)
    soft_division_by_zero = False
    #: the error for a negative subscript: GW-BASIC (pcbasic) says "Illegal function call"
    negative_subscript = "Subscript out of range"

    def __init__(self) -> None:
        self.messages: list[str] = []   # soft error messages for the screen (GW-BASIC)

    # conversions -----------------------------------------------------------------------
    def num(self, v: Any) -> Any:
        raise NotImplementedError

    def store(self, v: Any) -> Any:
        raise NotImplementedError

    def zero(self) -> Any:
        return self.store(0)

    def lit(self, text: str) -> Any:
        """An unsuffixed literal of at most 7 digits: a single-precision constant."""
        cache = self.__dict__.setdefault("_lits", {})
        if text not in cache:
            cache[text] = self.num(single_literal(text))
        return cache[text]

    def exact(self, v: Any) -> Fraction:
        raise NotImplementedError

    def read_number(self, text: str) -> Any:
        """The stored double that VAL(text) / INPUT # gives (0 when no number)."""
        p = parse_number_prefix(text)
        if p is None:
            return self.zero()
        return self.store_fraction(p[0], p[1], p[2])

    def store_fraction(self, q: Fraction, ndigits: int, is_double: bool) -> Any:
        raise NotImplementedError

    # functions ---------------------------------------------------------------------------
    def sqr(self, v: Any) -> Any:
        raise NotImplementedError

    def int_(self, v: Any) -> Any:
        """INT(v): floor."""
        return self.num(math.floor(self.exact(v)))

    def div(self, a: Any, b: Any) -> Any:
        """a / b, with the dialect's division by zero."""
        try:
            return a / b
        except ZeroDivisionError:
            raise BasicError("Division by zero") from None

    def cint(self, v: Any) -> int:
        """The integer an assignment to an integer variable (or a subscript) takes."""
        if isinstance(v, int):
            r = v
        else:
            q = self.exact(v)
            if self.int_round_half_even:
                r = round(q)             # Fraction.__round__ is half to even
            else:
                r = math.floor(abs(q) + Fraction(1, 2)) * (1 if q >= 0 else -1)
        if not -32768 <= r <= 32767:
            raise BasicError("Overflow")
        return int(r)

    def text(self, v: Any) -> str:
        """PRINT's text of a number (sign or blank, no trailing blank)."""
        if isinstance(v, int):
            return f"{v:d}" if v < 0 else f" {v:d}"
        return format_number(self.exact(v))

    def using(self, mask: str, v: Any) -> str:
        return format_using(mask, self.exact(v) if not isinstance(v, int) else Fraction(v))


class X87(Arith):
    """QuickBASIC on an x87: 64-bit intermediates (:class:`legacy.xfloat.X`), doubles stored."""

    name = "x87"

    def num(self, v):
        if isinstance(v, X):
            return v
        return X.of(v)

    def store(self, v):
        if isinstance(v, X):
            try:
                return X.of(v.to_double())
            except OverflowError:
                raise BasicError("Overflow") from None
        if isinstance(v, int):
            return X.of(float(v)) if abs(v) < 2 ** 53 else X.of(Fraction(v)).stored()
        return X.of(float(v))

    def exact(self, v):
        if isinstance(v, X):
            return v.to_fraction()
        return Fraction(v)

    def store_fraction(self, q, ndigits, is_double):
        try:
            return X.of(float(q))        # float(Fraction) rounds correctly (half even)
        except OverflowError:
            raise BasicError("Overflow") from None

    def sqr(self, v):
        v = self.num(v)
        if v < 0:
            raise BasicError("Illegal function call")
        return v.sqrt()


class IEEE(Arith):
    """The QuickBASIC dialect with plain IEEE double intermediates (Python floats)."""

    name = "ieee"

    def num(self, v):
        return float(v) if not isinstance(v, float) else v

    def store(self, v):
        v = float(v)
        if not math.isfinite(v):
            raise BasicError("Overflow")
        return v

    def exact(self, v):
        return Fraction(v)

    def store_fraction(self, q, ndigits, is_double):
        try:
            return float(q)
        except OverflowError:
            raise BasicError("Overflow") from None

    def sqr(self, v):
        if v < 0:
            raise BasicError("Illegal function call")
        return math.sqrt(v)

    def int_(self, v):
        return float(math.floor(v))


def arith_for(name: str) -> Arith:
    """A fresh arithmetic model by name: "x87" (default), "ieee", "mbf" (pcbasic as it runs by
    default) or "mbf-double" (pcbasic --double: SQR and ^ in double precision)."""
    if name == "x87":
        return X87()
    if name == "ieee":
        return IEEE()
    if name in ("mbf", "mbf-double"):
        from legacy.mbf import MBF
        return MBF(double_math=name == "mbf-double")
    raise ValueError(f"arithmetic: {name!r} is not one of 'x87', 'ieee', 'mbf', 'mbf-double'")


# ------------------------------------------------------------------------------------------
# arrays and FOR loops
# ------------------------------------------------------------------------------------------

class DefdblDefintIJ:
    """The variables of a program that opens with ``DEFDBL A-Z: DEFINT I-J`` (PONTINPUT1 line 1,
    PONTOON line 2), as attributes: a name starting with I or J is an integer (assigning rounds,
    ``arith.cint``), every other name a double (``arith.store``: one rounding on assignment); a
    variable never assigned reads 0 (or "" for a string, a name ending in ``_s``). Names ending in
    ``_`` (arrays) and those in ``INTERNAL`` (the interpreter's own state) are plain attributes.
    The subclass sets ``self.arith`` first."""

    INTERNAL: frozenset = frozenset({"arith"})

    def __setattr__(self, name: str, value: Any) -> None:
        if name in self.INTERNAL or name.endswith("_") or name.endswith("_s"):
            object.__setattr__(self, name, value)
        elif name[0] in "ij":
            object.__setattr__(self, name, self.arith.cint(value))
        else:
            object.__setattr__(self, name, self.arith.store(value))

    def __getattr__(self, name: str) -> Any:
        if name.startswith("__") or name in self.INTERNAL:
            raise AttributeError(name)
        if name.endswith("_s"):
            return ""
        if name[0] in "ij":
            return 0
        return self.arith.zero()


class Array:
    """A DIMmed BASIC array, subscripts from 0 to each bound (OPTION BASE 0).

    ``kind`` is "dbl" (DEFDBL: values stored through ``arith.store``), "int" (DEFINT: rounded
    by ``arith.cint``) or "str". Subscripts are rounded like integer assignments; one outside
    its bound is "Subscript out of range" (the original stops)."""

    __slots__ = ("arith", "dims", "kind", "data", "name")

    def __init__(self, arith: Arith, dims: tuple[int, ...], kind: str = "dbl", name: str = "?"):
        self.arith, self.dims, self.kind, self.name = arith, tuple(dims), kind, name
        size = 1
        for d in self.dims:
            size *= d + 1
        zero = arith.zero() if kind == "dbl" else (0 if kind == "int" else "")
        self.data = [zero] * size

    def _flat(self, idx) -> int:
        if not isinstance(idx, tuple):
            idx = (idx,)
        if len(idx) != len(self.dims):
            raise BasicError("Wrong number of dimensions")
        flat = 0
        for k, d in zip(idx, self.dims):
            k = k if type(k) is int else self.arith.cint(k)
            if k < 0:
                raise BasicError(self.arith.negative_subscript)
            if k > d:
                raise BasicError("Subscript out of range")
            flat = flat * (d + 1) + k
        return flat

    def __getitem__(self, idx):
        return self.data[self._flat(idx)]

    def __setitem__(self, idx, value):
        if self.kind == "dbl":
            value = self.arith.store(value)
        elif self.kind == "int":
            value = self.arith.cint(value)
        self.data[self._flat(idx)] = value


def basic_for(ns: Any, var: str, start: Any, stop: Any, step: int = 1) -> Iterator[None]:
    """``FOR var = start TO stop [STEP step] ... NEXT`` on attribute ``var`` of ``ns``.

    The limit is evaluated once; the body may change the variable (NEXT adds the step to its
    current value); the loop is skipped when start is already past the limit; after the loop
    the variable is one step past the limit, as in BASIC."""
    if var[0] in "ij":
        stop = ns.arith.cint(stop)
    setattr(ns, var, start)
    while True:
        v = getattr(ns, var)
        if (step > 0 and v > stop) or (step < 0 and v < stop):
            return
        yield None
        setattr(ns, var, getattr(ns, var) + step)


# ------------------------------------------------------------------------------------------
# PRINT to a device
# ------------------------------------------------------------------------------------------

class _Sep:
    def __init__(self, name: str):
        self.name = name

    def __repr__(self) -> str:
        return self.name


#: the separators of a PRINT list: ``PRINT a; b`` is ``dev.print(a, SEMI, b)``
SEMI, COMMA = _Sep("SEMI"), _Sep("COMMA")


class Device:
    """A PRINT destination (the screen or a sequential file opened for output).

    ``print(*items)``: strings as they are, numbers as PRINT writes them (text plus a blank),
    SEMI joins, COMMA moves to the next 14-column zone; a trailing separator suppresses the
    newline. ``print_using(mask, *values, newline)`` writes each value through the mask.
    Lines end with CR LF. No line wrapping is modelled (PONTOON's lines are short)."""

    ZONE = 14

    def __init__(self, arith: Arith):
        self.arith = arith
        self.parts: list[str] = []
        self.col = 0

    def write(self, s: str) -> None:
        self.parts.append(s)
        nl = s.rfind("\n")
        self.col = len(s) - nl - 1 if nl >= 0 else self.col + len(s)

    def print(self, *items: Any) -> None:
        newline = True
        for it in items:
            newline = True
            if it is SEMI:
                newline = False
            elif it is COMMA:
                newline = False
                self.write(" " * (self.ZONE - self.col % self.ZONE))
            elif isinstance(it, str):
                self.write(it)
            else:
                self.write(self.arith.text(it) + " ")
        if newline:
            self.write("\r\n")

    def print_using(self, mask: str, *values: Any, newline: bool = True) -> None:
        for v in values:
            self.write(self.arith.using(mask, v))
        if newline:
            self.write("\r\n")

    def getvalue(self) -> str:
        return "".join(self.parts)


# ------------------------------------------------------------------------------------------
# sequential input file
# ------------------------------------------------------------------------------------------

class SeqFile:
    """A sequential file opened FOR INPUT: ``LINE INPUT #`` and numeric ``INPUT #``.

    CR LF, lone CR and lone LF all end a line; a Ctrl-Z ends the file."""

    def __init__(self, text: str, arith: Arith, name: str = "PONT.DAT"):
        cut = text.find("\x1a")
        self.text = text if cut < 0 else text[:cut]
        self.pos = 0
        self.arith = arith
        self.name = name

    def eof(self) -> bool:
        return self.pos >= len(self.text)

    def _newline_at(self, i: int) -> int:
        """Length of the line end at i (2 for CR LF, 1 for CR or LF), 0 if none."""
        t = self.text
        if t.startswith("\r\n", i):
            return 2
        return 1 if i < len(t) and t[i] in "\r\n" else 0

    def line_input(self) -> str:
        """LINE INPUT #: the rest of the current line, its line end swallowed."""
        if self.eof():
            raise BasicError("Input past end")
        t, i = self.text, self.pos
        j = i
        while j < len(t) and t[j] not in "\r\n":
            j += 1
        self.pos = j + self._newline_at(j)
        return t[i:j]

    def input_word(self) -> str:
        """The text of one numeric INPUT # item (blanks, CR and LF before it skipped; ended by a
        blank, comma or line end; trailing blanks and one following comma or line end
        swallowed)."""
        t = self.text
        while self.pos < len(t) and t[self.pos] in " \t\r\n":
            self.pos += 1
        if self.eof():
            raise BasicError("Input past end")
        j = self.pos
        while j < len(t) and t[j] not in " ,\r\n":
            j += 1
        word = t[self.pos:j]
        k = j
        if k < len(t) and t[k] in " \t":
            while k < len(t) and t[k] in " \t":
                k += 1
            if k < len(t) and t[k] == ",":
                k += 1
            elif self._newline_at(k):
                k += self._newline_at(k)
        elif k < len(t) and t[k] == ",":
            k += 1
        elif self._newline_at(k):
            k += self._newline_at(k)
        self.pos = k
        return word

    def input_number(self) -> Any:
        """INPUT # into a double variable: the stored value (0 for a non-number)."""
        return self.arith.read_number(self.input_word())


def val(arith: Arith, text: str) -> Any:
    """VAL(text) as the double it is stored into."""
    return arith.read_number(text)
