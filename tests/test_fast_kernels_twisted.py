"""The twisted block factorization (pontoon.path.twisted) against numpy's dense solve, on the
interpreted kernels (pontoon.path.interpreted: the same source as the compiled ones, bit for
bit).  The matrices are block tridiagonal with 2 x 2 blocks, as a chain of rigid modules gives
(kl = ku = 3 in the kernels' band storage G[c, ku + i - c] = A[i, c]); a change touches the rows
of blocks P..Q, and ``change`` must give the exact change y of x: (A + dA) (x + y) = g.  Its
refusals (a singular block: the caller falls back to a pivoted window) are reached with a zero
row block."""
from __future__ import annotations

import numpy as np
import pytest

from pontoon.path import interpreted

TW = interpreted.module("pontoon.path.twisted")
KL = KU = 3


def _chain(nb: int, seed: int) -> np.ndarray:
    """A random block tridiagonal matrix, diagonally dominant (so every block pivot exists)."""
    rng = np.random.default_rng(seed)
    A = np.zeros((2 * nb, 2 * nb))
    for i in range(nb):
        for j in (i - 1, i, i + 1):
            if 0 <= j < nb:
                A[2 * i:2 * i + 2, 2 * j:2 * j + 2] = rng.uniform(-1, 1, (2, 2))
        A[2 * i, 2 * i] += 6.0
        A[2 * i + 1, 2 * i + 1] += 6.0
    return A


def _band(A: np.ndarray) -> np.ndarray:
    size = len(A)
    G = np.zeros((size, KL + KU + 1))
    for c in range(size):
        for i in range(max(0, c - KU), min(size, c + KL + 1)):
            G[c, KU + i - c] = A[i, c]
    return G


def _factors(G: np.ndarray, nb: int):
    SL, SR = np.zeros((nb, 2, 2)), np.zeros((nb, 2, 2))
    assert TW.factor(G, SL, -1, 0, nb - 1, KL, KU, False) == nb - 1
    assert TW.factor(G, SR, 1, nb - 1, 0, KL, KU, False) == 0
    return SL, SR


def _run_change(A_new, g, x, SL, SR, P, Q, tol=0.0, edge=None):
    nb = len(g) // 2
    Ls, Y, y = np.zeros((nb, 2, 2)), np.zeros(2 * nb), np.zeros(2 * nb)
    return TW.change(_band(A_new), g, x, SL, SR, P, Q, KL, KU, tol, 2 * nb if edge is None
                     else edge, Ls, Y, y), Ls, y


def test_entry_reads_the_band_and_is_zero_outside_it():
    A = _chain(5, 1)
    G = _band(A)
    for i in range(-2, 12):
        for c in range(-2, 12):
            want = A[i, c] if 0 <= i < 10 and 0 <= c < 10 and -KU <= c - i <= KL else 0.0
            assert TW.entry(G, i, c, KL, KU) == want, (i, c)
    assert TW.blk(G, 2, 1, KL, KU) == tuple(A[4:6, 2:4].ravel())


def test_inv2_inverts_and_refuses_a_pivot_below_the_floor():
    ok, *inv = TW.inv2(2.0, 1.0, 1.0, 3.0)
    assert ok
    np.testing.assert_allclose(np.reshape(inv, (2, 2)), np.linalg.inv([[2.0, 1.0], [1.0, 3.0]]),
                               rtol=1e-15)
    assert TW.inv2(0.0, 0.0, 0.0, 0.0) == (False, 0.0, 0.0, 0.0, 0.0)      # no entry at all
    assert TW.inv2(1.0, 2.0, 2.0, 4.0) == (False, 0.0, 0.0, 0.0, 0.0)      # det 0
    # the first column's pivot at the floor (refused) and just above it (kept)
    assert not TW.inv2(TW.PIVOT_FLOOR, 1.0, 0.0, 1.0)[0]
    assert TW.inv2(2 * TW.PIVOT_FLOOR, 1.0, 0.0, 1.0)[0]
    # the determinant at the floor relative to the largest entry and the pivot
    assert not TW.inv2(1.0, 1.0, 1.0, 1.0 + TW.PIVOT_FLOOR / 2)[0]
    assert TW.inv2(1.0, 1.0, 1.0, 1.0 + 4 * TW.PIVOT_FLOOR)[0]


def test_factors_are_the_inverse_schur_complements_of_a_dense_elimination():
    nb = 6
    A = _chain(nb, 2)
    SL, SR = _factors(_band(A), nb)
    for i in range(nb):
        # SL[i]^-1: the Schur complement of blocks 0..i-1 in blocks 0..i (from the left)
        top = A[:2 * i + 2, :2 * i + 2]
        inv = np.linalg.inv(top)[2 * i:, 2 * i:]
        np.testing.assert_allclose(SL[i], inv, rtol=1e-12, atol=1e-14)
        bottom = A[2 * i:, 2 * i:]
        np.testing.assert_allclose(SR[i], np.linalg.inv(bottom)[:2, :2], rtol=1e-12,
                                   atol=1e-14)


def test_factor_settles_beyond_stop_and_refuses_a_singular_block():
    nb = 8
    A = _chain(nb, 3)
    G = _band(A)
    SL, SR = _factors(G, nb)
    # nothing changed: from block 2 with stop 3, the factors settle at once after block 3
    assert TW.factor(G, SL.copy(), -1, 2, 3, KL, KU, True) == 3
    assert TW.factor(G, SR.copy(), 1, 5, 4, KL, KU, True) == 4
    # without settle it runs to the end
    assert TW.factor(G, SL.copy(), -1, 2, 3, KL, KU, False) == nb - 1
    # a zero row block 4: its complement has no inverse
    B = A.copy()
    B[8:10, :] = 0.0
    assert TW.factor(_band(B), SL.copy(), -1, 0, nb - 1, KL, KU, False) == -1
    assert TW.factor(_band(B), SR.copy(), 1, nb - 1, 0, KL, KU, False) == -1


