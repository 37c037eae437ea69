"""What the five Fortran ports (HINGE, ELASTIC, RIGID, RIGID1, RIGID2; thesis appendices A-E,
text lines ~2298-4186) share as Fortran 77 compiled by gfortran 12 (``-std=legacy -O0
-ffixed-form``): REAL arithmetic, INTEGER conversions, list-directed and formatted output, and
the units they read and write.

Every rule below was measured on gfortran 12.2 (Debian), see ``tests/test_fortran_runtime.py``
which compares this module with the compiler byte for byte.

Arithmetic
----------
REAL is IEEE single precision: ``real = numpy.float32``.  A numpy float32 scalar operation
(``+ - * /``, ``abs``, ``numpy.sqrt``) rounds once, as gfortran's SSE code does at -O0.
numpy >= 2 (NEP 50) keeps ``float32 op python-int`` and ``float32 op python-float`` in float32,
but a Python float literal is first rounded to double and then to float32 (a double rounding that
can differ from gfortran's correctly rounded constant), and anything touching a ``numpy.float64``
becomes float64.  The safe way: write every REAL constant as ``f32('0.5')``, every integer
constant that meets a REAL as a Python int (an INTEGER*REAL product converts the integer to REAL
exactly as gfortran does for |n| < 2**24), and never let a float64 in.
``x**2`` is ``x*x`` (gfortran emits ``mulss``); every other integer power calls libgcc's
``__powisf2`` (repeated squaring): use :func:`powi`.

This holds for x86-64 code without FMA (the default ``-march=x86-64``): gfortran -O0 keeps
every REAL operation in an SSE register of single precision, and does not contract ``a*b+c``.
Python's ``math`` functions return doubles: use ``abs()`` and numpy ufuncs on float32 instead.
INTEGER arithmetic: :func:`idiv` (``I/J``), :func:`imod` (``MOD``), :func:`ifix` (``INT(X)``,
``I=X``), :func:`wrap32` (overflow wraps modulo 2**32).

API
---
``real``, ``REAL``, ``INTEGER``, ``f32(text)``, ``idiv(a, b)``, ``imod(a, b)``, ``ifix(x)``,
``flt(n)``, ``wrap32(n)``, ``powi(x, n)``; ``list_directed(*items) -> str``,
``formatted(fmt, values) -> str``, ``e_edit(x, w, d, e=None)``, ``f_edit(x, w, d)``,
``i_edit(n, w, m=None)``, ``list_real(x)``, ``parse_format(fmt)``; ``InputUnit`` (``from_text``,
``read_a``, ``read_list``, ``read_real``, ``read_integer``); ``FortranProgram`` (``print``,
``write``, ``write_fmt``, ``read_a``, ``read``, ``read_real``, ``read_integer``, ``open``,
``close``, ``close_all``, ``run``, ``main``) and ``ProgramResult``; errors ``FortranError``,
``UndefinedValue``, ``NonTermination``.

Output rules (gfortran 12, REAL(4) and INTEGER(4))
--------------------------------------------------
List-directed ``WRITE(u,*)`` / ``PRINT*`` (:func:`list_directed`):

- one record per statement, never wrapped, however long (also on stdout);
- the record starts with one blank; items are separated by one blank, except that no blank
  separates two consecutive CHARACTER items; CHARACTER items are written as they are;
- INTEGER(4): right-justified in 11 columns (``I11``);
- REAL(4): 9 significant digits, correctly rounded from the exact binary value (ties to even).
  If the rounded value r is 0 or 0.1 <= |r| < 1e9 it is written in F form with 9 significant
  digits (0 as ``0.00000000``, 0.5 as ``0.500000000``, 1e8 as ``100000000.``) right-justified in
  12 columns followed by 4 blanks; otherwise in E form ``d.ddddddddE+ee`` right-justified in 16.
  -0.0 keeps its sign (``-0.00000000``).  Infinity/-Infinity/NaN are right-justified in 16.

Formatted ``WRITE(u,fmt)`` (:func:`formatted`):

- ``Ew.d``: ``0.ddddd`` times a power of ten, mantissa correctly rounded (ties to even),
  exponent ``E+ee`` (``+eee`` without the E beyond 99), -0.0 as ``-0.00000E+00``, zero as
  ``0.00000E+00``; right-justified in w; the leading 0 is dropped if it does not fit, then
  ``*`` * w.  Infinity as ``Infinity`` (``Inf`` if w < 8), NaN as ``NaN``, right-justified.
- ``nX`` moves n columns right; blanks appear only if something is written after them (a
  trailing ``X`` writes nothing).
- format reversion: when the list is not exhausted at the final ``)``, a new record starts and
  the format resumes at the last top-level ``(`` group, with its repeat count (or at the start of
  the format if there is none); output stops at the first data edit descriptor (or the final
  ``)``) met with an exhausted list.  ``WRITE(1,6)`` with no items writes an empty record.

Input rules
-----------
- records end at LF; a CR before the LF is dropped (CR LF files and stdin read as LF ones);
  a last record without LF is read.
- list-directed ``READ(u,*) v``: each READ starts at a new record; blank records are skipped
  until a value is found; the rest of the last record used is discarded.  Values are separated
  by blanks, tabs, commas, semicolons (gfortran 12 takes ``;`` like ``,``) or the end of the
  record; ``r*c`` repeats c r times; a null value (``,,`` or ``r*``) and a slash (which ends
  the READ) leave the variables unchanged; ``0*c`` is "Zero repeat count in item 1 of list
  input".  A REAL value is
  [sign] digits [. digits] [exponent], exponent E/D/Q [sign] digits or just sign digits,
  converted correctly rounded to float32 (``strtof``); ``inf``, ``infinity``, ``nan`` are taken.
  A mantissa with a point but no digit (``.``, ``-.``, ``.e5``) is "Error during floating
  point read"; other malformed values (``15.x``, ``1.e``, ``e5``, ``+``) "Bad real number in
  item 1 of list input".  ``1e39`` reads as Infinity, ``1e-46`` as 0 (no error).
  An INTEGER value must be [sign] digits (``9.`` is "Bad integer for item 1 in list input",
  ``99999999999`` "Integer overflow while reading item 1").
- ``READ(*,8) FILNAM`` with ``8 FORMAT(A8)``, ``CHARACTER*8``: the first 8 characters of the
  record, blank-padded; OPEN uses the name with trailing blanks removed.
- errors (gfortran writes them on stderr and exits with status 2):
  ``Fortran runtime error: End of file``,
  ``Fortran runtime error: Cannot open file 'NAME': No such file or directory``,
  ``Fortran runtime error: Bad integer for item 1 in list input``,
  ``Fortran runtime error: Bad real number in item 1 of list input``.

Units
-----
:class:`FortranProgram` holds stdin (unit 5 / ``*``), stdout (unit 6 / ``*`` / PRINT) and the
file units.  A WRITE to a unit that was never opened opens ``fort.<unit>`` in the working
folder (created or truncated at the first WRITE, so a run that fails before its first WRITE(1,..)
leaves no ``fort.1``, as the original does); the files are closed at the end or on an error, so
the records written before a failure stay in the file, as gfortran leaves them.
"""
from __future__ import annotations

