"""The fast path's small kernels against hand computations, on the interpreted kernels
(pontoon.path.interpreted: the same source as the compiled ones): a terms table's presence rule
and row sums (pontoon.path.kernels' module docstring: entry e present while for every pair
``slot, mask`` with slot >= 0, ``mask & (1 << mode[slot])``; column -1 an offset), the rows a
window or a changed slot touches, the segment trees, local_update's whole-structure and
singular outcomes, and the cycling guard's set (fast_state.seen_add: a key 0 kept as 1)."""
from __future__ import annotations

import numpy as np

from pontoon.path import interpreted

K = interpreted.module("pontoon.path.kernels")
FS = interpreted.module("pontoon.path.fast_state")

# a map of 3 rows over x[0..3]: row 0 = 2 x0 + 5 (offset) + 3 x1 if slot 0 is in mode 1;
# row 1 = 4 x2 if slot 1 is in mode 0 or 2 (mask 0b101); row 2 = 7 x3 - 1 (offset)
PTR = np.array([0, 3, 4, 6])
COL = np.array([0, -1, 1, 2, 3, -1])
VAL = np.array([2.0, 5.0, 3.0, 4.0, 7.0, -1.0])
COND = np.array([[-1, 0], [-1, 0], [0, 0b10], [1, 0b101], [-1, 0], [-1, 0]])


def test_present_reads_every_condition_pair():
    cond = np.array([[0, 0b10, 1, 0b1], [-1, 0, -1, 0]])
    assert K.present(cond, 0, np.array([1, 0]))
    assert not K.present(cond, 0, np.array([0, 0]))        # the first pair fails
    assert not K.present(cond, 0, np.array([1, 1]))        # the second pair fails
    assert K.present(cond, 1, np.array([2, 2]))            # no condition


def test_row_rate_and_row_rate_with_sum_the_present_entries_and_the_offsets():
    x = np.array([1.0, 10.0, 100.0, 1000.0])
    for mode, want in (((1, 0), (2 + 5 + 30, 400, 6999)), ((0, 1), (7, 0, 6999)),
                       ((2, 2), (7, 400, 6999))):
        mode = np.array(mode)
        got = [K.row_rate(PTR, COL, VAL, COND, i, x, mode) for i in range(3)]
        assert got == list(want), mode
    # with delta on the window a = 1.. (d = [0.5, -2]: x1 + 0.5, x2 - 2), nothing outside
    d = np.array([0.5, -2.0])
    mode = np.array([1, 0])
    assert K.row_rate_with(PTR, COL, VAL, COND, 0, x, 1, d, mode) == 2 + 5 + 3 * 10.5
    assert K.row_rate_with(PTR, COL, VAL, COND, 1, x, 1, d, mode) == 4 * 98.0
    assert K.row_rate_with(PTR, COL, VAL, COND, 2, x, 1, d, mode) == 7000 - 1    # outside
    assert K.row_rate_with(PTR, COL, VAL, COND, 2, x, 2, d, mode) == 7 * 998 - 1  # inside


def test_rows_touched_lists_each_row_of_the_window_s_columns_and_of_the_changed_slots_once():
    # rows by column (column c: rows of entries in c) and rows by slot (rows conditioned on s)
    cptr, crow = np.array([0, 1, 2, 3, 4]), np.array([0, 0, 1, 2])
    sptr, srow = np.array([0, 1, 3]), np.array([0, 1, 2])
    stamp, out = np.zeros(3, np.int64), np.full(8, -1)
    k = K.rows_touched(cptr, crow, sptr, srow, 0, 2, np.array([1]), 1, stamp, 5, out)
    assert sorted(out[:k]) == [0, 1, 2] and k == 3          # row 0 once although in 3 lists
    stamp[:] = 0
    k = K.rows_touched(cptr, crow, sptr, srow, 3, 4, np.array([0, 1]), 1, stamp, 6, out)
    assert list(out[:k]) == [2, 0]                # column 3's row, then slot 0's (the first
                                                  # changed one; nchanged = 1: not slot 1)
    stamp[:] = 0
    k = K.rows_touched(cptr, crow, sptr, srow, 3, 4, np.array([0, 1]), 0, stamp, 7, out)
    assert list(out[:k]) == [2]                   # nchanged = 0: no slot read
    assert list(stamp) == [0, 0, 7]
    # a row conditioned on two changed slots comes once: slot 0 -> rows 0, 2; slot 1 -> 1, 2
    stamp[:] = 0
    k = K.rows_touched(cptr, crow, np.array([0, 2, 4]), np.array([0, 2, 1, 2]), 0, 0,
                       np.array([0, 1]), 2, stamp, 8, out)
    assert list(out[:k]) == [0, 2, 1] and list(stamp) == [8, 8, 8]


