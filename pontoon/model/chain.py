"""The chain view of a structure: joint j lies between module j-1 and module j (joints 0 and n
are the free ends), so the rotation slots of an in-line structure are its joints 0..n.

This is the one place where that numbering is turned into slots; the solvers and the load path
work on slots (pontoon.model.states.Slots).
"""
from __future__ import annotations

import numpy as np

from pontoon.model.states import FREE, LOCKED, SPRING, Slots
from pontoon.model.structure import Kind, Structure


def chain_slots(structure: Structure) -> Slots:
    """One slot per joint 0..n of ``structure``: rigid joints LOCKED, elastic ones SPRING (a zero
    stiffness is a hinge), hinged-rigid ones free between their stops, and the last joint of a
    symmetric half LOCKED (the axis of symmetry: zero slope)."""
    n = structure.n
    mode = np.full(n + 1, FREE)
    compliance = np.zeros(n + 1)
    hr = np.zeros(n + 1, bool)
    up, lo = np.full(n + 1, np.inf), np.full(n + 1, np.inf)
    cons = structure.connections
    kind = _kinds(structure)                 # joint j: cons[j - 1]
    mode[1:n][kind == Kind.RIGID] = LOCKED
    for i in np.flatnonzero(kind == Kind.ELASTIC):
        if cons[i].stiffness > 0:
            mode[i + 1], compliance[i + 1] = SPRING, 1.0 / cons[i].stiffness
    i = np.flatnonzero(kind == Kind.HINGED_RIGID)
    hr[i + 1] = True
    up[i + 1] = [cons[k].lock_positive for k in i]
    lo[i + 1] = [cons[k].lock_negative for k in i]
    if structure.symmetric_half:
        mode[n] = LOCKED
    return Slots(mode, compliance, hr, up, lo)


def joint_modes(structure: Structure, states: np.ndarray,
                slots: Slots | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Solver mode and compliance of each joint 0..n of the chain ``structure`` for ``states``."""
    return (slots or chain_slots(structure)).modes(states)


def joint_connections(structure: Structure) -> np.ndarray:
    """What connects each joint 0..n of the chain ``structure`` (pontoon.model.states.CONNECTIONS):
    'free end' at joints 0 and n, the connection kind of each interior joint, and 'axis' for
    joint n of a symmetric half."""
    names = np.array(["hinged", "elastic", "rigid", "hinged-rigid"], dtype=object)   # by Kind
    out = np.full(structure.n + 1, "free end", dtype=object)
    out[1:-1] = names[_kinds(structure)]
    if structure.symmetric_half:
        out[-1] = "axis"
    return out


def _kinds(structure: Structure) -> np.ndarray:
    """The Kind of each connection, as integers (connection j - 1 at joint j)."""
    cons = structure.connections
    return np.fromiter((c.kind for c in cons), np.int64, len(cons))
