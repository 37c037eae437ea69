"""The fast path's engine read from outside (pontoon.path.fast.Engine, on the interpreted kernels:
the same source as the compiled ones, pontoon.path.interpreted): which changed slots share a
window (``_windows``: two windows solved apart are exact only if no entry of the matrix couples
them), the singular-system refusals of a window, a refresh and the compiled loop (the message,
and the loop's trial change undone), the adaptive margin of the windows (``window``'s and
``run``'s docstrings: the next update starts from 7/8 of the last margin used, never below the
minimum of 8 slots' unknowns), and the documented defaults (the event budget of
loadpath.Cycling, ``refresh_every`` of fast_load_path).  Expected values come from the
formulation's own dense matrix (``system(...).matrix``), the docstrings and hand counts."""
from __future__ import annotations

import numpy as np
import pytest

from pontoon.errors import SingularSystemError
from pontoon.model import Connection
from pontoon.model.states import LOCKED
from pontoon.path import fast, interpreted
from pontoon.path import fast_layout as L
from pontoon.path.fast import fast_load_path
from pontoon.path.loadpath import Cycling, load_path
from pontoon.solver import build
from tests.test_fast_path import assert_same_path, chain


def _engine(n: int, formulation: str = "rigid-modules", cf=None):
    model = build(chain(n, np.full(n, 100.0) if cf is None else cf), formulation)
    eng = fast.Engine(model, None, None, False)
    eng.refresh()
    return model, eng


def _windows(eng, slots, margin):
    """The windows of locking ``slots`` (each +1) from ``margin``; the states are put back."""
    eng.S[L.S_I][L.MARGIN] = margin
    for q in slots:
        eng.K.set_state(eng.T, eng.S, q, 1)
    try:
        return [(int(a), int(b)) for a, b, _ in eng._windows(list(slots))]
    finally:
        for q in slots:
            eng.K.set_state(eng.T, eng.S, q, 0)


def test_two_changed_slots_share_a_window_when_the_matrix_couples_their_windows():
    """A 100-module hinged rigid chain, joint 30 locked with each joint k beyond it: where the
    windows each would have alone are disjoint but an entry of the matrix (with both locked)
    joins a row of one to a column of the other, they are solved as one window covering both
    (solved apart, each would miss the other's change); where they lie farther apart than the
    band's width, they are solved apart, each the window it has alone.  Both cases occur."""
    model, eng = _engine(100)
    m0 = int(eng.S[L.S_I][L.MARGIN])
    j = 30
    merged = apart = 0
    for k in range(j + 15, j + 26):
        (a0, b0), = _windows(eng, [j], m0)
        (a1, b1), = _windows(eng, [k], m0)
        pair = _windows(eng, [j, k], m0)
        mode = model.forced(np.where(np.isin(np.arange(101), [j, k]), LOCKED,
                                     eng.S[L.S_SI][L.MODE]))
        A = model.system(mode, model.slots.compliance).matrix.toarray()
        rows, cols = np.nonzero(A)
        width = int(np.abs(rows - cols).max())              # the band: lower = upper here
        if b0 <= a1 and (A[a0:b0, a1:b1].any() or A[a1:b1, a0:b0].any()):
            assert pair == [(a0, b1)], (k, (a0, b0), (a1, b1), pair)
            merged += 1
        elif a1 - b0 > 2 * width:
            assert pair == [(a0, b0), (a1, b1)], (k, pair)
            apart += 1
    assert merged >= 1 and apart >= 1


def test_a_window_on_a_singular_matrix_is_refused_as_singular():
    """kernels.local_update doubles the margin of a singular window up to the whole structure,
    then gives status -1: Engine._windows raises SingularSystemError naming the formulation."""
    _, eng = _engine(12)
    eng.S[L.S_G][:] = 0.0
    with pytest.raises(SingularSystemError) as err:
        eng._windows([5])
    assert str(err.value) == "RigidModules: the system is singular"


