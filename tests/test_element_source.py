"""The beam formulation's derived element terms come from symbolic.element_code (the derivation
generated as plain numpy code, no sympy at run time): they are the numbers of sympy's
derivation itself, bit for bit, and a beam solve does not import sympy."""
from __future__ import annotations

import subprocess
import sys

import numpy as np
import sympy as sp

from pontoon.formulations.elements import DERIVED, Ends, SymbolicCoefficients


def test_served_element_matrices_and_shapes_equal_sympys_derivation():
    """A_hat, B_hat, p_hat and the shape functions and their slopes (on a grid of xi) equal the
    sympy derivation lambdified (symbolic.elements.api, symbolic.elements.derive), every bit."""
    from symbolic.elements.api import element_matrices
    from symbolic.elements.derive import shape_functions
    from symbolic.symbols import L, mu
    assert isinstance(DERIVED, SymbolicCoefficients)
    xi = np.linspace(0.0, 1.0, 11)
    for ends in Ends:
        theirs = SymbolicCoefficients._theirs(ends)
        fn = element_matrices(theirs, "derived")
        (A, p), (B, _) = fn(1.0, 1.0, 0.0), fn(1.0, 0.0, 1.0)
        for got, want in zip(DERIVED.matrices(ends), (A, B, p)):
            assert np.array_equal(got, np.asarray(want, float)), ends
        N = shape_functions(theirs).subs(L, 1)
        shape, slope = sp.lambdify(mu, list(N)), sp.lambdify(mu, list(N.diff(mu)))
        for x in xi:
            assert np.array_equal(DERIVED.shape(ends, x), np.array(shape(x), float)), (ends, x)
            assert np.array_equal(DERIVED.slope(ends, x), np.array(slope(x), float)), (ends, x)


def test_a_beam_solve_does_not_import_sympy():
    code = ("import sys; import numpy as np; from pontoon import Connection, Loads, Module, "
            "Structure, solve\n"
            "n = 9; cf = np.zeros(n); cf[4] = 150.0\n"
            "s = Structure.uniform(Module(0.6, 0.28, 0.2, 0.03, EI=50.0), n, "
            "Connection.hinged_rigid(0.003), Loads(n, centre_forces=cf))\n"
            "assert solve(s, 'beams', 'derived').events\n"
            "assert 'sympy' not in sys.modules, 'sympy was imported'\n")
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
