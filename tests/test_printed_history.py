"""pontoon.formulations.printed.PrintedHistory: which of PONTOON's subroutines 14-21 an element's
change of ends applies, and with which sign, against the program's own choice.

PONTOON changes one joint SS at a time (appendix G, subroutine 4, lines 211-222): locking, the
element left of SS has its right end built in by subroutine 14 if its other joint J(SS-1) is
pinned, else 15 (lines 213-214), the element right of SS its left end by 16 if J(SS+1) is
pinned, else 17 (215-216); unlocking, 20 or 18 on the left element and 21 or 19 on the right one
(218-221), which are the negatives of 14, 15, 16 and 17 (their statements term by term:
tests/test_printed_subroutines_vs_listing.py).  The expected sums here are the listing's own
statements, evaluated for each element with its own EI, KK, L and P (all different, none 1 or
2), added up in the order of the events; the history under test is committed the element end
codes (2 x left built in + right built in) after each event."""
from __future__ import annotations

import numpy as np
import pytest

from pontoon.formulations.printed import PrintedHistory
from test_printed_subroutines_vs_listing import SUBS, _from_listing

EI = np.array([7.0, 50.0, 13.0, 31.0])
KK = np.array([3.0, 294.3, 40.0, 11.0])
L = np.array([0.6, 1.7, 2.3, 0.45])
P = np.array([5.0, -12.0, 3.5, 20.0])
N_JOINTS = len(L) + 1


def _listing(sub, e):
    """(dk, df) of subroutine ``sub`` for element ``e``, from the listing's statements."""
    dk, df, _ = _from_listing(SUBS[sub], EI[e], KK[e], L[e], P[e])
    return dk, df


def _pontoon_event(J, ss, lock):
    """The (element, subroutine) pairs PONTOON's subroutine 4 calls for joint ``ss`` (0-based)
    changing with the joint states ``J`` as they were before the change (lines 213-221)."""
    left, right = ss - 1, ss            # the elements left and right of joint ss
    if lock:
        return [(left, 14 if J[ss - 1] == 0 else 15), (right, 16 if J[ss + 1] == 0 else 17)]
    return [(left, 20 if J[ss - 1] == 0 else 18), (right, 21 if J[ss + 1] == 0 else 19)]


def _ends(J):
    return np.array([2 * (J[e] != 0) + (J[e + 1] != 0) for e in range(len(L))])


#: joint events (0-based inner joints 1..3): every subroutine 14-21 is called at least once
EVENTS = [(2, True), (3, True), (1, True), (2, False), (1, False), (2, True), (3, False),
          (1, True), (3, True), (2, False)]


def test_the_history_after_each_event_is_the_sum_of_the_subroutines_pontoon_calls():
    h = PrintedHistory(EI, KK, L, P)
    before = h.by_code()            # computed before any commit: kept up to date by commit
    assert before.shape == (4, len(L), 4, 4)
    J = np.zeros(N_JOINTS, int)
    want_k, want_f = np.zeros((len(L), 4, 4)), np.zeros((len(L), 4))
    called = set()
    for ss, lock in EVENTS:
        for e, sub in _pontoon_event(J, ss, lock):
            dk, df = _listing(sub, e)
            want_k[e] += dk
            want_f[e] += df
            called.add(sub)
        J[ss] = 1 if lock else 0
        h.commit(_ends(J))
        assert list(h.ends) == list(_ends(J))
        scale = np.abs(want_k).max()
        np.testing.assert_allclose(h.dk, want_k, rtol=0, atol=1e-12 * scale)
        np.testing.assert_allclose(h.df, want_f, rtol=0, atol=1e-12 * np.abs(want_f).max())
        # by_code: per end code, the element moved there now; its own code is its history
        by = h.by_code()
        for e in range(len(L)):
            np.testing.assert_allclose(by[h.ends[e], e], want_k[e], rtol=0, atol=1e-12 * scale)
    assert called == set(range(14, 22))