@pytest.mark.parametrize("P, Q", [(0, 0), (2, 3), (5, 5), (1, 4)])
def test_change_is_the_exact_change_of_the_increment(P, Q):
    nb = 6
    A = _chain(nb, 4)
    g = np.random.default_rng(5).uniform(-1, 1, 2 * nb)
    x = np.linalg.solve(A, g)
    SL, SR = _factors(_band(A), nb)
    A_new = A.copy()
    rng = np.random.default_rng(6 + P + Q)
    for i in range(P, Q + 1):
        for j in (i - 1, i, i + 1):
            if 0 <= j < nb:
                A_new[2 * i:2 * i + 2, 2 * j:2 * j + 2] += rng.uniform(-0.5, 0.5, (2, 2))
    (lo, hi, ok), Ls, y = _run_change(A_new, g, x, SL, SR, P, Q)
    assert ok and (lo, hi) == (0, nb - 1)
    want = np.linalg.solve(A_new, g) - x
    np.testing.assert_allclose(y, want, rtol=0, atol=1e-12 * np.abs(want).max())
    # the new left factors of P..Q-1 are those of the changed matrix
    SLn, _ = _factors(_band(A_new), nb)
    for i in range(P, Q):
        np.testing.assert_allclose(Ls[i - P], SLn[i], rtol=1e-12, atol=1e-14)


def _stops(y, x, P, Q, tol, edge):
    """Where ``change``'s docstring says y stops, found on the dense y: going out from Q (left
    of P, and right of Q), the block at which ``edge`` consecutive unknowns are below ``tol`` of
    the largest |y| met so far, or below 1e-14 of x there."""
    nb = len(y) // 2
    ymax = np.abs(y[2 * Q:2 * Q + 2]).max()

    def quiet(u):
        return not (abs(y[u]) > tol * ymax and abs(y[u]) > 1e-14 * abs(x[u]))

    lo, count = Q, 0
    for i in range(Q - 1, -1, -1):
        ymax = max(ymax, np.abs(y[2 * i:2 * i + 2]).max())
        lo = i
        if i < P:
            for u in (2 * i, 2 * i + 1):
                count = count + 1 if quiet(u) else 0
            if count >= edge:
                break
    hi, count = Q, 0
    for i in range(Q + 1, nb):
        ymax = max(ymax, np.abs(y[2 * i:2 * i + 2]).max())
        hi = i
        for u in (2 * i, 2 * i + 1):
            count = count + 1 if quiet(u) else 0
        if count >= edge:
            break
    return lo, hi


@pytest.mark.parametrize("P, Q, edge, only_q", [(15, 15, 2, False), (12, 16, 3, False),
                                                (14, 15, 4, False), (6, 16, 2, True)])
def test_change_stops_where_y_has_decayed_below_the_tolerance(P, Q, edge, only_q):
    """(only_q: blocks P..Q are said to change but only Q does, so that y is already below the
    tolerance inside P..Q, where it must not stop.)"""
    nb = 30
    A = _chain(nb, 7)
    g = np.random.default_rng(8).uniform(-1, 1, 2 * nb)
    x = np.linalg.solve(A, g)
    SL, SR = _factors(_band(A), nb)
    A_new = A.copy()
    for i in range(Q if only_q else P, Q + 1):
        A_new[2 * i:2 * i + 2, 2 * i:2 * i + 2] += [[1.0, 0.2], [0.3, -1.0]]
    (lo, hi, ok), _, y = _run_change(A_new, g, x, SL, SR, P, Q, tol=1e-6, edge=edge)
    want = np.linalg.solve(A_new, g) - x
    assert ok and 0 < lo < P and Q < hi < nb - 1
    assert (lo, hi) == _stops(want, x, P, Q, 1e-6, edge)
    np.testing.assert_allclose(y[:2 * (hi - lo + 1)], want[2 * lo:2 * hi + 2], rtol=0,
                               atol=1e-12 * np.abs(want).max())


def test_the_pivot_floor_is_one_in_a_million_million_of_the_largest_entry():
    """PIVOT_FLOOR's documented value: a first-column pivot of 1.2e-12 of the largest entry is
    kept, one of 0.8e-12 refused (and the determinant's floor likewise)."""
    assert TW.inv2(1.2e-12, 1.0, 0.0, 1.0)[0]
    assert not TW.inv2(0.8e-12, 1.0, 0.0, 1.0)[0]
    assert TW.inv2(1.0, 1.0, 1.0, 1.0 + 1.2e-12)[0]
    assert not TW.inv2(1.0, 1.0, 1.0, 1.0 + 0.8e-12)[0]


def test_change_refuses_a_singular_block_of_the_change():
    nb = 5
    A = _chain(nb, 9)
    g = np.random.default_rng(10).uniform(-1, 1, 2 * nb)
    x = np.linalg.solve(A, g)
    SL, SR = _factors(_band(A), nb)
    B = A.copy()
    B[0:2, :] = 0.0                   # row block 0 zero: no new left factor of block 0
    assert _run_change(B, g, x, SL, SR, 0, 1)[0] == (0, -1, False)
    C = A.copy()
    C[4:6, :] = 0.0                   # row block 2 zero: the twisted pivot at Q = 2 is 0
    assert _run_change(C, g, x, SL, SR, 2, 2)[0] == (0, -1, False)
