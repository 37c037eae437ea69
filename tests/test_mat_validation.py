"""Bad mat input gets a ValidationError naming the field, the value and the rule (issue 10:
no rows, a connection between modules that are not neighbours, a lock angle <= 0, a point load
off its module; and the rest of the model's rules)."""
import numpy as np
import pytest

from pontoon.errors import ValidationError
from pontoon.model import Module, Water
from pontoon.model.mat import COLUMN, ROW, Edges, Mat, MatConnection
from pontoon.model.mat_loads import MatLoads

MODULE = Module(2.0, 1.0, 0.5, 0.2)


def grid(**kw):
    args = dict(rows=2, columns=3, module=MODULE)
    args.update(kw)
    return Mat.grid(**args)


def _raises(match_field, match_rule, fn, *a, **kw):
    with pytest.raises(ValidationError) as info:
        fn(*a, **kw)
    assert match_field in info.value.field, str(info.value)
    assert match_rule in info.value.rule, str(info.value)
    return info.value


@pytest.mark.parametrize("rows", [0, -1, 1.5, True])
def test_no_rows(rows):
    _raises("mat.rows", ">= 1", grid, rows=rows)


def test_empty_module_arrays_say_no_rows():
    m = grid()
    _raises("mat.rows", "at least 1", Mat, [], [], [], [], [], [], m.edges, MatLoads(1))


def _with_edge(a, b, direction, conn=MatConnection()):
    m = grid()
    return Mat(m.row, m.column, m.length, m.breadth, m.height, m.draft,
               Edges.from_list([(a, b, direction, conn)]), m.loads, m.water)


@pytest.mark.parametrize("a, b, direction", [(0, 2, ROW), (0, 4, COLUMN), (0, 3, ROW),
                                             (1, 0, ROW), (0, 1, COLUMN)])
def test_connection_between_modules_that_are_not_neighbours(a, b, direction):
    err = _raises("connections[1]", "are not neighbours", _with_edge, a, b, direction)
    assert err.value == (a + 1, b + 1)


def test_connection_to_a_module_that_does_not_exist():
    _raises("connections[1].b", "must be a module", _with_edge, 0, 6, ROW)


def test_duplicate_connection():
    m = grid()
    e = Edges.from_list([(0, 1, ROW, MatConnection())] * 2)
    _raises("connections[2]", "joins the same modules", Mat, m.row, m.column, m.length,
            m.breadth, m.height, m.draft, e, m.loads, m.water)


@pytest.mark.parametrize("field", ["lock_positive", "lock_negative", "twist_lock_positive",
                                   "twist_lock_negative"])
@pytest.mark.parametrize("angle", [0.0, -0.01])
def test_lock_angle_not_positive(field, angle):
    kw = dict(lock_positive=0.01)
    kw[field] = angle
    err = _raises(f"connection.{field}", "positive magnitude", MatConnection, "hinged-rigid", **kw)
    assert err.value == angle


def test_lock_angle_not_positive_in_an_edge_list():
    bad = MatConnection("hinged-rigid", lock_positive=0.01)
    m = grid()
    e = Edges.from_list([(0, 1, ROW, bad)])
    e.lock_negative[0, 1] = 0.0
    _raises("connections[1].lock_negative (twist)", "positive magnitude", Mat, m.row, m.column,
            m.length, m.breadth, m.height, m.draft, e, m.loads, m.water)


def test_hinged_rigid_needs_its_lock_angle_and_elastic_its_stiffness():
    _raises("connection.lock_positive", "is required", MatConnection, "hinged-rigid")
    _raises("connection.stiffness", "is required", MatConnection, "elastic")
    _raises("connection.stiffness", "must not be negative", MatConnection, "elastic", stiffness=-1.0)
    _raises("connection.kind", "must be one of", MatConnection, "glued")


@pytest.mark.parametrize("x, y", [(1.06, 0.0), (0.0, -0.56), (-3.0, 2.0)])
def test_point_load_off_its_module(x, y):
    loads = MatLoads(6, point_module=[4], point_x=[x], point_y=[y], point_force=[10.0])
    err = _raises("loads.point[1] (x, y)", "is off module 5", grid, loads=loads, gap=0.1)
    assert err.value == (x, y)


def test_point_load_at_the_connector_is_on_its_module():
    loads = MatLoads(6, point_module=[4], point_x=[1.05], point_y=[-0.55], point_force=[10.0])
    grid(loads=loads, gap=0.1)


def test_point_load_on_a_module_that_does_not_exist():
    _raises("loads.point_module[1]", "must be a module number", MatLoads, 6, point_module=[6],
            point_x=[0.0], point_y=[0.0], point_force=[1.0])


@pytest.mark.parametrize("field, value", [("force", [1.0, np.nan, 0, 0, 0, 0]),
                                          ("pressure", [1.0, "2", 0, 0, 0, 0]),
                                          ("roll_moment", [1.0, 2.0])])
def test_loads_per_module(field, value):
    _raises(f"loads.{field}", "must", MatLoads, 6, **{field: value})


def test_loads_for_another_number_of_modules():
    _raises("loads.n", "must equal the number of modules 6", grid, loads=MatLoads(5))


def test_module_unstable_in_roll():
    narrow = Module(4.0, 0.3, 0.6, 0.3)      # GM_L > 0 but GM_T = 0.15 + 0.025 - 0.3 < 0
    err = _raises("module.height[1]", "GM_T", grid, module=narrow)
    assert "not positive" in err.rule


def test_override_between_modules_that_are_not_neighbours():
    _raises("mat.overrides[1, 3]", "neighbouring", grid, overrides={(0, 2): MatConnection("rigid")})


def test_unknown_connection_key():
    _raises("mat.row_connection.angle", "is not a known key", grid,
            row_connection={"kind": "hinged-rigid", "angle": 0.01})


def test_water_and_gap():
    _raises("mat.gap", "must not be negative", grid, gap=-0.1)
    _raises("water.density", "must be positive", Water, -1.0)