def test_a_refresh_of_a_singular_matrix_is_refused_and_not_counted():
    model = build(chain(12, np.full(12, 100.0)), "beams")
    eng = fast.Engine(model, None, None, False)
    eng.S[L.S_G][:] = 0.0
    with pytest.raises(SingularSystemError) as err:
        eng.refresh()
    assert str(err.value) == "BeamModules: the system is singular"
    assert eng.refreshes == 0


def test_a_singular_change_in_the_compiled_loop_is_refused_and_undone(monkeypatch):
    """The loop's first event meets a singular matrix (every column zeroed after the first
    refresh, the twisted factors disabled, so the change is a pivoted window that grows to the
    whole structure): fast_load_path raises SingularSystemError, and the trial change is undone
    (fast_kernel.run: the joint's state and the state hash are the ones before it)."""
    engines = []
    refresh = fast.Engine.refresh

    def refresh_then_zero(self):
        refresh(self)
        engines.append(self)
        self.hash0 = int(self.S[L.S_I][L.HASH])
        self.S[L.S_G][:] = 0.0
        self.S[L.S_I][L.BLOCKS] = 0
    monkeypatch.setattr(fast.Engine, "refresh", refresh_then_zero)
    cf = np.zeros(20)
    cf[[4, 13]] = [120.0, 90.0]
    with pytest.raises(SingularSystemError) as err:
        fast_load_path(build(chain(20, cf), "rigid-modules"), keep_steps=False, compiled=False)
    assert str(err.value) == "RigidModules: the system is singular"
    eng, = engines
    assert not eng.S[L.S_SI][L.STATES].any()
    assert not (eng.S[L.S_SI][L.MODE] == LOCKED).any()
    assert int(eng.S[L.S_I][L.HASH]) == eng.hash0
    assert int(eng.S[L.S_I][L.EVENTS]) == 0


@pytest.fixture
def margins(monkeypatch):
    """Every local update of the interpreted kernels: (margin it started from, margin it
    used, status)."""
    fast_kernel = interpreted.module("pontoon.path.fast_kernel")
    local_update = fast_kernel.local_update
    seen = []

    def recording(t0, t1, margin, *rest):
        out = local_update(t0, t1, margin, *rest)
        seen.append((int(margin), int(out[2]), int(out[3])))
        return out
    monkeypatch.setattr(fast_kernel, "local_update", recording)
    return seen


