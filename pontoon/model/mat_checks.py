"""Validation of a Mat (pontoon.model.mat): every rule names the field, the value and the rule.

Fields are numbered from 1 in messages (modules, connections, point loads), as in reports.
"""
from __future__ import annotations

import numpy as np

from pontoon.errors import ValidationError, non_negative
from pontoon.model.mat_loads import MatLoads
from pontoon.model.structure import Kind, Water


def _whole(name: str, value) -> np.ndarray:
    arr = np.asarray(value)
    if arr.ndim != 1 or arr.dtype.kind not in "iu":
        if arr.ndim == 1 and arr.dtype.kind == "f" and np.all(np.isfinite(arr)) \
                and np.all(arr == np.round(arr)):
            return arr.astype(int)
        raise ValidationError(name, value, "must be a list of whole numbers")
    return arr.astype(int)


def validate(mat) -> None:
    """Check ``mat`` in place (arrays converted to float/int); raises ValidationError."""
    from pontoon.model.mat import COLUMN, ROW, positive_array
    mat.row = _whole("mat.row", mat.row)
    mat.column = _whole("mat.column", mat.column)
    n = len(mat.row)
    if n == 0:
        raise ValidationError("mat.rows", 0, "must be at least 1 (a mat has at least one module)")
    if len(mat.column) != n:
        raise ValidationError("mat.column", mat.column, f"must hold {n} values, one per module")
    if mat.row.min() < 0 or mat.column.min() < 0:
        raise ValidationError("mat.row/column", (int(mat.row.min()), int(mat.column.min())),
                              "grid positions must not be negative")
    key = mat.row * (mat.column.max() + 1) + mat.column
    if len(np.unique(key)) != n:
        dup = np.flatnonzero(np.bincount(key) > 1)[0]
        raise ValidationError("mat.row/column", (int(dup // (mat.column.max() + 1)),
                                                 int(dup % (mat.column.max() + 1))),
                              "two modules at the same grid position")
    for name in ("length", "breadth", "height", "draft"):
        setattr(mat, name, positive_array(f"module.{name}", getattr(mat, name), n))
    over = np.flatnonzero(mat.draft > mat.height)
    if over.size:
        m = over[0]
        raise ValidationError(f"module.draft[{m + 1}]", float(mat.draft[m]),
                              f"must not exceed module.height = {mat.height[m]}")
    if not isinstance(mat.water, Water):
        raise ValidationError("mat.water", mat.water, "must be a Water")
    mat.gap = non_negative("mat.gap", mat.gap)
    for name, gm in (("GM_L", mat.gm_longitudinal()), ("GM_T", mat.gm_transverse())):
        bad = np.flatnonzero(~(np.isfinite(gm) & (gm > 0)))
        if bad.size:
            m = bad[0]
            raise ValidationError(f"module.height[{m + 1}]", float(mat.height[m]),
                                  f"gives a metacentric height {name} = {gm[m]:.6g} that is not "
                                  "positive and finite (the module is unstable)")
    # A = rho g L b, B = A d GM_L, C = A d GM_T cannot over- or underflow once GM_L, GM_T are
    # positive and finite: every input lies in [1e-30, 1e30] (limits.py), so A is in
    # [1e-90, 1e90] and B, C in about [9e-167, 9e208]; no refusal of them is needed
    _check_edges(mat, n, ROW, COLUMN)
    _check_loads(mat, n)


def _check_edges(mat, n: int, ROW: int, COLUMN: int) -> None:
    e = mat.edges
    e.a, e.b = _whole("connections.a", e.a), _whole("connections.b", e.b)
    e.direction, e.kind = _whole("connections.direction", e.direction), \
        _whole("connections.kind", e.kind)
    for name in ("stiffness", "lock_positive", "lock_negative"):
        arr = np.asarray(getattr(e, name), float)
        if arr.shape != (e.size, 2):
            raise ValidationError(f"connections.{name}", getattr(e, name),
                                  f"must hold ({e.size}, 2) values: bending, twist per connection")
        setattr(e, name, arr)
    seen: dict = {}
    for i in range(e.size):
        where = f"connections[{i + 1}]"
        a, b, d = int(e.a[i]), int(e.b[i]), int(e.direction[i])
        for side, m in (("a", a), ("b", b)):
            if not 0 <= m < n:
                raise ValidationError(f"{where}.{side}", m, f"must be a module 0..{n - 1} (0-based)")
        if d not in (ROW, COLUMN):
            raise ValidationError(f"{where}.direction", d, "must be 'row' (0) or 'column' (1)")
        dr, dc = (0, 1) if d == ROW else (1, 0)
        if (mat.row[b] - mat.row[a], mat.column[b] - mat.column[a]) != (dr, dc):
            raise ValidationError(f"{where}", (a + 1, b + 1),
                                  f"modules {a + 1} at ({mat.row[a] + 1}, {mat.column[a] + 1}) and "
                                  f"{b + 1} at ({mat.row[b] + 1}, {mat.column[b] + 1}) are not "
                                  f"neighbours along a {'row' if d == ROW else 'column'}: b must "
                                  f"sit at (row{'+1' if d else ''}, column{'' if d else '+1'}) of a")
        if (a, b) in seen:
            raise ValidationError(where, (a + 1, b + 1),
                                  f"joins the same modules as connections[{seen[a, b] + 1}]")
        seen[a, b] = i
        try:
            kind = Kind(int(e.kind[i]))
        except ValueError:
            raise ValidationError(f"{where}.kind", int(e.kind[i]),
                                  f"must be one of {[k.name.lower() for k in Kind]}") from None
        for r, rot in enumerate(("bending", "twist")):
            if kind == Kind.ELASTIC:
                k = e.stiffness[i, r]
                if not (np.isfinite(k) and k >= 0):
                    raise ValidationError(f"{where}.stiffness ({rot})", float(k),
                                          "must be finite and not negative")
            if kind == Kind.HINGED_RIGID:
                for name in ("lock_positive", "lock_negative"):
                    v = getattr(e, name)[i, r]
                    if not v > 0:
                        raise ValidationError(f"{where}.{name} ({rot})", float(v),
                                              "must be a positive magnitude (the lock angle)")


def _check_loads(mat, n: int) -> None:
    ld = mat.loads
    if not isinstance(ld, MatLoads):
        raise ValidationError("mat.loads", ld, "must be a MatLoads")
    if ld.n != n:
        raise ValidationError("loads.n", ld.n, f"must equal the number of modules {n}")
    m = ld.point_module
    reach_x = (mat.length[m] + mat.gap) / 2
    reach_y = (mat.breadth[m] + mat.gap) / 2
    off = np.flatnonzero((np.abs(ld.point_x) > reach_x * (1 + 1e-12))
                         | (np.abs(ld.point_y) > reach_y * (1 + 1e-12)))
    if off.size:
        i = off[0]
        raise ValidationError(f"loads.point[{i + 1}] (x, y)", (float(ld.point_x[i]),
                                                               float(ld.point_y[i])),
                              f"is off module {m[i] + 1}: |x| <= (L+gap)/2 = {reach_x[i]:.6g} and "
                              f"|y| <= (b+gap)/2 = {reach_y[i]:.6g} from its centre")
