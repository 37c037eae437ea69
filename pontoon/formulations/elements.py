"""Beam-on-elastic-foundation elements of chapter 4: the one interface the beam formulation uses.

An element is a module of length L, bending stiffness EI on a Winkler foundation K (force per
length per displacement), with DOFs (y_i, y_i', y_j, y_j').  Its end conditions pick its shape
functions (section 4.1.4): both ends pinned (linear, eq 4.6), both built in (Hermite cubic,
eq 4.20), pinned-built-in (eq 4.30) and built-in-pinned (4.1.4.4).  A pinned end's rotation is
not a DOF (its shape coefficient is 0): the element end slope there follows from the shape.

``Coefficients`` is the interface: the bending matrix A (eq 4.43), the foundation matrix B
(eq 4.45) and the load vector of a uniform load P (eq 4.47), all in dimensionless form on
xi = mu/L with DOFs scaled as (y_i, L y_i', y_j, L y_j'), so that

    k = D (EI/L^3 A_hat + K L B_hat) D,   p = P L p_hat D,    D = diag(1, L, 1, L),

and the shape functions themselves (``shape(ends, xi)``, ``slope(ends, xi)``) for point loads
and end slopes.  ``DERIVED`` takes them from the exact sympy derivation of ``symbolic/``
(symbolic.elements.api.element_matrices and symbolic.elements.derive.shape_functions) as
symbolic.element_code serves them, generated from it as plain numpy code (no sympy at run time);
``Coefficients`` itself integrates the shape polynomials with numpy, an independent check of
symbolic and the fallback when it cannot be imported.  PONTOON's printed global-matrix
differences are ``pontoon.formulations.printed``.
"""
from __future__ import annotations

import importlib.util
from enum import IntEnum
from functools import lru_cache

import numpy as np
from numpy.polynomial import Polynomial as Poly


class Ends(IntEnum):
    """End conditions of an element (left end first); PONTOON subroutines 6-9."""

    PINNED_PINNED = 0
    PINNED_FIXED = 1
    FIXED_PINNED = 2
    FIXED_FIXED = 3

    @property
    def left_fixed(self) -> bool:
        return self in (Ends.FIXED_PINNED, Ends.FIXED_FIXED)

    @property
    def right_fixed(self) -> bool:
        return self in (Ends.PINNED_FIXED, Ends.FIXED_FIXED)


X = Poly([0, 1])
ONE = Poly([1])
ZERO = Poly([0])


def shape_polys(ends: Ends) -> list[Poly]:
    """Shape functions on xi in [0, 1] for the scaled DOFs (y_i, L y_i', y_j, L y_j')."""
    if ends == Ends.PINNED_PINNED:                                   # eq 4.6
        return [ONE - X, ZERO, X, ZERO]
    if ends == Ends.FIXED_FIXED:                                     # eq 4.20
        return [ONE - 3 * X**2 + 2 * X**3, X - 2 * X**2 + X**3, 3 * X**2 - 2 * X**3, X**3 - X**2]
    if ends == Ends.PINNED_FIXED:                                    # eq 4.30-4.35, y''(0) = 0
        return [ONE - 1.5 * X + 0.5 * X**3, ZERO, 1.5 * X - 0.5 * X**3, -0.5 * X + 0.5 * X**3]
    r = ONE - X                                                      # 4.1.4.4: mirror image
    return [1.5 * r - 0.5 * r**3, 0.5 * r - 0.5 * r**3, ONE - 1.5 * r + 0.5 * r**3, ZERO]


class Coefficients:
    """Dimensionless element matrices from the shape functions (the derived coefficients)."""

    name = "derived"

    @lru_cache(maxsize=None)
    def matrices(self, ends: Ends) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(A_hat, B_hat, p_hat) for ``ends``."""
        N = shape_polys(Ends(ends))
        d2 = [p.deriv(2) for p in N]
        A = np.array([[(a * b).integ()(1.0) - (a * b).integ()(0.0) for b in d2] for a in d2])
        B = np.array([[(a * b).integ()(1.0) - (a * b).integ()(0.0) for b in N] for a in N])
        p = np.array([a.integ()(1.0) - a.integ()(0.0) for a in N])
        return A, B, p

    def shape(self, ends: Ends, xi: float) -> np.ndarray:
        return np.array([p(xi) for p in shape_polys(Ends(ends))])

    def slope(self, ends: Ends, xi: float) -> np.ndarray:
        """d(shape)/d(xi); divide by L for the slope per scaled DOF."""
        return np.array([p.deriv()(xi) for p in shape_polys(Ends(ends))])


class SymbolicCoefficients(Coefficients):
    """The same interface, evaluated from symbolic's exact derivation as ``symbolic.element_code``
    serves it: the derivation's expressions generated as plain numpy code by ``python -m
    symbolic.codegen`` (tests/test_symbolic_elements.py fails when the checked-in file is not
    what the derivation generates), so that a beam solve neither imports sympy nor derives the
    matrices (about 5 CPU s in a new process).  tests/test_element_source.py: the same numbers,
    bit for bit, as sympy's derivation lambdified."""

    name = "derived (symbolic)"

    @staticmethod
    def _theirs(ends: Ends):
        from symbolic.ends import Ends as SEnds
        return SEnds.from_joints(Ends(ends).left_fixed, Ends(ends).right_fixed)

    @lru_cache(maxsize=None)
    def matrices(self, ends: Ends) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        from symbolic.element_code import element_matrices
        fn = element_matrices(int(self._theirs(ends)), "derived")
        A, p = fn(1.0, 1.0, 0.0)
        B, _ = fn(1.0, 0.0, 1.0)
        return np.array(A), np.array(B), np.array(p)

    def _shape_fns(self, ends: Ends):
        from symbolic.element_code import shape_functions
        return shape_functions(int(self._theirs(ends)))

    def shape(self, ends: Ends, xi: float) -> np.ndarray:
        return np.array(self._shape_fns(Ends(ends))[0](xi), dtype=float)

    def slope(self, ends: Ends, xi: float) -> np.ndarray:
        return np.array(self._shape_fns(Ends(ends))[1](xi), dtype=float)


NUMERIC = Coefficients()
# The derivation of symbolic/ (its generated code, which needs no sympy) when it is there, else the
# numeric one.  Found without being imported: nothing of symbolic is loaded before a beam solve.
if importlib.util.find_spec("symbolic") is not None:
    DERIVED: Coefficients = SymbolicCoefficients()
else:  # pragma: no cover - symbolic and sympy are part of this project
    DERIVED = NUMERIC


def element_stiffness(coef: Coefficients, ends: Ends, EI: np.ndarray, K: np.ndarray,
                      L: np.ndarray) -> np.ndarray:
    """Element stiffness A + B (eqs 4.48-4.57) in physical DOFs, shape (m, 4, 4)."""
    A, B, _ = coef.matrices(Ends(ends))
    D = np.stack([np.ones_like(L), L, np.ones_like(L), L], 1)
    k = (EI / L**3)[:, None, None] * A + (K * L)[:, None, None] * B
    return D[:, :, None] * k * D[:, None, :]


def element_load(coef: Coefficients, ends: Ends, P: np.ndarray, L: np.ndarray) -> np.ndarray:
    """Consistent load vector of a uniform load P (eqs 4.49, 4.52, 4.55, 4.58), shape (m, 4)."""
    _, _, p = coef.matrices(Ends(ends))
    D = np.stack([np.ones_like(L), L, np.ones_like(L), L], 1)
    return (P * L)[:, None] * p * D
