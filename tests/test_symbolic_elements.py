"""Checks of the exact element derivation (symbolic/elements) by things other than itself:
numeric Gauss quadrature, textbook matrices, symmetry, rigid-body and settlement modes, the exact
static solution of EI y'''' = p, and the numeric API."""
from __future__ import annotations

import numpy as np
import pytest
import sympy as sp

from symbolic.elements import (Ends, assembly_increment, bending_matrix, element_matrices,
                               fixed_end_forces, foundation_matrix, load_vector, shape_functions,
                               stiffness_matrix)
from symbolic.elements.derive import KIND_MODULES, definition
from symbolic.symbols import EI, K, L, mu, p

ALL = list(Ends)
VALUES = {L: sp.Rational(37, 10), EI: sp.Rational(53, 3), K: sp.Rational(7, 2)}


def _num(expr_matrix):
    return np.array(expr_matrix.subs(VALUES).evalf(), dtype=float)


def test_every_element_kind_has_its_own_derivation_module():
    assert set(KIND_MODULES) == set(Ends)
    for e in Ends:
        d = definition(e)
        assert d.ends == e and d.source.startswith("thesis 4.1.4")


def test_thesis_and_pontoon_numbering_of_end_conditions():
    assert [e.name for e in Ends] == ["PINNED_PINNED", "BUILTIN_BUILTIN", "PINNED_BUILTIN",
                                      "BUILTIN_PINNED"]
    assert [Ends.from_joints(a, b).pontoon_kb_subroutine
            for a, b in [(0, 0), (0, 1), (1, 0), (1, 1)]] == [6, 7, 8, 9]


@pytest.mark.parametrize("ends", ALL)
def test_shape_functions_take_their_dof_values(ends):
    N = shape_functions(ends)
    dofs = definition(ends).dofs
    for n in range(4):
        vals = [N[n].subs(mu, 0), sp.diff(N[n], mu).subs(mu, 0), N[n].subs(mu, L),
                sp.diff(N[n], mu).subs(mu, L)]
        for d in dofs:
            assert sp.simplify(vals[d] - (1 if n == d else 0)) == 0
        if n not in dofs:
            assert N[n] == 0


def test_pinned_ends_carry_no_moment_in_the_shape_functions():
    for e in (Ends.PINNED_BUILTIN, Ends.BUILTIN_PINNED):
        at = 0 if e == Ends.PINNED_BUILTIN else L
        for n in range(4):
            assert sp.simplify(sp.diff(shape_functions(e)[n], mu, 2).subs(mu, at)) == 0


@pytest.mark.parametrize("ends", ALL)
def test_matrices_match_numpy_gauss_quadrature(ends):
    """Gauss-Legendre with 6 points is exact for the degree-6 integrands of cubic shape functions."""
    N = shape_functions(ends).subs(VALUES)
    n0 = sp.lambdify(mu, list(N), "numpy")
    n2 = sp.lambdify(mu, list(sp.diff(N, mu, 2)), "numpy")
    Lv, EIv, Kv = (float(VALUES[s]) for s in (L, EI, K))
    x, w = np.polynomial.legendre.leggauss(6)
    m = (x + 1) * Lv / 2
    w = w * Lv / 2
    Y = np.array([np.broadcast_to(np.asarray(v, float), m.shape) for v in n0(m)])
    Y2 = np.array([np.broadcast_to(np.asarray(v, float), m.shape) for v in n2(m)])
    A = EIv * (Y2 * w) @ Y2.T
    B = Kv * (Y * w) @ Y.T
    P = (Y * w).sum(axis=1)
    np.testing.assert_allclose(_num(bending_matrix(ends)), A, rtol=1e-12, atol=1e-12 * abs(A).max())
    np.testing.assert_allclose(_num(foundation_matrix(ends)), B, rtol=1e-12, atol=1e-12 * abs(B).max())
    np.testing.assert_allclose(_num(load_vector(ends).subs(p, 1)).ravel(), P, rtol=1e-12, atol=1e-14)


def test_textbook_hermite_stiffness_12_6_4_2():
    expected = EI / L**3 * sp.Matrix([[12, 6 * L, -12, 6 * L], [6 * L, 4 * L**2, -6 * L, 2 * L**2],
                                      [-12, -6 * L, 12, -6 * L], [6 * L, 2 * L**2, -6 * L, 4 * L**2]])
    assert sp.simplify(bending_matrix(Ends.BUILTIN_BUILTIN) - expected) == sp.zeros(4, 4)


def test_textbook_consistent_foundation_matrix_over_420():
    expected = K * L / 420 * sp.Matrix([[156, 22 * L, 54, -13 * L], [22 * L, 4 * L**2, 13 * L, -3 * L**2],
                                        [54, 13 * L, 156, -22 * L], [-13 * L, -3 * L**2, -22 * L, 4 * L**2]])
    assert sp.simplify(foundation_matrix(Ends.BUILTIN_BUILTIN) - expected) == sp.zeros(4, 4)


