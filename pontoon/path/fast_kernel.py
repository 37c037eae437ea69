"""The event loop of the fast load path, compiled (numba); pontoon.path.fast drives it.

``T`` is the static tables tuple and ``S`` the mutable state tuple built by
pontoon.path.fast.Engine (see there for their fields).  Per event the cost is that of one
window (pontoon.path.kernels.local_update) plus O(window log n) for the candidate tree: it does
not grow with the structure.  The rules are loadpath's (``slot_step``, ``is_tied``,
``contradicts``, ``cycles``), compiled here from the same functions.
"""
from __future__ import annotations

import numpy as np
from numba import njit

from pontoon.model.states import LOCKED
from pontoon.path.kernels import (local_update, present, rebase, row_rate, rows_touched,
                                  tree_below, tree_set)
from pontoon.path.loadpath import REL_RATE, TIE, TOL_FACTOR, contradicts, cycles, is_tied, slot_step

_slot_step = njit(cache=True)(slot_step)
_is_tied = njit(cache=True)(is_tied)
_contradicts = njit(cache=True)(contradicts)
_cycles = njit(cache=True)(cycles)

# indices into the float (F) and integer (I) scalars of the state
LAM, SP, SM, SPREF, SMREF = 0, 1, 2, 3, 4
EVENTS, SOLVES, ZERO, MARGIN, TICK, NMARG, HASH, BUDGET, NHELD, SINCE, WINDOWS, WIDTH = range(12)
FINISH, COMPLEX, LIMIT, SINGULAR, CYCLE = 0, 1, 2, 3, 4


@njit(cache=True, inline='always')
def thresholds(S):
    """(sp, sm) of the current rates: REL_RATE times the largest hinged-rigid rate (max trees)."""
    tp, tm = S[9], S[10]
    return tp[1] * REL_RATE + 1e-300, tm[1] * REL_RATE + 1e-300


@njit(cache=True)
def candidates(T, S, slots, k):
    """Recompute the next event load factor (``slot_step`` from the current one) of the first
    ``k`` of ``slots``, and their marginal flags (a rate within 100x of the zero-rate threshold
    of the reference).  O(k log n)."""
    hr, up, lo = T[12], T[13], T[14]
    states, held = S[2], S[3]
    pb, pl, pr = S[4]
    mb, ml, mr = S[5]
    cand, tc, marg, mlist, F, I = S[7], S[8], S[11], S[12], S[14], S[15]
    lam, sp, sm = F[LAM], F[SP], F[SM]
    p_lo, p_hi, m_lo, m_hi = 0.01 * F[SPREF], 100 * F[SPREF], 0.01 * F[SMREF], 100 * F[SMREF]
    nm = len(mlist)
    for t in range(k):
        j = slots[t]
        phi = pb[j] + (lam - pl[j]) * pr[j]
        mu = mb[j] + (lam - ml[j]) * mr[j]
        step = _slot_step(hr[j], states[j], held[j], phi, mu, pr[j], mr[j], up[j], lo[j], sp, sm)
        c = lam + step
        if c != cand[j]:
            cand[j] = c
            tree_set(tc, j, c, True)
        ap, am = abs(pr[j]), abs(mr[j])
        m = hr[j] and ((p_lo <= ap <= p_hi) or (m_lo <= am <= m_hi))
        if m and not marg[j] and I[NMARG] < nm:
            mlist[I[NMARG]] = j
            I[NMARG] += 1
        marg[j] = m


@njit(cache=True)
def all_candidates(T, S):
    """Every slot's candidate, the thresholds taken as the new reference.  O(n log n)."""
    F, I, marg = S[14], S[15], S[11]
    F[SP], F[SM] = thresholds(S)
    F[SPREF], F[SMREF] = F[SP], F[SM]
    I[NMARG] = 0
    marg[:] = False
    candidates(T, S, np.arange(len(S[2])), len(S[2]))


@njit(cache=True)
def update_map(M, Mc, Ms, lazy, stamp, buf, tick, a, b, changed, x, mode, lam):
    """Rates of one map's rows that depend on x[a:b] or on the ``changed`` slots restart at
    ``lam``; returns how many rows (in ``buf``).  O(entries of those rows)."""
    base, lam0, rate = lazy
    ptr, col, val, slot, mask, optr, oval, oslot, omask = M
    n = rows_touched(Mc, Ms, a, b, changed, stamp, tick, buf)
    for t in range(n):
        i = buf[t]
        r = 0.0
        for e in range(ptr[i], ptr[i + 1]):
            if present(slot, mask, e, mode):
                r += val[e] * x[col[e]]
        for e in range(optr[i], optr[i + 1]):
            if present(oslot, omask, e, mode):
                r += oval[e]
        if r != rate[i]:
            base[i] += (lam - lam0[i]) * rate[i]
            lam0[i] = lam
            rate[i] = r
    return n


