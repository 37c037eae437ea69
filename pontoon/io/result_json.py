"""The JSON form of a solve's results (pontoon.model.results.Result); every field: docs/results.md.

Numbering from 1; signs as docs/method.md states them.  The cost is linear in the number of
joints times the number of steps written: every array is converted once (``ndarray.tolist``), the
joint states are labelled once per step, and the text is written by the C encoder of ``json``,
one joint, member, event or step per line (benchmarks/json_output.py measures it).

``steps`` chooses how much of the load path is written (``STEPS``):

* ``"none"``: no steps (``steps`` is an empty list; ``steps_written`` says why);
* ``"events"``: per step its load factor and the state of every joint after it;
* ``"all"``: also the displacement, relative rotation and moment of every joint at each step.

Not a number (NaN, infinity) is refused (ValueError), never written.
"""
from __future__ import annotations

from pontoon.io.json_lines import dumps

from pontoon.model.results import Result, State

FORMAT = "pontoon.result/1"
STEPS = ("none", "events", "all")
CONVENTIONS = ("displacement and force positive downward; rotations are slopes dz/dx; "
               "relative_rotation = slope left - slope right (positive sagging); moments sagging "
               "positive; end_shears (T_L, T_R) and end_moments (M_L, M_R) as eq 4.81 / Appendix H; "
               "units are those of the input (docs/results.md)")


def _joints(f: State) -> list[dict]:
    idx = range(1, len(f.displacement) + 1)
    rot = f.rotation.tolist()
    cols = zip(idx, f.connection.tolist() if f.connection is not None else [None] * len(rot),
               f.labels(), f.displacement.tolist(), rot, f.slope[:, 0].tolist(),
               f.slope[:, 1].tolist(), f.relative_rotation.tolist(), f.moment.tolist())
    out = []
    for j, conn, state, w, r, sl, sr, phi, mu in cols:
        row = {"index": j, "connection": conn, "state": state, "displacement": w, "rotation": r,
               "slope_left": sl, "slope_right": sr, "relative_rotation": phi, "moment": mu}
        if conn is None:
            del row["connection"]
        out.append(row)
    if f.chord_rotation is not None:          # PONTOON's rules: the rotation they act on
        for row, t in zip(out, f.chord_rotation.tolist()):
            row["chord_rotation"] = t
    return out


def _members(result: Result) -> list[dict]:
    f = result.final
    shear, moment = f.end_shear.tolist(), f.end_moment.tolist()
    rigid = result.heave is not None
    heave = result.heave.tolist() if rigid else None
    pitch = result.pitch.tolist() if rigid else None
    out = []
    for m in range(len(shear)):
        row = {"index": m + 1, "joints": [m + 1, m + 2], "end_shears": shear[m],
               "end_moments": moment[m]}
        if rigid:
            row["heave"], row["pitch"] = heave[m], pitch[m]
        out.append(row)
    return out


def _steps(result: Result, steps: str) -> list[dict]:
    if steps not in STEPS:
        raise ValueError(f"steps = {steps!r}: must be one of {STEPS}")
    if steps == "none":
        return []
    out = []
    for s in result.steps:
        row = {"load_factor": float(s.load_factor), "states": s.labels()}
        if steps == "all":
            row["displacement"] = s.displacement.tolist()
            row["relative_rotation"] = s.relative_rotation.tolist()
            row["moment"] = s.moment.tolist()
        out.append(row)
    return out


def to_dict(result: Result, steps: str = "events") -> dict:
    """The JSON form of ``result`` (joints, members, events, steps; numbered from 1)."""
    return {"format": FORMAT, "formulation": result.formulation,
            "coefficients": result.coefficients, "symmetric_half": result.symmetric_half,
            "modules": len(result.final.end_shear), "load_factor": float(result.final.load_factor),
            "solves": result.solves, "conventions": CONVENTIONS,
            "joints": _joints(result.final), "members": _members(result),
            "events": [{"load_factor": float(e.load_factor), "joint": e.joint + 1,
                        "change": e.change} for e in result.events],
            "steps_written": steps, "steps": _steps(result, steps),
            "notes": list(result.notes)}


def to_json(result: Result, steps: str = "events") -> str:
    """``to_dict(result, steps)`` as JSON text: one key per line, and one joint, member, event or
    step per line inside the lists (readable with ``grep`` and diff, and written in linear time
    by the C encoder)."""
    return dumps(to_dict(result, steps))


__all__ = ["FORMAT", "STEPS", "to_dict", "to_json"]
