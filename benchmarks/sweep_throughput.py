"""Sweep throughput: cases per second in-process against the local process pool (issue 13).

    python benchmarks/sweep_throughput.py [--workers N] [--cases N]

Two sweeps, each run in this process (``--in-process``: one worker thread beside the
scheduler) and on a LocalCluster of N single-threaded worker processes (``--processes N``,
default: all cores), through the same code path (pontoon.sweep.runner.run):

- the moving load of section 4.1.10.2: 12000 kgf/m on each of the 15 units, beams with derived
  coefficients (examples/sweep/moving_load_15_units.toml, 15 cases);
- a tolerance study of the 9-pontoon Table 1 chain, rigid modules, 1000 random cases
  (examples/sweep/table1_tolerance.toml).

For each: the start-up of the backend (seconds, apart, with every worker solving case 0 once to
warm up: imports and first calls) and the sweep itself (cases / second,
writing the Parquet parts included), and the ratio pool / in-process of the rates in this run.
The CPU milliseconds per case (this process, and the pool's worker processes) say what a case
costs apart from how much of the machine the run got.  The machine's load average is printed
before and after: on a shared machine the ratio says more than either rate.
"""
from __future__ import annotations

import argparse
import os
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from pontoon.sweep import load_spec  # noqa: E402
from pontoon.sweep.runner import _close, client_for, run  # noqa: E402

EXAMPLES = ROOT / "examples" / "sweep"


def _cpu(client, backend: str) -> float:
    """CPU seconds used so far: this process, plus every worker process of a pool."""
    own = time.process_time()
    if backend == "in-process":
        return own
    return own + sum(client.run(time.process_time).values())


def measure(spec, backend: str, workers: int | None) -> tuple[float, float, float, int]:
    """(start-up seconds, sweep wall seconds, sweep CPU seconds, cases) of ``spec`` on
    ``backend``.  The start-up includes a warm-up: every worker solves case 0 once (imports,
    first calls).  CPU: this process and, for a pool, its worker processes (not the nannies)."""
    from pontoon.sweep.evaluate import run_batch

    t0 = time.perf_counter()
    client, count = client_for(backend, workers)
    client.run(run_batch, spec, [0])
    try:
        c1 = _cpu(client, backend)
        t1 = time.perf_counter()
        with tempfile.TemporaryDirectory() as tmp:
            summary = run(spec, Path(tmp) / "out", client=client, progress=False)
        t2 = time.perf_counter()
        c2 = _cpu(client, backend)
    finally:
        _close(client)
    assert summary.complete and not summary.failed, summary
    return t1 - t0, t2 - t1, c2 - c1, summary.ran


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--workers", type=int, default=os.cpu_count())
    parser.add_argument("--cases", type=int, default=1000, help="cases of the tolerance study")
    args = parser.parse_args()
    import dataclasses

    sweeps = [("15-unit moving load (beams, derived)", load_spec(EXAMPLES / "moving_load_15_units.toml")),
              (f"Table 1 chain tolerance study ({args.cases} cases, rigid modules)",
               dataclasses.replace(load_spec(EXAMPLES / "table1_tolerance.toml"), cases=args.cases))]
    print(f"cores {os.cpu_count()}, pool of {args.workers} workers; load average before "
          f"{'/'.join(f'{x:.1f}' for x in os.getloadavg())}")
    print("| sweep | cases | in-process start s | in-process cases/s | in-process CPU ms/case | "
          "pool start s | pool cases/s | pool CPU ms/case | pool / in-process (cases/s) |")
    print("|---|---|---|---|---|---|---|---|---|")
    for name, spec in sweeps:
        s1, t1, c1, n = measure(spec, "in-process", None)
        s2, t2, c2, _ = measure(spec, "processes", args.workers)
        r1, r2 = n / t1, n / t2
        print(f"| {name} | {n} | {s1:.1f} | {r1:.2f} | {1000 * c1 / n:.0f} | {s2:.1f} | "
              f"{r2:.2f} | {1000 * c2 / n:.0f} | {r2 / r1:.2f} |", flush=True)
    print(f"load average after {'/'.join(f'{x:.1f}' for x in os.getloadavg())}")


if __name__ == "__main__":
    main()
