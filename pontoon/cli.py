"""pontoon: static analysis of floating arrays of pontoons joined by hinged, elastic, rigid and hinged-rigid connections (the thesis "Articulations in floating arrays").

The ``pontoon`` command line.  Each sub-command lives in its own module ``pontoon/commands/<name>.py`` that defines
``add_arguments(parser)`` and ``run(args) -> int``; it is imported only when it is used.
"""
from __future__ import annotations

import argparse
import importlib
import sys

COMMANDS = {
    "reproduce": "regenerate the thesis's numbers and figures as a report",
    "solve": "solve a case file, a PONTOON PONT.DAT, or the Fortran programs' input files",
    "audit": "print the errata of the thesis's formulas (derived with sympy) as a table",
    "sweep": "run many load paths over one case: moving loads, lock-angle tolerances (docs/sweep.md)",
}


def _available() -> dict[str, object]:
    found = {}
    for name in COMMANDS:
        try:
            found[name] = importlib.import_module(f"pontoon.commands.{name}")
        except ModuleNotFoundError as exc:
            if exc.name != f"pontoon.commands.{name}":
                raise
    return found


def main(argv: list[str] | None = None) -> int:
    """Entry point of the ``pontoon`` script."""
    modules = _available()
    parser = argparse.ArgumentParser(
        prog="pontoon", description=__doc__.splitlines()[0],
        epilog="'pontoon COMMAND --help' describes each command; docs/user-guide.md all of them.")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    for name, module in modules.items():
        p = sub.add_parser(name, help=COMMANDS[name], description=COMMANDS[name],
                           epilog=getattr(module, "EPILOG", None))
        module.add_arguments(p)
    args = parser.parse_args(argv)
    return int(modules[args.command].run(args) or 0)


if __name__ == "__main__":
    sys.exit(main())
