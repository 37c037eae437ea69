"""The mats' fast load path (issue 11; pontoon.path.mat_fast: the Schur complement factorized
once and updated by a border, pontoon.formulations.schur_update) equals the full mat path
(pontoon.path.loadpath.load_path on RigidMat: a factorization per solve) event for event (slot,
change, load factor to 1e-10 relative) and in its states along the path and its end state (to
1e-10), and its end state is certified by the independent QP (pontoon.checks.end_state).

The border is kept narrow (``max_border`` 1 to 3 rows) in most cases so that a small mat
refactorizes many times, wide (48) in the others so that rows locked and unlocked since the
last factorization pile up in it."""
from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from pontoon.checks.end_state import check_end_state
from pontoon.formulations import schur_update
from pontoon.formulations.rigid_mat import RigidMat
from pontoon.model import Module, Water
from pontoon.model.mat import Mat, MatConnection
from pontoon.model.mat_loads import MatLoads
from pontoon.path.loadpath import load_path
from pontoon.path.mat_fast import KeptRigidMat, mat_fast_load_path
from pontoon.solver import solve
from mat_cases import mats
from test_mat_loadpath import _loops_case, _mixed_loads_case
from test_mat_symmetry import symmetrized

EXAMPLES = 8
#: events at the same load factor to this (relative), displacements and rotations to this of
#: their scale: the two paths solve the same systems, to round-off (measured: 5e-14 on
#: the 5 x 5 to 20 x 20 benchmark mats, 3.3e-11 in the load factors of the 40 x 40 one)
TOL = 1e-10


def both_paths(mat: Mat, max_border: int):
    full = load_path(RigidMat(mat))
    model = KeptRigidMat(mat, max_border)
    return full, mat_fast_load_path(model), model


def assert_same_path(mat: Mat, full, fast) -> None:
    assert [(e.joint, e.change) for e in fast.events] == [(e.joint, e.change) for e in full.events]
    lf = np.array([[a.load_factor, b.load_factor] for a, b in zip(full.events, fast.events)])
    if lf.size:
        assert np.all(np.abs(lf[:, 0] - lf[:, 1]) <= TOL * lf[:, 0]), np.abs(lf[:, 0] - lf[:, 1]).max()
    assert len(fast.steps) == len(full.steps)
    n3 = 3 * mat.n
    u = np.array([s.vector[:n3] for s in full.steps])
    z = max(float(np.abs(u[:, 0::3]).max(initial=0.0)), 1e-300)
    arm = float(RigidMat(mat).arms.max(initial=1.0))
    scale = np.tile([z, z / arm, z / arm], mat.n)
    for a, b in zip(full.steps, fast.steps):
        assert np.array_equal(a.states, b.states)
        assert abs(a.load_factor - b.load_factor) <= TOL * a.load_factor
        assert np.all(np.abs(a.vector[:n3] - b.vector[:n3]) <= TOL * scale)
        assert np.all(np.abs(a.phi - b.phi) <= TOL * z / arm)


@settings(max_examples=EXAMPLES, deadline=None)
@given(mat=mats(kinds=("hinged-rigid",), rows=(1, 4), columns=(1, 4)),
       max_border=st.sampled_from([1, 2, 3, 48]))
def test_fast_mat_path_equals_full_path_hinged_rigid(mat, max_border):
    full, fast, _ = both_paths(mat, max_border)
    assert_same_path(mat, full, fast)


@settings(max_examples=EXAMPLES, deadline=None)
@given(mat=mats(kinds=("hinged-rigid", "rigid", "elastic", "hinged"), rows=(2, 4),
                columns=(2, 4)),
       max_border=st.sampled_from([1, 3, 48]))
def test_fast_mat_path_equals_full_path_every_kind(mat, max_border):
    full, fast, _ = both_paths(mat, max_border)
    assert_same_path(mat, full, fast)


@settings(max_examples=EXAMPLES, deadline=None)
@given(mat=mats(kinds=("hinged-rigid",), rows=(2, 4), columns=(2, 4), symmetric_twist=True),
       which=st.sampled_from([(True, False), (False, True), (True, True)]),
       max_border=st.sampled_from([2, 48]))
def test_fast_mat_path_equals_full_path_on_symmetric_mats(mat, which, max_border):
    """Mirror-symmetric loads (either mirror, or both): symmetric slots reach their events at
    the same load factor (ties), which both paths must resolve alike."""
    sym = symmetrized(mat, *which)
    full, fast, _ = both_paths(sym, max_border)
    assert_same_path(sym, full, fast)


