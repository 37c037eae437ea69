"""Exact element matrices of a beam on a Winkler foundation, one element (thesis 4.1.5).

Every function takes an :class:`~symbolic.ends.Ends` and returns exact sympy expressions in the
symbols of :mod:`symbolic.symbols` (rationals only, no floats). Results are cached.

* ``bending_matrix``    A = EI int_0^L y'' y''^T dmu   (eq 4.43)
* ``foundation_matrix`` B = K  int_0^L y y^T dmu       (eq 4.45)
* ``load_vector``       P = p  int_0^L y dmu           (eq 4.47)
* ``fixed_end_forces``  the restraint reactions of the element with all its dofs held at zero
  under the uniform load p, from the exact solution of EI y'''' = p (no foundation): an
  independent derivation, not the integral of the shape functions.

DOF order ``[y_i, y_i', y_j, y_j']``; forces are work-conjugate: ``[shear at i, moment at i,
shear at j, moment at j]`` positive in the direction of the dof (deflection positive downward).
"""
from __future__ import annotations

from functools import lru_cache
from importlib import import_module

import sympy as sp

from symbolic.ends import Ends
from symbolic.elements._definition import ElementDefinition
from symbolic.symbols import EI, K, L, mu, p

#: one module per element kind (the symfem-style layout): symbolic/elements/<name>.py
KIND_MODULES = {
    Ends.PINNED_PINNED: "pinned_pinned",
    Ends.BUILTIN_BUILTIN: "builtin_builtin",
    Ends.PINNED_BUILTIN: "pinned_builtin",
    Ends.BUILTIN_PINNED: "builtin_pinned",
}


def definition(ends: Ends) -> ElementDefinition:
    """The ``DEFINITION`` of the module of this element kind."""
    mod = import_module(f"symbolic.elements.{KIND_MODULES[Ends(ends)]}")
    return mod.DEFINITION


@lru_cache(maxsize=None)
def shape_functions(ends: Ends) -> sp.Matrix:
    """The 4x1 column of shape functions y_1..y_4 in mu and L (eqs 4.8, 4.22, 4.35)."""
    return definition(ends).shape_functions()


def _integrate(expr: sp.Expr) -> sp.Expr:
    return sp.factor(sp.integrate(sp.expand(expr), (mu, 0, L)))


@lru_cache(maxsize=None)
def bending_matrix(ends: Ends) -> sp.Matrix:
    """A = EI int_0^L y'' y''^T dmu (eq 4.43), 4x4 exact."""
    d2 = sp.diff(shape_functions(ends), mu, 2)
    return sp.Matrix(4, 4, lambda r, c: EI * _integrate(d2[r] * d2[c]))


@lru_cache(maxsize=None)
def foundation_matrix(ends: Ends) -> sp.Matrix:
    """B = K int_0^L y y^T dmu (eq 4.45), 4x4 exact."""
    N = shape_functions(ends)
    return sp.Matrix(4, 4, lambda r, c: K * _integrate(N[r] * N[c]))


@lru_cache(maxsize=None)
def stiffness_matrix(ends: Ends) -> sp.Matrix:
    """A + B, the element stiffness of eq 4.63 before the connection matrix is applied."""
    return (bending_matrix(ends) + foundation_matrix(ends)).applyfunc(sp.expand)


@lru_cache(maxsize=None)
def load_vector(ends: Ends) -> sp.Matrix:
    """P = p int_0^L y dmu (eq 4.47), 4x1 exact: the consistent nodal loads of a uniform load p."""
    N = shape_functions(ends)
    return sp.Matrix(4, 1, lambda r, c: p * _integrate(N[r]))


@lru_cache(maxsize=None)
def fixed_end_forces(ends: Ends) -> sp.Matrix:
    """Reactions at the restraints of the element with its dofs held at zero, uniform load p.

    Solves EI y'''' = p with y = 0 at both ends and y' = 0 at a built-in end, y'' = 0 (no moment)
    at a pinned end. By integration by parts of int EI y'' v'' the reactions conjugate to
    (v_i, v_i', v_j, v_j') are (EI y'''(0), -EI y''(0), -EI y'''(L), EI y''(L)); a pinned end
    carries no moment (its entry is 0). The textbook values: shears -pL/2, moments -+pL^2/12 for
    built-in-built-in; -3pL/8 (pin), -5pL/8 and +pL^2/8 (built-in) for the propped cantilever.
    """
    ends = Ends(ends)
    c = sp.symbols("c0:4")
    y = p * mu**4 / (24 * EI) + c[3] * mu**3 + c[2] * mu**2 + c[1] * mu + c[0]
    d = [sp.diff(y, mu, k) for k in range(4)]
    eqs = [y.subs(mu, 0), y.subs(mu, L)]
    eqs.append(d[1].subs(mu, 0) if ends.left_builtin else d[2].subs(mu, 0))
    eqs.append(d[1].subs(mu, L) if ends.right_builtin else d[2].subs(mu, L))
    (sol,) = sp.linsolve(eqs, c)
    d = [sp.expand(dk.subs(dict(zip(c, sol)))) for dk in d]
    R = [EI * d[3].subs(mu, 0), -EI * d[2].subs(mu, 0), -EI * d[3].subs(mu, L), EI * d[2].subs(mu, L)]
    if not ends.left_builtin:
        R[1] = sp.Integer(0)
    if not ends.right_builtin:
        R[3] = sp.Integer(0)
    return sp.Matrix([sp.factor(sp.expand(r)) for r in R])


@lru_cache(maxsize=None)
def member_end_load_terms(ends: Ends) -> sp.Matrix:
    """The load terms PONTOON adds to the member end forces [T1, M1, T2, M2] (subroutines 10-13).

    Eq 4.81: {T_L, M_L, -T_R, -M_R} = (A + B) delta - P, so T_L and M_L get -P_1, -P_2 and T_R, M_R
    get +P_3, +P_4.
    """
    P = load_vector(ends)
    return sp.Matrix([-P[0], -P[1], P[2], P[3]])


@lru_cache(maxsize=None)
def transition(before: Ends, after: Ends) -> tuple[sp.Matrix, sp.Matrix]:
    """What a joint change adds to the element's part of the global system: (dK, dF).

    dK = (A+B)[after] - (A+B)[before], dF = P[after] - P[before]. PONTOON subroutines 14-21 add
    exactly these (with decimal coefficients) when a joint locks or unlocks.
    """
    dK = (stiffness_matrix(after) - stiffness_matrix(before)).applyfunc(sp.expand)
    dF = (load_vector(after) - load_vector(before)).applyfunc(sp.expand)
    return dK, dF
