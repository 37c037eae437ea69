"""The path-assembled QP (pontoon.checks.qp) on the branches the fixed data never took (the
coverage map: executed by no mapped test): the SLSQP fallback when Clarabel cannot be imported,
SLSQP with equality rows (a rigid joint, the axis of a symmetric half), an unknown solver's
refusal, ``QPResult.check`` at its tolerance, and the KKT residuals of hand-solved one-variable
problems.  The end-state check's own refusals (pontoon.checks.end_state) are here too: a failed
check raises with its summary, and arrays of different shapes are infinitely far apart."""
from __future__ import annotations

import sys

import numpy as np
import pytest

from pontoon.checks.end_state import EndStateCheck, _rel
from pontoon.checks.qp import QPResult, kkt_residuals, solve_qp
from pontoon.formulations.rigid import RigidModules
from pontoon.model import Connection, Loads, Module, Structure, Water
from pontoon.path.loadpath import load_path

N = 5


def _chain(connections, half: bool = False) -> Structure:
    cf = [120.0, 0.0, 40.0, 0.0, 0.0 if half else 80.0]
    return Structure([Module(1.0, 0.8, 0.2, 0.05, EI=1000.0)] * N, connections,
                     Loads(N, centre_forces=cf), Water(1000.0, 9.81), symmetric_half=half)


#: a rigid joint (an equality row), a stop that locks under these loads and an elastic joint
MIXED = [Connection.rigid(), Connection.hinged_rigid(0.002), Connection.elastic(500.0),
         Connection.hinged()]


@pytest.mark.parametrize("half", [False, True], ids=["whole", "symmetric-half"])
def test_slsqp_with_equality_rows_ends_where_the_load_path_ends(half):
    model = RigidModules(_chain(MIXED, half))
    end = load_path(model).final
    qp = solve_qp(model, "slsqp").check(1e-6)
    assert qp.solver == "slsqp"
    w = end.vector[:N + 1]
    np.testing.assert_allclose(qp.w, w, rtol=0, atol=1e-5 * np.abs(w).max())
    # the joints' moments; on a half the axis row's multiplier is the force of w_n - w_(n-1) = 0,
    # not the axis moment (RigidModules.fields computes that one from the statics), so it is left out
    joints = slice(0, N) if half else slice(0, N + 1)
    np.testing.assert_allclose(qp.mu[joints], end.mu[joints], rtol=0,
                               atol=1e-5 * np.abs(end.mu).max())
    assert abs(qp.phi[1]) <= 1e-9 * np.abs(qp.phi).max()      # the rigid joint does not turn
    if half:
        assert abs(qp.phi[N]) <= 1e-9 * np.abs(qp.phi).max()  # nor the symmetry axis


def test_auto_takes_clarabel_when_it_imports_and_slsqp_when_it_does_not(monkeypatch):
    pytest.importorskip("clarabel")
    model = RigidModules(_chain(MIXED))
    assert solve_qp(model).solver == "clarabel"
    monkeypatch.setitem(sys.modules, "clarabel", None)      # import clarabel -> ImportError
    fallback = solve_qp(model).check(1e-6)
    assert fallback.solver == "slsqp"


def test_an_unknown_solver_is_refused_by_name():
    with pytest.raises(ValueError, match=r"^solver = 'osqp': must be 'auto', 'clarabel' or 'slsqp'$"):
        solve_qp(RigidModules(_chain(MIXED)), "osqp")


def test_check_passes_a_residual_equal_to_the_tolerance_and_fails_one_above_or_nan():
    ok = QPResult(np.zeros(1), np.zeros(1), np.zeros(1), "clarabel",
                  {"stationarity": 1e-7, "primal": 0.0})
    assert ok.check() is ok                                   # default tolerance 1e-7, <= passes
    above = QPResult(ok.w, ok.mu, ok.phi, "slsqp", {"stationarity": 1.01e-7, "primal": 0.0})
    with pytest.raises(ArithmeticError,
                       match=r"^QP answer of slsqp fails its KKT check: \{'stationarity': 1\.01e-07\} > 1e-07$"):
        above.check()
    nan = QPResult(ok.w, ok.mu, ok.phi, "clarabel", {"primal": float("nan")})
    with pytest.raises(ArithmeticError, match="primal"):
        nan.check(1.0)


