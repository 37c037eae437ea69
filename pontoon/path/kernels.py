"""Compiled kernels of the fast load path (pontoon.path.fast): numba, cached on disk.

Each function says what it costs.  Conventions: a *terms table* is the conditional triplets of
pontoon.formulations.system.Terms sorted by one index, as four arrays ``ptr, other, value,
cond``: the entries of index i are ``ptr[i]:ptr[i+1]``, ``other`` the column (tables by row;
-1: an offset, a constant term of the row) or the row (tables by column), and entry e is
present while for every pair ``slot, mask = cond[e, 2k], cond[e, 2k + 1]`` with slot >= 0,
``mask & (1 << mode[slot])``.  Tables are passed as plain arrays, never as tuples: numba
reference-counts every array of a tuple at each call, which cost more than the work here.

Band storage, by column (each column's band contiguous in memory): the matrix of the current
modes is ``G[c, ku + i - c] = A[i, c]`` (``kl + ku + 1`` per column); a window's LU work array
is ``W[c, kv + i - c]`` with ``kv = kl + ku`` (LAPACK dgbtrf's layout transposed, kl extra
entries per column for the fill of partial pivoting).
"""
from __future__ import annotations

import numpy as np
from numba import njit


@njit(cache=True, inline='always')
def present(cond, e, mode):
    """Whether entry ``e`` of a terms table is present for ``mode``.  O(conditions)."""
    for k in range(0, cond.shape[1], 2):
        s = cond[e, k]
        if s >= 0 and (cond[e, k + 1] & (1 << mode[s])) == 0:
            return False
    return True


# -- the matrix and right-hand side of the current modes -------------------------------------
@njit(cache=True)
def set_columns(G, cptr, row, val, cond, c0, c1, mode, ku):
    """Columns c0..c1 of the band matrix ``G`` evaluated from the matrix terms (by column) for
    ``mode``, summed in table order (the same sums whenever the modes are the same).
    O(entries of those columns)."""
    for c in range(c0, c1 + 1):
        for t in range(G.shape[1]):
            G[c, t] = 0.0
        for e in range(cptr[c], cptr[c + 1]):
            if present(cond, e, mode):
                G[c, ku + row[e] - c] += val[e]


@njit(cache=True)
def set_rows(g, rptr, rval, rcond, r0, r1, mode):
    """Entries r0..r1 of the right-hand side ``g`` from its terms (by row) for ``mode``.
    O(entries of those rows)."""
    for i in range(r0, r1 + 1):
        s = 0.0
        for e in range(rptr[i], rptr[i + 1]):
            if present(rcond, e, mode):
                s += rval[e]
        g[i] = s


# -- the exact change of the increment on a window ----------------------------------------------
@njit(cache=True)
def window_system(a, b, G, g, x, kl, ku, W, r):
    """LU work array ``W`` of the matrix rows and columns a..b-1 (from ``G``) and the residual
    ``r = g - A x`` on rows a..b-1 (x everywhere).  O((b - a) (kl + ku))."""
    n = b - a
    size = len(x)
    kv = kl + ku
    for j in range(n):
        c = a + j
        W[j, :kl] = 0.0
        for t in range(kl + ku + 1):         # row i = c - ku + t
            i = c - ku + t
            W[j, kl + t] = G[c, t] if a <= i < b else 0.0
    for i in range(a, b):
        s = g[i]
        for c in range(max(0, i - kl), min(size, i + ku + 1)):
            s -= G[c, ku + i - c] * x[c]
        r[i - a] = s
    return kv


@njit(cache=True)
def band_solve(W, r, n, kl, ku):
    """Solve the first ``n`` columns of the band system ``W`` (overwritten by its LU) for ``r``
    (overwritten by the solution): LAPACK dgbtf2 + dgbtrs, partial pivoting.  False if a pivot
    is exactly zero.  O(n kl (kl + ku))."""
    kv = kl + ku
    ju = 0
    for j in range(n):
        km = min(kl, n - 1 - j)
        jp = 0
        big = abs(W[j, kv])
        for t in range(1, km + 1):
            if abs(W[j, kv + t]) > big:
                big, jp = abs(W[j, kv + t]), t
        if big == 0.0:
            return False
        ju = max(ju, min(j + ku + jp, n - 1))
        if jp != 0:
            for c in range(j, ju + 1):
                r1, r2 = kv + j + jp - c, kv + j - c
                W[c, r1], W[c, r2] = W[c, r2], W[c, r1]
            r[j], r[j + jp] = r[j + jp], r[j]
        inv = 1.0 / W[j, kv]
        for t in range(1, km + 1):
            W[j, kv + t] *= inv
        for c in range(j + 1, ju + 1):
            u = W[c, kv + j - c]
            if u != 0.0:
                for t in range(1, km + 1):
                    W[c, kv + j + t - c] -= W[j, kv + t] * u
        rj = r[j]
        if rj != 0.0:
            for t in range(1, km + 1):          # forward substitution as we go
                r[j + t] -= W[j, kv + t] * rj
    for j in range(n - 1, -1, -1):              # back substitution, U has bandwidth kv
        r[j] /= W[j, kv]
        rj = r[j]
        if rj != 0.0:
            for i in range(max(0, j - kv), j):
                r[i] -= W[j, kv + i - j] * rj
    return True


