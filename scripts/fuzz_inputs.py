"""Run the input fuzz of tests/test_fuzz_inputs.py for many examples and record the result.

    nice python scripts/fuzz_inputs.py --examples 10000 [--seed 0] [--record docs/fuzz.md]

Every example is one generated (and usually mutated) TOML case file, PONT.DAT or pair of
Fortran files with command-line options, run through ``pontoon solve`` in this process; the
invariant is tests/fuzz_inputs.py's ``check_run``.  Unlike the test, a violation does not stop
the run: all are counted, and the first few are printed with their input.  With ``--record`` the
counts go into the given Markdown file (docs/fuzz.md holds the last 10 000-example run).
"""
from __future__ import annotations

import argparse
import collections
import platform
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))
sys.path.insert(0, str(ROOT))

from hypothesis import HealthCheck, given, settings  # noqa: E402

import fuzz_inputs as F  # noqa: E402
import test_fuzz_inputs as T  # noqa: E402


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--examples", type=int, default=1000)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--record", type=Path, help="write the result to this Markdown file")
    ap.add_argument("--show", type=int, default=5, help="print this many violations in full")
    args = ap.parse_args(argv)

    tally: collections.Counter = collections.Counter()
    slowest: dict[str, tuple[float, int]] = {}
    violations: list[str] = []
    start = time.time()

    @settings(max_examples=args.examples, deadline=None, database=None, derandomize=False,
              suppress_health_check=list(HealthCheck))
    @given(T.RUNS)
    def sweep(run):
        files, argv_, outputs, n = run
        kind = "toml" if "case.toml" in files else "pont.dat" if "PONT.DAT" in files else "fortran"
        with tempfile.TemporaryDirectory(prefix="fuzz-") as tmp:
            folder = Path(tmp)
            full = argv_ + T._prepare(folder, files, outputs) + ["--progress", "never"]
            result = F.run_in_process(full, folder)
            bad = F.check_run(result, folder, set(files), outputs, n)
        tally[(kind, result.rc)] += 1
        band = "1-12" if n <= 12 else "13-200" if n <= 200 else "1000-10000"
        if result.seconds > slowest.get(band, (0.0, 0))[0]:
            slowest[band] = (result.seconds, n)
        if result.seconds > 2:
            print(f"slow: {result.seconds:.1f} s CPU, {n} modules, rc {result.rc}: "
                  f"{' '.join(full)[:200]}", flush=True)
        if bad:
            tally["violations"] += 1
            text = f"{bad} for pontoon solve {' '.join(full)}\n" + "\n".join(
                f"--- {k}\n{v}" for k, v in files.items())
            violations.append(text)
            if len(violations) <= args.show:
                print(text, flush=True)
        done = sum(v for k, v in tally.items() if isinstance(k, tuple))
        if done % 100 == 0:
            print(f"{done} examples, {tally['violations']} violations, "
                  f"{time.time() - start:.0f} s", flush=True)
        if args.record and done % 250 == 0 and done < args.examples:   # a killed run leaves
            record(args.record, args, summary(tally, slowest, start, f"partial: {done} of "
                                               f"{args.examples} so far"), violations)

    import random
    random.seed(args.seed)
    sweep()
    lines = summary(tally, slowest, start, "complete")
    print("\n".join(lines))
    if args.record:
        record(args.record, args, lines, violations)
    return 1 if violations else 0


def summary(tally, slowest, start: float, state: str) -> list[str]:
    total = sum(v for k, v in tally.items() if isinstance(k, tuple))
    lines = [f"run: {state}", f"examples: {total}", f"violations: {tally['violations']}",
             f"wall time: {time.time() - start:.0f} s on {platform.node()} (Python "
             f"{platform.python_version()}; a machine shared with other jobs)"]
    for kind in ("toml", "pont.dat", "fortran"):
        codes = {key[1]: c for key, c in tally.items() if isinstance(key, tuple) and key[0] == kind}
        lines.append(f"{kind}: " + ", ".join(f"exit {rc}: {c}" for rc, c in sorted(codes.items())))
    for band, (sec, n) in sorted(slowest.items()):
        lines.append(f"slowest run with {band} modules: {sec:.2f} s of CPU ({n} modules)")
    return lines


def record(path: Path, args, lines: list[str], violations: list[str]) -> None:
    head = (path.read_text().split("## Last run")[0] if path.exists() else "# Input fuzz\n\n")
    body = [f"## Last run\n", f"`nice python scripts/fuzz_inputs.py --examples {args.examples} "
            f"--record {path}` ({time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}):\n", "```"]
    body += lines + ["```", ""]
    if violations:
        body += ["First violations:", "", "```"] + violations[:args.show] + ["```", ""]
    path.write_text(head.rstrip() + "\n\n" + "\n".join(body))


if __name__ == "__main__":
    sys.exit(main())
