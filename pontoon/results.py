"""Results of a solve as plain dataclasses with numpy arrays, and their JSON form.

Numbering inside the arrays is 0-based (joints 0..n, modules 0..n-1); JSON and reports number
from 1.  Signs (docs/method.md): displacement positive downward, slopes dz/dx, relative rotation
phi = slope left - slope right (positive sagging), moments sagging positive; member end forces
(T_L, M_L, T_R, M_R) as eq 4.81 and Appendix H print them.
"""
from __future__ import annotations

import json
from dataclasses import dataclass, field

import numpy as np

from .loadpath import Event
from .model import JointState


@dataclass
class State:
    """Everything at one load factor: ``states`` (JointState value per joint), joint
    ``displacement``, ``slope`` (n+1, 2: left and right of each joint), ``relative_rotation``,
    ``moment`` (joint moments), member ``end_shear`` (n, 2: T_L, T_R) and ``end_moment``
    (n, 2: M_L, M_R); ``dof_rotation``: the joint rotation accumulated only while the joint is
    locked or rigid (PONTOON's ROTN.Z: a pinned joint has no rotation DOF)."""

    load_factor: float
    states: np.ndarray
    displacement: np.ndarray
    slope: np.ndarray
    relative_rotation: np.ndarray
    moment: np.ndarray
    end_shear: np.ndarray
    end_moment: np.ndarray
    axis: bool = False
    dof_rotation: np.ndarray | None = None

    @property
    def rotation(self) -> np.ndarray:
        """One rotation per joint: the mean of the slopes on its two sides (the one side at an end)."""
        s = self.slope.copy()
        s[0, 0], s[-1, 1] = s[0, 1], s[-1, 0]
        return s.mean(axis=1)

    def labels(self) -> list[str]:
        """PONTOON's COND. labels; the last joint of a symmetric half is 'axis'."""
        out = [JointState(int(v)).label for v in self.states]
        if self.axis:
            out[-1] = "axis"
        return out


@dataclass
class Result:
    """A solve: ``formulation``, ``coefficients``, ``events`` and ``steps`` (the state after each
    event, the last one at load factor 1), ``solves`` (linear solves used), ``symmetric_half``
    and, for the rigid-module formulation, module ``heave`` and ``pitch`` at the end."""

    formulation: str
    coefficients: str
    events: list[Event]
    steps: list[State]
    solves: int
    symmetric_half: bool = False
    heave: np.ndarray | None = None
    pitch: np.ndarray | None = None
    notes: list[str] = field(default_factory=list)

    @property
    def final(self) -> State:
        return self.steps[-1]

    def to_dict(self) -> dict:
        f = self.final
        joints = [{"index": j + 1, "displacement": float(f.displacement[j]),
                   "rotation": float(f.rotation[j]), "slope_left": float(f.slope[j, 0]),
                   "slope_right": float(f.slope[j, 1]),
                   "relative_rotation": float(f.relative_rotation[j]),
                   "moment": float(f.moment[j]), "state": f.labels()[j]}
                  for j in range(len(f.displacement))]
        members = []
        for m in range(len(f.end_shear)):
            row = {"index": m + 1, "joints": [m + 1, m + 2],
                   "end_shears": [float(v) for v in f.end_shear[m]],
                   "end_moments": [float(v) for v in f.end_moment[m]]}
            if self.heave is not None:
                row["heave"], row["pitch"] = float(self.heave[m]), float(self.pitch[m])
            members.append(row)
        events = [{"load_factor": float(e.load_factor), "joint": e.joint + 1, "change": e.change}
                  for e in self.events]
        steps = [{"load_factor": float(s.load_factor), "states": s.labels(),
                  "displacement": [float(v) for v in s.displacement]} for s in self.steps]
        return {"formulation": self.formulation, "coefficients": self.coefficients,
                "symmetric_half": self.symmetric_half, "solves": self.solves,
                "conventions": "displacement and force positive downward; rotations are slopes "
                               "dz/dx; relative_rotation = slope left - slope right (positive "
                               "sagging); moments sagging positive; end_shears (T_L, T_R) and "
                               "end_moments (M_L, M_R) as eq 4.81 / Appendix H",
                "joints": joints, "members": members, "events": events, "steps": steps,
                "notes": self.notes}

    def to_json(self, indent: int | None = 1) -> str:
        return json.dumps(self.to_dict(), indent=indent)
