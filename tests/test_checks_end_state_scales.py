"""check_end_state's relative differences (pontoon.checks.end_state, the module docstring's
scales) on a chain of unequal modules with a gap: a difference of delta planted in the result's
heave, pitch, joint rotation or moment reads delta over the documented scale, computed here from
the docstring.  The other tests use equal modules or read only pass/fail, under which the
shortest arm for the longest, or an arm without its half gap, cannot be seen (session-7
degenerate-data sweep, docs/mutation/hunt-path.md)."""
from __future__ import annotations

import numpy as np
import pytest

from pontoon.checks.end_state import check_end_state
from pontoon.model import Connection, Loads, Module, Structure
from pontoon.solver import solve

pytest.importorskip("clarabel")

LENGTHS = np.array([0.5, 1.6, 0.9, 2.4])
GAP = 0.1
ARMS = (LENGTHS + GAP) / 2                  # 0.3, 0.85, 0.5, 1.25: the joint-to-centre arms


def _solved():
    mods = [Module(L, 0.4, 0.3, 0.06) for L in LENGTHS]
    # a uniform load of 50 on every module sinks them alike; small forces of both signs tilt them
    loads = Loads(4, joint_forces=[3.0, -1.0, 2.0, 0.0, 1.0], centre_forces=[5.0, 0, -2.0, 8.0],
                  uniform=[50.0, 50.0, 50.0, 50.0])
    s = Structure(mods, [Connection.hinged(), Connection.elastic(30.0), Connection.hinged()],
                  loads, gap=GAP)
    return s, solve(s, "rigid-modules")


def _amax(*arrays) -> float:
    return max(float(np.abs(np.asarray(a, float)).max()) for a in arrays)


def test_a_planted_heave_pitch_rotation_or_moment_error_reads_delta_over_its_scale():
    s, res = _solved()
    check = check_end_state(s, res)
    assert check.ok, check.summary()
    qp, f = check.qp, res.final
    # the force scale: the largest hinge force or load; uniform loads count as q L: 50 * 2.4 = 120
    fs = max(_amax(qp.hinge_force, f.end_shear), 8.0, 120.0)
    zs = _amax(qp.heave, res.heave)
    rs = max(_amax(qp.pitch, res.pitch, qp.rotation, f.relative_rotation), zs / ARMS.min())
    ms = max(_amax(qp.moment, f.moment), fs * ARMS.max())
    # the data make the arm terms the scales (else the arms would not be read)
    assert rs == zs / 0.3 and ms == fs * 1.25 and fs == 120.0, (rs, zs, ms, fs)
    for name, array, scale in (("heave", res.heave, zs), ("pitch", res.pitch, rs),
                               ("rotation", f.relative_rotation, rs), ("moment", f.moment, ms)):
        delta = 1e-4 * scale
        array[2] += delta
        got = check_end_state(s, res).differences[name]
        array[2] -= delta
        assert got == pytest.approx(1e-4, rel=1e-6), name
