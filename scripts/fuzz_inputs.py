"""Run the input fuzz of tests/test_fuzz_inputs.py for many examples and record the result.

    nice -n 10 python scripts/fuzz_inputs.py --examples 10000 --state /tmp/fuzz-state \
        [--seed 0] [--chunk 500] [--record docs/fuzz.md]

Every example is one generated (and usually mutated) TOML case file, PONT.DAT or pair of
Fortran files with command-line options, run through ``pontoon solve`` in this process; the
invariant is tests/fuzz_runs.py's ``check_run``.  Unlike the test, a violation does not stop
the run: all are counted, and the first few are printed with their input.  A numba compile
during a run (which the warm-up should have done first) is not charged to the run's time but
counted and recorded with its CPU seconds and what it compiled.

The examples are drawn in chunks of ``--chunk``; chunk ``k`` is hypothesis's draw with seed
``seed * 1_000_003 + k`` (``hypothesis.seed``: the same command draws the same examples).  Each
finished chunk is written to ``--state DIR/chunk-K.json``; the same command run again skips the
chunks already there, so a killed run resumes where it stopped.  With ``--record`` the totals of
all chunks go into the given Markdown file (docs/fuzz.md holds the last 10 000-example run).
"""
from __future__ import annotations

import argparse
import collections
import json
import platform
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))
sys.path.insert(0, str(ROOT))

from hypothesis import HealthCheck, given, seed, settings  # noqa: E402

import fuzz_runs as R  # noqa: E402
import test_fuzz_inputs as T  # noqa: E402

BANDS = ("1-12", "13-200", "1000-10000")


def band(n: int) -> str:
    return BANDS[0] if n <= 12 else BANDS[1] if n <= 200 else BANDS[2]


def run_chunk(k: int, examples: int, base_seed: int, show: int) -> dict:
    """Draw and run ``examples`` examples with chunk ``k``'s seed; the chunk's counts."""
    tally: collections.Counter = collections.Counter()
    slowest: dict[str, tuple[float, int, str]] = {}
    violations: list[str] = []
    compiles: list[tuple[float, int, str, list[str]]] = []
    start = time.time()

    @seed(base_seed * 1_000_003 + k)
    @settings(max_examples=examples, deadline=None, database=None, derandomize=False,
              suppress_health_check=list(HealthCheck))
    @given(T.RUNS)
    def sweep(run):
        files, argv_, outputs, n = run
        kind = "toml" if "case.toml" in files else "pont.dat" if "PONT.DAT" in files else "fortran"
        with tempfile.TemporaryDirectory(prefix="fuzz-") as tmp:
            folder = Path(tmp)
            full = argv_ + T._prepare(folder, files, outputs) + ["--progress", "never"]
            result = R.run_in_process(full, folder)
            bad = R.check_run(result, folder, set(files), outputs, n)
        tally[f"{kind} exit {result.rc}"] += 1
        command = f"pontoon solve {' '.join(full)}"
        charged = result.seconds - result.compile_seconds
        if charged > slowest.get(band(n), (0.0, 0, ""))[0]:
            slowest[band(n)] = (charged, n, command)
        if result.compile_seconds:
            compiles.append((result.compile_seconds, n, command, sorted(set(result.compiled))))
            print(f"compiled: {result.compile_seconds:.1f} s CPU "
                  f"({', '.join(sorted(set(result.compiled)))}) in {command[:200]}", flush=True)
        if charged > 2:
            print(f"slow: {charged:.1f} s CPU, {n} modules, rc {result.rc}: "
                  f"{command[:200]}", flush=True)
        if bad:
            text = f"{bad} for {command}\n" + "\n".join(
                f"--- {name}\n{body}" for name, body in files.items())
            violations.append(text)
            if len(violations) <= show:
                print(text, flush=True)

    sweep()
    return {"chunk": k, "examples": sum(tally.values()), "tally": dict(tally),
            "slowest": slowest, "violations": violations, "compiles": compiles,
            "wall": time.time() - start,
            "commit": commit(), "finished": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime())}


