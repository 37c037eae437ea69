"""The event loop of the fast load path, compiled (numba); pontoon.path.fast drives it.

``T`` is the static tables tuple and ``S`` the mutable state tuple built by
pontoon.path.fast.Engine (their fields: pontoon.path.fast_layout; the update rules of a
committed change: pontoon.path.fast_state).  Only the entry points
(``run``, ``refresh``, ``setup`` and the ``*_py`` functions that pontoon.path.fast calls for
the events it takes itself) receive T and S; they unpack them once and pass plain arrays on
(numba reference-counts every array of a tuple at each call: passing T and S around cost
more than the work).

Per event the cost is that of the exact change (pontoon.path.twisted.change: O(p^2) per block
of it, as far as it is above round-off), the factor update behind it, and O(window log n) for
the rates and the candidate tree (pontoon.path.fast_state.commit): it does not grow with the
structure.  Measured at 900 modules (benchmarks/README.md): about two thirds of an event is the
commit (the rates of the ~80 phi and mu rows the change reaches, the ~80 candidates), the rest
the change and the factors, in about equal parts.  The rules are loadpath's
(``slot_step``, ``is_tied``, ``contradicts``, ``cycles``), compiled here from the same
functions.

What is kept per entry, lazily as ``base + (lambda - lambda0) rate`` and rebased only where the
rate changed: the accumulated unknowns X (their rate is the increment x: one rebase per unknown
of a window), the slots' phi and mu (their rates are needed for the next events), and the rows
of the output map that depend on the modes (beams).  The output rows that do not (all rows for
rigid modules) are not kept: they are ``Out X + lambda out0`` when a step is reported.
"""
from __future__ import annotations

import numpy as np
from numba import njit

from pontoon.model.states import LOCKED
from pontoon.path.fast_layout import (BLOCKS, BUDGET, CAND, COMPLEX, CRIT, CYCLE, D, EDGE, EVENTS,
    FINISH, HASH, KL, KU, LAM, LIMIT, MARGIN, MB, MIN_MARGIN, ML, MLIST, MODE, MR, NHELD, NSEEN, P,
    PB, PL, PR, RHS, SINCE, SINGULAR, SM, SOLVES, SP, SPREF, STATES, S_BUF, S_F, S_G, S_I, S_LS,
    S_OSTAMP, S_OUTL, S_SF, S_SI, S_SL, S_SR, S_TREES, S_W, S_XU, TC, TM, TP, TRIES, TWISTED, T_A,
    T_ALL, T_B, T_HR, T_MODE0, T_MU, T_MU_C, T_MU_S, T_OUT, T_OUT_C, T_OUT_S, T_PAR, T_PHI,
    T_PHI_C, T_PHI_S, T_STOPS, T_THI, T_TLO, T_TOL, T_ZOB, WIDTH, WINDOWS, X, XB, XL, Y, ZERO)
from pontoon.path.fast_state import commit, new_candidates, seen_add, state_key
from pontoon.path.kernels import (band_solve, local_update, row_rate, row_rate_with,
                                  set_columns, set_rows, tree_below, tree_set, window_system)
from pontoon.path.loadpath import TIE, TOL_FACTOR, contradicts, cycles, is_tied
from pontoon.path.twisted import change, factor

_is_tied = njit(cache=True)(is_tied)
_contradicts = njit(cache=True)(contradicts)
_cycles = njit(cache=True)(cycles)



@njit(cache=True)
def apply_window(T, S, a, b, d, changed, nc):
    """``commit`` for pontoon.path.fast."""
    pp, pc, pv, pk = T[T_PHI]
    pcp, pcr = T[T_PHI_C]
    psp, psr = T[T_PHI_S]
    mp, mc, mv, mk = T[T_MU]
    mcp, mcr = T[T_MU_C]
    msp, msr = T[T_MU_S]
    op, oc, ov, ok = T[T_OUT]
    ocp, ocr = T[T_OUT_C]
    osp, osr = T[T_OUT_S]
    commit(a, b, d, changed, nc, S[S_XU], S[S_SF], S[S_SI], S[S_OUTL], S[S_OSTAMP], S[S_BUF],
           S[S_TREES], S[S_F], S[S_I], T[T_HR], T[T_STOPS], T[T_ALL], pp, pc, pv, pk, pcp, pcr,
           psp, psr, mp, mc, mv, mk, mcp, mcr, msp, msr, op, oc, ov, ok, ocp, ocr, osp, osr)


@njit(cache=True)
def new_candidates_py(T, S, aff, k):
    """new_candidates for the events pontoon.path.fast takes itself."""
    new_candidates(aff, k, T[T_ALL], T[T_HR], T[T_STOPS], S[S_SI], S[S_SF], S[S_TREES],
                   S[S_BUF][MLIST], S[S_F], S[S_I])


