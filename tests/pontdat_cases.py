"""Generated PONT.DAT inputs for PONTOON (thesis appendix G), spelled as PONTINPUT1 writes them.

PONTINPUT1 (appendix F) writes PONT.DAT in its lines 92-107::

    93  PRINT #1, M0, "; Structure type"
    94  PRINT #1, N, "; Number of Nodes"
    95  PRINT #1, EE, "; Modulus of Elasticity"
    96  PRINT #1, M2, "; IF=1 Constant I ELSE variable I"
    97  IF M2 = 1 THEN PRINT #1, AI ELSE FOR I = 1 TO N - 1: PRINT #1, AI (I): NEXT I
    98  PRINT #1, M3, "; IF=1 Constant K ELSE variable I"
    99  IF M3 = 1 THEN PRINT #1, KK ELSE FOR I = 1 TO N - 1: PRINT #1, KK (I): NEXT I
    100 PRINT #1, T1, "; Positive Rigid Rotation"
    101 PRINT #1, T2, "; Negative Rigid Rotation"
    102 PRINT #1, L, "; Member Lengths"
    103 PRINT #1, M6, M7, M8, M9, M10
    104 PRINT #1, "; Load-Codes: Distributed; joint-Moment-& Forces"
    105 IF M6 = 1 THEN IF M5 = 1 THEN PRINT #1, P ELSE FOR I = 1 TO N - 1: PRINT #1, P(I): NEXT I
    106 IF M7 = 1 THEN FOR I = 1 TO N: PRINT #1, AF (I): NEXT I
    107 IF M8 = 1 THEN FOR I = 1 TO N: PRINT #1, M (I): NEXT I

and PONTOON reads it back in its lines 6-22 (``LINE INPUT`` + ``VAL`` for M0, N, EE, M2, M3, T1,
T2, L; ``INPUT #`` for AI, KK, the load codes and the loads). Every variable is a double
(``DEFDBL A-Z``). :meth:`PontDat.text` reproduces that text byte for byte as pcbasic 2.0.8 writes it
(numbers with a leading blank or ``-`` and a trailing blank, 14-column print zones after a comma,
CR LF line ends, Ctrl-Z at CLOSE); ``scripts/record_pcbasic_pontoon.py`` checks this by running
lines 93-107 themselves under pcbasic for every recorded case.

**Fair spelling** (legacy/quirks/PCBASIC-vs-QB.md, items 1-2): GW-BASIC's ``VAL`` and ``INPUT #``
read a number of at most 7 significant digits as *single* precision, QuickBASIC reads it as a
double, and for a number of 8 or more digits the two round a decimal to different binary formats
(MBF 56-bit vs IEEE 53-bit mantissa). Every value generated here is therefore a binary fraction
``m * 2**e`` with ``m`` below ``2**24`` whose decimal expansion has at most 15 significant digits:
it is exactly a single, an MBF double and an IEEE double, and it is printed exactly, so both
dialects read the very same number. The recording script checks the bits that pcbasic reads
(``MKD$``) against :meth:`PontDat.values`.

Array bounds: the transcribed PONTOON.BAS dimensions its arrays 150 (the thesis prints 200;
legacy/quirks/PCBASIC-vs-QB.md item 4), and K(,), F(), FA() are indexed up to 2N, so N <= 75.
R() is dimensioned 100: a run of more than 100 load cycles stops with "Subscript out of range".

Two ways to get cases: :func:`fixed_cases` (a deterministic list from a seeded generator, the one
the recordings under ``tests/recordings/pcbasic_pontoon/`` were made from) and :func:`pontdat`
(a hypothesis strategy over the same space, for live runs).
"""
from __future__ import annotations

import math
import random
from dataclasses import dataclass, field
from decimal import Decimal
from fractions import Fraction
from typing import Any, Callable, Sequence

import numpy as np

#: the largest N the transcribed PONTOON.BAS accepts (DIM ...(150), rows up to 2N)
N_MAX = 75
#: seed of the fixed list (changing it invalidates the recordings)
SEED = 19950606
#: number of cases in the fixed list
N_FIXED = 152
#: significant decimal digits a generated value may have (PRINT shows 16; keep one spare)
MAX_DIGITS = 15
#: significant bits a generated value may have (a single's mantissa)
MAX_BITS = 24

STRUCTURES = {1: "SYMMETRIC STRUCTURE", 2: "ANTISYMMETRIC STRUCTURE", 3: "BEAM ON ELASTIC FOUNDATION"}


# --------------------------------------------------------------------------------------------
# numbers: exact binary fractions, spelled as GW-BASIC's PRINT spells a double
# --------------------------------------------------------------------------------------------