import functools
import io
import math
import re
import sys
from dataclasses import dataclass, field
from decimal import Decimal, InvalidOperation
from fractions import Fraction
from pathlib import Path
from typing import Callable, Iterable, Iterator, Sequence, TextIO

import numpy as np

real = np.float32
#: The Fortran kinds a READ item can have.
REAL = "REAL"
INTEGER = "INTEGER"

INT_MIN = -2**31
INT_MAX = 2**31 - 1
_F32_MAX = Fraction(int(np.finfo(np.float32).max))
_F32_MIN_SUBNORMAL = Fraction(2) ** -149


# --------------------------------------------------------------------------------------------
# errors

class FortranError(RuntimeError):
    """A run-time error of the gfortran library; ``message`` is its text after
    ``Fortran runtime error: `` (the original then exits with status 2)."""

    def __init__(self, message: str, unit: int | str | None = None, file: str | None = None,
                 line: int | None = None, source: str | None = None):
        super().__init__(message)
        self.message = message
        self.unit = unit
        self.file = file
        self.line = line
        self.source = source

    def report(self) -> str:
        """The text gfortran writes on stderr (without its backtrace)."""
        head = ""
        if self.line is not None:
            where = f"At line {self.line} of file {self.source or '?'}"
            if self.unit is not None:
                where += f" (unit = {self.unit}" + (f", file = '{self.file}'" if self.file is not None else "") + ")"
            head = where + "\n"
        return f"{head}Fortran runtime error: {self.message}\n\nError termination.\n"


class UndefinedValue(RuntimeError):
    """A READ met a null value or a slash, so the variable keeps what it held before, and the
    port was not told what that was (``old=None``).  In the compiled originals the scalars of
    the main program live on the stack (gfortran 12 -O0), so that value is whatever memory
    held: not reproducible (measured: HINGE given '/' for NP goes on and exits 0 with whatever
    NP held); pass ``old=`` where the original's value is known.  The port stops there instead:
    ``python -m legacy.<program>`` reports it as gfortran reports its errors (where, then what)
    with exit status 2 (issue 12, finding 9)."""

    def __init__(self, message: str, unit: int | str | None = None, file: str | None = None,
                 line: int | None = None, source: str | None = None):
        super().__init__(message)
        self.message, self.unit, self.file, self.line, self.source = message, unit, file, line, source

    def report(self) -> str:
        """The error in gfortran's layout, saying that it is the port that stops."""
        return FortranError.report(self).replace(  # type: ignore[arg-type]
            "Fortran runtime error: ", "Port stopped (the original would go on with an "
            "undefined value): ", 1)


class NonTermination(RuntimeError):
    """The port stopped a loop that, in the original, would never end (the original loops
    forever on this input)."""


# --------------------------------------------------------------------------------------------
# arithmetic