@njit(cache=True)
def local_update(t0, t1, margin, G, g, x, kl, ku, edge, tol, W, r):
    """The exact change ``delta`` of the increment ``x`` on a window around the unknowns t0..t1
    whose matrix or right-hand side changed: solve the window's system for its residual with
    delta = 0 outside, growing the margin until delta at both inner edges (``edge`` unknowns)
    is below ``tol`` times its largest value (or 1e-14 of the unknown there): below round-off
    (grown by half each time: the decay is geometric, so the last window is at most 1.5x the
    needed one).  ``W``, ``r``: work arrays for the whole structure.
    Returns (a, b, margin used, status: 0 local, 1 the whole structure, -1 singular, and the
    number of windows solved), delta in r[:b - a].  O(window): the window does not grow with
    the structure, only with the decay length."""
    size = len(x)
    tries = 0
    while True:
        a = max(0, t0 - margin)
        b = min(size, t1 + 1 + margin)
        n = b - a
        tries += 1
        window_system(a, b, G, g, x, kl, ku, W, r)
        whole = a == 0 and b == size
        if not band_solve(W, r, n, kl, ku):
            if whole:
                return a, b, margin, -1, tries
            margin *= 2
            continue
        if whole:
            return a, b, margin, 1, tries
        dmax = 0.0
        for i in range(n):
            dmax = max(dmax, abs(r[i]))
        ok = True
        for k in range(edge):
            if a > 0 and k < n:
                if abs(r[k]) > tol * dmax and abs(r[k]) > 1e-14 * abs(x[a + k]):
                    ok = False
            i = n - 1 - k
            if b < size and i >= 0:
                if abs(r[i]) > tol * dmax and abs(r[i]) > 1e-14 * abs(x[a + i]):
                    ok = False
        if ok:
            return a, b, margin, 0, tries
        margin = margin * 3 // 2 + 1


# -- map rows ---------------------------------------------------------------------------------
@njit(cache=True, inline='always')
def row_rate(ptr, col, val, cond, i, x, mode):
    """Map row i (terms by row; col -1: an offset) times x, plus its offsets.  O(row
    entries)."""
    s = 0.0
    for e in range(ptr[i], ptr[i + 1]):
        if present(cond, e, mode):
            c = col[e]
            s += val[e] * x[c] if c >= 0 else val[e]
    return s


@njit(cache=True)
def row_rate_with(ptr, col, val, cond, i, x, a, d, mode):
    """Map row i times (x + delta), delta = d[c - a] on the window a..a+len(d)-1, 0 outside,
    plus the row's offsets (nothing changed).  O(row entries)."""
    n = len(d)
    s = 0.0
    for e in range(ptr[i], ptr[i + 1]):
        if present(cond, e, mode):
            c = col[e]
            if c < 0:
                s += val[e]
                continue
            v = x[c]
            if a <= c < a + n:
                v += d[c - a]
            s += val[e] * v
    return s


@njit(cache=True, inline='always')
def rows_touched(cptr, crow, sptr, srow, a, b, changed, nchanged, stamp, tick, out):
    """Rows of a map with an entry in columns a..b-1 (``cptr, crow``: rows by column) or
    conditioned on one of the first ``nchanged`` slots of ``changed`` (``sptr, srow``: rows by
    slot), each once (``stamp`` == ``tick`` marks them), written to ``out``; returns their
    number.  O(entries in the window)."""
    k = 0
    for c in range(a, b):
        for e in range(cptr[c], cptr[c + 1]):
            i = crow[e]
            if stamp[i] != tick:
                stamp[i] = tick
                out[k] = i
                k += 1
    for t in range(nchanged):
        s = changed[t]
        for e in range(sptr[s], sptr[s + 1]):
            i = srow[e]
            if stamp[i] != tick:
                stamp[i] = tick
                out[k] = i
                k += 1
    return k


# -- trees: the next event (min) and the largest rates (max) --------------------------------------
@njit(cache=True, inline='always')
def tree_set(tree, leaf, value, is_min):
    """Set a leaf of a segment tree (size 2P, leaves at P..2P-1) and update its ancestors.
    O(log n)."""
    p = len(tree) // 2
    i = leaf + p
    tree[i] = value
    i //= 2
    while i >= 1:
        l, r = tree[2 * i], tree[2 * i + 1]
        v = min(l, r) if is_min else max(l, r)
        if tree[i] == v:
            break
        tree[i] = v
        i //= 2


@njit(cache=True)
def tree_below(tree, limit, out):
    """Leaves of a min tree whose value is <= ``limit``, in index order, into ``out``; returns
    their number.  O(k log n) for k leaves."""
    p = len(tree) // 2
    stack = np.empty(64, np.int64)
    stack[0] = 1
    top = 1
    k = 0
    while top > 0:
        top -= 1
        i = stack[top]
        if tree[i] > limit:
            continue
        if i >= p:
            out[k] = i - p
            k += 1
            continue
        stack[top] = 2 * i + 1       # right below left: leaves come out in index order
        stack[top + 1] = 2 * i
        top += 2
    return k