def test_by_code_moves_each_element_by_the_subroutine_its_one_changed_end_calls():
    """From the committed ends, a code that differs in one end is that end's lock or unlock with
    the other end as it is (lines 213-221); one that differs in both is the two in either order
    (the module docstring: 14 then 17 and 16 then 15 differ in their decimals)."""
    h = PrintedHistory(EI, KK, L, P)
    J = np.array([0, 1, 0, 1, 0])            # elements: 0-1 (code 1), 1-0 (2), 0-1 (1), 1-0 (2)
    h.commit(_ends(J))
    base = h.dk.copy()
    by = h.by_code()
    scale = np.abs(by).max()
    lock_left = {0: 16, 1: 17}               # by the state of the element's right end
    lock_right = {0: 14, 2: 15}              # by the state of its left end
    for e in range(len(L)):
        code = h.ends[e]
        lf, rf = code >> 1, code & 1
        for target in range(4):
            tl, tr = target >> 1, target & 1
            if (tl, tr) == (lf, rf):
                want = [base[e]]
            elif tl != lf and tr == rf:      # the left end alone: 16/17 or their negatives
                sub = lock_left[rf]
                want = [base[e] + (1 if tl else -1) * _listing(sub, e)[0]]
            elif tr != rf and tl == lf:      # the right end alone: 14/15 or their negatives
                sub = lock_right[2 * lf]
                want = [base[e] + (1 if tr else -1) * _listing(sub, e)[0]]
            else:                            # both: left first, or right first
                sl, sr = (1 if tl else -1), (1 if tr else -1)
                left_first = sl * _listing(lock_left[rf], e)[0] + sr * _listing(lock_right[2 * tl], e)[0]
                right_first = sr * _listing(lock_right[2 * lf], e)[0] + sl * _listing(lock_left[tr], e)[0]
                want = [base[e] + left_first, base[e] + right_first]
            assert any(np.allclose(by[target, e], w, rtol=0, atol=1e-12 * scale) for w in want), \
                (e, code, target)
    # the two orders really differ (so the check above says which sums are allowed)
    e = 1
    sl = _listing(16, e)[0] + _listing(15, e)[0]
    rl = _listing(14, e)[0] + _listing(17, e)[0]
    assert np.abs(sl - rl).max() > 1e-6 * scale


def test_a_commit_without_a_change_keeps_the_history():
    h = PrintedHistory(EI, KK, L, P)
    J = np.array([0, 1, 1, 0, 0])
    h.commit(_ends(J))
    dk, df = h.dk.copy(), h.df.copy()
    h.commit(_ends(J))
    np.testing.assert_array_equal(h.dk, dk)
    np.testing.assert_array_equal(h.df, df)
    # and locking then unlocking a joint returns to the same sums (subroutines 18-21 subtract
    # exactly what 14-17 added, with the neighbours as they were)
    J2 = J.copy(); J2[3] = 1
    h.commit(_ends(J2))
    assert np.abs(h.dk - dk).max() > 0
    h.commit(_ends(J))
    np.testing.assert_allclose(h.dk, dk, rtol=0, atol=1e-12 * np.abs(dk).max())
    np.testing.assert_allclose(h.df, df, rtol=0, atol=1e-12 * np.abs(df).max())