def _locks_rigid() -> Mat:
    """3 x 4 hinged-rigid mat with stops at 1e-6 and 2e-6 rad under forces and moments of both
    signs (numpy seed 2): slots lock and unlock (8 unlocks) until the mat is locked rigid,
    every slot locked or held by the locked loops around it (closed loops everywhere: the
    multipliers are indeterminate)."""
    rng = np.random.default_rng(2)
    f, m1, m2 = (rng.uniform(-1, 1, 12) * 4e4 for _ in range(3))
    c = MatConnection("hinged-rigid", lock_positive=1e-6, lock_negative=2e-6)
    return Mat.grid(3, 4, Module(2.0, 1.5, 0.6, 0.3), c, c,
                    loads=MatLoads(12, force=f, pitch_moment=m1, roll_moment=m2),
                    water=Water(1000, 9.81), gap=0.05)


@pytest.mark.parametrize("max_border", [1, 48])
def test_fast_mat_path_equals_full_path_on_a_mat_that_locks_rigid(max_border):
    mat = _locks_rigid()
    full, fast, _ = both_paths(mat, max_border)
    model = RigidMat(mat)
    mode, comp = model.slots.modes(full.final.states)
    assert not np.any(model.increment(mode, comp).phi), "the mat does not end locked rigid"
    assert sum(e.change.startswith("unlock") for e in full.events) >= 4
    assert_same_path(mat, full, fast)


@settings(max_examples=4, deadline=None)
@given(rows=st.integers(2, 4), columns=st.integers(2, 4), seed=st.integers(0, 2**16),
       max_border=st.sampled_from([1, 48]))
def test_fast_mat_path_equals_full_path_when_everything_locks(rows, columns, seed, max_border):
    """Stops of 1e-6 to 1e-5 rad under forces and moments of both signs: the slots lock in
    long clusters around closed loops (indeterminate moments, the rates LP on every solve) and
    unlock inside them, until the mat is locked rigid or nearly (the worst case for a kept
    factor: borders that add and release rows of loops)."""
    rng = np.random.default_rng(seed)
    n = rows * columns
    f, m1, m2 = rng.uniform(-1, 1, n) * 4e4, rng.uniform(-1, 1, n) * 4e3, rng.uniform(-1, 1, n) * 4e3
    c = MatConnection("hinged-rigid", lock_positive=float(rng.uniform(1e-6, 1e-5)),
                      lock_negative=float(rng.uniform(1e-6, 1e-5)))
    mat = Mat.grid(rows, columns, Module(2.0, 1.5, 0.6, 0.3), c, c,
                   loads=MatLoads(n, force=f, pitch_moment=m1, roll_moment=m2),
                   water=Water(1000, 9.81), gap=0.05)
    full, fast, _ = both_paths(mat, max_border)
    locked = np.count_nonzero(full.final.states) / full.final.states.size
    assert locked >= 0.5, locked
    assert_same_path(mat, full, fast)


@pytest.mark.parametrize("case", [3, 11])
def test_fast_mat_path_equals_full_path_unlocking_inside_locked_loops(case):
    """tests/test_mat_loadpath.py's mats under loads of both signs: slots lock around closed
    loops and unlock inside them (decided by the rates LP of pontoon.formulations.mat_rates,
    over rows that the fast path finds through its border)."""
    mat = _mixed_loads_case(case)
    full, fast, model = both_paths(mat, 2)
    assert sum(e.change.startswith("unlock") for e in full.events) >= 4
    assert model.stats["bordered"] > 0 and model.stats["factorizations"] > 1
    assert_same_path(mat, full, fast)


def test_fast_mat_solve_is_certified_by_the_independent_qp():
    """``solve(mat, path='fast')``: the end state against the QP assembled from the mat's data
    (KKT residuals <= 1e-9), on a mat whose loops leave the moments indeterminate."""
    mat = _loops_case()
    result = solve(mat, path="fast")
    reference = solve(mat, path="full")
    assert result.final.indeterminate
    assert [(e.joint, e.change) for e in result.events] == \
        [(e.joint, e.change) for e in reference.events]
    check = check_end_state(mat, result)
    assert check.ok, check.summary()


