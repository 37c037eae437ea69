"""Peak memory of one solve per module, the figure behind pontoon/model/limits.py.

    python benchmarks/memory_per_module.py [--modules 20000]

Solves a rigid-jointed chain of identical modules with each formulation under tracemalloc and
prints the peak bytes per module (measured 2026-12-17: about 1.0 kB for rigid modules and 3.3 kB
for beams at 20 000 modules; limits.BYTES_PER_MODULE takes 4 kB).
"""
from __future__ import annotations

import argparse
import sys
import tracemalloc
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import numpy as np  # noqa: E402

from pontoon.model import Connection, Loads, Module, Structure, Water  # noqa: E402
from pontoon.model.limits import BYTES_PER_MODULE  # noqa: E402
from pontoon.solver import solve  # noqa: E402


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--modules", type=int, default=20_000)
    n = ap.parse_args().modules
    module = Module(0.6, 0.28, 0.2, 0.03, EI=1e4)
    for formulation in ("rigid-modules", "beams"):
        tracemalloc.start()
        s = Structure([module] * n, [Connection.rigid()] * (n - 1),
                      Loads(n, centre_forces=np.ones(n)), Water(1000, 9.81))
        solve(s, formulation)
        peak = tracemalloc.get_traced_memory()[1]
        tracemalloc.stop()
        print(f"{formulation:14s} {n} modules: peak {peak / n:.0f} B per module "
              f"(limits.BYTES_PER_MODULE = {BYTES_PER_MODULE})")


if __name__ == "__main__":
    main()