def test_a_printed_beam_solve_uses_pontoon_s_global_matrix_of_its_history():
    """BeamModules with printed coefficients, after the load path's commits, solves PONTOON's
    global system: every element pinned-pinned as subroutine 5 assembles it (lines 226-231:
    KK L/3, KK L/6, KK L/3; the loads P L/2 and the joint forces AF), plus the listing's
    differences of the events so far (subroutine 4's choice, above), with one shared rotation
    at each locked joint.  Assembled here densely from the listing; two states, neither of
    which leaves a difference on a pinned end's rotation (the decimals' residuals there, which
    the formulation's own scaling settles, are left out)."""
    from pontoon.formulations.beams import BeamModules
    from pontoon.model import Connection, Loads, Module, Structure, Water
    from pontoon.model.states import FREE, LOCKED
    water = Water(1.0, 1.0)          # K = rho g b = b: the breadths are the KK above
    modules = [Module(float(L[e]), float(KK[e]), 0.1, 0.1, EI=float(EI[e])) for e in range(len(L))]
    jf = np.array([4.0, -3.0, 6.0, 2.5, -1.0])
    loads = Loads(len(L), joint_forces=jf, uniform=P)
    s = Structure(modules, [Connection.hinged_rigid(0.01)] * 3, loads, water)
    model = BeamModules(s, "printed")
    n = len(L)
    J = np.zeros(N_JOINTS, int)
    kg = np.zeros((n, 4, 4))
    pg = np.zeros((n, 4))
    for e in range(n):                                   # subroutine 5
        kg[e][np.ix_([0, 2], [0, 2])] = KK[e] * L[e] * np.array([[1 / 3, 1 / 6], [1 / 6, 1 / 3]])
        pg[e, [0, 2]] = P[e] * L[e] / 2
    for ss in (2, 1):                                    # lock joint 2, then joint 1
        for e, sub in _pontoon_event(J, ss, True):
            dk, df = _listing(sub, e)
            kg[e] += dk
            pg[e] += df
        J[ss] = 1
        mode = np.where(J != 0, LOCKED, FREE)
        model.commit(mode)
        got = model.solve(mode, np.zeros(N_JOINTS), np.zeros(N_JOINTS))
        # the dense system: y_0..y_n, then one rotation per locked joint
        rot = {j: N_JOINTS + i for i, j in enumerate(np.flatnonzero(J))}
        size = N_JOINTS + len(rot)
        A, b = np.zeros((size, size)), jf.astype(float).copy()
        b = np.r_[b, np.zeros(len(rot))]
        for e in range(n):
            dofs = [e, rot.get(e), e + 1, rot.get(e + 1)]
            for r in range(4):
                if dofs[r] is None:                      # a pinned end: no entry on it
                    assert np.all(kg[e][r] == 0) and pg[e][r] == 0
                    continue
                b[dofs[r]] += pg[e][r]
                for c in range(4):
                    if dofs[c] is not None:
                        A[dofs[r], dofs[c]] += kg[e][r, c]
        u = np.linalg.solve(A, b)
        np.testing.assert_allclose(got.y, u[:N_JOINTS], rtol=0, atol=1e-10 * np.abs(u).max())
        for j, i in rot.items():
            np.testing.assert_allclose(got.slope[j], [u[i], u[i]], rtol=0,
                                       atol=1e-10 * np.abs(u[N_JOINTS:]).max())
    # PONTOON's decimals are not the derived coefficients: the same state solved with those
    derived = BeamModules(s).solve(mode, np.zeros(N_JOINTS), np.zeros(N_JOINTS))
    assert np.abs(derived.y - got.y).max() > 1e-6 * np.abs(got.y).max()