def _dec_digits(q: Fraction) -> tuple[int, int]:
    """(mantissa without trailing zeros, exp10) of the exact decimal of a binary fraction."""
    if q == 0:
        return 0, 0
    num, den = abs(q.numerator), q.denominator
    k = den.bit_length() - 1
    if den != 1 << k:
        raise ValueError(f"value {q} is not a binary fraction")
    mant, exp10 = num * 5 ** k, -k
    while mant % 10 == 0:
        mant //= 10
        exp10 += 1
    return mant, exp10


def _bits(q: Fraction) -> int:
    """Significant bits of a binary fraction's mantissa."""
    num = abs(q.numerator)
    while num and num % 2 == 0:
        num //= 2
    return num.bit_length()


def reads_as_single(spelling: str) -> bool:
    """True when GW-BASIC (pcbasic 2.0.8, ``numbers.str_to_decimal``) reads this number as a
    *single*: no ``D`` exponent and at most 7 digits counted from the first non-zero one
    (trailing zeros after the point not counted). QuickBASIC always reads a double."""
    digits = zeros = 0
    point = nonzero = False
    for c in spelling.strip().lstrip("+-").upper():
        if c.isdigit():
            nonzero = nonzero or c != "0"
            if nonzero:
                digits += 1
                zeros = zeros + 1 if (point and c == "0") else 0
        elif c == "." and not point:
            point = True
        elif c == "D":
            return False
        else:
            break
    return digits - zeros <= 7


def is_fair(q: Fraction) -> bool:
    """True when both dialects read the printed ``q`` as the very same number: ``q`` is a binary
    fraction whose exact decimal has at most :data:`MAX_DIGITS` significant digits (so PRINT
    writes it exactly), of at most 53 significant bits (exact in an IEEE and an MBF double), and
    of at most :data:`MAX_BITS` = 24 bits when GW-BASIC reads its spelling as a single."""
    if q == 0:
        return True
    den = q.denominator
    if den & (den - 1) or not 2 ** -100 < abs(q) < 2 ** 100:
        return False
    mant, _ = _dec_digits(q)
    if len(str(mant)) > MAX_DIGITS or _bits(q) > 53:
        return False
    return _bits(q) <= MAX_BITS or not reads_as_single(basic_str(q))


def fair(x: float, bits: int = 8) -> Fraction:
    """``x`` rounded to a nearby fair value (:func:`is_fair`) of at most ``bits`` significant bits;
    fewer bits are used where the decimal expansion would be too long (tiny values)."""
    if x == 0 or not math.isfinite(x):
        if x == 0:
            return Fraction(0)
        raise ValueError(f"cannot spell {x!r}")
    for b in range(bits, 0, -1):
        e = math.frexp(x)[1] - b
        q = Fraction(round(x / 2.0 ** e)) * Fraction(2) ** e
        if q != 0 and is_fair(q):
            return q
    raise ValueError(f"no fair spelling near {x!r}")


def basic_str(q: Fraction) -> str:
    """``q`` as GW-BASIC's PRINT writes a double: 16 significant digits (here all exact), fixed
    notation unless the exponent exceeds 15 or more than 17 digit places would be needed, then
    ``D`` notation; a leading blank (or ``-``) and a trailing blank. Matches pcbasic 2.0.8's
    ``Float.to_str`` for exact values."""
    if q == 0:
        return " 0 "
    sign = "-" if q < 0 else " "
    mant, exp10 = _dec_digits(q)
    digits = str(mant)
    if len(digits) > 16:
        raise ValueError(f"{q} needs more than 16 digits")
    lead = exp10 + len(digits) - 1           # exponent of the leading digit
    if lead > 15 or len(digits) - lead > 17:
        body = digits[0] + ("." + digits[1:] if len(digits) > 1 else "")
        body += "D" + ("-" if lead < 0 else "+") + f"{abs(lead):02d}"
    else:
        point = lead + 1                     # digits before the point
        if point >= len(digits):
            body = digits + "0" * (point - len(digits))
        elif point > 0:
            body = digits[:point] + "." + digits[point:]
        else:
            body = "." + "0" * (-point) + digits
    return sign + body + " "


