"""pontoon: static analysis of floating arrays of pontoons joined by hinged, elastic, rigid and hinged-rigid connections (the thesis "Articulations in floating arrays").

The ``pontoon`` command line.  Each sub-command lives in its own module ``pontoon/commands/<name>.py`` that defines
``add_arguments(parser)`` and ``run(args) -> int``; it is imported only when it is used.
"""
from __future__ import annotations

import argparse
import importlib
import re
import sys

COMMANDS = {
    "reproduce": "regenerate the thesis's numbers and figures as a report",
    "solve": "solve a case file, a PONTOON PONT.DAT, or the Fortran programs' input files",
    "audit": "print the errata of the thesis's formulas (derived with sympy) as a table",
    "sweep": "run many load paths over one case: moving loads, lock-angle tolerances (docs/sweep.md)",
    "conformance": "run another implementation on the conformance suite and compare, field by field",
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


_ARGPARSE = [   # argparse's messages as "field = value: rule" (DESIGN.md, "Input that is wrong")
    (re.compile(r"argument (?P<f>[^:]+): invalid choice: (?P<v>'.*?') \(choose from (?P<c>.*)\)"),
     "{f} = {v}: must be one of {c}"),
    (re.compile(r"argument (?P<f>[^:]+): invalid (?P<t>\w+) value: (?P<v>.*)"),
     "{f} = {v}: must be {t}"),
    (re.compile(r"argument (?P<f>[^:]+): expected one argument"), "{f} = (missing): expects a value"),
    (re.compile(r"argument (?P<f>[^:]+): expected (?P<n>.*) arguments"),
     "{f} = (missing): expects {n} values"),
    (re.compile(r"argument (?P<f>[^:]+): (?P<v>'.*?'): (?P<r>.*)"), "{f} = {v}: {r}"),
    (re.compile(r"argument (?P<f>[^:]+): not allowed with argument (?P<o>.*)"),
     "{f} = (given): must not be given with {o}"),
    (re.compile(r"unrecognized arguments: (?P<v>.*)"), "arguments = '{v}': are not options of "
     "this command"),
    (re.compile(r"the following arguments are required: (?P<v>.*)"),
     "{v} = (missing): is required"),
]
_TYPES = {"int": "a whole number", "float": "a real number", "real": "a real number",
          "count": "a whole number"}


class Parser(argparse.ArgumentParser):
    """argparse, except that a wrong command line gives one line on stderr naming the option,
    the value and the rule (and ``--help`` for the usage), exit status 2."""

    def error(self, message: str):
        for pattern, form in _ARGPARSE:
            m = pattern.fullmatch(message)
            if m:
                parts = m.groupdict()
                if "t" in parts:
                    parts["t"] = _TYPES.get(parts["t"], f"a valid {parts['t']}")
                message = form.format(**parts)
                break
        else:
            message = f"command line = {' '.join(sys.argv[1:])!r}: {message}"
        self.exit(2, f"{self.prog}: error: {message} (see {self.prog} --help)\n")


def main(argv: list[str] | None = None) -> int:
    """Entry point of the ``pontoon`` script."""
    modules = _available()
    parser = Parser(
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
