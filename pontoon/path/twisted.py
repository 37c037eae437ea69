"""The exact change of the increment after a mode change, by a twisted block factorization.

A chain's matrix (pontoon.formulations.system, unknowns ordered along the chain, ``p`` per
slot) is block tridiagonal with p x p blocks: row block i couples with i - 1 (``C``) and i + 1
(``B``).  Kept for the current modes (pontoon.path.fast_kernel): the inverses of the Schur
complements of the elimination from the left, ``SL[i] = (D_i - C_i SL[i-1] B_i-1)^-1``, and
from the right, ``SR[i] = (D_i - B_i SR[i+1] C_i+1)^-1`` (block LU without pivoting between
blocks; each block inverted with partial pivoting).  A mode change alters the blocks P..Q of
the unknowns its terms touch; the exact change ``y`` of the increment solves A y = r for the
residual r on those blocks, and with the factors twisted at Q:

    z_P = r_P, z_i = r_i - C_i SL[i-1] z_i-1          (P < i <= Q, new left factors)
    (D_Q - C_Q SL[Q-1] B_Q-1 - B_Q SR[Q+1] C_Q+1) y_Q = z_Q
    y_i = SL[i] (z_i - B_i y_i+1)   (i < Q; z_i = 0 below P),   y_i = -SR[i] C_i y_i-1   (i > Q)

so that y is computed outward from the change at O(p^2) a block, and stops where it has decayed
below round-off (it decays like the correction itself: by about 3.5 a module for hinged rigid
modules); no window is re-solved.  After the change is taken the factors beyond P..Q are
brought up to date outward until they no longer change (their perturbation decays twice as
fast as y).  Every function is O(p^3) per block it touches.

Written for 2 x 2 blocks (w and mu/sc of a joint of rigid modules, the one formulation that takes
this path; beams keep pivoted windows: without pivoting between their 4 x 4 blocks the stiff-beam
case lost 7e-7 in its load factors), as scalar code: it compiles in a fraction of the time of
loops over a block size and runs 3-4 times faster.  Only ``G``, the band storage of
pontoon.path.kernels, is read.
"""
from __future__ import annotations

from numba import njit

#: a block inverse is refused (the caller falls back to a pivoted window) below this
#: reciprocal condition estimate |pivot| / max|entry|
PIVOT_FLOOR = 1e-12
#: factors are up to date where the update changes them by less than this (relative)
SETTLED = 1e-15


@njit(cache=True)
def entry(G, i, c, kl, ku):
    """A[i, c] from the band storage G (0 outside the band)."""
    t = ku + i - c
    if t < 0 or t > kl + ku or c < 0 or c >= G.shape[0]:
        return 0.0
    return G[c, t]


@njit(cache=True)
def blk(G, bi, bj, kl, ku):
    """The 2 x 2 block (bi, bj) of the matrix, row by row."""
    i, c = 2 * bi, 2 * bj
    return (entry(G, i, c, kl, ku), entry(G, i, c + 1, kl, ku), entry(G, i + 1, c, kl, ku),
            entry(G, i + 1, c + 1, kl, ku))


@njit(cache=True)
def inv2(a, b, c, d):
    """(ok, inverse of [[a, b], [c, d]] row by row); not ok when a pivot of partial pivoting is
    below PIVOT_FLOOR of the largest entry."""
    big = max(abs(a), abs(b), abs(c), abs(d))
    p1 = max(abs(a), abs(c))
    det = a * d - b * c
    if big == 0.0 or p1 <= PIVOT_FLOOR * big or abs(det) <= PIVOT_FLOOR * big * p1:
        return False, 0.0, 0.0, 0.0, 0.0
    return True, d / det, -b / det, -c / det, a / det


@njit(cache=True)
def schur(G, i, j, f00, f01, f10, f11, kl, ku):
    """D_i - A_ij F A_ji with F = (f..) (j = i - 1: the left complement with F = SL[i-1]; j =
    i + 1: the right one with F = SR[i+1])."""
    d00, d01, d10, d11 = blk(G, i, i, kl, ku)
    u00, u01, u10, u11 = blk(G, i, j, kl, ku)
    v00, v01, v10, v11 = blk(G, j, i, kl, ku)
    t00, t01 = f00 * v00 + f01 * v10, f00 * v01 + f01 * v11
    t10, t11 = f10 * v00 + f11 * v10, f10 * v01 + f11 * v11
    return (d00 - (u00 * t00 + u01 * t10), d01 - (u00 * t01 + u01 * t11),
            d10 - (u10 * t00 + u11 * t10), d11 - (u10 * t01 + u11 * t11))


