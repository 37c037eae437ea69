"""pontoon/reproduction/sections/mat_arrays.py's helpers on hand-made data (no solve): ``response``
(the states at each tabulated load, interpolated between the load path's events) and
``_kept_mirror`` (the mirror residuals that the load position keeps).

The section itself only ever calls ``response`` with loads strictly between 0 and the top load on
real paths, and ``_kept_mirror`` on answers that keep their mirrors to 1e-12: data on which a wrong
index, a wrong clamp or a wrong mirror is invisible. Here a fake load path with three events at
distinct load factors (0.25, 0.6, 1.0), fields that differ by pontoon, by row and column, and by
kind, and loads that fall at zero, inside a segment and exactly on an event."""
from __future__ import annotations

from types import SimpleNamespace

import numpy as np
import pytest

from pontoon.reproduction import mat_cases as mc
from pontoon.reproduction.sections import mat_arrays as ma

N = mc.ROWS * mc.COLUMNS
LAMBDAS = [0.25, 0.6, 1.0]
LOCKED = [1, 3, 4]                       # rotations locked after each event


def _field(kind: int, step: int) -> np.ndarray:
    """A value per pontoon that is not proportional from one step to the next."""
    k = np.arange(N, dtype=float)
    return 1e-3 * (kind + 1) * ((step + 1) * k + (step + 1) ** 2 * np.sin(k + kind))


def _path():
    steps = []
    for j, (lam, n_locked) in enumerate(zip(LAMBDAS, LOCKED)):
        states = np.zeros(2 * 22, dtype=np.int8)
        states[:n_locked] = 1
        steps.append(SimpleNamespace(load_factor=lam, heave=_field(0, j), pitch=_field(1, j),
                                     roll=_field(2, j), states=states))
    return SimpleNamespace(steps=steps)


def test_response_interpolates_each_field_between_the_events_and_counts_the_locks():
    top = 20.0
    loads = [0.0, 2.0, 5.0, 8.0, 12.0, 20.0]       # x = 0, 0.1, 0.25 (event), 0.4, 0.6 (event), 1
    got = ma.response(_path(), loads, top)
    assert len(got) == len(loads)
    lam = [0.0] + LAMBDAS
    for kg, ((z, t, p), n_locked) in zip(loads, got):
        x = kg / top
        for kind, f in enumerate((z, t, p)):
            assert f.shape == (mc.ROWS, mc.COLUMNS)
            # independent: numpy's piecewise-linear interpolation, pontoon by pontoon, from the
            # unloaded state (all zero) through each event's state
            path = np.array([np.zeros(N)] + [_field(kind, j) for j in range(3)])
            want = np.array([np.interp(x, lam, path[:, i]) for i in range(N)])
            assert f.ravel() == pytest.approx(want, abs=1e-15), (kg, kind)
            assert f[1, 3] == want[1 * mc.COLUMNS + 3]       # row-major: pontoon 9 is row 2
        # locked: nothing before the first event; at an event's load, the state after it
        assert n_locked == {0.0: 0, 2.0: 0, 5.0: 1, 8.0: 1, 12.0: 3, 20.0: 4}[kg], kg
    # the unloaded mat has not moved
    assert all(np.all(f == 0.0) for f in got[0][0])


def test_kept_mirror_is_the_residual_of_the_mirrors_the_load_position_keeps():
    """A field symmetric across the rows and not along them: the across residual is 0, the along
    one max|z - z[:, ::-1]| / max|z| = (5 - 1) / 5 = 0.8 (legacy.mat_methods.mirrors)."""
    z = np.tile(np.arange(1.0, 6.0), (mc.ROWS, 1)) * 1e-3
    zero = np.zeros_like(z)
    assert ma._kept_mirror(6, z, zero, zero) == 0.0                 # row 2, column 1: across only
    assert ma._kept_mirror(3, z, zero, zero) == pytest.approx(0.8)  # row 1, column 3: along only
    assert ma._kept_mirror(8, z, zero, zero) == pytest.approx(0.8)  # the centre: both
    # and the transposed case: symmetric along the rows, not across them
    w = np.array([[1.0], [2.0], [4.0]]) * np.ones((1, mc.COLUMNS)) * 1e-3
    assert ma._kept_mirror(3, w, zero, zero) == 0.0
    assert ma._kept_mirror(6, w, zero, zero) == pytest.approx(0.75)  # (4 - 1) / 4
