"""The independently assembled end-state QP (pontoon.checks.qp_chain, check_end_state) equals the
load path's end state and the path-assembled QP, and it catches an assembly error planted on
either side, which the path-assembled QP (pontoon.checks.qp) does not (issue 15: with B doubled
it still agreed with the path in 50 of 50 cases)."""
from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings

from pontoon.checks import convex, qp_chain
from pontoon.checks.end_state import check_end_state
from pontoon.checks.qp import solve_qp
from pontoon.formulations import rigid
from pontoon.model import Connection, Loads, Module, Structure, Water
from pontoon.solver import solve
from tests.test_pontoon_properties import EXAMPLES, chains, halves

pytest.importorskip("clarabel")

#: path and QP agree to round-off (measured: worst 4e-14 over 60 random chains and halves); the
#: planted errors below change values by 1e-3 .. 1 relative
TOL = 1e-8


def _random_cases(count: int, seed: int = 15, half_every: int = 3) -> list[Structure]:
    """Seeded chains of 2..9 modules, every connection kind, loads of every kind, gaps 0 and 0.05,
    every third one a symmetric half."""
    rng = np.random.default_rng(seed)
    out = []
    for case in range(count):
        n = int(rng.integers(2, 10))
        mods = []
        for _ in range(n):
            L = rng.uniform(0.5, 3.0)
            d = rng.uniform(0.05, 0.2) * L
            mods.append(Module(L, rng.uniform(0.2, 1.5), d * rng.uniform(1.0, 2.5), d))
        kinds = [Connection.hinged(), Connection.elastic(rng.uniform(10, 1e5)), Connection.rigid(),
                 Connection.hinged_rigid(rng.uniform(1e-4, 2e-2), rng.uniform(1e-4, 2e-2))]
        cons = [kinds[int(rng.integers(4))] for _ in range(n - 1)]
        half = case % half_every == 0
        jf, jm, cm = rng.uniform(-20, 20, n + 1), rng.uniform(-5, 5, n + 1), rng.uniform(-5, 5, n)
        if half:
            jf[-1] = jm[-1] = jm[-2] = cm[-1] = 0.0
        loads = Loads(n, jf, jm, rng.uniform(-100, 100, n) + 50, cm, rng.uniform(-20, 20, n))
        out.append(Structure(mods, cons, loads, Water(1000.0, 9.81), [0.0, 0.05][case % 2],
                             symmetric_half=half))
    return out


CASES = _random_cases(50)


@settings(max_examples=EXAMPLES)
@given(s=chains(n_max=12))
def test_load_path_end_state_equals_the_independent_qp(s):
    check = check_end_state(s, solve(s, "rigid-modules"), tol=TOL)
    assert check.ok, check.summary()


@settings(max_examples=EXAMPLES)
@given(h=halves())
def test_symmetric_half_end_state_equals_the_independent_qp(h):
    check = check_end_state(h, solve(h, "rigid-modules"), tol=TOL)
    assert check.ok, check.summary()


def test_the_two_qp_assemblies_agree():
    """The path-assembled QP (hinge displacements w, pontoon.checks.qp) and the independent one
    (module heave and pitch) have the same minimiser and the same joint moments."""
    for s in CASES[:20]:
        if s.symmetric_half:
            continue
        ind = qp_chain.end_state(s)
        old = solve_qp(rigid.RigidModules(s)).check(1e-8)
        arm = (s.lengths + s.gap) / 2
        w = np.concatenate([[ind.heave[0] - arm[0] * ind.pitch[0]], ind.heave + arm * ind.pitch])
        np.testing.assert_allclose(w, old.w, rtol=0, atol=1e-9 * np.abs(old.w).max())
        moments = max(np.abs(old.mu).max(), np.abs(ind.hinge_force).max() * arm.max())
        np.testing.assert_allclose(ind.moment, old.mu, rtol=0, atol=1e-8 * moments)


def test_fifty_seeded_cases_pass():
    worst = max(check_end_state(s, solve(s, "rigid-modules"), tol=TOL).worst[1] for s in CASES)
    assert worst <= TOL


def _doubled_pitch_stiffness(monkeypatch):
    """Plant an error in the load path's assembly: RigidModules with every pitch stiffness B doubled."""
    original = rigid.RigidModules.__init__

    def init(self, structure):
        original(self, structure)
        self.B = 2 * self.B
        self._assemble()
    monkeypatch.setattr(rigid.RigidModules, "__init__", init)


def test_doubled_pitch_stiffness_in_the_path_is_caught(monkeypatch):
    _doubled_pitch_stiffness(monkeypatch)
    caught = sum(not check_end_state(s, solve(s, "rigid-modules"), tol=TOL).ok for s in CASES)
    assert caught == len(CASES)


