"""The fast load path's static tables, built from a formulation's terms (vectorized numpy).

pontoon.path.fast.Engine turns the conditional triplets of pontoon.formulations.system.Terms
into the tables the kernels read (pontoon.path.kernels: ``ptr, other, value, cond``, sorted by
one index) and the per-slot spans of unknowns a mode change touches.  O(entries log entries).
"""
from __future__ import annotations

import numpy as np

from pontoon.formulations.system import ALWAYS, Terms


def by_index(index, n, *arrays):
    """Sort entries by ``index`` (stable): (ptr, *arrays sorted)."""
    order = np.argsort(index, kind="stable")
    ptr = np.zeros(n + 1, np.int64)
    np.cumsum(np.bincount(index, minlength=n), out=ptr[1:])
    return (ptr,) + tuple(np.ascontiguousarray(a[order]) for a in arrays)


def unique_pairs(keys, values, n):
    """Unique (key, value) pairs as (ptr by key, values)."""
    keys, values = np.asarray(keys, np.int64), np.asarray(values, np.int64)
    if len(keys) == 0:
        return np.zeros(n + 1, np.int64), np.zeros(0, np.int64)
    m = int(values.max()) + 1
    u = np.sort(keys * m + values)       # by key, then value
    u = u[np.r_[True, u[1:] != u[:-1]]]
    return by_index(u // m, n, u % m)


def conditions(t) -> np.ndarray:
    """A Terms' conditions as one (nnz, 2k) array of (slot, mask) pairs (pontoon.path.kernels)."""
    c = np.empty((len(t.rows), 2 * t.slot.shape[1]), np.int64)
    c[:, 0::2], c[:, 1::2] = t.slot, t.mask
    return c


def conditioned(t):
    """Per entry of a Terms: whether it depends on a mode (a condition that is not ALWAYS)."""
    return ((t.slot >= 0) & ((t.mask & ALWAYS) != ALWAYS)).any(axis=1)


def row_table(M, M0, rows):
    """A map with its offsets as one table by row: (ptr, col (-1: an offset), value, cond)."""
    cm, c0 = conditions(M), conditions(M0)
    k = max(cm.shape[1], c0.shape[1])
    cond = np.full((len(M.rows) + len(M0.rows), k), -1, np.int64)
    cond[:, 1::2] = ALWAYS
    cond[:len(M.rows), :cm.shape[1]] = cm
    cond[len(M.rows):, :c0.shape[1]] = c0
    return by_index(np.r_[M.rows, M0.rows], rows, np.r_[M.cols, np.full(len(M0.rows), -1)],
               np.r_[M.values, M0.values], cond)


def map_tables(M, M0, size, n):
    """A map's tables: by row, rows by column, rows by slot."""
    by_col = unique_pairs(M.cols, M.rows, size)
    ks, kr = [], []
    for t in (M, M0):
        for k in range(t.slot.shape[1]):
            hit = t.slot[:, k] >= 0
            ks.append(t.slot[hit, k])
            kr.append(t.rows[hit])
    return (row_table(M, M0, M.shape[0]), by_col,
            unique_pairs(np.concatenate(ks), np.concatenate(kr), n))


def rows_of(t, keep):
    """The entries of Terms ``t`` in the rows where ``keep`` (the others: no entries)."""
    on = keep[t.rows]
    return Terms(t.rows[on], t.cols[on], t.values[on], t.slot[on], t.mask[on], t.shape)


def spans(terms, n):
    """Per slot, the first and last unknown its matrix and right-hand-side terms touch."""
    keys = []
    for t, idx in ((terms.A, (terms.A.rows, terms.A.cols)), (terms.b, (terms.b.rows,))):
        for k in range(t.slot.shape[1]):
            on = t.slot[:, k] >= 0
            keys += [t.slot[on, k] * terms.size + ix[on] for ix in idx]
    tlo, thi = np.full(n, terms.size, np.int64), np.full(n, -1, np.int64)
    u = np.sort(np.concatenate(keys)) if keys else np.zeros(0, np.int64)
    if len(u):                           # by slot, then unknown: a slot's first and last entry
        slot, ix = u // terms.size, u % terms.size
        first = np.r_[True, slot[1:] != slot[:-1]]
        last = np.r_[slot[1:] != slot[:-1], True]
        tlo[slot[first]], thi[slot[last]] = ix[first], ix[last]
    return tlo, thi
