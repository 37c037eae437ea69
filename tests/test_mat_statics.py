"""Statics of the mat solver: equilibrium of force and of moments about both axes (from the
loads as given, not as the solver assembled them), the resultants across every cut equal to
the statics of the side before it, and the indeterminacy of locked loops (issue 10)."""
import os

import numpy as np
import pytest
from hypothesis import given, settings

from pontoon.formulations.mat_statics import cut_resultants, side_resultants
from pontoon.formulations.rigid_mat import RigidMat
from pontoon.model import Module, Water
from pontoon.model.mat import COLUMN, ROW, Mat, MatConnection
from pontoon.model.mat_loads import MatLoads
from pontoon.solver import solve
from mat_cases import mats

EXAMPLES = 25 if os.environ.get("CI") else 10


def applied(mat: Mat):
    """Total load and its moments about the y axis (x * force) and the x axis (y * force),
    from the loads as the user gave them: centre forces and pressures at the centres, point
    loads where they act, moments as they are."""
    ld = mat.loads
    x, y = mat.centres()
    F = ld.force + ld.pressure * mat.length * mat.breadth
    px, py = x[ld.point_module] + ld.point_x, y[ld.point_module] + ld.point_y
    return (F.sum() + ld.point_force.sum(),
            (F * x).sum() + (ld.point_force * px).sum() + ld.pitch_moment.sum(),
            (F * y).sum() + (ld.point_force * py).sum() + ld.roll_moment.sum())


def buoyancy(mat: Mat, state):
    """The hydrostatic reactions of the displaced modules, from eqs 3.40-3.44 written out here:
    rho g L b z at the centre, rho g L b d GM pitch and roll moments."""
    rg = mat.water.weight_density
    A = rg * mat.length * mat.breadth
    gml = mat.draft / 2 + mat.length ** 2 / (12 * mat.draft) - mat.height / 2
    gmt = mat.draft / 2 + mat.breadth ** 2 / (12 * mat.draft) - mat.height / 2
    x, y = mat.centres()
    R = A * state.heave
    return (R.sum(), (R * x).sum() + (A * mat.draft * gml * state.pitch).sum(),
            (R * y).sum() + (A * mat.draft * gmt * state.roll).sum())


@settings(max_examples=EXAMPLES)
@given(mat=mats())
def test_equilibrium_of_force_and_moments_about_both_axes(mat):
    f = solve(mat).final
    load, react = applied(mat), buoyancy(mat, f)
    x, y = mat.centres()
    size = max(x.max() + mat.length.max(), y.max() + mat.breadth.max())
    scale = np.abs(mat.loads.force).sum() + np.abs(mat.loads.point_force).sum() \
        + np.abs(mat.loads.pressure * mat.length * mat.breadth).sum()
    for what, a, b, s in zip(("force", "moment about y", "moment about x"), load, react,
                             (scale, scale * size, scale * size)):
        assert abs(a - b) <= 1e-9 * s, what


def _cut_resultants_equal_side_statics(mat, f):
    """The resultants across every cut (row and column direction) equal the statics of the
    modules on one side, to 1e-9 of the loads' moment scale."""
    model = RigidMat(mat)
    u = np.stack([f.heave, f.pitch, f.roll], 1).ravel()
    scale = np.abs(model.f).max() * max(mat.length.max(), mat.breadth.max()) * mat.n
    for direction, count in ((ROW, mat.columns), (COLUMN, mat.rows)):
        for after in range(count - 1):
            a = cut_resultants(model, f.moment, f.shear, direction, after)
            b = side_resultants(model, u, direction, after)
            assert np.allclose(a, b, rtol=0, atol=1e-9 * scale), (direction, after)


@settings(max_examples=EXAMPLES)
@given(mat=mats(rows=(2, 5), columns=(2, 5)))
def test_resultants_across_every_cut_equal_the_statics_of_one_side(mat):
    _cut_resultants_equal_side_statics(mat, solve(mat).final)


