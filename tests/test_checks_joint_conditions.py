"""``pontoon solve --check``'s joint conditions (pontoon.checks.solution.joint_conditions) at a
rigid and at an elastic joint, which no test checked (the coverage map: their lines executed by
no test): a solved chain passes, and the same end state with the condition broken by 1 % of its
scale fails, naming the joint.  The conditions are the connection's own (thesis section 3.3.1):
a rigid joint does not rotate, an elastic one carries k times its rotation."""
from __future__ import annotations

import numpy as np
import pytest

from pontoon.checks.solution import joint_conditions
from pontoon.model import Connection, Loads, Module, Structure
from pontoon.solver import solve

N = 6
LOADS = Loads(N, centre_forces=[150.0, 0, 0, 40.0, 0, 90.0])


def _solved(connection: Connection):
    s = Structure.uniform(Module(0.6, 0.28, 0.2, 0.03), N, connection, LOADS)
    return s, solve(s, "rigid-modules")


def test_a_rigid_joint_that_rotates_fails_the_check():
    s, res = _solved(Connection("rigid"))
    assert joint_conditions(s, res).ok
    phi = res.final.relative_rotation
    phi[3] = 0.01 * max(np.abs(res.final.displacement).max() / 0.6, 1e-12)
    check = joint_conditions(s, res)
    assert not check.ok and "joint 4 (rigid) rotation" in check.detail


@pytest.mark.parametrize("k", [20.0, 300.0])
def test_an_elastic_joint_whose_moment_is_not_k_phi_fails_the_check(k):
    s, res = _solved(Connection("elastic", stiffness=k))
    assert joint_conditions(s, res).ok
    mu, phi = res.final.moment, res.final.relative_rotation
    assert np.allclose(mu[1:N], k * phi[1:N], rtol=1e-9, atol=1e-12 * np.abs(mu).max())
    mu[2] += 0.01 * np.abs(mu).max()
    check = joint_conditions(s, res)
    assert not check.ok and "joint 3 (elastic) moment - k phi" in check.detail


STOP = 0.04

def _hinged_rigid():
    """Six modules with stops of STOP = 0.04 rad under LOADS: some joints lock, some stay open."""
    s = Structure.uniform(Module(0.6, 0.28, 0.2, 0.03), N, Connection.hinged_rigid(STOP), LOADS)
    res = solve(s, "rigid-modules")
    labels = res.final.labels()
    opened = [j for j in range(1, N) if labels[j] == "open"]
    locked = [j for j in range(1, N) if labels[j].startswith("locked")]
    assert opened and locked, labels
    return s, res, labels, opened, locked


def test_a_hinge_with_a_moment_fails_the_check():
    s, res = _solved(Connection("hinged"))
    assert joint_conditions(s, res).ok
    res.final.moment[2] = 1e-3
    check = joint_conditions(s, res)
    assert not check.ok and check.detail == "worst: joint 3 (hinged) moment 0.001"


@pytest.mark.parametrize("side", [1, -1])
def test_an_open_joint_beyond_either_stop_fails_the_check(side):
    s, res, labels, opened, _ = _hinged_rigid()
    assert joint_conditions(s, res).ok
    j = opened[0]
    res.final.relative_rotation[j] = side * STOP * 1.02          # 2 % beyond the stop
    check = joint_conditions(s, res)
    assert not check.ok
    assert check.detail.startswith(f"worst: joint {j + 1} (open) rotation {side * STOP * 1.02:.6g} "
                                   "beyond its stops")
    assert check.value == pytest.approx(0.02 * STOP / _rotation_scale(s, res), rel=1e-9)


def _rotation_scale(s, res):
    """joint_conditions' rotation scale: max(|phi|, the lock angles, max|w| / shortest module)."""
    f = res.final
    return max(np.abs(f.relative_rotation).max(), STOP,
               np.abs(f.displacement).max() / s.lengths.min())


def test_a_locked_joint_off_its_stop_or_pulling_fails_the_check():
    s, res, labels, _, locked = _hinged_rigid()
    j = locked[0]
    sign = 1.0 if labels[j].endswith("+") else -1.0
    phi, mu = res.final.relative_rotation, res.final.moment
    assert phi[j] == pytest.approx(sign * STOP, abs=1e-12)
    phi[j] = sign * STOP * 0.97                                  # 3 % short of its stop
    check = joint_conditions(s, res)
    assert not check.ok and f"joint {j + 1} ({labels[j]}) rotation" in check.detail
    assert f"off its stop {sign * STOP:.6g}" in check.detail
    phi[j] = sign * STOP
    assert joint_conditions(s, res).ok
    mu[j] = -mu[j]                                                # the moment pulls off the stop
    check = joint_conditions(s, res)
    assert not check.ok and check.detail == f"worst: joint {j + 1} ({labels[j]}) moment {mu[j]:.3g} pulls"
    assert check.value == pytest.approx(abs(mu[j]) / np.abs(mu).max(), rel=1e-12)


def test_a_check_line_states_its_value_tolerance_verdict_and_detail():
    """Check.line, as ``pontoon solve --check`` prints it (docs/user-guide.md section 3): a value
    at its tolerance passes, one above fails."""
    from pontoon.checks.solution import Check
    at = Check("vertical equilibrium", 1e-9, 1e-9, "loads 5")
    assert at.ok and at.line() == "vertical equilibrium: 1.00e-09 (tolerance 1e-09) ok; loads 5"
    above = Check("joint conditions", 2.5e-7, 1e-7, "worst: joint 2")
    assert not above.ok
    assert above.line() == "joint conditions: 2.50e-07 (tolerance 1e-07) FAILED; worst: joint 2"
