"""The printed coefficients of PONTOON (appendix G): how the program changes its global matrix.

PONTOON assembles every element as pinned-pinned (subroutine 5, lines 223-233) and, each time a
joint locks or unlocks, adds or subtracts the *difference* between two element matrices with
decimal coefficients (subroutines 14-21, lines 319-452).  Its member end forces use the element
matrices of subroutines 6-9 and the load terms of 10-13, which equal the derived ones
(pontoon.formulations.elements).  So the printed model differs from the derived one only in the global
matrix, and that matrix depends on the order in which an element's ends locked (14 then 17, or
16 then 15: their decimals differ).  ``PrintedHistory`` keeps, per element, the sum of the
differences applied so far.  Each entry below quotes its program line; local DOFs of an element
are 0: y_i, 1: y_i', 2: y_j, 3: y_j' (PONTOON's J1, J1+1, J1+2, J1+3), and the band position
K(r, c) of the program is the entry (r, r - 4 + c).

Coefficient lists: (row, col, a, b, p) meaning K[row, col] += a(EI, L) + b * KK * L^q; the
decimals are the program's (e.g. line 329 prints .01524 where 17/35 - 1/3 = .1524; the sympy
audit in symbolic/ classifies each).
"""
from __future__ import annotations

import numpy as np

from pontoon.errors import ValidationError

#: the most nodes (joints, PONTOON's N) a structure with printed coefficients may have: the
#: largest PONT.DAT that PONTINPUT1 writes (appendix F line 2: DIM AF(300), M(300)).
PRINTED_MAX_NODES = 300


def check_printed_size(nodes: int) -> None:
    """Refuse printed coefficients for more than PRINTED_MAX_NODES nodes.

    The printed coefficients are PONTOON's, kept to reproduce it (PONTOON itself holds 75 nodes:
    DIM K(150, 4), two unknowns per node, appendix G line 3; PONTINPUT1 writes up to 300).
    Their global matrix depends on the order of past events, so their load path solves the
    whole structure at every event: a cost that grows as nodes^2 (measured, loads at every
    node, CPU on the shared machine: 174 nodes 2.7-4 s, 300 nodes 7-8 s, 1 001 nodes 53 s;
    docs/fuzz.md).  Larger structures take the derived coefficients, whose fast path has no
    such limit."""
    if nodes > PRINTED_MAX_NODES:
        raise ValidationError(
            "coefficients", "printed",
            f"applies to at most {PRINTED_MAX_NODES} nodes (PONTOON's; the largest PONT.DAT "
            f"PONTINPUT1 writes), this structure has {nodes}: use 'derived'")


def S(x: float) -> float:
    """A decimal literal of the program: GW-BASIC stores a constant of up to 7 digits in single
    precision even under DEFDBL (only variables are double), so .0976 is float32(.0976)."""
    return float(np.float32(x))


# (row, col, EI coefficient, EI power of L, K coefficient, K power of L)
SUB14 = [  # 0-----0 --> 0-----1, element left of the locking joint (lines 322-331)
    (0, 0, 3, -3, S(-.0976), 1), (2, 0, -3, -3, S(-.0274), 1), (3, 0, 3, -2, -11 / 280, 2),
    (2, 2, 3, -3, S(.01524), 1), (3, 2, -3, -2, -3 / 35, 2), (3, 3, 3, -1, 2 / 105, 3)]
F14 = [(0, -1 / 8, 1), (2, 1 / 8, 1), (3, -1 / 8, 2)]          # lines 323-325
SUB15 = [  # 1-----0 --> 1-----1 (lines 336-350)
    (0, 0, 9, -3, S(-.1143), 1), (1, 0, 3, -2, S(-.0333), 2), (2, 0, -9, -3, S(-.0107), 1),
    (3, 0, 6, -2, -13 / 420, 2), (1, 1, 1, -1, -1 / 105, 3), (2, 1, -3, -2, S(-.0083), 2),
    (3, 1, 2, -1, -1 / 140, 3), (2, 2, 9, -3, S(.1357), 1), (3, 2, -6, -2, -11 / 210, 2),
    (3, 3, 4, -1, 1 / 105, 3)]
F15 = [(0, -1 / 8, 1), (1, -1 / 24, 2), (2, 1 / 8, 1), (3, -1 / 12, 2)]   # lines 337-340
SUB16 = [  # 0-----0 --> 1-----0, element right of the locking joint (lines 355-364)
    (0, 0, 3, -3, S(.1524), 1), (1, 0, 3, -2, 3 / 35, 2), (2, 0, -3, -3, S(-.0274), 1),
    (1, 1, 3, -1, 2 / 105, 3), (2, 1, -3, -2, 11 / 280, 2), (2, 2, 3, -3, S(-.0976), 1)]
