"""The QP end-state check's KKT residuals are relative to natural scales, also with no stop active."""
from __future__ import annotations

import numpy as np
import pytest

from pontoon import Connection, Loads, Module, Structure, Water
from pontoon.checks.qp import kkt_residuals, solve_qp
from pontoon.formulations.rigid import RigidModules


def test_no_active_stop_passes_the_kkt_check():
    # found by hypothesis under CI: a uniform load leaves the hinged-rigid joint at phi = 0, both
    # stops inactive and the multipliers at round-off; the check divided by those multipliers
    m = Module(1.0, 1.0, 0.125, 0.125, EI=1000.0)
    st = Structure([m] * 5, [Connection.hinged()] * 3 + [Connection.hinged_rigid(0.015625)],
                   Loads(5, centre_forces=[50.0] * 5), Water(1000.0, 9.81))
    result = solve_qp(RigidModules(st)).check(1e-8)
    assert abs(result.phi[4]) < 1e-12


def test_a_wrong_multiplier_still_fails_complementarity():
    # min 1/2 x^2 - x s.t. x <= 2: the minimiser x = 1 is inside, so a multiplier of 0.5 on the
    # inactive stop breaks both stationarity and complementarity
    P, q = np.array([[1.0]]), np.array([-1.0])
    A, b = np.array([[1.0]]), np.array([2.0])
    good = kkt_residuals(P, q, A, b, 0, np.array([1.0]), np.array([0.0]))
    bad = kkt_residuals(P, q, A, b, 0, np.array([1.0]), np.array([0.5]))
    assert max(good.values()) < 1e-15
    # y * slack = 0.5 * 1, over (multiplier scale max(0.5, |q| / |A|) = 1) x (scale of b: 2)
    assert bad["complementarity"] == pytest.approx(0.25)
    # grad + A^T y = 0 + 0.5, over the force scale 1
    assert bad["stationarity"] == pytest.approx(0.5)
