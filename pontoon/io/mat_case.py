"""The mat in a TOML case file (issue 10 "Interfaces"); ``load_case`` reads it when the file has
a ``[mat]`` table.  Example (docs/method.md "Mat arrays"; a tested one: tests/test_mat_case.py)::

    [water]
    density = 1000.0
    g = 9.81

    [mat]
    rows = 3              # rows run along x
    columns = 5
    gap = 0.01            # L1, between neighbours in both directions

    [module]              # every module
    length = 0.6          # L, along x
    breadth = 0.28        # b, along y
    height = 0.2
    draft = 0.03

    [connection.row]      # along the rows (module (r, c) to (r, c+1))
    kind = "hinged-rigid"
    lock_positive = 0.011765
    lock_negative = 0.011765   # optional (= lock_positive)
    # twist_lock_positive, twist_lock_negative, stiffness, twist_stiffness likewise

    [connection.column]   # across the rows (module (r, c) to (r+1, c))
    kind = "hinged"

    [[connections]]       # an override: two neighbours, 1-based module numbers
    modules = [7, 8]
    kind = "rigid"

    [[loads.module]]      # loads on one module: 1-based number, or at = [row, column]
    module = 8
    force = 98.1          # at the centre, positive down
    pitch_moment = 0.0    # about y (conjugate to dz/dx)
    roll_moment = 0.0     # about x (conjugate to dz/dy)
    pressure = 0.0        # force per area over the module

    [[loads.point]]       # a point load at (x, y) from the module's centre
    module = 3
    x = 0.1
    y = -0.05
    force = 19.62

Module numbers are row-major from 1: module k is at row (k-1) // columns + 1, column
(k-1) % columns + 1.  ``[solve] formulation`` may only be 'rigid-modules'.
"""
from __future__ import annotations

import numpy as np

from pontoon.errors import ValidationError, finite
from pontoon.model import Module, Water
from pontoon.model.mat import Mat, MatConnection
from pontoon.model.mat_loads import MatLoads

CONNECTION_KEYS = {"kind", "stiffness", "lock_positive", "lock_negative", "twist_stiffness",
                   "twist_lock_positive", "twist_lock_negative"}
MODULE_LOADS = ("force", "pitch_moment", "roll_moment", "pressure")


def _keys(table, allowed: set, where: str) -> None:
    if not isinstance(table, dict):
        raise ValidationError(where, table, "must be a table")
    for key in table:
        if key not in allowed:
            raise ValidationError(f"{where}.{key}", table[key],
                                  f"is not a known key; known: {sorted(allowed)}")


def _count(value, where: str) -> int:
    if isinstance(value, bool) or not isinstance(value, int) or value < 1:
        raise ValidationError(where, value, "must be a whole number >= 1")
    return value


def _connection(table, where: str) -> MatConnection:
    _keys(table, CONNECTION_KEYS, where)
    try:
        return MatConnection(**table)
    except ValidationError as exc:       # name the table the value came from
        raise ValidationError(exc.field.replace("connection", where, 1), exc.value,
                              exc.rule) from None


def _module_number(table: dict, where: str, rows: int, columns: int) -> int:
    """0-based module number from ``module = k`` (1-based) or ``at = [row, column]``."""
    if ("module" in table) == ("at" in table):
        raise ValidationError(where, table, "give either module = k or at = [row, column]")
    if "module" in table:
        k = table["module"]
        if isinstance(k, bool) or not isinstance(k, int) or not 1 <= k <= rows * columns:
            raise ValidationError(f"{where}.module", k,
                                  f"must be a module number 1..{rows * columns}")
        return k - 1
    at = table["at"]
    if not (isinstance(at, list) and len(at) == 2 and all(isinstance(v, int) and
                                                          not isinstance(v, bool) for v in at)) \
            or not (1 <= at[0] <= rows and 1 <= at[1] <= columns):
        raise ValidationError(f"{where}.at", at,
                              f"must be [row, column] with 1 <= row <= {rows}, "
                              f"1 <= column <= {columns}")
    return (at[0] - 1) * columns + at[1] - 1


