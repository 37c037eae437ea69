"""symbolic.elements._definition.ElementDefinition.shape_functions: "the ansatz has exactly as
many terms as there are degrees of freedom" (its docstring); a definition that breaks it is
refused by name, and the built-in-built-in cubic gives the Hermite functions (thesis eq 4.21).
The four built-in definitions all keep the rule, so no other test met the refusal (fresh sample
seed 4207: _definition.py:43 deleted)."""
from __future__ import annotations

import pytest
import sympy as sp

from symbolic.elements._definition import ElementDefinition
from symbolic.ends import Ends
from symbolic.symbols import L, mu


def test_an_ansatz_with_fewer_terms_than_dofs_is_refused_by_name():
    bad = ElementDefinition(Ends.BUILTIN_BUILTIN, "made up", (mu**2, mu, mu**0), (0, 1, 2, 3))
    with pytest.raises(ValueError, match=r"^BUILTIN_BUILTIN: ansatz has 3 terms for 4 degrees of "
                                         r"freedom$"):
        bad.shape_functions()


def test_the_cubic_gives_the_hermite_shape_functions():
    good = ElementDefinition(Ends.BUILTIN_BUILTIN, "eq 4.14", (mu**3, mu**2, mu, mu**0), (0, 1, 2, 3))
    x = mu / L
    hermite = [1 - 3 * x**2 + 2 * x**3, L * (x - 2 * x**2 + x**3), 3 * x**2 - 2 * x**3,
               L * (-x**2 + x**3)]
    got = good.shape_functions()
    assert all(sp.simplify(got[k] - hermite[k]) == 0 for k in range(4))


def test_a_shape_function_that_misses_its_dof_value_is_refused_by_name():
    """check(): each shape function is 1 at its own dof and 0 at the others; a wrong one is
    named (kind, function, dof, value)."""
    good = ElementDefinition(Ends.BUILTIN_BUILTIN, "eq 4.14", (mu**3, mu**2, mu, mu**0), (0, 1, 2, 3))
    N = good.shape_functions()
    good.check(N)
    wrong = N.copy()
    wrong[2] = 2 * N[2]                        # value 2 at its own dof (the deflection of j)
    with pytest.raises(AssertionError, match=r"^BUILTIN_BUILTIN: shape function 2 has dof 2 = 2$"):
        good.check(wrong)
