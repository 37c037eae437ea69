"""``pontoon sweep``: many load paths over one base case (moving loads, lock-angle tolerances).

    pontoon sweep SPEC.toml --out DIR [--processes N | --in-process | --scheduler tcp://HOST:PORT]
                            [--max-cases N] [--quiet]

The spec format (every key with its unit, default and rule) is docs/sweep.md.  Results go to DIR
one Parquet file per finished batch (DIR/parts/), then the envelope (envelope.json,
envelope_joints.csv, envelope_by_load.csv) and figures (DIR/figures/).  Rerunning the same
command resumes: the cases already written are skipped.  A bad spec or a folder that is not a
sweep's gives one line on stderr and exit status 2 before any case runs; a sweep in which some
cases failed (their rows say why, column ``error``) ends with status 3; an interrupted one
(Ctrl-C) with status 130, everything written so far kept.
"""
from __future__ import annotations

import argparse
import os
import sys

import numpy as np

from pontoon.errors import ValidationError


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("spec", help="the sweep spec (TOML; format: docs/sweep.md)")
    parser.add_argument("--out", required=True, metavar="DIR",
                        help="folder for the results: new, empty, or this spec's earlier sweep "
                             "(which is resumed)")
    where = parser.add_mutually_exclusive_group()
    where.add_argument("--processes", type=int, metavar="N",
                       help="a local pool of N worker processes (default: one per core, "
                            f"here {os.cpu_count()})")
    where.add_argument("--in-process", action="store_true",
                       help="solve in this process, one case at a time")
    where.add_argument("--scheduler", metavar="tcp://HOST:PORT",
                       help="a running Dask scheduler; its workers need pontoon installed")
    parser.add_argument("--max-cases", type=int, metavar="N",
                        help="solve at most N of the cases not yet done (a quick look; rerun "
                             "without it to finish)")
    parser.add_argument("--quiet", action="store_true", help="no progress bar on stderr")


def _backend(args: argparse.Namespace) -> tuple[str, int | None]:
    if args.processes is not None and args.processes < 1:
        raise ValidationError("--processes", args.processes, "must be at least 1")
    if args.max_cases is not None and args.max_cases < 1:
        raise ValidationError("--max-cases", args.max_cases, "must be at least 1")
    if args.scheduler is not None and not args.scheduler.strip():
        raise ValidationError("--scheduler", args.scheduler, "must be an address tcp://HOST:PORT")
    if args.in_process:
        return "in-process", None
    if args.scheduler:
        return "scheduler", None
    return "processes", args.processes


def run(args: argparse.Namespace) -> int:
    from pontoon.sweep.outputs import write_summary
    from pontoon.sweep.runner import run as run_sweep
    from pontoon.sweep.spec import load_spec
    from pontoon.sweep.store import Store

    try:
        backend, workers = _backend(args)
        spec = load_spec(args.spec)
        Store.check(args.out, spec.fingerprint())
        summary = run_sweep(spec, args.out, backend, workers, args.scheduler, args.max_cases,
                            progress=not args.quiet)
        with Store.open(args.out, spec.fingerprint(), spec.describe()) as store:
            env = write_summary(store, spec)
    except ValidationError as exc:
        print(f"pontoon sweep: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(f"pontoon sweep: interrupted; the cases written so far are in {args.out}: rerun "
              "the same command to resume", file=sys.stderr)
        return 130
    except OSError as exc:
        print(f"pontoon sweep: error: {exc.filename or ''}: {exc.strerror or exc}",
              file=sys.stderr)
        return 2
    except Exception as exc:     # a bug or a lost cluster: one line; PONTOON_TRACEBACK=1 shows it
        if os.environ.get("PONTOON_TRACEBACK"):
            raise
        print(f"pontoon sweep: internal error: {type(exc).__name__}: {exc} (what was written is "
              "kept; set PONTOON_TRACEBACK=1 for the traceback)", file=sys.stderr)
        return 3
    done = summary.done_before + summary.ran
    rate = summary.ran / summary.seconds if summary.seconds > 0 else 0.0
    print(f"sweep: {done} of {summary.total} cases in {args.out} ({summary.done_before} "
          f"already there, {summary.ran} solved now in {summary.seconds:.1f} s, {rate:.1f} "
          f"cases/s, {summary.backend}, {summary.workers} worker(s))")
    if env.worst is not None:
        from pontoon.sweep.layouts import layout_of

        point = layout_of(spec.base).point
        print(f"  largest displacement {env.displacement_max[env.worst]:.6g} at {point} "
              f"{env.worst + 1}; largest |moment| {float(np.nanmax(env.moment_abs_max)):.6g}")
    if summary.failed:
        print(f"pontoon sweep: {summary.failed} case(s) failed; their rows give the reason "
              "(column 'error')", file=sys.stderr)
        return 3
    if not summary.complete:
        print(f"  {summary.total - done} cases to go: rerun without --max-cases to finish")
    return 0
