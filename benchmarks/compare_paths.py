"""Compare ``pontoon solve``'s outputs on the fast path and the full path, and the full path
with itself under a rescaling of its unknowns (how far its own round-off reaches).

    python benchmarks/compare_paths.py [CASE.toml ...]     (default: golden/reference/cases/*.toml)

For each case file: the Result of ``solve(..., path='fast')``, ``solve(..., path='full')`` and of
the full path with the same system scaled differently (rigid modules: the moment unknowns
mu / sc with sc three times the mean arm; beams: the rows r = 0 and the moment unknowns three
times the largest heave stiffness, as tests/test_fast_path.py's ``Rescaled``): the same
equations, different round-off.  Printed per case: events equal (load factors to 1e-10
relative), whether the command's stdout summary (pontoon.io.summary) is the same text, the
largest relative difference of the JSON numbers, and how many lines of the
Appendix H text report differ (and the first of them), for fast / full and for rescaled /
full.  A difference that the rescaling makes too is the full path's own round-off.
"""
from __future__ import annotations

import difflib
import json
import sys
from pathlib import Path

import numpy as np

from pontoon.formulations.beams import BeamModules
from pontoon.formulations.rigid import RigidModules
from pontoon.io.inputs import load_case
from pontoon.io.report import report
from pontoon.io.result_json import to_json
from pontoon.io.summary import summary
from pontoon.path.loadpath import load_path
from pontoon.solver import solve, to_result


def numbers(obj):
    if isinstance(obj, dict):
        for v in obj.values():
            yield from numbers(v)
    elif isinstance(obj, list):
        for v in obj:
            yield from numbers(v)
    elif isinstance(obj, (int, float)) and not isinstance(obj, bool):
        yield float(obj)


class RescaledBeams(BeamModules):
    """The same beams with the rows r = 0 and the moments scaled 3x (tests/test_fast_path.py)."""

    def system(self, mode, compliance):
        k = self.code_tables()[0]
        scale = 3.0 * float(np.max(np.abs(k[:, :, [0, 2], [0, 2]])))
        return self.terms(compliance, scale).evaluate(self.forced(mode))


def rescaled(structure, formulation: str, coefficients: str):
    """The full path's Result with the unknowns scaled differently (see the module docstring)."""
    if formulation == "rigid-modules":
        model = RigidModules(structure)
        model.scale *= 3.0
    else:
        model = RescaledBeams(structure, coefficients)
    return to_result(model, load_path(model), formulation, coefficients)


def compare(structure, a, b) -> str:
    """Events equal, JSON relative difference and differing report lines of a against b."""
    same = ([(e.joint, e.change) for e in a.events] == [(e.joint, e.change) for e in b.events]
            and all(abs(x.load_factor - y.load_factor) <= 1e-10 * abs(y.load_factor)
                    for x, y in zip(a.events, b.events)))
    na = np.array(list(numbers(json.loads(to_json(a)))))
    nb = np.array(list(numbers(json.loads(to_json(b)))))
    rel = (np.abs(na - nb).max() / max(np.abs(nb).max(), 1e-300)) if len(na) == len(nb) else np.inf
    ra, rb = report(structure, a).splitlines(), report(structure, b).splitlines()
    diff = [d for d in difflib.unified_diff(rb, ra, lineterm="", n=0)
            if d[:1] in "+-" and d[:3] not in ("+++", "---")]
    minus = [d[1:] for d in diff if d[0] == "-"]
    plus = [d[1:] for d in diff if d[0] == "+"]
    first = f" (first: {plus[0]!r} / {minus[0]!r})" if minus and plus else ""
    text = "same" if summary(structure, a) == summary(structure, b) else "DIFFERS"
    return (f"events {'same' if same else 'DIFFER'}, summary {text}, json rel diff {rel:.1e}, "
            f"report lines differing {len(minus)}{first}")


def main(argv=None) -> None:
    files = [Path(p) for p in (argv if argv is not None else sys.argv[1:])] or sorted(
        Path("golden/reference/cases").glob("*.toml"))
    for f in files:
        structure, opts = load_case(f)
        form = opts.get("formulation", "rigid-modules")
        coef = opts.get("coefficients", "derived")
        fast = solve(structure, form, coef, path="fast")
        full = solve(structure, form, coef, path="full")
        print(f"{f.name}:\n  fast / full:     {compare(structure, fast, full)}", flush=True)
        if coef == "derived" or form == "rigid-modules":
            again = rescaled(structure, form, coef)
            print(f"  rescaled / full: {compare(structure, again, full)}", flush=True)


if __name__ == "__main__":
    main()
