"""PONTOON's input file PONT.DAT (appendix G lines 6-22, as PONTINPUT1 writes it: appendix F
lines 92-107) read into a Structure.

Every error names the PONT.DAT line and the item on it as the program calls it
(``PONT.DAT line 3 (E) = 'abc': must start with a number``), never a field of the model: the
file has no module height or ``loads.uniform``.  Numbers are read as GW-BASIC's VAL reads them
(the leading number of the line, blanks ignored, D exponents), in ASCII digits only.
"""
from __future__ import annotations

import math
import re

import numpy as np

from pontoon.errors import LARGEST, SMALLEST, ValidationError, finite
from pontoon.model import Connection, Loads, Module, Structure, Water
from pontoon.model.limits import check_modules

_NUMBER = re.compile(r"^\s*([+-]?([0-9]+\.?[0-9]*|\.[0-9]+)([eEdD][+-]?[0-9]+)?)")


_CODES = ("M0", "N", "M2", "M3")


class _Lines:
    """PONT.DAT's lines, read one item at a time; remembers the line of every item read."""

    def __init__(self, text: str):
        # GW-BASIC reads up to the Ctrl-Z that ends a file PONTINPUT1 writes, and no further
        self.lines = text.split("\x1a")[0].splitlines()
        self.pos = 0
        self.line_of: dict[str, int] = {}

    def where(self, *items: str) -> str:
        """``PONT.DAT line 3 (E)``, or ``PONT.DAT lines 3, 5 (E, I)`` for a value made of two."""
        rows = sorted({self.line_of[i] for i in items if i in self.line_of})
        lines = f"line {rows[0]}" if len(rows) == 1 else "lines " + ", ".join(map(str, rows))
        return f"PONT.DAT {lines} ({', '.join(items)})"

    def skip_blank(self) -> None:
        while self.pos < len(self.lines) and not self.lines[self.pos].strip():
            self.pos += 1

    def line(self, item: str) -> str:
        self.skip_blank()
        if self.pos >= len(self.lines):
            raise ValidationError(f"PONT.DAT after line {len(self.lines)} ({item})", "end of file",
                                  "is missing")
        self.pos += 1
        self.line_of[item] = self.pos
        return self.lines[self.pos - 1]

    def number(self, item: str) -> float:
        """GW-BASIC VAL of the next line: its leading number; an error if there is none."""
        text = self.line(item)
        m = _NUMBER.match(text.replace(" ", "") if text.strip() else text)
        if not m:
            raise ValidationError(self.where(item), text.rstrip(), "must start with a number")
        x = float(m.group(1).replace("D", "E").replace("d", "e"))
        if not math.isfinite(x):
            raise ValidationError(self.where(item), m.group(1), "must be a finite number (it "
                                  "overflows double precision)")
        if item in _CODES:          # counts and codes have their own rules
            return x
        return finite(self.where(item), x)         # and within the range of every input

    def whole(self, item: str) -> int:
        x = self.number(item)
        if x != int(x):
            raise ValidationError(self.where(item), x, "must be a whole number")
        return int(x)


def _code(lines: _Lines, name: str, token: str) -> int:
    """One of the load codes M6..M10 (appendix G line 17): 0 or 1."""
    if token not in ("0", "1", "0.", "1.", "+0", "+1"):
        rule = "must be 0 or 1 (a load code: PONTINPUT1 lines 72-83 set it to 1 or leave it 0)"
        if not _NUMBER.fullmatch(token):
            rule = "must be a real number, 0 or 1 (a load code)"
        raise ValidationError(lines.where(name), token, rule)
    return int(float(token))


