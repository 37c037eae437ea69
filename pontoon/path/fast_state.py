"""The fast load path's update rules after a change (numba kernels).

pontoon.path.fast.Engine builds the static tables ``T`` and the mutable state ``S`` with the
fields of pontoon.path.fast_layout; pontoon.path.fast_kernel's entry points unpack them and
call these functions with plain arrays.  ``commit`` is what an accepted change costs: the
accumulated unknowns restart on its window (X: base + (lambda - lambda0) x per unknown), the
rates of the slot rows (phi, mu) and of the mode-dependent output rows that depend on it
restart (only where they changed), and the candidates (the next event load factor of each
slot, ``loadpath.slot_step``, in a segment tree) of the slots whose rates changed:
O(window log n).  ``seen_add`` is the cycling guard's set of visited (load factor, states)
keys.
"""
from __future__ import annotations

import numpy as np
from numba import njit

from pontoon.path.fast_layout import (AFFECTED, BUF_MU, BUF_OUT, BUF_PHI, CAND, HASH, HELD, LAM,
    MARG, MB, ML, MLIST, MODE, MR, NMARG, NMLIST, PB, PL, PR, SM, SMREF, SP, SPREF, STAMP_MU,
    STAMP_PHI, STAMP_SLOT, STATES, TC, TICK, TM, TP, X, XB, XL)
from pontoon.path.kernels import rows_touched, tree_set
from pontoon.path.loadpath import REL_RATE, slot_step

_slot_step = njit(cache=True)(slot_step)


# -- candidates ---------------------------------------------------------------------------------
@njit(cache=True, inline='always')
def marginal(state, pr, mr, spref, smref):
    """Whether the rate a slot's step depends on (phi's, ``pr``, for a free slot, mu's, ``mr``,
    for a locked one) is within 100x of the zero-rate threshold of the reference."""
    if state == 0:
        return 0.01 * spref <= abs(pr) <= 100 * spref
    return 0.01 * smref <= abs(mr) <= 100 * smref


@njit(cache=True)
def new_candidates(aff, k, allslots, hr, stops, SI, SF, trees, mlist, F, I):
    """Candidates of the first k ``aff`` slots: each slot's next event load factor
    (``slot_step`` from the current one, in the min tree) and its marginal flag (``marginal``);
    if the zero-rate thresholds (REL_RATE times the largest hinged-rigid rates: the max trees)
    moved, also of the marginal slots, or of all slots (the thresholds taken as the new
    reference) when they moved beyond 10x of it.  O(k log n), O(n log n) for all.

    Written as one loop with the arrays indexed in it: a helper taking the arrays, even inlined
    by numba, cost ~100 ns a slot in reference counting, 8-10 us an event (benchmarks/README.md)."""
    sp, sm = trees[TP, 1] * REL_RATE + 1e-300, trees[TM, 1] * REL_RATE + 1e-300
    moved = sp != F[SP] or sm != F[SM]
    F[SP], F[SM] = sp, sm
    tc = trees[TC]
    src, nm = aff, 0
    if not (0.1 <= sp / F[SPREF] <= 10 and 0.1 <= sm / F[SMREF] <= 10) or I[NMARG] >= I[NMLIST]:
        F[SPREF], F[SMREF] = sp, sm
        I[NMARG] = 0
        SI[MARG, :] = 0
        src, k = allslots, len(allslots)
    elif moved:
        nm = I[NMARG]
    lam, spref, smref = F[LAM], F[SPREF], F[SMREF]
    for t in range(k + nm):
        if t < k:
            j = src[t]
        else:
            j = mlist[t - k]
            if SI[MARG, j] == 0:
                continue
        if not hr[j]:
            continue
        pr, mr = SF[PR, j], SF[MR, j]
        phi = SF[PB, j] + (lam - SF[PL, j]) * pr
        mu = SF[MB, j] + (lam - SF[ML, j]) * mr
        state = SI[STATES, j]
        c = lam + _slot_step(True, state, SI[HELD, j] != 0, phi, mu, pr, mr, stops[0, j],
                             stops[1, j], sp, sm)
        if c != SF[CAND, j]:
            SF[CAND, j] = c
            tree_set(tc, j, c, True)
        m = marginal(state, pr, mr, spref, smref)
        if m and SI[MARG, j] == 0 and I[NMARG] < I[NMLIST]:
            mlist[I[NMARG]] = j
            I[NMARG] += 1
        SI[MARG, j] = 1 if m else 0


