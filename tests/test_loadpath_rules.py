"""The load path's per-event rules (pontoon.path.loadpath: ``slot_step``, ``is_tied``,
``arrive``, ``record_events``, ``rule_notes``) called directly with data that is not degenerate:
stops of different sizes on the two sides, a nonzero rotation or moment already carried, rates
of both signs, every branch of a held joint, a tie at a load factor other than 0 or 1, more
settled joints than are named.  On the solved paths of the other tests these rules only ever
start from phi = 0 or mu = 0 at equal stops, where (up - phi) and up, or -lo and -up, cannot
be told apart (session-7 degenerate-data sweep, docs/mutation/hunt-path.md).  Every expected
value is the docstring's rule worked by hand."""
from __future__ import annotations

import math

import numpy as np
import pytest

from pontoon.path.loadpath import (TIE, Events, Path, Stops, arrive, is_tied, record_events,
                                   rule_notes, slot_step)

UP, LO = 0.05, 0.03        # stops: +0.05 and -0.03 rad
SP = SM = 1e-6             # rates below these are zero


def _step(state, held, phi, mu, dphi, dmu, hinged_rigid=True):
    return slot_step(hinged_rigid, state, held, phi, mu, dphi, dmu, UP, LO, SP, SM)


def test_a_free_joint_locks_at_the_stop_it_turns_towards_from_where_it_is():
    """(up - phi) / dphi and (-lo - phi) / dphi with phi = 0.01 already turned."""
    assert _step(0, False, 0.01, 0.0, 0.02, 0.0) == pytest.approx((0.05 - 0.01) / 0.02)   # 2.0
    assert _step(0, False, 0.01, 0.0, -0.04, 0.0) == pytest.approx((-0.03 - 0.01) / -0.04)  # 1.0
    assert _step(0, False, 0.01, 0.0, SP, 0.0) == math.inf           # a rate at the threshold is 0
    assert _step(0, False, 0.01, 0.0, -SP, 0.0) == math.inf
    assert _step(0, False, 0.01, 0.0, 0.02, 0.0, hinged_rigid=False) == math.inf


def test_a_locked_joint_unlocks_when_its_pushing_moment_returns_to_zero():
    """Locked at + with mu = 6 (the stop pushes): dmu = -3 unlocks it after 2; dmu = +3 never.
    Locked at - with mu = -6: dmu = +2 after 3, dmu = -2 never."""
    assert _step(1, False, UP, 6.0, 0.0, -3.0) == pytest.approx(2.0)
    assert _step(1, False, UP, 6.0, 0.0, 3.0) == math.inf
    assert _step(-1, False, -LO, -6.0, 0.0, 2.0) == pytest.approx(3.0)
    assert _step(-1, False, -LO, -6.0, 0.0, -2.0) == math.inf
    assert _step(1, False, UP, 6.0, 0.0, -SM) == math.inf            # at the threshold: no event
    assert _step(-1, False, -LO, -6.0, 0.0, SM) == math.inf


def test_a_held_joint_is_released_when_its_pulling_moment_returns_to_zero():
    """Held at + with mu = -4 (the stop pulls): dmu = +2 returns it to 0 after 2, dmu = -2 never;
    held at - with mu = +4: dmu = -1 after 4.  A held joint whose stop pushes follows the
    ordinary unlock rule; one at exactly zero moment has no event."""
    assert _step(1, True, UP, -4.0, 0.0, 2.0) == pytest.approx(2.0)
    assert _step(1, True, UP, -4.0, 0.0, -2.0) == math.inf
    assert _step(-1, True, -LO, 4.0, 0.0, -1.0) == pytest.approx(4.0)
    assert _step(-1, True, -LO, 4.0, 0.0, 1.0) == math.inf
    assert _step(1, True, UP, 6.0, 0.0, -3.0) == pytest.approx(2.0)   # held, pushing
    assert _step(1, True, UP, 0.0, 0.0, -3.0) == math.inf             # held, no moment


def test_a_locked_joint_whose_stop_pulls_unheld_steps_zero_not_back():
    """Not held, locked at + with mu = -4 and dmu = -2: -mu/dmu = -2, never negative: 0."""
    assert _step(1, False, UP, -4.0, 0.0, -2.0) == 0.0


def test_ties_are_within_tie_times_the_load_factor_plus_1e_14():
    """At load factor 0.5 a step within 0.5e-8 of the smallest one 0.1 is tied, one 0.6e-8 away
    is not; at load factor 0 only the absolute 1e-14 counts."""
    assert TIE == 1e-8
    assert is_tied(0.1 + 0.4e-8, 0.1, 0.5)
    assert not is_tied(0.1 + 0.6e-8, 0.1, 0.5)
    assert is_tied(0.9e-14, 0.0, 0.0)
    assert not is_tied(1.1e-14, 0.0, 0.0)
    assert np.array_equal(is_tied(np.array([0.1, 0.1 + 1e-9, 0.2]), 0.1, 0.5), [True, True, False])


