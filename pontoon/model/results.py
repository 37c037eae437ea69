"""Results of a solve as plain dataclasses with numpy arrays (their JSON form: pontoon.io.result_json).

Numbering inside the arrays is 0-based (joints 0..n, modules 0..n-1); JSON and reports number
from 1.  Signs (docs/method.md): displacement positive downward, slopes dz/dx, relative rotation
phi = slope left - slope right (positive sagging), moments sagging positive; member end forces
(T_L, M_L, T_R, M_R) as eq 4.81 and Appendix H print them.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from pontoon.model.states import Event, JointState, joint_state_labels


@dataclass
class State:
    """Everything at one load factor: ``states`` (JointState value per joint), joint
    ``displacement``, ``slope`` (n+1, 2: left and right of each joint), ``relative_rotation``,
    ``moment`` (joint moments), member ``end_shear`` (n, 2: T_L, T_R) and ``end_moment``
    (n, 2: M_L, M_R); ``dof_rotation``: the joint rotation accumulated only while the joint is
    locked or rigid (PONTOON's ROTN.Z: a pinned joint has no rotation DOF); ``connection``: what
    connects each joint (pontoon.model.states.CONNECTIONS; one array shared by all steps);
    ``held``: mask of locked joints whose stop pulls (the load path's 'held' rule);
    ``chord_rotation``: with PONTOON's rules only, the chord rotation T(I) its rules act on
    (pontoon.path.pontoon_rules)."""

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
    connection: np.ndarray | None = None
    held: np.ndarray | None = None
    chord_rotation: np.ndarray | None = None

    @property
    def rotation(self) -> np.ndarray:
        """One rotation per joint: the mean of the slopes on its two sides (the one side at an end)."""
        s = self.slope.copy()
        s[0, 0], s[-1, 1] = s[0, 1], s[-1, 0]
        return s.mean(axis=1)

    def labels(self) -> list[str]:
        """The state of every joint (pontoon.model.states.JOINT_STATES: 'free end', 'hinged',
        'elastic', 'rigid', 'open', 'locked +', 'locked -', 'held +', 'held -', 'axis').
        Without ``connection`` every joint is taken as hinged-rigid with free ends."""
        connection = self.connection
        if connection is None:
            connection = np.array(["free end"] + ["hinged-rigid"] * (len(self.states) - 2)
                                  + ["axis" if self.axis else "free end"], dtype=object)
        return joint_state_labels(connection, self.states, self.held)

    def conds(self) -> list[str]:
        """PONTOON's COND. words (appendix G lines 65-70): 'pin' for a free end or a free
        (hinged or open) joint, 'fixed (+)' / 'fixed (-)' for a locked one, 'fixed (+)' for the
        axis of a symmetric half (J(N) = 1, line 60); joints PONTOON cannot have keep their
        names ('rigid', 'elastic')."""
        out = [JointState(int(v)).cond for v in self.states]
        if self.connection is not None:
            for j in np.flatnonzero(np.isin(self.connection, ("rigid", "elastic"))):
                out[j] = str(self.connection[j])
        if self.axis:
            out[-1] = "fixed (+)"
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


@dataclass
class MatState:
    """A mat at one load factor: ``states`` (JointState per slot: bending of connector e at 2e,
    twist at 2e+1), module ``heave``, ``pitch``, ``roll`` (n), per slot the relative
    ``rotation`` and ``moment``, per connector the ``shear`` (the downward force that module a's
    side passes to b).  ``determined``: per slot, whether its moment is fixed by statics (False
    where locked loops leave it indeterminate: then ``moment`` is the minimum-norm choice)."""

    load_factor: float
    states: np.ndarray
    heave: np.ndarray
    pitch: np.ndarray
    roll: np.ndarray
    rotation: np.ndarray
    moment: np.ndarray
    shear: np.ndarray
    determined: np.ndarray | None = None

    @property
    def indeterminate(self) -> bool:
        return self.determined is not None and not bool(np.all(self.determined))


@dataclass
class MatResult:
    """A mat solve: ``events`` (Event.joint is the slot), ``steps`` (MatState after each event,
    the last at load factor 1), ``solves``, the layout (module ``row``, ``column``; connector
    ``a``, ``b``, ``direction`` 0 row / 1 column) and ``notes``."""

    formulation: str
    events: list[Event]
    steps: list[MatState]
    solves: int
    row: np.ndarray
    column: np.ndarray
    a: np.ndarray
    b: np.ndarray
    direction: np.ndarray
    notes: list[str] = field(default_factory=list)

    @property
    def final(self) -> MatState:
        return self.steps[-1]