def test_textbook_propped_cantilever_stiffness():
    """Pinned-built-in: the condensed Hermite element, 3EI/L^3 [1, L; L, L^2] pattern."""
    A = bending_matrix(Ends.PINNED_BUILTIN)
    assert sp.simplify(A[0, 0] - 3 * EI / L**3) == 0
    assert sp.simplify(A[3, 3] - 3 * EI / L) == 0
    assert sp.simplify(A[0, 3] - 3 * EI / L**2) == 0


@pytest.mark.parametrize("ends", ALL)
def test_matrices_are_symmetric(ends):
    for M in (bending_matrix(ends), foundation_matrix(ends)):
        assert sp.simplify(M - M.T) == sp.zeros(4, 4)


@pytest.mark.parametrize("ends", ALL)
def test_rigid_body_modes_cost_no_bending_energy(ends):
    """A rigid translation and a rigid rotation about mid-span are in the null space of A."""
    d = definition(ends).dofs
    translation = sp.Matrix([1, 0, 1, 0])
    rotation = sp.Matrix([-L / 2, 1 if 1 in d else 0, L / 2, 1 if 3 in d else 0])
    A = bending_matrix(ends)
    assert sp.simplify(A * translation) == sp.zeros(4, 1)
    assert sp.simplify(A * rotation) == sp.zeros(4, 1)


@pytest.mark.parametrize("ends", ALL)
def test_uniform_load_gives_uniform_settlement_p_over_K(ends):
    d = list(definition(ends).dofs)
    S = stiffness_matrix(ends).extract(d, d)
    P = load_vector(ends).extract(d, [0])
    expected = sp.Matrix([p / K if i in (0, 2) else 0 for i in d])
    assert S.subs(VALUES).det() != 0          # so the settlement is the only solution
    assert (S * expected - P).applyfunc(sp.simplify) == sp.zeros(len(d), 1)


@pytest.mark.parametrize("ends", ALL)
def test_fixed_end_forces_from_the_beam_equation_equal_the_consistent_loads(ends):
    """The reactions of EI y'''' = p, restrained, are minus the consistent load vector."""
    assert sp.simplify(fixed_end_forces(ends) + load_vector(ends)) == sp.zeros(4, 1)


def test_textbook_fixed_end_moments():
    assert fixed_end_forces(Ends.BUILTIN_BUILTIN)[1] == -p * L**2 / 12
    assert fixed_end_forces(Ends.PINNED_BUILTIN)[3] == p * L**2 / 8
    assert fixed_end_forces(Ends.PINNED_BUILTIN)[0] == -3 * p * L / 8


@pytest.mark.parametrize("ends", ALL)
@pytest.mark.parametrize("coefficients", ["derived", "printed"])
def test_numeric_api_evaluates_the_exact_matrices(ends, coefficients):
    fn = element_matrices(ends, coefficients)
    Lv, EIv, Kv = 12.0, 21e9 * 3.2, 12000.0
    k, f = fn(Lv, EIv, Kv)
    sub = {L: Lv, EI: EIv, K: Kv}
    exact_k = np.array(stiffness_matrix(ends).subs(sub).evalf(), dtype=float)
    exact_f = np.array((load_vector(ends) / p).subs(sub).evalf(), dtype=float).ravel()
    np.testing.assert_allclose(k, exact_k, rtol=1e-13, atol=1e-13 * abs(exact_k).max())
    np.testing.assert_allclose(f, exact_f, rtol=1e-13, atol=0)


def test_numeric_api_broadcasts_over_arrays():
    k, f = element_matrices(Ends.BUILTIN_BUILTIN)(np.array([1.0, 2.0, 3.0]), 5.0, 7.0)
    assert k.shape == (3, 4, 4) and f.shape == (3, 4)
    k1, _ = element_matrices(Ends.BUILTIN_BUILTIN)(2.0, 5.0, 7.0)
    np.testing.assert_array_equal(k[1], k1)


def test_numeric_api_rejects_an_unknown_switch():
    with pytest.raises(ValueError, match="coefficients"):
        element_matrices(Ends.PINNED_PINNED, "rounded")
    with pytest.raises(ValueError, match="no subroutine"):
        assembly_increment(Ends.PINNED_PINNED, Ends.BUILTIN_BUILTIN, "printed")
    with pytest.raises(ValueError, match=r"^literals must be 'exact' or 'single', got 'double'$"):
        element_matrices(Ends.PINNED_PINNED, "printed", "double")


def test_a_printed_decimal_read_any_other_way_than_exact_or_single_is_refused():
    from symbolic.basic_expr import literal_value
    assert literal_value(".0976") == sp.Rational(976, 10000)
    with pytest.raises(ValueError, match=r"^literals must be 'exact' or 'single', got 'double'$"):
        literal_value(".0976", "double")


