"""The JSON form of a mat solve (pontoon.model.results.MatResult), format ``pontoon.mat-result/1``.

Numbering from 1 (modules row-major as the case file numbers them, connectors in the order of
the edge list, slots as ``[connector, 'bending' | 'twist']``); signs as docs/method.md "Mat
arrays" states them.  One module, connector, event or step per line (as pontoon.io.result_json).

* ``modules``: index, row, column, heave, pitch, roll at load factor 1;
* ``connectors``: index, modules [a, b], direction ('row' along x, 'column' across), shear, and
  per rotation ('bending', 'twist') its state, relative rotation, moment and whether the moment
  is ``determined`` by statics (false: a minimum-norm choice inside a locked loop);
* ``events``: load factor, connector, rotation, change;
* ``steps`` (``steps`` = 'none', 'events' or 'all'): the load factor and the states after each
  event ('all': also heave and the moments).
"""
from __future__ import annotations

from pontoon.io.json_lines import dumps

from pontoon.model.results import MatResult
from pontoon.model.states import JointState

FORMAT = "pontoon.mat-result/1"
STEPS = ("none", "events", "all")
ROTATIONS = ("bending", "twist")
CONVENTIONS = ("heave and forces positive downward; pitch = dz/dx, roll = dz/dy; per connector "
               "from module a (before) to b (after, along x for 'row', along y for 'column'): "
               "bending = slope of a - slope of b across the edge, twist = slope of a - slope "
               "of b along the edge line (+y for 'row', +x for 'column'); moments positive with "
               "their rotation; shear = the downward force a's side passes to b; "
               "units are those of the input (docs/method.md, Mat arrays)")


def _labels(states) -> list[str]:
    return [JointState(int(v)).label for v in states]


def _modules(result: MatResult) -> list[dict]:
    f = result.final
    return [{"index": m + 1, "row": int(r) + 1, "column": int(c) + 1, "heave": z, "pitch": p,
             "roll": q}
            for m, (r, c, z, p, q) in enumerate(zip(result.row.tolist(), result.column.tolist(),
                                                     f.heave.tolist(), f.pitch.tolist(),
                                                     f.roll.tolist()))]


def _connectors(result: MatResult) -> list[dict]:
    f = result.final
    labels = _labels(f.states)
    rot, mom = f.rotation.tolist(), f.moment.tolist()
    det = f.determined.tolist() if f.determined is not None else [True] * len(rot)
    out = []
    for k, (a, b, d, v) in enumerate(zip(result.a.tolist(), result.b.tolist(),
                                         result.direction.tolist(), f.shear.tolist())):
        row = {"index": k + 1, "modules": [a + 1, b + 1], "direction": ("row", "column")[d],
               "shear": v}
        for r, name in enumerate(ROTATIONS):
            s = 2 * k + r
            row[name] = {"state": labels[s], "rotation": rot[s], "moment": mom[s],
                         "determined": det[s]}
        out.append(row)
    return out


def _steps(result: MatResult, steps: str) -> list[dict]:
    if steps not in STEPS:
        raise ValueError(f"steps = {steps!r}: must be one of {STEPS}")
    if steps == "none":
        return []
    out = []
    for s in result.steps:
        row = {"load_factor": float(s.load_factor), "states": _labels(s.states)}
        if steps == "all":
            row["heave"], row["moment"] = s.heave.tolist(), s.moment.tolist()
        out.append(row)
    return out


def to_dict(result: MatResult, steps: str = "events") -> dict:
    """The JSON form of ``result`` (see the module docstring)."""
    f = result.final
    return {"format": FORMAT, "formulation": result.formulation,
            "rows": int(result.row.max()) + 1, "columns": int(result.column.max()) + 1,
            "load_factor": float(f.load_factor), "solves": result.solves,
            "indeterminate": f.indeterminate, "conventions": CONVENTIONS,
            "modules": _modules(result), "connectors": _connectors(result),
            "events": [{"load_factor": float(e.load_factor), "connector": e.joint // 2 + 1,
                        "rotation": ROTATIONS[e.joint % 2], "change": e.change}
                       for e in result.events],
            "steps_written": steps, "steps": _steps(result, steps), "notes": list(result.notes)}


def to_json(result: MatResult, steps: str = "events") -> str:
    """``to_dict(result, steps)`` as JSON text, one list entry per line."""
    return dumps(to_dict(result, steps))
