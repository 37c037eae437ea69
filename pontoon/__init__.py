"""pontoon: the clean solver for in-line arrays of floating modules (thesis chapters 3 and 4).

    from pontoon import Module, Connection, Loads, Structure, Water, solve
    st = Structure.uniform(Module(0.6, 0.28, 0.2, 0.03, 5.04, EI=50.0), 9,
                           Connection.hinged_rigid(0.011765), Loads(9, centre_forces=[0]*4+[147.15]+[0]*4))
    result = solve(st, "beams", "derived")      # or "rigid-modules"; coefficients "printed"
    result.events, result.final.displacement   # pontoon.io.result_json.to_json(result)

Method, equations and sign conventions: docs/method.md.  Layout (dependencies point one way,
commands -> io -> path/checks -> formulations -> model):

    model/         modules, connections, loads, structures; shared states and result types
    formulations/  rigid modules (chapter 3), beams + element matrices (chapter 4)
    path/          the event-driven load path; PONTOON's own event rules
    checks/        the end state as a convex QP, with its KKT residuals
    io/            case files, PONT.DAT and Fortran inputs, JSON results, the Appendix H report
    commands/      the command line (pontoon solve / reproduce / audit)
    reproduction/  the thesis's cases and the report of ``pontoon reproduce``
    solver.py      the entry point: solve(structure, formulation, coefficients)
"""
from __future__ import annotations

from pontoon.errors import CyclingError, SingularSystemError, ValidationError
from pontoon.model import Connection, JointState, Kind, Loads, Module, Structure, Water


def __getattr__(name: str):
    """``pontoon.solve``, imported on first use: the solver pulls in scipy and the load path's
    kernels, which a program that only needs the model, a legacy port or the command line's
    help does not (start-up time of every ``python -m pontoon...``)."""
    if name == "solve":
        from pontoon.solver import solve
        return solve
    raise AttributeError(f"module 'pontoon' has no attribute {name!r}")

__all__ = ["Connection", "CyclingError", "JointState", "Kind", "Loads", "Module",
           "SingularSystemError", "Structure", "ValidationError", "Water", "solve"]
