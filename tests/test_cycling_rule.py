"""Issue 12, finding 6: valid soft-beam chains that ended in CyclingError, and the settling rule
of the load path (pontoon.path.loadpath.resolve, shared by the full and the fast path;
docs/method.md section 5).

The recorded chains (tests/recordings/cycling_beam_cases.json, written by
``scripts/cycling_cases.py --seed 1 --seed 2 --seed 3 --seed 4 --count 400`` on main at 0d9e5a8,
before the rule) are the issue's case with the rest drawn at random: 3 beam modules, L 12,
EI 125.2, a breadth (foundation) per module, lock angle 0.001.  Each cycled on both paths.  In
five of them two joints locked and unlocked in turn with steps shrinking geometrically towards
a point where both sit at their stops with zero moment (and only both locked is consistent):
the held joint of each round was released when its pulling moment returned to 0, although
staying locked was consistent too.  In the other two, one joint swings from stop to stop with a
period that does not shrink while the load grows: no rule of the model applies, and the
CyclingError stays.
"""
from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np
import pytest

from pontoon.errors import CyclingError
from pontoon.path import loadpath
from pontoon.solver import solve

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "scripts"))
from cycling_cases import structure  # noqa: E402

RECORD = json.loads((ROOT / "tests" / "recordings" / "cycling_beam_cases.json").read_text())
#: (seed, draw) of the recorded chains whose joint swings between its stops with a steady period
PERIODIC = {(3, 317), (4, 204)}
CASES = {(c["seed"], c["draw"]): c for c in RECORD["cases"]}
SETTLED = sorted(set(CASES) - PERIODIC)


def test_the_record_holds_the_cycling_cases_it_names():
    assert len(CASES) == 7 and PERIODIC < set(CASES)
    assert all(c["outcome"]["full"].startswith("CyclingError") and
               c["outcome"]["fast"].startswith("CyclingError") for c in CASES.values())


def _admissible(result, lock: float) -> None:
    """The end state obeys the joints' laws: a free joint within its stops, a locked one at its
    stop with a moment that pushes into it (or labelled 'held', the documented exception)."""
    final = result.final
    labels = final.labels()
    scale = max(np.abs(final.moment).max(), 1e-300)
    for j, (state, phi, mu) in enumerate(zip(final.states, final.relative_rotation, final.moment)):
        if labels[j] in ("free end", "axis"):
            continue
        if state == 0:
            assert abs(phi) <= lock * (1 + 1e-9), (j, phi)
        else:
            assert abs(phi - state * lock) <= 1e-9 * lock, (j, phi)
            assert state * mu >= -1e-9 * scale or labels[j].startswith("held"), (j, mu, labels)


@pytest.mark.parametrize("key", SETTLED, ids=[f"seed{s}-draw{k}" for s, k in SETTLED])
def test_recorded_cycling_chains_now_have_an_answer_on_both_paths(key):
    case = CASES[key]
    st = structure(case["case"])
    full, fast = solve(st, "beams", path="full"), solve(st, "beams", path="fast")
    assert full.final.load_factor == fast.final.load_factor == 1.0
    assert [(e.joint, e.change) for e in full.events] == [(e.joint, e.change) for e in fast.events]
    np.testing.assert_allclose([e.load_factor for e in full.events],
                               [e.load_factor for e in fast.events], rtol=0, atol=1e-9)
    for result in (full, fast):
        _admissible(result, case["case"]["lock"][0])
        assert any(n.startswith("load path: held joints settled (joint ") for n in result.notes)


@pytest.mark.parametrize("key,path", [((3, 317), "full"), ((3, 317), "fast"), ((4, 204), "fast")],
                         ids=["seed3-draw317-full", "seed3-draw317-fast", "seed4-draw204-fast"])
def test_a_cycling_error_remains_where_no_rule_applies(key, path):
    """(The full path takes 4 s to spend the event budget here: the third case is the fast
    path's only.)"""
    with pytest.raises(CyclingError, match=r"the load path cycles at load factor 0\.0\d+ after "
                                           r"\d+ events \(states revisit or no progress\)"):
        solve(structure(CASES[key]["case"]), "beams", keep_steps=False, path=path)