F16 = [(0, 1 / 8, 1), (1, 1 / 8, 2), (2, -1 / 8, 1)]           # lines 356-358
SUB17 = [  # 0-----1 --> 1-----1 (lines 369-383)
    (0, 0, 9, -3, S(.1357), 1), (1, 0, 6, -2, 11 / 210, 2), (2, 0, -9, -3, S(-.0107), 1),
    (3, 0, 3, -2, S(-.081), 2), (1, 1, 4, -1, 1 / 105, 3), (2, 1, -6, -2, 13 / 420, 2),
    (3, 1, 2, -1, -1 / 140, 3), (2, 2, 9, -3, S(-.1143), 1), (3, 2, -3, -2, S(-.03333), 2),
    (3, 3, 1, -1, -1 / 105, 3)]
F17 = [(0, 1 / 8, 1), (1, 1 / 12, 2), (2, -1 / 8, 1), (3, 1 / 24, 2)]     # lines 370-373
# Subroutines 18, 19, 20 and 21 (lines 386-452) are, term by term, the negatives of 15, 17, 14
# and 16: unlocking subtracts exactly what locking added.
TABLE = {14: (SUB14, F14), 15: (SUB15, F15), 16: (SUB16, F16), 17: (SUB17, F17)}


def difference(sub: int, EI: np.ndarray, K: np.ndarray, L: np.ndarray, P: np.ndarray):
    """The stiffness (m,4,4, symmetric) and force (m,4) changes of subroutine ``sub``."""
    terms, forces = TABLE[sub]
    m = len(L)
    dk = np.zeros((m, 4, 4))
    for r, c, a, pa, b, pb in terms:
        v = a * EI * L**pa + b * K * L**pb
        dk[:, r, c] += v
        if r != c:
            dk[:, c, r] += v
    df = np.zeros((m, 4))
    for r, coef, pw in forces:
        df[:, r] += coef * P * L**pw
    return dk, df


class PrintedHistory:
    """Per element, the sum of PONTOON's differences applied since all ends were pinned.

    ``by_code()`` is what the beam formulation's global matrix needs at every increment: per end
    code, the sum every element would carry if its ends changed to that code now.  It is kept
    up to date at each commit for the elements whose ends changed (a few per event), so that an
    event costs O(changed elements), not a pass of ``difference`` over all of them."""

    def __init__(self, EI: np.ndarray, K: np.ndarray, L: np.ndarray, P: np.ndarray):
        self.EI, self.K, self.L, self.P = EI, K, L, P
        n = len(L)
        self.ends = np.zeros(n, dtype=int)
        self.dk = np.zeros((n, 4, 4))
        self.df = np.zeros((n, 4))
        self._by_code: np.ndarray | None = None

    def _moved(self, idx: np.ndarray, ends: np.ndarray):
        """(dk, df, ends) of the elements ``idx`` (indices, repeats allowed) moved from their
        committed ends to ``ends`` (one per index); each element independent of the others."""
        EI, K, L, P = self.EI[idx], self.K[idx], self.L[idx], self.P[idx]
        dk, df, cur = self.dk[idx], self.df[idx], self.ends[idx]     # fancy indexing: copies
        for bit, (lock_alone, lock_with) in ((2, (16, 17)), (1, (14, 15))):
            other = 1 if bit == 2 else 2
            was, now = (cur & bit) > 0, (ends & bit) > 0
            for change, sign in ((now & ~was, 1.0), (was & ~now, -1.0)):
                for sub, with_other in ((lock_alone, False), (lock_with, True)):
                    sel = change & (((cur & other) > 0) == with_other)
                    if sel.any():
                        k, f = difference(sub, EI[sel], K[sel], L[sel], P[sel])
                        dk[sel] += sign * k
                        df[sel] += sign * f
            cur = np.where(now, cur | bit, cur & ~bit)
        return dk, df, cur

    def by_code(self) -> np.ndarray:
        """(4, n, 4, 4): per end code c, ``changes(all ends c)[0]`` from the committed history."""
        if self._by_code is None:
            self._by_code = self._every_code(np.arange(len(self.L)))
        return self._by_code

    def _every_code(self, idx: np.ndarray) -> np.ndarray:
        """(4, len(idx), 4, 4): the dk of the elements ``idx`` moved to each end code."""
        m = len(idx)
        dk = self._moved(np.tile(idx, 4), np.repeat(np.arange(4), m))[0]
        return dk.reshape(4, m, 4, 4)

    def commit(self, ends: np.ndarray) -> None:
        ends = np.asarray(ends)
        changed = np.flatnonzero(ends != self.ends)
        if not len(changed):
            return
        self.dk[changed], self.df[changed], self.ends[changed] = self._moved(changed,
                                                                             ends[changed])
        if self._by_code is not None:
            self._by_code[:, changed] = self._every_code(changed)
