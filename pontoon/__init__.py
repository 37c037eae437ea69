"""pontoon: the clean solver for in-line arrays of floating modules (thesis chapters 3 and 4).

    from pontoon import Module, Connection, Loads, Structure, Water, solve
    st = Structure.uniform(Module(0.6, 0.28, 0.2, 0.03, 5.04, EI=50.0), 9,
                           Connection.hinged_rigid(0.011765), Loads(9, centre_forces=[0]*4+[147.15]+[0]*4))
    result = solve(st, "beams", "derived")      # or "rigid-modules"; coefficients "printed"
    result.events, result.final.displacement, result.to_json()

Method, equations and sign conventions: docs/method.md.  Modules: model (input, validation),
rigid (chapter 3), beams + elements + printed (chapter 4), loadpath (events), qp (end-state
check), results / report (output), inputs (case files), solver (entry point), examples (thesis).
"""
from __future__ import annotations

from .errors import CyclingError, SingularSystemError, ValidationError
from .model import Connection, JointState, Kind, Loads, Module, Structure, Water
from .solver import solve

__all__ = ["Connection", "CyclingError", "JointState", "Kind", "Loads", "Module",
           "SingularSystemError", "Structure", "ValidationError", "Water", "solve"]