# --- the rule itself, on a two-choice rate problem ----------------------------------------------

def _resolve(returned: bool, dmu_locked: float, dphi_free: float):
    """One held joint (slot 1, at its - stop) critical; locked its moment rate is ``dmu_locked``,
    free its rotation rate ``dphi_free``.  ``returned``: its pulling moment has returned to 0."""
    states = np.array([0, -1, 0])
    held = np.array([False, True, False])
    at = loadpath.Stops({1: -1})
    if returned:
        at.returned = frozenset({1})
    tried = []

    def trial(s):
        tried.append(int(s[1]))
        return (np.array([0.0]), np.array([dmu_locked]), "locked") if s[1] else \
            (np.array([dphi_free]), np.array([0.0]), "free")
    new, payload, now_held = loadpath.resolve(states, [1], at, held, trial, 1e-15, 1e-15)
    return int(new[1]), now_held, tried, at


def test_a_held_joint_whose_moment_returned_to_zero_stays_locked_as_an_ordinary_lock():
    """Both choices consistent (locked: the moment grows into the - stop; free: it turns away):
    the settled joint stays locked, is no longer held, and the event notes it."""
    state, now_held, tried, at = _resolve(True, dmu_locked=-5.0, dphi_free=+0.2)
    assert (state, now_held, tried, at.settled) == (-1, set(), [-1], frozenset({1}))


def test_a_settled_joint_whose_moment_would_pull_is_released():
    state, now_held, tried, at = _resolve(True, dmu_locked=+5.0, dphi_free=+0.2)
    assert (state, now_held, tried, at.settled) == (0, set(), [-1, 0], frozenset())


def test_a_held_joint_still_pulling_is_offered_release_first():
    """Not returned to 0: the release is tried first (the held rule as before)."""
    state, now_held, tried, _ = _resolve(False, dmu_locked=-5.0, dphi_free=+0.2)
    assert (state, tried) == (0, [0])


# --- the guard's rules, one by one (docs: loadpath.Cycling) ------------------------------------

def test_the_guard_stops_after_more_zero_length_steps_in_a_row_than_slots():
    """size 3: three zero-length steps (dmin <= 1e-14) to new states are allowed, the fourth
    stops the path; a step longer than 1e-14 starts the count again."""
    guard = loadpath.Cycling(3, None)
    for k in range(3):
        guard.check(0.5, 0.0, ("a", k), k + 1)
    with pytest.raises(CyclingError, match=r"at load factor 0\.5 after 4 events"):
        guard.check(0.5, 1e-14, ("a", 3), 4)
    guard = loadpath.Cycling(3, None)
    for k in range(3):
        guard.check(0.5, 0.0, ("b", k), k + 1)
    guard.check(0.5, 2e-14, ("b", 3), 4)                 # a step: the count restarts
    for k in range(4, 7):
        guard.check(0.5, 0.0, ("b", k), k + 1)
    with pytest.raises(CyclingError, match=r"after 8 events"):
        guard.check(0.5, 0.0, ("b", 7), 8)


def test_the_guard_stops_at_a_revisit_and_past_its_budget():
    """The same (load factor to 12 digits, states) twice stops it; so does one event more than
    the budget, 20 per slot + 100 by default."""
    guard = loadpath.Cycling(2, None)
    assert guard.budget == 140
    guard.check(0.25, 0.1, "s", 1)
    guard.check(0.25 + 1e-13, 0.1, "t", 2)
    with pytest.raises(CyclingError):
        guard.check(0.25 + 1e-13, 0.1, "s", 3)          # 0.25 to 12 digits, states "s" again
    guard = loadpath.Cycling(2, 5)
    for k in range(1, 6):
        guard.check(0.1 * k, 0.1, k, k)
    with pytest.raises(CyclingError, match=r"after 6 events"):
        guard.check(0.6, 0.1, 6, 6)
