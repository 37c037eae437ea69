"""Unlocks inside locked loops decided by the displacements' rates (issue 10;
pontoon.formulations.mat_rates): a locked slot whose moment statics does not fix stays locked
while some multiplier set in equilibrium with the displacements pushes at every stop, and is
released only when none does.  Checked against the independent QP (pontoon.checks.mat_end_state)
along the load path, not only at its end.

The mats are tests/test_mat_loadpath.py's 3 x 4 hinged-rigid mats under proportional loads of
both signs (``_mixed_loads_case``): their paths lock around closed loops and unlock inside them.
"""
from __future__ import annotations

import dataclasses

import numpy as np
import pytest
import scipy.sparse as sp

from pontoon.checks.mat_end_state import end_state
from pontoon.formulations import rigid_mat
from pontoon.formulations.mat_rates import admissible_rates
from pontoon.model.mat import BENDING, ROW, Mat
from pontoon.solver import solve
from test_mat_loadpath import (_mixed_loads_case, assert_at_stops_with_moments_that_push,
                               assert_equals_qp)

pytest.importorskip("clarabel")

#: the path and the QP between events: both exact (the path's state at the middle of a step
#: equals a new path to that load to 1e-15; the QP's polished point to 4e-13 measured, since its
#: polish solves with an independent subset of the active rows where locked loops make them
#: dependent; before that, Clarabel's unpolished points there were 5e-7 off).  The rule this
#: file guards against (unlocks on the minimum-norm moment) missed by 4e-3 to 7e-3 along the
#: path of case 11.
ALONG = 1e-9


def _scaled(mat: Mat, factor: float) -> Mat:
    return dataclasses.replace(mat, loads=mat.loads.scaled(factor))


def along_path_errors(mat: Mat, result) -> list[tuple[float, float]]:
    """(load factor, heave difference relative to max|heave|) at the middle of every load step
    against the QP of the mat under that load; asserts the QP's KKT residuals <= 1e-9."""
    out = []
    lf0, h0 = 0.0, np.zeros(mat.n)
    for s in result.steps:
        lf, h = (lf0 + s.load_factor) / 2, (h0 + s.heave) / 2
        qp = end_state(_scaled(mat, lf))
        assert max(qp.kkt.values()) <= 1e-9, (lf, qp.kkt)
        out.append((lf, float(np.abs(h - qp.heave).max()) / max(float(np.abs(h).max()), 1e-300)))
        lf0, h0 = s.load_factor, s.heave
    return out


def assert_along_path_equals_qp(mat: Mat, result) -> None:
    worst = max(along_path_errors(mat, result), key=lambda p: p[1])
    assert worst[1] <= ALONG, worst


def test_locked_slot_kept_while_its_minimum_norm_moment_pulls():
    """Case 0: slot 16 (connector 9's bending) locks at load factor 0.00674 inside a locked loop;
    at the next events its minimum-norm moment pulls (< 0 at the + stop), but an admissible set
    pushes, so it stays locked, as the QP confirms: under those loads its rotation sits at the stop."""
    mat = _mixed_loads_case(0)
    result = solve(mat)
    pulls = [(k, j) for k, s in enumerate(result.steps[:-1])
             for j in np.flatnonzero((s.states != 0) & ~s.determined
                                     & (s.states * s.moment < -1e-6 * np.abs(s.moment).max()))
             if result.steps[k + 1].states[j] == s.states[j]]
    assert pulls, "no locked slot with a pulling minimum-norm moment: the case lost its point"
    up = mat.edges.lock_positive.ravel()
    lo = mat.edges.lock_negative.ravel()
    for k, j in pulls[:3]:
        a, b = result.steps[k], result.steps[k + 1]
        qp = end_state(_scaled(mat, (a.load_factor + b.load_factor) / 2))
        e = j // 2
        rot = qp.pitch if (mat.edges.direction[e] == ROW) == (j % 2 == BENDING) else qp.roll
        r = rot[mat.edges.a[e]] - rot[mat.edges.b[e]]
        stop = up[j] if a.states[j] > 0 else -lo[j]
        assert abs(r - stop) <= 1e-7 * abs(stop), (k, j, r, stop)
    assert_along_path_equals_qp(mat, result)
    assert_equals_qp(mat, result)