def test_arrive_puts_each_free_joint_on_the_stop_it_turns_to_and_keeps_the_locked_ones():
    """Slots 1 and 3 free (turning + and -), slots 2 and 4 locked at - and +; slot 4's own step
    is tied (its moment reached 0), slot 2 is critical as a held joint only.  Stops differ per
    slot: up = 0.05, 0.02, 0.04, 0.01; lo = 0.03, 0.06, 0.07, 0.08."""
    states = np.array([9, 0, -1, 0, 1])
    up = np.array([0.0, 0.05, 0.02, 0.04, 0.01])
    lo = np.array([0.0, 0.03, 0.06, 0.07, 0.08])
    at, phi_at, mu_zero = arrive(states, [1, 2, 3, 4], np.array([True, False, True, True]),
                                 np.array([0.3, 0.0, -0.2, 0.0]), up, lo)
    assert isinstance(at, Stops) and dict(at) == {1: 1, 2: -1, 3: -1, 4: 1}
    assert phi_at == {1: 0.05, 3: -0.07}
    assert mu_zero == [4] and at.returned == frozenset({4})


def test_record_events_names_each_change_its_stop_and_whether_it_is_held():
    """Joint 1 locks at +, joint 2 unlocks from -, joint 3 locks held at -, joint 4 does not
    change: three events at load factor 0.375, in critical order; the settled joint 3 is
    noted with its stop."""
    events = Events()
    at = Stops({1: 1, 2: -1, 3: -1, 4: 1})
    at.settled = frozenset({3})
    record_events(events, 0.375, [1, 2, 3, 4], np.array([0, 0, -1, 0, 1]),
                  np.array([0, 1, 0, -1, 1]), at, {3})
    assert [(e.load_factor, e.joint, e.change) for e in events] == [
        (0.375, 1, "lock +"), (0.375, 2, "unlock -"), (0.375, 3, "lock - (held)")]
    assert events.settled == [(0.375, 3, -1)]


def test_rule_notes_name_three_settled_joints_and_count_the_rest():
    """Four settled joints: the first three named (1-based, their stop, the load factor to 6
    digits), 'and 1 more'; with exactly three, none counted; with none, no note."""
    path = Path()
    path.events.settled = [(0.123456789, 0, 1), (0.5, 4, -1), (0.75, 2, 1), (0.9, 7, -1)]
    note, = rule_notes(path)
    assert note.startswith("load path: held joints settled (joint 1 at its + stop at load factor "
                           "0.123457, joint 5 at its - stop at load factor 0.5, joint 3 at its + "
                           "stop at load factor 0.75 and 1 more): the pulling moment")
    path.events.settled = path.events.settled[:3]
    assert "0.75): the pulling moment" in rule_notes(path)[0]
    assert rule_notes(path, shown=1)[0].startswith(
        "load path: held joints settled (joint 1 at its + stop at load factor 0.123457 and 2 more)")
    path.events.settled = []
    assert rule_notes(path) == []


def test_with_no_consistent_choice_every_critical_joint_is_held_and_a_held_one_stays_held():
    """resolve, when no choice of the critical joints is consistent: every one is put at its
    stop; those whose moment would pull are held, and a joint held before that is not settled
    stays held (its carried moment still pulls: it is released only when that returns to 0).
    Joint 1 held at its + stop (its moment rate now 0), joint 2 free at its - stop: locked
    its moment would pull (a positive rate at the - stop), free it would turn outward, so every
    choice is contradicted by joint 2 (and releasing joint 1 by joint 1, which would turn outward
    too)."""
    from pontoon.path.loadpath import resolve
    states = np.array([0, 1, 0, 0])
    held = np.array([False, True, False, False])
    at = Stops({1: 1, 2: -1})
    tried = []

    def trial(new):
        tried.append((int(new[1]), int(new[2])))
        dphi = np.array([0.0 if new[1] else 1.0, 0.0 if new[2] else -1.0])
        dmu = np.array([0.0, 1.0 if new[2] else 0.0])     # joint 1: a zero rate, no pull
        return dphi, dmu, tuple(tried[-1])
    new, payload, now_held = resolve(states, [1, 2], at, held, trial, SP, SM)
    assert list(new) == [0, 1, -1, 0] and payload == (1, -1)
    assert now_held == {1, 2}
    assert len(tried) >= 3 and tried[-1] == (1, -1)
    # not held before: only the pulling joint is held
    new, payload, now_held = resolve(states, [1, 2], at, np.zeros(4, bool), trial, SP, SM)
    assert now_held == {2} and list(new) == [0, 1, -1, 0]
