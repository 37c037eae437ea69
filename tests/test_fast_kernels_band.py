"""The fast path's banded kernels (pontoon.path.kernels: window_system, band_solve, the LAPACK
dgbtf2 + dgbtrs of a window) against numpy's dense solve of the same matrix, on the interpreted
kernels (pontoon.path.interpreted: the same source as the compiled ones, bit for bit).  The band
layout is the kernels' own (G[c, t] = A[c - ku + t, c]: column c, its rows from c - ku); the
matrices are drawn with small diagonals so that partial pivoting swaps rows."""
from __future__ import annotations

import numpy as np
import pytest

from pontoon.path import interpreted

K = interpreted.module("pontoon.path.kernels")
KL, KU = 2, 3


def _banded(size: int, seed: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    A = np.zeros((size, size))
    for i in range(size):
        for c in range(max(0, i - KL), min(size, i + KU + 1)):
            A[i, c] = rng.uniform(-1, 1)
        A[i, i] *= 0.05                       # small pivots: rows are swapped
    return A


def _layout(A: np.ndarray) -> np.ndarray:
    size = len(A)
    G = np.zeros((size, KL + KU + 1))
    for c in range(size):
        for t in range(KL + KU + 1):
            i = c - KU + t
            if 0 <= i < size:
                G[c, t] = A[i, c]
    return G


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_band_solve_of_the_whole_matrix_equals_a_dense_solve(seed):
    size = 14
    A = _banded(size, seed)
    g = np.random.default_rng(seed + 10).uniform(-1, 1, size)
    # the work arrays as a previous window left them: window_system must clear the fill-in
    W, r = np.full((size, 2 * KL + KU + 1), 7.0), np.full(size, 7.0)
    K.window_system(0, size, _layout(A), g, np.zeros(size), KL, KU, W, r)
    np.testing.assert_array_equal(r, g)                       # x = 0: the residual is g
    assert K.band_solve(W, r, size, KL, KU)
    want = np.linalg.solve(A, g)
    np.testing.assert_allclose(r, want, rtol=0, atol=1e-11 * np.abs(want).max())


def test_a_window_solves_its_rows_and_columns_for_the_residual_of_the_whole():
    """Rows and columns a..b-1 of a larger matrix, with x given everywhere: the residual is
    g - A x on the window's rows, and the solve is that of the window's own submatrix."""
    size, a, b = 20, 5, 13
    A = _banded(size, 7)
    rng = np.random.default_rng(8)
    g, x = rng.uniform(-1, 1, size), rng.uniform(-1, 1, size)
    W, r = np.zeros((size, 2 * KL + KU + 1)), np.zeros(size)
    K.window_system(a, b, _layout(A), g, x, KL, KU, W, r)
    res = (g - A @ x)[a:b]
    np.testing.assert_allclose(r[:b - a], res, rtol=0, atol=1e-14)
    assert K.band_solve(W, r, b - a, KL, KU)
    want = np.linalg.solve(A[a:b, a:b], res)
    np.testing.assert_allclose(r[:b - a], want, rtol=0, atol=1e-11 * np.abs(want).max())


def test_an_exactly_zero_pivot_is_reported():
    size = 8
    A = _banded(size, 4)
    A[:, 3] = 0.0                                              # a zero column: singular
    W, r = np.zeros((size, 2 * KL + KU + 1)), np.zeros(size)
    K.window_system(0, size, _layout(A), np.ones(size), np.zeros(size), KL, KU, W, r)
    assert not K.band_solve(W, r, size, KL, KU)