def _f32_from_fraction(fr: Fraction, negative: bool, flush_subnormal: bool) -> np.float32:
    """The float32 nearest to ``fr`` (>= 0), ties to even; sign applied afterwards."""
    sign = -1 if negative else 1
    if fr == 0:
        return real(-0.0) if negative else real(0.0)
    if flush_subnormal:
        # a REAL constant: gfortran (MPFR) rounds it to 24 significant bits first; below the
        # smallest subnormal that is "Real constant underflows its kind" -> 0 (measured:
        # 1.4E-45 and 7.1E-46 give 0, 1.5E-45 gives 2**-149); below the smallest normal it is
        # then rounded again to the subnormal grid (a double rounding: measured, the exact
        # midpoint of 2 and 3 * 2**-149 plus 1e-100 gives 2)
        q = _round_bits(fr, 24)
        if q < _F32_MIN_SUBNORMAL:
            return real(-0.0) if negative else real(0.0)
        if q < Fraction(2) ** -126:
            fr = _round_grid(q, _F32_MIN_SUBNORMAL)
        else:
            fr = q
    if fr > 2 * _F32_MAX:
        return real(sign * np.inf)
    if fr < Fraction(2) ** -151:
        return real(-0.0) if negative else real(0.0)
    with np.errstate(over="ignore"):
        c = np.float32(float(fr))
        cands = {c, np.nextafter(c, np.float32(np.inf)), np.nextafter(c, np.float32(0))}
    best = None
    for cand in cands:
        if not np.isfinite(cand):
            continue
        err = abs(Fraction(float(cand)) - fr)
        key = (err, int(np.array(cand).view(np.uint32)) & 1)
        if best is None or key < best[0]:
            best = (key, cand)
    cand = best[1]
    # overflow: beyond max + half an ulp rounds to infinity
    half_ulp = Fraction(2) ** 103
    if fr >= _F32_MAX + half_ulp:
        return real(sign * np.inf)
    return real(sign * cand)


def _round_grid(fr: Fraction, step: Fraction) -> Fraction:
    """``fr`` rounded to a multiple of ``step``, ties to even."""
    n = fr / step
    k = n.numerator // n.denominator
    rest = n - k
    if rest > Fraction(1, 2) or (rest == Fraction(1, 2) and k % 2):
        k += 1
    return k * step


def _round_bits(fr: Fraction, bits: int) -> Fraction:
    """``fr`` > 0 rounded to ``bits`` significant binary digits, ties to even."""
    e = fr.numerator.bit_length() - fr.denominator.bit_length()
    if Fraction(2) ** e > fr:
        e -= 1
    return _round_grid(fr, Fraction(2) ** (e - bits + 1))


# ASCII digits only: Python's \d also matches other scripts' digits, which gfortran refuses
_NUMBER = re.compile(r"^([+-]?)([0-9]*)(?:\.([0-9]*))?(?:(?:[eEdDqQ]([+-]?[0-9]+))|([+-][0-9]+))?$")


def _parse_real_text(text: str, flush_subnormal: bool) -> np.float32 | None:
    """A Fortran REAL literal or list-input value -> float32, or None if it is not one."""
    s = text.strip()
    low = s.lower()
    neg = low.startswith("-")
    body = low.lstrip("+-") if low[:1] in "+-" else low
    if low[:1] in "+-" and len(low) > 1 and low[1] in "+-":
        return None
    if body in ("inf", "infinity"):
        return real(-np.inf if neg else np.inf)
    if body == "nan" or re.fullmatch(r"nan\([0-9a-z_]*\)", body):
        return real(np.nan)
    m = _NUMBER.match(s)
    if not m:
        return None
    sign, ip, fp, e1, e2 = m.groups()
    if not ip and not fp:
        if fp is not None:   # '.', '+.', '.e5': gfortran hands it to strtof, which fails
            raise _FloatReadError()
        return None
    exp = e1 if e1 is not None else e2
    try:
        dec = Decimal(f"{ip or '0'}.{fp or '0'}e{exp or '0'}")
    except InvalidOperation:  # pragma: no cover - the regex admits only valid numbers
        return None
    return _f32_from_fraction(Fraction(dec), sign == "-", flush_subnormal)


class _FloatReadError(ValueError):
    """A value with a decimal point but no digit ('.', '-.', '.e5')."""


def f32(literal: str | int) -> np.float32:
    """A REAL constant as gfortran converts it: correctly rounded to float32 from the decimal
    text (``f32('0.5')``, ``f32('1E6')``, ``f32('15.')``), subnormals included; below the
    smallest subnormal 2**-149 gfortran warns and gives 0, and so does this; above the largest
    REAL gfortran refuses to compile, and this raises ValueError.  Pass the text, not a Python
    float."""
    if isinstance(literal, (int, np.integer)) and not isinstance(literal, bool):
        return real(int(literal))
    if not isinstance(literal, str):
        raise TypeError(f"f32: give the constant as text (got {literal!r}) to avoid double rounding")
    try:
        value = _parse_real_text(literal, flush_subnormal=True)
    except _FloatReadError:
        value = None
    if value is None or not np.isfinite(value):
        raise ValueError(f"f32: {literal!r} is not a finite Fortran REAL constant")
    return value


def idiv(a: int, b: int) -> int:
    """INTEGER division ``A/B``: truncates toward zero (-7/2 = -3)."""
    if b == 0:
        raise ZeroDivisionError("INTEGER division by zero (the original dies with SIGFPE)")
    q = abs(a) // abs(b)
    return q if (a >= 0) == (b >= 0) else -q


def wrap32(n: int) -> int:
    """An INTEGER(4) result as the x86-64 code gfortran -O0 emits leaves it: modulo 2**32
    (``N=2*NP`` with NP = 2**30 gives -2**31).  Python ints never overflow; apply this where an
    original's INTEGER arithmetic can leave the range."""
    return (n + 2**31) % 2**32 - 2**31


def imod(a: int, b: int) -> int:
    """``MOD(A,B)`` for INTEGER: A - INT(A/B)*B, the sign of A (MOD(-7,2) = -1)."""
    return a - idiv(a, b) * b


