"""The fast path's windows, counted from outside (pontoon.path.fast, kernels.local_update): on the
interpreted kernels (pontoon.path.interpreted: the same source as the compiled ones, bit for
bit) the solves of each window are counted by wrapping ``window_system``, and
``Path.stats['windows_solved']`` must be that count (its documented meaning: the windows
solved by the local updates, each margin tried counting once), ``local_updates`` the number of
local updates, and at least one of them must have stayed local (a window smaller than the
structure: the branch that returns status 0), while the path equals the full-solve path
(tests/test_fast_path.assert_same_path).  The compiled kernels are not traced by coverage, so
without such a test these lines ran only under numba in the mapped tests."""
from __future__ import annotations

import numpy as np
import pytest

from pontoon.path import interpreted
from pontoon.path.fast import fast_load_path
from pontoon.path.loadpath import load_path
from pontoon.solver import build
from tests.test_fast_path import assert_same_path, chain


@pytest.fixture
def counted(monkeypatch):
    """Counts of the interpreted kernels' local updates: 'updates', the windows each solved
    ('windows': calls of window_system inside local_update) and the statuses returned."""
    kernels = interpreted.module("pontoon.path.kernels")
    fast_kernel = interpreted.module("pontoon.path.fast_kernel")
    seen = {"updates": 0, "windows": 0, "statuses": [], "sizes": []}
    inside = [False]
    window_system, local_update = kernels.window_system, fast_kernel.local_update

    def counting_window_system(a, b, *rest):
        if inside[0]:
            seen["windows"] += 1
        return window_system(a, b, *rest)

    def counting_local_update(*args):
        inside[0] = True
        try:
            out = local_update(*args)
        finally:
            inside[0] = False
        seen["updates"] += 1
        seen["statuses"].append(int(out[3]))
        seen["sizes"].append((int(out[1]) - int(out[0]), len(args[5])))
        return out
    monkeypatch.setattr(kernels, "window_system", counting_window_system)
    monkeypatch.setattr(fast_kernel, "local_update", counting_local_update)
    return seen


def test_windows_solved_counts_every_window_the_local_updates_solved(counted):
    n = 45
    s = _distinct(n)
    fast = fast_load_path(build(s, "beams"), keep_steps=False, compiled=False)
    full = load_path(build(s, "beams"), keep_steps=False)
    assert_same_path(full, fast, s)
    assert not fast.stats["compiled"]
    assert counted["updates"] >= 20 and counted["statuses"].count(0) >= 1
    assert fast.stats["windows_solved"] == counted["windows"]
    assert fast.stats["windows_solved"] > counted["updates"]        # some margins were grown
    assert fast.stats["local_updates"] == counted["updates"]
    widths = [width for width, _ in counted["sizes"]]
    assert fast.stats["mean_window"] == pytest.approx(np.mean(widths), rel=1e-12)
    assert min(widths) < counted["sizes"][0][1]                     # local: not the whole


def test_windows_solved_counts_the_windows_of_tied_events_too(counted):
    """Mirror-symmetric loads on a whole chain tie the events in mirror pairs, which the fast
    path takes outside its compiled loop (loadpath.resolve, each trial a window of
    fast_kernel.window): their windows count as well."""
    n = 12
    cf = np.abs(np.sin(0.37 * np.arange(n))) * 150
    s = chain(n, 0.5 * (cf + cf[::-1]))
    fast = fast_load_path(build(s, "beams"), keep_steps=False, compiled=False)
    full = load_path(build(s, "beams"), keep_steps=False)
    assert_same_path(full, fast, s)
    lf = [round(e.load_factor, 9) for e in fast.events]
    assert len(lf) - len(set(lf)) >= 3                              # tied pairs
    assert fast.stats["windows_solved"] == counted["windows"] > 0


def test_the_cycling_guard_s_set_grows_to_stay_half_full_and_keeps_its_keys():
    """Engine.room (the visited states of the cycling guard, an open-addressing set of 4096
    slots, fast_state.seen_add): asked for room for more events than half its size leaves, it
    moves to the next power of two of at least twice what is needed, with every key it held
    (seen_rehash); asked for what fits, it stays as it is.  4000 events would be needed to reach
    this on a path, so the set is filled here directly, on the interpreted kernels."""
    from pontoon.path import fast
    from pontoon.path.fast_layout import NSEEN, S_I
    s = chain(8, [40.0, 0, 0, 90.0, 0, 0, 30.0, 0])
    eng = fast.Engine(build(s, "rigid-modules"), None, None, False)
    assert len(eng.seen) == 4096
    keys = [int(k) for k in np.random.default_rng(5).integers(2, 2**62, 1500)]
    with np.errstate(over="ignore"):    # the hash's product wraps, as compiled (interpreted.py)
        assert not any(eng.rules.seen_add(eng.seen, k) for k in keys)
        eng.S[S_I][NSEEN] = len(keys)
        before = eng.seen
        eng.room(547)                   # need 2 (1500 + 547 + 1) = 4096 = its size: fits
        assert eng.seen is before
        eng.room(1499)                  # need 2 (1500 + 1499 + 1) = 6000 > 4096: the next
        assert len(eng.seen) == 16384   # power of two of at least 2 x 6000 = 12000
        assert all(eng.rules.seen_add(eng.seen, k) for k in keys)  # every key still there
    assert np.count_nonzero(eng.seen) == len(keys)


