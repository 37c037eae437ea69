"""The single-flip recovery of the load path's joint-state search (pontoon.path.loadpath.resolve,
shared by the full-solve path and the fast path).

At an event the critical joints' new states solve a small linear complementarity problem: a
locked joint's stop must push (side * mu >= 0), a free joint at its stop must turn inward
(side * phi <= 0).  ``resolve`` toggles every contradicting joint at once (block principal
pivoting) and, once a choice repeats, only the lowest-numbered one (Murty's least-index rule).

On the rigid-module model the rate problem is symmetric positive definite; in 20 000 random
such problems (3-4 critical joints) block pivoting never repeated a choice.  The beam
formulation's is not symmetric (its element shapes change with the joint states), and there
block pivoting can cycle: the case below (found by a random search over 3 x 3 rate problems with a
dominant diagonal) makes it repeat, and the single flips then find the unique consistent states.
The rate model here is the linear one the formulations produce: with the locked set S, mu_S
solves F_SS mu_S = phi0_S, phi = phi0 - F mu, phi_S = 0, mu = 0 off S.
"""
from __future__ import annotations

import numpy as np

from pontoon.path import loadpath

F = np.array([[2.4066, -0.846, -1.4646], [0.6405, 0.7638, -1.4415], [1.6154, -0.6407, 0.3489]])
PHI0 = np.array([0.2932, 0.8856, -0.4311])
SIDE = np.array([1, 1, 1])          # every critical joint at its positive stop
LOCKED_NOW = [0, 2]                 # joints 1 and 3 locked, joint 2 free, before the event
CRIT = [1, 2, 3]                    # slots of the critical joints (0 and 4: the free ends)


def rates(locked: list[int]) -> tuple[np.ndarray, np.ndarray]:
    mu = np.zeros(3)
    if locked:
        mu[locked] = np.linalg.solve(F[np.ix_(locked, locked)], PHI0[locked])
    phi = PHI0 - F @ mu
    phi[locked] = 0.0
    return phi, mu


def consistent(locked: list[int]) -> bool:
    phi, mu = rates(locked)
    return all((SIDE[i] * mu[i] >= -1e-12) if i in locked else (SIDE[i] * phi[i] <= 1e-12)
               for i in range(3))


def _search():
    calls = []

    def trial(states):
        """The rates of the critical slots (in CRIT order) for the trial states, and a payload."""
        calls.append(tuple(int(s) for s in states))
        phi, mu = rates([i for i in range(3) if states[CRIT[i]] != 0])
        return phi, mu, ("payload", tuple(int(s) for s in states))

    states = np.zeros(5, int)
    states[[CRIT[i] for i in LOCKED_NOW]] = SIDE[LOCKED_NOW]
    at = {CRIT[i]: int(SIDE[i]) for i in range(3)}
    new, payload, held = loadpath.resolve(states, CRIT, at, np.zeros(5, bool), trial, 1e-15, 1e-15)
    return new, payload, held, calls


def test_the_case_is_a_valid_event():
    """Before the event the rates take every critical joint past its stop: the free joint 2
    turns outward and the locked joints 1 and 3 pull."""
    phi, mu = rates(LOCKED_NOW)
    assert SIDE[1] * phi[1] > 0
    assert all(SIDE[i] * mu[i] < 0 for i in LOCKED_NOW)


def test_block_pivoting_alone_repeats_a_choice():
    """Toggling every contradicting joint, from 'every joint changes', comes back to a choice it
    has tried (this is why resolve needs its single-flip recovery)."""
    flip = np.ones(3, bool)
    seen = set()
    for _ in range(20):
        key = flip.tobytes()
        if key in seen:
            break
        seen.add(key)
        locked = [i for i in range(3) if (i in LOCKED_NOW) != flip[i]]
        phi, mu = rates(locked)
        bad = [i for i in range(3) if ((SIDE[i] * mu[i] < 0) if i in locked else
                                       (SIDE[i] * phi[i] > 0))]
        assert not (not flip.any()) or bad
        if not bad:
            raise AssertionError(f"block pivoting found {locked} without repeating")
        flip[bad] ^= True
    else:
        raise AssertionError("no repeat in 20 steps")


