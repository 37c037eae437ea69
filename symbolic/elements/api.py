"""Numeric element matrices for the solver, from the exact derivation or from PONTOON's printed
coefficients: one code path, one switch (``coefficients='derived' | 'printed'``).

Conventions (the same as PONTOON, appendix G, and Appendix H):

* local dof order ``[y_i, y_i', y_j, y_j']``: deflection and rotation of the left joint i, then of
  the right joint j of the element; global dofs ``2*j-1`` (deflection) and ``2*j`` (rotation) of
  joint j, 1-based as in PONTOON;
* deflection y positive downward, in the direction of a positive load (a load P(8) = +12000 gives
  joint 8 a deflection of +0.0746 in Appendix H); rotation y' = dy/dx, x increasing with the joint
  number; forces and moments are work-conjugate (positive in the direction of their dof);
* the load vector is per unit uniform load p (multiply by p, the load per unit length, positive
  downward); ``k @ delta - p * f`` are the member end actions ``{T_L, M_L, -T_R, -M_R}`` of eq 4.81;
* a pinned end has no rotation dof: its row and column are zero (PONTOON drops the rotation rows
  of unlocked joints, subroutine 2 lines 111-112).

Two kinds of matrix, because PONTOON uses two:

``element_matrices(ends)``
    the element's own matrix and load vector. Printed: KB of subroutines 6-9 (what PONTOON uses for
    the member end forces, lines 71-83) and the load terms of subroutines 10-13. These printed
    forms are exact fractions and agree with the derivation.
``assembly_increment(before, after)``
    what PONTOON adds to the global matrix when an element changes kind. Printed: subroutine 5
    (initial pinned-pinned assembly), 14-21 (lock/unlock, with 4-digit decimal coefficients, three
    of them wrong) and 22 (continuous beam). With printed coefficients the assembled global matrix
    depends on the path (built-in-built-in reached through 14+17 differs from 16+15), so a solver
    that wants to reproduce PONTOON must add the increments in the order PONTOON does.
    Derived: the exact difference of the two element matrices, path independent.

Each returns an :class:`ElementFunction`: call it with ``(L, EI, K)`` (scalars or broadcastable
arrays) to get ``(k, f)`` as numpy arrays of shape ``(..., 4, 4)`` and ``(..., 4)``.

:func:`side_by_side` lists, entry by entry, the exact fraction of each transition and the decimal
PONTOON prints for it (the foundation terms of subroutines 14-21, in units of K L^n), e.g.

    subroutines  entry        exact                      printed   verdict
    14 / 20      (y_i, y_i)   33/140 - 1/3  = -41/420    -.0976    rounded
    14 / 20      (y_j, y_j)   17/35 - 1/3   =  16/105    +.01524   wrong
    15 / 18      (y_j, y_j)   13/35 - 33/140 = 19/140    +.1357    rounded
    17 / 19      (y_j', y_i)  -13/420 + 11/280 = 1/120   -.081     wrong
    17 / 19      (y_j', y_j)  -11/210 + 3/35  = 1/30     -.03333   wrong (sign)

(the whole list: ``side_by_side()`` or docs/errata.md).
"""
from __future__ import annotations

from dataclasses import dataclass, field
from functools import lru_cache
from typing import Literal

import numpy as np
import sympy as sp

from symbolic.ends import Ends
from symbolic.elements.derive import load_vector, stiffness_matrix
from symbolic.symbols import EI, K, L, p

Coefficients = Literal["derived", "printed"]


