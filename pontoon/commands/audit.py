"""``pontoon audit``: the errata of the thesis's formulas, derived with sympy (symbolic/).

Prints the errata as a table; ``--json FILE`` and ``--md FILE`` write them in full (each file is
written whole or not at all: to a temporary file in the same folder, then renamed; it gets the
usual mode, 0666 less the umask).
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

from pontoon.errors import ValidationError
from pontoon.io.atomic import write_atomic


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--json", metavar="FILE", help="write every item and the errata as JSON")
    parser.add_argument("--md", metavar="FILE", help="write the errata as Markdown")
    parser.add_argument("--all", action="store_true", help="print every checked item, not only "
                        "the differences")
    parser.add_argument("--no-effect", action="store_true", help="do not run the legacy port to "
                        "measure the effect of the code errata")


def _check_target(option: str, path: str) -> Path:
    """The folder ``path`` would be written in; ValidationError naming ``option`` if it cannot."""
    target = Path(path)
    if target.is_dir():
        raise ValidationError(option, path, "is a folder, not a file")
    folder = target.parent if str(target.parent) else Path(".")
    if not folder.is_dir():
        raise ValidationError(option, path, f"its folder {folder} does not exist")
    return folder


def _write_whole(option: str, path: str, text: str) -> None:
    _check_target(option, path)
    write_atomic(path, text)


def run(args: argparse.Namespace) -> int:
    from symbolic import audit

    measure = not args.no_effect
    targets = [(opt, path) for opt, path in (("--json", args.json), ("--md", args.md)) if path]
    try:
        for opt, path in targets:       # every target checked before anything is written
            _check_target(opt, path)
        texts = {opt: audit.to_json(measure) if opt == "--json" else audit.to_markdown(measure)
                 for opt, _ in targets}
        for opt, path in targets:
            _write_whole(opt, path, texts[opt])
    except (ValidationError, OSError) as exc:
        print(f"pontoon audit: error: {exc}", file=sys.stderr)
        return 2
    print(audit.table(measure, show_all=args.all))
    return 0
