"""The mat's independently assembled end-state QP (pontoon.checks.mat_end_state, through
check_end_state) against the mat load path (pontoon.formulations.rigid_mat), and a planted error
on either side caught; a one-row mat's QP equals the chain's QP (pontoon.checks.qp_chain), two
assemblies that share no code but the convex engine."""
from __future__ import annotations

import numpy as np
import pytest

from pontoon.checks import mat_end_state, qp_chain
from pontoon.errors import CyclingError
from pontoon.checks.end_state import check_end_state
from pontoon.formulations import rigid_mat
from pontoon.model import Connection, Loads, Module, Structure, Water
from pontoon.model.mat import Mat, MatConnection
from pontoon.model.mat_loads import MatLoads
from pontoon.solver import solve

pytest.importorskip("clarabel")

TOL = 1e-8


def _cases() -> list[Mat]:
    """Seeded mats: hinged-rigid both ways (locked loops), mixed kinds, one row, point loads."""
    rng = np.random.default_rng(10)
    out = []
    kinds = [MatConnection("hinged"), MatConnection("rigid"),
             MatConnection("elastic", stiffness=3e4, twist_stiffness=1e4),
             MatConnection("hinged-rigid", lock_positive=4e-3, lock_negative=3e-3,
                           twist_lock_positive=5e-3, twist_lock_negative=5e-3)]
    for case in range(8):
        R, C = int(rng.integers(1, 4)), int(rng.integers(2, 5))
        n = R * C
        module = Module(rng.uniform(1.0, 3.0), rng.uniform(0.8, 2.0), 0.6, 0.3)
        k = 3
        loads = MatLoads(n, force=rng.uniform(-2e3, 6e3, n), pitch_moment=rng.uniform(-500, 500, n),
                         roll_moment=rng.uniform(-500, 500, n), pressure=rng.uniform(-100, 100, n),
                         point_module=rng.integers(0, n, k),
                         point_x=rng.uniform(-0.4, 0.4, k) * module.length,
                         point_y=rng.uniform(-0.4, 0.4, k) * module.breadth,
                         point_force=rng.uniform(1e3, 2e4, k))
        row, col = kinds[3] if case < 4 else kinds[case % 4], kinds[(case + 1) % 4]
        out.append(Mat.grid(R, C, module, row, col, loads=loads, water=Water(1000.0, 9.81),
                            gap=[0.0, 0.05][case % 2]))
    return out


CASES = _cases()


def test_mat_load_path_end_states_equal_the_independent_qp():
    for mat in CASES:
        check = check_end_state(mat, solve(mat), tol=TOL)
        assert check.ok, check.summary()


def test_one_row_mat_qp_equals_the_chain_qp():
    """A 1 x 5 mat of hinged-rigid connectors and the 5-module chain with the same loads: the two
    QPs (mat: module heave, pitch, roll and edge-middle points; chain: heave, pitch and hinges at
    the mid-gap arms) give the same heave and pitch."""
    m = Module(2.0, 1.2, 0.6, 0.3)
    f = np.array([1e3, 4e3, -5e2, 2e3, 3e3])
    mat = Mat.grid(1, 5, m, MatConnection("hinged-rigid", lock_positive=2e-3, lock_negative=1e-3,
                                           twist_lock_positive=2e-3, twist_lock_negative=2e-3),
                   loads=MatLoads(5, force=f), water=Water(1000.0, 9.81), gap=0.05)
    chain = Structure([m] * 5, [Connection.hinged_rigid(2e-3, 1e-3)] * 4,
                      Loads(5, centre_forces=f), Water(1000.0, 9.81), 0.05)
    a, b = mat_end_state.end_state(mat), qp_chain.end_state(chain)
    assert np.abs(b.rotation).max() >= 1e-3 - 1e-12        # a stop is reached
    np.testing.assert_allclose(a.heave, b.heave, rtol=0, atol=1e-9 * np.abs(b.heave).max())
    np.testing.assert_allclose(a.pitch, b.pitch, rtol=0, atol=1e-9 * np.abs(b.heave).max())
    np.testing.assert_allclose(a.roll, 0.0, atol=1e-12)