def test_kkt_residuals_of_hand_solved_problems():
    # min 1/2 x^2 - x  s.t.  x <= 1/2: the stop is active, x = 1/2, multiplier 1/2
    P, q, A, b = np.array([[1.0]]), np.array([-1.0]), np.array([[1.0]]), np.array([0.5])
    exact = kkt_residuals(P, q, A, b, 0, np.array([0.5]), np.array([0.5]))
    assert exact == {"stationarity": 0.0, "primal": 0.0, "dual": 0.0, "complementarity": 0.0}
    # x = 0.6 violates the stop by 0.1, over the scale max(|b|, |A||x|) = 0.6
    over = kkt_residuals(P, q, A, b, 0, np.array([0.6]), np.array([0.4]))
    assert over["primal"] == pytest.approx(0.1 / 0.6)
    # grad + A^T y = (0.6 - 1) + 0.4 = 0; complementarity |0.4 * -0.1| / (1 * 0.6)
    assert over["stationarity"] == pytest.approx(0.0, abs=1e-15)
    assert over["complementarity"] == pytest.approx(0.04 / 0.6)
    # a pushing multiplier y = -0.25 on the row 2x <= 4 at x = 1.5 (inside): dual 0.25 over the
    # multiplier scale max(|y| = 0.25, force scale max(|q|, |P x|) = 1.5 over |A| = 2) = 0.75
    push = kkt_residuals(P, q, np.array([[2.0]]), np.array([4.0]), 0, np.array([1.5]),
                         np.array([-0.25]))
    assert push["dual"] == pytest.approx(0.25 / 0.75)
    assert push["stationarity"] == pytest.approx(0.0, abs=1e-15)
    b2 = np.array([2.0])
    # an equality row x = 0 (ne = 1) missed by 0.2: primal 0.2 / max(|b| = 0, |A||x| = 0.2) = 1,
    # and a multiplier of either sign is no dual violation on an equality
    eq = kkt_residuals(P, q, A, np.array([0.0]), 1, np.array([0.2]), np.array([-3.0]))
    assert eq["primal"] == pytest.approx(1.0)
    assert eq["dual"] == 0.0 and eq["complementarity"] == 0.0
    # stationarity over the force scale max(|q| = 1, |P x| = 3): grad 2 + y 1 = 3 -> 1
    assert kkt_residuals(P, q, A, b2, 0, np.array([3.0]), np.array([1.0]))["stationarity"] == \
        pytest.approx(3.0 / 3.0)


def test_a_failed_end_state_check_raises_its_summary_and_a_passed_one_returns_itself():
    good = EndStateCheck({"heave": 1e-7}, {"primal": 0.0}, 1e-7)
    assert good.ok and good.raise_if_failed() is good
    bad = EndStateCheck({"heave": 2e-7, "pitch": 0.0}, {"primal": 1e-9}, 1e-7)
    assert not bad.ok and bad.worst == ("heave", 2e-7)
    with pytest.raises(ArithmeticError) as err:
        bad.raise_if_failed()
    assert str(err.value) == ("end-state check FAILED (tolerance 1e-07; worst heave 2.00e-07): "
                              "heave 2.0e-07, pitch 0.0e+00, kkt primal 1.0e-09")
    assert not EndStateCheck({"heave": 0.0}, {"dual": 1.5e-7}, 1e-7).ok     # a KKT residual alone


def test_arrays_of_different_shapes_are_infinitely_far_apart():
    assert _rel(np.zeros(3), np.zeros(4), 1.0) == float("inf")
    assert _rel(np.array([1.0, 2.0]), np.array([1.0, 2.5]), 2.0) == pytest.approx(0.25)
    assert _rel(np.zeros(2), np.zeros(2), 0.0) == 0.0               # 0 / floor, not 0 / 0


