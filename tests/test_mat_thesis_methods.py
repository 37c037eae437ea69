"""The thesis's three mat methods (section 3.4.3 a, b, c; ``legacy/mat_methods.py``, a
reconstruction): they lose the mirror symmetries section 3.4.5 says they lose, for the reason
docs/mat-methods.md gives, against a textbook Lagrange-multiplier solve of the same hinged mat.

Mirrors: 'along' is x -> -x (i -> n+1-i, the symmetry along the rows), 'across' is y -> -y
(j -> m+1-j, across the rows), 'turn' the 180-degree turn.
"""
from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from legacy import mat_methods as mm

TABLE4 = mm.Pontoon(L=0.6, b=0.28, D=0.2, d=0.03, L1=0.01)  # Table 4; L1 as legacy/cases/table1
LOST = 1e-3     # a lost symmetry: the mirror image differs by more than 0.1 % of the largest value
KEPT = 1e-10    # a kept symmetry: round-off (the condensed systems reach cond ~1e5)


def reference(pt: mm.Pontoon, n: int, m: int, force, moment_y=None, moment_x=None):
    """The hinged mat solved right: min 1/2 x'Kx - F'x subject to eqs 3.47, 3.48, by a dense
    Lagrange-multiplier (KKT) solve, written here independently of the module under test."""
    N = 3 * n * m
    k = np.zeros(N)
    k[0::3], k[1::3], k[2::3] = pt.A, pt.B, pt.C
    f = np.zeros((m, n, 3))
    for c, v in enumerate((force, moment_y, moment_x)):
        if v is not None:
            f[..., c] = np.asarray(v) * pt.g

    def at(i, j, c):      # 0-based i, j here
        return 3 * (j * n + i) + c

    rows = []
    for j in range(m):
        for i in range(n):
            if i + 1 < n:   # eq 3.47: z_ij + cx th_ij + cx th_i+1j - z_i+1j = 0
                r = np.zeros(N)
                r[[at(i, j, 0), at(i, j, 1), at(i + 1, j, 1), at(i + 1, j, 0)]] = [1, pt.cx, pt.cx, -1]
                rows.append(r)
            if j + 1 < m:   # eq 3.48 with the breadth b
                r = np.zeros(N)
                r[[at(i, j, 0), at(i, j, 2), at(i, j + 1, 2), at(i, j + 1, 0)]] = [1, pt.cy, pt.cy, -1]
                rows.append(r)
    g = np.array(rows).reshape(-1, N)
    kkt = np.block([[np.diag(k), g.T], [g, np.zeros((len(g), len(g)))]])
    x = np.linalg.solve(kkt, np.r_[f.ravel(), np.zeros(len(g))])[:N].reshape(m, n, 3)
    return x[..., 0], x[..., 1], x[..., 2]


