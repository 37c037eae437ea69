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

(Only the rows and columns of ``G``, the band storage of pontoon.path.kernels, are read.)
"""
from __future__ import annotations

from numba import njit

#: a block inverse is refused (the caller falls back to a pivoted window) below this
#: reciprocal condition estimate |pivot| / max|entry|
PIVOT_FLOOR = 1e-12
#: factors are up to date where the update changes them by less than this (relative)
SETTLED = 1e-15


@njit(cache=True, inline='always')
def entry(G, i, c, kl, ku):
    """A[i, c] from the band storage G (0 outside the band)."""
    t = ku + i - c
    if t < 0 or t > kl + ku:
        return 0.0
    return G[c, t]


# p x p blocks live in 3-d arrays, addressed by (array, index): no views are made (a view is
# reference-counted, which costs more than a 2 x 2 product)
@njit(cache=True, inline='always')
def block(G, bi, bj, p, kl, ku, O, o):
    """O[o] = the p x p block (bi, bj) of the matrix."""
    for r in range(p):
        for c in range(p):
            O[o, r, c] = entry(G, bi * p + r, bj * p + c, kl, ku)


@njit(cache=True, inline='always')
def mul(A, a, B, b, C, c, p):
    """C[c] = A[a] B[b]."""
    for r in range(p):
        for k in range(p):
            s = 0.0
            for t in range(p):
                s += A[a, r, t] * B[b, t, k]
            C[c, r, k] = s


@njit(cache=True, inline='always')
def invert(M, m, O, o, W, w, p):
    """O[o] = M[m]^-1 (Gauss-Jordan, partial pivoting; M kept, W[w] work).  False if a pivot
    is below PIVOT_FLOOR of the largest entry of M[m]."""
    big = 0.0
    for r in range(p):
        for c in range(p):
            W[w, r, c] = M[m, r, c]
            O[o, r, c] = 1.0 if r == c else 0.0
            big = max(big, abs(M[m, r, c]))
    if big == 0.0:
        return False
    for k in range(p):
        piv, best = k, abs(W[w, k, k])
        for r in range(k + 1, p):
            if abs(W[w, r, k]) > best:
                piv, best = r, abs(W[w, r, k])
        if best <= PIVOT_FLOOR * big:
            return False
        if piv != k:
            for c in range(p):
                W[w, k, c], W[w, piv, c] = W[w, piv, c], W[w, k, c]
                O[o, k, c], O[o, piv, c] = O[o, piv, c], O[o, k, c]
        inv = 1.0 / W[w, k, k]
        for c in range(p):
            W[w, k, c] *= inv
            O[o, k, c] *= inv
        for r in range(p):
            if r != k:
                f = W[w, r, k]
                if f != 0.0:
                    for c in range(p):
                        W[w, r, c] -= f * W[w, k, c]
                        O[o, r, c] -= f * O[o, k, c]
    return True


# work slots of W (6, p, p)
_U, _V, _T, _S, _N, _WK = 0, 1, 2, 3, 4, 5


@njit(cache=True, inline='always')
def schur(G, i, side, F, f, p, kl, ku, nb, W):
    """W[_S] = D_i - (coupling) F[f] (coupling): the left (side -1: C_i SL[i-1] B_i-1) or
    right (side +1: B_i SR[i+1] C_i+1) Schur complement of block i; D_i at the end of the
    chain."""
    block(G, i, i, p, kl, ku, W, _S)
    j = i + side
    if j < 0 or j >= nb:
        return
    block(G, i, j, p, kl, ku, W, _U)      # the coupling of row block i to j
    block(G, j, i, p, kl, ku, W, _V)      # of row block j to i
    mul(F, f, W, _V, W, _T, p)
    for r in range(p):
        for c in range(p):
            s = 0.0
            for k in range(p):
                s += W[_U, r, k] * W[_T, k, c]
            W[_S, r, c] -= s


@njit(cache=True, inline='always')
def _factor(G, F, side, start, stop, p, kl, ku, W, settle):
    """Recompute the factors F (SL for side -1, going right; SR for side +1, going left) from
    block ``start``; beyond ``stop`` (inclusive, in the direction of travel) stop as soon as a
    block changes by less than SETTLED (if ``settle``).  Returns the last block written, or -1
    if a block is singular (F then partly updated: the caller refreshes)."""
    nb = F.shape[0]
    step = 1 if side < 0 else -1
    i = start
    last = start
    while 0 <= i < nb:
        prev = i - step if 0 <= i - step < nb else i
        schur(G, i, side, F, prev, p, kl, ku, nb, W)
        if not invert(W, _S, W, _N, W, _WK, p):
            return -1
        diff, big = 0.0, 0.0
        for r in range(p):
            for c in range(p):
                diff = max(diff, abs(W[_N, r, c] - F[i, r, c]))
                big = max(big, abs(F[i, r, c]))
                F[i, r, c] = W[_N, r, c]
        last = i
        past = i >= stop if step > 0 else i <= stop
        if settle and past and diff <= SETTLED * big:
            break
        i += step
    return last


@njit(cache=True, inline='always')
def quiet(Y, x, i, p, tol, ymax, count):
    """The count of consecutive unknowns below round-off, after block i of y."""
    for a in range(p):
        u = i * p + a
        v = abs(Y[u])
        if v > tol * ymax and v > 1e-14 * abs(x[u]):
            count = 0
        else:
            count += 1
    return count


@njit(cache=True, inline='always')
def _change(G, g, x, SL, SR, P, Q, p, kl, ku, tol, edge, W, Ls, Y, y):
    """The exact change y of the increment x for the current modes, whose blocks P..Q changed
    (SL, SR: the factors before the change; the new left factors of P..Q-1 go to ``Ls``).
    Returns (lo, hi, ok): y of the blocks lo..hi in ``y[:(hi - lo + 1) p]`` (``Y``: work of
    the size of x); y stops where ``edge`` consecutive unknowns are below ``tol`` of its
    largest value (or 1e-14 of x there).  O(p^2) per block of y."""
    nb = SL.shape[0]
    size = nb * p
    # residual on the rows of blocks P..Q, r = g - A x, at its global positions in Y
    for i in range(P * p, (Q + 1) * p):
        s = g[i]
        for c in range(max(0, i - kl), min(size, i + ku + 1)):
            s -= entry(G, i, c, kl, ku) * x[c]
        Y[i] = s
    # new left factors of P..Q-1 (Ls[i - P]); eliminate r from the left: z in Y
    for i in range(P, Q + 1):
        if i > P:
            schur(G, i, -1, Ls, i - 1 - P, p, kl, ku, nb, W)
        else:
            schur(G, i, -1, SL, max(i - 1, 0), p, kl, ku, nb, W)
        if i == Q:
            break
        if not invert(W, _S, Ls, i - P, W, _WK, p):
            return 0, -1, False
        block(G, i + 1, i, p, kl, ku, W, _U)              # z_i+1 -= C_i+1 Ls[i] z_i
        for a in range(p):
            t = 0.0
            for b in range(p):
                t += Ls[i - P, a, b] * Y[i * p + b]
            W[_T, 0, a] = t
        for a in range(p):
            t = 0.0
            for b in range(p):
                t += W[_U, a, b] * W[_T, 0, b]
            Y[(i + 1) * p + a] -= t
    # the twist at Q: W[_S] holds D_Q - C_Q SL[Q-1] B_Q-1; subtract B_Q SR[Q+1] C_Q+1
    if Q + 1 < nb:
        block(G, Q, Q + 1, p, kl, ku, W, _U)
        block(G, Q + 1, Q, p, kl, ku, W, _V)
        mul(SR, Q + 1, W, _V, W, _T, p)
        for a in range(p):
            for b in range(p):
                s = 0.0
                for k in range(p):
                    s += W[_U, a, k] * W[_T, k, b]
                W[_S, a, b] -= s
    if not invert(W, _S, W, _N, W, _WK, p):
        return 0, -1, False
    for a in range(p):
        t = 0.0
        for b in range(p):
            t += W[_N, a, b] * Y[Q * p + b]
        W[_T, 0, a] = t
    ymax = 0.0
    for a in range(p):
        Y[Q * p + a] = W[_T, 0, a]
        ymax = max(ymax, abs(W[_T, 0, a]))
    # left of Q: y_i = SL[i] (z_i - B_i y_i+1), z_i = 0 below P
    lo = Q
    count = 0
    i = Q - 1
    while i >= 0:
        block(G, i, i + 1, p, kl, ku, W, _U)              # B_i
        for a in range(p):
            t = Y[i * p + a] if i >= P else 0.0
            for b in range(p):
                t -= W[_U, a, b] * Y[(i + 1) * p + b]
            W[_T, 0, a] = t
        for a in range(p):
            t = 0.0
            if i >= P:
                for b in range(p):
                    t += Ls[i - P, a, b] * W[_T, 0, b]
            else:
                for b in range(p):
                    t += SL[i, a, b] * W[_T, 0, b]
            Y[i * p + a] = t
            ymax = max(ymax, abs(t))
        lo = i
        if i < P:
            count = quiet(Y, x, i, p, tol, ymax, count)
            if count >= edge:
                break
        i -= 1
    # right of Q: y_i = -SR[i] C_i y_i-1
    hi = Q
    count = 0
    i = Q + 1
    while i < nb:
        block(G, i, i - 1, p, kl, ku, W, _U)              # C_i
        for a in range(p):
            t = 0.0
            for b in range(p):
                t += W[_U, a, b] * Y[(i - 1) * p + b]
            W[_T, 0, a] = t
        for a in range(p):
            t = 0.0
            for b in range(p):
                t -= SR[i, a, b] * W[_T, 0, b]
            Y[i * p + a] = t
            ymax = max(ymax, abs(t))
        hi = i
        count = quiet(Y, x, i, p, tol, ymax, count)
        if count >= edge:
            break
        i += 1
    for u in range(lo * p, (hi + 1) * p):
        y[u - lo * p] = Y[u]
    return lo, hi, True


# the block size as a constant where it is known (2: rigid modules, 4: beams): the small loops
# are then unrolled (3-4x faster than with p a variable)
@njit(cache=True)
def factor(G, F, side, start, stop, p, kl, ku, W, settle):
    """_factor (see there) for p unknowns per block."""
    if p == 2:
        return _factor(G, F, side, start, stop, 2, kl, ku, W, settle)
    if p == 4:
        return _factor(G, F, side, start, stop, 4, kl, ku, W, settle)
    return _factor(G, F, side, start, stop, p, kl, ku, W, settle)


@njit(cache=True)
def change(G, g, x, SL, SR, P, Q, p, kl, ku, tol, edge, W, Ls, Y, y):
    """_change (see there) for p unknowns per block."""
    if p == 2:
        return _change(G, g, x, SL, SR, P, Q, 2, kl, ku, tol, edge, W, Ls, Y, y)
    if p == 4:
        return _change(G, g, x, SL, SR, P, Q, 4, kl, ku, tol, edge, W, Ls, Y, y)
    return _change(G, g, x, SL, SR, P, Q, p, kl, ku, tol, edge, W, Ls, Y, y)