def test_doubled_pitch_stiffness_is_not_caught_by_the_path_assembled_qp(monkeypatch):
    """Why the independent assembly exists: the QP that reuses RigidModules' arrays shares the
    planted error and still equals the path (issue 15's measurement, 50 of 50)."""
    _doubled_pitch_stiffness(monkeypatch)
    agree = 0
    for s in CASES:
        if s.symmetric_half:
            continue
        qp = solve_qp(rigid.RigidModules(s)).check(1e-8)
        f = solve(s, "rigid-modules").final
        agree += bool(np.abs(qp.w - f.displacement).max() <= 1e-7 * np.abs(f.displacement).max())
    assert agree == sum(not s.symmetric_half for s in CASES)


def test_doubled_joint_forces_in_the_path_are_caught(monkeypatch):
    original = rigid.RigidModules.__init__

    def init(self, structure):
        original(self, structure)
        self.P = 2 * self.P
        self._assemble()
    monkeypatch.setattr(rigid.RigidModules, "__init__", init)
    caught = sum(not check_end_state(s, solve(s, "rigid-modules"), tol=TOL).ok for s in CASES)
    assert caught == len(CASES)


def test_a_wrong_arm_in_the_independent_qp_is_caught(monkeypatch):
    """Plant an error on the other side: the QP's hinge arm (L + gap)/2 taken as L/2 + gap."""
    original = qp_chain._module_data

    def wrong(s):
        A, B, arm, F, M = original(s)
        return A, B, arm + s.gap / 2 + 1e-3 * arm, F, M
    monkeypatch.setattr(qp_chain, "_module_data", wrong)
    caught = sum(not check_end_state(s, solve(s, "rigid-modules"), tol=TOL).ok for s in CASES)
    assert caught == len(CASES)


def test_a_lost_joint_moment_share_in_the_independent_qp_is_caught(monkeypatch):
    """The QP gives all of each interior joint moment to the left module instead of half each."""
    original = qp_chain._module_data

    def wrong(s):
        A, B, arm, F, M = original(s)
        jm = s.loads.joint_moments
        M = M.copy()
        M[:-1] += jm[1:s.n] / 2
        M[1:] -= jm[1:s.n] / 2
        return A, B, arm, F, M
    monkeypatch.setattr(qp_chain, "_module_data", wrong)
    caught = sum(not check_end_state(s, solve(s, "rigid-modules"), tol=TOL).ok for s in CASES)
    # a joint moment between two modules that a rigid joint holds together moves nothing
    assert caught >= 0.9 * len(CASES)


def test_kkt_residuals_expose_a_point_that_is_not_the_minimiser():
    s = CASES[1]
    prob = qp_chain.assemble(s)
    sol = convex.solve(prob.qp)
    assert sol.worst <= 1e-10
    x = sol.x.copy()
    x[0] *= 1.001
    assert convex.residuals(prob.qp, x, sol.y, sol.z)["stationarity"] > 1e-5


def test_check_end_state_refuses_the_beam_formulation():
    m = Module(1.0, 1.0, 0.2, 0.1, EI=1e4)
    s = Structure([m] * 3, [Connection.hinged()] * 2, Loads(3, centre_forces=[1.0, 2.0, 3.0]))
    with pytest.raises(ValueError, match="rigid-module formulation only"):
        check_end_state(s, solve(s, "beams"))


def test_infinite_stops_are_dropped_and_each_finite_stop_holds_its_own_side():
    """qp_chain.assemble: a hinged-rigid joint's infinite stop is no constraint (the module
    docstring); its finite stop is, on its own side.  Five unequal modules, joints with stops
    (inf, 0.004), (0.003, inf), (0.002, 0.002) and (inf, inf): the path locks joint 1 at -0.004,
    joint 2 at +0.003 and joint 3 at +0.002, and joint 4 turns freely past every finite stop
    (0.025); the independent QP gives the same rotations and moments, and its constraint rows
    are the four finite stops."""
    n = 5
    mods = [Module(0.6 + 0.1 * i, 0.28, 0.2, 0.03) for i in range(n)]
    cons = [Connection.hinged_rigid(np.inf, 0.004), Connection.hinged_rigid(0.003, np.inf),
            Connection.hinged_rigid(0.002), Connection.hinged_rigid(np.inf, np.inf)]
    s = Structure(mods, cons, Loads(n, centre_forces=[50, -30, 80, 10, -60]), Water(1000.0, 9.81))
    prob = qp_chain.assemble(s)
    assert prob.in_rows == [("lower", 1), ("upper", 2), ("upper", 3), ("lower", 3)]
    np.testing.assert_array_equal(prob.qp.d, [0.004, 0.003, 0.002, 0.002])
    got = qp_chain.end_state(s)
    np.testing.assert_allclose(got.rotation[1:4], [-0.004, 0.003, 0.002], rtol=1e-9)
    assert got.rotation[4] > 0.02
    res = solve(s, "rigid-modules")
    np.testing.assert_array_equal(res.final.states, [0, -1, 1, 1, 0, 0])
    check = check_end_state(s, res, tol=TOL)
    assert check.ok, check.summary()
