"""Every field of a mat's end state (pontoon.model.results.MatState) read against a hand
computation: two modules joined rigidly in a row are one rigid body (chapter 3's hydrostatics
per module, eqs 3.40-3.44: A = rho g L b, B = A d GM_L), so a force F on the first module's
centre (x = -L/2 from the body's centre) gives

    heave z0 = F / (2 A),  pitch theta = -F (L/2) / (2 B + 2 A (L/2)^2)   (dz/dx, z down),

module heaves z0 -+ theta L/2, no roll; the connector passes module 2 the shear that its own
foundation balances, A (z0 + theta L/2), and, about the connector, the moment
A z_2 L/2 + B theta (which is 0 for this body); no slot locked, each determined."""
from __future__ import annotations

import numpy as np
import pytest

from pontoon.model import Module
from pontoon.model.mat import Mat, MatConnection
from pontoon.model.mat_loads import MatLoads
from pontoon.solver import solve_mat

L, B_, D, d, F = 2.0, 1.5, 0.6, 0.3, 100.0


def test_a_rigid_pair_s_end_state_is_the_rigid_body_s_by_hand():
    mat = Mat.grid(1, 2, Module(L, B_, D, d), MatConnection("rigid"),
                   loads=MatLoads(2, force=[F, 0.0]))
    result = solve_mat(mat)
    f = result.final
    A = 1000.0 * 9.81 * L * B_
    gm = d / 2 + L**2 / (12 * d) - D / 2                        # eq 3.43
    B = A * d * gm
    z0, theta = F / (2 * A), -F * (L / 2) / (2 * B + 2 * A * (L / 2) ** 2)
    assert f.load_factor == 1.0 and len(result.steps) == 1
    assert f.heave == pytest.approx([z0 - theta * L / 2, z0 + theta * L / 2], rel=1e-12)
    assert f.pitch == pytest.approx([theta, theta], rel=1e-12)
    assert f.roll == pytest.approx([0.0, 0.0], abs=1e-15)
    assert f.rotation == pytest.approx([0.0, 0.0], abs=1e-15)
    z2 = z0 + theta * L / 2
    assert f.shear == pytest.approx([A * z2], rel=1e-12)
    assert abs(A * z2 * L / 2 + B * theta) < 1e-12 * F * L
    assert f.moment == pytest.approx([0.0, 0.0], abs=1e-9 * F * L)
    assert f.states.tolist() == [0, 0] and f.determined.tolist() == [True, True]
    assert not f.indeterminate
    assert (result.row.tolist(), result.column.tolist()) == ([0, 0], [0, 1])
    assert (result.a.tolist(), result.b.tolist(), result.direction.tolist()) == ([0], [1], [0])


def test_a_single_module_answers_each_load_kind_with_its_own_hydrostatic_stiffness():
    """One module, no connector: A z = F, B theta = M_1, C phi = M_2 (eqs 3.40-3.44: B = A d GM_L,
    C = A d GM_T).  A pressure p is the force p L b (so z = p / (rho g)); a point load P at
    (x, y) is P, P x, P y at the centre (MatLoads.generalized)."""
    m = Module(L, B_, D, d)
    A = 1000.0 * 9.81 * L * B_
    Bp = A * d * (d / 2 + L**2 / (12 * d) - D / 2)
    Cr = A * d * (d / 2 + B_**2 / (12 * d) - D / 2)
    f = solve_mat(Mat.grid(1, 2, m, MatConnection("hinged"),
                           loads=MatLoads(2, pressure=[500.0, 500.0]))).final
    assert f.heave == pytest.approx([500.0 / 9810.0] * 2, rel=1e-12)
    assert np.abs(f.pitch).max() < 1e-15 and np.abs(f.roll).max() < 1e-15
    f = solve_mat(Mat.grid(1, 1, m, loads=MatLoads(1, point_module=[0], point_x=[0.4],
                                                   point_y=[-0.3], point_force=[F]))).final
    assert (f.heave[0], f.pitch[0], f.roll[0]) == pytest.approx((F / A, F * 0.4 / Bp,
                                                                 -F * 0.3 / Cr), rel=1e-12)
    f = solve_mat(Mat.grid(1, 1, m, loads=MatLoads(1, pitch_moment=[40.0],
                                                   roll_moment=[-30.0]))).final
    assert (f.heave[0], f.pitch[0], f.roll[0]) == pytest.approx((0.0, 40.0 / Bp, -30.0 / Cr),
                                                                rel=1e-12, abs=1e-15)


def test_an_elastic_pair_is_the_minimum_of_its_energy_assembled_here():
    """Two modules in a row joined by an elastic connector (bending stiffness k), a force F on
    the first: minimise 1/2 (A z_m^2 + B theta_m^2) summed + 1/2 k (theta_1 - theta_2)^2 - F z_1
    - 30 theta_1 subject to the connector's continuity z_1 + theta_1 L/2 = z_2 - theta_2 L/2 (gap 0), a
    KKT system solved with numpy; a pitch moment of 30 on the first loads the spring (F alone
    leaves this pair's connector without moment, as the rigid pair above).  The spring's moment is k times the relative rotation, the
    shear the continuity's multiplier."""
    k = 3000.0
    mat = Mat.grid(1, 2, Module(L, B_, D, d),
                   MatConnection("elastic", stiffness=k, twist_stiffness=500.0),
                   loads=MatLoads(2, force=[F, 0.0], pitch_moment=[30.0, 0.0]))
    f = solve_mat(mat).final
    A = 1000.0 * 9.81 * L * B_
    B = A * d * (d / 2 + L**2 / (12 * d) - D / 2)
    K = np.diag([A, B, A, B]) + k * np.outer([0, 1, 0, -1], [0, 1, 0, -1])
    c = np.array([1.0, L / 2, -1.0, L / 2])
    kkt = np.block([[K, c[:, None]], [c[None, :], np.zeros((1, 1))]])
    z1, t1, z2, t2, lam = np.linalg.solve(kkt, [F, 30.0, 0.0, 0.0, 0.0])
    assert abs(t1 - t2) > 1e-3 * abs(t1)            # the spring is loaded
    assert f.heave == pytest.approx([z1, z2], rel=1e-12)
    assert f.pitch == pytest.approx([t1, t2], rel=1e-12)
    assert abs(f.rotation[0]) == pytest.approx(abs(t1 - t2), rel=1e-12)
    assert abs(f.moment[0]) == pytest.approx(k * abs(t1 - t2), rel=1e-12)
    assert abs(f.shear[0]) == pytest.approx(abs(lam), rel=1e-12)
    assert f.rotation[1] == pytest.approx(0.0, abs=1e-15) and f.moment[1] == pytest.approx(0.0, abs=1e-9)