def test_the_rigid_chain_s_twisted_changes_equal_the_full_path_interpreted():
    """Rigid modules take a twisted factorization's change (pontoon.path.twisted: blocks of
    one joint's unknowns) instead of a pivoted window; on a chain longer than its reach, on the
    interpreted kernels, every event is such a change, and the path is the full path's."""
    n = 80
    s = _distinct(n, first=5, seed=2)
    fast = fast_load_path(build(s, "rigid-modules"), keep_steps=False, compiled=False)
    full = load_path(build(s, "rigid-modules"), keep_steps=False)
    assert_same_path(full, fast, s)
    assert fast.stats["twisted"] == fast.stats["local_updates"] >= n // 2
    assert fast.stats["mean_window"] < 0.75 * 2 * (n + 1)          # local: not all 2 (n + 1) unknowns


@pytest.mark.parametrize("formulation", ["rigid-modules"])
def test_a_symmetric_half_interpreted_equals_the_full_path(formulation):
    """A symmetric half's last unknown is the axis moment, not a free end's zero: a banded solve
    that touched its last row twice (or skipped it) shows there; the interpreted kernels on a
    half equal the full path."""
    n = 30
    cf = np.abs(np.sin(0.7 * np.arange(n))) * 120 + 10
    s = chain(n, cf, half=True)
    fast = fast_load_path(build(s, formulation), keep_steps=False, compiled=False)
    full = load_path(build(s, formulation), keep_steps=False)
    assert len(full.events) >= 10
    assert abs(full.final.mu[n]) > 0
    assert_same_path(full, fast, s)


def _distinct(n: int = 40, first: int = 3, seed: int = 1):
    """A chain of n modules with a centre force on every 9th from ``first``, each scaled by a
    seeded uniform factor: events at distinct load factors."""
    cf = np.zeros(n)
    cf[first::9] = 15 * 9.81
    cf *= np.random.default_rng(seed).uniform(0.5, 1.5, n)
    return chain(n, cf)


def test_a_refresh_every_k_events_is_counted_and_changes_nothing():
    """refresh_every=4: a full solve after every 4th event (fast.py: I[SINCE] >= refresh_every),
    each one counted in stats['refreshes'] with the first; the events and end state are the
    full path's all the same."""
    s = _distinct()
    fast = fast_load_path(build(s, "rigid-modules"), keep_steps=False, compiled=False,
                          refresh_every=4)
    full = load_path(build(s, "rigid-modules"), keep_steps=False)
    assert_same_path(full, fast, s)
    assert len(fast.events) >= 20
    assert fast.stats["refreshes"] == 1 + len(fast.events) // 4


def test_the_event_budget_stops_the_fast_path_with_the_full_path_s_error():
    """max_events=3: the fourth event exceeds the budget; the fast path raises the full path's
    CyclingError, word for word (the same load factor, the same count)."""
    from pontoon.errors import CyclingError
    s = _distinct()
    with pytest.raises(CyclingError) as full:
        load_path(build(s, "rigid-modules"), keep_steps=False, max_events=3)
    with pytest.raises(CyclingError) as fast:
        fast_load_path(build(s, "rigid-modules"), keep_steps=False, compiled=False, max_events=3)
    assert str(fast.value) == str(full.value)
    assert str(full.value).startswith("the load path cycles at load factor ")
    assert str(full.value).endswith(" after 4 events (states revisit or no progress)")


def test_the_interpreted_njit_is_the_identity_and_only_kernel_modules_are_interpreted():
    """interpreted._njit stands for numba.njit in every form the kernels use (``@njit``,
    ``@njit(cache=True, ...)``, ``njit(f)``) and returns the function itself; a module that is
    not one of the fast path's kernels is refused by name."""
    def f(x):
        return x + 1
    assert interpreted._njit(f) is f
    assert interpreted._njit(cache=True)(f) is f
    assert interpreted._njit(cache=True, inline="always")(f) is f
    with pytest.raises(ValueError) as err:
        interpreted.module("pontoon.path.fast")
    assert str(err.value) == ("pontoon.path.fast is not one of the fast path's kernel modules "
                              "('pontoon.path.kernels', 'pontoon.path.twisted', "
                              "'pontoon.path.fast_state', 'pontoon.path.fast_kernel')")


@pytest.mark.parametrize("formulation", ["beams", "rigid-modules"])
def test_a_refresh_every_k_steps_counts_tied_steps_once(formulation):
    """Mirror-symmetric loads tie every event in a mirror pair (15 modules: no joint on the
    axis), so each step is taken outside the compiled loop (Engine.complex_event): each counts
    as one step towards refresh_every (fast.py: I[SINCE] += 1), so k = 2 or 3 adds
    floor(steps / k) full solves to those of a path that never refreshes, and the path stays the
    full path's.  Seed 8117's survivor fast.py:292 (+= 2: a tied step counted twice) fails it."""
    n = 15
    cf = np.abs(np.sin(0.37 * np.arange(n))) * 150
    s = chain(n, 0.5 * (cf + cf[::-1]))
    never = fast_load_path(build(s, formulation), keep_steps=False, compiled=False,
                           refresh_every=10**9)
    steps = len({round(e.load_factor, 9) for e in never.events})
    assert steps == 5 and len(never.events) >= 2 * steps          # every step ties two or more
    full = load_path(build(s, formulation), keep_steps=False)
    for k in (2, 3):
        p = fast_load_path(build(s, formulation), keep_steps=False, compiled=False,
                           refresh_every=k)
        assert_same_path(full, p, s)
        assert p.stats["refreshes"] - never.stats["refreshes"] == steps // k