def test_slot_in_a_locked_loop_unlocks_when_no_admissible_moments_remain():
    """Case 3: slots 17 and 27 unlock at load factor 0.0222 with moments that statics does not
    fix; after the event they turn off their stops (inward), in the path and in the QP."""
    mat = _mixed_loads_case(3)
    result = solve(mat)
    up = mat.edges.lock_positive.ravel()
    lo = mat.edges.lock_negative.ravel()
    unlocks = []
    for ev in result.events:
        if not ev.change.startswith("unlock"):
            continue
        k = max(i for i, s in enumerate(result.steps) if s.load_factor < ev.load_factor)
        if not result.steps[k].determined[ev.joint]:
            unlocks.append((ev, k + 1))
    assert len(unlocks) >= 2
    for ev, k in unlocks:
        after = result.steps[k + 1]          # the end of the step that follows the unlock
        j = ev.joint
        stop = up[j] if ev.change.endswith("+") else -lo[j]
        assert after.states[j] == 0
        assert abs(after.rotation[j]) < abs(stop) * (1 - 1e-6), (ev, after.rotation[j], stop)
    assert_along_path_equals_qp(mat, result)
    assert_equals_qp(mat, result)


def test_rates_rule_reaches_the_qp_along_the_path_of_case_11():
    """Case 11: the earlier rule (an unlock decided on the minimum-norm moment, then a stop
    'held' where the minimum-norm rates admitted no consistent state) ended 5e-3 off the QP; the
    admissible-rates rule follows the QP along the whole path and ends on it."""
    mat = _mixed_loads_case(11)
    result = solve(mat)
    assert_along_path_equals_qp(mat, result)
    assert_at_stops_with_moments_that_push(mat, result)
    assert_equals_qp(mat, result)


def test_a_mat_locked_rigid_has_no_rotation_rates_and_does_not_cycle():
    """Case 8 locks every slot of some loops at load factor 0.047: the slots' rotation rates are
    then round-off (1e-16, a mat that turns as one body), which must not count as a released
    slot turning away from its stop (the path cycled at 0.0470374694 when it did)."""
    mat = _mixed_loads_case(8)
    result = solve(mat)
    assert result.final.load_factor == 1.0
    assert_equals_qp(mat, result)


def test_minimum_norm_rule_misses_the_qp_on_case_11(monkeypatch):
    """The planted error the two tests above catch: multiplier rates of the minimum-norm choice
    (RigidMat.solve) and no keep-first preference, i.e. the rule before this one.  The path then
    misses the QP along the way by more than 1e-3."""
    def minimum_norm(self, states, phi, mu):
        mode, comp = self.slots.modes(states)
        s = self.solve(mode, comp)
        u = np.stack([s.heave, s.pitch, s.roll], 1).ravel()
        return rigid_mat.Increment(s.rotation, s.moment, np.concatenate([u, s.shear]))
    monkeypatch.setattr(rigid_mat.RigidMat, "increment_for", minimum_norm)
    monkeypatch.delattr(rigid_mat.RigidMat, "keep_first")
    mat = _mixed_loads_case(11)
    result = solve(mat)
    assert max(e for _, e in along_path_errors(mat, result)) > 1e-3


def test_admissible_rates_of_two_equal_rows():
    """Two identical rows (a closed loop in miniature): multipliers l1 + l2 = r0 + t r1, both
    >= 0, carried (3, 1), rate r1 = -8: admissible exactly up to t = 4/8, both reaching 0 there
    is not needed, only their sum; the rates sum to r1 and keep both >= 0 up to t = 0.5."""
    G = sp.csr_matrix(np.array([[1.0, 0.0], [1.0, 0.0]]))
    nu0 = np.array([-8.0, 0.0])
    nu, t = admissible_rates(G, nu0, np.array([1, 1]), np.array([3.0, 1.0]), np.array([0, 1]))
    assert t == pytest.approx(0.5, abs=1e-14)
    assert nu.sum() == pytest.approx(-8.0, abs=1e-13)
    assert np.all(np.array([3.0, 1.0]) + 0.5 * nu >= -1e-13)
    # a rate that raises the sum: admissible to the end of the load (t capped at 1)
    nu, t = admissible_rates(G, np.array([2.0, 0.0]), np.array([1, 1]), np.array([0.0, 0.0]),
                             np.array([0, 1]))
    assert t == 1.0 and np.all(nu >= -1e-14) and nu.sum() == pytest.approx(2.0, abs=1e-13)
    # at zero with a falling sum: no admissible rate (t = 0); the rates still balance
    nu, t = admissible_rates(G, np.array([-1.0, 0.0]), np.array([1, 1]), np.array([0.0, 0.0]),
                             np.array([0, 1]))
    assert t == 0.0 and nu.sum() == pytest.approx(-1.0, abs=1e-13)


def _two_loops():
    """Two independent pairs of equal rows (G^T: l1 + l2 and l3 + l4 are fixed by statics, the
    split of each pair is not), all four stops pushing (sign +1)."""
    return sp.csr_matrix(np.array([[1.0, 0.0], [1.0, 0.0], [0.0, 1.0], [0.0, 1.0]]))