def test_doubled_pitch_stiffness_in_the_mat_path_is_caught(monkeypatch):
    original = rigid_mat.RigidMat.__init__

    def init(self, mat):
        original(self, mat)
        self.kdiag = self.kdiag.copy()
        self.kdiag[1::3] *= 1.05                   # B of every module, 5 % too stiff
    monkeypatch.setattr(rigid_mat.RigidMat, "__init__", init)
    caught = 0
    for mat in CASES:
        try:
            caught += not check_end_state(mat, solve(mat), tol=TOL).ok
        except CyclingError:       # the path's own statics disagree with it: also a failure
            caught += 1
    assert caught == len(CASES)


def test_a_wrong_edge_point_in_the_mat_qp_is_caught(monkeypatch):
    """The QP's connector points moved 1 mm further out along the normal (an arm of
    (L + L1)/2 + 1e-3 instead of (L + L1)/2)."""
    original = mat_end_state._edge_geometry

    def wrong(mat):
        x, y, px, py, n, t = original(mat)
        return x, y, px + 1e-3 * n[0], py + 1e-3 * n[1], n, t
    monkeypatch.setattr(mat_end_state, "_edge_geometry", wrong)
    caught = [not check_end_state(mat, solve(mat), tol=TOL).ok for mat in CASES]
    assert all(caught)


def test_one_row_mat_of_unequal_modules_qp_equals_the_chain_qp():
    """The same comparison with modules of unequal length, height and draft (a mat built from its
    arrays; the grid above has identical modules, where an edge middle measured from the wrong
    module, or its half length taken from the wrong one, is the same point; session-7
    degenerate-data sweep): lengths 2.0, 1.2, 3.0, 1.6, drafts 0.3, 0.25, 0.35, 0.3, a gap 0.05,
    forces of both signs and a point load off centre.  The chain QP (pontoon.checks.qp_chain)
    assembles the same energy from the chain's arms; the two must give the same heave and pitch."""
    from pontoon.model.mat import COLUMN, ROW, Edges  # noqa: F401
    L = np.array([2.0, 1.2, 3.0, 1.6])
    d = np.array([0.3, 0.25, 0.35, 0.3])
    D = np.array([0.6, 0.5, 0.7, 0.65])
    b = np.full(4, 1.2)
    con = MatConnection("hinged-rigid", lock_positive=2e-3, lock_negative=1e-3,
                        twist_lock_positive=2e-3, twist_lock_negative=2e-3)
    f = np.array([1e3, 4e3, -5e2, 2e3])
    water = Water(1000.0, 9.81)
    mat = Mat(np.zeros(4, int), np.arange(4), L, b, D, d,
              Edges.from_list([(k, k + 1, ROW, con) for k in range(3)]),
              MatLoads(4, force=f, point_module=np.array([2]), point_x=np.array([0.9]),
                       point_y=np.array([0.0]), point_force=np.array([3e3])), water, 0.05)
    # the point load: 3e3 at 0.9 right of module 3's centre = a centre force and a moment 2700
    chain = Structure([Module(*m) for m in zip(L, b, D, d)], [Connection.hinged_rigid(2e-3, 1e-3)] * 3,
                      Loads(4, centre_forces=f + [0, 0, 3e3, 0], centre_moments=[0, 0, 2.7e3, 0]),
                      water, 0.05)
    a, c = mat_end_state.end_state(mat), qp_chain.end_state(chain)
    assert np.abs(c.rotation).max() >= 1e-3 - 1e-12        # a stop is reached
    np.testing.assert_allclose(a.heave, c.heave, rtol=0, atol=1e-9 * np.abs(c.heave).max())
    np.testing.assert_allclose(a.pitch, c.pitch, rtol=0, atol=1e-9 * np.abs(c.heave).max())
    np.testing.assert_allclose(a.roll, 0.0, atol=1e-12)


