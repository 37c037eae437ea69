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
    for j, c in enumerate(structure.connections, start=1):
        if c.kind == Kind.RIGID:
            mode[j] = LOCKED
        elif c.kind == Kind.ELASTIC and c.stiffness > 0:
            mode[j], compliance[j] = SPRING, 1.0 / c.stiffness
        elif c.kind == Kind.HINGED_RIGID:
            hr[j], up[j], lo[j] = True, c.lock_positive, c.lock_negative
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
    names = {Kind.HINGED: "hinged", Kind.ELASTIC: "elastic", Kind.RIGID: "rigid",
             Kind.HINGED_RIGID: "hinged-rigid"}
    out = np.array(["free end"] + [names[c.kind] for c in structure.connections] + ["free end"],
                   dtype=object)
    if structure.symmetric_half:
        out[-1] = "axis"
    return out
