"""Time the hinged-rigid load path for chains of 10 to 100 000 modules (both formulations).

    python benchmarks/loadpath_scaling.py [--max 100000] [--formulation rigid-modules|beams|both]
                                          [--distinct]

Each chain is the Table 1 pontoon (beams: EI = 50 N m^2) with hinged-rigid joints (+-0.011765 rad)
and 15 kg on every 20th module centre, so the number of events grows with the chain (the equal
loads make many events simultaneous: few solves).  ``--distinct`` varies the loads (seeded) so
that every event has its own load factor: one solve per event, the total grows as n^2 (default
--max 10000 then).  Printed: modules, events, linear solves, total seconds, seconds per solve and
per solve per module.  The per-solve cost per module stays flat: each solve is one banded LU,
O(n).  A first small run of each formulation (not timed) builds the symbolic element functions.
"""
from __future__ import annotations

import argparse
import time

import numpy as np

from pontoon.model import Connection, Loads, Module, Structure, Water
from pontoon.solver import solve


def chain(n: int, EI: float | None = 50.0, distinct: bool = False) -> Structure:
    cf = np.zeros(n)
    cf[n // 2 % 20::20] = 15 * 9.81
    if distinct:
        cf *= np.random.default_rng(1).uniform(0.5, 1.5, n)
    if not cf.any():
        cf[n // 2] = 15 * 9.81
    return Structure.uniform(Module(0.6, 0.28, 0.2, 0.03, 5.04, EI=EI), n,
                             Connection.hinged_rigid(0.011765), Loads(n, centre_forces=cf),
                             Water(1000.0, 9.81))


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--max", type=int, default=None)
    ap.add_argument("--distinct", action="store_true", help="unequal loads: no simultaneous events")
    ap.add_argument("--formulation", default="both", choices=["rigid-modules", "beams", "both"])
    args = ap.parse_args(argv)
    forms = ["rigid-modules", "beams"] if args.formulation == "both" else [args.formulation]
    top = args.max or (10_000 if args.distinct else 100_000)
    sizes = [n for n in (10, 100, 1_000, 10_000, 100_000) if n <= top]
    for form in forms:
        solve(chain(10), form)          # warm-up: symbolic's lambdified element functions
    print(f"{'formulation':14s} {'modules':>8s} {'events':>7s} {'solves':>7s} {'seconds':>9s} "
          f"{'s/solve':>10s} {'us/solve/module':>16s}")
    for form in forms:
        for n in sizes:
            st = chain(n, distinct=args.distinct)
            t0 = time.perf_counter()
            res = solve(st, form, keep_steps=False)
            dt = time.perf_counter() - t0
            per = dt / res.solves
            print(f"{form:14s} {n:8d} {len(res.events):7d} {res.solves:7d} {dt:9.3f} "
                  f"{per:10.2e} {1e6 * per / n:16.3f}", flush=True)


if __name__ == "__main__":
    main()
