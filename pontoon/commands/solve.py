"""``pontoon solve``: solve a case file, a PONTOON PONT.DAT, or the Fortran programs' input files.

    pontoon solve CASE.toml            (every key: docs/user-guide.md; examples/)
    pontoon solve --pont-dat PONT.DAT
    pontoon solve --fortran PARAMS LOADS --pontoons N --connection hinged|elastic|rigid|hinged-rigid [--ke KE] [--ei EI]

each with ``--formulation``, ``--coefficients``, ``--rules``; outputs ``--json FILE`` (with
``--steps none|events|all``), ``--report FILE`` (the Appendix H text format), ``--plot FILE``
(PNG), and ``--check``.  stdout gets a short summary (pontoon.io.summary), stderr the progress
of a long solve (pontoon.io.progress, fed by the load path's progress callback) and the validity warnings (pontoon.checks.validity), which
also go into the result's notes.

Output files are written whole or not at all: their folders are checked before solving, and
every file is written to a temporary file first, then renamed.  Options that do not apply are
refused: the --fortran options elsewhere, ``--steps`` without ``--json``, ``--coefficients`` and
``--rules pontoon`` with rigid modules (a case file's ``coefficients = "derived"``, the default,
changes nothing for them and is accepted; ``"printed"`` is refused).  Exit status: 0 done; 2 wrong input (one line on stderr naming the field, the
value and the rule; nothing is written); 3 a bug (one line; ``PONTOON_TRACEBACK=1`` shows its
traceback; nothing is written); 4 ``--check`` found a failure (the files asked for are written,
the failing check is printed).
"""
from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

from pontoon.commands.options import count, real
from pontoon.errors import CyclingError, SingularSystemError, ValidationError
from pontoon.io.atomic import write_all
from pontoon.io.progress import MODES
from pontoon.io.result_json import STEPS


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("case", nargs="?", metavar="CASE.toml",
                        help="a case file (every key: docs/user-guide.md; examples/ has some)")
    src = parser.add_mutually_exclusive_group()
    src.add_argument("--pont-dat", metavar="FILE",
                     help="an input file of the thesis's program PONTOON (appendix G)")
    src.add_argument("--fortran", nargs=2, metavar=("PARAMS", "LOADS"),
                     help="the parameter and load files of the thesis's Fortran programs "
                          "(appendices A-E; legacy/cases/table1 has an example)")
    fortran = parser.add_argument_group("with --fortran only")
    fortran.add_argument("--pontoons", type=count, metavar="N", help="number of pontoons")
    fortran.add_argument("--connection", choices=["hinged", "elastic", "rigid", "hinged-rigid"],
                         help="the connection at every joint")
    fortran.add_argument("--ke", type=real, metavar="K",
                         help="rotational stiffness of an elastic connection (moment per radian)")
    fortran.add_argument("--ei", type=real, metavar="EI",
                         help="bending stiffness of every module (force x length^2), for beams")
    model = parser.add_argument_group("model")
    model.add_argument("--formulation", choices=["rigid-modules", "beams"],
                       help="rigid modules on hydrostatic springs (chapter 3) or beams on an "
                            "elastic foundation (chapter 4); default: the case file's [solve] "
                            "formulation, else rigid-modules (beams for --pont-dat)")
    model.add_argument("--coefficients", choices=["printed", "derived"],
                       help="beam element coefficients: derived exactly (default) or as the "
                            "thesis printed them (for comparison; beams only)")
    model.add_argument("--rules", choices=["physical", "pontoon"], default="physical",
                       help="event rules of the load path: physical (default: lock at the stop "
                            "angle, unlock at zero moment) or PONTOON's own (beams only, for "
                            "comparison with the program)")
    model.add_argument("--path", choices=["auto", "fast", "full"], default="auto",
                       help="how the load path is followed: auto (default: fast wherever "
                            "there is a hinged-rigid joint), fast (local updates; compiled with "
                            "numba from 200 joints up, interpreted below), full (a whole solve "
                            "per increment); the same events and end state to round-off")
    out = parser.add_argument_group("output (stdout always gets a short summary)")
    out.add_argument("--json", metavar="FILE",
                     help="write the results as JSON (every field: docs/results.md)")
    out.add_argument("--steps", choices=STEPS, default=None,
                     help="load steps in the JSON: none, events (default: the joint states "
                          "after each event) or all (also displacements, rotations, moments)")
    out.add_argument("--no-steps", dest="steps", action="store_const", const="none",
                     help="the same as --steps none")
    out.add_argument("--report", metavar="FILE",
                     help="write the thesis's Appendix H text report (PONTOON's format)")
    out.add_argument("--plot", metavar="FILE.png",
                     help="draw the deflected shape with the joint states and moments (PNG; "
                          "needs matplotlib: pip install 'pontoon[plot]')")
    out.add_argument("--check", action="store_true",
                     help="check the end state: vertical equilibrium, the joint conditions and, "
                          "for rigid modules, the independent QP with its KKT residuals; exit "
                          "status 4 if a check fails")
    out.add_argument("--progress", choices=MODES, default="auto",
                     help="progress lines on stderr: auto (default: when a solve takes more "
                          "than 2 s), always, never")


