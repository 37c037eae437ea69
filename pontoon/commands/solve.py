"""``pontoon solve``: solve a case file, a PONTOON PONT.DAT, or the Fortran programs' input files.

    pontoon solve CASE.toml            (format: golden/reference/case-format.toml)
    pontoon solve --pont-dat PONT.DAT
    pontoon solve --fortran PARAMS LOADS --pontoons N --connection hinged|elastic|rigid|hinged-rigid [--ke KE]

each with ``--formulation rigid-modules|beams``, ``--coefficients printed|derived``,
``--json FILE`` and ``--report FILE`` (the Appendix H text format).  Output files are written
whole or not at all (written to a temporary file, then renamed).
"""
from __future__ import annotations

import argparse
import os
import sys
import tempfile
from pathlib import Path

from ..errors import CyclingError, SingularSystemError, ValidationError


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


def _write(path: str, text: str) -> None:
    target = Path(path)
    fd, tmp = tempfile.mkstemp(dir=target.parent if str(target.parent) else ".",
                               prefix=f".{target.name}.")
    try:
        with os.fdopen(fd, "w") as fh:
            fh.write(text)
        os.replace(tmp, target)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def load(args: argparse.Namespace):
    """(structure, formulation, coefficients) from the command-line arguments."""
    from .. import inputs
    given = [x for x in (args.case, args.pont_dat, args.fortran) if x]
    if len(given) != 1:
        raise ValidationError("input", [str(g) for g in given],
                              "give exactly one of CASE, --pont-dat FILE or --fortran PARAMS LOADS")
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
    from ..report import report
    from ..solver import solve
    try:
        structure, formulation, coefficients = load(args)
        result = solve(structure, formulation, coefficients, rules=args.rules)
    except (ValidationError, SingularSystemError, CyclingError, OSError) as exc:
        print(f"pontoon solve: error: {exc}", file=sys.stderr)
        return 2
    print(f"{formulation} ({result.coefficients}): {structure.n} modules, "
          f"{len(result.events)} events, {result.solves} solves")
    for e in result.events:
        print(f"  load factor {e.load_factor:.10f}  joint {e.joint + 1:4d}  {e.change}")
    f = result.final
    locked = [f"{j + 1}{'+' if s > 0 else '-'}" for j, s in enumerate(f.states) if s != 0]
    print(f"  end state: locked joints {', '.join(locked) or 'none'}; "
          f"max displacement {abs(f.displacement).max():.6g}")
    if args.json:
        _write(args.json, result.to_json())
    if args.report:
        _write(args.report, report(structure, result))
    return 0
