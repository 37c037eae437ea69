"""The Python API's refusals in pontoon/model that no test reached (the coverage map of
scripts/coverage_map.py: their raise lines executed by no test): each a ValidationError whose
message names the field, the value and the rule (DESIGN.md, "Input that is wrong"), compared
whole."""
from __future__ import annotations

import numpy as np
import pytest

from pontoon.errors import ValidationError
from pontoon.model import Connection, Kind, Loads, Module, Water
from pontoon.model.structure import Structure

M = Module(0.6, 0.28, 0.2, 0.03)


def refused(message: str, build) -> None:
    with pytest.raises(ValidationError) as info:
        build()
    assert str(info.value) == message


def test_a_structure_refuses_what_is_not_a_structure():
    hinged = Connection("hinged")
    refused("structure.modules = []: must hold at least one module",
            lambda: Structure([], [], Loads(1)))
    refused("structure.modules[2] = 'M': must be a Module",
            lambda: Structure([M, "M"], [hinged], Loads(2)))
    refused("structure.symmetric_half = 1: must be true or false",
            lambda: Structure([M, M], [hinged], Loads(2), symmetric_half=1))
    refused("structure.symmetric_half = False: must be true to mirror",
            lambda: Structure([M, M], [hinged], Loads(2)).mirrored())
    # connection k sits at joint k + 1 (joints 1..n+1, docs/user-guide.md)
    refused("structure.connections[2] = 3: must be a Connection (or a dict of its fields)",
            lambda: Structure([M, M], [3], Loads(2)))


def test_loads_given_as_a_numeric_array_are_checked_at_once():
    """A numpy array of floats skips the per-value check of a list: its non-finite and its
    out-of-range values are still refused, naming the first (1-based)."""
    refused("loads.centre_forces[2] = inf: must be finite",
            lambda: Loads(3, centre_forces=np.array([0.0, np.inf, 0.0])))
    refused("loads.uniform[3] = 1e+31: must be 0 or between 1e-30 and 1e+30 in magnitude (pontoon "
            "computes in double precision: see pontoon/model/limits.py)",
            lambda: Loads(3, uniform=np.array([0.0, 1.0, 1e31])))
    assert Loads(3, uniform=np.array([0.0, 1e-30, -1e30])).uniform[2] == -1e30


def _mat():
    from pontoon.model.mat import Mat, MatConnection
    return Mat.grid(1, 2, M, MatConnection("elastic", stiffness=5.0))


def _edges(**change):
    import dataclasses
    return dataclasses.replace(_mat().edges, **change)


@pytest.mark.parametrize("change,message", [
    (dict(row=[0.5, 0.0]), "mat.row = [0.5, 0.0]: must be a list of whole numbers"),
    (dict(column=[0, 1, 2]), "mat.column = array([0, 1, 2]): must hold 2 values, one per module"),
    (dict(row=[0, -1]), "mat.row/column = (-1, 0): grid positions must not be negative"),
    (dict(column=[1, 1]), "mat.row/column = (0, 1): two modules at the same grid position"),
    (dict(loads=3), "mat.loads = 3: must be a MatLoads"),
    (dict(edges="stiffness"), None),
    (dict(edges="direction"), "connections[1].direction = 2: must be 'row' (0) or 'column' (1)"),
    (dict(edges="negative"), "connections[1].stiffness (bending) = -1.0: must be finite and not "
                             "negative"),
], ids=["row not whole", "column length", "negative position", "same position", "loads",
        "stiffness shape", "direction", "negative stiffness"])
def test_a_mat_refuses_a_grid_it_cannot_be(change, message):
    """pontoon.model.mat_checks.validate on a 1 x 2 elastic mat with one field changed."""
    import dataclasses
    mat = _mat()
    if change.get("edges") == "stiffness":
        change = dict(edges=_edges(stiffness=np.zeros((1, 3))))
        message = ("connections.stiffness = array([[0., 0., 0.]]): must hold (1, 2) values: "
                   "bending, twist per connection")
    elif change.get("edges") == "direction":
        change = dict(edges=_edges(direction=np.array([2])))
    elif change.get("edges") == "negative":
        change = dict(edges=_edges(stiffness=np.array([[-1.0, 5.0]])))
    refused(message, lambda: dataclasses.replace(mat, **change))


