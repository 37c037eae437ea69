"""Types that the formulations, the load path and the results share (below all of them).

``FREE``, ``SPRING`` and ``LOCKED`` are the solver modes of a rotation slot (a joint of a chain);
``JointState`` is the load-path state of a hinged-rigid slot; ``Increment`` is one linear
response; ``Event`` one change of state on the load path.
"""
from __future__ import annotations

from dataclasses import dataclass
from enum import IntEnum

import numpy as np

#: solver modes of a rotation slot: free (moment 0), elastic spring, locked (rotation fixed)
FREE, SPRING, LOCKED = 0, 1, 2


class JointState(IntEnum):
    """State of a joint on the load path; the value is PONTOON's J(I) (appendix G line 4)."""

    LOCKED_NEGATIVE = -1
    FREE = 0
    LOCKED_POSITIVE = 1

    @property
    def label(self) -> str:
        """The state of a hinged-rigid joint as pontoon reports it: 'open' (free between its
        stops), 'locked +' (at +lock_positive), 'locked -' (at -lock_negative)."""
        return {-1: "locked -", 0: "open", 1: "locked +"}[int(self)]

    @property
    def cond(self) -> str:
        """PONTOON's COND. word for this state (appendix G lines 65-70, 78-83): 'pin',
        'fixed (+)', 'fixed (-)'.  Only the Appendix H text report prints it."""
        return {-1: "fixed (-)", 0: "pin", 1: "fixed (+)"}[int(self)]


#: What connects each joint of a chain (pontoon.model.chain.joint_connections): the two free
#: ends, the four connection kinds of section 3.3.4, and the axis of a symmetric half.
CONNECTIONS = ("free end", "hinged", "elastic", "rigid", "hinged-rigid", "axis")

#: Every joint state that pontoon reports (JSON ``state``; docs/results.md says what each means).
JOINT_STATES = ("free end", "hinged", "elastic", "rigid", "open", "locked +", "locked -",
                "held +", "held -", "axis")


def joint_state_labels(connection: np.ndarray, states: np.ndarray,
                       held: np.ndarray | None = None) -> list[str]:
    """The reported state of every joint, in one vectorised pass (O(n)).

    ``connection``: one of CONNECTIONS per joint; ``states``: JointState value per joint;
    ``held``: mask of locked hinged-rigid joints whose stop carries a pulling moment (the load
    path's 'held' rule, pontoon.path.loadpath._resolve), reported 'held +' / 'held -'.  Joints
    that are not hinged-rigid report their connection ('free end', 'hinged', 'elastic',
    'rigid', 'axis'); a hinged-rigid joint 'open', 'locked +', 'locked -', 'held +' or 'held -'."""
    connection = np.asarray(connection, dtype=object)
    st = np.asarray(states)
    hr = connection == "hinged-rigid"
    out = connection.copy()
    out[hr & (st == 0)] = "open"
    out[hr & (st > 0)] = "locked +"
    out[hr & (st < 0)] = "locked -"
    if held is not None:
        h = hr & np.asarray(held, bool)
        out[h & (st > 0)] = "held +"
        out[h & (st < 0)] = "held -"
    return out.tolist()


@dataclass
class Increment:
    """The response to the whole load with fixed joint states: ``phi`` and ``mu`` per joint (n+1)
    and ``vector``, every other linear output flattened (the formulation unpacks it)."""

    phi: np.ndarray
    mu: np.ndarray
    vector: np.ndarray


@dataclass
class Event:
    """One change of joint state: at ``load_factor`` the joint ``joint`` (0-based; 1-based in
    reports) changed by ``change`` ('lock +', 'lock -', 'unlock +', 'unlock -')."""

    load_factor: float
    joint: int
    change: str


@dataclass(frozen=True)
class Slots:
    """The rotation slots of a structure: one per relative rotation that a connection governs
    (a chain: one per joint 0..n, the free ends and a symmetric half's axis included; a mat: the
    bending and the twist of every connector).  The load path works on slots only.

    ``base``: solver mode (FREE/SPRING/LOCKED) with every hinged-rigid slot free;
    ``compliance``: 1/k of a SPRING slot; ``hinged_rigid``: mask of the slots that lock;
    ``lock_positive``, ``lock_negative``: their stop magnitudes (inf elsewhere)."""

    base: np.ndarray
    compliance: np.ndarray
    hinged_rigid: np.ndarray
    lock_positive: np.ndarray
    lock_negative: np.ndarray

    @property
    def size(self) -> int:
        return len(self.base)

    def modes(self, states: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Solver mode and compliance of every slot for the load-path ``states`` (JointState)."""
        mode = self.base.copy()
        mode[self.hinged_rigid & (np.asarray(states) != JointState.FREE)] = LOCKED
        return mode, self.compliance
