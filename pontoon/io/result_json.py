"""The JSON form of a solve's results (pontoon.model.results.Result).

Numbering from 1; signs as docs/method.md states them.
"""
from __future__ import annotations

import json

from pontoon.model.results import Result


def to_dict(result: Result) -> dict:
    """The JSON form of ``result`` (joints, members, events, steps; numbered from 1)."""
    f = result.final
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
        if result.heave is not None:
            row["heave"], row["pitch"] = float(result.heave[m]), float(result.pitch[m])
        members.append(row)
    events = [{"load_factor": float(e.load_factor), "joint": e.joint + 1, "change": e.change}
              for e in result.events]
    steps = [{"load_factor": float(s.load_factor), "states": s.labels(),
              "displacement": [float(v) for v in s.displacement]} for s in result.steps]
    return {"formulation": result.formulation, "coefficients": result.coefficients,
            "symmetric_half": result.symmetric_half, "solves": result.solves,
            "conventions": "displacement and force positive downward; rotations are slopes "
                           "dz/dx; relative_rotation = slope left - slope right (positive "
                           "sagging); moments sagging positive; end_shears (T_L, T_R) and "
                           "end_moments (M_L, M_R) as eq 4.81 / Appendix H",
            "joints": joints, "members": members, "events": events, "steps": steps,
            "notes": result.notes}

def to_json(result: Result, indent: int | None = 1) -> str:
    """``to_dict(result)`` as JSON text."""
    return json.dumps(to_dict(result), indent=indent)