def test_the_largest_structure_is_the_documented_million_modules():
    """README.md ("Limits": 1 000 000 modules, a PONT.DAT 1 000 001 joints): a larger count
    refused up front with the memory it would need; a PONT.DAT counts joints, one more."""
    from pontoon.model.limits import check_modules
    assert check_modules("structure.modules", 10**6) == 10**6
    assert check_modules("N", 10**6 + 1, "joints") == 10**6 + 1
    with pytest.raises(ValidationError) as info:
        check_modules("structure.modules", 10**6 + 1)
    assert str(info.value).startswith("structure.modules = 1000001: is more than the largest "
                                      "structure pontoon accepts, 1,000,000 modules")
    with pytest.raises(ValidationError) as info:
        check_modules("N", 10**6 + 2, "joints")
    assert "1,000,001 joints" in str(info.value)


# --- a mat's refusals the tests above do not reach (the coverage map): Mat.grid's arguments,
# MatConnection.of, the per-module arrays, MatLoads
def test_mat_grid_refuses_what_is_not_a_module_or_a_connection():
    from pontoon.model.mat import Mat
    refused("mat.module = 'M': must be a Module", lambda: Mat.grid(1, 2, "M"))
    refused("mat.rows = True: must be a whole number >= 1", lambda: Mat.grid(True, 2, M))
    refused("mat.columns = 0: must be a whole number >= 1", lambda: Mat.grid(1, 0, M))
    refused("mat.row_connection = 3: must be a connection (or a dict of its fields)",
            lambda: Mat.grid(1, 2, M, 3))
    refused("mat.column_connection = 'hinged': must be a connection (or a dict of its fields)",
            lambda: Mat.grid(2, 1, M, None, "hinged"))
    refused("mat.overrides[1, 3] = {'kind': 'rigid'}: must join two neighbouring modules "
            "(1-based numbers)", lambda: Mat.grid(1, 3, M, overrides={(0, 2): {"kind": "rigid"}}))


def test_a_chain_connection_becomes_the_mat_connection_of_the_same_kind_stiffness_and_stops():
    from pontoon.model.mat import MatConnection
    c = MatConnection.of(Connection("hinged-rigid", lock_positive=0.02, lock_negative=0.03))
    assert c == MatConnection("hinged-rigid", lock_positive=0.02, lock_negative=0.03)
    e = MatConnection.of(Connection("elastic", stiffness=7.0))
    assert e == MatConnection("elastic", stiffness=7.0)


def test_an_object_with_only_one_of_a_connection_s_kind_and_stops_is_not_a_connection():
    """MatConnection.of takes a chain Connection by its kind and its stops: an object with a
    ``kind`` and no ``lock_positive`` (a Module-like record, a Kind), or the reverse, is refused
    as not a connection, like any other non-connection."""
    from types import SimpleNamespace

    from pontoon.model.mat import MatConnection
    for obj in (SimpleNamespace(kind="hinged"), SimpleNamespace(lock_positive=0.02, stiffness=1.0)):
        refused(f"mat.row_connection = {obj!r}: must be a connection (or a dict of its fields)",
                lambda: MatConnection.of(obj, "mat.row_connection"))


def test_a_mat_refuses_a_draft_over_its_height_naming_the_module():
    """Module 3 (1-based) of a 2 x 2 mat drawn deeper than it is high; a draft equal to the
    height is accepted (the module floats awash)."""
    import dataclasses
    from pontoon.model.mat import Mat
    mat = Mat.grid(2, 2, M)
    refused("module.draft[3] = 0.25: must not exceed module.height = 0.2",
            lambda: dataclasses.replace(mat, draft=[0.03, 0.03, 0.25, 0.03]))
    refused("module.length = [0.6, 0.6]: must hold 4 values, one per module",
            lambda: dataclasses.replace(mat, length=[0.6, 0.6]))
    refused("mat.water = 1000.0: must be a Water", lambda: dataclasses.replace(mat, water=1000.0))
    assert list(dataclasses.replace(mat, draft=[0.03, 0.03, 0.2, 0.03]).draft) == [0.03, 0.03,
                                                                                    0.2, 0.03]


