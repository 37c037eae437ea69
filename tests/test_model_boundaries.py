"""Every rule of the model's inputs held at its boundary: the value on the boundary, the rule's
own side of it and the other side, the field and the value named (docs/user-guide.md's input
tables, pontoon/model/limits.py: every real input is 0 or between 1e-30 and 1e30 in magnitude).

Values are chosen exact in binary where the rule is an equality (GM_L = 0 exactly at L = 3,
d = 0.5, D = 3.5: 0.25 + 9/6 - 1.75), so that '<' and '<=' are told apart."""
from __future__ import annotations

import math

import numpy as np
import pytest

from pontoon.errors import LARGEST, SMALLEST, ValidationError, finite, non_negative, positive
from pontoon.model import Connection, Loads, Module, Structure, Water


def _refused(call, field, value=None, rule=None):
    with pytest.raises(ValidationError) as e:
        call()
    assert e.value.field == field
    if value is not None:
        assert e.value.value == value
    if rule is not None:
        assert rule in e.value.rule
    return e.value


def test_a_real_input_is_0_or_between_1e_minus_30_and_1e30_in_magnitude():
    for x in (0.0, SMALLEST, -SMALLEST, LARGEST, -LARGEST, 1.0):
        assert finite("f", x) == x
    below, above = math.nextafter(SMALLEST, 0.0), math.nextafter(LARGEST, math.inf)
    for x in (below, -below, above, -above):
        _refused(lambda: finite("f", x), "f", x, "must be 0 or between 1e-30 and 1e+30")
    assert positive("p", SMALLEST) == SMALLEST
    _refused(lambda: positive("p", 0.0), "p", 0.0, "must be positive")
    assert non_negative("q", 0.0) == 0.0
    _refused(lambda: non_negative("q", -SMALLEST), "q", -SMALLEST, "must not be negative")


def test_a_numeric_load_array_holds_the_same_range_and_names_the_entry():
    ok = np.array([0.0, SMALLEST, -LARGEST, 2.5])
    assert list(Loads(3, joint_forces=ok).joint_forces) == list(ok)
    for i, bad in ((1, math.nextafter(SMALLEST, 0.0)), (3, -math.nextafter(LARGEST, math.inf))):
        arr = ok.copy()
        arr[i] = bad
        _refused(lambda: Loads(3, joint_forces=arr), f"loads.joint_forces[{i + 1}]", bad,
                 "must be 0 or between")
    arr = np.array([1.0, np.inf, 2.0])
    _refused(lambda: Loads(3, uniform=arr), "loads.uniform[2]", math.inf, "must be finite")


def test_a_load_array_of_the_wrong_length_says_one_value_per_joint_or_per_module():
    e = _refused(lambda: Loads(3, joint_moments=[1.0, 2.0, 3.0]), "loads.joint_moments")
    assert e.rule == "must hold 4 values, one per joint"
    e = _refused(lambda: Loads(3, centre_forces=[1.0, 2.0]), "loads.centre_forces")
    assert e.rule == "must hold 3 values, one per module"


def test_the_weight_density_lies_in_the_input_range_and_is_density_times_g():
    assert Water(1e15, 1e15).weight_density == LARGEST          # exactly on the bound
    assert Water(1e-15, 1e-15).weight_density == SMALLEST
    assert Water(1025.0, 9.81).weight_density == 1025.0 * 9.81
    # 1e20 each: the product 1e40 is out of range (their sum, 2e20, would not be)
    _refused(lambda: Water(1e20, 1e20), "water.density*water.g", 1e40, "must lie between")
    _refused(lambda: Water(1e-20, 1e-20), "water.density*water.g", None, "must lie between")
    w = math.nextafter(1e15, math.inf)
    _refused(lambda: Water(w, 1e15), "water.density*water.g")


def test_a_draft_may_equal_the_height_but_not_exceed_it():
    assert Module(0.6, 0.28, 0.03, 0.03).draft == 0.03
    _refused(lambda: Module(0.6, 0.28, 0.03, 0.0301), "module.draft", 0.0301,
             "must not exceed module.height = 0.03")


def test_a_metacentric_height_of_exactly_zero_is_unstable():
    water = Water(1000.0, 1.0)
    # GM_L = d/2 + L^2/(12 d) - D/2 = 0.25 + 1.5 - 1.75 = 0 exactly
    e = _refused(lambda: Module(3.0, 1.0, 3.5, 0.5).hydrostatics(water), "module.height", 3.5)
    assert "GM_L = 0 that is not positive" in e.rule
    h = Module(3.0, 1.0, 3.25, 0.5).hydrostatics(water)         # 0.125 above
    assert h.gm == 0.125
    assert (h.foundation, h.heave, h.pitch) == (1000.0, 3000.0, 3000.0 * 0.5 * 0.125)


def test_a_gap_may_equal_the_shortest_module_but_not_exceed_it():
    m = [Module(0.6, 0.28, 0.2, 0.03), Module(0.4, 0.28, 0.2, 0.03)]
    assert Structure(m, [Connection.hinged()], Loads(2), gap=0.4).gap == 0.4
    _refused(lambda: Structure(m, [Connection.hinged()], Loads(2), gap=0.41), "structure.gap",
             0.41, "must not exceed the shortest module length 0.4")


