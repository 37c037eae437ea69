"""The model's views of a chain with non-degenerate data (session 7, degenerate-data sweep).

Each test gives every argument and every input field a value that a changed line would treat
differently: distinct modules and connections (a mirror that does not reverse them is seen),
every load kind non-zero and asymmetric with moments of both signs (a sign or a swapped field is
seen), lengths other than 1 and 2, one joint of every kind with asymmetric stops.  The expected
values are written by hand from the docstrings (pontoon.model.structure, pontoon.model.chain,
pontoon.model.states) and eq 3.20's joint numbering (joint j between modules j-1 and j).
"""
import numpy as np

from pontoon.model import Connection, Loads, Module, Structure
from pontoon.model.chain import chain_slots, joint_connections
from pontoon.model.states import FREE, LOCKED, SPRING, JointState

SHORT = Module(0.6, 0.28, 0.2, 0.03)
LONG = Module(0.9, 0.3, 0.2, 0.04)
WIDE = Module(0.75, 0.4, 0.2, 0.03)


def _mixed() -> Structure:
    """Six modules, joints 1..5: rigid, elastic k = 4, elastic k = 0 (a hinge), hinged-rigid
    with stops +0.01 / -0.03, hinged."""
    cons = [Connection.rigid(), Connection.elastic(4.0), Connection.elastic(0.0),
            Connection.hinged_rigid(0.01, 0.03), Connection.hinged()]
    return Structure([SHORT, LONG, WIDE, SHORT, LONG, WIDE], cons, Loads(6))


def test_chain_slots_give_each_joint_kind_its_mode_compliance_and_stops():
    s = chain_slots(_mixed())
    assert s.size == 7
    np.testing.assert_array_equal(s.base, [FREE, LOCKED, SPRING, FREE, FREE, FREE, FREE])
    np.testing.assert_array_equal(s.compliance, [0, 0, 0.25, 0, 0, 0, 0])      # 1/k, k = 4
    np.testing.assert_array_equal(s.hinged_rigid, [0, 0, 0, 0, 1, 0, 0])
    np.testing.assert_array_equal(s.lock_positive, [np.inf] * 4 + [0.01, np.inf, np.inf])
    np.testing.assert_array_equal(s.lock_negative, [np.inf] * 4 + [0.03, np.inf, np.inf])
    # only the hinged-rigid joint changes with its state: LOCKED when at either stop
    for state in (JointState.FREE, 1, -1):
        mode, compliance = s.modes(np.full(7, state))
        expected = s.base.copy()
        expected[4] = FREE if state == JointState.FREE else LOCKED
        np.testing.assert_array_equal(mode, expected)
        assert compliance is s.compliance


def test_a_symmetric_half_locks_its_axis_joint_and_names_it():
    m = [SHORT, LONG, WIDE]
    half = Structure(m, [Connection.elastic(4.0), Connection.hinged()], Loads(3),
                     symmetric_half=True)
    whole = Structure(m, [Connection.elastic(4.0), Connection.hinged()], Loads(3))
    np.testing.assert_array_equal(chain_slots(half).base, [FREE, SPRING, FREE, LOCKED])
    np.testing.assert_array_equal(chain_slots(whole).base, [FREE, SPRING, FREE, FREE])
    assert list(joint_connections(half)) == ["free end", "elastic", "hinged", "axis"]
    assert list(joint_connections(whole)) == ["free end", "elastic", "hinged", "free end"]
    assert list(joint_connections(_mixed())) == ["free end", "rigid", "elastic", "elastic",
                                                 "hinged-rigid", "hinged", "free end"]


def test_the_mirror_of_a_half_reverses_modules_connections_and_loads_with_moments_negated():
    """Structure.mirrored: the half's modules 1..n then n-1..1, connections 1..n-1 then n-1..1;
    forces mirrored, moments (conjugate to the slope) mirrored and negated; the axis module's
    loads once.  Joint n of a half must be unloaded (it lies beyond the axis)."""
    loads = Loads(3, joint_forces=[1.0, 2.0, 3.0, 0.0], joint_moments=[0.5, -0.7, 0.9, 0.0],
                  centre_forces=[4.0, 5.0, 6.0], centre_moments=[0.2, -0.3, 0.0],
                  uniform=[7.0, 8.0, 9.0])
    cons = [Connection.elastic(4.0), Connection.hinged_rigid(0.01, 0.03)]
    half = Structure([SHORT, LONG, WIDE], cons, loads, gap=0.01, symmetric_half=True)
    whole = half.mirrored()
    assert whole.n == 5 and not whole.symmetric_half and whole.gap == 0.01
    assert whole.modules == [SHORT, LONG, WIDE, LONG, SHORT]
    assert whole.connections == [cons[0], cons[1], cons[1], cons[0]]
    ld = whole.loads
    np.testing.assert_array_equal(ld.joint_forces, [1, 2, 3, 3, 2, 1])
    np.testing.assert_array_equal(ld.joint_moments, [0.5, -0.7, 0.9, -0.9, 0.7, -0.5])
    np.testing.assert_array_equal(ld.centre_forces, [4, 5, 6, 5, 4])
    np.testing.assert_array_equal(ld.centre_moments, [0.2, -0.3, 0.0, 0.3, -0.2])
    np.testing.assert_array_equal(ld.uniform, [7, 8, 9, 8, 7])


def test_scaled_loads_scale_every_kind_and_the_total_force_counts_every_force():
    """Loads.scaled multiplies each of the five kinds by the factor; total_force is the joint
    forces, the centre forces and each module's uniform load times its length (moments none)."""
    loads = Loads(2, joint_forces=[1.0, 2.0, 3.0], joint_moments=[0.5, -0.7, 0.9],
                  centre_forces=[4.0, 5.0], centre_moments=[0.2, -0.3], uniform=[7.0, 8.0])
    k = -2.5
    s = loads.scaled(k)
    assert s.n == 2
    np.testing.assert_allclose(s.joint_forces, [-2.5, -5.0, -7.5], rtol=1e-15)
    np.testing.assert_allclose(s.joint_moments, [-1.25, 1.75, -2.25], rtol=1e-15)
    np.testing.assert_allclose(s.centre_forces, [-10.0, -12.5], rtol=1e-15)
    np.testing.assert_allclose(s.centre_moments, [-0.5, 0.75], rtol=1e-15)
    np.testing.assert_allclose(s.uniform, [-17.5, -20.0], rtol=1e-15)
    lengths = np.array([0.6, 0.9])
    # 1 + 2 + 3 + 4 + 5 + 7 * 0.6 + 8 * 0.9 = 15 + 4.2 + 7.2
    assert abs(loads.total_force(lengths) - 26.4) < 1e-12
    assert abs(s.total_force(lengths) - k * 26.4) < 1e-12