def ifix(x: np.float32 | float) -> int:
    """``INT(X)`` and INTEGER assignment ``I = X`` for REAL X: truncation toward zero.
    Out of the INTEGER(4) range, and for NaN, the x86-64 ``cvttss2si`` that gfortran -O0 emits
    gives -2147483648 (measured: INT(1E6*5000.) = -2147483648)."""
    v = float(x)
    if not math.isfinite(v):
        return INT_MIN
    t = math.trunc(v)
    if t < INT_MIN or t > INT_MAX:
        return INT_MIN
    return t


def flt(n: int) -> np.float32:
    """``REAL(N)`` / the INTEGER-to-REAL conversion of mixed arithmetic (round to nearest)."""
    return real(n)


def powi(x: np.float32, n: int) -> np.float32:
    """``X**N`` for REAL X and INTEGER N as gfortran 12 -O0 computes it: ``X**2`` is ``X*X``;
    every other exponent is libgcc's ``__powisf2`` (square-and-multiply in float, then 1/y for
    N < 0)."""
    x = real(x)
    if n == 2:
        return x * x
    m = n
    k = -m if m < 0 else m
    y = x if k % 2 else real(1)
    with np.errstate(over="ignore", under="ignore"):
        while True:
            k >>= 1
            if not k:
                break
            x = x * x
            if k % 2:
                y = y * x
        if m < 0:
            with np.errstate(divide="ignore"):
                y = real(1) / y
    return real(y)


# --------------------------------------------------------------------------------------------
# output: edit descriptors

def _nonfinite(x: float, w: int) -> str:
    if math.isnan(x):
        text = "NaN"
    else:
        neg = x < 0
        text = "Infinity" if w >= 8 + neg else "Inf"
        if neg:
            text = "-" + text
    if len(text) > w:
        return "*" * w
    return text.rjust(w)


def e_edit(x: np.float32 | float, w: int, d: int, e: int | None = None) -> str:
    """The ``Ew.d`` (``Ew.dEe``) field for a REAL value, exactly as gfortran writes it
    (scale factor 0: ``0.ddddd`` * 10**exp)."""
    v = float(x)
    if not math.isfinite(v):
        return _nonfinite(v, w)
    neg = math.copysign(1.0, v) < 0
    if v == 0:
        digits, exp = "0" * d, 0
    elif d > 0:
        t = "%.*e" % (d - 1, abs(v))      # d significant digits, correctly rounded, ties to even
        digits = t[0] + t[2:d + 1] if d > 1 else t[0]
        exp = int(t[d + 2 if d > 1 else 2:]) + 1
    else:
        raise ValueError(f"E{w}.0 editing (no digit after the point) is not implemented")
    ae = abs(exp)
    if e is None:
        if ae <= 99:
            etext = f"E{'-' if exp < 0 else '+'}{ae:02d}"
        elif ae <= 999:
            etext = f"{'-' if exp < 0 else '+'}{ae:03d}"
        else:
            return "*" * w
    else:
        if ae >= 10 ** e:
            return "*" * w
        etext = f"E{'-' if exp < 0 else '+'}{ae:0{e}d}"
    body = "." + digits + etext
    sign = "-" if neg else ""
    text = sign + "0" + body
    if len(text) > w:
        text = sign + body
    if len(text) > w:
        return "*" * w
    return text.rjust(w)


def f_edit(x: np.float32 | float, w: int, d: int) -> str:
    """The ``Fw.d`` field for a REAL value (gfortran: correctly rounded; -0.0 and values that
    round to zero keep a minus sign; the leading 0 of |x| < 1 is dropped if it does not fit)."""
    v = float(x)
    if not math.isfinite(v):
        return _nonfinite(v, w)
    neg = math.copysign(1.0, v) < 0
    text = "%.*f" % (d, abs(v))     # correctly rounded, ties to even
    if d == 0:
        text += "."
    sign = "-" if neg else ""
    out = sign + text
    if len(out) > w and text.startswith("0."):
        out = sign + text[1:]
    if len(out) > w:
        return "*" * w
    return out.rjust(w)


def i_edit(n: int, w: int, m: int | None = None) -> str:
    """The ``Iw`` / ``Iw.m`` field for an INTEGER value."""
    n = int(n)
    digits = str(abs(n))
    if m is not None:
        digits = digits.zfill(m) if m > 0 else ("" if n == 0 else digits)
    text = ("-" if n < 0 else "") + digits
    if len(text) > w:
        return "*" * w
    return text.rjust(w)


def list_real(x: np.float32) -> str:
    """One REAL(4) item of a list-directed record (without its separator): 16 characters."""
    v = float(x)
    if v != v or v == math.inf or v == -math.inf:
        return _nonfinite(v, 16)
    if v == 0.0:
        return " -0.00000000    " if math.copysign(1.0, v) < 0 else "  0.00000000    "
    s = "%.8e" % v            # 9 significant digits, correctly rounded, ties to even
    neg = s[0] == "-"
    if neg:
        s = s[1:]
    e10 = int(s[11:])
    if -1 <= e10 <= 8:        # F form: 0.1 <= |r| < 1e9
        digits = s[0] + s[2:10]
        text = ("0." + digits) if e10 < 0 else digits[:e10 + 1] + "." + digits[e10 + 1:]
        return (("-" + text) if neg else text).rjust(12) + "    "
    etext = ("E-%02d" % -e10) if e10 < 0 else ("E+%02d" % e10)
    return (("-" if neg else "") + s[:10] + etext).rjust(16)


