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