@pytest.mark.parametrize("solver", ["clarabel", "slsqp"])
def test_a_finite_stop_holds_when_the_joint_s_other_stop_is_infinite(solver):
    """The module docstring: -lock_negative <= phi_j <= lock_positive for every hinged-rigid
    joint, an infinite stop being no constraint.  Found by this test: a joint with one infinite
    stop lost its finite one as well (joint 1 turned to -0.159 past its stop -0.004).  Five
    unequal modules, stops (inf, 0.004), (0.003, inf), (0.002, 0.002), (inf, inf): the QP ends
    where the load path ends (joints 1-3 locked at -0.004, +0.003, +0.002; joint 4 free past
    0.02), with the path's moments, and the independent chain QP's (pontoon.checks.qp_chain)."""
    from pontoon.checks import qp_chain
    mods = [Module(0.6 + 0.1 * i, 0.28, 0.2, 0.03) for i in range(N)]
    cons = [Connection.hinged_rigid(np.inf, 0.004), Connection.hinged_rigid(0.003, np.inf),
            Connection.hinged_rigid(0.002), Connection.hinged_rigid(np.inf, np.inf)]
    s = Structure(mods, cons, Loads(N, centre_forces=[50, -30, 80, 10, -60]), Water(1000.0, 9.81))
    model = RigidModules(s)
    end = load_path(model).final
    np.testing.assert_array_equal(end.states, [0, -1, 1, 1, 0, 0])
    qp = solve_qp(model, solver).check(1e-6)
    tol = 1e-6 if solver == "slsqp" else 1e-9
    np.testing.assert_allclose(qp.phi[1:4], [-0.004, 0.003, 0.002], rtol=tol)
    assert qp.phi[4] > 0.02
    np.testing.assert_allclose(qp.phi, end.phi, rtol=0, atol=tol * 0.025)
    np.testing.assert_allclose(qp.w, end.vector[:N + 1], rtol=0,
                               atol=tol * np.abs(end.vector[:N + 1]).max())
    ind = qp_chain.end_state(s)
    scale = np.abs(ind.moment).max()
    np.testing.assert_allclose(qp.mu[:N], ind.moment[:N], rtol=0, atol=1e3 * tol * scale)
    np.testing.assert_allclose(qp.mu[:N], end.mu[:N], rtol=0, atol=1e3 * tol * scale)
    assert qp.mu[1] < 0 < qp.mu[2] and qp.mu[3] > 0


@pytest.mark.parametrize("side", ["upper", "lower"])
def test_a_chain_whose_only_constraints_are_stops_on_one_side_ends_where_the_path_ends(side):
    """Every joint hinged rigid with one finite stop (0.002 on the ``side``, the other
    infinite), no rigid joint: the QP's only rows are those stops, and it ends where the load
    path ends, with some joint at its stop."""
    up, lo = (0.002, np.inf) if side == "upper" else (np.inf, 0.002)
    cf = [120.0, -60.0, 40.0, 90.0, -30.0] if side == "upper" else [-40.0, 110.0, 0.0, 130.0, 20.0]
    s = Structure([Module(0.8 + 0.15 * i, 0.5, 0.2, 0.05) for i in range(N)],
                  [Connection.hinged_rigid(up, lo)] * (N - 1), Loads(N, centre_forces=cf),
                  Water(1000.0, 9.81))
    model = RigidModules(s)
    end = load_path(model).final
    assert (end.states != 0).any()
    qp = solve_qp(model).check(1e-8)
    np.testing.assert_allclose(qp.w, end.vector[:N + 1], rtol=0,
                               atol=1e-9 * np.abs(end.vector[:N + 1]).max())
    np.testing.assert_allclose(qp.phi, end.phi, rtol=0, atol=1e-9 * 0.002)