def _kind(item: object) -> str:
    if isinstance(item, str):
        return "CHARACTER"
    if isinstance(item, (bool, np.bool_)):
        raise TypeError("LOGICAL items are not supported")
    if isinstance(item, np.float32):
        return REAL
    if isinstance(item, (int, np.integer)):
        return INTEGER
    raise TypeError(f"{item!r} ({type(item).__name__}) is neither REAL (numpy.float32), INTEGER "
                    "(int) nor CHARACTER (str): a float64 here means the port left single precision")


def list_directed(*items: np.float32 | int | str) -> str:
    """The record that ``WRITE(u,*) items`` / ``PRINT*, items`` writes, with its newline.
    REAL items must be ``numpy.float32``, INTEGER items ``int``, CHARACTER items ``str``
    (array sections: unpack them, e.g. ``list_directed(*a[1:n+1])``)."""
    out = []
    prev_char = False
    f32type = np.float32
    for k, item in enumerate(items):
        if type(item) is f32type:      # the common case, without the checks of _kind
            out.append(" ")
            out.append(list_real(item))
            prev_char = False
            continue
        kind = _kind(item)
        if k == 0:
            out.append(" ")
        elif not (kind == "CHARACTER" and prev_char):
            out.append(" ")
        if kind == "CHARACTER":
            out.append(item)
        elif kind == REAL:
            out.append(list_real(item))
        else:
            n = int(item)
            if not INT_MIN <= n <= INT_MAX:
                raise OverflowError(f"INTEGER(4) item {n} out of range")
            out.append(str(n).rjust(11))
        prev_char = kind == "CHARACTER"
    if not items:
        out.append("")
    return "".join(out) + "\n"


# --------------------------------------------------------------------------------------------
# output: FORMAT statements

@dataclass
class _Desc:
    """One edit descriptor: kind in E F I A X / ' (literal); w, d, e, m its numbers."""
    kind: str
    w: int | None = None
    d: int | None = None
    e: int | None = None
    text: str = ""


@dataclass
class _Group:
    repeat: int
    items: list = field(default_factory=list)


_TOKEN = re.compile(r"""\s*(?:
    (?P<lit>'(?:[^']|'')*'|"(?:[^"]|"")*")
  | (?P<open>(?P<rep>\d+)?\s*\()
  | (?P<close>\))
  | (?P<comma>,)
  | (?P<slash>(?P<srep>\d+)?/)
  | (?P<x>(?P<xn>\d+)?\s*[xX])
  | (?P<ed>(?P<erep>\d+)?\s*(?P<letter>[eEfFiIaAgG]|[eE][sS])\s*(?P<w>\d+)?(?:\.(?P<d>\d+))?(?:[eE](?P<e>\d+))?)
  )""", re.VERBOSE)


@functools.lru_cache(maxsize=256)
def parse_format(fmt: str) -> _Group:
    """Parse a FORMAT specification such as ``'(5(X,E12.5))'`` or ``'5(X,E12.5)'``."""
    s = fmt.strip()
    if not (s.startswith("(") and s.endswith(")")):
        s = "(" + s + ")"
    pos = 0
    stack: list[_Group] = []
    root: _Group | None = None
    while pos < len(s):
        m = _TOKEN.match(s, pos)
        if not m or m.end() == pos:
            if s[pos:].strip() == "":
                break
            raise ValueError(f"format {fmt!r}: cannot read {s[pos:]!r}")
        pos = m.end()
        if m.group("open"):
            g = _Group(int(m.group("rep") or 1))
            if stack:
                stack[-1].items.append(g)
            else:
                root = g
            stack.append(g)
        elif m.group("close"):
            if not stack:
                raise ValueError(f"format {fmt!r}: unbalanced ')'")
            stack.pop()
        elif m.group("comma"):
            continue
        elif not stack:
            raise ValueError(f"format {fmt!r}: text after the final ')'")
        elif m.group("lit"):
            q = m.group("lit")
            stack[-1].items.append(_Desc("'", text=q[1:-1].replace(q[0] * 2, q[0])))
        elif m.group("slash"):
            for _ in range(int(m.group("srep") or 1)):
                stack[-1].items.append(_Desc("/"))
        elif m.group("x"):
            stack[-1].items.append(_Desc("X", w=int(m.group("xn") or 1)))
        else:
            letter = m.group("letter").upper()
            if letter in ("G", "ES"):
                raise ValueError(f"format {fmt!r}: {letter} editing is not implemented")
            w = m.group("w")
            if letter != "A" and w is None:
                raise ValueError(f"format {fmt!r}: {letter} needs a width")
            d = m.group("d")
            if letter in ("E", "F") and d is None:
                raise ValueError(f"format {fmt!r}: {letter}{w} needs .d")
            desc = _Desc(letter, int(w) if w else None, int(d) if d is not None else None,
                         int(m.group("e")) if m.group("e") else None)
            for _ in range(int(m.group("erep") or 1)):
                stack[-1].items.append(desc)
    if stack or root is None:
        raise ValueError(f"format {fmt!r}: unbalanced '('")
    return root


def _has_data(g: _Group) -> bool:
    return any(_has_data(i) if isinstance(i, _Group) else i.kind in "EFIA" for i in g.items)


def _walk(g: _Group) -> Iterator[_Desc]:
    for _ in range(g.repeat):
        for item in g.items:
            if isinstance(item, _Group):
                yield from _walk(item)
            else:
                yield item


