"""Compiled kernels of the fast load path (pontoon.path.fast): numba, cached on disk.

Each function says what it costs.  Conventions: a *terms table* is the conditional triplets of
pontoon.formulations.system.Terms sorted by one index, as ``(ptr, other, value, slot, mask)``:
the entries of index i are ``ptr[i]:ptr[i+1]``, ``other`` the column (tables by row) or the row
(tables by column), and entry e is present while every ``slot[e, k] >= 0`` has
``mask[e, k] & (1 << mode[slot[e, k]])``.  Band storage is LAPACK's for an LU with partial
pivoting (dgbtrf): ``A[i, j]`` at ``ab[kl + ku + i - j, j]``, with kl extra rows for the fill.
"""
from __future__ import annotations

import numpy as np
from numba import njit

from pontoon.path.loadpath import slot_step

_slot_step = njit(cache=True)(slot_step)


@njit(cache=True, inline='always')
def present(slot, mask, e, mode):
    """Whether entry ``e`` of a terms table is present for ``mode``.  O(conditions)."""
    for k in range(slot.shape[1]):
        s = slot[e, k]
        if s >= 0 and (mask[e, k] & (1 << mode[s])) == 0:
            return False
    return True


@njit(cache=True)
def band_solve(ab, b, kl, ku):
    """Solve the band system in ``ab`` (overwritten by its LU) for ``b`` (overwritten by the
    solution): LAPACK dgbtf2 + dgbtrs, partial pivoting.  False if a pivot is exactly zero.
    O(n kl (kl + ku))."""
    n = ab.shape[1]
    kv = kl + ku
    ju = 0
    for j in range(n):
        km = min(kl, n - 1 - j)
        jp = 0
        big = abs(ab[kv, j])
        for t in range(1, km + 1):
            if abs(ab[kv + t, j]) > big:
                big, jp = abs(ab[kv + t, j]), t
        if big == 0.0:
            return False
        ju = max(ju, min(j + ku + jp, n - 1))
        if jp != 0:
            for c in range(j, ju + 1):
                r1, r2 = kv + jp + j - c, kv + j - c
                ab[r1, c], ab[r2, c] = ab[r2, c], ab[r1, c]
            b[j], b[j + jp] = b[j + jp], b[j]
        piv = ab[kv, j]
        for t in range(1, km + 1):
            ab[kv + t, j] /= piv
        for c in range(j + 1, ju + 1):
            u = ab[kv + j - c, c]
            if u != 0.0:
                for t in range(1, km + 1):
                    ab[kv + t + j - c, c] -= ab[kv + t, j] * u
        for t in range(1, km + 1):          # forward substitution as we go
            b[j + t] -= ab[kv + t, j] * b[j]
    for j in range(n - 1, -1, -1):          # back substitution, U has bandwidth kv
        b[j] /= ab[kv, j]
        bj = b[j]
        for i in range(max(0, j - kv), j):
            b[i] -= ab[kv + i - j, j] * bj
    return True


@njit(cache=True)
def window_system(a, b, A, rhs, mode, x, kl, ku):
    """Band storage of the matrix rows and columns a..b-1 for ``mode`` and the residual
    ``rhs - A x`` on rows a..b-1 (x everywhere).  ``A``: matrix terms by column, ``rhs``:
    right-hand-side terms by row.  O((b - a) entries per column)."""
    cptr, row, val, slot, mask = A
    n = b - a
    kv = kl + ku
    ab = np.zeros((2 * kl + ku + 1, n))
    r = np.zeros(n)
    size = len(cptr) - 1
    for c in range(max(0, a - ku), min(size, b + kl)):
        xc = x[c]
        inside = a <= c < b
        for e in range(cptr[c], cptr[c + 1]):
            i = row[e]
            if i < a or i >= b or not present(slot, mask, e, mode):
                continue
            r[i - a] -= val[e] * xc
            if inside:
                ab[kv + i - c, c - a] += val[e]
    rptr, _, rval, rslot, rmask = rhs
    for i in range(a, b):
        for e in range(rptr[i], rptr[i + 1]):
            if present(rslot, rmask, e, mode):
                r[i - a] += rval[e]
    return ab, r


