"""The mat model's views with non-degenerate data (session 7, degenerate-data sweep).

The other mat tests build their mats with ``Mat.grid`` (identical modules, row-major numbering,
overrides only in refusals) or an L-shaped mat of identical modules: there the size of a module
and the size of its grid column are the same number, module 0 always stands first in its
column, and a valid override was never applied.  Here: modules of four different lengths and
breadths numbered out of grid order, a gap, overrides given in either order, chain connections
with asymmetric stops.  Expected values by hand from the docstrings of pontoon.model.mat
(centres, arms: eqs 3.47, 3.48; grid's numbering m = r*C + c and edge order).
"""
import numpy as np

from pontoon.model import Connection, Module
from pontoon.model.mat import COLUMN, ROW, Edges, Mat, MatConnection
from pontoon.model.mat_loads import MatLoads
from pontoon.model.structure import Kind

INF = np.inf


def _free_numbered_mat() -> Mat:
    """2 x 2: module 1 at (0, 0), 2 at (0, 1), 3 at (1, 0), 0 at (1, 1) (0-based numbers):
    module 0 is first neither in its grid row nor in its grid column."""
    c = MatConnection()
    edges = Edges.from_list([(1, 2, ROW, c), (3, 0, ROW, c), (1, 3, COLUMN, c), (2, 0, COLUMN, c)])
    return Mat(np.array([1, 0, 0, 1]), np.array([1, 0, 1, 0]),
               np.array([0.5, 0.7, 0.9, 1.1]), np.array([0.3, 0.4, 0.45, 0.35]),
               np.full(4, 0.2), np.full(4, 0.03), edges, MatLoads(4), gap=0.02)


def test_centres_add_each_row_s_lengths_and_each_column_s_breadths_with_the_gap():
    mat = _free_numbered_mat()
    assert mat.index().tolist() == [[1, 2], [3, 0]]
    x, y = mat.centres()
    # row 0: module 1 (L 0.7) then module 2 (L 0.9); row 1: module 3 (1.1) then module 0 (0.5)
    np.testing.assert_allclose(x, [1.1 + 0.02 + 0.25, 0.35, 0.7 + 0.02 + 0.45, 0.55], rtol=1e-14)
    # column 0: module 1 (b 0.4) then module 3 (0.35); column 1: module 2 (0.45) then 0 (0.3)
    np.testing.assert_allclose(y, [0.45 + 0.02 + 0.15, 0.2, 0.225, 0.4 + 0.02 + 0.175], rtol=1e-14)


def test_arms_are_half_a_length_along_a_row_and_half_a_breadth_across_plus_half_the_gap():
    arms = _free_numbered_mat().arms()
    np.testing.assert_allclose(arms, [[(0.7 + 0.02) / 2, (0.9 + 0.02) / 2],
                                      [(1.1 + 0.02) / 2, (0.5 + 0.02) / 2],
                                      [(0.4 + 0.02) / 2, (0.35 + 0.02) / 2],
                                      [(0.45 + 0.02) / 2, (0.3 + 0.02) / 2]], rtol=1e-14)


def test_grid_numbers_row_major_and_applies_overrides_given_in_either_order():
    m = Module(0.6, 0.28, 0.2, 0.03)
    mat = Mat.grid(2, 3, m, MatConnection("elastic", stiffness=7.0), None,
                   overrides={(4, 1): MatConnection("rigid"),
                              (1, 2): Connection.hinged_rigid(0.01, 0.03)})
    e = mat.edges
    # r = 0: (0,1) row, (0,3) column, (1,2) row, (1,4) column, (2,5) column; r = 1: (3,4), (4,5)
    assert e.a.tolist() == [0, 0, 1, 1, 2, 3, 4]
    assert e.b.tolist() == [1, 3, 2, 4, 5, 4, 5]
    assert e.direction.tolist() == [ROW, COLUMN, ROW, COLUMN, COLUMN, ROW, ROW]
    assert e.kind.tolist() == [Kind.ELASTIC, Kind.HINGED, Kind.HINGED_RIGID, Kind.RIGID,
                               Kind.HINGED, Kind.ELASTIC, Kind.ELASTIC]
    np.testing.assert_array_equal(e.stiffness[:, 0], [7, INF, INF, INF, INF, 7, 7])
    np.testing.assert_array_equal(e.lock_positive[2], [0.01, 0.01])
    np.testing.assert_array_equal(e.lock_negative[2], [0.03, 0.03])
    assert mat.row.tolist() == [0, 0, 0, 1, 1, 1] and mat.column.tolist() == [0, 1, 2, 0, 1, 2]
    assert (mat.rows, mat.columns) == (2, 3)