def formatted(fmt: str, values: Iterable[np.float32 | int | str]) -> str:
    """The records that ``WRITE(u,fmt) values`` writes (each with its newline), with format
    reversion, e.g. ``formatted('(X,E12.5)', f[1:n+1])`` gives one value per record."""
    root = parse_format(fmt)
    vals = list(values)
    if vals and not _has_data(root):
        raise FortranError("Insufficient data descriptors in format after reversion")
    # reversion point: the last top-level group, else the whole format
    groups = [i for i in root.items if isinstance(i, _Group)]
    rev = _Group(1, [groups[-1]]) if groups else _Group(1, list(root.items))
    records: list[str] = []
    line: list[str] = []
    col = 0          # the column the next character goes to
    cur = 0          # the length of the record so far (col > cur after X: pending blanks)
    k = 0

    def put(text: str) -> None:
        nonlocal col, cur
        if col > cur:
            line.append(" " * (col - cur))
        line.append(text)
        col += len(text)
        cur = col

    current = root
    while True:
        for desc in _walk(current):
            if desc.kind in "EFIA":
                if k == len(vals):
                    break
                v = vals[k]
                k += 1
                kind = _kind(v)
                if desc.kind in "EF":
                    if kind != REAL:
                        raise FortranError(f"Expected REAL for item {k} in formatted transfer, got {kind}")
                    put(e_edit(v, desc.w, desc.d, desc.e) if desc.kind == "E" else f_edit(v, desc.w, desc.d))
                elif desc.kind == "I":
                    if kind != INTEGER:
                        raise FortranError(f"Expected INTEGER for item {k} in formatted transfer, got {kind}")
                    put(i_edit(v, desc.w, desc.d))
                else:
                    if kind != "CHARACTER":
                        raise FortranError(f"Expected CHARACTER for item {k} in formatted transfer, got {kind}")
                    put(v if desc.w is None else (v[:desc.w] if len(v) >= desc.w else v.rjust(desc.w)))
            elif desc.kind == "X":
                col += desc.w
            elif desc.kind == "'":
                put(desc.text)
            elif desc.kind == "/":
                records.append("".join(line))
                line, col, cur = [], 0, 0
        else:
            if k < len(vals):
                records.append("".join(line))
                line, col, cur = [], 0, 0
                current = rev
                continue
        break
    records.append("".join(line))
    return "".join(r + "\n" for r in records)


# --------------------------------------------------------------------------------------------
# input

def _split_values(record: str, absorb_comma: bool = False) -> Iterator[tuple[str, str]]:
    """The list-input values of one record as (text, ends): ends is '/' for a slash, else ''.
    gfortran 12 takes ';' as a separator like ',' even with DECIMAL='POINT' (measured).
    ``absorb_comma``: the record follows a record end that already separates (a blank record
    at the start of the READ, or a value that ended its record): gfortran then takes a first
    ',' (not a ';') as that same separator, not as a null value (measured: "\n,5" reads 5,
    ",5" and "\n;5" read a null value)."""
    i, n = 0, len(record)
    if absorb_comma:
        while i < n and record[i] in " \t":
            i += 1
        if i < n and record[i] == ",":
            i += 1
    record = record.replace(";", ",")
    while i < n:
        while i < n and record[i] in " \t":
            i += 1
        if i >= n:
            return
        if record[i] == "/":
            yield "", "/"
            return
        if record[i] == ",":
            yield "", ","   # null value
            i += 1
            continue
        j = i
        while j < n and record[j] not in " \t,/":
            j += 1
        text = record[i:j]
        # consume separator: blanks, optionally one comma
        while j < n and record[j] in " \t":
            j += 1
        if j < n and record[j] == ",":
            j += 1
        yield text, ""
        i = j


def _records(text: str) -> list[str]:
    """The records of a text: split at LF only (a last record without LF counts)."""
    lines = text.split("\n")
    if lines and lines[-1] == "":
        lines.pop()
    return lines