@dataclass(frozen=True)
class ElementFunction:
    """Exact matrices plus their compiled numeric evaluation.

    ``stiffness``: sympy 4x4 in L, EI, K; ``load``: sympy 4x1 per unit p; ``source``: where they
    come from (derivation or PONTOON subroutine and lines).
    """

    stiffness: sp.Matrix
    load: sp.Matrix
    source: str
    _fn: object = field(repr=False, compare=False, default=None)

    def __call__(self, L_: float | np.ndarray, EI_: float | np.ndarray,
                 K_: float | np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Evaluate: returns ``(k, f)`` with shapes ``(..., 4, 4)`` and ``(..., 4)`` (float64)."""
        L_, EI_, K_ = np.broadcast_arrays(np.asarray(L_, float), np.asarray(EI_, float),
                                          np.asarray(K_, float))
        vals = self._fn(L_, EI_, K_)
        shape = L_.shape
        flat = [np.broadcast_to(np.asarray(v, float), shape) for v in vals]
        k = np.stack(flat[:16], axis=-1).reshape(shape + (4, 4))
        f = np.stack(flat[16:], axis=-1).reshape(shape + (4,))
        return k, f


def _compile(stiffness: sp.Matrix, load: sp.Matrix, source: str) -> ElementFunction:
    entries = list(stiffness) + list(load)
    fn = sp.lambdify((L, EI, K), entries, modules="numpy")
    return ElementFunction(stiffness, load, source, fn)


def _check(coefficients: str, literals: str) -> None:
    if coefficients not in ("derived", "printed"):
        raise ValueError(f"coefficients must be 'derived' or 'printed', got {coefficients!r}")
    if literals not in ("exact", "single"):
        raise ValueError(f"literals must be 'exact' or 'single', got {literals!r}")


@lru_cache(maxsize=None)
def element_matrices(ends: Ends, coefficients: Coefficients = "derived",
                     literals: str = "exact") -> ElementFunction:
    """The element matrix (A + B) and load vector per unit p of one element kind.

    ``coefficients='printed'``: PONTOON's KB (subroutines 6-9) and its fixed-end load terms
    (subroutines 10-13); ``literals`` ('exact' or 'single', see :mod:`symbolic.basic_expr`) only
    matters for decimal literals, and these subroutines have none.
    """
    _check(coefficients, literals)
    ends = Ends(ends)
    if coefficients == "derived":
        return _compile(stiffness_matrix(ends), load_vector(ends) / p,
                        f"derived, thesis {ends.thesis_section}")
    from symbolic.pontoon_code import FEF_SUBROUTINE, KB_SUBROUTINE, fixed_end_terms, kb_matrix
    t = fixed_end_terms(ends, literals)            # [T1, M1, T2, M2] terms = [-P1, -P2, P3, P4]
    f = sp.Matrix([-t[0], -t[1], t[2], t[3]])
    return _compile(kb_matrix(ends, literals), f,
                    f"PONTOON subroutines {KB_SUBROUTINE[ends]} and {FEF_SUBROUTINE[ends]}")


@lru_cache(maxsize=None)
def assembly_increment(before: Ends | None, after: Ends, coefficients: Coefficients = "derived",
                       literals: str = "exact") -> ElementFunction:
    """What is added to the element's 4x4 block of the global system when it changes kind.

    ``before=None`` is the first assembly (PONTOON subroutine 5 for pinned-pinned, subroutine 22
    lines 458-471 for built-in-built-in). Printed: raises ``ValueError`` for a change PONTOON has no
    subroutine for (e.g. pinned-pinned to built-in-built-in at once: PONTOON does it in two steps,
    one per joint, subroutines 14 then 17 or 16 then 15). The joint loads that subroutines 5 and
    22 also add (``AF(I+1)``, ``M(I+1)``) are not part of the element and are left out.
    """
    _check(coefficients, literals)
    after = Ends(after)
    before = None if before is None else Ends(before)
    if coefficients == "derived":
        k0 = sp.zeros(4, 4) if before is None else stiffness_matrix(before)
        f0 = sp.zeros(4, 1) if before is None else load_vector(before)
        dk = (stiffness_matrix(after) - k0).applyfunc(sp.expand)
        df = ((load_vector(after) - f0) / p).applyfunc(sp.expand)
        name = "none" if before is None else before.name
        return _compile(dk, df, f"derived: {after.name} - {name}")
    from symbolic.pontoon_code import BEAM_ASSEMBLY_LINES, TRANSITION_SUBROUTINE, increment
    if before is None and after == Ends.BUILTIN_BUILTIN:
        dk, df, _ = increment(22, literals, BEAM_ASSEMBLY_LINES)
        return _compile(dk, df, "PONTOON subroutine 22, lines 458-471")
    try:
        sub = TRANSITION_SUBROUTINE[(before, after)]
    except KeyError:
        raise ValueError(f"PONTOON has no subroutine that turns a {getattr(before, 'name', None)} "
                         f"element into {after.name}; it changes one joint at a time") from None
    dk, df, _ = increment(sub, literals)
    return _compile(dk, df, f"PONTOON subroutine {sub}")


def side_by_side(coefficients_of: tuple[int, ...] = (14, 15, 16, 17, 18, 19, 20, 21)) -> list[dict]:
    """Every entry of the lock/unlock subroutines: exact difference beside PONTOON's printed one.

    Rows: ``{"subroutine", "entry", "exact", "printed", "equal"}`` with sympy strings; ``entry``
    is the local (row, col) in the dof order [y_i, y_i', y_j, y_j'].
    """
    from symbolic.pontoon_code import TRANSITIONS, increment
    rows = []
    for sub in coefficients_of:
        before, after = TRANSITIONS[sub]
        exact = (stiffness_matrix(after) - stiffness_matrix(before)).applyfunc(sp.expand)
        printed = increment(sub)[0]
        for r in range(4):
            for c in range(r + 1):
                if exact[r, c] == 0 and printed[r, c] == 0:
                    continue
                rows.append({"subroutine": sub, "entry": (r, c), "exact": sp.sstr(exact[r, c]),
                             "printed": sp.sstr(printed[r, c]),
                             "equal": sp.expand(exact[r, c] - printed[r, c]) == 0})
    return rows