def test_a_chain_connection_becomes_a_mat_connection_with_its_own_stops_in_both_axes():
    hr = MatConnection.of(Connection.hinged_rigid(0.01, 0.03))
    assert (hr.kind, hr.lock_positive, hr.lock_negative) == (Kind.HINGED_RIGID, 0.01, 0.03)
    assert hr.pair("lock_positive") == (0.01, 0.01) and hr.pair("lock_negative") == (0.03, 0.03)
    assert hr.pair("stiffness") == (INF, INF)
    el = MatConnection.of(Connection.elastic(4.0))
    assert el.kind == Kind.ELASTIC and el.pair("stiffness") == (4.0, 4.0)
    own = MatConnection("elastic", stiffness=4.0, twist_stiffness=9.0)
    assert own.pair("stiffness") == (4.0, 9.0)


def test_mat_loads_resolve_to_each_module_s_centre_and_scale_every_kind_but_the_positions():
    """MatLoads.generalized: F = force + p L b + the point forces on the module, M_1 = pitch
    moment + P x, M_2 = roll moment + P y (two point loads on one module both count); scaled
    multiplies the forces, moments, pressure and point forces, not the points' positions."""
    loads = MatLoads(3, force=[1.0, 2.0, 3.0], pitch_moment=[0.5, -0.5, 0.25],
                     roll_moment=[-0.1, 0.2, 0.3], pressure=[10.0, 0.0, 20.0],
                     point_module=[2, 0, 2], point_x=[0.1, -0.2, -0.3], point_y=[0.05, 0.15, -0.1],
                     point_force=[4.0, 5.0, 6.0])
    L, b = np.array([0.6, 0.9, 0.75]), np.array([0.28, 0.3, 0.4])
    F, M1, M2 = loads.generalized(L, b)
    np.testing.assert_allclose(F, [1 + 10 * 0.6 * 0.28 + 5, 2, 3 + 20 * 0.75 * 0.4 + 4 + 6], rtol=1e-14)
    np.testing.assert_allclose(M1, [0.5 + 5 * -0.2, -0.5, 0.25 + 4 * 0.1 + 6 * -0.3], rtol=1e-14)
    np.testing.assert_allclose(M2, [-0.1 + 5 * 0.15, 0.2, 0.3 + 4 * 0.05 + 6 * -0.1], rtol=1e-14)
    k = -2.5
    s = loads.scaled(k)
    for name in ("force", "pitch_moment", "roll_moment", "pressure", "point_force"):
        np.testing.assert_allclose(getattr(s, name), k * getattr(loads, name), rtol=1e-15)
    for name in ("point_module", "point_x", "point_y"):
        np.testing.assert_array_equal(getattr(s, name), getattr(loads, name))
    Fs, M1s, M2s = s.generalized(L, b)
    np.testing.assert_allclose(np.concatenate([Fs, M1s, M2s]), k * np.concatenate([F, M1, M2]),
                               rtol=1e-13)


def test_mat_slots_give_bending_and_twist_of_each_connector_its_own_mode_and_stops():
    """rigid_mat.mat_slots: slots 2e (bending) and 2e+1 (twist) of connector e; rigid LOCKED,
    elastic SPRING with compliance 1/k of its own axis (k = 0: a hinge, FREE), hinged-rigid free
    between its own axis' stops, hinged FREE.  A 1 x 5 row, one connector of each kind."""
    from pontoon.formulations.rigid_mat import mat_slots
    from pontoon.model.states import FREE, LOCKED, SPRING
    m = Module(0.6, 0.28, 0.2, 0.03)
    mat = Mat.grid(1, 5, m, overrides={
        (0, 1): MatConnection("rigid"),
        (1, 2): MatConnection("elastic", stiffness=4.0, twist_stiffness=0.0),
        (2, 3): MatConnection("hinged-rigid", lock_positive=0.01, lock_negative=0.03,
                              twist_lock_positive=0.02, twist_lock_negative=0.05)})
    s = mat_slots(mat)
    np.testing.assert_array_equal(s.base, [LOCKED, LOCKED, SPRING, FREE, FREE, FREE, FREE, FREE])
    np.testing.assert_array_equal(s.compliance, [0, 0, 0.25, 0, 0, 0, 0, 0])
    np.testing.assert_array_equal(s.hinged_rigid, [0, 0, 0, 0, 1, 1, 0, 0])
    np.testing.assert_array_equal(s.lock_positive, [INF] * 4 + [0.01, 0.02, INF, INF])
    np.testing.assert_array_equal(s.lock_negative, [INF] * 4 + [0.03, 0.05, INF, INF])