class InputUnit:
    """A sequential formatted unit read record by record (stdin or an OPENed file).
    ``lines`` are the records, with or without their line ends."""

    def __init__(self, lines: Iterable[str], unit: int | str, name: str):
        self._lines = iter(lines)
        self.unit = unit
        self.name = name

    @classmethod
    def from_text(cls, text: str, unit: int | str, name: str) -> "InputUnit":
        """A unit reading the records of ``text`` (the content of a file)."""
        return cls(_records(text), unit, name)

    def _next_record(self) -> str | None:
        try:
            line = next(self._lines)
        except StopIteration:
            return None
        if line.endswith("\n"):
            line = line[:-1]
        if line.endswith("\r"):   # gfortran ends a record at CR LF too (measured: 'P1\r\n' -> 'P1')
            line = line[:-1]
        return line

    def _eof(self) -> FortranError:
        return FortranError("End of file", self.unit, self.name)

    def read_a(self, width: int) -> str:
        """``READ(u,'(Aw)') C`` into CHARACTER*w: the first w characters of the next record,
        padded with blanks."""
        rec = self._next_record()
        if rec is None:
            raise self._eof()
        return rec[:width].ljust(width)

    def read_list(self, kinds: Sequence[str], old: Sequence[object] | None = None) -> list:
        """``READ(u,*) v1, v2, ...`` with each ``kinds[i]`` REAL or INTEGER: the values read,
        where a null value or a slash leaves ``old[i]`` (None if not given)."""
        result: list = list(old) if old is not None else [None] * len(kinds)
        k = 0
        first = True
        ended_by_comma = False
        while k < len(kinds):
            rec = self._next_record()
            if rec is None:
                raise self._eof()
            absorb = not first and not ended_by_comma
            first = False
            ended_by_comma = rec.rstrip(" \t").endswith((",", ";"))
            for text, ends in _split_values(rec, absorb):
                if ends == "/":
                    return result
                if text == "":
                    items: list[str | None] = [None]
                else:
                    m = re.fullmatch(r"([0-9]+)\*(.*)", text)
                    if m:
                        r = int(m.group(1))
                        if r == 0:
                            raise FortranError(f"Zero repeat count in item {k + 1} of list input",
                                               self.unit, self.name)
                        items = [m.group(2) or None] * r
                    else:
                        items = [text]
                for item in items:
                    if k >= len(kinds):
                        break
                    if item is not None:
                        result[k] = self._convert(item, kinds[k], k + 1)
                    k += 1
                if k >= len(kinds):
                    break
        return result

    def _convert(self, text: str, kind: str, item: int) -> np.float32 | int:
        if kind == REAL:
            try:
                v = _parse_real_text(text, flush_subnormal=False)
            except _FloatReadError:
                raise FortranError("Error during floating point read", self.unit, self.name) from None
            if v is None:
                raise FortranError(f"Bad real number in item {item} of list input", self.unit, self.name)
            return v
        if kind == INTEGER:
            if not re.fullmatch(r"[+-]?[0-9]+", text):
                raise FortranError(f"Bad integer for item {item} in list input", self.unit, self.name)
            n = int(text)
            if not INT_MIN <= n <= INT_MAX:
                raise FortranError(f"Integer overflow while reading item {item}", self.unit, self.name)
            return n
        raise ValueError(f"kind {kind!r} is neither REAL nor INTEGER")

    def read_real(self, old: np.float32 | None = None) -> np.float32:
        """``READ(u,*) X`` for one REAL X (a null value or slash keeps ``old``; with
        ``old=None`` that is :class:`UndefinedValue`)."""
        (v,) = self.read_list([REAL], [old])
        if v is None:
            raise UndefinedValue(f"READ({self.unit},*) on {self.name!r} met a null value or a slash: "
                                 "the variable keeps its previous, undefined, value", self.unit,
                                 self.name)
        return v

    def read_integer(self, old: int | None = None) -> int:
        """``READ(u,*) N`` for one INTEGER N (a null value or slash keeps ``old``; with
        ``old=None`` that is :class:`UndefinedValue`)."""
        (v,) = self.read_list([INTEGER], [old])
        if v is None:
            raise UndefinedValue(f"READ({self.unit},*) on {self.name!r} met a null value or a slash: "
                                 "the variable keeps its previous, undefined, value", self.unit,
                                 self.name)
        return v


# --------------------------------------------------------------------------------------------
# the program and its units

@dataclass
class ProgramResult:
    """What a port produced when run by :meth:`FortranProgram.run`."""
    stdout: str
    stderr: str
    returncode: int
    files: dict[str, bytes]