def _drop_coupling(monkeypatch) -> None:
    """The planted error: the capacitance matrix without the couplings S(A0, Q) of the added
    rows to the base rows (Z = M_QQ instead of M_QQ - C^T M0^-1 C for them)."""
    original = schur_update.BorderedSchur.__init__

    def wrong(self, kept, S, keep, add, W, BtW, GQ):
        BtW = BtW.copy()
        BtW[:len(add), :len(add)] = 0.0
        original(self, kept, S, keep, add, W, BtW, GQ)
    monkeypatch.setattr(schur_update.BorderedSchur, "__init__", wrong)


def test_a_wrong_correction_term_is_caught(monkeypatch):
    """With the drift guard off (the residual check of KeptRigidMat.rates), a wrong
    capacitance matrix gives a different path, which ``assert_same_path`` rejects; with the
    guard on, its residual forces refactorizations and the path is the full path's."""
    mat = _mixed_loads_case(3)
    full = load_path(RigidMat(mat))
    _drop_coupling(monkeypatch)
    model = KeptRigidMat(mat, 48)
    guarded = mat_fast_load_path(model)
    assert model.stats["drift"] > 0
    assert_same_path(mat, full, guarded)
    monkeypatch.setattr("pontoon.path.mat_fast.DRIFT", np.inf)
    with pytest.raises(AssertionError):
        assert_same_path(mat, full, mat_fast_load_path(KeptRigidMat(mat, 48)))


def _grid_6x6() -> tuple[RigidMat, np.ndarray]:
    """A 6 x 6 hinged-rigid mat, and per connector whether both its modules lie in the 3 x 3
    block of rows and columns 0-2."""
    c = MatConnection("hinged-rigid", lock_positive=0.002)
    mat = Mat.grid(6, 6, Module(2.0, 1.0, 0.5, 0.2), c, c,
                   loads=MatLoads(36, force=np.linspace(1.0, 2.0, 36)), water=Water(1000.0, 1.0),
                   gap=0.05)
    e = mat.edges
    block = (mat.row[e.a] < 3) & (mat.column[e.a] < 3) & (mat.row[e.b] < 3) & (mat.column[e.b] < 3)
    return RigidMat(mat), block


def test_a_bordered_solve_equals_a_fresh_factorization_and_refuses_released_loop_rows():
    """The base locks the 3 x 3 block of a 6 x 6 mat (closed loops: dependent rows) and two
    single slots elsewhere (determined); the current set releases those two and locks a second
    block (new loops) and one more slot.  Through the border: the same nullity test, the same
    undetermined rows and the same displacements as a factorization of the current set.  A set
    that releases a slot of the base's loops is refused (KeptSchur.borders)."""
    from pontoon.formulations.schur import SchurSolve
    from pontoon.formulations.schur_update import KeptSchur
    from pontoon.model.states import FREE, LOCKED
    model, block = _grid_6x6()
    E, kinv = model.E, 1.0 / model.kdiag
    e = model.mat.edges
    lower = (model.mat.row[e.a] >= 3) & (model.mat.column[e.a] >= 3) & \
        (model.mat.row[e.b] >= 3) & (model.mat.column[e.b] >= 3)
    single = np.flatnonzero(~block & ~lower)[[0, 7]]
    base = np.full(2 * E, FREE)
    base[np.repeat(block, 2)] = LOCKED
    base[2 * single] = LOCKED
    now = base.copy()
    now[2 * single] = FREE
    now[np.repeat(lower, 2)] = LOCKED
    now[2 * np.flatnonzero(~block & ~lower)[3] + 1] = LOCKED

    def rows(mode):
        G, d, active = model.constraints(mode, model.slots.compliance)
        return np.concatenate([np.arange(E), E + active]), G, d
    ids0, G0, d0 = rows(base)
    kept = KeptSchur(ids0, G0, kinv, d0, 3 * E)
    assert kept.base.nullity > 0
    ids, G, d = rows(now)
    assert kept.borders(ids)
    bordered = kept.bordered(ids, G, d)
    fresh = SchurSolve.factor(G, kinv, d)
    assert fresh.nullity > kept.base.nullity and bordered.nullity > 0
    assert np.array_equal(bordered.undetermined(), fresh.undetermined())
    b = G @ (kinv * model.f)
    u = kinv * (model.f - G.T @ bordered.solve(b))
    u0 = kinv * (model.f - G.T @ fresh.solve(b))
    assert np.abs(u - u0).max() <= 1e-12 * np.abs(u0).max()
    released = now.copy()
    released[2 * np.flatnonzero(block)[0]] = FREE
    assert not kept.borders(rows(released)[0])