@njit(cache=True)
def local_update(t0, t1, margin, A, rhs, mode, x, kl, ku, edge, tol):
    """The exact change ``delta`` of the increment ``x`` on a window around the unknowns t0..t1
    that a mode change touched: solve the window's system for its residual with delta = 0
    outside, growing the margin until delta at both inner edges (``edge`` unknowns) is below
    ``tol`` times its largest value (or 1e-14 of the unknown there): below round-off (grown by
    half each time: the decay is geometric, so the last window is at most 1.5x the needed one).
    Returns
    (a, b, delta, margin used, status: 0 local, 1 the whole structure, -1 singular).
    O(window): the window does not grow with the structure, only with the decay length."""
    size = len(x)
    while True:
        a = max(0, t0 - margin)
        b = min(size, t1 + 1 + margin)
        ab, d = window_system(a, b, A, rhs, mode, x, kl, ku)
        whole = a == 0 and b == size
        if not band_solve(ab, d, kl, ku):
            if whole:
                return a, b, d, margin, -1
            margin *= 2
            continue
        if whole:
            return a, b, d, margin, 1
        dmax = 0.0
        for i in range(b - a):
            dmax = max(dmax, abs(d[i]))
        ok = True
        for k in range(edge):
            for i in (k, b - a - 1 - k):
                if (i == k and a == 0) or (i != k and b == size) or i < 0 or i >= b - a:
                    continue
                if abs(d[i]) > tol * dmax and abs(d[i]) > 1e-14 * abs(x[a + i]):
                    ok = False
        if ok:
            return a, b, d, margin, 0
        margin = margin * 3 // 2 + 1


@njit(cache=True, inline='always')
def row_rate(M, i, x, mode):
    """Map row i (terms by row ``M``) times x, plus the row's offsets.  O(row entries)."""
    ptr, col, val, slot, mask, optr, oval, oslot, omask = M
    s = 0.0
    for e in range(ptr[i], ptr[i + 1]):
        if present(slot, mask, e, mode):
            s += val[e] * x[col[e]]
    for e in range(optr[i], optr[i + 1]):
        if present(oslot, omask, e, mode):
            s += oval[e]
    return s


@njit(cache=True)
def rows_touched(Mc, Ms, a, b, changed, stamp, tick, out):
    """Rows of a map with an entry in columns a..b-1 (``Mc``: rows by column) or conditioned on
    a slot in ``changed`` (``Ms``: rows by slot), each once (``stamp`` == ``tick`` marks them),
    written to ``out``; returns their number.  O(entries in the window)."""
    cptr, crow = Mc
    sptr, srow = Ms
    k = 0
    for c in range(a, b):
        for e in range(cptr[c], cptr[c + 1]):
            i = crow[e]
            if stamp[i] != tick:
                stamp[i] = tick
                out[k] = i
                k += 1
    for s in changed:
        for e in range(sptr[s], sptr[s + 1]):
            i = srow[e]
            if stamp[i] != tick:
                stamp[i] = tick
                out[k] = i
                k += 1
    return k


@njit(cache=True, inline='always')
def rebase(base, lam0, rate, i, lam, new_rate):
    """The lazily accumulated value base + (lambda - lam0) rate of entry i restarts at
    ``lam`` with ``new_rate``.  O(1)."""
    if new_rate != rate[i]:
        base[i] += (lam - lam0[i]) * rate[i]
        lam0[i] = lam
        rate[i] = new_rate


@njit(cache=True, inline='always')
def value_at(base, lam0, rate, i, lam):
    return base[i] + (lam - lam0[i]) * rate[i]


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
def tree_build(tree, values, is_min):
    """Fill a segment tree from ``values``.  O(n)."""
    p = len(tree) // 2
    fill = np.inf if is_min else 0.0
    tree[:] = fill
    tree[p:p + len(values)] = values
    for i in range(p - 1, 0, -1):
        tree[i] = min(tree[2 * i], tree[2 * i + 1]) if is_min else max(tree[2 * i], tree[2 * i + 1])


@njit(cache=True)
def tree_below(tree, limit, out):
    """Leaves of a min tree whose value is <= ``limit``, in index order, into ``out``; returns
    their number.  O(k log n) for k leaves."""
    p = len(tree) // 2
    stack = np.empty(64, np.int64)
    top = 0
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
