"""``pontoon reproduce [--out DIR]``: regenerate the thesis's numbers and figures as a report.

Runs each section of :mod:`pontoon.reproduction.sections` in turn, printing progress, and writes
the report with :func:`pontoon.reproduction.report.write_report` (whole, or not at all) into a
folder that is new, empty or an earlier reproduction (:mod:`pontoon.io.output_dir`); any other
folder is refused before the sections run.
"""
from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

TITLE = "Articulations in floating arrays: the thesis reproduced"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--out", type=Path, default=Path("reproduction"),
                        help="folder for report.md, report.html, figures/, tables/, summary.json "
                             "(default: ./reproduction): a new or empty folder, or one that "
                             "pontoon reproduce wrote before, whose files it replaces; any other "
                             "folder is refused, nothing of yours is deleted or overwritten")
    parser.add_argument("--only", action="append", metavar="SECTION",
                        help="run only this section (repeatable); see --list")
    parser.add_argument("--list", action="store_true", help="list the sections and exit")


def run(args: argparse.Namespace) -> int:
    import matplotlib

    matplotlib.use("Agg")
    from pontoon.reproduction.sections import SECTIONS

    if args.list:
        for key, (title, _) in SECTIONS.items():
            print(f"{key:24s} {title}")
        return 0
    wanted = args.only or list(SECTIONS)
    unknown = [k for k in wanted if k not in SECTIONS]
    if unknown:
        print(f"pontoon reproduce: --only {unknown[0]!r} is not a section; "
              f"choose from {', '.join(SECTIONS)}", file=sys.stderr)
        return 2
    from pontoon.errors import ValidationError
    from pontoon.io.output_dir import check
    from pontoon.reproduction.report import write_report

    try:
        check(args.out)          # before the minute of computing, not after it
    except ValidationError as exc:
        print(f"pontoon reproduce: error: {exc}", file=sys.stderr)
        return 2
    sections = []
    start = time.perf_counter()
    for n, key in enumerate(wanted, 1):
        title, build = SECTIONS[key]
        t0 = time.perf_counter()
        print(f"[{n}/{len(wanted)}] {title} ...", flush=True)
        section = build()
        sections.append(section)
        brief = ", ".join([f"{k}={v}" for k, v in section.summary.items()
                           if isinstance(v, (int, float, str)) and not isinstance(v, bool)][:4])
        print(f"      done in {time.perf_counter() - t0:.1f} s  {brief}", flush=True)
    try:
        out = write_report(args.out, TITLE, sections)
    except ValidationError as exc:
        print(f"pontoon reproduce: error: {exc}", file=sys.stderr)
        return 2
    except OSError as exc:
        print(f"pontoon reproduce: error: --out = {str(args.out)!r}: cannot be written: "
              f"{exc.strerror or exc}", file=sys.stderr)
        return 2
    print(f"report written to {out}/report.md and report.html "
          f"({time.perf_counter() - start:.1f} s in all)")
    return 0