def test_a_mat_with_one_infinite_stop_per_rotation_is_certified_by_its_finite_stops():
    """mat_end_state: an infinite stop is no constraint, the other stop of the rotation is
    (the module docstring: -lock_negative <= r <= lock_positive).  Found by this test: the
    infinite bound was a row of the QP, whose slack inf times a zero multiplier made the
    complementarity residual NaN, and check_end_state failed a valid end state.  A 2 x 3 mat
    whose connectors stop bending only at -0.002 and twist only at +0.003: the path locks
    bending slots at - and twist slots at + (never the other way), the QP's rows are the finite
    stops only, its stop multipliers have the sign of the stop wherever the path is locked, and
    the check passes."""
    n = 6
    c = MatConnection("hinged-rigid", lock_positive=np.inf, lock_negative=0.002,
                      twist_lock_positive=0.003, twist_lock_negative=np.inf)
    mat = Mat.grid(2, 3, Module(2.0, 1.5, 0.6, 0.3), c, c,
                   loads=MatLoads(n, force=np.array([3e4, -5e4, 3e4, 2e4, -4e4, 1e4]),
                                  roll_moment=np.array([2e3, -1e3, 0, 3e3, 0, -2e3])),
                   water=Water(1000, 9.81), gap=0.05)
    res = solve(mat, "rigid-modules")
    states = np.asarray(res.final.states)
    bending, twist = states[0::2], states[1::2]
    assert set(bending) <= {-1, 0} and set(twist) <= {0, 1}
    assert (bending == -1).sum() >= 2 and (twist == 1).sum() >= 2
    qp = mat_end_state.assemble(mat)
    assert qp.C.shape[0] == 2 * mat.edges.size and np.isfinite(qp.d).all()
    end = mat_end_state.end_state(mat)
    mult = end.stop_multipliers
    scale = np.abs(mult).max()
    assert (mult[0::2][bending == -1] < -1e-6 * scale).all()
    assert (mult[1::2][twist == 1] > 1e-6 * scale).all()
    assert (np.abs(mult[states == 0]) <= 1e-9 * scale).all()
    check = check_end_state(mat, res, tol=TOL)
    assert check.ok, check.summary()


def test_a_row_mat_s_stop_multipliers_with_infinite_stops_are_those_with_stops_never_reached():
    """The same 1 x 4 mat (no loop: its multipliers are unique) with the stops that are never
    reached infinite or 10 rad: the same end state and the same stop multipliers slot by slot
    (mat_end_state.end_state maps each block of rows back to its slots)."""
    def mat(never):
        c = MatConnection("hinged-rigid", lock_positive=never, lock_negative=0.002,
                          twist_lock_positive=0.003, twist_lock_negative=never)
        return Mat.grid(1, 4, Module(2.0, 1.5, 0.6, 0.3), c, c,
                        loads=MatLoads(4, force=np.array([3e4, -5e4, -4e4, 3e4]),
                                       roll_moment=np.array([2e3, -1e3, -3e3, 3e3])),
                        water=Water(1000, 9.81), gap=0.05)
    inf, big = mat_end_state.end_state(mat(np.inf)), mat_end_state.end_state(mat(10.0))
    scale = np.abs(big.stop_multipliers).max()
    assert (np.abs(big.stop_multipliers[0::2]) > 1e-6 * scale).sum() >= 2     # bending, at -
    assert (np.abs(big.stop_multipliers[1::2]) > 1e-6 * scale).sum() >= 2     # twist, at +
    np.testing.assert_allclose(inf.stop_multipliers, big.stop_multipliers, rtol=0,
                               atol=1e-9 * scale)
    for name in ("heave", "pitch", "roll"):
        a, b = getattr(inf, name), getattr(big, name)
        np.testing.assert_allclose(a, b, rtol=0, atol=1e-10 * np.abs(b).max())