def _check_outputs(args: argparse.Namespace) -> list[tuple[str, Path]]:
    """The output files asked for, checked before anything is solved or written: each must lie in
    an existing, writable folder, must not be a folder itself, must not be one of the inputs, and
    --json and --report must differ."""
    named = [(opt, value) for opt, value in (("--json", args.json), ("--report", args.report),
                                             ("--plot", args.plot)) if value is not None]
    if args.steps is not None and args.json is None:
        raise ValidationError("--steps", args.steps, "applies only with --json FILE")
    args.steps = args.steps or "events"          # the default, once it is known to apply
    for opt, value in named:
        if not value.strip() or value.endswith(("/", os.sep)) or Path(value).name in ("", ".", ".."):
            raise ValidationError(opt, value, "must name a file")
    outputs = [(opt, Path(value)) for opt, value in named]
    inputs = [Path(x) for x in [args.case, args.pont_dat, *(args.fortran or [])] if x]
    for opt, target in outputs:
        folder = target.parent
        if target.is_dir():
            raise ValidationError(opt, str(target), "is a directory, not a file")
        if not folder.is_dir():
            raise ValidationError(opt, str(target), f"must be in an existing folder "
                                  f"({folder} does not exist)")
        if not os.access(folder, os.W_OK | os.X_OK):
            raise ValidationError(opt, str(target), f"must be in a writable folder "
                                  f"({folder} is not writable)")
        if target.exists() and not os.access(target, os.W_OK):
            raise ValidationError(opt, str(target), "exists and is not writable")
        for source in inputs:
            if source.exists() and target.exists() and os.path.samefile(source, target):
                raise ValidationError(opt, str(target), "must not be an input file")
    for k, (opt, target) in enumerate(outputs):
        for first, other in outputs[:k]:
            if target.resolve() == other.resolve():
                raise ValidationError(opt, str(target), f"must differ from {first}")
    if args.plot is not None:
        try:
            import matplotlib  # noqa: F401
        except ImportError:
            raise ValidationError("--plot", args.plot, "needs matplotlib: pip install "
                                  "'pontoon[plot]'") from None
    return outputs


FORTRAN_ONLY = ("pontoons", "connection", "ke", "ei")

EPILOG = ("Units are those of the input, consistent (SI: g = 9.81, m, N; the thesis: g = 1, m, "
          "kgf). Exit status: 0 done; 2 wrong input (one line naming the field, the value and "
          "the rule; nothing written); 3 an internal error (nothing written); 4 --check failed "
          "(the files asked for are written).")


def load(args: argparse.Namespace):
    """(structure, formulation, coefficients) from the command-line arguments."""
    from pontoon.io import inputs
    given = [x for x in (args.case, args.pont_dat, args.fortran) if x]
    if len(given) != 1:
        raise ValidationError("input", [str(g) for g in given],
                              "give exactly one of CASE, --pont-dat FILE or --fortran PARAMS LOADS")
    if not args.fortran:
        for name in FORTRAN_ONLY:
            if getattr(args, name) is not None:
                raise ValidationError(f"--{name}", getattr(args, name),
                                      "applies only to --fortran PARAMS LOADS")
    options: dict = {}
    if args.case:
        structure, options = inputs.load_case(args.case)
        default = "rigid-modules"
    elif args.pont_dat:
        structure, default = inputs.read_pont_dat(args.pont_dat), "beams"
    else:
        if args.pontoons is None or args.connection is None:
            raise ValidationError("--fortran", args.fortran, "needs --pontoons N and --connection")
        structure = inputs.read_fortran(*args.fortran, args.pontoons, args.connection, args.ke,
                                        args.ei)
        default = "rigid-modules"
    formulation = args.formulation or options.get("formulation", default)
    coefficients = args.coefficients or options.get("coefficients", "derived")
    if formulation == "rigid-modules" and (args.coefficients or coefficients == "printed"):
        where = "--coefficients" if args.coefficients else "solve.coefficients"
        raise ValidationError(where, coefficients, "applies to the beam formulation only (rigid "
                              "modules have no element coefficients)")
    if formulation == "rigid-modules" and args.rules == "pontoon":
        raise ValidationError("--rules", "pontoon", "applies to the beam formulation only "
                              "(PONTOON's rules act on beam elements)")
    return structure, formulation, coefficients


