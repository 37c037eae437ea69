"""The load path with PONTOON's printed coefficients against the same structure's derived
coefficients on the same (full) path, in one process: what a printed solve costs beyond its size.

    python benchmarks/printed_path.py [--nodes 174 300] [--repeat 2]

Each structure is a PONT.DAT as PONTINPUT1 writes it (a symmetric half of beam members, the
173-member case of docs/fuzz.md's run 2 scaled to the given number of nodes: EI 6.821e8, K
20770, L 1.42, lock angles 0.0006568 / 0.01259, a joint force at every node drawn log-uniform
in 1..1e5 with a fixed seed).  Printed coefficients always take the full path (their global
matrix depends on the order of past events: pontoon.formulations.printed), so the baseline is
the derived coefficients with ``path='full'``: the same number of unknowns, a full solve per
event, a system assembled once.  Printed per size: events and solves of each, CPU seconds
(the best of ``--repeat``, after one warm-up solve of each), and the ratio of the CPU per solve.
Printed coefficients are refused beyond 300 nodes (PRINTED_MAX_NODES).
"""
from __future__ import annotations

import argparse
import random
import time

from pontoon.io.pont_dat import read_pont_dat
from pontoon.solver import solve


def pont_dat(nodes: int, seed: int = 0) -> str:
    """A PONTINPUT1-style PONT.DAT of ``nodes`` nodes (symmetric half, joint forces everywhere)."""
    rng = random.Random(seed)
    lines = [" 1            ; Structure type", f" {nodes}            ; Number of Nodes",
             " 682100000.0  ; Modulus of Elasticity", " 1            ; IF=1 Constant I ELSE variable I",
             " 1.0", " 1            ; IF=1 Constant K ELSE variable I", " 20770.0",
             " 0.0006568          ; Positive Rigid Rotation", " 0.01259          ; Negative Rigid Rotation",
             " 1.42           ; Member Lengths", " 1              1              0              0              0",
             "; Load-Codes: Distributed; joint-Moment-& Forces"]
    lines += [f" {10 ** rng.uniform(0, 5):.4g}" for _ in range(nodes)]
    return "\n".join(lines) + "\n"


def best_cpu(run, repeat: int):
    """(the result, the least CPU seconds of ``repeat`` calls of ``run``)."""
    best, result = float("inf"), None
    for _ in range(repeat):
        t0 = time.process_time()
        result = run()
        best = min(best, time.process_time() - t0)
    return result, best


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--nodes", type=int, nargs="+", default=[174, 300])
    ap.add_argument("--repeat", type=int, default=2)
    args = ap.parse_args()
    warm = read_pont_dat(pont_dat(20))
    for coefficients in ("printed", "derived"):
        solve(warm, "beams", coefficients, keep_steps=False, path="full")
    print(f"{'nodes':>6} {'coefficients':>12} {'events':>7} {'solves':>7} {'CPU s':>7} "
          f"{'ms/solve':>9}")
    for nodes in args.nodes:
        structure = read_pont_dat(pont_dat(nodes))
        per = {}
        for coefficients in ("printed", "derived"):
            result, cpu = best_cpu(lambda: solve(structure, "beams", coefficients,
                                                 keep_steps=False, path="full"), args.repeat)
            per[coefficients] = cpu / result.solves
            print(f"{nodes:>6} {coefficients:>12} {len(result.events):>7} {result.solves:>7} "
                  f"{cpu:>7.2f} {1e3 * per[coefficients]:>9.2f}")
        print(f"{nodes:>6} CPU per solve, printed / derived: {per['printed'] / per['derived']:.2f}")


if __name__ == "__main__":
    main()
