"""CPU seconds of the fast path's first compiled run in this process (numba compiling its kernels).

    NUMBA_CACHE_DIR=$(mktemp -d) python benchmarks/compile_time.py [ROOT]

Run it in a new process with ``NUMBA_CACHE_DIR`` an empty folder to measure the compile of a
fresh install (with the cache warm it measures loading the cached kernels).  ROOT (default: this
checkout) is put first on ``sys.path``, so that another tree of the project can be measured the
same way.  The first compiled fast path of a 30-module chain of the issue 11 benchmark
(benchmarks/loadpath_scaling.py's case), rigid modules, then beams (the entry points the rigid
modules did not reach).
"""
from __future__ import annotations

import inspect
import os
import sys
import time
from pathlib import Path


def main(argv=None) -> None:
    args = sys.argv[1:] if argv is None else argv
    root = args[0] if args else str(Path(__file__).resolve().parents[1])
    sys.path.insert(0, root)
    t0 = time.process_time()
    import numpy as np
    from pontoon.model import Connection, Loads, Module, Structure, Water
    from pontoon.path.fast import fast_load_path
    from pontoon.solver import build
    n = 30
    cf = np.zeros(n)
    cf[n // 2 % 9::9] = 15 * 9.81
    cf *= np.random.default_rng(1).uniform(0.5, 1.5, n)
    chain = Structure.uniform(Module(0.6, 0.28, 0.2, 0.03, 5.04, EI=50.0), n,
                              Connection.hinged_rigid(0.011765), Loads(n, centre_forces=cf),
                              Water(1000.0, 9.81))
    # trees before the interpreted kernels had no ``compiled`` (they always compiled)
    compiled = ({"compiled": True}
                if "compiled" in inspect.signature(fast_load_path).parameters else {})
    rigid, beams = build(chain, "rigid-modules"), build(chain, "beams")
    for model in (rigid, beams):          # their terms (the beams' derived elements: ~4 s)
        model.terms(model.slots.compliance)
    t1 = time.process_time()
    fast_load_path(rigid, **compiled)
    t2 = time.process_time()
    fast_load_path(beams, **compiled)
    t3 = time.process_time()
    print(f"{root}: NUMBA_CACHE_DIR={os.environ.get('NUMBA_CACHE_DIR')}: first rigid-module "
          f"path {t2 - t1:.1f} CPU s, then beams {t3 - t2:.1f} CPU s (imports and models {t1 - t0:.1f})")


if __name__ == "__main__":
    main()
