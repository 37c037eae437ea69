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


# --- the refusals' whole messages (the tests above match a part of the rule): the positions,
# the direction and the numbers they state are 1-based and name the right row or column
@pytest.mark.parametrize("a, b, direction, message", [
    (0, 2, ROW, "connections[1] = (1, 3): modules 1 at (1, 1) and 3 at (1, 3) are not neighbours "
                "along a row: b must sit at (row, column+1) of a"),
    (1, 2, COLUMN, "connections[1] = (2, 3): modules 2 at (1, 2) and 3 at (1, 3) are not "
                   "neighbours along a column: b must sit at (row+1, column) of a"),
    (5, 6, ROW, "connections[1].b = 6: must be a module 0..5 (0-based)"),
    (-1, 0, ROW, "connections[1].a = -1: must be a module 0..5 (0-based)"),
])
def test_a_connection_between_wrong_modules_is_told_where_they_are(a, b, direction, message):
    with pytest.raises(ValidationError) as info:
        _with_edge(a, b, direction)
    assert str(info.value) == message


def test_a_second_connection_of_the_same_modules_names_the_first():
    m = grid()
    e = Edges.from_list([(0, 1, ROW, MatConnection()), (1, 2, ROW, MatConnection()),
                         (1, 2, ROW, MatConnection("rigid"))])
    with pytest.raises(ValidationError) as info:
        Mat(m.row, m.column, m.length, m.breadth, m.height, m.draft, e, m.loads, m.water)
    assert str(info.value) == "connections[3] = (2, 3): joins the same modules as connections[2]"


def test_an_unknown_kind_and_a_lock_angle_in_an_edge_list_are_named_whole():
    m = grid()
    e = Edges.from_list([(0, 1, ROW, MatConnection()), (1, 2, ROW, MatConnection())])
    e.kind[1] = 7
    with pytest.raises(ValidationError) as info:
        Mat(m.row, m.column, m.length, m.breadth, m.height, m.draft, e, m.loads, m.water)
    assert str(info.value) == ("connections[2].kind = 7: must be one of ['hinged', 'elastic', "
                               "'rigid', 'hinged_rigid']")
    e = Edges.from_list([(0, 1, ROW, MatConnection("hinged-rigid", lock_positive=0.01))])
    e.lock_positive[0, 0] = -0.5
    with pytest.raises(ValidationError) as info:
        Mat(m.row, m.column, m.length, m.breadth, m.height, m.draft, e, m.loads, m.water)
    assert str(info.value) == ("connections[1].lock_positive (bending) = -0.5: must be a positive "
                               "magnitude (the lock angle)")


def test_a_point_load_off_its_module_is_told_the_reach():
    """Module 5 of the 2 x 3 grid of 2.0 x 1.0 modules, gap 0.1: |x| <= 1.05, |y| <= 0.55."""
    loads = MatLoads(6, point_module=[0, 4], point_x=[0.0, 0.0], point_y=[0.0, 0.6],
                     point_force=[1.0, 10.0])
    with pytest.raises(ValidationError) as info:
        grid(loads=loads, gap=0.1)
    assert str(info.value) == ("loads.point[2] (x, y) = (0.0, 0.6): is off module 5: |x| <= "
                               "(L+gap)/2 = 1.05 and |y| <= (b+gap)/2 = 0.55 from its centre")


def test_an_edge_list_given_as_python_lists_is_checked_and_stored_as_arrays():
    """Edges built by hand (lists, whole floats): checked as whole numbers and stored as int and
    float arrays, as Edges.from_list makes them; a fraction is refused by name."""
    m = grid()
    inf = float("inf")
    e = Edges([0.0, 1], [1, 2.0], [0, 0.0], [1.0, 0], [[5.0, 6.0], [inf, inf]],
              [[inf, inf], [inf, inf]], [[inf, inf], [inf, inf]])
    mat = Mat(m.row, m.column, m.length, m.breadth, m.height, m.draft, e, m.loads, m.water)
    for name in ("a", "b", "direction", "kind"):
        arr = getattr(mat.edges, name)
        assert isinstance(arr, np.ndarray) and arr.dtype.kind == "i", name
    assert list(mat.edges.a) == [0, 1] and list(mat.edges.kind) == [1, 0]
    for name in ("stiffness", "lock_positive", "lock_negative"):
        arr = getattr(mat.edges, name)
        assert isinstance(arr, np.ndarray) and arr.dtype == float and arr.shape == (2, 2), name
    for name in ("a", "b", "direction", "kind"):
        bad = Edges([0, 1], [1, 2], [0, 0], [1, 0], e.stiffness, e.lock_positive, e.lock_negative)
        setattr(bad, name, [0.5, 1])
        with pytest.raises(ValidationError) as info:
            Mat(m.row, m.column, m.length, m.breadth, m.height, m.draft, bad, m.loads, m.water)
        assert str(info.value) == f"connections.{name} = [0.5, 1]: must be a list of whole numbers"


def test_an_elastic_edge_of_zero_stiffness_is_accepted():
    """docs: the stiffness 'must be finite and not negative': 0 (a hinge) is allowed."""
    m = grid()
    e = Edges.from_list([(0, 1, ROW, MatConnection("elastic", stiffness=1.0))])
    e.stiffness[0] = [0.0, 0.0]
    mat = Mat(m.row, m.column, m.length, m.breadth, m.height, m.draft, e, m.loads, m.water)
    assert list(mat.edges.stiffness[0]) == [0.0, 0.0]


def test_a_point_load_within_round_off_of_its_module_s_edge_is_on_it():
    """_check_loads allows |x| up to (L+gap)/2 x (1 + 1e-12) (round-off of the reach): a point
    there is on module 5, one 1.2e-12 relative further out is not (2.0 x 1.0 modules, gap 0.1)."""
    reach_x, reach_y = (2.0 + 0.1) / 2, (1.0 + 0.1) / 2
    for x, y in ((reach_x * (1 + 1e-12), 0.0), (0.0, -reach_y * (1 + 1e-12))):
        grid(loads=MatLoads(6, point_module=[4], point_x=[x], point_y=[y], point_force=[1.0]),
             gap=0.1)
    for x, y in ((reach_x * (1 + 1.2e-12), 0.0), (0.0, -reach_y * (1 + 1.2e-12))):
        with pytest.raises(ValidationError, match=r"is off module 5"):
            grid(loads=MatLoads(6, point_module=[4], point_x=[x], point_y=[y], point_force=[1.0]),
                 gap=0.1)


def test_no_modules_and_a_doubled_grid_position_are_named_whole():
    """An empty mat: 'mat.rows = 0'; two modules at grid position (row 1, column 1) of a 2 x 2
    grid (0-based, as mat.row and mat.column hold them)."""
    m = grid()
    with pytest.raises(ValidationError) as info:
        Mat([], [], [], [], [], [], m.edges, MatLoads(1))
    assert str(info.value) == "mat.rows = 0: must be at least 1 (a mat has at least one module)"
    with pytest.raises(ValidationError) as info:
        Mat([0, 0, 1, 1], [0, 1, 1, 1], [2.0] * 4, [1.0] * 4, [0.5] * 4, [0.2] * 4,
            Edges.from_list([]), MatLoads(4))
    assert str(info.value) == "mat.row/column = (1, 1): two modules at the same grid position"