def test_derived_increments_are_path_independent():
    a = assembly_increment(Ends.PINNED_PINNED, Ends.PINNED_BUILTIN).stiffness + \
        assembly_increment(Ends.PINNED_BUILTIN, Ends.BUILTIN_BUILTIN).stiffness
    b = assembly_increment(Ends.PINNED_PINNED, Ends.BUILTIN_PINNED).stiffness + \
        assembly_increment(Ends.BUILTIN_PINNED, Ends.BUILTIN_BUILTIN).stiffness
    assert sp.simplify(a - b) == sp.zeros(4, 4)
    c = assembly_increment(None, Ends.PINNED_PINNED).stiffness + a
    assert sp.simplify(c - stiffness_matrix(Ends.BUILTIN_BUILTIN)) == sp.zeros(4, 4)


def test_single_precision_literals_are_what_gw_basic_stores():
    """.0976 typed without '#' is a single: 0.0975999981164932..., not 0.0976."""
    from symbolic.basic_expr import parse_basic
    exact = parse_basic(".0976 * KK(I) * L")
    single = parse_basic(".0976 * KK(I) * L", "single")
    assert exact.coeff(K) == sp.Rational(976, 10000) * L
    assert float(single.coeff(K) / L) == float(np.float32(0.0976))
    assert single.coeff(K) != exact.coeff(K)
    k_exact, _ = assembly_increment(Ends.PINNED_PINNED, Ends.PINNED_BUILTIN, "printed")(1.0, 0.0, 1.0)
    k_single, _ = assembly_increment(Ends.PINNED_PINNED, Ends.PINNED_BUILTIN, "printed",
                                     "single")(1.0, 0.0, 1.0)
    assert k_exact[0, 0] == -0.0976 and k_single[0, 0] == -float(np.float32(0.0976))


def test_the_solver_s_printed_table_is_the_printed_api():
    """pontoon/formulations/printed.py (the clean solver's own table of subroutines 14-17) against
    symbolic's reading of the printed lines, single-precision literals as GW-BASIC stores them."""
    printed = pytest.importorskip("pontoon.formulations.printed")
    if not hasattr(printed, "difference"):
        pytest.skip("pontoon.formulations.printed has no difference(): the solver reads symbolic directly")
    from symbolic.pontoon_code import TRANSITIONS
    L_, EI_, K_ = np.array([1.3, 12.0]), np.array([2.0, 6.72e10]), np.array([5.0, 12000.0])
    for sub in (14, 15, 16, 17):
        dk, df = printed.difference(sub, EI_, K_, L_, np.ones(2))
        k, f = assembly_increment(*TRANSITIONS[sub], "printed", "single")(L_, EI_, K_)
        np.testing.assert_allclose(dk, k, rtol=1e-15, atol=1e-15 * np.abs(k).max())
        np.testing.assert_allclose(df, f, rtol=1e-15, atol=0)


def test_side_by_side_lists_every_nonzero_transition_entry():
    from symbolic.elements import side_by_side
    rows = side_by_side()
    assert {r["subroutine"] for r in rows} == set(range(14, 22))
    wrong = {(r["subroutine"], r["entry"]) for r in rows if not r["equal"]}
    assert (14, (2, 2)) in wrong and (17, (3, 0)) in wrong and (17, (3, 2)) in wrong
    assert all(r["equal"] for r in rows if "K" not in r["exact"])     # every EI term is exact


def test_generated_numpy_module_is_current_and_equals_the_lambdified_api():
    """symbolic/element_code.py (sympy-free) is what `python -m symbolic.codegen` writes
    and evaluates the same matrices as the API."""
    from symbolic import codegen
    from symbolic import element_code as G
    assert codegen.TARGET.read_text() == codegen.generate(), "run: python -m symbolic.codegen"
    rng = np.random.default_rng(5)
    L_, EI_, K_ = rng.uniform(0.5, 12, 3), rng.uniform(1, 1e9, 3), rng.uniform(10, 1e4, 3)
    for (e, c, lit) in G.ELEMENT:
        a = element_matrices(Ends(e), c, lit)(L_, EI_, K_)
        b = G.element_matrices(e, c, lit)(L_, EI_, K_)
        for x, y in zip(a, b):
            np.testing.assert_allclose(y, x, rtol=1e-14, atol=1e-14 * np.abs(x).max())
    for (bf, af, c, lit) in G.INCREMENT:
        a = assembly_increment(None if bf is None else Ends(bf), Ends(af), c, lit)(L_, EI_, K_)
        b = G.assembly_increment(bf, af, c, lit)(L_, EI_, K_)
        for x, y in zip(a, b):
            np.testing.assert_allclose(y, x, rtol=1e-14, atol=1e-14 * np.abs(x).max())


def test_generated_module_imports_without_sympy():
    import subprocess
    import sys
    code = ("import sys; import symbolic.element_code as G; "
            "G.element_matrices(1)(12.0, 1.0, 1.0); print('sympy' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"