@njit(cache=True)
def factor(G, F, side, start, stop, kl, ku, settle):
    """Recompute the factors F (SL for side -1, going right; SR for side +1, going left) from
    block ``start``; beyond ``stop`` (inclusive, in the direction of travel) stop as soon as a
    block changes by less than SETTLED (if ``settle``).  Returns the last block written, or -1
    if a block is singular (F then partly updated: the caller refreshes)."""
    nb = F.shape[0]
    step = 1 if side < 0 else -1
    i = start
    last = start
    while 0 <= i < nb:
        j = i - step
        if 0 <= j < nb:
            s00, s01, s10, s11 = schur(G, i, j, F[j, 0, 0], F[j, 0, 1], F[j, 1, 0], F[j, 1, 1],
                                       kl, ku)
        else:
            s00, s01, s10, s11 = blk(G, i, i, kl, ku)
        ok, n00, n01, n10, n11 = inv2(s00, s01, s10, s11)
        if not ok:
            return -1
        big = max(abs(F[i, 0, 0]), abs(F[i, 0, 1]), abs(F[i, 1, 0]), abs(F[i, 1, 1]))
        diff = max(abs(n00 - F[i, 0, 0]), abs(n01 - F[i, 0, 1]), abs(n10 - F[i, 1, 0]),
                   abs(n11 - F[i, 1, 1]))
        F[i, 0, 0], F[i, 0, 1], F[i, 1, 0], F[i, 1, 1] = n00, n01, n10, n11
        last = i
        past = i >= stop if step > 0 else i <= stop
        if settle and past and diff <= SETTLED * big:
            break
        i += step
    return last


@njit(cache=True)
def quiet(Y, x, i, tol, ymax, count):
    """The count of consecutive unknowns below round-off, after block i of y."""
    for u in (2 * i, 2 * i + 1):
        v = abs(Y[u])
        if v > tol * ymax and v > 1e-14 * abs(x[u]):
            count = 0
        else:
            count += 1
    return count