def test_the_trees_keep_the_minimum_and_the_maximum_and_list_leaves_below_a_limit():
    p = 8
    lo, hi = np.full(2 * p, np.inf), np.full(2 * p, -np.inf)
    values = [5.0, 3.0, 9.0, 1.0, 7.0, 3.0, 8.0, 2.0]
    for leaf, v in enumerate(values):
        K.tree_set(lo, leaf, v, True)
        K.tree_set(hi, leaf, v, False)
    assert lo[1] == 1.0 and hi[1] == 9.0
    K.tree_set(lo, 3, 4.0, True)                  # the minimum leaves: the next is 2.0
    K.tree_set(hi, 2, 0.0, False)
    assert lo[1] == 2.0 and hi[1] == 8.0
    out = np.zeros(p, np.int64)
    k = K.tree_below(lo, 3.0, out)
    assert list(out[:k]) == [1, 5, 7]             # values <= 3, in index order
    assert K.tree_below(lo, 1.0, out) == 0


def _system(size):
    A = np.diag(np.full(size, 4.0)) + np.diag(np.full(size - 1, 1.0), 1) + \
        np.diag(np.full(size - 1, 1.0), -1)
    G = np.zeros((size, 3))                       # kl = ku = 1, G[c, 1 + i - c] = A[i, c]
    for c in range(size):
        for i in range(max(0, c - 1), min(size, c + 2)):
            G[c, 1 + i - c] = A[i, c]
    return A, G


def test_local_update_solves_the_whole_structure_when_the_window_reaches_both_ends():
    size = 6
    A, G = _system(size)
    g = np.arange(1.0, size + 1)
    W, r = np.zeros((size, 4)), np.zeros(size)
    a, b, margin, status, tries = K.local_update(2, 3, 10, G, g, np.zeros(size), 1, 1, 2, 1e-12,
                                                 W, r)
    assert (a, b, margin, status, tries) == (0, size, 10, 1, 1)
    np.testing.assert_allclose(r, np.linalg.solve(A, g), rtol=1e-14)


def test_local_update_reports_a_singular_whole_structure():
    size = 6
    A, G = _system(size)
    G[:, :] = 0.0                                 # no matrix at all
    W, r = np.zeros((size, 4)), np.zeros(size)
    a, b, margin, status, tries = K.local_update(2, 3, 1, G, np.ones(size), np.zeros(size), 1,
                                                 1, 2, 1e-12, W, r)
    # margin 1 (window 1..4) singular, doubled to 2 (0..6, the whole): singular, status -1
    assert (a, b, margin, status, tries) == (0, size, 2, -1, 2)


def _edges_quiet(r, a, b, size, edge, tol):
    """local_update's docstring: delta at both inner edges (``edge`` unknowns) below ``tol``
    times its largest value (x = 0 here, so the 1e-14 of x does not apply)."""
    n, dmax = b - a, np.abs(r).max()
    inner = ([*r[:edge]] if a > 0 else []) + ([*r[n - edge:]] if b < size else [])
    return all(abs(v) <= tol * dmax for v in inner)


def test_local_update_grows_the_margin_by_half_until_the_edges_are_below_the_tolerance():
    size = 80
    A, G = _system(size)
    g = np.zeros(size)
    g[40] = 1.0                                   # a change at unknown 40
    W, r = np.zeros((size, 4)), np.zeros(size)
    got = K.local_update(40, 40, 2, G, g, np.zeros(size), 1, 1, 2, 1e-6, W, r)
    # the same rule by numpy's dense solve of each window: margins 2, 4, 7, 11, ... (m 3 // 2 + 1)
    margin, tries = 2, 0
    while True:
        a, b = 40 - margin, 41 + margin
        tries += 1
        y = np.linalg.solve(A[a:b, a:b], g[a:b])
        if _edges_quiet(y, a, b, size, 2, 1e-6):
            break
        margin = margin * 3 // 2 + 1
    assert got == (a, b, margin, 0, tries) and tries >= 3
    np.testing.assert_allclose(r[:b - a], y, rtol=0, atol=1e-14)


@np.errstate(over="ignore")        # the hash's multiply wraps (pontoon.path.interpreted)
def test_seen_add_keeps_each_key_once_and_a_key_0_as_1():
    table = np.zeros(16, np.int64)
    assert not FS.seen_add(table, 0)
    assert list(np.flatnonzero(table)) != [] and set(table[table != 0]) == {1}
    assert FS.seen_add(table, 0) and FS.seen_add(table, 1)
    keys = [7, -3, 1 << 40, 12345]
    assert [FS.seen_add(table, k) for k in keys] == [False] * 4
    assert [FS.seen_add(table, k) for k in keys] == [True] * 4
    assert sorted(table[table != 0]) == sorted([1] + keys)
    bigger = np.zeros(64, np.int64)
    FS.seen_rehash(table, bigger)
    assert sorted(bigger[bigger != 0]) == sorted([1] + keys)
