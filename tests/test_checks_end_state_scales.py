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


def test_a_mat_s_rotation_difference_is_relative_to_its_largest_half_size():
    """check_end_state on a mat (the module docstring): rotations over max(|theta|, |phi|,
    max|z| / the largest arm), the arm half the largest module length or breadth.  A 2 x 3 mat
    of modules 1.5 long and 2.4 broad (arm 1.2, not 0.75) under an even load of 4000 per
    module, which sinks it level: the heave term is the scale, and a pitch error delta of 1e-4
    of it reads 1e-4."""
    from pontoon.model.mat import Mat, MatConnection
    from pontoon.model.mat_loads import MatLoads
    from pontoon.model import Water

    loads = MatLoads(6, force=[4000.0, 4000.0, 4000.0, 4000.0, 4000.0, 4100.0])
    mat = Mat.grid(2, 3, Module(1.5, 2.4, 0.6, 0.3), MatConnection("hinged"),
                   MatConnection("hinged"), loads=loads, water=Water(1000.0, 9.81))
    res = solve(mat)
    check = check_end_state(mat, res)
    assert check.ok, check.summary()
    f, qp = res.final, check.qp
    zs = _amax(qp.heave, f.heave)
    rs = max(_amax(qp.pitch, f.pitch, qp.roll, f.roll), zs / 1.2)
    assert rs == zs / 1.2
    for name in ("pitch", "roll"):
        array = getattr(f, name)
        array[1] += 1e-4 * rs
        got = check_end_state(mat, res).differences[name]
        array[1] -= 1e-4 * rs
        assert got == pytest.approx(1e-4, rel=1e-6), name