def _zone_line(items: Sequence[str]) -> str:
    """``PRINT #1, a, b, ...``: each comma moves to the next 14-column zone (pcbasic measured: a
    field ending exactly on a zone boundary skips to the one after)."""
    out = ""
    for i, s in enumerate(items):
        if i:
            out += " " * ((len(out) // 14 + 1) * 14 - len(out))
        out += s
    return out


def mbf_double_bytes(q: Fraction) -> bytes:
    """The 8 bytes of ``q`` as a Microsoft Binary Format double (what ``MKD$`` returns): seven
    mantissa bytes little endian (the top bit is the sign, the leading 1 implicit), then the
    exponent byte (bias 128, value = 0.1mmm... * 2**(exp-128)). ``q`` must be exact in 56 bits."""
    if q == 0:
        return bytes(8)
    a = abs(q)
    e = 0
    while a >= 1:
        a /= 2
        e += 1
    while a < Fraction(1, 2):
        a *= 2
        e -= 1
    m = a * 2 ** 56
    if m.denominator != 1:
        raise ValueError(f"{q} is not exact in an MBF double")
    m = int(m) & ~(1 << 55)
    if q < 0:
        m |= 1 << 55
    return m.to_bytes(7, "little") + bytes([e + 128])


# --------------------------------------------------------------------------------------------
# one PONT.DAT
# --------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class PontDat:
    """One PONTOON input, as the answers given to PONTINPUT1.

    ``m0`` structure type (1 symmetric half structure, 2 whole structure, 3 beam on elastic
    foundation); ``n`` joints; ``ee`` Young's modulus; ``ai`` / ``kk`` one value (constant, M2 /
    M3 = 1) or N-1 values (variable, M2 / M3 = 2) of the second moment and foundation modulus;
    ``t1`` / ``t2`` the positive / negative locking rotation as entered (PONTINPUT1 stores their
    absolute values); ``l`` member length; ``p`` member loads: None (M6 = 0), one value (constant,
    M5 = 1 so M9 = 1) or N-1 values (M5 = 2 so M10 = 1); ``af`` / ``m`` joint loads / moments: None
    (M7 / M8 = 0) or N values. ``note`` says how the case was made (not part of PONT.DAT).
    """

    m0: int
    n: int
    ee: Fraction
    ai: tuple[Fraction, ...]
    kk: tuple[Fraction, ...]
    t1: Fraction
    t2: Fraction
    l: Fraction
    p: tuple[Fraction, ...] | None = None
    af: tuple[Fraction, ...] | None = None
    m: tuple[Fraction, ...] | None = None
    note: str = field(default="", compare=False)

    def __post_init__(self) -> None:
        if self.m0 not in (1, 2, 3):
            raise ValueError(f"m0: {self.m0} is not 1, 2 or 3")
        if not 2 <= self.n <= N_MAX:
            raise ValueError(f"n: {self.n} is not in 2..{N_MAX}")
        for name, vals, sizes in (("ai", self.ai, (1, self.n - 1)), ("kk", self.kk, (1, self.n - 1)),
                                  ("p", self.p, (1, self.n - 1)), ("af", self.af, (self.n,)),
                                  ("m", self.m, (self.n,))):
            if vals is None:
                continue
            if len(vals) not in sizes:
                raise ValueError(f"{name}: {len(vals)} values, expected one of {sizes}")
            for v in vals:
                if not is_fair(Fraction(v)):
                    raise ValueError(f"{name}: {v} is not fairly spelled (see is_fair)")
        for name in ("ee", "t1", "t2", "l"):
            if not is_fair(Fraction(getattr(self, name))):
                raise ValueError(f"{name}: {getattr(self, name)} is not fairly spelled")

    # PONTINPUT1's variables ------------------------------------------------------------------
    @property
    def flags(self) -> dict[str, int]:
        """M2, M3 (1 constant, 2 variable), M5 (1 constant, 2 some pontoons, 0 none), and the
        load codes M6 (member loads), M7 (joint loads), M8 (joint moments), M9 (constant P),
        M10 (variable P) as PONTINPUT1 sets them (lines 38, 48, 72-85)."""
        m5 = 0 if self.p is None else (1 if len(self.p) == 1 else 2)
        return {"M2": 1 if len(self.ai) == 1 else 2, "M3": 1 if len(self.kk) == 1 else 2,
                "M5": m5, "M6": int(self.p is not None), "M7": int(self.af is not None),
                "M8": int(self.m is not None), "M9": int(m5 == 1), "M10": int(m5 == 2)}

    def text(self) -> str:
        """PONT.DAT as PONTINPUT1's lines 93-107 write it under pcbasic (CR LF, final Ctrl-Z)."""
        f = self.flags
        s = basic_str
        lines = [_zone_line([s(Fraction(self.m0)), "; Structure type"]),
                 _zone_line([s(Fraction(self.n)), "; Number of Nodes"]),
                 _zone_line([s(self.ee), "; Modulus of Elasticity"]),
                 _zone_line([s(Fraction(f["M2"])), "; IF=1 Constant I ELSE variable I"])]
        lines += [s(v) for v in self.ai]
        lines.append(_zone_line([s(Fraction(f["M3"])), "; IF=1 Constant K ELSE variable I"]))
        lines += [s(v) for v in self.kk]
        lines += [_zone_line([s(abs(self.t1)), "; Positive Rigid Rotation"]),
                  _zone_line([s(abs(self.t2)), "; Negative Rigid Rotation"]),
                  _zone_line([s(self.l), "; Member Lengths"]),
                  _zone_line([s(Fraction(f[k])) for k in ("M6", "M7", "M8", "M9", "M10")]),
                  "; Load-Codes: Distributed; joint-Moment-& Forces"]
        for vals in (self.p, self.af, self.m):
            if vals is not None:
                lines += [s(v) for v in vals]
        return "".join(ln + "\r\n" for ln in lines) + "\x1a"

    def values(self) -> list[tuple[str, Fraction]]:
        """Every number PONTOON reads (lines 7-22), in reading order, as (name, exact value):
        what both dialects must read into their double variables."""
        f = self.flags
        out = [("M0", Fraction(self.m0)), ("N", Fraction(self.n)), ("EE", self.ee),
               ("M2", Fraction(f["M2"]))]
        out += [(f"AI({i + 1})" if len(self.ai) > 1 else "AI", v) for i, v in enumerate(self.ai)]
        out.append(("M3", Fraction(f["M3"])))
        out += [(f"KK({i + 1})" if len(self.kk) > 1 else "KK", v) for i, v in enumerate(self.kk)]
        out += [("T1", abs(self.t1)), ("T2", -abs(self.t2)), ("L", self.l)]
        out += [(k, Fraction(f[k])) for k in ("M6", "M7", "M8", "M9", "M10")]
        if self.p is not None:
            out += [(f"P({i + 1})" if len(self.p) > 1 else "P", v) for i, v in enumerate(self.p)]
        if self.af is not None:
            out += [(f"AF({i + 1})", v) for i, v in enumerate(self.af)]
        if self.m is not None:
            out += [(f"M({i + 1})", v) for i, v in enumerate(self.m)]
        return out

    def per_member(self, vals: tuple[Fraction, ...] | None) -> list[float]:
        """A constant-or-variable member property as N-1 floats (0 for None)."""
        if vals is None:
            return [0.0] * (self.n - 1)
        return [float(vals[0])] * (self.n - 1) if len(vals) == 1 else [float(v) for v in vals]


# --------------------------------------------------------------------------------------------
# the hinged first cycle, to choose lock angles that make joints lock (an estimate only)
# --------------------------------------------------------------------------------------------

def hinged_rotation_rates(case: PontDat) -> tuple[np.ndarray, float]:
    """TT(2..N-1) of PONTOON's first cycle (all joints hinged), in float64: the change of chord
    slope at each inner joint per unit load factor (appendix G lines 56-60, 109-113, 176).

    Returns (TT(2..N-1), max|Y| / L), the second a yardstick for "a rate that is zero".
    Only used to scale the lock angles so that the first joint locks at a chosen load factor;
    nothing is compared with it.
    """
    n = case.n
    L = float(case.l)
    LL = L / 2 if case.m0 == 1 else L
    ai, kk, p = case.per_member(case.ai), case.per_member(case.kk), case.per_member(case.p)
    af = [0.0] * n if case.af is None else [float(v) for v in case.af]
    mm = [0.0] * n if case.m is None else [float(v) for v in case.m]
    ee = float(case.ee)
    K = np.zeros((2 * n, 2 * n))
    F = np.zeros(2 * n)
    F[0], F[1] = af[0], mm[0]
    for i in range(n - 1):                                   # lines 58-60, subroutine 5 (223)
        Li = LL if i == n - 2 else L
        y0, y1 = 2 * i, 2 * i + 2
        F[y0] += p[i] * Li / 2
        F[y1] += p[i] * Li / 2 + af[i + 1]
        F[y1 + 1] += mm[i + 1]
        K[y0, y0] += kk[i] * Li / 3
        K[y1, y0] += kk[i] * Li / 6
        K[y0, y1] += kk[i] * Li / 6
        K[y1, y1] += kk[i] * Li / 3
    active = [True] * (2 * n)
    for j in range(n):
        active[2 * j + 1] = False                            # J(I) = 0: rotation row dropped
    if case.m0 == 1:                                         # line 60: GOSUB 319 with SS = N
        i, Li, ei = n - 2, LL, ee * ai[n - 2]
        a, b, c = 2 * n - 4, 2 * n - 2, 2 * n - 1            # Y(N-1), Y(N), RT(N)
        F[a] -= p[i] * Li / 8
        F[b] += p[i] * Li / 8
        F[c] -= p[i] * Li ** 2 / 8
        add = {(a, a): 3 * ei / Li ** 3 - .0976 * kk[i] * Li,
               (b, a): -3 * ei / Li ** 3 - .0274 * kk[i] * Li,
               (c, a): 3 * ei / Li ** 2 - 11 * kk[i] * Li ** 2 / 280,
               (b, b): 3 * ei / Li ** 3 + .01524 * kk[i] * Li,
               (c, b): -3 * ei / Li ** 2 - 3 * kk[i] * Li ** 2 / 35,
               (c, c): 3 * ei / Li + 2 * kk[i] * Li ** 3 / 105}
        for (r, s), v in add.items():
            K[r, s] += v
            if r != s:
                K[s, r] += v
        active[c] = True
    idx = [k for k in range(2 * n) if active[k]]
    x = np.zeros(2 * n)
    x[idx] = np.linalg.solve(K[np.ix_(idx, idx)], F[idx])
    y = x[0::2]
    tt = np.zeros(n)
    for i in range(1, n - 1):                                # line 176 (0-based joint i)
        L2 = LL if i == n - 2 else L
        tt[i] = (y[i] - y[i + 1]) / L2 - (y[i - 1] - y[i]) / L
    return tt[1:n - 1], float(np.max(np.abs(y))) / L


# --------------------------------------------------------------------------------------------
# the generator (drawn through a chooser: random.Random for the fixed list, hypothesis for live)
# --------------------------------------------------------------------------------------------

class _RandomChooser:
    """Draws from a seeded :class:`random.Random`."""

    def __init__(self, rng: random.Random):
        self.rng = rng

    def integers(self, lo: int, hi: int) -> int:
        return self.rng.randint(lo, hi)

    def uniform(self, lo: float, hi: float) -> float:
        return self.rng.uniform(lo, hi)

    def choice(self, seq: Sequence[Any]) -> Any:
        return seq[self.rng.randrange(len(seq))]

    def boolean(self, p: float = 0.5) -> bool:
        return self.rng.random() < p


class _HypothesisChooser:
    """Draws through hypothesis's ``data.draw`` (so failing cases shrink)."""

    def __init__(self, draw: Callable):
        from hypothesis import strategies as st
        self.draw, self.st = draw, st

    def integers(self, lo: int, hi: int) -> int:
        return self.draw(self.st.integers(lo, hi))

    def uniform(self, lo: float, hi: float) -> float:
        # a grid of a million points (not st.floats, whose subnormals and extremes mean nothing
        # here); shrinks towards lo
        return lo + (hi - lo) * self.draw(self.st.integers(0, 10 ** 6)) / 10 ** 6

    def choice(self, seq: Sequence[Any]) -> Any:
        return self.draw(self.st.sampled_from(list(seq)))

    def boolean(self, p: float = 0.5) -> bool:
        return self.draw(self.st.integers(0, 999)) < p * 1000


LENGTHS = (0.5, 0.6, 0.75, 1, 1.5, 2, 3, 4.5, 6, 8, 10, 12, 15, 20)


def _log_uniform(ch, lo: float, hi: float) -> float:
    return math.exp(ch.uniform(math.log(lo), math.log(hi)))


def _member_values(ch, n_members: int, base: float, spread: float, symmetric: bool) -> list[float]:
    vals = [base * _log_uniform(ch, 1 / spread, spread) for _ in range(n_members)]
    if symmetric:
        vals = [vals[min(i, n_members - 1 - i)] for i in range(n_members)]
    return vals


def draw_case(ch, size: str | None = None, note: str = "", n_max: int = N_MAX,
              first: tuple[float, float] | None = None) -> PontDat:
    """One PONT.DAT drawn through the chooser ``ch``.

    ``size`` "small" (N 3-9), "medium" (10-20), "large" (31-75), "bound" (75) or None (drawn);
    N is at most
    ``n_max``; ``first`` overrides the range of the first lock's load factor. The lock
    angles are scaled to the hinged first cycle (:func:`hinged_rotation_rates`) so that the first
    joint locks at a load factor drawn in [0.004, 0.8] (smaller for smaller N): several joints then
    lock, and some unlock, before the load factor reaches 1.
    """
    m0 = ch.choice((1, 1, 2, 2, 2, 3))
    if size is None:
        size = ch.choice(("small", "small", "small", "medium", "medium", "large"))
    lo, hi = {"small": (3, 9), "medium": (10, 20), "large": (31, N_MAX), "bound": (N_MAX, N_MAX)}[size]
    lo = 2 if m0 == 3 and size == "small" else lo
    n = ch.integers(lo, max(lo, min(hi, n_max)))
    L = ch.choice(LENGTHS)
    kk0 = _log_uniform(ch, 50, 30000)
    ai0 = _log_uniform(ch, 1e-3, 10)
    # EI / (K L^4) from very flexible to very stiff members; E follows (an integer when large)
    rho = _log_uniform(ch, 1e-3, 1e3)
    ee_x = rho * kk0 * L ** 4 / ai0
    ee = Fraction(int(float(f"{ee_x:.3g}"))) if ee_x >= 1000 else fair(ee_x)
    mirror = m0 == 2 and ch.boolean(0.3)          # whole structure, mirror-symmetric: ties
    nm = n - 1
    ai = (fair(ai0),) if ch.boolean(0.6) else tuple(
        fair(v) for v in _member_values(ch, nm, ai0, 4, mirror))
    kk = (fair(kk0),) if ch.boolean(0.6) else tuple(
        fair(v) for v in _member_values(ch, nm, kk0, 4, mirror))
    w = kk0 * L * 0.01                            # a distributed load that sinks a member ~1 cm
    p = af = mm = None
    kind = ch.choice(("none", "constant", "variable", "variable"))
    if kind == "constant":
        p = (fair(w * ch.uniform(0.2, 2)),)
    elif kind == "variable":
        vals = [0.0] * nm
        for i in range(nm):
            if ch.boolean(0.35):
                vals[i] = w * ch.uniform(-0.5, 3)
        if mirror:
            vals = [vals[min(i, nm - 1 - i)] for i in range(nm)]
        p = tuple(fair(v) for v in vals)
    if ch.boolean(0.5):
        vals = [w * L * ch.uniform(-1, 4) if ch.boolean(0.3) else 0.0 for _ in range(n)]
        if mirror:
            vals = [vals[min(i, n - 1 - i)] for i in range(n)]
        af = tuple(fair(v) for v in vals)
    if ch.boolean(0.35):
        vals = [w * L * L * ch.uniform(-0.5, 0.5) if ch.boolean(0.3) else 0.0 for _ in range(n)]
        if mirror:  # a mirror image turns a moment round
            vals = [vals[i] if i < n - 1 - i else (-vals[n - 1 - i] if i > n - 1 - i else 0.0)
                    for i in range(n)]
        mm = tuple(fair(v) for v in vals)
    t1 = t2 = Fraction(1, 64)
    case = PontDat(m0, n, ee, ai, kk, t1, t2, fair(L), p, af, mm, note)
    if not _loaded(case):                         # nothing pushes: a load at mid span
        vals = [Fraction(0)] * n
        vals[n // 2] = fair(w * L)
        case = _replace(case, af=tuple(vals))
    if m0 != 3:
        case = _scale_locks(ch, case, size, first)
    return case


def _loaded(case: PontDat) -> bool:
    return any(v != 0 for vals in (case.p, case.af, case.m) if vals is not None for v in vals)


def _replace(case: PontDat, **kw) -> PontDat:
    d = {k: getattr(case, k) for k in ("m0", "n", "ee", "ai", "kk", "t1", "t2", "l", "p", "af",
                                       "m", "note")}
    d.update(kw)
    return PontDat(**d)


def _scale_locks(ch, case: PontDat, size: str,
                 first: tuple[float, float] | None = None) -> PontDat:
    """Lock angles from the hinged rotation rates: the first positive (negative) lock at a drawn
    load factor; a load pattern that turns no joint (all rates ~0) gets an extra joint load."""
    for attempt in range(4):
        tt, ref = hinged_rotation_rates(case)
        scale = float(np.max(np.abs(tt))) if tt.size else 0.0
        if tt.size and scale > 1e-6 * ref:
            break
        # no joint turns (a rigid sinking): line 177 would divide by zero everywhere. (Far from
        # the loads of a long chain single rates may still be exactly 0: GW-BASIC goes on after
        # "Division by zero", QuickBASIC stops; see legacy/quirks/PCBASIC-vs-QB.md.)
        vals = list(case.af) if case.af is not None else [Fraction(0)] * case.n
        j = 1 + (case.n - 2) // 3 + attempt if case.n > 2 else 0
        vals[min(j, case.n - 1)] += fair(float(case.kk[0]) * float(case.l) ** 2 * 0.013)
        case = _replace(case, af=tuple(vals))
    else:
        raise ValueError(f"no load pattern turns a joint of {describe(case)}")
    pos = float(np.max(tt)) if tt.size and np.max(tt) > 0 else scale
    neg = float(-np.min(tt)) if tt.size and np.min(tt) < 0 else scale
    first = first or {"small": (0.004, 0.6), "medium": (0.03, 0.8), "large": (0.6, 0.95),
                      "bound": (0.6, 0.95)}[size]
    r1 = _log_uniform(ch, *first)
    r2 = r1 * _log_uniform(ch, 0.5, 2) if ch.boolean(0.6) else r1
    t1 = fair(r1 * pos, 8)
    t2 = t1 if ch.boolean(0.3) else fair(r2 * neg, 8)
    return _replace(case, t1=t1, t2=t2)


def fixed_cases(count: int = N_FIXED, seed: int = SEED) -> list[tuple[str, PontDat]]:
    """The deterministic list of (name, case) the recordings were made from.

    One :class:`random.Random` seeded with ``seed`` draws ``count`` cases in order; the sizes
    cycle so that the list holds each structure size in fixed proportion: in 20, 13 small (N
    3-9), 5 medium (10-20), 1 large (31-75) and 1 at the bound (N = 75), the large ones with
    fewer events (pcbasic takes about 0.3 s per joint and cycle). Names are ``case000``... in
    list order.
    """
    rng = random.Random(seed)
    ch = _RandomChooser(rng)
    sizes = ("small", "medium", "small", "small", "medium", "small", "small", "large", "small",
             "medium", "small", "small", "medium", "small", "small", "bound", "small", "medium",
             "small", "small")
    out = []
    for k in range(count):
        name = f"case{k:03d}"
        out.append((name, draw_case(ch, sizes[k % len(sizes)], note=f"seed {seed}, draw {k}")))
    return out


def pontdat(max_n: int = 9, first: tuple[float, float] | None = None):
    """Hypothesis strategy: a :class:`PontDat` with N at most ``max_n`` (small and quick under
    pcbasic), drawn over the same space as :func:`fixed_cases`; ``first`` as in
    :func:`draw_case` (a later first lock means fewer cycles, a quicker pcbasic run)."""
    from hypothesis import strategies as st

    @st.composite
    def _strategy(draw):
        return draw_case(_HypothesisChooser(draw), "small", note="hypothesis", n_max=max_n,
                         first=first)
    return _strategy()


def describe(case: PontDat) -> str:
    """One line: structure type, N, which inputs vary, which loads."""
    f = case.flags
    parts = [f"M0={case.m0}", f"N={case.n}", "I var" if f["M2"] != 1 else "I const",
             "K var" if f["M3"] != 1 else "K const"]
    if f["M9"]:
        parts.append("P const")
    if f["M10"]:
        parts.append("P var")
    if f["M7"]:
        parts.append("joint loads")
    if f["M8"]:
        parts.append("joint moments")
    return ", ".join(parts)


def decimal_text(q: Fraction) -> str:
    """Exact decimal text of a binary fraction (for manifests)."""
    mant, exp10 = _dec_digits(q)
    return str((-1 if q < 0 else 1) * Decimal(mant).scaleb(exp10))


# --------------------------------------------------------------------------------------------
# recordings: one text file per case (written by scripts/record_pcbasic_pontoon.py)
# --------------------------------------------------------------------------------------------

SECTION = "@@@ "
RECORDING_HEADER = ("# produced by legacy/sources/PONTOON.BAS under pcbasic {pcbasic}, regenerate with: "
                    "python scripts/record_pcbasic_pontoon.py")
#: the recorded runs: section prefix -> what was run
VARIANTS = {"pcbasic": "pcbasic 2.0.8 as legacy.oracle.run_basic runs it (GW-BASIC: SQR and ^ "
                       "in single precision)",
            "pcbasic-double": "the same with PCBASIC.INI 'double=True' in the run folder (GW-BASIC"
                              " /D: SQR and ^ in double precision)"}


#: pcbasic /D is recorded for the cases with at most this many joints
DOUBLE_MAX_N = 12


def variants_for(case: PontDat) -> list[str]:
    """The pcbasic runs recorded for a case: the default one always, /D for N <= DOUBLE_MAX_N."""
    return ["pcbasic"] + (["pcbasic-double"] if case.n <= DOUBLE_MAX_N else [])


def encode_section(name: str, text: str) -> str:
    """A text as a recording section: a ``@@@ name flags`` line, then the text with LF line
    ends. Flags say how to restore it exactly: ``crlf`` (every line ended CR LF), ``eof`` (a
    final Ctrl-Z), ``open`` (no line end after the last line)."""
    flags = []
    t = text
    if t.endswith("\x1a"):
        flags.append("eof")
        t = t[:-1]
    bare = t.replace("\r\n", "")
    if "\r\n" in t:
        if "\r" in bare or "\n" in bare:
            raise ValueError(f"{name}: mixed line ends")
        flags.append("crlf")
        t = t.replace("\r\n", "\n")
    elif "\r" in t:
        raise ValueError(f"{name}: bare CR")
    if any(ord(c) < 32 and c != "\n" for c in t):
        raise ValueError(f"{name}: control characters")
    if t and not t.endswith("\n"):
        flags.append("open")
        t += "\n"
    if any(ln.startswith(SECTION) for ln in t.splitlines()):
        raise ValueError(f"{name}: a line starts with {SECTION!r}")
    return f"{SECTION}{name} {' '.join(flags)}".rstrip() + "\n" + t


def decode_recording(text: str) -> tuple[list[str], dict[str, str]]:
    """(header comment lines, {section name: exact text}) of a recording file."""
    header: list[str] = []
    sections: dict[str, list[str]] = {}
    flags: dict[str, list[str]] = {}
    cur = None
    for ln in text.split("\n")[:-1] if text.endswith("\n") else text.split("\n"):
        if ln.startswith(SECTION):
            name, *fl = ln[len(SECTION):].split(" ")
            cur = name
            sections[cur], flags[cur] = [], fl
        elif cur is None:
            header.append(ln)
        else:
            sections[cur].append(ln)
    out = {}
    for name, lines in sections.items():
        t = "".join(ln + "\n" for ln in lines)
        fl = flags[name]
        if "open" in fl:
            t = t[:-1]
        if "crlf" in fl:
            t = t.replace("\n", "\r\n")
        if "eof" in fl:
            t += "\x1a"
        out[name] = t
    return header, out


EVENT_RE = __import__("re").compile(
    r"^JOINT\s*(-?\d+)\s*(IS LOCKED IN POSITIVE ROTATION|IS LOCKED IN NEGATIVE ROTATION|"
    r"IS POSITIVE OPENED|IS NEGATIVE OPENED)\s*$")


def screen_events(screen: str) -> list[tuple[int, int, str]]:
    """(cycle, joint, what) for every joint message PONTOON printed (lines 187-205), in order;
    the cycle is the last "BEGINNING THE CYCLE( s )" before it."""
    cycle, out = 0, []
    for ln in screen.replace("\r\n", "\n").split("\n"):
        s = ln.strip()
        if s.startswith("BEGINNING THE CYCLE("):
            cycle = int(s[len("BEGINNING THE CYCLE("):].split(")")[0])
            continue
        m = EVENT_RE.match(s)
        if m:
            out.append((cycle, int(m.group(1)), m.group(2)))
    return out


def screen_cycles(screen: str) -> int:
    """How many load cycles the screen shows (line 62's "BEGINNING THE CYCLE")."""
    return sum(1 for ln in screen.replace("\r\n", "\n").split("\n")
               if ln.strip().startswith("BEGINNING THE CYCLE("))


def hashlib_sha256(text: str) -> str:
    """sha256 of a text encoded as Latin-1 (the manifest's section hashes)."""
    import hashlib
    return hashlib.sha256(text.encode("latin-1")).hexdigest()


def git_blob_hash(data: bytes) -> str:
    """The git blob hash of a file's bytes (what ``git hash-object`` prints)."""
    import hashlib
    return hashlib.sha1(b"blob %d\0" % len(data) + data).hexdigest()


def screen_outcome(screen: str) -> str:
    """How a PONTOON run ended, from its screen: "ok" (line 95's END after R >= 1), "not positive
    definite" (line 146-147), or "error: <message>" for a BASIC run-time error that stopped it
    (its last line, e.g. "Subscript out of range in 213")."""
    lines = [ln.strip() for ln in screen.replace("\r\n", "\n").split("\n") if ln.strip()]
    last = lines[-1].rstrip("\xff").strip() if lines else ""   # pcbasic ends a message with \xff
    if "MATRIX OF COFFICIENTS IS NOT POSITIVE DEFINITE" in lines:
        return "not positive definite"
    if __import__("re").match(r"^[A-Za-z][A-Za-z ]+ in \d+$", last):
        return f"error: {last}"
    return "ok"


def screen_warnings(screen: str) -> list[str]:
    """GW-BASIC's non-fatal messages on the screen ("Division by zero", "Overflow"): pcbasic
    prints them and goes on with the largest number; QuickBASIC would stop there."""
    return [ln.strip() for ln in screen.replace("\r\n", "\n").split("\n")
            if ln.strip().rstrip("\xff") in ("Division by zero", "Overflow")]