def test_a_printed_solve_depends_on_the_committed_history_not_on_when_the_model_last_solved():
    """The formulation keeps the history's global matrix between solves (a solve per event);
    a model that solved after every commit and one that solves only at the end, given the same
    commits, answer the same.  Joint 3 locks first, so that the stiffest element (3) is built in
    from then on and every later solve has the same scaling (the terms are kept by it); the
    events then change both ends of element 1 with its right end first (unlock 2, then unlock
    1), which PONTOON's decimals tell from the other order (above): a matrix kept from before a
    commit would be told apart."""
    from pontoon.formulations.beams import BeamModules
    from pontoon.model import Connection, Loads, Module, Structure, Water
    from pontoon.model.states import FREE, LOCKED
    modules = [Module(float(L[e]), float(KK[e]), 0.1, 0.1, EI=float(EI[e])) for e in range(len(L))]
    s = Structure(modules, [Connection.hinged_rigid(0.01)] * 3,
                  Loads(len(L), joint_forces=[4.0, -3.0, 6.0, 2.5, -1.0], uniform=P), Water(1.0, 1.0))
    every, last = BeamModules(s, "printed"), BeamModules(s, "printed")
    J = np.zeros(N_JOINTS, int)
    zero = np.zeros(N_JOINTS)
    for ss, lock in [(3, True), (2, True), (1, True), (2, False), (1, False)]:
        J[ss] = int(lock)
        mode = np.where(J != 0, LOCKED, FREE)
        for model in (every, last):
            model.commit(mode)
        every.solve(mode, zero, zero)
    a, b = every.solve(mode, zero, zero), last.solve(mode, zero, zero)
    for name in ("y", "slope", "phi", "mu", "forces"):
        np.testing.assert_allclose(getattr(a, name), getattr(b, name), rtol=0,
                                   atol=1e-13 * np.abs(getattr(b, name)).max(), err_msg=name)


def test_a_printed_system_scales_its_rows_of_rotations_that_are_no_dof_by_the_stiffest_heave_now():
    """BeamModules.system's rule for printed coefficients (its docstring): a rotation that is not
    a DOF has the row r = 0 scaled by the largest heave stiffness of the elements as they are now
    (their member matrices, for their end codes at this mode) times the mean length squared.  Read
    at r^L_0, which no element touches: the heave stiffnesses k[0, 0] and k[2, 2] of each element
    computed here from its shape functions (tests/test_beams_independent_assembly.py: the cubic
    with those end values, zero curvature at a pinned end), with the elements' ends changed by
    locking joints 3 and then 1."""
    from pontoon.formulations.beams import BeamModules
    from pontoon.model import Connection, Loads, Module, Structure, Water
    from pontoon.model.states import FREE, LOCKED
    from test_beams_independent_assembly import _element_energy, _shape_functions
    modules = [Module(float(L[e]), float(KK[e]), 0.1, 0.1, EI=float(EI[e])) for e in range(len(L))]
    s = Structure(modules, [Connection.hinged_rigid(0.01)] * 3, Loads(len(L), uniform=P), Water(1.0, 1.0))
    model = BeamModules(s, "printed")
    seen = set()
    for inner in ((0, 0, 0), (0, 1, 0), (0, 0, 1), (1, 0, 1)):
        J = np.array((0,) + inner + (0,))
        mode = np.where(J != 0, LOCKED, FREE)
        model.commit(mode)
        heave = []
        for e in range(len(L)):
            N = _shape_functions(L[e], J[e] != 0, J[e + 1] != 0)
            k = N.T @ _element_energy(EI[e], KK[e], L[e]) @ N
            heave += [k[0, 0], k[2, 2]]
        want = max(heave) * np.mean(L) ** 2
        got = model.system(mode, np.zeros(N_JOINTS)).matrix[1, 1]
        assert got == pytest.approx(want, rel=1e-12)
        seen.add(int(np.argmax(heave)) % 2)
    assert seen == {0, 1}          # k[0, 0] the stiffest in some states, k[2, 2] in others
    # derived coefficients: one scaling for every mode, the largest heave stiffness of any end code
    derived = BeamModules(s)
    every = [(N.T @ _element_energy(EI[e], KK[e], L[e]) @ N)[[0, 2], [0, 2]]
             for e in range(len(L)) for N in (_shape_functions(L[e], lf, rf)
                                              for lf in (False, True) for rf in (False, True))]
    want = np.abs(every).max() * np.mean(L) ** 2
    for inner in ((0, 0, 0), (1, 1, 0)):
        mode = np.where(np.array((0,) + inner + (0,)) != 0, LOCKED, FREE)
        assert derived.system(mode, np.zeros(N_JOINTS)).matrix[1, 1] == pytest.approx(want, rel=1e-12)