@pytest.mark.parametrize("tied", [False, True])
def test_each_local_update_starts_from_seven_eighths_of_the_last_margin_used(margins, monkeypatch,
                                                                            tied):
    """fast_kernel.run and window: after a window that stayed local (status 0) the next one
    starts from max(minimum, 7 * used // 8), the minimum being 8 slots' unknowns (2 per slot
    for rigid modules); after one that covered the structure (status 1) it starts where that
    one started; the first starts from the minimum.  A 60-module rigid chain: its simple events
    (distinct loads) are windows of the compiled loop once its twisted factors are disabled (as
    after a singular block: I[BLOCKS] = 0), its tied ones (a mirror-symmetric load) windows of
    Engine.window.  The path is the full path's all the same."""
    n = 60
    cf = np.abs(np.sin(0.37 * np.arange(n))) * 150 + 20
    if tied:
        cf = 0.5 * (cf + cf[::-1])
    else:
        refresh = fast.Engine.refresh

        def refresh_without_blocks(self):
            refresh(self)
            self.S[L.S_I][L.BLOCKS] = 0
        monkeypatch.setattr(fast.Engine, "refresh", refresh_without_blocks)
    s = chain(n, cf)
    got = fast_load_path(build(s, "rigid-modules"), keep_steps=False, compiled=False)
    assert_same_path(load_path(build(s, "rigid-modules"), keep_steps=False), got, s)
    if not tied:
        assert got.stats["twisted"] == 0
    minimum = 8 * 2
    local = [m for m in margins if m[2] == 0]
    assert len(local) >= 3 and any(used > start for start, used, _ in local)   # some grown
    assert margins[0][0] == minimum
    for (start, used, status), (following, _, _) in zip(margins, margins[1:]):
        assert following == (max(minimum, 7 * used // 8) if status == 0 else start)


def test_the_event_budget_and_the_refresh_interval_default_to_the_documented_values():
    """The fast path's event budget is loadpath.Cycling's (20 per slot + 100) or max_events;
    ``refresh_every`` defaults to max(1000, slots) (fast_load_path's docstring)."""
    for n in (12, 1300):
        model = build(chain(n, np.full(n, 100.0)), "rigid-modules")
        slots = n + 1
        eng = fast.Engine(model, None, None, False)
        assert int(eng.S[L.S_I][L.BUDGET]) == 20 * slots + 100 == Cycling(slots, None).budget
        assert eng.refresh_every == max(1000, slots)
        eng = fast.Engine(model, 7, 3, False)
        assert int(eng.S[L.S_I][L.BUDGET]) == 7 and eng.refresh_every == 3


def test_progress_is_reported_every_chunk_events_and_at_the_end():
    """fast_load_path(progress=..., chunk=k, keep_steps=False): progress(events, load factor)
    after every k events of the compiled loop and once at the end with load factor 1; the load
    factor of each call is that of the event it counts (the full path's)."""
    n = 40
    cf = np.zeros(n)
    cf[3::9] = 15 * 9.81
    cf *= np.random.default_rng(1).uniform(0.5, 1.5, n)
    s = chain(n, cf, Connection.hinged_rigid(0.004))
    full = load_path(build(s, "rigid-modules"), keep_steps=False)
    lf = [e.load_factor for e in full.events]
    assert len(set(np.round(lf, 9))) == len(lf) >= 12          # distinct: no tied event
    calls = []
    fast_load_path(build(s, "rigid-modules"), keep_steps=False, compiled=False, chunk=5,
                   progress=lambda e, lam: calls.append((e, lam)))
    every = list(range(5, len(lf) + 1, 5))
    assert [e for e, _ in calls] == every + [len(lf)]
    np.testing.assert_allclose([lam for _, lam in calls[:-1]], [lf[e - 1] for e in every],
                               rtol=1e-10)
    assert calls[-1][1] == 1.0


def test_a_singular_block_disables_the_twisted_factors_until_the_next_refresh():
    """fast_kernel.refactor: after a change of the matrix on a block, the factors are brought up
    to date from it; a block made singular (its two columns zeroed) disables them (I[BLOCKS] =
    0); disabled, a later refactor leaves them as they are; a refresh computes them afresh."""
    _, eng = _engine(12)
    T, S = eng.T, eng.S
    assert int(S[L.S_I][L.BLOCKS]) == 1
    G = S[L.S_G]
    G[10:12] *= 1.5                          # block 5 changed, still regular: factors follow
    eng.K.refactor(T, S, 10, 11)
    assert int(S[L.S_I][L.BLOCKS]) == 1
    G[10:12] = 0.0                           # block 5 singular
    eng.K.refactor(T, S, 10, 11)
    assert int(S[L.S_I][L.BLOCKS]) == 0
    SL, SR = S[L.S_SL].copy(), S[L.S_SR].copy()
    G[4:6] *= 2.0
    eng.K.refactor(T, S, 4, 5)
    np.testing.assert_array_equal(S[L.S_SL], SL)
    np.testing.assert_array_equal(S[L.S_SR], SR)


@pytest.mark.parametrize("side", [-1, 1])
def test_one_side_s_factors_failing_disables_them(monkeypatch, side):
    """fast_kernel.refactor: the left (-1) or the right (+1) factors alone failing to update is
    enough to disable both."""
    _, eng = _engine(12)
    factor = eng.K.factor

    def one_side_fails(G, F, s, start, stop, kl, ku, settle):
        return -1 if s == side else factor(G, F, s, start, stop, kl, ku, settle)
    monkeypatch.setattr(eng.K, "factor", one_side_fails)
    eng.K.refactor(eng.T, eng.S, 10, 11)
    assert int(eng.S[L.S_I][L.BLOCKS]) == 0


@pytest.mark.parametrize("side", [-1, 1, 0])
def test_a_failed_factor_update_in_the_compiled_loop_leaves_the_rest_to_pivoted_windows(
        monkeypatch, side):
    """fast_kernel.run: when the factors cannot be brought up to date after an event (factor
    returns -1: a singular block), the later events are pivoted windows (kernels.local_update)
    until the next refresh; the path is the full path's.  Here every update of the factors after
    the first refresh fails (on the left, the right or both sides: ``side`` -1, 1, 0): one
    twisted change (the first event), the rest windows."""
    fast_kernel = interpreted.module("pontoon.path.fast_kernel")
    factor = fast_kernel.factor

    def failing_updates(G, F, s, start, stop, kl, ku, settle):
        if settle and side in (0, s):
            return -1
        return factor(G, F, s, start, stop, kl, ku, settle)
    monkeypatch.setattr(fast_kernel, "factor", failing_updates)
    n = 40
    cf = np.zeros(n)
    cf[3::9] = 15 * 9.81
    cf *= np.random.default_rng(1).uniform(0.5, 1.5, n)
    s = chain(n, cf)
    got = fast_load_path(build(s, "rigid-modules"), keep_steps=False, compiled=False)
    assert_same_path(load_path(build(s, "rigid-modules"), keep_steps=False), got, s)
    assert len(got.events) >= 5
    assert got.stats["twisted"] == 1
    assert got.stats["local_updates"] == len(got.events)


@pytest.mark.parametrize("tied", [False, True])
def test_the_cycling_guard_counts_each_visited_state_once_and_its_set_stays_half_empty(
        monkeypatch, tied):
    """The cycling guard's set (fast_state.seen_add) holds one key per step, (load factor to 12
    digits, states), as loadpath.Cycling's does: after the path its count I[NSEEN] equals the
    keys actually in the set and the distinct (load factor, states) of the full path's steps.
    Engine.room keeps the set at most half full for the events to come: before each run of
    the compiled loop the set has at least 2 (keys + events + 1) places, which here makes it grow
    (chunk = 2040 events with no refresh: room for 2040 more once 8 keys are in the 4096 places
    is more than half).  Simple events (distinct loads, the compiled loop: fast_kernel.run) and
    tied ones (a mirror-symmetric load: Engine.complex_event and fast_kernel.guard) each."""
    engines, calls = [], []
    room = fast.Engine.room

    def recording_room(self, events):
        if not engines or engines[-1] is not self:
            engines.append(self)
        keys = int(np.count_nonzero(self.seen))
        room(self, events)
        calls.append((keys, events, len(self.seen)))
    monkeypatch.setattr(fast.Engine, "room", recording_room)
    n = 24
    cf = np.abs(np.sin(0.37 * np.arange(n))) * 150 + 20
    if tied:
        cf = 0.5 * (cf + cf[::-1])
    else:
        cf *= np.random.default_rng(4).uniform(0.5, 1.5, n)
    s = chain(n, cf, Connection.hinged_rigid(0.002))
    full = load_path(build(s, "rigid-modules"))
    got = fast_load_path(build(s, "rigid-modules"), keep_steps=False, compiled=False,
                         chunk=2040, refresh_every=10**6)
    assert_same_path(full, got, s)
    keys = {(round(st.load_factor, 12), tuple(st.states)) for st in full.steps[:-1]}
    assert len(keys) >= 9
    eng, = engines
    assert int(eng.S[L.S_I][L.NSEEN]) == np.count_nonzero(eng.seen) == len(keys)
    for held, events, size in calls:
        assert size >= 2 * (held + events + 1), (held, events, size)
    if tied:
        assert calls[-1][2] > 4096                      # it grew


def test_room_for_one_event_more_than_half_the_set_makes_it_grow():
    """Engine.room(events): the set must keep 2 (keys + events + 1) places; with 1500 keys in
    4096 places, room for 547 events fits exactly (2 x 2048) and for 548 does not (2 x 2049 =
    4098 places needed): it grows to the power of two of at least twice that, 16384."""
    s = chain(8, [40.0, 0, 0, 90.0, 0, 0, 30.0, 0])
    for events, size in ((547, 4096), (548, 16384)):
        eng = fast.Engine(build(s, "rigid-modules"), None, None, False)
        keys = [int(k) for k in np.random.default_rng(5).integers(2, 2**62, 1500)]
        with np.errstate(over="ignore"):
            for k in keys:
                eng.rules.seen_add(eng.seen, k)
            eng.S[L.S_I][L.NSEEN] = len(keys)
            eng.room(events)
        assert len(eng.seen) == size, events


def test_the_fast_guard_applies_each_rule_of_loadpath_cycling_on_its_own():
    """fast_kernel.guard (the cycling rule of the events the fast path takes outside its loop):
    loadpath.Cycling's three rules (tests/test_cycling_rule.py holds them for the full path),
    each on its own, on the state hash and counters of an engine with 3 slots: more zero-length
    steps (dmin <= 1e-14) in a row than slots stop it, a longer step restarts the count; the
    same (load factor to 12 digits, states) twice stops it; one event more than the budget does."""
    def engine(budget=None):
        eng = fast.Engine(build(chain(2, [50.0, 80.0]), "rigid-modules"), budget, None, False)
        assert eng.S[L.S_SI].shape[1] == 3
        return eng

    def step(eng, lam, dmin, key, events):
        I = eng.S[L.S_I]
        I[L.HASH], I[L.EVENTS] = key, events
        with np.errstate(over="ignore"):
            return bool(eng.K.guard(eng.S, lam, dmin, eng.seen))
    eng = engine()
    assert [step(eng, 0.5, d, k + 7, k + 1) for k, d in enumerate([0.0, 1e-14, 0.0])] == [False] * 3
    assert step(eng, 0.5, 1e-14, 11, 4)                    # the fourth zero-length step
    eng = engine()
    assert not any(step(eng, 0.5, 0.0, k + 7, k + 1) for k in range(3))
    assert not step(eng, 0.5, 1.2e-14, 20, 4)              # a step: the count restarts
    assert not any(step(eng, 0.5, 0.0, k + 30, k + 5) for k in range(3))
    assert step(eng, 0.5, 0.0, 40, 8)
    eng = engine()
    assert not step(eng, 0.25, 0.1, 7, 1)
    assert not step(eng, 0.25 + 1e-13, 0.1, 8, 2)
    assert step(eng, 0.25 + 1e-13, 0.1, 7, 3)              # 0.25 to 12 digits, states 7 again
    eng = engine(5)
    assert not any(step(eng, 0.1 * k, 0.1, k, k) for k in range(1, 6))
    assert step(eng, 0.6, 0.1, 6, 6)


def test_an_interpreted_path_counts_the_cpu_seconds_it_spent(monkeypatch):
    """fast_load_path(compiled=False) adds the CPU time of the path to the rent of
    interpreted.compiled_pays (spent_interpreted): more than 0 and at most the CPU time the call
    took."""
    import time
    monkeypatch.setitem(interpreted._interpreted, "seconds", 0.0)
    s = chain(30, np.linspace(40.0, 160.0, 30))
    start = time.process_time()
    fast_load_path(build(s, "rigid-modules"), keep_steps=False, compiled=False)
    took = time.process_time() - start
    assert 0.0 < interpreted._interpreted["seconds"] <= took