@njit(cache=True)
def update_rates(T, S, a, b, changed, affected):
    """After x changed on a..b-1 (and the modes of ``changed``): the rates of every map row that
    depends on them restart at the current load factor; the slots whose phi or mu rows changed
    go to ``affected`` (returns their number).  O(window)."""
    x, mode, F, I = S[0], S[1], S[14], S[15]
    lam = F[LAM]
    hr = T[12]
    tp, tm = S[9], S[10]
    I[TICK] += 1
    n0 = update_map(T[2], T[5], T[8], S[4], S[16], S[19], I[TICK], a, b, changed, x, mode, lam)
    n1 = update_map(T[3], T[6], T[9], S[5], S[17], S[20], I[TICK], a, b, changed, x, mode, lam)
    update_map(T[4], T[7], T[10], S[6], S[18], S[21], I[TICK], a, b, changed, x, mode, lam)
    pr, mr = S[4][2], S[5][2]
    k = 0
    for t in range(n0):
        i = S[19][t]
        if hr[i]:
            tree_set(tp, i, abs(pr[i]), False)
        affected[k] = i
        k += 1
    for t in range(n1):
        i = S[20][t]
        if hr[i]:
            tree_set(tm, i, abs(mr[i]), False)
        affected[k] = i
        k += 1
    return k


@njit(cache=True)
def new_candidates(T, S, affected, k):
    """Candidates of the ``affected`` slots; if the zero-rate thresholds moved, also of the
    marginal slots, or of all slots when they moved beyond 10x of the reference."""
    F, I, marg, mlist = S[14], S[15], S[11], S[12]
    sp, sm = thresholds(S)
    moved = sp != F[SP] or sm != F[SM]
    F[SP], F[SM] = sp, sm
    if not (0.1 <= sp / F[SPREF] <= 10 and 0.1 <= sm / F[SMREF] <= 10) or I[NMARG] >= len(mlist):
        all_candidates(T, S)
        return
    candidates(T, S, affected, k)
    if moved:
        n = I[NMARG]
        for t in range(n):
            j = mlist[t]
            if marg[j]:
                candidates(T, S, mlist[t:t + 1], 1)


@njit(cache=True)
def apply_window(T, S, a, b, d, changed, affected):
    """Commit a local update: x[a:b] += d, then rates and candidates.  O(window log n)."""
    x = S[0]
    for i in range(b - a):
        x[a + i] += d[i]
    k = update_rates(T, S, a, b, changed, affected)
    for s in changed:
        affected[k] = s
        k += 1
    return k


@njit(cache=True)
def state_key(S, lam):
    """The cycling guard's key of (load factor to 12 digits, states): Zobrist hash of the states
    mixed with the bits of the rounded load factor."""
    r = np.empty(1)
    r[0] = np.round(lam, 12)
    return S[15][HASH] ^ (r.view(np.int64)[0] * 0x5851F42D4C957F2D)


@njit(cache=True)
def set_state(T, S, j, new):
    """Slot j's load-path state becomes ``new`` (its mode and the state hash follow)."""
    states, mode, I, zob, base = S[2], S[1], S[15], T[15], T[16]
    I[HASH] ^= zob[j, states[j] + 1] ^ zob[j, new + 1]
    states[j] = new
    mode[j] = LOCKED if new != 0 else base[j]


@njit(cache=True)
def guard(S, lam, dmin, seen):
    """loadpath's cycling rule (``cycles``) on the fast path's state; True: stop."""
    I = S[15]
    I[ZERO] = I[ZERO] + 1 if dmin <= 1e-14 else 0
    key = state_key(S, lam)
    revisit = key in seen
    seen[key] = 1
    return _cycles(revisit, I[ZERO], len(S[2]), I[EVENTS], I[BUDGET])