# -- rates after a change of x ---------------------------------------------------------------
@njit(cache=True)
def update_rows(ptr, col, val, cond, cptr, crow, sptr, srow, L, rb, stamp, buf, tick, a, b,
                changed, nc, x, mode, lam, slots, hr, tree, sstamp, aff, k):
    """Rates of the rows of a map (lazy values in ``L[rb:rb + 3]``) that depend on x[a:b] or on
    the ``changed`` slots restart at ``lam``.  ``slots``: the rows are slots (phi: ``rb`` = PB,
    or mu: MB, in SF); the slots whose rate changed are appended (once, ``sstamp``) to ``aff``
    from position k and their |rate| set in the max ``tree``; otherwise the output rows that
    depend on the modes (the others are not kept).  Returns the new count.  O(entries of those
    rows).  Each rate is kernels.row_rate's sum, written out in the loop (see new_candidates:
    an inlined helper taking the arrays costs reference counting per row)."""
    m = rows_touched(cptr, crow, sptr, srow, a, b, changed, nc, stamp, tick, buf)
    for t in range(m):
        i = buf[t]
        r = 0.0
        for e in range(ptr[i], ptr[i + 1]):
            on = True                          # kernels.present
            for q in range(0, cond.shape[1], 2):
                sl = cond[e, q]
                if sl >= 0 and (cond[e, q + 1] & (1 << mode[sl])) == 0:
                    on = False
                    break
            if on:
                c = col[e]
                r += val[e] * x[c] if c >= 0 else val[e]
        old = L[rb + 2, i]
        if r != old:
            L[rb, i] += (lam - L[rb + 1, i]) * old
            L[rb + 1, i] = lam
            L[rb + 2, i] = r
            if slots:
                if hr[i]:
                    tree_set(tree, i, abs(r), False)
                if sstamp[i] != tick:
                    sstamp[i] = tick
                    aff[k] = i
                    k += 1
    return k


@njit(cache=True)
def commit(a, b, d, changed, nc, XU, SF, SI, OL, ost, BUF, trees, F, I, hr, stops, allslots,
           pp, pc, pv, pk, pcp, pcr, psp, psr, mp, mc, mv, mk, mcp, mcr, msp, msr,
           op, oc, ov, ok, ocp, ocr, osp, osr):
    """Commit a local update at the current load factor: the accumulated unknowns restart,
    x[a:b] += d, then the rates of every row that depends on them (or on the first ``nc``
    ``changed`` slots) and the candidates of the slots whose rates changed (and of
    ``changed``).  O(window log n)."""
    lam = F[LAM]
    for i in range(b - a):
        c = a + i
        XU[XB, c] += (lam - XU[XL, c]) * XU[X, c]
        XU[XL, c] = lam
        XU[X, c] += d[i]
    I[TICK] += 1
    tick = I[TICK]
    x, mode, aff, ss = XU[X], SI[MODE], BUF[AFFECTED], SI[STAMP_SLOT]
    k = update_rows(pp, pc, pv, pk, pcp, pcr, psp, psr, SF, PB, SI[STAMP_PHI], BUF[BUF_PHI],
                    tick, a, b, changed, nc, x, mode, lam, True, hr, trees[TP], ss, aff, 0)
    k = update_rows(mp, mc, mv, mk, mcp, mcr, msp, msr, SF, MB, SI[STAMP_MU], BUF[BUF_MU],
                    tick, a, b, changed, nc, x, mode, lam, True, hr, trees[TM], ss, aff, k)
    update_rows(op, oc, ov, ok, ocp, ocr, osp, osr, OL, 0, ost, BUF[BUF_OUT], tick, a, b, changed,
                nc, x, mode, lam, False, hr, trees[TP], ss, aff, k)
    for t in range(nc):
        s = changed[t]
        if ss[s] != tick:
            ss[s] = tick
            aff[k] = s
            k += 1
    new_candidates(aff, k, allslots, hr, stops, SI, SF, trees, BUF[MLIST], F, I)


@njit(cache=True, inline='always')
def state_key(I, lam):
    """The cycling guard's key of (load factor to 12 digits, states): Zobrist hash of the states
    mixed with the bits of the rounded load factor."""
    r = np.empty(1)
    r[0] = np.round(lam, 12)
    return I[HASH] ^ (r.view(np.int64)[0] * 0x5851F42D4C957F2D)


@njit(cache=True)
def seen_add(table, key):
    """Add ``key`` to the set ``table`` (open addressing, linear probing, 0: empty; a key 0 is
    kept as 1; the caller keeps it at most half full); returns whether it was there.
    O(1) expected."""
    if key == 0:
        key = 1
    mask = len(table) - 1
    h = key * -7046029254386353131          # Fibonacci hashing (0x9E3779B97F4A7C15)
    i = (h ^ (h >> 29)) & mask
    while True:
        v = table[i]
        if v == key:
            return True
        if v == 0:
            table[i] = key
            return False
        i = (i + 1) & mask


@njit(cache=True)
def seen_rehash(old, new):
    """Every key of the set ``old`` into the (larger, empty) set ``new``."""
    for v in old:
        if v != 0:
            seen_add(new, v)
