"""fast_state.new_candidates on hand-made state (interpreted kernels: the same source as the
compiled ones): each slot's candidate is the load factor of its next event, lam +
loadpath.slot_step at its lazily accumulated phi = PB + (lam - PL) PR and mu = MB + (lam - ML) MR,
with the zero-rate thresholds REL_RATE times the largest hinged-rigid rates (the max trees);
a slot whose step rests on a rate within 100x of the reference threshold is *marginal*
(``marginal``) and listed once; when the thresholds move within 10x of the reference, the listed
marginal slots are re-evaluated as well (and only those of them still marked); beyond 10x, or
with the list full, every slot is, with the new thresholds as the reference.  The paths of the
tests never reach the re-evaluation (a rate 1e-14..1e-10 of the largest at a moving
threshold), so it is set up here directly.  Expected values: the docstrings' rules with
loadpath.slot_step (the rule the kernels compile), phi and mu accumulated by hand."""
from __future__ import annotations

import numpy as np
import pytest

from pontoon.path import interpreted
from pontoon.path.fast_layout import (CAND, HELD, LAM, MARG, MB, ML, MR, NMARG, NMLIST, PB, PL,
                                      PR, SM, SMREF, SP, SPREF, STATES, TC, TM, TP)
from pontoon.path.loadpath import REL_RATE, slot_step

FS = interpreted.module("pontoon.path.fast_state")
K = interpreted.module("pontoon.path.kernels")

N = 6
UP = np.full(N, 0.02)
LO = np.full(N, 0.03)
HR = np.array([False, True, True, True, True, True])