def commit() -> str:
    try:
        return subprocess.run(["git", "-C", str(ROOT), "rev-parse", "--short", "HEAD"],
                              capture_output=True, text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--examples", type=int, default=1000)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--chunk", type=int, default=500, help="examples per resumable chunk")
    ap.add_argument("--state", type=Path, help="folder of the finished chunks (resume from it)")
    ap.add_argument("--record", type=Path, help="write the result to this Markdown file")
    ap.add_argument("--show", type=int, default=5, help="print this many violations in full")
    args = ap.parse_args(argv)
    if args.state:
        args.state.mkdir(parents=True, exist_ok=True)

    with R.compile_clock() as compiled:
        seconds = R.warm_up()
    print(f"warm-up (numba kernels compiled or loaded): {seconds:.1f} s of CPU, "
          f"{compiled['seconds']:.1f} s of it compiling", flush=True)
    sizes = [min(args.chunk, args.examples - s) for s in range(0, args.examples, args.chunk)]
    chunks = []
    for k, size in enumerate(sizes):
        path = args.state / f"chunk-{k}.json" if args.state else None
        if path and path.exists():
            done = json.loads(path.read_text())
            if done["examples"] == size and done.get("seed") == args.seed:
                chunks.append(done)
                print(f"chunk {k}: already done ({done['finished']}, commit {done['commit']})",
                      flush=True)
                continue
        done = run_chunk(k, size, args.seed, args.show) | {"seed": args.seed}
        chunks.append(done)
        if path:
            tmp = path.with_suffix(".part")
            tmp.write_text(json.dumps(done, indent=1))
            tmp.replace(path)
        total = sum(c["examples"] for c in chunks)
        print(f"chunk {k}: {done['examples']} examples, {len(done['violations'])} violations, "
              f"{done['wall']:.0f} s; {total} of {args.examples} so far", flush=True)
        if args.record:
            record(args.record, args, summary(chunks, args.examples), chunks)
    lines = summary(chunks, args.examples)
    print("\n".join(lines))
    if args.record:
        record(args.record, args, lines, chunks)
    return 1 if any(c["violations"] for c in chunks) else 0


def summary(chunks: list[dict], wanted: int) -> list[str]:
    """The totals over the finished chunks, as the lines docs/fuzz.md shows."""
    tally: collections.Counter = collections.Counter()
    slowest: dict[str, list] = {}
    for c in chunks:
        tally.update(c["tally"])
        for b, entry in c["slowest"].items():
            if entry[0] > slowest.get(b, [0.0])[0]:
                slowest[b] = entry
    total = sum(c["examples"] for c in chunks)
    commits = sorted({c["commit"] for c in chunks})
    state = "complete" if total == wanted else f"partial: {total} of {wanted} so far"
    lines = [f"run: {state}", f"examples: {total}",
             f"violations: {sum(len(c['violations']) for c in chunks)}",
             f"wall time: {sum(c['wall'] for c in chunks):.0f} s in {len(chunks)} chunks on "
             f"{platform.node()} (Python {platform.python_version()}; a machine shared with "
             f"other jobs)", f"commit: {', '.join(commits)}",
             f"finished: {chunks[-1]['finished'] if chunks else '-'}"]
    compiles = [c for chunk in chunks for c in chunk.get("compiles", [])]
    if compiles:
        names = sorted({name for c in compiles for name in c[3]})
        lines.append(f"numba compiles during runs (not charged to their time): {len(compiles)} "
                     f"runs, {sum(c[0] for c in compiles):.1f} s of CPU in all, the longest "
                     f"{max(c[0] for c in compiles):.1f} s; compiled: {', '.join(names)[:300]}")
    else:
        lines.append("numba compiles during runs: none (the warm-up compiled every kernel "
                     "specialization the runs reached)")
    for kind in ("toml", "pont.dat", "fortran"):
        codes = sorted((key.split(" exit ")[1], c) for key, c in tally.items()
                       if key.startswith(kind + " "))
        lines.append(f"{kind}: " + ", ".join(f"exit {rc}: {c}" for rc, c in codes))
    for b in BANDS:
        if b in slowest:
            sec, n, command = slowest[b]
            lines.append(f"slowest run with {b} modules: {sec:.2f} s of CPU ({n} modules): "
                         f"{command[:300]}")
    return lines


def record(path: Path, args, lines: list[str], chunks: list[dict]) -> None:
    head = (path.read_text().split("## Last run")[0] if path.exists() else "# Input fuzz\n\n")
    body = ["## Last run\n", f"`nice -n 10 python scripts/fuzz_inputs.py --examples "
            f"{args.examples} --seed {args.seed} --chunk {args.chunk} --state DIR --record "
            f"{path}`:\n", "```"]
    body += lines + ["```", ""]
    violations = [v for c in chunks for v in c["violations"]]
    if violations:
        body += ["First violations:", "", "```"] + violations[:args.show] + ["```", ""]
    path.write_text(head.rstrip() + "\n\n" + "\n".join(body))


if __name__ == "__main__":
    sys.exit(main())
