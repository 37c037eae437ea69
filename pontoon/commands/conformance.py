"""``pontoon conformance``: run another implementation on the conformance suite and compare.

    pontoon conformance --exe "COMMAND {input} {output}" [--kind legacy,clean,bad-input]
                        [--select TEXT] [--json REPORT.json] [--md REPORT.md] [--suite DIR]

The suite is ``conformance/`` (its README says what each case holds and where each expected
output comes from).  ``--exe`` is a command template (placeholders: pontoon.conformance.runner);
this project itself is ``--exe "python -m pontoon.conformance.adapter {job}"``.  Exit status 0
when every case passes, 1 when any fails (the report says which fields, by how much, and which
erratum or quirk explains a known difference), 2 for a wrong command line or suite.
"""
from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

from pontoon.conformance.suite import KINDS, SUITE


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--exe", required=True, metavar="TEMPLATE",
                        help="the command that runs one case, e.g. 'myport {input} {output}'; "
                             "placeholders {input} {output} {workdir} {job} {program} {kind} "
                             "{format} {id}")
    parser.add_argument("--suite", type=Path, default=SUITE,
                        help=f"the suite folder (default: {SUITE})")
    parser.add_argument("--kind", default=",".join(KINDS),
                        help=f"comma-separated case kinds to run (default: all: {','.join(KINDS)})")
    parser.add_argument("--select", metavar="TEXT", help="only the cases whose id contains TEXT")
    parser.add_argument("--timeout", type=float, default=300.0,
                        help="seconds one case may take (default 300)")
    parser.add_argument("--jobs", type=int, default=os.cpu_count() or 1,
                        help="cases run at a time (default: the number of cores)")
    parser.add_argument("--json", metavar="FILE", help="write the full report as JSON")
    parser.add_argument("--md", metavar="FILE", help="write the report as Markdown")
    parser.add_argument("--quiet", action="store_true", help="no progress lines on stderr")


def run(args: argparse.Namespace) -> int:
    from pontoon.io.atomic import write_all
    from pontoon.conformance import report
    from pontoon.errors import ValidationError
    from pontoon.conformance.runner import command_runner, run_suite
    from pontoon.conformance.suite import load_suite
    kinds = tuple(k.strip() for k in args.kind.split(",") if k.strip())
    bad = [k for k in kinds if k not in KINDS]
    if bad or not kinds:
        print(f"pontoon conformance: error: --kind = {args.kind!r}: must list kinds of {KINDS}",
              file=sys.stderr)
        return 2
    if not (args.suite / "suite.json").is_file():
        print(f"pontoon conformance: error: --suite = {str(args.suite)!r}: holds no suite.json",
              file=sys.stderr)
        return 2
    if not args.timeout > 0:
        print(f"pontoon conformance: error: --timeout = {args.timeout}: must be positive",
              file=sys.stderr)
        return 2
    cases = load_suite(args.suite, kinds, args.select)
    if not cases:
        print("pontoon conformance: error: no case matches --kind/--select", file=sys.stderr)
        return 2
    say = None if args.quiet else (lambda m: print(m, file=sys.stderr, flush=True))
    if args.jobs < 1:
        print(f"pontoon conformance: error: --jobs = {args.jobs}: must be at least 1",
              file=sys.stderr)
        return 2
    results = run_suite(cases, command_runner(args.exe, args.timeout), say, args.jobs)
    files = [(opt, Path(target), render(results, args.exe)) for opt, target, render in
             (("--json", args.json, report.to_json), ("--md", args.md, report.to_markdown))
             if target]
    try:      # both reports whole, or neither (the writer of pontoon solve)
        write_all(files)
    except ValidationError as exc:
        print(f"pontoon conformance: error: {exc}", file=sys.stderr)
        return 2
    s = report.summary(results)
    print(f"{s['passed']} of {s['cases']} cases pass, {s['failed']} fail "
          f"({s['failed'] - s['failed_unexplained']} explained by a known difference)")
    for r in results:
        if r.status == "fail":
            fields = ", ".join(c.field for c in r.checks if c.status == "fail") or r.error
            why = f"; explained by {r.explained_by[0]['name']}" if r.explained_by else ""
            print(f"  FAIL {r.case.id}: {fields}{why}")
    return 0 if s["failed"] == 0 else 1
