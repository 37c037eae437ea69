"""``pontoon solve``: solve a case file, a PONTOON PONT.DAT, or the Fortran programs' input files.

    pontoon solve CASE.toml            (format: golden/reference/case-format.toml)
    pontoon solve --pont-dat PONT.DAT
    pontoon solve --fortran PARAMS LOADS --pontoons N --connection hinged|elastic|rigid|hinged-rigid [--ke KE]

each with ``--formulation rigid-modules|beams``, ``--coefficients printed|derived``,
``--json FILE`` and ``--report FILE`` (the Appendix H text format).  Output files are written
whole or not at all: their folders are checked before solving, and both are written to
temporary files first, then renamed.  Wrong input gives one line on stderr naming the field, the
value and the rule, and exit status 2; nothing is written then.  A failure that is a bug (any
other exception) gives one line and exit status 3; ``PONTOON_TRACEBACK=1`` shows its traceback.
The --pontoons, --connection, --ke and --ei options belong to --fortran and are an error elsewhere.
"""
from __future__ import annotations

import argparse
import os
import sys
import tempfile
from pathlib import Path

from pontoon.errors import CyclingError, SingularSystemError, ValidationError


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("case", nargs="?", help="the project's TOML case file")
    src = parser.add_mutually_exclusive_group()
    src.add_argument("--pont-dat", metavar="FILE", help="an input file of PONTOON (appendix G)")
    src.add_argument("--fortran", nargs=2, metavar=("PARAMS", "LOADS"),
                     help="the parameter and load files of the Fortran programs (appendices A-E)")
    parser.add_argument("--pontoons", type=int, help="number of pontoons NP (with --fortran)")
    parser.add_argument("--connection", choices=["hinged", "elastic", "rigid", "hinged-rigid"],
                        help="connection type (with --fortran)")
    parser.add_argument("--ke", type=float, help="rotational stiffness of an elastic connection")
    parser.add_argument("--ei", type=float, help="bending stiffness EI (with --fortran and beams)")
    parser.add_argument("--formulation", choices=["rigid-modules", "beams"])
    parser.add_argument("--coefficients", choices=["printed", "derived"])
    parser.add_argument("--rules", choices=["physical", "pontoon"], default="physical",
                        help="event rules: physical (default) or PONTOON's own (beams only, for "
                             "comparison with the program)")
    parser.add_argument("--json", metavar="FILE", help="write the results as JSON")
    parser.add_argument("--report", metavar="FILE", help="write the Appendix H text report")


def _check_outputs(args: argparse.Namespace) -> list[tuple[str, Path]]:
    """The output files asked for, checked before anything is solved or written: each must lie in
    an existing, writable folder, must not be a folder itself, must not be one of the inputs, and
    --json and --report must differ."""
    named = [(opt, value) for opt, value in (("--json", args.json), ("--report", args.report))
             if value is not None]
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
    if len(outputs) == 2 and (outputs[0][1].resolve() == outputs[1][1].resolve()):
        raise ValidationError("--report", str(outputs[1][1]), "must differ from --json")
    return outputs


def _write_all(files: list[tuple[str, Path, str]]) -> None:
    """Write every ``(option, path, text)`` whole or none at all: each text goes to a temporary
    file beside its target first; only when all are written are they renamed into place (a
    failure of the last rename, after the first succeeded, is the one case left).  The files get
    the usual permissions (0666 less the umask), not the temporary file's 0600."""
    umask = os.umask(0)
    os.umask(umask)
    temps: list[tuple[str, Path]] = []
    opt, target = "output", Path()
    try:
        for opt, target, text in files:
            fd, tmp = tempfile.mkstemp(dir=target.parent, prefix=f".{target.name}.")
            temps.append((tmp, target))
            with os.fdopen(fd, "w") as fh:
                fh.write(text)
            os.chmod(tmp, 0o666 & ~umask)
        for (tmp, target), (opt, _, _) in zip(temps, files):
            os.replace(tmp, target)
    except OSError as exc:
        raise ValidationError(opt, str(target), f"cannot be written: {exc.strerror or exc} "
                              "(nothing was written)") from None
    finally:
        for tmp, _ in temps:
            if os.path.exists(tmp):
                os.unlink(tmp)


FORTRAN_ONLY = ("pontoons", "connection", "ke", "ei")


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
    return structure, formulation, coefficients


def run(args: argparse.Namespace) -> int:
    from pontoon.io.report import report
    from pontoon.solver import solve
    try:
        outputs = _check_outputs(args)
        structure, formulation, coefficients = load(args)
        result = solve(structure, formulation, coefficients, rules=args.rules)
        from pontoon.io.result_json import to_json
        texts = {"--json": lambda: to_json(result), "--report": lambda: report(structure, result)}
        _write_all([(opt, target, texts[opt]()) for opt, target in outputs])
    except (ValidationError, SingularSystemError, CyclingError) as exc:
        print(f"pontoon solve: error: {exc}", file=sys.stderr)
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
    print(f"{formulation} ({result.coefficients}): {structure.n} modules, "
          f"{len(result.events)} events, {result.solves} solves")
    for e in result.events:
        print(f"  load factor {e.load_factor:.10f}  joint {e.joint + 1:4d}  {e.change}")
    f = result.final
    locked = [f"{j + 1}{'+' if s > 0 else '-'}" for j, s in enumerate(f.states) if s != 0]
    print(f"  end state: locked joints {', '.join(locked) or 'none'}; "
          f"max displacement {abs(f.displacement).max():.6g}")
    return 0