@pytest.mark.parametrize("scale,sign", [(1.0, 1), (1e3, 1), (1.0, -1)])
def test_the_rates_keep_the_multipliers_that_need_not_reach_zero_off_it(scale, sign):
    """``_spread`` (mat_rates' docstring): pair 1 carries (0.25, 0.25) at rate (-1, -1), so
    its sum 0.5 - 2 t reaches 0 at t_max = 0.25 (by hand) and both its rows end there; pair 2
    carries (1, 1) at rate sum -0.8, so its sum at t_max is 2 - 0.2 = 1.8.  LP 1 alone may
    give pair 2 any split of 1.8 (its vertex: (1.8, 0), a second slot at zero that no
    admissible set needs); of the solutions at t_max the one chosen keeps each row of pair 2
    as far from 0 as the multipliers' scale allows (each slack <= 1, their sum 1.8): both
    >= 0.8 of the scale.  Scaled by 1e3 and with every sign reversed (stops at -e-) the same."""
    lam = sign * scale * np.array([0.25, 0.25, 1.0, 1.0])
    nu0 = sign * scale * np.array([-1.0, -1.0, -0.4, -0.4])
    nu, t = admissible_rates(_two_loops(), nu0, sign * np.ones(4, int), lam, np.arange(4))
    assert t == pytest.approx(0.25, abs=1e-14)
    total = sign * (lam + t * nu) / scale
    assert total[:2] == pytest.approx([0.0, 0.0], abs=1e-12)
    assert total[2] + total[3] == pytest.approx(1.8, abs=1e-12)
    assert total[2] >= 0.8 - 1e-12 and total[3] >= 0.8 - 1e-12
    assert (_two_loops().T @ nu) == pytest.approx(_two_loops().T @ nu0, rel=1e-13)


def test_a_failed_linear_programme_is_a_singular_system_named_with_highs_message(monkeypatch):
    """Both programmes' failure (HiGHS status != 0) is a SingularSystemError with its message,
    not a result read from a missing point."""
    import types

    from pontoon.errors import SingularSystemError
    from pontoon.formulations import mat_rates

    real = mat_rates.linprog
    G = sp.csr_matrix(np.array([[1.0, 0.0], [1.0, 0.0]]))
    # carried (3, 1): LP 1 fails; carried (0, 0) at a falling sum: LP 1 solves (t = 0), LP 2 fails
    for lam, solved in (([3.0, 1.0], 0), ([0.0, 0.0], 1)):
        calls = []

        def failing(*args, **kwargs):
            calls.append(1)
            if len(calls) <= solved:
                return real(*args, **kwargs)
            return types.SimpleNamespace(status=2, message="The problem is infeasible.", x=None)
        monkeypatch.setattr(mat_rates, "linprog", failing)
        with pytest.raises(SingularSystemError) as info:
            admissible_rates(G, np.array([-8.0, 0.0]), np.array([1, 1]), np.array(lam),
                             np.array([0, 1]))
        assert str(info.value) == ("mat multiplier rates: linear programme failed (The problem "
                                   "is infeasible.)")
        assert len(calls) == solved + 1


def test_keep_first_names_the_locked_slots_whose_moment_statics_does_not_fix():
    """RigidMat.keep_first: a critical slot is first kept when it is locked (either stop) and
    its multiplier lies in the support of null(G^T), computed here by SVD (scipy's null_space)
    of the active constraint rows: a 2 x 2 mat of hinged-rigid connectors with every slot
    locked is a closed loop (12 rows, 3 redundant, all in the support); with slot 0 open, two
    redundancies remain and slots 0 and 6 are fixed by statics."""
    import scipy.linalg as la

    from pontoon.model import Module
    from pontoon.model.mat import MatConnection
    from pontoon.model.mat_loads import MatLoads
    c = MatConnection("hinged-rigid", lock_positive=0.01, lock_negative=0.01)
    model = rigid_mat.RigidMat(Mat.grid(2, 2, Module(2.0, 1.5, 0.6, 0.3), c, c,
                                        loads=MatLoads(4, force=np.full(4, 100.0))))
    for states in (np.ones(8, int), np.array([1, -1, 1, -1, -1, 1, 1, 1]),
                   np.array([0, 1, 1, 1, 1, 1, 1, 1])):
        mode, comp = model.slots.modes(states)
        G, _, active = model.constraints(mode, comp)
        N = la.null_space(G.toarray().T)
        rows = np.flatnonzero(np.abs(N).max(axis=1) > 1e-8)
        free = np.zeros(8, bool)
        free[active[rows[rows >= model.E] - model.E]] = True
        expected = (states != 0) & free
        assert model.keep_first(states, list(range(8))).tolist() == expected.tolist()
    assert expected.tolist() == [False, True, True, True, True, True, False, True]
    assert model.keep_first(np.ones(8, int), [3, 5]).tolist() == [True, True]
