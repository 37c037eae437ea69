"""The mat view of a structure: R rows by C columns of rigid modules (thesis sections 3.4, 5.2.2).

A mat is modules as arrays of their properties and grid positions, and its connections as an
edge list.  Rows run along x: module (r, c) is joined to (r, c+1) by a **row** connection (along
x, "along the rows") and to (r+1, c) by a **column** connection (across y, "across the rows").
Module numbering is free (any order of the arrays); the builder :meth:`Mat.grid` numbers
row-major, m = r*C + c, and reports number from 1.

Each module has heave z (positive down), pitch theta = dz/dx and roll phi = dz/dy, with the
hydrostatic stiffnesses of eqs 3.40-3.44 done right (the thesis labels both metacentric heights
GM_t): A = rho g L b, B = rho g L b d GM_L, C = rho g L b d GM_T,
GM_L = d/2 + L^2/(12 d) - D/2, GM_T = d/2 + b^2/(12 d) - D/2.

Every edge e has two rotation slots, 2e (bending about the edge line) and 2e+1 (twist about the
line between the centres); see docs/method.md "Mat arrays".  Loads: pontoon.model.mat_loads.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from pontoon.errors import ValidationError, finite, non_negative, positive
from pontoon.model.limits import check_modules
from pontoon.model.mat_loads import MatLoads
from pontoon.model.structure import Kind, Module, Water

ROW, COLUMN = 0, 1
DIRECTIONS = {"row": ROW, "column": COLUMN}
BENDING, TWIST = 0, 1


@dataclass(frozen=True)
class MatConnection:
    """A connector's kind and parameters, for its bending (index 0) and its twist (index 1).

    ``stiffness`` (moment per radian, ELASTIC), ``lock_positive``/``lock_negative`` (positive
    magnitudes in radians, HINGED_RIGID) apply to both rotations unless ``twist_stiffness``,
    ``twist_lock_positive`` or ``twist_lock_negative`` is given ("the action is in both axes",
    section 5.1)."""

    kind: Kind = Kind.HINGED
    stiffness: float | None = None
    lock_positive: float | None = None
    lock_negative: float | None = None
    twist_stiffness: float | None = None
    twist_lock_positive: float | None = None
    twist_lock_negative: float | None = None

    def __post_init__(self) -> None:
        if not isinstance(self.kind, Kind):
            object.__setattr__(self, "kind", Kind.parse(self.kind))
        if self.lock_negative is None and self.lock_positive is not None:
            object.__setattr__(self, "lock_negative", self.lock_positive)
        for own in ("stiffness", "lock_positive", "lock_negative"):
            if getattr(self, "twist_" + own) is None:
                object.__setattr__(self, "twist_" + own, getattr(self, own))
        names = ("stiffness", "twist_stiffness") if self.kind == Kind.ELASTIC else \
            ("lock_positive", "lock_negative", "twist_lock_positive", "twist_lock_negative") \
            if self.kind == Kind.HINGED_RIGID else ()
        for name in names:
            value = getattr(self, name)
            if value is None:
                raise ValidationError(f"connection.{name}", None,
                                      f"is required for a {self.kind.name.lower()} connection")
            if self.kind == Kind.ELASTIC:
                non_negative(f"connection.{name}", value)
            elif not (isinstance(value, float) and value == math.inf) and \
                    not finite(f"connection.{name}", value) > 0:
                raise ValidationError(f"connection.{name}", value,
                                      "must be a positive magnitude (the lock angle)")

    @classmethod
    def of(cls, value, where: str = "connection") -> "MatConnection":
        """A MatConnection from a MatConnection, a chain Connection or a dict of the fields."""
        if isinstance(value, MatConnection):
            return value
        if isinstance(value, dict):
            known = set(cls.__dataclass_fields__)
            for key in value:
                if key not in known:
                    raise ValidationError(f"{where}.{key}", value[key],
                                          f"is not a known key; known: {sorted(known)}")
            return cls(**value)
        if hasattr(value, "kind") and hasattr(value, "lock_positive"):
            return cls(value.kind, value.stiffness, value.lock_positive, value.lock_negative)
        raise ValidationError(where, value, "must be a connection (or a dict of its fields)")

    def pair(self, name: str) -> tuple[float, float]:
        """(bending, twist) value of ``name`` ('stiffness', 'lock_positive', 'lock_negative')."""
        own, twist = getattr(self, name), getattr(self, "twist_" + name)
        return (np.inf if own is None else float(own), np.inf if twist is None else float(twist))


@dataclass
class Edges:
    """The connectors as an edge list: module ``a`` and module ``b`` (b is a's neighbour at
    column+1 for ROW, row+1 for COLUMN), ``direction`` (ROW/COLUMN), ``kind`` (Kind value) and
    per rotation (E, 2: bending, twist) ``stiffness``, ``lock_positive``, ``lock_negative``
    (inf where they do not apply)."""

    a: np.ndarray
    b: np.ndarray
    direction: np.ndarray
    kind: np.ndarray
    stiffness: np.ndarray
    lock_positive: np.ndarray
    lock_negative: np.ndarray

    @property
    def size(self) -> int:
        return len(self.a)

    @classmethod
    def from_list(cls, items: list[tuple[int, int, int, MatConnection]]) -> "Edges":
        """Edges from (a, b, direction, MatConnection) tuples."""
        if not items:
            z = np.zeros(0, int)
            e = np.zeros((0, 2))
            return cls(z, z.copy(), z.copy(), z.copy(), e, e.copy(), e.copy())
        a, b, d, c = zip(*items)
        return cls(np.array(a, int), np.array(b, int), np.array(d, int),
                   np.array([int(x.kind) for x in c], int),
                   np.array([x.pair("stiffness") for x in c]),
                   np.array([x.pair("lock_positive") for x in c]),
                   np.array([x.pair("lock_negative") for x in c]))


@dataclass
class Mat:
    """Rigid modules on a grid and the connectors between neighbours (see the module docstring).

    Per module m: grid ``row`` and ``column``, ``length`` L (along x), ``breadth`` b (along y),
    ``height`` D, ``draft`` d; ``edges`` the connectors; ``loads`` (MatLoads); ``water``; ``gap``
    L1 between neighbouring modules in both directions (the connector sits mid-gap, eqs 3.47,
    3.48).  Validated on construction; ``hydrostatics()`` gives A, B, C per module."""

    row: np.ndarray
    column: np.ndarray
    length: np.ndarray
    breadth: np.ndarray
    height: np.ndarray
    draft: np.ndarray
    edges: Edges
    loads: MatLoads
    water: Water = field(default_factory=Water)
    gap: float = 0.0
    notes: list[str] = field(default_factory=list)

    def __post_init__(self) -> None:
        from pontoon.model.mat_checks import validate
        validate(self)

    @property
    def n(self) -> int:
        return len(self.row)

    @property
    def rows(self) -> int:
        return int(self.row.max()) + 1

    @property
    def columns(self) -> int:
        return int(self.column.max()) + 1

    def index(self) -> np.ndarray:
        """(rows, columns) array of the module number at each grid position."""
        grid = np.full((self.rows, self.columns), -1)
        grid[self.row, self.column] = np.arange(self.n)
        return grid

    def hydrostatics(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """A, B, C per module (eqs 3.40-3.44, metacentric heights GM_L and GM_T)."""
        L, b, d, D = self.length, self.breadth, self.draft, self.height
        rg = self.water.weight_density
        A = rg * L * b
        return A, A * d * self.gm_longitudinal(), A * d * self.gm_transverse()

    def gm_longitudinal(self) -> np.ndarray:
        """GM_L = d/2 + L^2/(12 d) - D/2 (eq 3.43; printed as GM_t)."""
        return self.draft / 2 + self.length ** 2 / (12 * self.draft) - self.height / 2

    def gm_transverse(self) -> np.ndarray:
        """GM_T = d/2 + b^2/(12 d) - D/2 (eq 3.44)."""
        return self.draft / 2 + self.breadth ** 2 / (12 * self.draft) - self.height / 2

    def centres(self) -> tuple[np.ndarray, np.ndarray]:
        """Plan positions (x, y) of the module centres: along each row the lengths and gaps add
        up from x = 0, along each column the breadths and gaps from y = 0.  An empty grid
        position takes the size of its grid column (length: the first module present in that
        column) and of its grid row (breadth: the first module present in that row), so that the
        modules after it keep their places beside their neighbours in the other direction; a
        column or row with no module at all takes no room."""
        grid = self.index()
        x, y = np.zeros(self.n), np.zeros(self.n)
        column_length = [self._first_size(grid[:, c], self.length) for c in range(self.columns)]
        row_breadth = [self._first_size(grid[r, :], self.breadth) for r in range(self.rows)]
        for r in range(self.rows):
            at = 0.0
            for c in range(self.columns):
                m = grid[r, c]
                size = self.length[m] if m >= 0 else column_length[c]
                if m >= 0:
                    x[m] = at + size / 2
                at += size + self.gap if size else 0.0
        for c in range(self.columns):
            at = 0.0
            for r in range(self.rows):
                m = grid[r, c]
                size = self.breadth[m] if m >= 0 else row_breadth[r]
                if m >= 0:
                    y[m] = at + size / 2
                at += size + self.gap if size else 0.0
        return x, y

    @staticmethod
    def _first_size(line: np.ndarray, size: np.ndarray) -> float:
        """The size of the first module present in one grid line (0 if it has none)."""
        present = line[line >= 0]
        return float(size[present[0]]) if present.size else 0.0

    def arms(self) -> np.ndarray:
        """(E, 2) distances from the centres of a and b to their connector: (L+L1)/2 along a
        row, (b+L1)/2 across (eqs 3.47, 3.48)."""
        e = self.edges
        size = np.where(e.direction[:, None] == ROW,
                        self.length[np.stack([e.a, e.b], 1)], self.breadth[np.stack([e.a, e.b], 1)])
        return (size + self.gap) / 2

    @classmethod
    def grid(cls, rows: int, columns: int, module: Module, row_connection=None,
             column_connection=None, overrides: dict | None = None, loads: MatLoads | None = None,
             water: Water | None = None, gap: float = 0.0) -> "Mat":
        """``rows`` x ``columns`` copies of ``module`` (row-major numbering m = r*C + c), every
        row connection (along x) ``row_connection`` and every column connection (across y)
        ``column_connection`` (hinged when None), ``overrides`` {(a, b): connection} (0-based
        module numbers of two neighbours), ``loads`` (no load when None)."""
        for name, v in (("mat.rows", rows), ("mat.columns", columns)):
            if isinstance(v, (bool, np.bool_)) or not isinstance(v, (int, np.integer)) or v < 1:
                raise ValidationError(name, v, "must be a whole number >= 1")
        if not isinstance(module, Module):
            raise ValidationError("mat.module", module, "must be a Module")
        module.hydrostatics(water or Water())        # its mass floats it at its draft
        rc = MatConnection.of(row_connection or MatConnection(), "mat.row_connection")
        cc = MatConnection.of(column_connection or MatConnection(), "mat.column_connection")
        n = check_modules("mat.rows*mat.columns", rows * columns)   # before allocating
        items = []
        for r in range(rows):
            for c in range(columns):
                m = r * columns + c
                if c + 1 < columns:
                    items.append([m, m + 1, ROW, rc])
                if r + 1 < rows:
                    items.append([m, m + columns, COLUMN, cc])
        where = {(a, b): i for i, (a, b, _, _) in enumerate(items)}
        for key, value in (overrides or {}).items():
            a, b = (int(k) for k in key)
            pair = (a, b) if (a, b) in where else (b, a)
            if pair not in where:
                raise ValidationError(f"mat.overrides[{a + 1}, {b + 1}]", value,
                                      "must join two neighbouring modules (1-based numbers)")
            items[where[pair]][3] = MatConnection.of(value, f"mat.overrides[{a + 1}, {b + 1}]")
        r, c = np.divmod(np.arange(n), columns)
        full = np.full(n, 1.0)
        return cls(r, c, full * module.length, full * module.breadth, full * module.height,
                   full * module.draft, Edges.from_list([tuple(i) for i in items]),
                   loads if loads is not None else MatLoads(n), water or Water(), gap)

    def renumbered(self, order: np.ndarray, edge_order: np.ndarray | None = None) -> "Mat":
        """The same mat with module ``order[k]`` as new module k (and the edges in
        ``edge_order``): the answer must not change (a numbering-independence check)."""
        order = np.asarray(order)
        new_of = np.empty_like(order)
        new_of[order] = np.arange(len(order))
        e = self.edges
        eo = np.arange(e.size) if edge_order is None else np.asarray(edge_order)
        edges = Edges(new_of[e.a[eo]], new_of[e.b[eo]], e.direction[eo], e.kind[eo],
                      e.stiffness[eo], e.lock_positive[eo], e.lock_negative[eo])
        return Mat(self.row[order], self.column[order], self.length[order], self.breadth[order],
                   self.height[order], self.draft[order], edges,
                   self.loads.renumbered(new_of, order), self.water, self.gap)


def positive_array(name: str, value, n: int) -> np.ndarray:
    """``value`` (scalar or n values) as n positive finite floats, else a ValidationError."""
    arr = np.broadcast_to(np.asarray(value, dtype=object), (n,)) if np.ndim(value) == 0 \
        else np.asarray(value, dtype=object)
    if arr.shape != (n,):
        raise ValidationError(name, value, f"must hold {n} values, one per module")
    return np.array([positive(f"{name}[{i + 1}]", v) for i, v in enumerate(arr)])