def test_single_flip_recovery_finds_the_unique_consistent_states():
    new, payload, held, calls = _search()
    locked = [i for i in range(3) if new[CRIT[i]] != 0]
    # the only consistent choice of the 8, found by enumeration
    choices = [[i for i in range(3) if mask >> i & 1] for mask in range(8)]
    assert [c for c in choices if consistent(c)] == [locked] == [[0, 1]]
    assert held == set()                         # found, not the give-up of holding every joint
    assert len(set(calls)) < len(calls)          # a choice was tried twice: the repeat happened
    assert list(new[CRIT]) == [1, 1, 0]
    assert payload == ("payload", tuple(int(s) for s in new))   # the accepted trial's


def test_contradicts_reads_each_state_s_rate_rule_and_never_contradicts_a_held_lock():
    """loadpath.contradicts by its docstring, case by case: a lock at the positive stop (state 1)
    is contradicted by a moment rate below -tol, at the negative stop (-1) by one above +tol; a
    free joint (0) at stop ``side`` by turning outward (side * dphi > tol); a held lock never,
    whatever its rates; a held joint that is free is judged as any free one."""
    c = loadpath.contradicts
    tol = 1e-9
    assert c(1, 1, False, 0.0, -2e-9, tol, tol) and not c(1, 1, False, 0.0, -1e-9, tol, tol)
    assert c(-1, -1, False, 0.0, 2e-9, tol, tol) and not c(-1, -1, False, 0.0, 1e-9, tol, tol)
    assert c(0, 1, False, 2e-9, 0.0, tol, tol) and not c(0, 1, False, -2e-9, 0.0, tol, tol)
    assert c(0, -1, False, -2e-9, 0.0, tol, tol) and not c(0, -1, False, 1e-9, 0.0, tol, tol)
    assert not c(1, 1, True, 5.0, -5.0, tol, tol) and not c(-1, -1, True, -5.0, 5.0, tol, tol)
    assert c(0, 1, True, 2e-9, 0.0, tol, tol)


def test_pontoon_rules_stop_after_their_cycle_budget_by_name():
    """pontoon_rules.pontoon_path(max_cycles=k) on Appendix H, whose printout has N_CYCLES = 5
    cycles (golden/appendix_h.py, from the thesis): a budget of 5 runs it to its end, one of 4
    stops with the rules' own CyclingError naming the budget."""
    import pytest
    from golden.appendix_h import N_CYCLES
    from pontoon.errors import CyclingError
    from pontoon.path.pontoon_rules import pontoon_path
    from pontoon.solver import build
    from tests.test_checks_gaps import appendix_h
    assert len(pontoon_path(build(appendix_h(), "beams", "printed"), max_cycles=N_CYCLES).steps) == N_CYCLES
    with pytest.raises(CyclingError, match=rf"^PONTOON's rules: more than {N_CYCLES - 1} cycles$"):
        pontoon_path(build(appendix_h(), "beams", "printed"), max_cycles=N_CYCLES - 1)


def test_rate_thresholds_are_rel_rate_times_the_largest_rate_of_each_kind():
    """loadpath.rate_thresholds: a rotation (moment) rate below REL_RATE = 1e-12 times the
    largest |rotation| (|moment|) rate of the hinged-rigid slots is zero; rates of either sign;
    with no slot the thresholds are still positive (a floor, so that 'below' is never true of
    an exact 0 threshold)."""
    assert loadpath.REL_RATE == 1e-12
    sp, sm = loadpath.rate_thresholds(np.array([0.01, -0.02, 0.005]), np.array([-3.0, 250.0]))
    assert sp == 0.02 * 1e-12 and sm == 250.0 * 1e-12
    sp, sm = loadpath.rate_thresholds(np.array([-4e-6]), np.array([0.5]))
    assert sp == 4e-6 * 1e-12 and sm == 0.5 * 1e-12
    sp, sm = loadpath.rate_thresholds(np.zeros(0), np.zeros(0))
    assert 0.0 < sp < 1e-200 and 0.0 < sm < 1e-200