def _rigid_block(rows, columns, load_at):
    module = Module(2.0, 1.0, 0.5, 0.2)
    f = np.zeros(rows * columns)
    f[load_at] = 100.0
    return Mat.grid(rows, columns, module, MatConnection("rigid"), MatConnection("rigid"),
                    loads=MatLoads(rows * columns, force=f), water=Water(1000, 1), gap=0.1)


@pytest.mark.parametrize("rows, columns, loops", [(2, 2, 1), (3, 3, 4), (2, 4, 3), (1, 5, 0)])
def test_locked_loops_make_the_moments_indeterminate_and_are_counted(rows, columns, loops):
    mat = _rigid_block(rows, columns, 0)
    model = RigidMat(mat)
    mode, comp = model.slots.modes(np.zeros(model.slots.size, int))
    _, _, schur = model.factor(mode, comp)
    assert schur.nullity == 3 * loops        # each closed loop of rigid connectors: 3 redundants
    f = solve(mat).final
    assert f.indeterminate == (loops > 0)
    assert f.determined.all() == (loops == 0)


def test_indeterminate_moments_are_the_minimum_norm_choice():
    """Any other set of moments in equilibrium with the same displacements is larger: adding a
    self-equilibrated set (a null vector of G^T) increases the norm."""
    mat = _rigid_block(3, 3, 4)
    model = RigidMat(mat)
    f = solve(mat).final
    u = np.stack([f.heave, f.pitch, f.roll], 1).ravel()
    mode, comp = model.slots.modes(f.states)
    _, _, null = model.forces(u, mode, comp, probes=1)
    lam = np.concatenate([f.shear, f.moment / model.scale])
    n = null[0]
    assert np.abs(n).max() > 1e-3                      # a self-equilibrated set exists
    assert abs(lam @ n) <= 1e-10 * np.linalg.norm(lam) * np.linalg.norm(n)   # lam is orthogonal to it


def _held_release_case() -> Mat:
    """A 4 x 5 mat, hinged-rigid along the rows and rigid across (every row of five modules a
    locked loop with its neighbours once two of its connectors lock), drawn by ``mats()`` at
    commit 9837f51 under the ``mutation`` profile and written out here without its pressures
    (the failure stayed): up to 98fb965, 28 events, in which slot 8 was held at a stop that
    pulls (no consistent choice of states, pontoon.path.loadpath.resolve, at load factor 0.467
    and again at 0.539) and released at other slots' events (0.508, 0.685) with its pulling
    moment (-0.654, -2.229) still on it: the end state had a free hinge carrying -2.229."""
    force = np.full(20, 50.0)
    force[:10] = [50.0, 109.46215837, -8.2443518, 77.53590036, 149.0, 50.0, -34.1889147, -50.0,
                  50.0, -39.49112964]
    loads = MatLoads(20, force=force, point_module=[0, 0, 8], point_x=[0.0, -0.12427795, 0.0],
                     point_y=[0.0, 0.0, 0.15348163], point_force=[0.0, -1.72994617, 147.48806421])
    along = MatConnection("hinged-rigid", lock_positive=0.0036321, lock_negative=0.00924345,
                          twist_lock_positive=0.00373318, twist_lock_negative=0.001)
    return Mat.grid(4, 5, Module(0.864258, 0.51048943, 0.12372402, 0.06226426), along,
                    MatConnection("rigid"), loads=loads, water=Water(1000, 9.81))


def test_a_held_slot_released_at_another_slot_s_event_keeps_equilibrium():
    """The case that made ``test_resultants_across_every_cut_equal_the_statics_of_one_side``
    fail unmutated at commit 9837f51 (the draws changed with tests/mat_cases.py since): the
    cut resultants of the minimum-norm forces equal the statics of one side only when the
    displacements are an equilibrium with the final joint states.  Up to commit 98fb965 the
    path released a held slot with its pulling moment on it and missed the QP end state by
    3e-4 (seen failing there); d68e9cf (unlocks in locked loops decided by admissible
    multiplier rates) fixed it, and this test keeps it fixed."""
    from pontoon.checks.end_state import check_end_state
    mat = _held_release_case()
    result = solve(mat)
    _cut_resultants_equal_side_statics(mat, result.final)
    assert check_end_state(mat, result).ok