@njit(cache=True)
def run(T, S, seen, limit, ev_lam, ev_joint, ev_code):
    """Take simple events (one critical slot, nothing held, its obvious change consistent: the
    first trial of loadpath.resolve) until ``limit`` events, the end of the load, or an event
    the Python side must take (COMPLEX: ties, held joints, a contradicted change).  Events go to
    ev_*; code 0/1: lock +/-, 2/3: unlock +/-.  Returns (status, events taken)."""
    A, R, kl, ku, edge, tol = T[0], T[1], T[17], T[18], T[19], T[20]
    tlo, thi, up, lo = T[21], T[22], T[13], T[14]
    x, mode, states = S[0], S[1], S[2]
    pb, pl, pr = S[4]
    mb, ml, mr = S[5]
    cand, tc, F, I = S[7], S[8], S[14], S[15]
    affected, crit = S[22], S[23]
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
        for t in range(nc):
            if _is_tied(cand[crit[t]] - lam, dmin, lam_next):
                k += 1
        if k != 1:
            return COMPLEX, taken
        j = crit[0]
        for t in range(nc):
            if _is_tied(cand[crit[t]] - lam, dmin, lam_next):
                j = crit[t]
        old = states[j]
        if old == 0:
            target = up[j] if pr[j] > 0 else -lo[j]
            at = 1 if target > 0 else -1
            new = at
        else:
            at = old
            new = 0
        old_mode = mode[j]
        hash0 = I[HASH]
        set_state(T, S, j, new)
        a, b, d, margin, status = local_update(tlo[j], thi[j], I[MARGIN], A, R, mode, x, kl, ku,
                                               edge, tol)
        if status < 0:
            states[j], mode[j], I[HASH] = old, old_mode, hash0
            return SINGULAR, taken
        keep = x[a:b].copy()
        x[a:b] += d
        M, Mm = T[2], T[3]
        dphi, dmu = row_rate(M, j, x, mode), row_rate(Mm, j, x, mode)
        x[a:b] = keep
        if _contradicts(new, at, False, dphi, dmu, TOL_FACTOR * F[SP], TOL_FACTOR * F[SM]):
            states[j], mode[j], I[HASH] = old, old_mode, hash0
            return COMPLEX, taken
        I[SOLVES] += 1
        I[WINDOWS] += 1
        I[WIDTH] += b - a
        I[MARGIN] = max(T[23], (7 * margin) // 8)
        F[LAM] = lam_next
        if old == 0:                       # arrive: at its stop exactly
            pb[j], pl[j] = target, lam_next
        else:
            mb[j], ml[j] = 0.0, lam_next
        changed[0] = j
        n = apply_window(T, S, a, b, d, changed, affected)
        new_candidates(T, S, affected, n)
        e = I[EVENTS]
        ev_lam[taken], ev_joint[taken] = lam_next, j
        ev_code[taken] = (0 if at > 0 else 1) if new != 0 else (2 if at > 0 else 3)
        I[EVENTS] = e + 1
        I[SINCE] += 1
        taken += 1
        if guard(S, lam_next, dmin, seen):
            return CYCLE, taken           # the Python side raises CyclingError
    return LIMIT, taken


@njit(cache=True)
def all_rates(M, lazy, x, mode, lam):
    """Every row of a map restarts at ``lam`` with its rate for x.  O(entries)."""
    base, lam0, rate = lazy
    for i in range(len(rate)):
        rebase(base, lam0, rate, i, lam, row_rate(M, i, x, mode))


@njit(cache=True)
def refresh(T, S):
    """A full solve: x becomes the exact increment of the current modes (one step of
    refinement from the current x: x + A^-1 (b - A x)), every rate and candidate follows.
    O(n): done at the start, when a window would cover the structure, and every so many
    events so that no drift can build up.  Returns False if the system is singular."""
    x, mode, F = S[0], S[1], S[14]
    size = len(x)
    a, b, d, margin, status = local_update(0, size - 1, size, T[0], T[1], mode, x, T[17], T[18],
                                           T[19], T[20])
    if status < 0:
        return False
    x += d
    lam = F[LAM]
    all_rates(T[2], S[4], x, mode, lam)
    all_rates(T[3], S[5], x, mode, lam)
    all_rates(T[4], S[6], x, mode, lam)
    hr = T[12]
    pr, mr = S[4][2], S[5][2]
    tp, tm = S[9], S[10]
    tp[:] = 0.0
    tm[:] = 0.0
    for j in range(len(hr)):
        if hr[j]:
            tree_set(tp, j, abs(pr[j]), False)
            tree_set(tm, j, abs(mr[j]), False)
    all_candidates(T, S)
    S[15][SINCE] = 0
    return True


@njit(cache=True)
def tied_slots(S, out):
    """The slots tied with the next event (loadpath.is_tied), in index order, into ``out``;
    returns (count, next load factor, step).  O(k log n)."""
    cand, tc, F = S[7], S[8], S[14]
    lam = F[LAM]
    lam_next = tc[1]
    dmin = lam_next - lam
    nc = tree_below(tc, lam_next + TIE * lam_next + 2e-14, out)
    k = 0
    for t in range(nc):
        j = out[t]
        if _is_tied(cand[j] - lam, dmin, lam_next):
            out[k] = j
            k += 1
    return k, lam_next, dmin