class FortranProgram:
    """The units of one run: ``*``/5 is stdin, ``*``/6 and PRINT are stdout, other units are
    files in ``folder`` (``fort.<n>`` unless OPENed with a name).

    Use it as a context manager (the files are closed on the way out, also on an error), or
    through :meth:`run` (tests) and :meth:`main` (``python -m legacy.<program>``); these two
    run the body under ``numpy.errstate(all='ignore')``: gfortran does not trap, so 0/0 is a
    quiet NaN and an overflow an Infinity, without numpy's RuntimeWarnings.
    ``source`` (e.g. ``'HINGE.f'``) only serves the "At line N of file ..." error text.
    """

    def __init__(self, stdin: TextIO | str | None = None, stdout: TextIO | None = None,
                 folder: str | Path = ".", source: str | None = None):
        self._wrapper: io.TextIOWrapper | None = None
        if isinstance(stdin, str):
            stdin = iter(_records(stdin))
        elif stdin is None:
            # records end at LF only, as for gfortran (text-mode sys.stdin would also end one
            # at a lone CR); Latin-1 passes every byte through
            buffer = getattr(sys.stdin, "buffer", None)
            if buffer is not None:
                self._wrapper = stdin = io.TextIOWrapper(buffer, encoding="latin-1", newline="\n")
            else:
                stdin = sys.stdin
        self.stdin = InputUnit(stdin, 5, "stdin")
        self.stdout = stdout if stdout is not None else sys.stdout
        self.folder = Path(folder)
        self.source = source
        self._inputs: dict[int, InputUnit] = {}
        self._outputs: dict[int, TextIO] = {}

    # -- context
    def __enter__(self) -> "FortranProgram":
        return self

    def __exit__(self, *exc) -> None:
        self.close_all()

    def close_all(self) -> None:
        """END: every unit is closed (written records stay in their files)."""
        for f in self._outputs.values():
            f.close()
        self._outputs.clear()
        self._inputs.clear()
        if self._wrapper is not None:   # give sys.stdin.buffer back open
            self._wrapper.detach()
            self._wrapper = None
        try:
            self.stdout.flush()
        except (AttributeError, ValueError):  # pragma: no cover
            pass

    def _located(self, err, line: int | None):
        err.line = line
        err.source = self.source
        return err

    # -- OPEN / CLOSE
    def open(self, unit: int, file: str, status: str = "OLD", line: int | None = None) -> None:
        """``OPEN(UNIT=unit,FILE=file,STATUS='OLD')``: the name loses its trailing blanks; a
        missing file is "Cannot open file 'NAME': No such file or directory"."""
        if status.upper() != "OLD":
            raise NotImplementedError("only STATUS='OLD' is used by the originals")
        name = file.rstrip(" ")
        path = self.folder / name
        if name == "" or not path.is_file():
            raise self._located(FortranError(f"Cannot open file '{name}': No such file or directory",
                                             unit), line)
        with open(path, encoding="latin-1", newline="\n") as fh:
            self._inputs[unit] = InputUnit.from_text(fh.read(), unit, name)

    def close(self, unit: int) -> None:
        """``CLOSE(UNIT=unit)``."""
        self._inputs.pop(unit, None)
        f = self._outputs.pop(unit, None)
        if f is not None:
            f.close()

    # -- READ
    def _input(self, unit: int | str) -> InputUnit:
        if unit in ("*", 5):
            return self.stdin
        try:
            return self._inputs[unit]
        except KeyError:
            raise NotImplementedError(f"READ from unit {unit} that was never OPENed") from None

    def read_a(self, unit: int | str, width: int = 8, line: int | None = None) -> str:
        """``READ(unit,8) FILNAM`` with ``8 FORMAT(A8)`` and ``CHARACTER*8 FILNAM``."""
        try:
            return self._input(unit).read_a(width)
        except FortranError as err:
            raise self._located(err, line)

    def read(self, unit: int | str, *kinds: str, old: Sequence[object] | None = None,
             line: int | None = None) -> list:
        """``READ(unit,*) v1, ...``: kinds are REAL / INTEGER; see :meth:`InputUnit.read_list`."""
        try:
            values = self._input(unit).read_list(kinds, old)
        except FortranError as err:
            raise self._located(err, line)
        if old is None and None in values:
            raise self._located(UndefinedValue(
                f"READ({unit},*) met a null value or a slash before item {values.index(None) + 1}"
                ": the variable keeps its previous, undefined, value", unit,
                self._input(unit).name), line)
        return values

    def read_real(self, unit: int | str, old: np.float32 | None = None, line: int | None = None) -> np.float32:
        """``READ(unit,*) X`` for one REAL; see :meth:`InputUnit.read_real`."""
        try:
            return self._input(unit).read_real(old)
        except (FortranError, UndefinedValue) as err:
            raise self._located(err, line)

    def read_integer(self, unit: int | str, old: int | None = None, line: int | None = None) -> int:
        """``READ(unit,*) N`` for one INTEGER; see :meth:`InputUnit.read_integer`."""
        try:
            return self._input(unit).read_integer(old)
        except (FortranError, UndefinedValue) as err:
            raise self._located(err, line)

    # -- WRITE / PRINT
    def _output(self, unit: int | str) -> TextIO:
        if unit in ("*", 6):
            return self.stdout
        f = self._outputs.get(unit)
        if f is None:
            f = open(self.folder / f"fort.{unit}", "w", encoding="latin-1", newline="\n")
            self._outputs[unit] = f
        return f

    def print(self, *items: np.float32 | int | str) -> None:
        """``PRINT*, items``."""
        self.stdout.write(list_directed(*items))

    def write(self, unit: int | str, *items: np.float32 | int | str) -> None:
        """``WRITE(unit,*) items`` (one record)."""
        self._output(unit).write(list_directed(*items))

    def write_fmt(self, unit: int | str, fmt: str, values: Iterable[np.float32 | int | str] = (),
                  line: int | None = None) -> None:
        """``WRITE(unit,label) values`` with the FORMAT of that label, e.g.
        ``p.write_fmt(1, '(X,E12.5)', f[1:n+1])``.  A value of the wrong type is gfortran's
        "Expected REAL for item 1 in formatted transfer, got INTEGER"."""
        out = self._output(unit)
        try:
            text = formatted(fmt, values)
        except FortranError as err:
            err.unit = 6 if unit == "*" else unit
            err.file = None if unit in ("*", 6) else f"fort.{unit}"
            raise self._located(err, line)
        out.write(text)

    # -- running
    @classmethod
    def run(cls, body: Callable[["FortranProgram"], None], stdin: str, folder: str | Path,
            source: str | None = None) -> ProgramResult:
        """Run ``body(program)`` in ``folder`` answering ``stdin``; a FortranError becomes the
        gfortran stderr text and return code 2, as the compiled original would end."""
        out = io.StringIO()
        prog = cls(stdin=stdin, stdout=out, folder=folder, source=source)
        stderr, rc = "", 0
        try:
            with prog, np.errstate(all="ignore"):
                body(prog)
        except (FortranError, UndefinedValue) as err:
            stderr, rc = err.report(), 2
        files = {p.name: p.read_bytes() for p in Path(folder).iterdir() if p.is_file()}
        return ProgramResult(out.getvalue(), stderr, rc, files)

    @classmethod
    def main(cls, body: Callable[["FortranProgram"], None], source: str | None = None) -> int:
        """``python -m legacy.<program>``: stdin/stdout of the process, the current folder;
        a FortranError is reported on stderr and the exit status is 2, as gfortran's."""
        prog = cls(source=source)
        try:
            with prog, np.errstate(all="ignore"):
                body(prog)
        except (FortranError, UndefinedValue) as err:
            sys.stdout.flush()
            sys.stderr.write(err.report())
            return 2
        return 0
