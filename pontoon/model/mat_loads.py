"""Loads on the modules of a mat (thesis eq 3.46: F_ij, M_1ij, M_2ij at each module's centre).

Per module m (n values each): ``force`` at the centre (positive down), ``pitch_moment`` M_1
(about the y axis, conjugate to the pitch theta = dz/dx: it does work M_1 * theta),
``roll_moment`` M_2 (about the x axis, conjugate to the roll phi = dz/dy) and ``pressure`` (force
per area, uniform over the module's L x b).  Point loads: ``point_module``, ``point_x``,
``point_y`` (local coordinates from the module's centre, along x and y) and ``point_force``; a
point load may sit on the module or on its half of the gap up to the connector
(|x| <= (L+L1)/2, |y| <= (b+L1)/2), checked by pontoon.model.mat_checks.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from pontoon.errors import ValidationError, finite

PER_MODULE = ("force", "pitch_moment", "roll_moment", "pressure")
PER_POINT = ("point_x", "point_y", "point_force")


def _values(name: str, value, length: int, what: str) -> np.ndarray:
    if value is None:
        return np.zeros(length)
    raw = np.asarray(value, dtype=object) if not (isinstance(value, np.ndarray)
                                                  and value.dtype.kind in "iuf") else value
    if raw.shape != (length,):
        raise ValidationError(name, value, f"must hold {length} values, one per {what}")
    if raw.dtype.kind in "iuf":
        arr = raw.astype(float)
        bad = np.flatnonzero(~np.isfinite(arr))
        if bad.size:
            raise ValidationError(f"{name}[{bad[0] + 1}]", float(arr[bad[0]]), "must be finite")
        return arr
    return np.array([finite(f"{name}[{i + 1}]", v) for i, v in enumerate(raw)], dtype=float)


@dataclass
class MatLoads:
    """Loads on ``n`` modules (see the module docstring); every array is validated here."""

    n: int
    force: np.ndarray | None = None
    pitch_moment: np.ndarray | None = None
    roll_moment: np.ndarray | None = None
    pressure: np.ndarray | None = None
    point_module: np.ndarray | None = None
    point_x: np.ndarray | None = None
    point_y: np.ndarray | None = None
    point_force: np.ndarray | None = None

    def __post_init__(self) -> None:
        n = self.n
        if isinstance(n, (bool, np.bool_)) or not isinstance(n, (int, np.integer)) or n < 1:
            raise ValidationError("loads.n", n, "must be a whole number of modules >= 1")
        self.n = int(n)
        for name in PER_MODULE:
            setattr(self, name, _values(f"loads.{name}", getattr(self, name), self.n, "module"))
        pm = [] if self.point_module is None else self.point_module
        pm = np.asarray(pm, dtype=object).ravel()
        for i, m in enumerate(pm):
            if isinstance(m, (bool, np.bool_)) or not isinstance(m, (int, np.integer)) \
                    or not 0 <= m < self.n:
                raise ValidationError(f"loads.point_module[{i + 1}]", m,
                                      f"must be a module number 0..{self.n - 1} (0-based)")
        self.point_module = pm.astype(int)
        for name in PER_POINT:
            setattr(self, name, _values(f"loads.{name}", getattr(self, name), len(pm), "point load"))

    def generalized(self, length: np.ndarray, breadth: np.ndarray):
        """(F, M_1, M_2) per module at its centre: the centre loads, the pressure's resultant
        p L b, and each point load P at (x, y) as P, P x, P y on its module."""
        F = self.force + self.pressure * length * breadth
        M1, M2 = self.pitch_moment.copy(), self.roll_moment.copy()
        np.add.at(F, self.point_module, self.point_force)
        np.add.at(M1, self.point_module, self.point_force * self.point_x)
        np.add.at(M2, self.point_module, self.point_force * self.point_y)
        return F, M1, M2

    def scaled(self, factor: float) -> "MatLoads":
        return MatLoads(self.n, self.force * factor, self.pitch_moment * factor,
                        self.roll_moment * factor, self.pressure * factor, self.point_module,
                        self.point_x, self.point_y, self.point_force * factor)

    def renumbered(self, new_of: np.ndarray, order: np.ndarray) -> "MatLoads":
        """These loads with module ``order[k]`` as module k (``new_of`` the inverse)."""
        return MatLoads(self.n, self.force[order], self.pitch_moment[order],
                        self.roll_moment[order], self.pressure[order],
                        new_of[self.point_module], self.point_x, self.point_y, self.point_force)
