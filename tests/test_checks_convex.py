"""pontoon.checks.convex (the engine of the independent end-state checks) on hand-solved QPs:
Clarabel's point is polished to the exact one (the active stop taken as an equality), also
when the active rows are dependent (the pivoted-QR subset of a mat's locked loops) and when the
least-squares multipliers of such rows pull (the bounded refit).  The problem, solved by hand:

    minimise 1/2 (x1^2 + x2^2) - x1 - x2   subject to   x1 + x2 = 1,   x1 <= 0.2

stationarity x - (1, 1) + y (1, 1) + z (1, 0) = 0 gives x = (0.2, 0.8), y = 0.2, z = 0.6.  The
polished point solves the KKT system directly, so its residuals are round-off of one operation
(below 1e-15); Clarabel's own stop at about 1e-14 (its tolerances, 1e-12)."""
from __future__ import annotations

import numpy as np
import pytest
import scipy.sparse as sp

from pontoon.checks import convex

pytest.importorskip("clarabel")

X, Y, Z = np.array([0.2, 0.8]), 0.2, 0.6


def _qp(C, d) -> convex.QP:
    return convex.QP(sp.csc_matrix(np.eye(2)), np.array([-1.0, -1.0]),
                     sp.csr_matrix(np.array([[1.0, 1.0]])), np.array([1.0]),
                     sp.csr_matrix(np.array(C, float)), np.array(d, float))


def _exact(sol: convex.QPSolution) -> None:
    assert sol.method == "clarabel+polish"
    np.testing.assert_allclose(sol.x, X, rtol=0, atol=1e-15)
    np.testing.assert_allclose(sol.y, [Y], rtol=0, atol=1e-15)
    assert (sol.z >= 0).all()
    assert sol.worst <= 1e-15, sol.kkt


def test_an_active_stop_is_polished_to_the_exact_point():
    sol = convex.solve(_qp([[1.0, 0.0]], [0.2]))
    _exact(sol)
    np.testing.assert_allclose(sol.z, [Z], rtol=0, atol=1e-15)


@pytest.mark.parametrize("C, d", [([[1.0, 0.0], [1.0, 0.0]], [0.2, 0.2]),       # the stop twice
                                  ([[1.0, 0.0], [2.0, 0.0]], [0.2, 0.4])],      # and scaled
                         ids=["repeated", "scaled"])
def test_dependent_active_stops_give_the_same_point_and_multipliers_that_sum_to_it(C, d):
    sol = convex.solve(_qp(C, d))
    _exact(sol)
    # z1 C1 + z2 C2 = 0.6 (1, 0): the multipliers split it, each >= 0
    assert np.array(C)[:, 0] @ sol.z == pytest.approx(Z, abs=1e-15)


def test_pulling_least_squares_multipliers_of_dependent_rows_are_refitted_with_their_signs():
    """x1 >= 0.2 and x1 <= 0.2 at once: the rows are dependent and the subset's multipliers would
    give the stop x1 >= 0.2 a pulling (negative) one; the bounded refit puts 0.6 on x1 <= 0.2."""
    sol = convex.solve(_qp([[-1.0, 0.0], [1.0, 0.0]], [-0.2, 0.2]))
    _exact(sol)
    np.testing.assert_allclose(sol.z, [0.0, Z], rtol=0, atol=1e-15)


def test_residuals_of_a_hand_made_wrong_point():
    qp = _qp([[1.0, 0.0]], [0.2])
    assert max(convex.residuals(qp, X, np.array([Y]), np.array([Z])).values()) <= 1e-15
    # x1 = 0.3 breaks the stop by 0.1, over the constraint scale: the larger row size of
    # |G||x| + |h| = 1.0 + 1 = 2 and |C||x| + |d| = 0.3 + 0.2
    r = convex.residuals(qp, np.array([0.3, 0.7]), np.array([Y]), np.array([Z]))
    assert r["primal"] == pytest.approx(0.1 / 2.0)
    # a pushing multiplier z = -0.6: dual 0.6 over the multiplier scale max(|y|, |z|, force / 1)
    # with the force scale max(|P x| 0.8, |q| 1, |G^T y| 0.2, |C^T z| 0.6) = 1; stationarity
    # P x + q + G^T y + C^T z = (0.2 - 1 + 0.2 - 0.6, 0.8 - 1 + 0.2) = (-1.2, 0)
    r = convex.residuals(qp, X, np.array([Y]), np.array([-Z]))
    assert r["dual"] == pytest.approx(0.6 / 1.0)
    assert r["stationarity"] == pytest.approx(1.2 / 1.0)


@pytest.mark.parametrize("relative_slack, z2, active", [(1.2e-7, 1e-9, False), (0.8e-7, 1e-9, True),
                                                       (0.8e-7, 0.0, False)])