def centre_load(n, m, kg=10.0):
    f = np.zeros((m, n))
    f[m // 2, n // 2] = kg
    return f


def rel(sol, ref) -> float:
    scale = max(float(np.max(np.abs(r))) for r in ref)
    return max(float(np.max(np.abs(s - r))) for s, r in zip((sol.z, sol.theta, sol.phi), ref)) / scale


# ------------------------------------------------------------------ the reconstruction's basis


def test_table4_stiffnesses_and_arms_by_hand():
    """Eqs 3.40-3.44 and 3.47-3.48 on Table 4 (L1 = 0.01), worked by hand: A = 1000*9.81*0.6*0.28,
    GM_L = 0.015 + 0.36/0.36 - 0.1 = 0.915, GM_T = 0.015 + 0.0784/0.36 - 0.1 = 0.13277...,
    arms (0.6 + 0.01)/2 and (0.28 + 0.01)/2."""
    assert TABLE4.A == pytest.approx(1648.08, rel=1e-12)
    assert TABLE4.B == pytest.approx(1648.08 * 0.03 * 0.915, rel=1e-12)
    assert TABLE4.C == pytest.approx(1648.08 * 0.03 * (0.015 + 0.0784 / 0.36 - 0.1), rel=1e-12)
    assert (TABLE4.cx, TABLE4.cy) == pytest.approx((0.305, 0.145), rel=1e-12)


def test_cond_is_hinge_cond_statement_for_statement_on_a_chain():
    """On a chain (consecutive unknowns) the generalised COND is legacy.hinge.cond, bit for bit."""
    from legacy import hinge

    npont, pt = 6, TABLE4
    n2 = 2 * npont
    rng = np.random.default_rng(1)
    a0 = np.diag(np.tile([pt.A, pt.B], npont))
    f0 = rng.normal(size=n2)
    a1, f1 = np.zeros((n2 + 1, n2 + 1)), np.zeros(n2 + 1)   # 1-based, as the port
    a1[1:, 1:], f1[1:] = a0, f0
    a2, f2 = a0.copy(), f0.copy()
    beta = -pt.cx
    for i in range(1, n2 - 2, 2):     # HINGE.f lines 56-62: I = 1, 3, ..., N-3
        hinge.cond(a1, f1, 0.0, beta, 1.0, beta, i, n2)
        mm.cond(a2, f2, mm.Constraint(i - 1, (i, i + 1, i + 2), (beta, 1.0, beta), 0.0, "3.51", 0, 0))
    assert np.array_equal(a1[1:, 1:], a2) and np.array_equal(f1[1:], f2)


def test_one_row_mat_is_the_chain_every_method_alike_and_hinge_s_table1_answer():
    """A 1 x 9 mat: the three orders are the same (nothing is inserted twice), equal the
    reference, and give HINGE's Table 1 answer (15 kg on pontoon 5: DIS(5) = 0.057859 m,
    legacy/quirks/HINGE.md, float32 there)."""
    f = np.zeros((1, 9))
    f[0, 4] = 15.0
    ref = reference(TABLE4, 9, 1, f)
    sols = [mm.solve(x, TABLE4, 9, 1, f) for x in mm.METHODS]
    for s in sols:
        assert rel(s, ref) < 1e-12
        assert np.all(s.phi == 0)
    assert abs(sols[0].z[0, 4] - 0.057859) < 5e-7
    assert abs(sols[0].z[0, 4] - 0.0578594) < 1e-7


def test_reference_is_symmetric_under_both_mirrors_and_the_turn():
    for n, m in ((5, 3), (3, 3), (7, 5)):
        z, t, p = reference(TABLE4, n, m, centre_load(n, m))
        assert max(mm.mirrors(z, t, p).values()) < KEPT


# ------------------------------------------------------------------ the asymmetries of 3.4.5

SIZES = [(5, 3), (3, 3), (3, 5), (7, 5)]


@pytest.mark.parametrize("n,m", SIZES)
def test_method_a_loses_the_symmetry_along_the_rows_and_keeps_it_across(n, m):
    s = mm.solve("a", TABLE4, n, m, centre_load(n, m))
    sym = mm.mirrors(s.z, s.theta, s.phi)
    assert sym["along"] > LOST and sym["turn"] > LOST
    assert sym["across"] < KEPT


@pytest.mark.parametrize("n,m", SIZES)
def test_method_b_loses_the_symmetry_across_the_rows_and_keeps_it_along(n, m):
    s = mm.solve("b", TABLE4, n, m, centre_load(n, m))
    sym = mm.mirrors(s.z, s.theta, s.phi)
    assert sym["across"] > LOST and sym["turn"] > LOST
    assert sym["along"] < KEPT


@pytest.mark.parametrize("n,m", SIZES)
@pytest.mark.parametrize("inner,first", [("i", "3.51"), ("j", "3.51"), ("i", "3.52"), ("j", "3.52")])
def test_method_c_loses_both_symmetries_in_every_variant(n, m, inner, first):
    s = mm.solve("c", TABLE4, n, m, centre_load(n, m), inner=inner, first=first)
    sym = mm.mirrors(s.z, s.theta, s.phi)
    assert sym["along"] > LOST and sym["across"] > LOST and sym["turn"] > LOST


@pytest.mark.parametrize("n,m", SIZES)
def test_every_method_is_wrong_against_the_reference(n, m):
    ref = reference(TABLE4, n, m, centre_load(n, m))
    for method in mm.METHODS:
        assert rel(mm.solve(method, TABLE4, n, m, centre_load(n, m)), ref) > 1e-2


def test_on_the_experiments_loads_each_method_keeps_only_its_own_symmetry():
    """Chapter 5's 3 x 5 mat: pontoons 6 and 7 lie on the middle row (the load is symmetric
    across), pontoon 3 on the middle column (symmetric along); figure 5.33 numbering assumed."""
    n, m = 5, 3
    for number, kept in ((6, "across"), (7, "across"), (3, "along")):
        i, j = mm.pontoon_position(number, n)
        f = np.zeros((m, n))
        f[j - 1, i - 1] = 18.0
        z, t, p = reference(TABLE4, n, m, f)
        assert mm.mirrors(z, t, p)[kept] < KEPT
        keeps = {"a": "across", "b": "along"}
        for method in mm.METHODS:
            s = mm.solve(method, TABLE4, n, m, f)
            off = mm.mirrors(s.z, s.theta, s.phi)[kept]
            assert (off < KEPT) == (keeps.get(method) == kept), (number, method, off)


def _hinge_residuals(s, pt):
    along = s.z[:, :-1] + pt.cx * (s.theta[:, :-1] + s.theta[:, 1:]) - s.z[:, 1:]   # eq 3.47
    across = s.z[:-1] + pt.cy * (s.phi[:-1] + s.phi[1:]) - s.z[1:]                 # eq 3.48
    return float(np.max(np.abs(along))), float(np.max(np.abs(across)))


def test_which_hinges_hold():
    """(a) keeps every hinge between rows and none of the rows' own, (b) the reverse, (c)
    neither family whole (docs/mat-methods.md sections 2-4); the correct answer keeps all."""
    n, m, pt = 5, 3, TABLE4
    s = {x: mm.solve(x, pt, n, m, centre_load(n, m)) for x in mm.METHODS}
    scale = float(np.max(np.abs(reference(pt, n, m, centre_load(n, m))[0])))
    (a_row, a_col), (b_row, b_col), (c_row, c_col) = (_hinge_residuals(s[x], pt) for x in mm.METHODS)
    assert a_col < 1e-14 * scale < 1e-3 * scale < a_row
    assert b_row < 1e-14 * scale < 1e-3 * scale < b_col
    assert c_row > 1e-3 * scale and c_col > 1e-3 * scale


def test_gauss_without_pivoting_is_the_pivoted_solve():
    for method in mm.METHODS:
        s = mm.solve(method, TABLE4, 5, 3, centre_load(5, 3))
        assert s.min_pivot > 1.0
        x = np.linalg.solve(s.matrix, s.rhs)
        assert np.max(np.abs(s.x - x)) < 1e-12 * np.max(np.abs(x))


# ------------------------------------------------------------------ the mechanism (docs/mat-methods.md)


@settings(deadline=None)
@given(st.integers(0, 2**32 - 1), st.integers(4, 9))
def test_cond_is_substitution_plus_a_spring_of_minus_k_pp(seed, size):
    """The identity behind docs/mat-methods.md, for any symmetric matrix K (indefinite too) and
    any constraint x_p = c.x_q: COND turns K into S'KS - K_pp w w' and F into S'F, where S
    substitutes x_p by c.x_q and w.x = x_p - c.x_q. In energy terms: COND(Q) = Q with x_p
    substituted, minus K_pp/2 (x_p - c.x_q)^2."""
    rng = np.random.default_rng(seed)
    k = rng.normal(size=(size, size))
    k = k + k.T
    f = rng.normal(size=size)
    perm = rng.permutation(size)
    c = mm.Constraint(int(perm[0]), tuple(int(v) for v in perm[1:4]), tuple(rng.normal(size=3)),
                      0.0, "", 0, 0)
    a, rhs = k.copy(), f.copy()
    mm.cond(a, rhs, c)
    s = np.eye(size)
    s[c.p, c.p] = 0
    s[c.p, list(c.q)] = c.coef
    w = np.zeros(size)
    w[c.p] = 1
    w[list(c.q)] -= c.coef
    assert np.allclose(a, s.T @ k @ s - k[c.p, c.p] * np.outer(w, w), rtol=0, atol=1e-12 * np.max(np.abs(k)))
    assert np.allclose(rhs, s.T @ f, rtol=0, atol=1e-12 * np.max(np.abs(f)))


@settings(deadline=None)
@given(st.integers(0, 2**32 - 1), st.integers(5, 9))
def test_cond_on_unknowns_not_yet_eliminated_is_exact_elimination(seed, size):
    """Two constraints in turn, the second's four unknowns none eliminated by the first (as in a
    chain): COND gives the constrained minimum of an SPD system (so the chain programs are right)."""
    rng = np.random.default_rng(seed)
    q = rng.normal(size=(size, size))
    k = q @ q.T + size * np.eye(size)
    f = rng.normal(size=size)
    perm = [int(v) for v in rng.permutation(size)]
    c1 = mm.Constraint(perm[0], tuple(perm[1:4]), tuple(rng.normal(size=3)), 0.0, "", 0, 0)
    c2 = mm.Constraint(perm[1], tuple(perm[2:5]), tuple(rng.normal(size=3)), 0.0, "", 0, 0)
    a, rhs = k.copy(), f.copy()
    g = np.zeros((2, size))
    for row, c in zip(g, (c1, c2)):
        mm.cond(a, rhs, c)
        row[c.p] = 1
        row[list(c.q)] -= c.coef
    kkt = np.block([[k, g.T], [g, np.zeros((2, 2))]])
    want = np.linalg.solve(kkt, np.r_[f, 0, 0])[:size]
    assert np.allclose(np.linalg.solve(a, rhs), want, rtol=1e-9, atol=1e-9 * np.max(np.abs(want)))


def test_cond_on_an_eliminated_unknown_is_not_elimination():
    """The mat's case: a second constraint solved for the unknown the first eliminated. The
    answer then misses the first constraint (docs/mat-methods.md)."""
    k = np.diag([3.0, 2.0, 5.0, 4.0, 1.0])
    f = np.array([1.0, 0.0, 0.0, 0.0, 0.0])
    c1 = mm.Constraint(0, (1, 2, 3), (1.0, 1.0, 0.0), 0.0, "", 0, 0)   # x0 = x1 + x2
    c2 = mm.Constraint(0, (4, 3, 2), (1.0, 1.0, 0.0), 0.0, "", 0, 0)   # x0 = x4 + x3
    a, rhs = k.copy(), f.copy()
    for c in (c1, c2):
        mm.cond(a, rhs, c)
    x = np.linalg.solve(a, rhs)
    assert abs(x[0] - x[4] - x[3]) < 1e-14        # the second constraint holds
    assert abs(x[0] - x[1] - x[2]) > 1e-2         # the first does not


def _walks(pt, n, m, method):
    """The functional of docs/mat-methods.md for method a or b, built independently: variables
    v = (theta, phi, heave of the last row (a) or last column (b)); returns the heave maps
    (energy heave, reported heave, penalised mismatches) as matrices acting on v."""
    nv = 2 * m * n + (n if method == "a" else m)
    eye = np.eye(nv)
    th = lambda i, j: eye[j * n + i]                      # noqa: E731  (0-based i, j)
    ph = lambda i, j: eye[m * n + j * n + i]              # noqa: E731
    free = lambda k: eye[2 * m * n + k]                   # noqa: E731
    col, row = {}, {}
    if method == "a":   # across hinges walked up each column from row m; rows walked from column n
        for i in range(n):
            col[i, m - 1] = free(i)
            for j in range(m - 2, -1, -1):
                col[i, j] = col[i, j + 1] - pt.cy * (ph(i, j) + ph(i, j + 1))
        for j in range(m):
            row[n - 1, j] = col[n - 1, j]
            for i in range(n - 2, -1, -1):
                row[i, j] = row[i + 1, j] - pt.cx * (th(i, j) + th(i + 1, j))
        energy, reported = row, col
        mismatch = [col[i, j] - row[i, j] for j in range(m) for i in range(n - 1)]
    else:               # row hinges walked along each row from column n; columns from row m
        for j in range(m):
            row[n - 1, j] = free(j)
            for i in range(n - 2, -1, -1):
                row[i, j] = row[i + 1, j] - pt.cx * (th(i, j) + th(i + 1, j))
        for i in range(n):
            col[i, m - 1] = row[i, m - 1]
            for j in range(m - 2, -1, -1):
                col[i, j] = col[i, j + 1] - pt.cy * (ph(i, j) + ph(i, j + 1))
        energy, reported = col, row
        mismatch = [row[i, j] - col[i, j] for j in range(m - 1) for i in range(n)]
    return nv, th, ph, energy, reported, mismatch


@pytest.mark.parametrize("method", ["a", "b"])
@pytest.mark.parametrize("n,m", [(5, 3), (4, 4), (3, 6)])
def test_method_is_the_stationary_point_of_the_negative_spring_functional(method, n, m):
    """docs/mat-methods.md: (a) is the stationary point of U(row-walk heaves) - A/2 * sum of
    (column-walk heave - row-walk heave)^2 over every pontoon but the last of each row, with
    every hinge between rows holding and the column-walk heaves reported; (b) the same with rows
    and columns exchanged. Any load (here random), so the claim is not about symmetric loads."""
    pt = TABLE4
    rng = np.random.default_rng(n * 10 + m)
    f, my, mx = rng.normal(size=(3, m, n)) * [[[5.0]], [[0.3]], [[0.3]]]
    nv, th, ph, energy, reported, mismatch = _walks(pt, n, m, method)
    h, rhs = np.zeros((nv, nv)), np.zeros(nv)
    for j in range(m):
        for i in range(n):
            for vec, stiff, load in ((energy[i, j], pt.A, f[j, i]), (th(i, j), pt.B, my[j, i]),
                                     (ph(i, j), pt.C, mx[j, i])):
                h += stiff * np.outer(vec, vec)
                rhs += load * pt.g * vec
    for r in mismatch:
        h -= pt.A * np.outer(r, r)          # the negative springs of stiffness -A
    v = np.linalg.solve(h, rhs)
    s = mm.solve(method, pt, n, m, f, my, mx)
    z = np.array([[reported[i, j] @ v for i in range(n)] for j in range(m)])
    t = np.array([[th(i, j) @ v for i in range(n)] for j in range(m)])
    p = np.array([[ph(i, j) @ v for i in range(n)] for j in range(m)])
    scale = np.max(np.abs(s.x))
    assert max(np.max(np.abs(s.z - z)), np.max(np.abs(s.theta - t)), np.max(np.abs(s.phi - p))) < 1e-11 * scale


def test_the_answer_depends_on_the_insertion_order_not_on_the_numbering():
    """Renumbering the unknowns (pontoons mirrored along the rows, unknowns of each pontoon
    reversed) and inserting the same constraints in the same order gives the same answer to
    round-off: the asymmetry comes from the order of insertion."""
    n, m, pt = 5, 3, TABLE4
    f = centre_load(n, m)
    perm = np.array([mm.position(n + 1 - i, j, 2 - k, n) for j in range(1, m + 1)
                     for i in range(1, n + 1) for k in range(3)])   # old position -> new position
    for method in mm.METHODS:
        s = mm.solve(method, pt, n, m, f)
        a0, f0 = mm.system(pt, n, m, f)
        a, rhs = np.zeros_like(a0), np.zeros_like(f0)
        a[np.ix_(perm, perm)], rhs[perm] = a0, f0
        for c in mm.order(method, pt, n, m):
            mm.cond(a, rhs, mm.Constraint(int(perm[c.p]), tuple(int(perm[v]) for v in c.q), c.coef,
                                          c.alpha, c.eq, c.i, c.j))
        x, _ = mm.gauss(a, rhs)
        assert np.max(np.abs(x[perm] - s.x)) < 1e-12 * np.max(np.abs(s.x))


# ------------------------------------------------------------------ arguments


def test_command_line_prints_each_method_or_refuses_in_one_line():
    import subprocess
    import sys

    ok = subprocess.run([sys.executable, "-m", "legacy.mat_methods", "5", "3", "8", "10"],
                        capture_output=True, text=True)
    assert ok.returncode == 0 and ok.stderr == ""
    assert [ln.split(":")[0] for ln in ok.stdout.splitlines() if ln.startswith("method")] == \
        ["method (a)", "method (b)", "method (c)"]
    assert "42.971" in ok.stdout        # (a)'s centre heave, docs/quirks MAT-METHODS.md
    for args in (["5", "3", "16", "10"], ["5", "3"], ["x", "3", "8", "10"], ["5", "3", "8", "nan"],
                 ["0", "3", "1", "10"]):
        bad = subprocess.run([sys.executable, "-m", "legacy.mat_methods", *args],
                             capture_output=True, text=True)
        assert bad.returncode == 2 and bad.stdout == "" and len(bad.stderr.splitlines()) == 1
        assert "usage: python -m legacy.mat_methods N M PONTOON KG" in bad.stderr


def test_bad_arguments_are_refused_with_the_rule():
    with pytest.raises(ValueError, match="method = 'd'"):
        mm.solve("d", TABLE4, 5, 3, centre_load(5, 3))
    with pytest.raises(ValueError, match=r"force has shape \(3, 4\)"):
        mm.solve("a", TABLE4, 5, 3, np.zeros((3, 4)))
    with pytest.raises(ValueError, match="at least one pontoon"):
        mm.solve("a", TABLE4, 0, 3, np.zeros((3, 0)))
    with pytest.raises(ValueError, match="numbers start at 1"):
        mm.pontoon_position(0, 5)
    assert [mm.pontoon_position(k, 5) for k in (3, 6, 7, 8)] == [(3, 1), (1, 2), (2, 2), (3, 2)]
    assert mm.pontoon_number(3, 2, 5) == 8


# ------------------------------------------------------------------ against the clean solver


@pytest.mark.parametrize("n,m,number", [(5, 3, 8), (5, 3, 6), (5, 3, 3), (4, 2, 2), (3, 4, 5)])
def test_reference_is_pontoon_s_mat_solver_and_every_method_differs_from_it(n, m, number):
    """The correct answer: pontoon.solver.solve on the hinged Mat (the mat engineer's sparse
    saddle-point solve) equals this file's dense Lagrange solve; methods a, b, c do not."""
    from pontoon.model.mat import Mat, MatConnection
    from pontoon.model.mat_loads import MatLoads
    from pontoon.model.structure import Kind, Module, Water
    from pontoon.solver import solve

    pt = TABLE4
    i, j = mm.pontoon_position(number, n)
    f = np.zeros((m, n))
    f[j - 1, i - 1] = 12.0
    hinge = MatConnection(Kind.HINGED)
    mat = Mat.grid(m, n, Module(pt.L, pt.b, pt.D, pt.d), hinge, hinge,
                   loads=MatLoads(m * n, force=f.ravel() * pt.g), water=Water(pt.rho, pt.g), gap=pt.L1)
    final = solve(mat).final
    clean = [v.reshape(m, n) for v in (final.heave, final.pitch, final.roll)]
    ref = reference(pt, n, m, f)
    scale = float(np.max(np.abs(ref[0])))
    assert max(float(np.max(np.abs(c - r))) for c, r in zip(clean, ref)) < 1e-10 * scale
    for method in mm.METHODS:
        s = mm.solve(method, pt, n, m, f)
        assert float(np.max(np.abs(s.z - clean[0]))) > 1e-3 * scale


def test_the_worked_case_of_the_docs_is_what_the_code_gives():
    """docs/mat-methods.md section 5: the 3 x 3 table (heaves in mm, mirror residuals)."""
    from pathlib import Path

    text = (Path(__file__).resolve().parents[1] / "docs" / "mat-methods.md").read_text()
    f = np.zeros((3, 3))
    f[1, 1] = 10.0
    ref = reference(TABLE4, 3, 3, f)
    got = {"correct": ref[0]}
    got.update({f"({x})": mm.solve(x, TABLE4, 3, 3, f).z for x in mm.METHODS})
    for label, z in got.items():
        line = next(ln for ln in text.splitlines() if ln.startswith(f"| {label} |"))
        cells = [c.strip() for c in line.strip("|").split("|")][1:4]
        printed = np.array([[float(v) for v in c.split()] for c in cells])
        assert np.array_equal(printed, np.round(1000 * z, 3)), label


class _LiteralLabels(mm.Pontoon):
    """Eqs 3.41-3.44 read literally: both B and C with "GM_t", the last definition (eq 3.44)."""

    @property
    def B(self) -> float:
        return self.C


def test_the_pattern_does_not_hang_on_the_reading_of_the_gm_labels():
    """MAT-METHODS.md choice 3: with B = C (both metacentric heights from eq 3.44, the printed
    labels taken literally) the three methods lose the same symmetries."""
    pt = _LiteralLabels(L=0.6, b=0.28, D=0.2, d=0.03, L1=0.01)
    assert pt.B == pt.C < TABLE4.B
    n, m = 5, 3
    sym = {x: mm.mirrors(*(lambda s: (s.z, s.theta, s.phi))(mm.solve(x, pt, n, m, centre_load(n, m))))
           for x in mm.METHODS}
    assert sym["a"]["along"] > LOST and sym["a"]["across"] < KEPT
    assert sym["b"]["across"] > LOST and sym["b"]["along"] < KEPT
    assert sym["c"]["along"] > LOST and sym["c"]["across"] > LOST
