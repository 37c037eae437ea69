"""How an element kind is defined (its polynomial ansatz and degrees of freedom) and how its
shape functions are derived from that definition (thesis 4.1.4, eqs 4.2-4.40).

Degrees of freedom, in PONTOON's order (thesis eq 4.9, appendix G ``IXJ = 2*I-2+J``):
``delta = [y_i, y_i', y_j, y_j']``. An end that is pinned has no rotation degree of freedom: its
shape function is identically 0 (eqs 4.8, 4.35: ``y_2 = 0``, and for pinned-pinned ``y_4 = 0``).
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import sympy as sp

from symbolic.ends import Ends
from symbolic.symbols import L, mu

#: The four degree-of-freedom functionals, in the order of delta.
DOF_NAMES = ("y_i", "y_i'", "y_j", "y_j'")
DOF_FUNCTIONALS: tuple[Callable[[sp.Expr], sp.Expr], ...] = (
    lambda y: y.subs(mu, 0),
    lambda y: sp.diff(y, mu).subs(mu, 0),
    lambda y: y.subs(mu, L),
    lambda y: sp.diff(y, mu).subs(mu, L),
)


@dataclass(frozen=True)
class ElementDefinition:
    """One element kind: its source, its ansatz (a list of functions of mu) and which of the four
    degrees of freedom it has. The ansatz has exactly as many terms as there are degrees of freedom."""

    ends: Ends
    source: str
    ansatz: tuple[sp.Expr, ...]
    dofs: tuple[int, ...]

    def shape_functions(self) -> sp.Matrix:
        """Solve the ansatz for each degree of freedom (value 1 there, 0 at the others).

        Returns the 4x1 column ``{y_1 .. y_4}`` of eq 4.7/4.21/4.36, zero where there is no dof.
        """
        if len(self.ansatz) != len(self.dofs):
            raise ValueError(f"{self.ends.name}: ansatz has {len(self.ansatz)} terms for "
                             f"{len(self.dofs)} degrees of freedom")
        c = sp.symbols(f"c0:{len(self.ansatz)}")
        y = sum(ci * b for ci, b in zip(c, self.ansatz))
        rows = [[sp.expand(DOF_FUNCTIONALS[d](y)).coeff(ci) for ci in c] for d in self.dofs]
        G = sp.Matrix(rows)                      # G[d, k] = dof_d(ansatz_k)
        coeffs = G.inv()                         # column n: coefficients of shape function n
        basis = sp.Matrix(self.ansatz)
        N = [sp.Integer(0)] * 4
        for n, d in enumerate(self.dofs):
            N[d] = sp.factor(sp.expand((basis.T * coeffs[:, n])[0]))
        out = sp.Matrix(N)
        self.check(out)
        return out

    def check(self, N: sp.Matrix) -> None:
        """Each shape function takes the value 1 at its own dof and 0 at the element's others."""
        for n in self.dofs:
            for d in self.dofs:
                val = sp.simplify(DOF_FUNCTIONALS[d](N[n]))
                if val != (1 if n == d else 0):
                    raise AssertionError(f"{self.ends.name}: shape function {n} has dof {d} = {val}")