# -- modes, the exact change, the factors ----------------------------------------------------
@njit(cache=True)
def set_mode(j, new, SI, I, zob, mode0, tlo, thi, G, g, aptr, arow, aval, acond, bptr, bval,
             bcond, ku):
    """Slot j's load-path state becomes ``new``: its mode, the state hash and the matrix and
    right-hand side of the current modes (the unknowns ``tlo[j]..thi[j]`` its terms touch)
    follow.  O(entries of those unknowns)."""
    I[HASH] ^= zob[j, SI[STATES, j] + 1] ^ zob[j, new + 1]
    SI[STATES, j] = new
    m = LOCKED if new != 0 else mode0[j]
    if m != SI[MODE, j]:
        SI[MODE, j] = m
        t0, t1 = tlo[j], thi[j]
        if t0 <= t1:
            mode = SI[MODE]
            set_columns(G, aptr, arow, aval, acond, t0, t1, mode, ku)
            set_rows(g, bptr, bval, bcond, t0, t1, mode)


@njit(cache=True)
def set_state(T, S, j, new):
    """set_mode for pontoon.path.fast."""
    ap, ar, av, ak = T[T_A]
    bp, _, bv, bk = T[T_B]
    set_mode(j, new, S[S_SI], S[S_I], T[T_ZOB], T[T_MODE0], T[T_TLO], T[T_THI], S[S_G],
             S[S_XU][RHS], ap, ar, av, ak, bp, bv, bk, T[T_PAR][KU])


