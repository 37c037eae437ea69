"""``pontoon solve --check``'s equilibrium and joint checks (pontoon.checks.solution) with data
that is not degenerate: modules of different lengths and breadths, loads of both signs on every
kind of load, a symmetric half, stops of different sizes on the two sides.  The other tests of
these checks use identical modules and equal stops, under which a swapped stop, a dropped length
or the longest module for the shortest cannot be seen (the session-7 degenerate-data sweep,
docs/mutation/hunt-path.md).  Expected values are computed by hand in the docstrings."""
from __future__ import annotations

import numpy as np
import pytest

from pontoon.checks.solution import applied_load, joint_conditions, vertical_equilibrium
from pontoon.model import Connection, Loads, Module, Structure
from pontoon.solver import solve

LENGTHS = (0.5, 1.5, 3.0)


def _three(symmetric_half: bool) -> Structure:
    """Three hinged modules of lengths 0.5, 1.5, 3.0; joint forces 1, -2, 3, 0; centre forces
    4, 5, -6; uniform loads 2, -1, 0.5 per length."""
    mods = [Module(L, 0.3 + 0.1 * i, 0.4, 0.05) for i, L in enumerate(LENGTHS)]
    loads = Loads(3, joint_forces=[1.0, -2.0, 3.0, 0.0], centre_forces=[4.0, 5.0, -6.0],
                  uniform=[2.0, -1.0, 0.5])
    return Structure(mods, [Connection.hinged()] * 2, loads, symmetric_half=symmetric_half)


def test_the_applied_load_sums_every_kind_of_load_times_its_length_and_share():
    """Whole: 1 - 2 + 3 + (4 + 5 - 6) + (2*0.5 - 1*1.5 + 0.5*3.0) = 2 + 3 + 1 = 6; magnitudes
    6 + 15 + (1 + 1.5 + 1.5) = 25.  Symmetric half (the last module counts half): 2 + (4 + 5 - 3)
    + (1 - 1.5 + 0.75) = 8.25; magnitudes 6 + 12 + 3.25 = 21.25."""
    assert applied_load(_three(False)) == pytest.approx((6.0, 25.0), rel=1e-14)
    assert applied_load(_three(True)) == pytest.approx((8.25, 21.25), rel=1e-14)


@pytest.mark.parametrize("half, total", [(False, 25.5), (True, 21.25)])
def test_vertical_equilibrium_holds_on_a_solved_unequal_chain_and_sees_a_1_percent_error(half, total):
    """Unequal modules (K = rho g b differs per module), all loads downward, so the load
    magnitudes sum to the load: joint forces 1, 2, 3 (and 0.5 at the far end of the whole chain,
    0 in a half), centre forces 4, 5, 6, uniform 2, 1, 0.5 per length.  Whole: 6.5 + 15 +
    (1 + 1.5 + 1.5) = 25.5; half (the centre module counts half): 6 + 12 + 3.25 = 21.25.
    Scaling every heave and pitch by 1.01 scales every reaction: the check's value becomes 0.01."""
    mods = [Module(L, 0.3 + 0.1 * i, 0.4, 0.05) for i, L in enumerate(LENGTHS)]
    loads = Loads(3, joint_forces=[1.0, 2.0, 3.0, 0.0 if half else 0.5],
                  centre_forces=[4.0, 5.0, 6.0], uniform=[2.0, 1.0, 0.5])
    s = Structure(mods, [Connection.elastic(40.0)] * 2, loads, symmetric_half=half)
    res = solve(s, "rigid-modules")
    check = vertical_equilibrium(s, res)
    assert check.ok, check.line()
    assert check.detail.startswith(f"loads {total:.6g}, foundation reactions {total:.6g} ")
    res.heave[:] = 1.01 * np.asarray(res.heave)
    res.pitch[:] = 1.01 * np.asarray(res.pitch)
    check = vertical_equilibrium(s, res)
    assert check.value == pytest.approx(0.01, rel=1e-6)
    assert not check.ok


UNEQUAL = (0.6, 0.4, 0.9, 0.5, 0.7, 0.6)          # the shortest module is the second, 0.4


def _chain(connection: Connection, centre_forces) -> tuple[Structure, object]:
    mods = [Module(L, 0.28, 0.2, 0.03) for L in UNEQUAL]
    s = Structure(mods, [connection] * 5, Loads(6, centre_forces=centre_forces))
    return s, solve(s, "rigid-modules")


def test_the_joint_check_holds_each_side_to_its_own_stop():
    """Stops of +0.03 and -0.05 rad (Connection: the joint turns within [-lock_negative,
    +lock_positive]); forces +150 and -150 on modules 2 and 5 lock joints 2 and 3 at +, 5 and 6
    at -, and leave joint 4 open.  A locked + joint sits at +0.03, a locked - one at -0.05; the
    open joint may turn to -0.049 but not to +0.031."""
    s, res = _chain(Connection.hinged_rigid(0.03, 0.05), [0, 150.0, 0, 0, -150.0, 0])
    labels = res.final.labels()
    assert labels[1:6] == ["locked +", "locked +", "open", "locked -", "locked -"], labels
    phi = res.final.relative_rotation
    assert phi[[1, 2, 4, 5]] == pytest.approx([0.03, 0.03, -0.05, -0.05], abs=1e-12)
    assert joint_conditions(s, res).ok
    keep = phi[3]
    phi[3] = -0.049
    assert joint_conditions(s, res).ok, joint_conditions(s, res).detail
    phi[3] = 0.031
    check = joint_conditions(s, res)
    assert not check.ok and check.detail.startswith("worst: joint 4 (open) rotation 0.031 beyond")
    phi[3] = keep
    phi[4] = -0.048
    check = joint_conditions(s, res)
    assert not check.ok
    assert check.detail == "worst: joint 5 (locked -) rotation -0.048 off its stop -0.05"


def test_the_joint_check_s_rotation_scale_uses_the_shortest_module():
    """A rigid chain of unequal modules: no joint turns, so the rotation scale is
    max|displacement| / shortest module = max|w| / 0.4 (the docstring); a rotation of 1e-3 of
    that scale at joint 3 is measured as 1e-3."""
    s, res = _chain(Connection.rigid(), [150.0, 0, 0, 40.0, 0, 90.0])
    f = res.final
    assert joint_conditions(s, res).ok
    scale = np.abs(f.displacement).max() / 0.4
    f.relative_rotation[:] = 0.0
    f.relative_rotation[2] = 1e-3 * scale
    check = joint_conditions(s, res)
    assert check.value == pytest.approx(1e-3, rel=1e-9)
    assert check.detail.startswith("worst: joint 3 (rigid) rotation")
