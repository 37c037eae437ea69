"""Hinged-rigid mats on the load path (issue 10): the end state equals the QP end state
assembled independently from the mat's data (pontoon.checks.mat_end_state) with KKT residuals
<= 1e-9, also where locked loops make the moments indeterminate; every locked rotation sits at
its stop and carries a moment of the right sign."""
import os

import numpy as np
import pytest
from hypothesis import given, settings

from pontoon.checks.mat_end_state import end_state
from pontoon.model import Module, Water
from pontoon.model.mat import Mat, MatConnection
from pontoon.model.mat_loads import MatLoads
from pontoon.model.states import JointState
from pontoon.solver import solve
from mat_cases import mats

EXAMPLES = 25 if os.environ.get("CI") else 10


def assert_equals_qp(mat: Mat, result) -> None:
    qp = end_state(mat)
    assert max(qp.kkt.values()) <= 1e-9, qp.kkt
    f = result.final
    w = max(np.abs(f.heave).max(), np.abs(qp.heave).max(), 1e-300)
    arm = max(mat.length.max(), mat.breadth.max())
    assert np.abs(f.heave - qp.heave).max() <= 1e-9 * w
    assert np.abs(f.pitch - qp.pitch).max() <= 1e-9 * w / arm * 2
    assert np.abs(f.roll - qp.roll).max() <= 1e-9 * w / arm * 2
    # the QP's stop multipliers are a sign-correct set of moments for the same displacements
    locked = f.states != 0
    assert np.all(f.states[locked] * qp.stop_multipliers[locked] >= -1e-9 * np.abs(f.moment).max(initial=0.0))


def assert_at_stops_with_moments_that_push(mat: Mat, result) -> None:
    f = result.final
    e = mat.edges
    up, lo = e.lock_positive.ravel(), e.lock_negative.ravel()
    pos, neg = f.states == JointState.LOCKED_POSITIVE, f.states == JointState.LOCKED_NEGATIVE
    rot = max(np.abs(f.rotation).max(initial=0.0), 1e-300)
    assert np.abs(f.rotation[pos] - up[pos]).max(initial=0) <= 1e-12 * rot
    assert np.abs(f.rotation[neg] + lo[neg]).max(initial=0) <= 1e-12 * rot
    free = (f.states == 0) & np.isfinite(up)
    assert np.all(f.rotation[free] <= up[free] * (1 + 1e-12))
    assert np.all(f.rotation[free] >= -lo[free] * (1 + 1e-12))
    tol = 1e-9 * max(np.abs(f.moment).max(initial=0.0), 1e-300)
    det = f.determined
    assert np.all(f.moment[pos & det] >= -tol) and np.all(f.moment[neg & det] <= tol)
    assert np.all(np.abs(f.moment[free]) <= tol)


@settings(max_examples=EXAMPLES)
@given(mat=mats(kinds=("hinged-rigid",), rows=(1, 5), columns=(1, 5)))
def test_hinged_rigid_mat_end_state_equals_independent_qp(mat):
    result = solve(mat)
    assert_at_stops_with_moments_that_push(mat, result)
    assert_equals_qp(mat, result)


@settings(max_examples=EXAMPLES)
@given(mat=mats(kinds=("hinged-rigid", "rigid", "elastic", "hinged"), rows=(2, 4), columns=(2, 4)))
def test_mixed_kinds_mat_end_state_equals_independent_qp(mat):
    result = solve(mat)
    assert_at_stops_with_moments_that_push(mat, result)
    assert_equals_qp(mat, result)


def _loops_case(load=6e4, lock=0.004):
    """3 x 4 mat, hinged-rigid both ways, a heavy load on two central modules and lifts at the
    corners: the centre locks around closed loops (indeterminate moments)."""
    module = Module(2.0, 1.5, 0.6, 0.3)
    f = np.zeros(12)
    f[[5, 6]] = load
    f[[0, 11]] = -0.3 * load
    c = MatConnection("hinged-rigid", lock_positive=lock)
    return Mat.grid(3, 4, module, c, c, loads=MatLoads(12, force=f), water=Water(1000, 9.81),
                    gap=0.05)


def test_locked_loops_on_the_load_path_equal_the_qp_and_are_flagged():
    mat = _loops_case()
    result = solve(mat)
    assert result.final.indeterminate
    assert any("indeterminate" in n for n in result.notes)
    assert len(result.events) >= 8
    assert_at_stops_with_moments_that_push(mat, result)
    assert_equals_qp(mat, result)


def test_section_4_1_10_2_mat_rigid_across_rows_equals_qp():
    from test_mat_chain import section_4_1_10_2
    loads = np.zeros(15)
    loads[7], loads[2], loads[12] = 4e6, -1e6, 5e5
    mat, _ = section_4_1_10_2(loads=loads)
    result = solve(mat)
    assert result.final.indeterminate
    assert_equals_qp(mat, result)


def _mixed_loads_case(trial: int) -> Mat:
    """3 x 4 hinged-rigid mats under proportional loads of both signs (numpy seed 0, the
    ``trial``-th draw): their paths unlock stops inside locked loops."""
    rng = np.random.default_rng(0)
    for _ in range(trial + 1):
        f = rng.uniform(-1, 1, 12) * 3e4 + 1e4
        c = MatConnection("hinged-rigid", lock_positive=float(rng.uniform(0.001, 0.004)),
                          lock_negative=float(rng.uniform(0.001, 0.004)))
    return Mat.grid(3, 4, Module(2.0, 1.5, 0.6, 0.3), c, c, loads=MatLoads(12, force=f),
                    water=Water(1000, 9.81), gap=0.05)


@pytest.mark.parametrize("trial", [3, 4])
def test_unlocks_inside_locked_loops_reach_the_qp_end_state(trial):
    """Unlocks of slots whose moment is indeterminate are decided by the admissible multiplier
    rates (tests/test_mat_rates.py); the end state equals the independent QP's."""
    mat = _mixed_loads_case(trial)
    result = solve(mat)
    assert sum(e.change.startswith("unlock") for e in result.events) >= 4
    assert not any("minimum-norm moment inside" in n for n in result.notes)
    assert_at_stops_with_moments_that_push(mat, result)
    assert_equals_qp(mat, result)