@njit(cache=True)
def window(T, S, t0, t1):
    """kernels.local_update (a pivoted window) around the unknowns t0..t1 for the current
    modes, from the adaptive margin (7/8 of the last one used, at least the minimum: the
    needed margin changes slowly along the path).  Returns (a, b, status); the change in
    S[S_XU][D][:b - a]."""
    I, par, XU = S[S_I], T[T_PAR], S[S_XU]
    a, b, margin, status, tries = local_update(t0, t1, I[MARGIN], S[S_G], XU[RHS], XU[X],
                                               par[KL], par[KU], par[EDGE], T[T_TOL], S[S_W],
                                               XU[D])
    I[TRIES] += tries
    if status == 0:
        I[MARGIN] = max(par[MIN_MARGIN], (7 * margin) // 8)
    return a, b, status


@njit(cache=True)
def refactor(T, S, t0, t1):
    """Bring the twisted factors up to date after the matrix changed on the unknowns t0..t1:
    from their blocks outward until they no longer change (a singular block disables the
    factors until the next refresh).  O(blocks changed)."""
    I, par = S[S_I], T[T_PAR]
    p = par[P]
    if I[BLOCKS] == 0:
        return
    lo, hi = t0 // p, t1 // p
    G, kl, ku = S[S_G], par[KL], par[KU]
    if factor(G, S[S_SL], -1, lo, hi, kl, ku, True) < 0 or \
            factor(G, S[S_SR], 1, hi, lo, kl, ku, True) < 0:
        I[BLOCKS] = 0


@njit(cache=True)
def guard(S, lam, dmin, seen):
    """loadpath's cycling rule (``cycles``) on the fast path's state (``seen``: the set of
    visited state keys); True: stop."""
    I = S[S_I]
    I[ZERO] = I[ZERO] + 1 if dmin <= 1e-14 else 0
    revisit = seen_add(seen, state_key(I, lam))
    if not revisit:
        I[NSEEN] += 1
    return _cycles(revisit, I[ZERO], S[S_SI].shape[1], I[EVENTS], I[BUDGET])


# -- the event loop ---------------------------------------------------------------------------
@njit(cache=True)
def run(T, S, seen, limit, ev_lam, ev_joint, ev_code):
    """Take simple events (one critical slot, nothing held, its obvious change consistent: the
    first trial of loadpath.resolve) until ``limit`` events, the end of the load, or an event
    the Python side must take (COMPLEX: ties, held joints, a contradicted change).  Events go to
    ev_*; code 0/1: lock +/-, 2/3: unlock +/-.  Returns (status, events taken)."""
    tlo, thi, stops, zob, mode0, par = (T[T_TLO], T[T_THI], T[T_STOPS], T[T_ZOB], T[T_MODE0],
                                        T[T_PAR])
    ap, ar, av, ak = T[T_A]
    bp, _, bv, bk = T[T_B]
    pp, pc, pv, pk = T[T_PHI]
    pcp, pcr = T[T_PHI_C]
    psp, psr = T[T_PHI_S]
    mp, mc, mv, mk = T[T_MU]
    mcp, mcr = T[T_MU_C]
    msp, msr = T[T_MU_S]
    op, oc, ov, ok_ = T[T_OUT]
    ocp, ocr = T[T_OUT_C]
    osp, osr = T[T_OUT_S]
    hr, allslots = T[T_HR], T[T_ALL]
    OL, ost = S[S_OUTL], S[S_OSTAMP]
    kl, ku, edge, p = par[KL], par[KU], par[EDGE], par[P]
    tol = T[T_TOL]
    XU, SF, SI, BUF, trees, F, I = (S[S_XU], S[S_SF], S[S_SI], S[S_BUF], S[S_TREES], S[S_F],
                                    S[S_I])
    G, SL, SR, LS, W = S[S_G], S[S_SL], S[S_SR], S[S_LS], S[S_W]
    x, g, ywork, d = XU[X], XU[RHS], XU[Y], XU[D]
    mode = SI[MODE]
    tc, crit = trees[TC], BUF[CRIT]
    changed = np.empty(1, np.int64)
    taken = 0
    while taken < limit:
        lam_next = tc[1]
        if not lam_next < 1.0:
            return FINISH, taken
        if I[NHELD] > 0:
            return COMPLEX, taken
        lam = F[LAM]
        dmin = lam_next - lam
        nc = tree_below(tc, lam_next + TIE * lam_next + 2e-14, crit)
        k = 0
        j = crit[0]
        for t in range(nc):
            if _is_tied(SF[CAND, crit[t]] - lam, dmin, lam_next):
                k += 1
                j = crit[t]
        if k != 1:
            return COMPLEX, taken
        old = SI[STATES, j]
        if old == 0:
            target = stops[0, j] if SF[PR, j] > 0 else -stops[1, j]
            at = 1 if target > 0 else -1
            new = at
        else:
            target = 0.0
            at = old
            new = 0
        hash0 = I[HASH]
        set_mode(j, new, SI, I, zob, mode0, tlo, thi, G, g, ap, ar, av, ak, bp, bv, bk, ku)
        ok = False
        a, b = 0, 0
        if I[BLOCKS] != 0:
            blo, bhi, ok = change(G, g, x, SL, SR, tlo[j] // p, thi[j] // p, kl, ku, tol, edge,
                                  LS, ywork, d)
            a, b = blo * p, (bhi + 1) * p
            if ok:
                I[TWISTED] += 1
        if not ok:
            a, b, margin, status, tries = local_update(tlo[j], thi[j], I[MARGIN], G, g, x, kl,
                                                       ku, edge, tol, W, d)
            I[TRIES] += tries
            if status < 0:
                set_mode(j, old, SI, I, zob, mode0, tlo, thi, G, g, ap, ar, av, ak, bp, bv, bk,
                         ku)
                I[HASH] = hash0
                return SINGULAR, taken
            if status == 0:
                I[MARGIN] = max(par[MIN_MARGIN], (7 * margin) // 8)
        dw = d[:b - a]
        dphi = row_rate_with(pp, pc, pv, pk, j, x, a, dw, mode)
        dmu = row_rate_with(mp, mc, mv, mk, j, x, a, dw, mode)
        if _contradicts(new, at, False, dphi, dmu, TOL_FACTOR * F[SP], TOL_FACTOR * F[SM]):
            set_mode(j, old, SI, I, zob, mode0, tlo, thi, G, g, ap, ar, av, ak, bp, bv, bk, ku)
            I[HASH] = hash0
            return COMPLEX, taken
        I[SOLVES] += 1
        I[WINDOWS] += 1
        I[WIDTH] += b - a
        F[LAM] = lam_next
        if old == 0:                       # arrive: at its stop exactly
            SF[PB, j], SF[PL, j] = target, lam_next
        else:
            SF[MB, j], SF[ML, j] = 0.0, lam_next
        changed[0] = j
        commit(a, b, dw, changed, 1, XU, SF, SI, OL, ost, BUF, trees, F, I, hr, stops, allslots,
               pp, pc, pv, pk, pcp, pcr, psp, psr, mp, mc, mv, mk, mcp, mcr, msp, msr,
               op, oc, ov, ok_, ocp, ocr, osp, osr)
        if I[BLOCKS] != 0:
            lo, hi = tlo[j] // p, thi[j] // p
            if factor(G, SL, -1, lo, hi, kl, ku, True) < 0 or \
                    factor(G, SR, 1, hi, lo, kl, ku, True) < 0:
                I[BLOCKS] = 0
        ev_lam[taken], ev_joint[taken] = lam_next, j
        ev_code[taken] = (0 if at > 0 else 1) if new != 0 else (2 if at > 0 else 3)
        I[EVENTS] += 1
        I[SINCE] += 1
        taken += 1
        I[ZERO] = I[ZERO] + 1 if dmin <= 1e-14 else 0
        revisit = seen_add(seen, state_key(I, lam_next))
        if not revisit:
            I[NSEEN] += 1
        if _cycles(revisit, I[ZERO], SI.shape[1], I[EVENTS], I[BUDGET]):
            return CYCLE, taken           # the Python side raises CyclingError
    return LIMIT, taken


# -- refresh and set-up -----------------------------------------------------------------------
@njit(cache=True)
def all_rates(ptr, col, val, cond, L, rb, x, mode, lam, rows):
    """Every row of ``rows`` of a map (lazy values in L[rb:rb + 3]) restarts at ``lam`` with
    its rate for x.  O(entries)."""
    for i in rows:
        r = row_rate(ptr, col, val, cond, i, x, mode)
        if r != L[rb + 2, i]:
            L[rb, i] += (lam - L[rb + 1, i]) * L[rb + 2, i]
            L[rb + 1, i] = lam
            L[rb + 2, i] = r


@njit(cache=True)
def refresh(T, S, out_rows):
    """A full solve: x becomes the exact increment of the current modes (one step of
    refinement from the current x: x + A^-1 (b - A x), a pivoted band LU), every rate and
    candidate follows (``out_rows``: the output rows that are kept), and the twisted factors
    are computed afresh.  O(n): done at the start and every so many events so that no drift
    can build up.  Returns False if the system is singular."""
    XU, SF, SI, trees, F, I, par = (S[S_XU], S[S_SF], S[S_SI], S[S_TREES], S[S_F], S[S_I],
                                    T[T_PAR])
    x, d = XU[X], XU[D]
    size = len(x)
    kl, ku = par[KL], par[KU]
    G, W = S[S_G], S[S_W]
    window_system(0, size, G, XU[RHS], x, kl, ku, W, d)
    if not band_solve(W, d, size, kl, ku):
        return False
    lam = F[LAM]
    for c in range(size):
        XU[XB, c] += (lam - XU[XL, c]) * x[c]
        XU[XL, c] = lam
        x[c] += d[c]
    mode = SI[MODE]
    allslots = T[T_ALL]
    pp, pc, pv, pk = T[T_PHI]
    all_rates(pp, pc, pv, pk, SF, PB, x, mode, lam, allslots)
    mp, mc, mv, mk = T[T_MU]
    all_rates(mp, mc, mv, mk, SF, MB, x, mode, lam, allslots)
    op, oc, ov, ok = T[T_OUT]
    all_rates(op, oc, ov, ok, S[S_OUTL], 0, x, mode, lam, out_rows)
    hr = T[T_HR]
    tp, tm = trees[TP], trees[TM]
    tp[:] = 0.0
    tm[:] = 0.0
    for j in range(len(hr)):
        if hr[j]:
            tree_set(tp, j, abs(SF[PR, j]), False)
            tree_set(tm, j, abs(SF[MR, j]), False)
    F[SPREF] = -1.0                         # all candidates, the thresholds the new reference
    new_candidates(allslots, 0, allslots, hr, T[T_STOPS], SI, SF, trees, S[S_BUF][MLIST], F, I)
    I[SINCE] = 0
    p = par[P]
    I[BLOCKS] = 0
    if p > 0:
        nb = S[S_SL].shape[0]
        if factor(G, S[S_SL], -1, 0, nb - 1, kl, ku, False) >= 0 and \
                factor(G, S[S_SR], 1, nb - 1, 0, kl, ku, False) >= 0:
            I[BLOCKS] = 1
    return True


@njit(cache=True)
def tied_slots(S, out):
    """The slots tied with the next event (loadpath.is_tied), in index order, into ``out``;
    returns (count, next load factor, step).  O(k log n)."""
    SF, tc, F = S[S_SF], S[S_TREES][TC], S[S_F]
    lam = F[LAM]
    lam_next = tc[1]
    dmin = lam_next - lam
    nc = tree_below(tc, lam_next + TIE * lam_next + 2e-14, out)
    k = 0
    for t in range(nc):
        j = out[t]
        if _is_tied(SF[CAND, j] - lam, dmin, lam_next):
            out[k] = j
            k += 1
    return k, lam_next, dmin


@njit(cache=True)
def map_row(T, which, i, x, mode):
    """Row i of the phi (0) or mu (1) map times x, plus its offsets."""
    ptr, col, val, cond = T[T_PHI] if which == 0 else T[T_MU]
    return row_rate(ptr, col, val, cond, i, x, mode)


@njit(cache=True)
def setup(T, S):
    """The matrix and right-hand side of the starting modes (every column and row)."""
    size = S[S_XU].shape[1]
    ap, ar, av, ak = T[T_A]
    bp, _, bv, bk = T[T_B]
    mode = S[S_SI][MODE]
    set_columns(S[S_G], ap, ar, av, ak, 0, size - 1, mode, T[T_PAR][KU])
    set_rows(S[S_XU][RHS], bp, bv, bk, 0, size - 1, mode)
