"""What PONTOON's formula subroutines compute, read from their printed text (appendix G).

Global storage (subroutine 2, lines 110-170): ``K(r, c)`` holds the lower band of the symmetric
global matrix, half bandwidth 3: ``K(r, 4)`` is the diagonal entry (r, r) and ``K(r, 4 - d)`` the
entry (r, r - d). Global dof ``2*j - 1`` is the deflection of joint j, ``2*j`` its rotation
(``F(J1) = AF``, ``F(J1 + 1) = M``, lines 57, 227-228). Each subroutine that touches an element I
uses ``J1 = 2*I - 1`` (14, 15, 18, 20 write ``J1 = 2*SS - 3: I = SS - 1``; 16, 17, 19, 21 write
``J1 = 2*SS - 1: I = SS``), so ``K(J1 + a, c)`` is the entry (a, a - 4 + c) of the element's
local 4x4 block in the dof order ``[y_i, y_i', y_j, y_j']``.
"""
from __future__ import annotations

import re
from dataclasses import dataclass
from functools import lru_cache

import sympy as sp

from symbolic.basic_expr import AF_j, M_j, parse_basic
from symbolic.ends import Ends
from symbolic.printed.pontoon import LINES, TEXT, subroutine_of
from symbolic.symbols import p

PP, BB, PB, BP = (Ends.PINNED_PINNED, Ends.BUILTIN_BUILTIN, Ends.PINNED_BUILTIN,
                  Ends.BUILTIN_PINNED)

#: subroutine -> (element kind before, after): what each assembly subroutine turns the element into
#: (its REM line and its picture ``0-----0 ----> 0-----1``); ``None`` = nothing assembled yet.
TRANSITIONS: dict[int, tuple[Ends | None, Ends]] = {
    5: (None, PP), 14: (PP, PB), 15: (BP, BB), 16: (PP, BP), 17: (PB, BB),
    18: (BB, BP), 19: (BB, PB), 20: (PB, PP), 21: (BP, PP),
}
#: (before, after) -> subroutine
TRANSITION_SUBROUTINE = {v: k for k, v in TRANSITIONS.items()}
#: element kind -> subroutine building its member-force matrix KB, and its fixed-end terms
KB_SUBROUTINE = {PP: 6, PB: 7, BP: 8, BB: 9}
FEF_SUBROUTINE = {PP: 10, PB: 11, BP: 12, BB: 13}
#: subroutine 22 assembles built-in-built-in elements directly (continuous beam, lines 458-471)
BEAM_ASSEMBLY_LINES = tuple(range(458, 472))

_K = re.compile(r"^K\(J1(?: \+ (\d))?, (\d)\)$")
_F = re.compile(r"^F\(J1(?: \+ (\d))?\)$")
_KB = re.compile(r"^KB\((\d), (\d)\)$")
_END = re.compile(r"^(T1|M1|T2|M2)\(I\)$")


@dataclass(frozen=True)
class Statement:
    """One assignment of the listing: BASIC line, target as printed, right-hand side as printed."""

    line: int
    target: str
    rhs: str

    @property
    def increment_text(self) -> str:
        """For ``X = X + ...`` the printed increment ``+ ...`` (the self-reference removed)."""
        body = self.rhs.replace(" ", "")
        tgt = self.target.replace(" ", "")
        if not body.startswith(tgt):
            raise ValueError(f"PONTOON:{self.line}: {self.target} = {self.rhs} is not an increment")
        return self.rhs.replace(" ", "")[len(tgt):]

    def local_index(self) -> tuple[int, int] | int | None:
        """(row, col) of the local block for K/KB targets, the dof for F, 0-3 for T1/M1/T2/M2."""
        t = self.target.replace("  ", " ")
        if m := _K.match(t):
            a, c = int(m.group(1) or 0), int(m.group(2))
            return (a, a - 4 + c)
        if m := _KB.match(t):
            return (int(m.group(1)) - 1, int(m.group(2)) - 1)
        if m := _F.match(t):
            return int(m.group(1) or 0)
        if m := _END.match(t):
            return ("T1", "M1", "T2", "M2").index(m.group(1))
        return None