def _loads(table, rows: int, columns: int) -> MatLoads:
    _keys(table, {"module", "point"}, "loads")
    n = rows * columns
    per = {name: np.zeros(n) for name in MODULE_LOADS}
    for i, item in enumerate(table.get("module", [])):
        where = f"loads.module[{i + 1}]"
        _keys(item, {"module", "at", *MODULE_LOADS}, where)
        m = _module_number(item, where, rows, columns)
        for name in MODULE_LOADS:
            if name in item:
                per[name][m] += finite(f"{where}.{name}", item[name])
    pm, px, py, pf = [], [], [], []
    for i, item in enumerate(table.get("point", [])):
        where = f"loads.point[{i + 1}]"
        _keys(item, {"module", "at", "x", "y", "force"}, where)
        pm.append(_module_number(item, where, rows, columns))
        for name, out in (("x", px), ("y", py), ("force", pf)):
            if name not in item:
                raise ValidationError(f"{where}.{name}", None, "is required")
            out.append(finite(f"{where}.{name}", item[name]))
    return MatLoads(n, point_module=np.array(pm, int), point_x=px, point_y=py, point_force=pf,
                    **per)


def mat_from_case(data: dict) -> tuple[Mat, dict]:
    """The Mat and the ``[solve]`` options of a parsed case file that has a ``[mat]`` table."""
    _keys(data, {"water", "mat", "module", "connection", "connections", "loads", "solve"}, "case")
    water = data.get("water", {})
    _keys(water, {"density", "g"}, "water")
    water = Water(**water)
    mt = data["mat"]
    _keys(mt, {"rows", "columns", "gap"}, "mat")
    for key in ("rows", "columns"):
        if key not in mt:
            raise ValidationError(f"mat.{key}", None, "is required")
    rows, columns = _count(mt["rows"], "mat.rows"), _count(mt["columns"], "mat.columns")
    if "module" not in data:
        raise ValidationError("case.module", None, "a [module] table is required for a mat")
    _keys(data["module"], {"length", "breadth", "height", "draft", "mass"}, "module")
    module = Module(**data["module"])
    conn = data.get("connection", {})
    _keys(conn, {"row", "column"}, "connection")
    row = _connection(conn.get("row", {}), "connection.row")
    column = _connection(conn.get("column", {}), "connection.column")
    overrides = {}
    listed = data.get("connections", [])
    if not isinstance(listed, list):
        raise ValidationError("connections", listed, "must be a list of tables ([[connections]])")
    for i, item in enumerate(listed):
        where = f"connections[{i + 1}]"
        _keys(item, CONNECTION_KEYS | {"modules"}, where)
        pair = item.get("modules")
        n = rows * columns
        if not (isinstance(pair, list) and len(pair) == 2 and all(
                isinstance(k, int) and not isinstance(k, bool) and 1 <= k <= n for k in pair)):
            raise ValidationError(f"{where}.modules", pair, f"must be two module numbers 1..{n}")
        key = (min(pair) - 1, max(pair) - 1)
        if key in overrides:
            raise ValidationError(f"{where}.modules", pair, "is overridden twice")
        overrides[key] = _connection({k: v for k, v in item.items() if k != "modules"}, where)
    try:
        mat = Mat.grid(rows, columns, module, row, column, overrides,
                       _loads(data.get("loads", {}), rows, columns), water, mt.get("gap", 0.0))
    except ValidationError as exc:
        if exc.field.startswith("mat.overrides"):
            raise ValidationError("connections.modules", exc.field[len("mat.overrides"):],
                                  exc.rule) from None
        raise
    options = data.get("solve", {})
    _keys(options, {"formulation"}, "solve")
    if options.get("formulation", "rigid-modules") != "rigid-modules":
        raise ValidationError("solve.formulation", options["formulation"],
                              "a mat is solved with 'rigid-modules'")
    return mat, options
