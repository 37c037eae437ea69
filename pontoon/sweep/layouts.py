"""What a sweep needs to know of its base structure, for a chain and for a mat alike.

A sweep moves a load over *positions*, varies the lock angles of *lock units* and records
displacements at *points* and moments and states at rotation *slots*:

======================  ===================================  ====================================
                        chain (pontoon.model.Structure)      mat (pontoon.model.mat.Mat)
======================  ===================================  ====================================
positions               modules 1..n, or joints 1..n+1       modules 1..n (row-major for a grid)
load kinds              uniform, centre_force, joint_force   centre_force, pressure
points (displacement)   joints 1..n+1                        modules 1..n (heave at the centre)
slots (moment, state)   joints 1..n+1 (the ends: none)       2 per connector: bending, twist
lock units              hinged-rigid joints 2..n             hinged-rigid connectors 1..E
======================  ===================================  ====================================

Numbers are 1-based as in the case files; arrays inside are 0-based.
"""
from __future__ import annotations

from dataclasses import replace

import numpy as np

from pontoon.model import Connection, Kind, Loads, Structure


class ChainLayout:
    """An in-line chain: joint j between modules j-1 and j (pontoon.model.chain)."""

    kind = "chain"
    load_kinds = {"uniform": "module", "centre_force": "module", "joint_force": "joint"}
    point = "joint"
    unit = "joint"

    def __init__(self, structure: Structure):
        self.base = structure

    def count(self, what: str) -> int:
        return self.base.n + (1 if what == "joint" else 0)

    def points(self) -> int:
        return self.base.n + 1

    def hinged_rigid_slots(self) -> np.ndarray:
        hr = np.zeros(self.base.n + 1, bool)
        hr[1:-1] = [c.kind == Kind.HINGED_RIGID for c in self.base.connections]
        return hr

    def lock_units(self) -> list[int]:
        """The 1-based joints whose lock angles can vary."""
        return [j + 2 for j, c in enumerate(self.base.connections) if c.kind == Kind.HINGED_RIGID]

    def unit_slots(self, units) -> np.ndarray:
        return np.asarray(units, int) - 1

    def nominal_locks(self) -> tuple[np.ndarray, np.ndarray]:
        pos, neg = np.full(self.base.n + 1, np.nan), np.full(self.base.n + 1, np.nan)
        for j, c in enumerate(self.base.connections, start=1):
            if c.kind == Kind.HINGED_RIGID:
                pos[j], neg[j] = c.lock_positive, c.lock_negative
        return pos, neg

    def with_case(self, load_kind: str, position: int, magnitude: float, keep: bool,
                  units, pos: np.ndarray, neg: np.ndarray) -> Structure:
        base, n = self.base, self.base.n
        names = ("joint_forces", "joint_moments", "centre_forces", "centre_moments", "uniform")
        arrays = {k: (getattr(base.loads, k).copy() if keep else
                      np.zeros(n + 1 if k.startswith("joint") else n)) for k in names}
        target = {"uniform": "uniform", "centre_force": "centre_forces",
                  "joint_force": "joint_forces"}[load_kind]
        arrays[target][position - 1] += magnitude
        connections = list(base.connections)
        for j in units:
            connections[j - 2] = Connection.hinged_rigid(float(pos[j - 1]), float(neg[j - 1]))
        return replace(base, connections=connections, loads=Loads(n, **arrays))

    def extract(self, result) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(displacement per point, moment per slot, state per slot), one row per step."""
        return (np.array([s.displacement for s in result.steps]),
                np.array([s.moment for s in result.steps]),
                np.array([s.states for s in result.steps]))

    def freeboard(self, structure: Structure) -> np.ndarray:
        """height - draft at each joint: the lower of its (one or two) modules."""
        fb = np.array([m.height - m.draft for m in structure.modules])
        out = np.empty(structure.n + 1)
        out[0], out[-1] = fb[0], fb[-1]
        out[1:-1] = np.minimum(fb[:-1], fb[1:])
        return out

    def x(self) -> np.ndarray:
        """x of joints 0..n: module lengths (and the gaps between modules) added up."""
        s = self.base
        x = np.concatenate([[0.0], np.cumsum(s.lengths)])
        x[1:] += s.gap * np.arange(s.n)
        return x


class MatLayout:
    """A mat of rigid modules (pontoon.model.mat): heave per module, two slots per connector."""

    kind = "mat"
    load_kinds = {"centre_force": "module", "pressure": "module"}
    point = "module"
    unit = "connector"

    def __init__(self, mat):
        self.base = mat

    def count(self, what: str) -> int:
        return self.base.n

    def points(self) -> int:
        return self.base.n

    def hinged_rigid_slots(self) -> np.ndarray:
        return np.repeat(self.base.edges.kind == int(Kind.HINGED_RIGID), 2)

    def lock_units(self) -> list[int]:
        return [int(e) + 1 for e in np.flatnonzero(self.base.edges.kind == int(Kind.HINGED_RIGID))]

    def unit_slots(self, units) -> np.ndarray:
        e = np.asarray(units, int) - 1
        return np.stack([2 * e, 2 * e + 1], 1).ravel()

    def nominal_locks(self) -> tuple[np.ndarray, np.ndarray]:
        e = self.base.edges
        hr = self.hinged_rigid_slots()
        pos, neg = e.lock_positive.ravel().astype(float), e.lock_negative.ravel().astype(float)
        return np.where(hr, pos, np.nan), np.where(hr, neg, np.nan)

    def with_case(self, load_kind: str, position: int, magnitude: float, keep: bool,
                  units, pos: np.ndarray, neg: np.ndarray):
        from pontoon.model.mat_loads import PER_MODULE, MatLoads

        base, n = self.base, self.base.n
        ld = base.loads
        arrays = {k: (getattr(ld, k).copy() if keep else np.zeros(n)) for k in PER_MODULE}
        arrays[{"centre_force": "force", "pressure": "pressure"}[load_kind]][position - 1] += magnitude
        points = {k: getattr(ld, k) for k in ("point_module", "point_x", "point_y", "point_force")} \
            if keep else {}
        edges = replace(base.edges, lock_positive=base.edges.lock_positive.copy(),
                        lock_negative=base.edges.lock_negative.copy())
        slots = self.unit_slots(units)
        edges.lock_positive.reshape(-1)[slots] = pos[slots]
        edges.lock_negative.reshape(-1)[slots] = neg[slots]
        return replace(base, edges=edges, loads=MatLoads(n, **arrays, **points),
                       notes=list(base.notes))

    def extract(self, result) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        return (np.array([s.heave for s in result.steps]),
                np.array([s.moment for s in result.steps]),
                np.array([s.states for s in result.steps]))

    def freeboard(self, mat) -> np.ndarray:
        """height - draft of each module (at its centre)."""
        return np.asarray(mat.height - mat.draft, float)

    def x(self) -> np.ndarray:
        """Module numbers 1..n (a mat has no single axis; its figures are plan views)."""
        return np.arange(1, self.base.n + 1, dtype=float)


def layout_of(base):
    """The layout of a chain Structure or a Mat."""
    if isinstance(base, Structure):
        return ChainLayout(base)
    try:
        from pontoon.model.mat import Mat
    except ModuleNotFoundError:      # pragma: no cover - the mat model is part of pontoon
        Mat = ()
    if isinstance(base, Mat):
        return MatLayout(base)
    raise TypeError(f"a sweep's base must be a chain Structure or a Mat, not {type(base).__name__}")
