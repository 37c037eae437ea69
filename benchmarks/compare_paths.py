"""Compare ``pontoon solve``'s outputs on the fast path and the full path, and the full path
with itself under a rescaling of its unknowns (how far its own round-off reaches).

    python benchmarks/compare_paths.py [CASE.toml ...]     (default: golden/reference/cases/*.toml)
    python benchmarks/compare_paths.py --reproduce DIR     (a whole ``pontoon reproduce``, twice)

For each case file: the Result of ``solve(..., path='fast')``, ``solve(..., path='full')`` and of
the full path with the same system scaled differently (rigid modules: the moment unknowns
mu / sc with sc three times the mean arm; beams: the rows r = 0 and the moment unknowns three
times the largest heave stiffness, as tests/test_fast_path.py's ``Rescaled``): the same
equations, different round-off.  Printed per case: events equal (load factors to 1e-10
relative), whether the command's stdout summary (pontoon.io.summary) is the same text, the
largest difference of a JSON field relative to that field's largest magnitude (``field_differences``:
the JSON keeps every digit, so it differs in its last ones), and how many lines of the Appendix H
text report differ (and the first of them), for fast / full and for rescaled / full.  A
difference that the rescaling makes too is the full path's own round-off.

``--reproduce DIR``: ``pontoon reproduce --out DIR/full`` with pontoon.solver.AUTO = 'full' (every
solve on the full path) and ``--out DIR/fast`` with the default, in this process; then whether
report.md and summary.json are the same bytes (and the first differing lines if not).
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


def fields(obj, name: str = ""):
    """(field, number) for every number of a JSON tree; a field is the path of keys, list
    positions left out (``steps.displacement``: every step's, every joint's)."""
    if isinstance(obj, dict):
        for k, v in obj.items():
            yield from fields(v, f"{name}.{k}" if name else k)
    elif isinstance(obj, list):
        for v in obj:
            yield from fields(v, name)
    elif isinstance(obj, (int, float)) and not isinstance(obj, bool):
        yield name, float(obj)


#: the unit of a JSON field (its last key, docs/results.md): a field is compared with the largest
#: magnitude of any field of its unit, so that a field that is round-off everywhere (the slopes of
#: a rigid chain) is compared with the physical scale, not with its own round-off
UNIT = {"displacement": "length", "heave": "length", "rotation": "angle", "slope_left": "angle",
        "slope_right": "angle", "relative_rotation": "angle", "pitch": "angle",
        "chord_rotation": "angle", "moment": "moment", "end_moments": "moment",
        "end_shears": "force", "load_factor": "factor"}


def field_differences(a: dict, b: dict, length: float) -> dict[str, float]:
    """Per field of two JSON results of the same layout: the largest |a - b| over the field's
    numbers relative to the largest |b| of its unit (UNIT; angles: at least the largest
    displacement over ``length``, the shortest module; another field: its own largest |b|;
    0 where both are all zero, inf where the layouts differ)."""
    fa, fb = list(fields(a)), list(fields(b))
    if [k for k, _ in fa] != [k for k, _ in fb]:
        return {"(layout)": np.inf}
    diff: dict[str, float] = {}
    scale: dict[str, float] = {}
    for (k, x), (_, y) in zip(fa, fb):
        unit = UNIT.get(k.rsplit(".", 1)[-1], k)
        diff[k] = max(diff.get(k, 0.0), abs(x - y))
        scale[unit] = max(scale.get(unit, 0.0), abs(y))
    scale["angle"] = max(scale.get("angle", 0.0), scale.get("length", 0.0) / length)
    out = {}
    for k, d in diff.items():
        s = scale[UNIT.get(k.rsplit(".", 1)[-1], k)]
        out[k] = d / s if s > 0 else (0.0 if d == 0 else np.inf)
    return out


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
    rel = field_differences(json.loads(to_json(a)), json.loads(to_json(b)),
                            float(np.min(structure.lengths)))
    worst = max(rel, key=rel.get)
    ra, rb = report(structure, a).splitlines(), report(structure, b).splitlines()
    diff = [d for d in difflib.unified_diff(rb, ra, lineterm="", n=0)
            if d[:1] in "+-" and d[:3] not in ("+++", "---")]
    minus = [d[1:] for d in diff if d[0] == "-"]
    plus = [d[1:] for d in diff if d[0] == "+"]
    first = f" (first: {plus[0]!r} / {minus[0]!r})" if minus and plus else ""
    text = "same" if summary(structure, a) == summary(structure, b) else "DIFFERS"
    return (f"events {'same' if same else 'DIFFER'}, summary {text}, json field diff "
            f"{rel[worst]:.1e} ({worst}), "
            f"report lines differing {len(minus)}{first}")


def reproduce_both(out: Path) -> None:
    """``pontoon reproduce`` on the full path and on the default (fast) one; are report.md and
    summary.json the same bytes?"""
    from pontoon import solver
    from pontoon.cli import main as cli
    for name, auto in (("full", "full"), ("fast", "fast")):
        solver.AUTO = auto
        try:
            cli(["reproduce", "--out", str(out / name)])
        finally:
            solver.AUTO = "fast"
    for f in ("report.md", "summary.json"):
        a, b = (out / "fast" / f).read_text(), (out / "full" / f).read_text()
        diff = [d for d in difflib.unified_diff(b.splitlines(), a.splitlines(), lineterm="", n=0)
                if d[:1] in "+-" and d[:3] not in ("+++", "---")]
        print(f"{f}: {'the same bytes' if a == b else f'{len(diff)} diff lines'}"
              + "".join(f"\n  {d}" for d in diff[:10]), flush=True)


def main(argv=None) -> None:
    argv = list(sys.argv[1:] if argv is None else argv)
    if argv[:1] == ["--reproduce"]:
        reproduce_both(Path(argv[1]))
        return
    files = [Path(p) for p in argv] or sorted(Path("golden/reference/cases").glob("*.toml"))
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