def _solve(structure, formulation: str, coefficients: str, rules: str, progress,
           path: str = "auto"):
    """pontoon.solver.solve, reporting to ``progress`` as the load path advances."""
    from pontoon.solver import solve
    return solve(structure, formulation, coefficients, rules=rules, progress=progress, path=path)


def _checks(structure, result, rules: str) -> tuple[list[str], bool]:
    """--check: the lines to print and whether every check passed (pontoon.checks)."""
    from pontoon.checks.solution import joint_conditions, vertical_equilibrium
    checks = [vertical_equilibrium(structure, result)]
    lines = []
    if rules == "pontoon":
        lines.append("check joint conditions: not checked (PONTOON's rules lock on chord "
                     "rotations, so its joints need not sit at their stops)")
    else:
        checks.append(joint_conditions(structure, result))
    if result.formulation == "rigid-modules":
        from pontoon.checks.end_state import check_end_state
        qp = check_end_state(structure, result)
        lines.append(qp.summary().replace("end-state check", "check end state against the "
                                          "independent QP:", 1))
        ok = qp.ok
    else:
        lines.append("check end state against the QP: not applicable (beams: the element "
                     "shapes change with the joint states, so no fixed energy is minimised)")
        ok = True
    lines = ["check " + c.line() for c in checks] + lines
    return lines, ok and all(c.ok for c in checks)


def run(args: argparse.Namespace) -> int:
    from pontoon.checks.validity import NO_DEPTHS_NOTE, validity_warnings
    from pontoon.io.progress import Progress
    from pontoon.io.report import report
    from pontoon.io.summary import summary
    try:
        outputs = _check_outputs(args)
        structure, formulation, coefficients = load(args)
        from pontoon.model.mat import Mat
        if isinstance(structure, Mat):       # rows x columns: pontoon.commands.solve_mat
            from pontoon.commands.solve_mat import run_mat
            return run_mat(args, structure, formulation, outputs, write_all)
        progress = Progress(args.progress)
        progress.start(f"{structure.n} modules ({formulation})")
        result = _solve(structure, formulation, coefficients, args.rules, progress,
                        getattr(args, "path", "auto"))
        progress.done(len(result.events), result.solves)
        warnings = validity_warnings(structure, result, depths=not args.pont_dat)
        result.notes.extend(([] if not args.pont_dat else [NO_DEPTHS_NOTE]) + warnings)
        check_lines, checks_ok = _checks(structure, result, args.rules) if args.check else ([], True)
        from pontoon.io.result_json import to_json
        from pontoon.io.plots import chain_png
        texts = {"--json": lambda: to_json(result, steps=args.steps),
                 "--report": lambda: report(structure, result),
                 "--plot": lambda: chain_png(structure, result)}
        write_all([(opt, target, texts[opt]()) for opt, target in outputs])
    except ValidationError as exc:
        print(f"pontoon solve: error: {exc}", file=sys.stderr)
        return 2
    except (SingularSystemError, CyclingError) as exc:
        # no one input field is at fault: name the choice that met it (issue 12: every error
        # names a field, a value and a rule)
        where = (f"--rules = {args.rules!r}" if isinstance(exc, CyclingError) else
                 f"--formulation = {formulation!r}")
        print(f"pontoon solve: error: {where}: {exc}", file=sys.stderr)
        return 2
    except OSError as exc:
        print(f"pontoon solve: error: {exc.filename or ''}: {exc.strerror or exc}",
              file=sys.stderr)
        return 2
    except Exception as exc:     # a bug: say so in one line; PONTOON_TRACEBACK=1 shows where
        if os.environ.get("PONTOON_TRACEBACK"):
            raise
        print(f"pontoon solve: internal error: {type(exc).__name__}: {exc} (nothing was written; "
              "set PONTOON_TRACEBACK=1 for the traceback)", file=sys.stderr)
        return 3
    for w in warnings:
        print(f"pontoon solve: {w}", file=sys.stderr)
    sys.stdout.write(summary(structure, result, args.rules))
    for line in check_lines:
        print(line)
    for opt, target in outputs:
        print(f"wrote {target} ({opt[2:]})")
    if not checks_ok:
        print("pontoon solve: a check failed (exit status 4; the files asked for are written)",
              file=sys.stderr)
        return 4
    return 0
