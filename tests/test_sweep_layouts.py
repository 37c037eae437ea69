"""pontoon.sweep.layouts on hand-made structures, each method against its docstring table: the
positions, points, slots and lock units of an unequal 4-module chain and of a 2 x 3 mat with
connectors of three kinds, the nominal lock angles of each side, the freeboards, and the
structure of one case (the moving load where it belongs, the base's loads kept or dropped, the
drawn lock angles on exactly the units varied, the base left as it was).  No solve."""
from __future__ import annotations

from types import SimpleNamespace

import numpy as np
import pytest

from pontoon.model import Connection, Kind, Loads, Module, Structure
from pontoon.model.mat import Mat, MatConnection
from pontoon.model.mat_loads import MatLoads
from pontoon.sweep.layouts import ChainLayout, MatLayout, layout_of

NAN = np.nan


def _chain() -> Structure:
    mods = [Module(0.5, 0.3, 0.2, 0.03), Module(0.7, 0.3, 0.25, 0.05), Module(0.4, 0.3, 0.2, 0.06),
            Module(0.9, 0.3, 0.3, 0.04)]
    conns = [Connection.hinged_rigid(0.01, 0.02), Connection.rigid(), Connection.hinged_rigid(0.03, 0.015)]
    loads = Loads(4, joint_forces=[0, 1.0, 0, 0, 2.0], centre_forces=[3.0, 0, 0, 4.0],
                  uniform=[0, 5.0, 0, 0], joint_moments=[0, 0, 6.0, 0, 0], centre_moments=[0, 0, 7.0, 0])
    return Structure(mods, conns, loads, gap=0.05)


def test_a_chain_s_positions_points_slots_and_lock_units():
    lay = layout_of(_chain())
    assert isinstance(lay, ChainLayout)
    assert (lay.count("module"), lay.count("joint"), lay.points()) == (4, 5, 5)
    assert list(lay.hinged_rigid_slots()) == [False, True, False, True, False]
    assert lay.lock_units() == [2, 4]                 # joint 3 is rigid
    assert list(lay.unit_slots([2, 4])) == [1, 3]
    pos, neg = lay.nominal_locks()
    np.testing.assert_array_equal(pos, [NAN, 0.01, NAN, 0.03, NAN])
    np.testing.assert_array_equal(neg, [NAN, 0.02, NAN, 0.015, NAN])
    # height - draft: 0.17, 0.2, 0.14, 0.26; a joint takes the lower of its modules
    assert lay.freeboard(_chain()) == pytest.approx([0.17, 0.17, 0.14, 0.14, 0.26])


@pytest.mark.parametrize("kind,array,index", [("uniform", "uniform", 1), ("centre_force", "centre_forces", 1),
                                             ("joint_force", "joint_forces", 1)])
def test_a_chain_case_puts_the_load_where_its_kind_says_and_keeps_or_drops_the_base_loads(kind, array, index):
    base = _chain()
    lay = ChainLayout(base)
    pos, neg = lay.nominal_locks()
    dropped = lay.with_case(kind, 2, 9.5, False, [], pos, neg).loads
    for name in ("joint_forces", "joint_moments", "centre_forces", "centre_moments", "uniform"):
        want = np.zeros(5 if name.startswith("joint") else 4)
        if name == array:
            want[index] = 9.5
        np.testing.assert_array_equal(getattr(dropped, name), want, err_msg=name)
    kept = lay.with_case(kind, 2, 9.5, True, [], pos, neg).loads
    for name in ("joint_forces", "joint_moments", "centre_forces", "centre_moments", "uniform"):
        want = getattr(base.loads, name).copy()
        if name == array:
            want[index] += 9.5
        np.testing.assert_array_equal(getattr(kept, name), want, err_msg=name)
    assert base.loads.uniform[1] == 5.0 and base.loads.joint_forces[1] == 1.0     # not changed


def test_a_chain_case_takes_the_drawn_angles_of_the_joints_varied_only():
    base = _chain()
    lay = ChainLayout(base)
    pos = np.array([NAN, 0.011, NAN, 0.031, NAN])
    neg = np.array([NAN, 0.021, NAN, 0.016, NAN])
    st = lay.with_case("centre_force", 1, 1.0, False, [4], pos, neg)
    c = st.connections
    assert (c[0].lock_positive, c[0].lock_negative) == (0.01, 0.02)      # joint 2: nominal
    assert c[1].kind == Kind.RIGID
    assert (c[2].lock_positive, c[2].lock_negative) == (0.031, 0.016)    # joint 4: drawn
    st = lay.with_case("centre_force", 1, 1.0, False, [2, 4], pos, neg)
    assert (st.connections[0].lock_positive, st.connections[0].lock_negative) == (0.011, 0.021)
    assert base.connections[2].lock_positive == 0.03