def test_mat_loads_refuse_a_count_or_a_value_they_cannot_hold():
    from pontoon.model.mat_loads import MatLoads
    refused("loads.n = 0: must be a whole number of modules >= 1", lambda: MatLoads(0))
    refused("loads.n = True: must be a whole number of modules >= 1", lambda: MatLoads(True))
    refused("loads.force[2] = nan: must be finite",
            lambda: MatLoads(3, force=np.array([1.0, np.nan, 0.0])))
    refused("loads.point_force[1] = -inf: must be finite",
            lambda: MatLoads(3, point_module=[1], point_x=[0.0], point_y=[0.0],
                             point_force=np.array([-np.inf])))
    refused("loads.point_module[2] = 3: must be a module number 0..2 (0-based)",
            lambda: MatLoads(3, point_module=[0, 3], point_x=[0.0, 0.0], point_y=[0.0, 0.0],
                             point_force=[1.0, 1.0]))
    assert MatLoads(1).n == 1 and list(MatLoads(2, force=np.array([1, 2])).force) == [1.0, 2.0]


def test_the_model_s_value_objects_are_frozen():
    """A uniform structure holds one Module n times, and a mat one MatConnection per kind: they
    are values, so an assignment to one is refused (not silently shared by every module)."""
    import dataclasses

    from pontoon.model import Water
    from pontoon.model.mat import MatConnection
    for obj, field in ((M, "length"), (Connection("hinged"), "stiffness"), (Water(), "g"),
                       (M.hydrostatics(Water()), "foundation"), (MatConnection(), "stiffness")):
        with pytest.raises(dataclasses.FrozenInstanceError):
            setattr(obj, field, 1.0)
    assert M.length == 0.6


def test_a_hinged_rigid_connection_needs_both_lock_angles():
    """section 3.3.4: a hinged-rigid joint locks at +lock_positive and -lock_negative; the Python
    API refuses one left out (Connection.hinged_rigid is the shorthand that copies it)."""
    refused("connection.lock_positive = None: is required for a hinged-rigid joint",
            lambda: Connection("hinged-rigid", lock_negative=0.01))
    refused("connection.lock_negative = None: is required for a hinged-rigid joint",
            lambda: Connection("hinged-rigid", lock_positive=0.01))
    c = Connection.hinged_rigid(0.01)
    assert (c.lock_positive, c.lock_negative) == (0.01, 0.01)


# --- lines of pontoon/errors.py, limits.py, structure.py, mat.py and mat_chain.py that no mapped
# test executed (the coverage map of d909b0a, /work/prompts7/unexecuted-9d5fed9.txt)
def test_a_value_float_cannot_read_is_not_a_real_number():
    """errors.finite: a list or an object is refused by float()'s TypeError (a string or a
    boolean earlier, by its type)."""
    refused("module.length = [0.6]: must be a real number", lambda: Module([0.6], 0.28, 0.2, 0.03))
    refused("water.g = {'g': 9.81}: must be a real number", lambda: Water(1000.0, {"g": 9.81}))
    refused("module.mass = 'heavy': must be a real number",
            lambda: Module(0.6, 0.28, 0.2, 0.03, mass="heavy"))


def test_a_number_in_a_file_that_overflows_double_precision_is_refused():
    """errors.number: 1e999 matches the REAL pattern but float() makes it infinite; 1.79e308
    (below the largest double, 1.797e308) is read."""
    from pontoon.errors import number
    refused("N(1) = '1e999': must be finite: it overflows double precision (the largest "
            "double is 1.797e308)", lambda: number("N(1)", "1e999"))
    refused("N(1) = '-1.8D308': must be finite: it overflows double precision (the largest "
            "double is 1.797e308)", lambda: number("N(1)", "-1.8D308"))
    assert number("N(1)", "1.79D308") == 1.79e308
    assert number("N(1)", " -2.5e-3 ") == -0.0025