def test_a_symmetric_half_names_the_joint_beyond_the_axis_and_the_axis_module():
    m = [Module(0.6, 0.28, 0.2, 0.03)] * 3
    c = [Connection.hinged()] * 2
    for name in ("joint_forces", "joint_moments"):
        v = np.zeros(4)
        v[3] = 2.0
        _refused(lambda: Structure(m, c, Loads(3, **{name: v}), symmetric_half=True),
                 f"loads.{name}[4]", 2.0, "must be 0 in a symmetric half")
        v = np.zeros(4)
        v[2] = 2.0                              # joint 3: the axis module's left joint, allowed
        assert Structure(m, c, Loads(3, **{name: v}), symmetric_half=True).n == 3
    _refused(lambda: Structure(m, c, Loads(3, centre_moments=[0, 0, 1.5]), symmetric_half=True),
             "loads.centre_moments[3]", 1.5, "the axis module is loaded symmetrically")
    assert Structure(m, c, Loads(3, centre_moments=[0, 1.5, 0]), symmetric_half=True).n == 3


def test_a_lock_angle_must_be_a_positive_magnitude_and_infinity_is_one():
    assert Connection.hinged_rigid(SMALLEST).lock_positive == SMALLEST
    assert Connection.hinged_rigid(0.01, math.inf).lock_negative == math.inf
    assert Connection.hinged_rigid(0.01).lock_negative == 0.01
    assert Connection.hinged_rigid(0.01, 0.02).lock_negative == 0.02
    for name, args in (("lock_positive", (0.0, 0.01)), ("lock_negative", (0.01, 0.0))):
        _refused(lambda: Connection.hinged_rigid(*args), f"connection.{name}", 0.0,
                 "must be a positive magnitude")
    assert Connection.elastic(0.0).stiffness == 0.0
    _refused(lambda: Connection.elastic(-1.0), "connection.stiffness", -1.0, "must not be negative")


def test_checked_inputs_cannot_be_changed_after_their_checks():
    """Water, Module, Connection, Hydrostatics, a mat's MatConnection and the Slots are frozen:
    their checks run once, at construction (stored as the floats they were checked as), so a
    field assigned afterwards would bypass them (a draft set above the height, a lock angle of
    -1); and the immutable ones of plain floats serve as keys (equal values, equal hashes)."""
    import dataclasses
    from pontoon.model.chain import chain_slots
    from pontoon.model.mat import MatConnection
    water, module = Water(1025.0, 9.81), Module(0.6, 0.28, 0.2, 0.03)
    conn, hydro = Connection.hinged_rigid(0.01), module.hydrostatics(water)
    mc = MatConnection.of(conn)
    slots = chain_slots(Structure([module] * 2, [conn], Loads(2)))
    for obj, name, value in ((water, "density", -1.0), (module, "draft", 0.5),
                             (conn, "lock_positive", -1.0), (hydro, "gm", -1.0),
                             (mc, "kind", None), (slots, "base", None)):
        with pytest.raises(dataclasses.FrozenInstanceError):
            setattr(obj, name, value)
    for a, b in ((water, Water(1025.0, 9.81)), (module, Module(0.6, 0.28, 0.2, 0.03)),
                 (conn, Connection.hinged_rigid(0.01, 0.01)), (hydro, module.hydrostatics(water))):
        assert a == b and hash(a) == hash(b) and len({a, b}) == 1


def test_a_mat_names_the_grid_position_held_twice_and_refuses_a_metacentric_height_of_zero():
    """Mat validation (pontoon.model.mat_checks): the repeated position (row, column), 0-based,
    on a grid whose columns run to 3 (so that the row and column come out of the key
    row * (C + 1) + column only with C + 1 = 4); GM_L = 0 and GM_T = 0 exactly (eqs 3.43, 3.44:
    0.25 + 1.5 - 1.75) refused and named, 0.125 above accepted."""
    from pontoon.model.mat import Edges, Mat
    from pontoon.model.mat_loads import MatLoads
    none = Edges.from_list([])
    e = _refused(lambda: Mat([0, 2, 1, 2], [3, 1, 0, 1], [2.0] * 4, [1.0] * 4, [0.5] * 4,
                             [0.2] * 4, none, MatLoads(4)), "mat.row/column", (2, 1))
    assert e.rule == "two modules at the same grid position"
    for L, b, name in ((3.0, 4.0, "GM_L"), (4.0, 3.0, "GM_T")):
        e = _refused(lambda: Mat([0, 0], [0, 1], [2.0, L], [2.0, b], [0.5, 3.5], [0.2, 0.5],
                                 none, MatLoads(2)), "module.height[2]", 3.5)
        assert f"{name} = 0 that is not positive" in e.rule
        ok = Mat([0, 0], [0, 1], [2.0, L], [2.0, b], [0.5, 3.25], [0.2, 0.5], none, MatLoads(2))
        assert min(ok.gm_longitudinal()[1], ok.gm_transverse()[1]) == 0.125


def test_a_count_is_a_whole_number_from_1_and_neither_a_boolean_nor_a_string():
    """pontoon.model.limits.check_modules: a boolean (True would be 1 module), a string ("3",
    which float() reads), None, a list, a fraction, NaN, infinity and 0 are refused with the
    rule naming the unit; an int, a numpy int and a whole float are counts."""
    from pontoon.model.limits import check_modules
    for value in (3, np.int64(3), 3.0):
        assert check_modules("structure.modules", value) == 3
    assert check_modules("structure.modules", 1) == 1
    for value in (True, np.True_, False, "3", None, [3], 2.5, math.nan, math.inf, 0, -1):
        e = _refused(lambda: check_modules("structure.modules", value), "structure.modules")
        assert e.value is value and e.rule == "must be a positive whole number of modules"
    e = _refused(lambda: check_modules("N", "12", "joints"), "N", "12")
    assert e.rule == "must be a positive whole number of joints"
