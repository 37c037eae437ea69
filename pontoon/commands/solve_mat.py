"""``pontoon solve`` for a mat case file (a ``[mat]`` table; pontoon.io.mat_case).

Called by pontoon.commands.solve once the case is read, inside its error handling (wrong input:
one line, exit 2, nothing written).  Outputs: ``--json`` (pontoon.io.mat_json), ``--plot``
(pontoon.io.mat_plots); ``--report`` (the Appendix H text of a chain) does not apply to a mat;
``--check``: equilibrium of force and both moments and the independent QP end state
(pontoon.checks.end_state.check_end_state, which assembles pontoon.checks.mat_end_state), exit 4
when either fails.
"""
from __future__ import annotations

import argparse
import sys

import numpy as np

from pontoon.errors import ValidationError
from pontoon.model.mat import Mat
from pontoon.model.results import MatResult

CHECK_TOL = 1e-9


def summary(mat: Mat, result: MatResult) -> str:
    """A few lines for stdout: size, events, largest heave, locked rotations, indeterminacy."""
    f = result.final
    m = int(np.argmax(np.abs(f.heave)))
    locked = f.states != 0
    lines = [f"{mat.rows} x {mat.columns} mat: {mat.n} modules, {mat.edges.size} connectors "
             f"({result.formulation})",
             f"events: {len(result.events)} (linear solves: {result.solves})",
             f"largest heave: {f.heave[m]:.6g} at module {m + 1} (row {mat.row[m] + 1}, "
             f"column {mat.column[m] + 1}; positive down)",
             f"locked rotations at load factor 1: {int(locked.sum())} "
             f"(+ {int((f.states > 0).sum())}, - {int((f.states < 0).sum())})"]
    if f.indeterminate:
        lines.append(f"indeterminate moments: {int((~f.determined).sum())} (locked loops; the "
                     "minimum-norm choice is reported, resultants across cuts are unique)")
    return "\n".join(lines) + "\n"


def checks(mat: Mat, result: MatResult) -> tuple[list[str], bool]:
    """--check: equilibrium from the loads as given, and the independent QP end state."""
    from pontoon.checks.end_state import check_end_state
    f = result.final
    x, y = mat.centres()
    ld = mat.loads
    F = ld.force + ld.pressure * mat.length * mat.breadth
    A, B, C = mat.hydrostatics()
    R = A * f.heave
    px, py = x[ld.point_module] + ld.point_x, y[ld.point_module] + ld.point_y
    load = (F.sum() + ld.point_force.sum(),
            (F * x).sum() + (ld.point_force * px).sum() + ld.pitch_moment.sum(),
            (F * y).sum() + (ld.point_force * py).sum() + ld.roll_moment.sum())
    react = (R.sum(), (R * x).sum() + (B * f.pitch).sum(), (R * y).sum() + (C * f.roll).sum())
    size = max(x.max() + mat.length.max(), y.max() + mat.breadth.max())
    scale = max(np.abs(F).sum() + np.abs(ld.point_force).sum(), 1e-300)
    worst = max(abs(load[0] - react[0]) / scale, abs(load[1] - react[1]) / (scale * size),
                abs(load[2] - react[2]) / (scale * size))
    qp = check_end_state(mat, result)
    ok_eq = worst <= CHECK_TOL
    return [f"check equilibrium (force, moments about y and x): worst {worst:.2e} relative "
            f"({'ok' if ok_eq else 'FAILED'})",
            qp.summary().replace("end-state check", "check end state against the independent "
                                 "QP:", 1)], ok_eq and qp.ok


def run_mat(args: argparse.Namespace, mat: Mat, formulation: str, outputs, write_all) -> int:
    """Solve ``mat`` and write the outputs named on the command line (see the module docstring)."""
    from pontoon.solver import solve
    for opt, _ in outputs:
        if opt == "--report":
            raise ValidationError("--report", args.report, "the Appendix H report is for "
                                  "chains; a mat writes --json and --plot")
    if args.rules != "physical":
        raise ValidationError("--rules", args.rules, "a mat follows the 'physical' rules only")
    from pontoon.io.progress import Progress
    progress = Progress(args.progress)
    progress.start(f"{mat.rows} x {mat.columns} mat, {mat.n} modules ({formulation})")
    result = solve(mat, formulation, progress=progress, path=getattr(args, "path", "auto"))
    progress.done(len(result.events), result.solves)
    lines, ok = checks(mat, result) if args.check else ([], True)
    from pontoon.io.mat_json import to_json
    makers = {"--json": lambda: to_json(result, steps=args.steps)}
    if any(opt == "--plot" for opt, _ in outputs):
        from pontoon.io.mat_plots import mat_png
        makers["--plot"] = lambda: mat_png(mat, result)
    write_all([(opt, target, makers[opt]()) for opt, target in outputs])
    sys.stdout.write(summary(mat, result))
    for line in lines:
        print(line)
    for opt, target in outputs:
        print(f"wrote {target} ({opt[2:]})")
    if not ok:
        print("pontoon solve: a check failed (exit status 4; the files asked for are written)",
              file=sys.stderr)
        return 4
    return 0