def statements(line: int) -> list[Statement]:
    """The assignments on one BASIC line (statements separated by ':'), IF/FOR/GOSUB left out."""
    out = []
    for part in TEXT[line].split(":"):
        part = part.strip()
        if "=" not in part or part.startswith(("IF", "FOR", "REM", "'", "NEXT")):
            continue
        tgt, rhs = (s.strip() for s in part.split("=", 1))
        tgt = re.sub(r"\s*,\s*", ", ", re.sub(r"\(\s*", "(", re.sub(r"\s*\)", ")", tgt)))
        tgt = re.sub(r"J1\s*\+\s*", "J1 + ", tgt)
        out.append(Statement(line, tgt, rhs))
    return out


def subroutine_lines(sub: int) -> list[int]:
    """The BASIC lines of one subroutine that are in the transcription."""
    return [n for n, _, _ in LINES if subroutine_of(n) == sub]


def _symmetric(entries: dict[tuple[int, int], sp.Expr]) -> sp.Matrix:
    M = sp.zeros(4, 4)
    for (r, c), v in entries.items():
        M[r, c] = v
        M[c, r] = v
    return M


@lru_cache(maxsize=None)
def increment(sub: int, literals: str = "exact",
              lines: tuple[int, ...] | None = None) -> tuple[sp.Matrix, sp.Matrix, sp.Matrix]:
    """(dK, dF per unit p, dF joint terms) that subroutine ``sub`` adds to the element's block.

    dK is the full symmetric 4x4 (the listing stores the lower band only); dF the load vector
    increment divided by p; the joint terms (``AF(I+1)``, ``M(I+1)`` of subroutines 5 and 22).
    """
    entries: dict[tuple[int, int], sp.Expr] = {}
    dF = sp.zeros(4, 1)
    dJ = sp.zeros(4, 1)
    for line in (lines or subroutine_lines(sub)):
        for st in statements(line):
            idx = st.local_index()
            if st.target.startswith("K("):
                entries[idx] = entries.get(idx, 0) + parse_basic(st.increment_text, literals)
            elif st.target.startswith("F("):
                e = parse_basic(st.increment_text, literals)
                dF[idx] += sp.diff(e, p)
                dJ[idx] += e.subs(p, 0)
    return _symmetric(entries), dF, dJ


@lru_cache(maxsize=None)
def kb_matrix(ends: Ends, literals: str = "exact") -> sp.Matrix:
    """The member-force matrix KB of subroutines 6-9, evaluated statement by statement."""
    env: dict[tuple[int, int], sp.Expr] = {}
    for line in subroutine_lines(KB_SUBROUTINE[Ends(ends)]):
        for st in statements(line):
            if not st.target.startswith("KB("):
                continue
            rhs = re.sub(r"KB\((\d), (\d)\)", lambda m: f"__kb_{m.group(1)}{m.group(2)}", st.rhs)
            expr = parse_basic(rhs.replace("__kb_", "kb"), literals) if "__kb_" not in rhs else None
            if expr is None:
                syms = {f"kb{r}{c}": env[(int(r) - 1, int(c) - 1)]
                        for r, c in re.findall(r"__kb_(\d)(\d)", rhs)}
                expr = sp.sympify(rhs.replace("__kb_", "kb"), locals=syms)
            env[st.local_index()] = sp.expand(expr)
    return sp.Matrix(4, 4, lambda r, c: env[(r, c)])


@lru_cache(maxsize=None)
def fixed_end_terms(ends: Ends, literals: str = "exact") -> sp.Matrix:
    """What subroutines 10-13 add to the member end forces [T1, M1, T2, M2] (per unit p)."""
    out = sp.zeros(4, 1)
    for line in subroutine_lines(FEF_SUBROUTINE[Ends(ends)]):
        for st in statements(line):
            out[st.local_index()] += sp.diff(parse_basic(st.increment_text, literals), p)
    return out


__all__ = ["TRANSITIONS", "TRANSITION_SUBROUTINE", "KB_SUBROUTINE", "FEF_SUBROUTINE", "Statement",
           "statements", "subroutine_lines", "increment", "kb_matrix", "fixed_end_terms", "AF_j", "M_j"]