def test_the_polish_takes_a_stop_as_active_within_1e_7_of_its_row_size(relative_slack, z2, active):
    """minimise 1/2 |x|^2 - x1 - x2 subject to x1 <= 0.2 and x2 <= 1 + s, polished from the point
    (0.2, 1) with positive multipliers on both stops (Clarabel's own points sit further inside,
    so the boundary is set here directly): a stop whose slack s is within 1e-7 of its row's size
    |C||x| + |d| (= 2 + s) and whose multiplier is positive is taken as an equality (x2 = 1 + s);
    one beyond, or one with a zero multiplier, is left out (x2 = 1)."""
    s = relative_slack * 2.0
    qp = convex.QP(sp.csc_matrix(np.eye(2)), np.array([-1.0, -1.0]), sp.csr_matrix((0, 2)),
                   np.zeros(0), sp.csr_matrix(np.eye(2)), np.array([0.2, 1.0 + s]))
    x, _, z = convex._polish(qp, np.array([0.2, 1.0]), np.array([0.8, z2]))
    assert x[0] == pytest.approx(0.2, abs=1e-15) and z[0] == pytest.approx(0.8, abs=1e-15)
    assert x[1] == pytest.approx(1.0 + s if active else 1.0, rel=0, abs=1e-15)


def test_residuals_scale_by_the_row_size_and_read_every_term():
    """convex.residuals with rows that are not of size 1 (the other tests' rows are, where the
    multiplier floor force / rows equals force * rows): P = diag(2, 1), q = (-1, -1),
    2 x1 + 2 x2 = 2, 4 x1 <= 0.8 (the session-7 degenerate-data sweep).  By hand:

    * x = (0.3, 0.7), y = 0.1, z = 0.05: P x = (0.6, 0.7), G^T y = (0.2, 0.2), C^T z = (0.2, 0);
      stationarity |(0, -0.1)| / force 1 = 0.1; constraint scale max(|G||x| + |h| = 4,
      |C||x| + |d| = 2) = 4; primal max(|2 - 2|, 1.2 - 0.8) / 4 = 0.1; the row scale 4, so the
      multiplier scale max(0.1, 0.05, 1 / 4) = 0.25; complementarity |0.05 (0.8 - 1.2)| /
      (0.25 * 4) = 0.02; dual 0.
    * z = -0.05: dual 0.05 / 0.25 = 0.2; stationarity |(-0.4, -0.1)| = 0.4.
    * y = 0.5: G^T y = (1, 1), force 1, stationarity |(0.8, 0.7)| = 0.8; multiplier scale 0.5,
      complementarity 0.02 / (0.5 * 4) = 0.01.
    * x = (0.2, 0.5): the equality's residual |1.4 - 2| = 0.6 over max(3.4, 1.6) = 3.4.
    * x = (1, 0): the stop's scale is the larger, |C||x| + |d| = 4.8: primal 3.2 / 4.8.
    """
    qp = convex.QP(sp.csc_matrix(np.diag([2.0, 1.0])), np.array([-1.0, -1.0]),
                   sp.csr_matrix(np.array([[2.0, 2.0]])), np.array([2.0]),
                   sp.csr_matrix(np.array([[4.0, 0.0]])), np.array([0.8]))
    x, y, z = np.array([0.3, 0.7]), np.array([0.1]), np.array([0.05])
    r = convex.residuals(qp, x, y, z)
    assert r == pytest.approx({"stationarity": 0.1, "primal": 0.1, "dual": 0.0,
                               "complementarity": 0.02}, rel=1e-12, abs=1e-15)
    r = convex.residuals(qp, x, y, -z)
    assert (r["dual"], r["stationarity"]) == pytest.approx((0.2, 0.4), rel=1e-12)
    r = convex.residuals(qp, x, np.array([0.5]), z)
    assert (r["stationarity"], r["complementarity"]) == pytest.approx((0.8, 0.01), rel=1e-12)
    assert convex.residuals(qp, np.array([0.2, 0.5]), y, z)["primal"] == pytest.approx(0.6 / 3.4)
    assert convex.residuals(qp, np.array([1.0, 0.0]), y, z)["primal"] == pytest.approx(3.2 / 4.8)


def _free_direction_qp(n: int) -> convex.QP:
    """minimise 1/2 sum_{i < n-1} x_i^2 - x_i: P = diag(1, ..., 1, 0), the last unknown free at
    no cost and nothing constrained.  Minimisers x_i = 1 (i < n - 1), x_{n-1} anything; the
    minimum-norm one has x_{n-1} = 0.  Its KKT matrix is P itself: singular."""
    P = sp.diags(np.r_[np.ones(n - 1), 0.0]).tocsc()
    return convex.QP(P, np.r_[-np.ones(n - 1), 0.0], sp.csr_matrix((0, n)), np.zeros(0),
                     sp.csr_matrix((0, n)), np.zeros(0))


def test_a_singular_kkt_system_is_polished_to_the_least_squares_point():
    """_polish: the KKT system singular and no active row to drop (the pivoted-QR subset is the
    same system): least squares gives the minimum-norm minimiser (1, 0) exactly."""
    import warnings
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")          # SuperLU: "Matrix is exactly singular"
        sol = convex.solve(_free_direction_qp(2))
    assert sol.method == "clarabel+polish"
    np.testing.assert_array_equal(sol.x, [1.0, 0.0])
    assert sol.worst == 0.0


def test_a_singular_kkt_system_of_more_than_4000_rows_is_left_to_clarabel():
    """_polish: beyond 4000 rows the dense fallbacks are not tried (their cost); the polish
    gives up and the answer is Clarabel's, which is the minimiser to its tolerance."""
    import warnings
    n = 4001
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        sol = convex.solve(_free_direction_qp(n))
    assert sol.method == "clarabel"
    np.testing.assert_allclose(sol.x[:n - 1], 1.0, rtol=0, atol=1e-8)
    assert sol.worst < 1e-10
