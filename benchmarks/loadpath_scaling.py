"""The hinged-rigid load path's cost against the size of the chain: fast path and full path.

    python benchmarks/loadpath_scaling.py [--max 100000] [--full-limit 60] [--repeat 3]
                                          [--formulation rigid-modules|beams|both]
                                          [--clock wall|cpu] [--mats 5 10 20]

The headline case of issue 11: chains of Table 1 pontoons (L 0.6 m, b 0.28 m, D 0.2 m,
d 0.03 m; beams: EI = 50 N m^2) with hinged-rigid joints (+-0.011765 rad) and 15 kg times a
seeded factor in [0.5, 1.5] on every 9th module centre, so that the ~1.1 N events come at
distinct load factors (the general case: one increment per event).  For each N from 10^2 to
10^5 both paths run in the same process, ``solve(..., keep_steps=False, path=...)`` timed
whole (model, path, result): the full path (pontoon.path.loadpath: one solve of the whole
structure per increment) only while its previous run took under ``--full-limit`` seconds, the
fast one (pontoon.path.fast: local updates) always.  Printed per run: modules, events, seconds,
microseconds per event, the ratio full / fast, the fast path's start-up (``fast start s``:
model and tables, the first full solve, and the Result: what does not depend on the events)
and its event loop per event (``loop us/ev``: the rest, divided by the events), its mean
window (unknowns) and full refreshes, and whether both paths gave the same events (joint,
change, load factor to 1e-10) when both ran, and the fast path's worst of the ``--repeat`` runs
(``fast max s``: with ``fast s``, the best, the spread on a shared machine).  ``--mats``: square R x R mats of hinged-rigid
connectors (benchmarks/mat_loadpath.py's case and its ``--series``): the mats' fast path
(pontoon.path.mat_fast: one factorization kept across events, updated by a border) beside
their full path, for scale beside the chains.  The best of ``--repeat`` runs is reported (the machine is shared).  A
first small run of each path and formulation (not timed) loads the compiled kernels (numba,
cached on disk after the first compile) and symbolic's element functions.

Why numba: an event touches a window of some 100-300 unknowns; in numpy each of the ~10 array
operations per event costs a few microseconds of call overhead, more than the work itself, and
the event loop (candidate tree, lazy rebasing) is scalar code.  Compiled, one event costs a few
tens of microseconds; the rules stay the Python functions of pontoon.path.loadpath, compiled
from the same source.  Why not a fixed factorization with Woodbury updates: after k events the
capacitance matrix is k x k and each solve with it touches the whole structure (O(n) per event),
which is the cost this path exists to avoid; the local window does not grow with n.  For rigid
modules the change is computed by a twisted block factorization kept up to date
(pontoon.path.twisted: exact, outward from the change, no window re-solved); beams take pivoted
windows (pontoon.path.kernels.local_update).
"""
from __future__ import annotations

import argparse
import os
import platform
import time

import numpy as np
import scipy

from pontoon.model import Connection, Loads, Module, Structure, Water
from pontoon.path.fast import Engine, fast_load_path
from pontoon.path.loadpath import load_path
from pontoon.solver import build, solve, to_result

SIZES = (100, 300, 900, 2_700, 9_000, 30_000, 90_000, 100_000)