@njit(cache=True)
def change(G, g, x, SL, SR, P, Q, kl, ku, tol, edge, Ls, Y, y):
    """The exact change y of the increment x for the current modes, whose blocks P..Q changed
    (SL, SR: the factors before the change; the new left factors of P..Q-1 go to ``Ls``).
    Returns (lo, hi, ok): y of the blocks lo..hi in ``y[:2 (hi - lo + 1)]`` (``Y``: work of
    the size of x); y stops where ``edge`` consecutive unknowns are below ``tol`` of its
    largest value (or 1e-14 of x there).  O(1) per block of y."""
    nb = SL.shape[0]
    size = 2 * nb
    # residual on the rows of blocks P..Q, r = g - A x, at its global positions in Y
    for i in range(2 * P, 2 * Q + 2):
        s = g[i]
        for c in range(max(0, i - kl), min(size, i + ku + 1)):
            s -= entry(G, i, c, kl, ku) * x[c]
        Y[i] = s
    # new left factors of P..Q-1 (Ls[i - P]); eliminate r from the left (z in Y)
    s00, s01, s10, s11 = blk(G, P, P, kl, ku)
    if P > 0:
        s00, s01, s10, s11 = schur(G, P, P - 1, SL[P - 1, 0, 0], SL[P - 1, 0, 1],
                                   SL[P - 1, 1, 0], SL[P - 1, 1, 1], kl, ku)
    for i in range(P, Q):
        ok, f00, f01, f10, f11 = inv2(s00, s01, s10, s11)
        if not ok:
            return 0, -1, False
        k = i - P
        Ls[k, 0, 0], Ls[k, 0, 1], Ls[k, 1, 0], Ls[k, 1, 1] = f00, f01, f10, f11
        c00, c01, c10, c11 = blk(G, i + 1, i, kl, ku)          # z_i+1 -= C_i+1 Ls[i] z_i
        z0, z1 = Y[2 * i], Y[2 * i + 1]
        t0, t1 = f00 * z0 + f01 * z1, f10 * z0 + f11 * z1
        Y[2 * i + 2] -= c00 * t0 + c01 * t1
        Y[2 * i + 3] -= c10 * t0 + c11 * t1
        s00, s01, s10, s11 = schur(G, i + 1, i, f00, f01, f10, f11, kl, ku)
    # the twist at Q: (D_Q - C_Q SL[Q-1] B_Q-1 - B_Q SR[Q+1] C_Q+1) y_Q = z_Q
    if Q + 1 < nb:
        b00, b01, b10, b11 = blk(G, Q, Q + 1, kl, ku)
        v00, v01, v10, v11 = blk(G, Q + 1, Q, kl, ku)
        f00, f01, f10, f11 = SR[Q + 1, 0, 0], SR[Q + 1, 0, 1], SR[Q + 1, 1, 0], SR[Q + 1, 1, 1]
        t00, t01 = f00 * v00 + f01 * v10, f00 * v01 + f01 * v11
        t10, t11 = f10 * v00 + f11 * v10, f10 * v01 + f11 * v11
        s00 -= b00 * t00 + b01 * t10
        s01 -= b00 * t01 + b01 * t11
        s10 -= b10 * t00 + b11 * t10
        s11 -= b10 * t01 + b11 * t11
    ok, n00, n01, n10, n11 = inv2(s00, s01, s10, s11)
    if not ok:
        return 0, -1, False
    z0, z1 = Y[2 * Q], Y[2 * Q + 1]
    y0, y1 = n00 * z0 + n01 * z1, n10 * z0 + n11 * z1
    Y[2 * Q], Y[2 * Q + 1] = y0, y1
    ymax = max(abs(y0), abs(y1))
    # left of Q: y_i = SL[i] (z_i - B_i y_i+1), z_i = 0 below P
    lo = Q
    count = 0
    i = Q - 1
    while i >= 0:
        b00, b01, b10, b11 = blk(G, i, i + 1, kl, ku)
        w0, w1 = Y[2 * i + 2], Y[2 * i + 3]
        r0, r1 = -(b00 * w0 + b01 * w1), -(b10 * w0 + b11 * w1)
        if i >= P:
            k = i - P
            r0 += Y[2 * i]
            r1 += Y[2 * i + 1]
            f00, f01, f10, f11 = Ls[k, 0, 0], Ls[k, 0, 1], Ls[k, 1, 0], Ls[k, 1, 1]
        else:
            f00, f01, f10, f11 = SL[i, 0, 0], SL[i, 0, 1], SL[i, 1, 0], SL[i, 1, 1]
        y0, y1 = f00 * r0 + f01 * r1, f10 * r0 + f11 * r1
        Y[2 * i], Y[2 * i + 1] = y0, y1
        ymax = max(ymax, abs(y0), abs(y1))
        lo = i
        if i < P:
            count = quiet(Y, x, i, tol, ymax, count)
            if count >= edge:
                break
        i -= 1
    # right of Q: y_i = -SR[i] C_i y_i-1
    hi = Q
    count = 0
    i = Q + 1
    while i < nb:
        c00, c01, c10, c11 = blk(G, i, i - 1, kl, ku)
        w0, w1 = Y[2 * i - 2], Y[2 * i - 1]
        r0, r1 = c00 * w0 + c01 * w1, c10 * w0 + c11 * w1
        y0 = -(SR[i, 0, 0] * r0 + SR[i, 0, 1] * r1)
        y1 = -(SR[i, 1, 0] * r0 + SR[i, 1, 1] * r1)
        Y[2 * i], Y[2 * i + 1] = y0, y1
        ymax = max(ymax, abs(y0), abs(y1))
        hi = i
        count = quiet(Y, x, i, tol, ymax, count)
        if count >= edge:
            break
        i += 1
    for u in range(2 * lo, 2 * hi + 2):
        y[u - 2 * lo] = Y[u]
    return lo, hi, True