def read_pont_dat(text: str) -> Structure:
    """PONTOON's input (appendix G lines 6-22) as a Structure; K enters as Water(1, 1) and a
    breadth equal to K, so that rho g b = K."""
    r = _Lines(text)
    m0 = r.whole("M0")
    if m0 not in (1, 2, 3):
        raise ValidationError(r.where("M0"), m0, "must be 1 (symmetric), 2 (any) or 3 (continuous)")
    n_joints = r.number("N")
    if n_joints != int(n_joints):
        raise ValidationError(r.where("N"), n_joints, "must be a whole number")
    if n_joints < 2:
        raise ValidationError(r.where("N"), int(n_joints), "must be at least 2 joints (one member)")
    N = check_modules(r.where("N"), n_joints, "joints")
    ee = r.number("E")
    const_i = r.whole("M2") == 1
    ai = [r.number("I")] * (N - 1) if const_i else [r.number(f"I({i + 1})") for i in range(N - 1)]
    const_k = r.whole("M3") == 1
    kk = [r.number("K")] * (N - 1) if const_k else [r.number(f"K({i + 1})") for i in range(N - 1)]
    t1, t2, L = abs(r.number("T1")), abs(r.number("T2")), abs(r.number("L"))
    if not L > 0:
        raise ValidationError(r.where("L"), L, "member length must be positive")
    # the stand-in module (draft = height = 1) has the metacentric height GM_L = 1/2 + L^2/12 - 1/2
    # (Structure's formula), which the beam formulation does not use; it must merely not vanish,
    # which it does for L below about 2.6e-8 (L^2/12 under half an ulp of 1/2)
    if not 1 / 2 + L * L / 12 - 1 / 2 > 0:
        raise ValidationError(r.where("L"), L, "member length is too small: L^2/12 vanishes "
                              "beside 1/2 (the stand-in module's metacentric height GM_L)")
    names = ["M6", "M7", "M8", "M9", "M10"]
    codes_line = r.line("M6 M7 M8 M9 M10")
    for name in names:
        r.line_of[name] = r.line_of["M6 M7 M8 M9 M10"]
    fields = codes_line.replace(",", " ").split()
    if len(fields) < 5:
        raise ValidationError(r.where("M6 M7 M8 M9 M10"), codes_line, "must hold the five load "
                              "codes M6 M7 M8 M9 M10")
    m6, m7, m8, m9, m10 = (_code(r, name, x) for name, x in zip(names, fields))
    r.line("load codes comment")                  # '; Load-Codes: ...' (appendix G line 18)
    P = np.zeros(N - 1)
    if m9 == 1:
        P[:] = r.number("P")
    if m10 == 1:
        P = np.array([r.number(f"P({i + 1})") for i in range(N - 1)])
    AF = np.array([r.number(f"F({i + 1})") for i in range(N)]) if m7 == 1 else np.zeros(N)
    M = np.array([r.number(f"M({i + 1})") for i in range(N)]) if m8 == 1 else np.zeros(N)
    n = N - 1
    modules = []
    for i in range(n):
        k_item, i_item = ("K" if const_k else f"K({i + 1})"), ("I" if const_i else f"I({i + 1})")
        if not kk[i] > 0:
            raise ValidationError(r.where(k_item), kk[i], "foundation modulus must be positive")
        ei = ee * ai[i]
        if not SMALLEST <= ei <= LARGEST:
            raise ValidationError(r.where("E", i_item), ei, f"E*I must be positive, between "
                                  f"{SMALLEST:g} and {LARGEST:g} as every input (pontoon/model/"
                                  "limits.py)")
        modules.append(Module(L, kk[i], 1.0, 1.0, EI=ei))
    half = m0 == 1
    jf, jm, cf = AF.copy(), M.copy(), np.zeros(n)
    if half:
        # a moment on the axis acts on a rotation held at 0 (PONTOON: the unreduced last row,
        # QUIRK 2): it has no effect, and it is dropped
        cf[-1], jf[-1], jm[-1] = 2 * AF[-1], 0.0, 0.0   # the axis joint: half the centre load
        if abs(cf[-1]) > LARGEST:
            raise ValidationError(r.where(f"F({N})"), AF[-1], f"twice this axis load (the whole "
                                  f"centre load) must not exceed {LARGEST:g}")
    if m0 == 3:
        conn = Connection.rigid()
    else:
        for name, t in (("T1", t1), ("T2", t2)):
            if not t > 0:
                raise ValidationError(r.where(name), t, "lock angle must be positive")
        conn = Connection.hinged_rigid(t1, t2)
    return Structure(modules, [conn] * (n - 1), Loads(n, jf, jm, cf, None, P), Water(1.0, 1.0),
                     0.0, half)
