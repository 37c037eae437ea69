"""pontoon.model.results and pontoon.model.shape on the branches no mapped test executed (the
coverage map of d909b0a): a State's labels without a ``connection`` array, and the rigid-module
shape asked for a step other than the end state."""
from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from pontoon.model import Connection, Loads, Module, Structure
from pontoon.model.results import State
from pontoon.model.shape import module_shapes
from pontoon.solver import solve


def _state(states, axis=False):
    n1 = len(states)
    z = np.zeros(n1)
    return State(1.0, np.array(states), z, np.zeros((n1, 2)), z, z, np.zeros((n1 - 1, 2)),
                 np.zeros((n1 - 1, 2)), axis=axis)


def test_labels_without_connections_take_every_inner_joint_as_hinged_rigid():
    """State.labels' documented default: free ends, every inner joint hinged-rigid ('open',
    'locked +', 'locked -' by its JointState sign), the last joint 'axis' on a symmetric half."""
    assert _state([0, 0, 1, -1, 0]).labels() == ["free end", "open", "locked +", "locked -",
                                                "free end"]
    assert _state([0, -1, 1], axis=True).labels() == ["free end", "locked -", "axis"]
    assert _state([0, 0]).labels() == ["free end", "free end"]
    # 'held': a locked hinged-rigid joint whose stop pulls (pontoon.path.loadpath's rule); an
    # open joint is never held, nor a free end
    s = _state([0, 1, -1, 0, 1, 0])
    s.held = np.array([True, True, True, True, False, False])
    assert s.labels() == ["free end", "held +", "held -", "open", "locked +", "free end"]


def test_the_rigid_shape_is_of_the_end_state_only():
    """Rigid modules keep heave and pitch for the end state only: another step is refused, the
    end state (given or not) is the straight module z_m + theta_m (x - x_m) of chapter 3."""
    m = Module(0.6, 0.28, 0.2, 0.03)
    s = Structure([m, m, m], [Connection.hinged_rigid(0.001)] * 2,
                  Loads(3, centre_forces=[0.0, -30.0, 0.0]))
    r = solve(s, "rigid-modules")
    assert len(r.steps) >= 2
    for other in (r.steps[0], dataclasses.replace(r.final)):
        with pytest.raises(ValueError, match="^rigid modules: the heave and pitch are kept for "
                                             "the end state only$"):
            module_shapes(s, r, other)
    for shapes in (module_shapes(s, r), module_shapes(s, r, r.final)):
        x0 = np.array([0.0, 0.6, 1.2])
        assert np.allclose(shapes.x0, x0) and np.allclose(shapes.x1, x0 + 0.6)
        mid = shapes.at(np.array([0.5]))[:, 0]
        assert np.allclose(mid, r.heave, rtol=0, atol=1e-15)
        assert np.allclose(shapes.s0, r.pitch) and np.allclose(shapes.s1, r.pitch)


@pytest.mark.parametrize("formulation", ["rigid-modules", "beams"])
def test_a_symmetric_half_s_shape_stops_at_the_axis_with_half_the_centre_module(formulation):
    """The module docstring: the half stops at its axis, the centre of its last module, whose
    span is L/2 and ``share`` 1/2; every other module is whole (share 1).  Rigid modules'
    spans include the gaps between them, the beams' have none (chapter 4)."""
    m = Module(0.6, 0.28, 0.2, 0.03, EI=50.0)
    s = Structure.uniform(m, 3, Connection.hinged(), Loads(3, centre_forces=[5.0, 0.0, 8.0]),
                          symmetric_half=True, gap=0.1 if formulation == "rigid-modules" else 0.0)
    shapes = module_shapes(s, solve(s, formulation))
    step = 0.7 if formulation == "rigid-modules" else 0.6
    assert shapes.share.tolist() == [1.0, 1.0, 0.5]
    assert shapes.x0 == pytest.approx([0.0, step, 2 * step], abs=1e-15)
    assert shapes.x1 == pytest.approx([0.6, step + 0.6, 2 * step + 0.3], abs=1e-15)
    assert shapes.length == pytest.approx([0.6, 0.6, 0.3], abs=1e-15)


