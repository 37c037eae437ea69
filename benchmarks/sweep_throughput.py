"""Sweep throughput: cases per second in-process against the local process pool (issue 13).

    python benchmarks/sweep_throughput.py [--workers N] [--cases N]

Two sweeps, each run in this process (``--in-process``: one worker thread beside the
scheduler) and on a LocalCluster of N single-threaded worker processes (``--processes N``,
default: all cores), through the same code path (pontoon.sweep.runner.run):

- the moving load of section 4.1.10.2: 12000 kgf/m on each of the 15 units, beams with derived
  coefficients (docs/sweep-examples/moving_load_15_units.toml, 15 cases);
- a tolerance study of the 9-pontoon Table 1 chain, rigid modules, 1000 random cases
  (docs/sweep-examples/table1_tolerance.toml).

For each: the start-up of the backend (seconds, apart) and the sweep itself (cases / second,
writing the Parquet parts included), and the ratio pool / in-process of the rates in this run.
The machine's load average is printed before and after: on a shared machine the ratio says
more than either rate.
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

EXAMPLES = ROOT / "docs" / "sweep-examples"


def measure(spec, backend: str, workers: int | None) -> tuple[float, float, int]:
    """(start-up seconds, sweep seconds, cases) of ``spec`` on ``backend``."""
    t0 = time.perf_counter()
    client, count = client_for(backend, workers)
    t1 = time.perf_counter()
    try:
        with tempfile.TemporaryDirectory() as tmp:
            summary = run(spec, Path(tmp) / "out", client=client, progress=False)
        t2 = time.perf_counter()
    finally:
        _close(client)
    assert summary.complete and not summary.failed, summary
    return t1 - t0, t2 - t1, summary.ran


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
    print("| sweep | cases | in-process start s | in-process cases/s | pool start s | "
          "pool cases/s | pool / in-process |")
    print("|---|---|---|---|---|---|---|")
    for name, spec in sweeps:
        s1, t1, n = measure(spec, "in-process", None)
        s2, t2, _ = measure(spec, "processes", args.workers)
        r1, r2 = n / t1, n / t2
        print(f"| {name} | {n} | {s1:.1f} | {r1:.2f} | {s2:.1f} | {r2:.2f} | {r2 / r1:.2f} |",
              flush=True)
    print(f"load average after {'/'.join(f'{x:.1f}' for x in os.getloadavg())}")


if __name__ == "__main__":
    main()