def test_extract_stacks_the_steps():
    steps = [SimpleNamespace(displacement=[0.1 * k, 0.2], moment=[k, -k], states=[0, k % 2],
                             heave=[k, 2 * k]) for k in range(3)]
    w, m, s = ChainLayout(_chain()).extract(SimpleNamespace(steps=steps))
    np.testing.assert_array_equal(w, [[0, 0.2], [0.1, 0.2], [0.2, 0.2]])
    np.testing.assert_array_equal(m, [[0, 0], [1, -1], [2, -2]])
    np.testing.assert_array_equal(s, [[0, 0], [0, 1], [0, 0]])
    h, _, _ = MatLayout(_mat()).extract(SimpleNamespace(steps=steps))
    np.testing.assert_array_equal(h, [[0, 0], [1, 2], [2, 4]])


def _mat() -> Mat:
    """2 x 3: rows hinged-rigid (bending 0.01 / 0.02, twist 0.03 / 0.04), columns hinged,
    module 2 - 3 elastic; edges (Mat.grid's order) 1-2 row, 1-4 column, 2-3 row, 2-5, 3-6, 4-5,
    5-6."""
    row = MatConnection("hinged-rigid", lock_positive=0.01, lock_negative=0.02,
                        twist_lock_positive=0.03, twist_lock_negative=0.04)
    loads = MatLoads(6, force=[1.0, 0, 0, 0, 0, 2.0], pressure=[0, 3.0, 0, 0, 0, 0],
                     roll_moment=[0, 0, 4.0, 0, 0, 0], point_module=np.array([4]), point_x=[0.1],
                     point_y=[0.05], point_force=[5.0])
    return Mat.grid(2, 3, Module(0.6, 0.28, 0.2, 0.03), row, MatConnection("hinged"),
                    {(1, 2): MatConnection("elastic", stiffness=40.0)}, loads=loads)


def test_a_mat_s_positions_points_slots_and_lock_units():
    mat = _mat()
    lay = layout_of(mat)
    assert isinstance(lay, MatLayout)
    e = mat.edges
    assert [(int(a) + 1, int(b) + 1) for a, b in zip(e.a, e.b)] == [(1, 2), (1, 4), (2, 3), (2, 5),
                                                                    (3, 6), (4, 5), (5, 6)]
    assert (lay.count("module"), lay.points()) == (6, 6)
    assert lay.lock_units() == [1, 6, 7]               # the rows' connectors but 2 - 3 (elastic)
    hr = [True, True, False, False, False, False, False, False, False, False, True, True, True, True]
    assert list(lay.hinged_rigid_slots()) == hr
    assert list(lay.unit_slots([1, 7])) == [0, 1, 12, 13]
    pos, neg = lay.nominal_locks()
    np.testing.assert_array_equal(pos, np.where(hr, [0.01, 0.03] * 7, NAN))
    np.testing.assert_array_equal(neg, np.where(hr, [0.02, 0.04] * 7, NAN))
    assert list(lay.freeboard(mat)) == pytest.approx([0.17] * 6)
    assert list(lay.x()) == [1.0, 2.0, 3.0, 4.0, 5.0, 6.0]


@pytest.mark.parametrize("kind,array", [("centre_force", "force"), ("pressure", "pressure")])
def test_a_mat_case_puts_the_load_on_its_module_and_the_drawn_angles_on_its_connectors(kind, array):
    mat = _mat()
    lay = MatLayout(mat)
    pos, neg = lay.nominal_locks()
    pos, neg = pos.copy(), neg.copy()
    pos[12:14], neg[12:14] = [0.011, 0.033], [0.022, 0.044]     # connector 7 drawn
    pos[0:2] = [0.5, 0.5]                                       # connector 1 drawn, not varied
    st = lay.with_case(kind, 5, 9.5, False, [7], pos, neg)
    for name in ("force", "pitch_moment", "roll_moment", "pressure"):
        want = np.zeros(6)
        if name == array:
            want[4] = 9.5
        np.testing.assert_array_equal(getattr(st.loads, name), want, err_msg=name)
    assert len(st.loads.point_module) == 0
    assert list(st.edges.lock_positive[6]) == [0.011, 0.033] and list(st.edges.lock_negative[6]) == [0.022, 0.044]
    assert list(st.edges.lock_positive[0]) == [0.01, 0.03]
    assert list(mat.edges.lock_positive[6]) == [0.01, 0.03]           # the base is not changed
    kept = lay.with_case(kind, 5, 9.5, True, [], pos, neg).loads
    for name in ("force", "pitch_moment", "roll_moment", "pressure"):
        want = getattr(mat.loads, name).copy()
        if name == array:
            want[4] += 9.5
        np.testing.assert_array_equal(getattr(kept, name), want, err_msg=name)
    assert list(kept.point_module) == [4] and list(kept.point_force) == [5.0]
    assert list(kept.point_x) == [0.1] and list(kept.point_y) == [0.05]