def chain(n: int, EI: float | None = 50.0, seed: int = 1) -> Structure:
    """The issue's distinct-load chain of ``n`` Table 1 pontoons."""
    cf = np.zeros(n)
    cf[n // 2 % 9::9] = 15 * 9.81
    cf *= np.random.default_rng(seed).uniform(0.5, 1.5, n)
    return Structure.uniform(Module(0.6, 0.28, 0.2, 0.03, 5.04, EI=EI), n,
                             Connection.hinged_rigid(0.011765), Loads(n, centre_forces=cf),
                             Water(1000.0, 9.81))


CLOCK = {"wall": time.perf_counter, "cpu": time.process_time}


def timed(st: Structure, form: str, path: str, repeat: int, clock=time.perf_counter):
    """Best time of ``repeat`` runs of what ``solve(st, form, keep_steps=False, path=path)``
    does (build the model, follow the path, make the Result), the path, (fast path) the best
    start-up: model, tables and first full solve (timed apart on the same model) and the Result,
    and the worst time of the runs (the spread on a shared machine)."""
    def follow(model, keep_steps):      # the fast path's kernels compiled: the large case
        if path == "fast":
            return fast_load_path(model, keep_steps=keep_steps, compiled=True)
        return load_path(model, keep_steps=keep_steps)
    best, start, res = np.inf, np.inf, None
    worst = 0.0
    for _ in range(repeat):
        t0 = clock()
        model = build(st, form)
        res = follow(model, keep_steps=False)
        t1 = clock()
        to_result(model, res, form, "derived")
        t2 = clock()
        best, worst = min(best, t2 - t0), max(worst, t2 - t0)
        if path == "fast":
            t3 = clock()
            Engine(build(st, form)).refresh()
            start = min(start, clock() - t3 + t2 - t1)
    return best, res, start, worst


def mat_series(sizes, clock, full_limit: float = 60.0) -> None:
    """Square hinged-rigid mats (benchmarks/mat_loadpath.py's case and series): the mats' fast
    path (pontoon.path.mat_fast: a factorization kept across events) beside their full path,
    timed by ``clock``, the full path while its previous size took under ``full_limit``
    seconds."""
    from benchmarks.mat_loadpath import series
    series(sizes, full_limit, clock)


def same_events(a, b) -> bool:
    """The same events: slot, change, and load factor to 1e-10 relative (of the chain's or
    mat's path ``b``)."""
    if [(e.joint, e.change) for e in a.events] != [(e.joint, e.change) for e in b.events]:
        return False
    la = np.array([e.load_factor for e in a.events])
    lb = np.array([e.load_factor for e in b.events])
    return bool(np.all(np.abs(la - lb) <= 1e-10 * np.abs(lb)))


def machine() -> str:
    cpu = "?"
    try:
        with open("/proc/cpuinfo") as f:
            cpu = next(line.split(":", 1)[1].strip() for line in f if line.startswith("model name"))
    except (OSError, StopIteration):
        pass
    import numba
    load = os.getloadavg() if hasattr(os, "getloadavg") else ("?",)
    return (f"nproc {os.cpu_count()}, {cpu}; Python {platform.python_version()}, numpy "
            f"{np.__version__}, scipy {scipy.__version__}, numba {numba.__version__}; "
            f"load average {load[0]:.1f}")


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--max", type=int, default=100_000, help="largest chain (modules)")
    ap.add_argument("--full-limit", type=float, default=60.0,
                    help="run the full path while its previous size took under this (s)")
    ap.add_argument("--repeat", type=int, default=3, help="runs per point; the best is shown")
    ap.add_argument("--clock", default="wall", choices=sorted(CLOCK),
                    help="wall seconds, or CPU seconds of this process (a shared machine)")
    ap.add_argument("--formulation", default="rigid-modules",
                    choices=["rigid-modules", "beams", "both"])
    ap.add_argument("--mats", type=int, nargs="*", default=[],
                    help="square mat sizes R for the mat series (fast and full paths)")
    args = ap.parse_args(argv)
    forms = ["rigid-modules", "beams"] if args.formulation == "both" else [args.formulation]
    for form in forms:                  # warm-up: compiled kernels, symbolic's element functions
        for path in ("fast", "full"):
            solve(chain(300), form, path=path)
    print(machine() + f"; {args.clock} seconds")
    print(f"{'formulation':14s} {'modules':>8s} {'events':>7s} {'full s':>9s} {'fast s':>9s} "
          f"{'full us/ev':>11s} {'fast us/ev':>11s} {'ratio':>7s} {'fast start s':>12s} "
          f"{'loop us/ev':>10s} {'window':>7s} {'refr':>5s} {'same':>5s} {'fast max s':>9s}")
    for form in forms:
        full_ok = True
        for n in (s for s in SIZES if s <= args.max):
            st = chain(n)
            tf, fast, start, tf_worst = timed(st, form, "fast", args.repeat, CLOCK[args.clock])
            ev = max(len(fast.events), 1)
            row = f"{form:14s} {n:8d} {len(fast.events):7d} "
            if full_ok:
                tp, full, _, _ = timed(st, form, "full", 1 if n > 1000 else args.repeat,
                                       CLOCK[args.clock])
                full_ok = tp < args.full_limit
                row += (f"{tp:9.3f} {tf:9.3f} {1e6 * tp / ev:11.1f} {1e6 * tf / ev:11.1f} "
                        f"{tp / tf:7.1f} ")
                same = "yes" if same_events(full, fast) else "NO"
            else:
                row += f"{'-':>9s} {tf:9.3f} {'-':>11s} {1e6 * tf / ev:11.1f} {'-':>7s} "
                same = "-"
            stats = fast.stats
            row += (f"{start:12.4f} {1e6 * max(tf - start, 0.0) / ev:10.1f} "
                    f"{stats.get('mean_window', 0):7.0f} {stats.get('refreshes', 0):5d} {same:>5s}"
                    f" {tf_worst:9.3f}")
            print(row, flush=True)
    if args.mats:
        mat_series(args.mats, CLOCK[args.clock])


if __name__ == "__main__":
    main()