def test_joint_states_speak_pontoon_s_cond_words_and_pontoon_s_labels():
    """Appendix G line 4 (thesis text line 4339): J$(0) = "fixed (-)", J$(1) = "pin",
    J$(2) = "fixed (+)", indexed by J(I) + 1 with J(I) = -1, 0, 1; docs/results.md's labels
    'locked -', 'open', 'locked +'.  State.conds: rigid and elastic joints keep their names,
    a symmetric half's axis is 'fixed (+)' (J(N) = 1)."""
    from pontoon.model.states import JointState
    assert [JointState(v).cond for v in (-1, 0, 1)] == ["fixed (-)", "pin", "fixed (+)"]
    assert [JointState(v).label for v in (-1, 0, 1)] == ["locked -", "open", "locked +"]
    s = _state([0, 1, 0, -1, 0])
    assert s.conds() == ["pin", "fixed (+)", "pin", "fixed (-)", "pin"]
    s.connection = np.array(["free end", "hinged-rigid", "rigid", "elastic", "free end"],
                            dtype=object)
    assert s.conds() == ["pin", "fixed (+)", "rigid", "elastic", "pin"]
    assert _state([0, 0, 0], axis=True).conds() == ["pin", "pin", "fixed (+)"]


def test_a_joint_s_rotation_is_the_mean_of_its_two_slopes_and_an_end_s_its_one_slope():
    """State.rotation (its docstring) with slopes that differ on the two sides of every joint
    (a test with equal sides, or with zeros, cannot tell the mean from either side)."""
    s = _state([0, 0, 0, 0])
    s.slope = np.array([[9.0, 1.0], [2.0, 4.0], [-3.0, 5.0], [7.0, 9.0]])   # [0, 0], [3, 1]: unused
    np.testing.assert_array_equal(s.rotation, [1.0, 3.0, 1.0, 7.0])
    assert s.slope[0, 0] == 9.0 and s.slope[-1, 1] == 9.0                   # left as given


def test_a_mat_state_is_indeterminate_when_some_slot_s_moment_is_not_fixed_by_statics():
    """MatState.indeterminate: False without ``determined`` and when every slot is determined,
    True when one slot is not (the first, the last)."""
    from pontoon.model.results import MatState
    z = np.zeros(2)
    m = MatState(1.0, np.zeros(4, int), z, z, z, np.zeros(4), np.zeros(4), np.zeros(2))
    assert m.indeterminate is False
    for determined, expected in (([True] * 4, False), ([False, True, True, True], True),
                                 ([True, True, True, False], True)):
        m.determined = np.array(determined)
        assert m.indeterminate is expected


def test_a_span_s_shape_and_its_integral_are_the_cubic_through_its_end_values_and_slopes():
    """ModuleShapes.at and .integral on spans of length 0.5 and 1.5 (not 1 or 2, where L**2 and
    L*2, or L and L**2, coincide) holding two different cubics given by their end values and end
    slopes: the Hermite shape is that cubic, its integral the cubic's (numpy.polynomial, here)."""
    from numpy.polynomial import Polynomial as P
    from pontoon.model.shape import ModuleShapes
    cubics = [P([1.0, 2.0, -3.0, 4.0]), P([-0.5, 0.25, 1.5, -2.0])]
    x0, x1 = np.array([0.3, 0.8]), np.array([0.8, 2.3])
    d = [c.deriv() for c in cubics]
    shapes = ModuleShapes(x0, x1, np.array([c(a) for c, a in zip(cubics, x0)]),
                          np.array([c(b) for c, b in zip(cubics, x1)]),
                          np.array([c(a) for c, a in zip(d, x0)]),
                          np.array([c(b) for c, b in zip(d, x1)]), np.ones(2))
    np.testing.assert_allclose(shapes.length, [0.5, 1.5], rtol=1e-15)
    t = np.array([0.0, 0.2, 0.5, 0.9, 1.0])
    expected = [c(a + (b - a) * t) for c, a, b in zip(cubics, x0, x1)]
    np.testing.assert_allclose(shapes.at(t), expected, rtol=1e-13, atol=1e-13)
    integral = [c.integ()(b) - c.integ()(a) for c, a, b in zip(cubics, x0, x1)]
    np.testing.assert_allclose(shapes.integral(), integral, rtol=1e-13)
