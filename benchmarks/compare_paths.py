"""Compare ``pontoon solve``'s outputs on the fast path (the default) and the full path.

    python benchmarks/compare_paths.py [CASE.toml ...]     (default: golden/reference/cases/*.toml)

For each case file: the Result of ``solve(..., path='fast')`` and ``solve(..., path='full')``, the
events (joint, change, load factor), the Appendix H text report and the JSON (pontoon.io) of
both; printed per case: events equal (load factors to 1e-10 relative), the largest relative
difference of the JSON numbers, and how many report lines differ (and the first of them).
"""
from __future__ import annotations

import difflib
import json
import sys
from pathlib import Path

import numpy as np

from pontoon.io.inputs import load_case
from pontoon.io.report import report
from pontoon.io.result_json import to_json
from pontoon.solver import solve


def numbers(obj):
    if isinstance(obj, dict):
        for v in obj.values():
            yield from numbers(v)
    elif isinstance(obj, list):
        for v in obj:
            yield from numbers(v)
    elif isinstance(obj, (int, float)) and not isinstance(obj, bool):
        yield float(obj)


def main(argv=None) -> None:
    files = [Path(p) for p in (argv if argv is not None else sys.argv[1:])] or sorted(
        Path("golden/reference/cases").glob("*.toml"))
    for f in files:
        structure, opts = load_case(f)
        kw = {k: opts[k] for k in ("formulation", "coefficients") if k in opts}
        a, b = solve(structure, path="fast", **kw), solve(structure, path="full", **kw)
        same = ([(e.joint, e.change) for e in a.events] == [(e.joint, e.change) for e in b.events]
                and all(abs(x.load_factor - y.load_factor) <= 1e-10 * abs(y.load_factor)
                        for x, y in zip(a.events, b.events)))
        ja, jb = json.loads(to_json(a)), json.loads(to_json(b))
        na, nb = np.array(list(numbers(ja))), np.array(list(numbers(jb)))
        rel = (np.abs(na - nb).max() / max(np.abs(nb).max(), 1e-300)) if len(na) == len(nb) else np.inf
        ra, rb = report(structure, a).splitlines(), report(structure, b).splitlines()
        diff = [d for d in difflib.unified_diff(rb, ra, lineterm="", n=0)
                if d[:1] in "+-" and d[:3] not in ("+++", "---")]
        first = f"  first: {diff[0]!r} / {diff[1]!r}" if diff else ""
        print(f"{f.name:42s} events {'same' if same else 'DIFFER'}  json rel diff {rel:.1e}  "
              f"report lines differing {len(diff) // 2}{first}", flush=True)


if __name__ == "__main__":
    main()