class State:
    """Slots 0..5 (0 not hinged rigid) at lam = 0.6: slot 5 the largest rates (|phi rate| 1,
    |mu rate| 10; in the right half of the max trees), slots 1 and 2 ordinary free ones, slot 3 free with a marginal phi rate just below
    the threshold (0.8 of it: a zero rate), slot 4 locked (+1) with a marginal mu rate (50x the
    threshold); the references are the current thresholds."""

    def __init__(self):
        self.SF = np.zeros((7, N))
        self.SI = np.zeros((7, N), np.int64)
        self.trees = np.zeros((3, 16))
        self.trees[TC] = np.inf
        self.F = np.zeros(5)
        self.I = np.zeros(17, np.int64)
        self.mlist = np.zeros(N, np.int64)
        self.I[NMLIST] = N
        self.F[LAM] = 0.6
        sp, sm = 1.0 * REL_RATE + 1e-300, 10.0 * REL_RATE + 1e-300
        self.SF[PR] = [0.0, 0.05, 0.03, 0.8 * sp, 0.0, 1.0]
        self.SF[MR] = [0.0, 0.5, 0.0, 0.0, -50 * sm, 10.0]
        self.SF[PB] = [0.0, 0.001, 0.004, 0.0199, 0.02, 0.002]
        self.SF[PL] = [0.0, 0.6, 0.5, 0.1, 0.2, 0.6]
        self.SF[MB] = [0.0, 0.0, 0.0, 0.0, 1e-9, 0.0]
        self.SF[ML] = [0.0, 0.6, 0.6, 0.6, 0.1, 0.6]
        self.SI[STATES] = [0, 0, 0, 0, 1, 0]
        self.SF[CAND] = np.inf
        for j in range(N):
            if HR[j]:
                K.tree_set(self.trees[TP], j, abs(self.SF[PR, j]), False)
                K.tree_set(self.trees[TM], j, abs(self.SF[MR, j]), False)
        self.F[SP], self.F[SM] = sp, sm
        self.F[SPREF], self.F[SMREF] = sp, sm

    def run(self, aff):
        aff = np.array(aff, np.int64)
        FS.new_candidates(aff, len(aff), np.arange(N), HR, np.stack([UP, LO]), self.SI,
                          self.SF, self.trees, self.mlist, self.F, self.I)

    def set_rate(self, j, pr=None, mr=None):
        if pr is not None:
            self.SF[PR, j] = pr
            K.tree_set(self.trees[TP], j, abs(pr), False)
        if mr is not None:
            self.SF[MR, j] = mr
            K.tree_set(self.trees[TM], j, abs(mr), False)

    def expected(self, j, sp, sm):
        """lam + slot_step at the accumulated phi and mu (by hand from the lazy values)."""
        SF, lam = self.SF, self.F[LAM]
        phi = SF[PB, j] + (lam - SF[PL, j]) * SF[PR, j]
        mu = SF[MB, j] + (lam - SF[ML, j]) * SF[MR, j]
        return lam + slot_step(True, int(self.SI[STATES, j]), bool(self.SI[HELD, j]), phi, mu,
                               SF[PR, j], SF[MR, j], UP[j], LO[j], sp, sm)

    def leaf(self, j):
        return self.trees[TC][len(self.trees[TC]) // 2 + j]


def test_candidates_are_the_next_event_at_the_accumulated_values_and_marginal_slots_are_listed_once():
    s = State()
    sp, sm = s.F[SP], s.F[SM]
    s.run([1, 2, 3, 4, 5, 0])
    for j in (1, 2, 3, 4, 5):
        want = s.expected(j, sp, sm)
        assert s.SF[CAND, j] == want and s.leaf(j) == want, j
    assert np.isfinite(s.SF[CAND, [1, 2, 4, 5]]).all()
    assert s.SF[CAND, 0] == np.inf                         # not hinged rigid: never evaluated
    assert s.SF[CAND, 3] == np.inf                         # a rate below the threshold: zero
    # slot 2 free: phi = 0.004 + 0.1 * 0.03, locks at 0.02; slot 4 locked +: mu = 1e-9 - 0.5 *
    # 50 sm, unlocks when it reaches 0 (its rate turns it against the stop)
    assert s.SF[CAND, 2] == pytest.approx(0.6 + (0.02 - 0.007) / 0.03, rel=1e-15)
    assert s.SF[CAND, 4] == pytest.approx(0.6 + (1e-9 - 0.5 * 50 * sm) / (50 * sm), rel=1e-15)
    assert s.trees[TC][1] == s.SF[CAND, 1:].min()
    # marginal: within 100x of the reference threshold (slots 3 and 4), listed in order, once
    assert list(s.SI[MARG]) == [0, 0, 0, 1, 1, 0]
    assert s.I[NMARG] == 2 and list(s.mlist[:2]) == [3, 4]
    s.run([3, 4])
    assert s.I[NMARG] == 2 and list(s.mlist[:2]) == [3, 4]


def test_a_threshold_moved_within_ten_times_re_evaluates_the_marked_marginal_slots_only():
    s = State()
    s.run([1, 2, 3, 4, 5])
    stale = s.SF[CAND].copy()
    s.SI[MARG, 4] = 0                        # listed, no longer marked: skipped
    s.SF[MB, 4] = 3e-9                       # (re-evaluated, its candidate would move)
    s.SF[PB, 2] -= 0.03                      # not marginal: its candidate is not re-evaluated
    s.SF[PB, 1] -= 0.0005                    # in aff: re-evaluated first
    s.set_rate(5, pr=0.5, mr=30.0)           # the thresholds move x0.5 and x3 (within 10x)
    sp, sm = 0.5 * REL_RATE + 1e-300, 30.0 * REL_RATE + 1e-300
    s.run([1])
    assert (s.F[SP], s.F[SM]) == (sp, sm)
    assert s.F[SPREF] == 1.0 * REL_RATE + 1e-300          # the reference stays
    want = s.expected(3, sp, sm)
    assert s.SF[CAND, 3] == want and s.leaf(3) == want and stale[3] == np.inf
    # slot 3's rate 0.8 of the old threshold is now above the new one: it locks at 0.02
    old = 1.0 * REL_RATE + 1e-300
    assert want == pytest.approx(0.6 + (0.02 - (0.0199 + 0.5 * 0.8 * old)) / (0.8 * old),
                                 rel=1e-15)
    assert s.SF[CAND, 2] == stale[2] and s.SF[CAND, 4] == stale[4]
    assert s.SF[CAND, 5] == stale[5]
    assert s.SF[CAND, 1] == s.expected(1, sp, sm) != stale[1]


def test_a_marginal_locked_slot_is_re_evaluated_at_its_accumulated_moment():
    s = State()
    s.run([1, 2, 3, 4, 5])
    s.SF[MB, 4], s.SF[ML, 4] = 2e-9, 0.3
    s.set_rate(5, mr=40.0)                   # sm x4: within 10x
    sp, sm = 1.0 * REL_RATE + 1e-300, 40.0 * REL_RATE + 1e-300
    s.run([])
    want = s.expected(4, sp, sm)
    assert s.SF[CAND, 4] == want == 0.6 + (2e-9 - 0.3 * 50 * s.F[SMREF]) / (50 * s.F[SMREF])


def test_a_threshold_moved_beyond_ten_times_re_evaluates_every_slot_with_the_new_reference():
    s = State()
    s.run([1, 2, 3, 4, 5])
    s.SF[PB, 2] -= 0.03
    s.set_rate(5, pr=50.0)                   # sp x50: beyond 10x
    sp, sm = 50.0 * REL_RATE + 1e-300, s.F[SM]
    s.run([])
    assert (s.F[SPREF], s.F[SMREF]) == (sp, sm)
    for j in (1, 2, 3, 4, 5):
        assert s.SF[CAND, j] == s.expected(j, sp, sm), j
    # against the new reference slot 3's rate (1/50 of it) is still within 100x, slot 4's too
    assert list(s.SI[MARG]) == [0, 0, 0, 1, 1, 0] and s.I[NMARG] == 2


def test_a_full_marginal_list_makes_the_next_update_re_evaluate_every_slot():
    s = State()
    s.I[NMLIST] = 1
    s.run([3, 4])
    assert s.I[NMARG] == 1 and s.mlist[0] == 3             # full after one: slot 4 not listed
    s.SF[PB, 2] -= 0.03
    stale = s.SF[CAND, 2]
    s.run([])                                              # the list full: every slot
    assert s.SF[CAND, 2] == s.expected(2, s.F[SP], s.F[SM]) != stale
    assert s.I[NMARG] == 1


@pytest.mark.parametrize("rate, kind", [(9.5, "phi"), (10.5, "phi"), (0.105, "phi"),
                                        (0.095, "phi"), (9.5, "mu"), (10.5, "mu"),
                                        (0.105, "mu"), (0.095, "mu")])
def test_the_reference_is_kept_within_ten_times_either_way_and_renewed_beyond(rate, kind):
    """The largest phi (or mu) rate times ``rate``: within [0.1, 10] of the reference only the
    marginal slots are re-evaluated and the reference stays; beyond it every slot is, and
    the new thresholds become the reference."""
    s = State()
    s.run([1, 2, 3, 4, 5])
    s.SF[PB, 2] -= 0.03                      # re-evaluated, slot 2's candidate moves
    stale = s.SF[CAND, 2]
    ref = (s.F[SPREF], s.F[SMREF])
    if kind == "phi":
        s.set_rate(5, pr=rate * 1.0)
    else:
        s.set_rate(5, mr=rate * 10.0)
    s.run([])
    within = 0.1 <= rate <= 10
    assert (s.F[SPREF], s.F[SMREF]) == (ref if within else (s.F[SP], s.F[SM]))
    assert (s.SF[CAND, 2] == stale) == within
    assert (s.SF[CAND, 2] == s.expected(2, s.F[SP], s.F[SM])) == (not within)


def test_a_rate_is_marginal_from_one_hundredth_to_one_hundred_times_the_threshold():
    """fast_state.marginal: a free slot's phi rate, a locked slot's mu rate (either sign),
    within [0.01, 100] x the reference threshold, the bounds included."""
    spref, smref = 3e-12, 7e-11
    for state, which in ((0, 0), (1, 1), (-1, 1)):
        ref = (spref, smref)[which]
        for factor, want in ((0.01, True), (0.0099, False), (0.0101, True), (100.0, True),
                             (100.5, False), (99.5, True), (1.0, True)):
            for sign in (1.0, -1.0):
                r = sign * factor * ref
                rates = (r, 0.5 * smref) if which == 0 else (0.5 * spref, r)
                assert FS.marginal(state, *rates, spref, smref) == want, (state, factor, sign)
        # the other kind's rate does not matter
        other = (0.0, 1e3 * smref) if which == 0 else (1e3 * spref, 0.0)
        assert not FS.marginal(state, *other, spref, smref)


def test_a_committed_change_re_evaluates_the_changed_slot_even_if_no_rate_of_it_moved():
    """fast_state.commit: the candidates of the changed slots are re-evaluated even when none of
    their rows' rates changed (a window whose change is zero).  A 12-module rigid chain after
    its first refresh: joint 5's accumulated rotation is moved by hand, a zero change is
    committed for it, and its candidate becomes lam + slot_step at the moved rotation; joint
    7 (not changed, no rate moved) keeps its candidate."""
    from pontoon.path import fast
    from pontoon.path.fast_layout import S_F, S_I, S_SF, S_SI, SINCE, T_STOPS
    from pontoon.solver import build
    from tests.test_fast_path import chain
    eng = fast.Engine(build(chain(12, np.linspace(40.0, 160.0, 12)), "rigid-modules"), None,
                      None, False)
    eng.refresh()
    T, S = eng.T, eng.S
    SF, SI, F = S[S_SF], S[S_SI], S[S_F]
    F[LAM] = 0.25
    before = SF[CAND].copy()
    for j in (5, 7):
        SF[PB, j] += 1e-3
    eng.K.apply_window(T, S, 10, 12, np.zeros(2), np.array([5], np.int64), 1)
    stops = T[T_STOPS]
    lam = F[LAM]
    phi = SF[PB, 5] + (lam - SF[PL, 5]) * SF[PR, 5]
    mu = SF[MB, 5] + (lam - SF[ML, 5]) * SF[MR, 5]
    want = lam + slot_step(True, 0, False, phi, mu, SF[PR, 5], SF[MR, 5], stops[0, 5],
                           stops[1, 5], F[SP], F[SM])
    assert SF[CAND, 5] == want != before[5]
    assert SF[CAND, 7] == before[7]
    assert int(S[S_I][SINCE]) == 0 and not SI[STATES].any()