def test_a_count_below_one_is_not_a_number_of_modules():
    """limits.check_modules: 0 and a negative count refused with the count's own rule; 1 is
    the smallest structure."""
    refused("loads.n = 0: must be a positive whole number of modules", lambda: Loads(0))
    refused("loads.n = -3: must be a positive whole number of modules", lambda: Loads(-3))
    refused("loads.n = 2.5: must be a positive whole number of modules", lambda: Loads(2.5))
    assert Loads(1).n == 1 and Loads(2.0).n == 2


def test_a_connection_given_as_a_dict_of_its_fields_is_that_connection():
    """structure._as_connection and MatConnection.of: a dict of the fields builds the same
    value object as the constructor (docs/user-guide.md: connections as dicts in the API)."""
    from pontoon.model.mat import Mat, MatConnection
    s = Structure([M, M, M], [{"kind": "elastic", "stiffness": 5.0},
                              {"kind": "hinged-rigid", "lock_positive": 0.02,
                               "lock_negative": 0.03}], Loads(3))
    assert s.connections == [Connection("elastic", stiffness=5.0),
                             Connection("hinged-rigid", lock_positive=0.02, lock_negative=0.03)]
    c = MatConnection.of({"kind": "elastic", "stiffness": 7.0})
    assert isinstance(c, MatConnection) and c == MatConnection("elastic", stiffness=7.0)
    mat = Mat.grid(1, 2, M, {"kind": "rigid"})
    assert mat.edges.kind.tolist() == [int(Kind.RIGID)]


def test_only_a_chain_structure_becomes_a_mat():
    from pontoon.model.mat import Mat
    from pontoon.model.mat_chain import mat_from_chain
    refused("structure = 'chain': must be a chain Structure", lambda: mat_from_chain("chain"))
    refused("structure = 3: must be a chain Structure", lambda: mat_from_chain(3))
    mat = mat_from_chain(Structure([M, M], [Connection("rigid")], Loads(2)))
    assert isinstance(mat, Mat) and len(mat.row) == 2


def test_a_count_too_large_is_told_the_memory_it_would_need_in_the_right_unit():
    """limits._gib: GiB below 2**40 bytes, TiB from it (BYTES_PER_MODULE = 4096: 2**28 modules
    are exactly 1 TiB), and beyond floating point no number at all.  A Python int over 1.8e308
    used to escape as float()'s OverflowError (a traceback) instead of this refusal."""
    from pontoon.model.limits import check_modules
    rule = ("is more than the largest structure pontoon accepts, 1,000,000 modules "
            "(pontoon/model/limits.py): it would need ")
    refused(f"loads.n = 268435456: {rule}about 1 TiB of memory", lambda: Loads(2**28))
    refused(f"loads.n = 268435455: {rule}about 1.02e+03 GiB of memory", lambda: Loads(2**28 - 1))
    refused(f"loads.n = 1000001: {rule}about 3.81 GiB of memory", lambda: Loads(10**6 + 1))
    refused(f"n = 1.000e+400: {rule}more memory than any computer has",
            lambda: check_modules("n", 10**400))
    refused(f"n = 1.000e+301: {rule}more memory than any computer has",
            lambda: check_modules("n", 10**301))
    # the 1e300-byte cut: 3e296 modules are 1.23e300 bytes, 2e296 are 8.19e299 (7.45e287 TiB)
    refused(f"n = 3.000e+296: {rule}more memory than any computer has",
            lambda: check_modules("n", 3 * 10**296))
    refused(f"n = 2.000e+296: {rule}about 7.45e+287 TiB of memory",
            lambda: check_modules("n", 2 * 10**296))