def _mixed_5x5() -> Mat:
    """5 x 5 hinged-rigid mat (stops drawn in 1e-3..4e-3 rad) under forces of both signs and
    pitch moments (numpy seed 1): locked loops form and unlock along its path, and the rates LP
    of pontoon.formulations.mat_rates has faces of optimal rates to choose from."""
    rng = np.random.default_rng(1)
    f = rng.uniform(-1, 1, 25) * 3e4 + 1e4
    m1 = rng.uniform(-1, 1, 25) * 2e3
    c = MatConnection("hinged-rigid", lock_positive=float(rng.uniform(0.001, 0.004)),
                      lock_negative=float(rng.uniform(0.001, 0.004)))
    return Mat.grid(5, 5, Module(2.0, 1.5, 0.6, 0.3), c, c,
                    loads=MatLoads(25, force=f, pitch_moment=m1), water=Water(1000, 9.81),
                    gap=0.05)


class _Lockstep(RigidMat):
    """The full model, which also asks a KeptRigidMat (refactorizing at every second changed
    row) for the increment of the same (states, phi, mu) at every solve of the path, and keeps
    the largest difference of the rotation and moment rates relative to their largest."""

    def __init__(self, mat: Mat):
        super().__init__(mat)
        self.fast = KeptRigidMat(mat, 1)
        self.worst = 0.0

    def increment_for(self, states, phi, mu):
        a = RigidMat.increment_for(self, states, phi, mu)
        b = self.fast.increment_for(states, phi, mu)
        for x, y in ((a.phi, b.phi), (a.mu, b.mu)):
            scale = max(float(np.abs(x).max(initial=0.0)), 1e-300)
            self.worst = max(self.worst, float(np.abs(x - y).max(initial=0.0)) / scale)
        return a


def test_the_rates_of_a_kept_factor_equal_a_fresh_factors_at_every_solve():
    """Issue 11's 1e-5 load-factor differences at 100 x 100: given the same states and carried
    moments, the rates LP chose other moment rates through the kept factor than through a
    fresh one (1.6e-6 of the largest moment rate on this 5 x 5 mat), since it started from the
    Schur solve's multipliers, whose component along null(S) is round-off amplified by
    1/delta and differs between factors; the unlocks inside locked loops that follow inherit
    the choice.  RigidMat._canonical starts it from the minimum-norm multipliers (measured
    after: 4.8e-13)."""
    model = _Lockstep(_mixed_5x5())
    path = load_path(model, keep_steps=False)
    assert sum(e.change.startswith("unlock") for e in path.events) >= 4
    assert model.fast.stats["bordered"] > 0 and model.fast.stats["factorizations"] > 1
    assert model.worst <= TOL, model.worst


@pytest.mark.parametrize("released", [0, 1], ids=["the-base-itself", "one-slot-released"])
def test_a_border_of_independent_rows_has_no_undetermined_rows_and_solves_as_a_factorization(released):
    """A base of three single locked slots (no loop: independent rows, nullity 0) and a current
    set that is the base itself (no border at all) or the base less one slot (removed rows
    only, which stay independent: the probe is skipped): ``undetermined()`` asked first is
    empty, ``nullity`` 0, as a fresh factorization says, and the solve is the fresh one's."""
    from pontoon.formulations.schur import SchurSolve
    from pontoon.formulations.schur_update import KeptSchur
    from pontoon.model.states import FREE, LOCKED
    model, block = _grid_6x6()
    E, kinv = model.E, 1.0 / model.kdiag
    single = np.flatnonzero(~block)[[0, 5, 11]]
    base = np.full(2 * E, FREE)
    base[2 * single] = LOCKED
    now = base.copy()
    now[2 * single[:released]] = FREE

    def rows(mode):
        G, d, active = model.constraints(mode, model.slots.compliance)
        return np.concatenate([np.arange(E), E + active]), G, d
    ids0, G0, d0 = rows(base)
    kept = KeptSchur(ids0, G0, kinv, d0, 3 * E)
    assert kept.base.nullity == 0
    ids, G, d = rows(now)
    assert len(ids) == len(ids0) - released and kept.borders(ids)
    bordered = kept.bordered(ids, G, d)
    fresh = SchurSolve.factor(G, kinv, d)
    assert bordered.undetermined().size == 0 == fresh.undetermined().size
    assert bordered.nullity == 0 == fresh.nullity
    b = G @ (kinv * model.f)
    lam, lam0 = bordered.solve(b), fresh.solve(b)
    assert np.abs(lam - lam0).max() <= 1e-12 * np.abs(lam0).max()
