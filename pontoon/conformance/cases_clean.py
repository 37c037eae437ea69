"""Clean cases of the conformance suite: TOML case files and the clean solver's JSON result.

THE EXPECTED RESULTS ARE THIS SOLVER'S OWN (``pontoon solve CASE --json``), not the thesis's:
each is cross-checked when generated (pontoon.conformance.crosscheck) and each case.json says so.
The cases: the reference cases of golden/reference/cases (Table 1 with every connection kind,
sections 4.1.10.1 and Appendix H in both formulations, mixed joints, a symmetric half) and the
cases below (beams with every connection kind, a symmetric half in beams, unlocking under loads
of both signs).  Beam cases with derived coefficients carry variants: the result with one wrong
decimal of PONTOON restored (pontoon.conformance.variants).
"""
from __future__ import annotations

import tempfile
from pathlib import Path

from pontoon.conformance import crosscheck, variants
from pontoon.conformance.compare import compare_result

ROOT = Path(__file__).resolve().parents[2]
REFERENCE = ROOT / "golden" / "reference" / "cases"

_MODULE = """[water]
density = 1000.0
g = 9.81
[module]
length = 0.6
breadth = 0.28
height = 0.2
draft = 0.03
EI = {ei}
[structure]
modules = {n}
symmetric_half = {half}
"""

EXTRA = {
    "beams_hinged": ("Table 1 modules as beams (EI 200 N m^2), hinges, 15 kg on module 5",
                     dict(ei=200.0, n=9, half="false"), '[connection]\nkind = "hinged"\n',
                     "centre_forces = { 5 = 147.15 }", "derived"),
    "beams_rigid": ("Table 1 modules as beams (EI 200), rigid joints, 15 kg on module 5",
                    dict(ei=200.0, n=9, half="false"), '[connection]\nkind = "rigid"\n',
                    "centre_forces = { 5 = 147.15 }", "derived"),
    "beams_elastic": ("Table 1 modules as beams (EI 200), elastic joints k = 50 N m/rad",
                      dict(ei=200.0, n=9, half="false"),
                      '[connection]\nkind = "elastic"\nstiffness = 50.0\n',
                      "centre_forces = { 3 = 60.0, 5 = 147.15 }\nuniform = { 8 = 40.0 }",
                      "derived"),
    "beams_half_hinged_rigid": ("a symmetric half of 5 beam modules (EI 200), hinged-rigid "
                                "+-0.011765, 15 kg on the axis module",
                                dict(ei=200.0, n=5, half="true"),
                                '[connection]\nkind = "hinged-rigid"\nlock_positive = 0.011765\n'
                                'lock_negative = 0.011765\n', "centre_forces = { 5 = 147.15 }",
                                "derived"),
    "beams_unlocking": ("9 beam modules (EI 100), hinged-rigid +-0.004, loads of both signs: "
                        "joints lock and unlock", dict(ei=100.0, n=9, half="false"),
                        '[connection]\nkind = "hinged-rigid"\nlock_positive = 0.004\n'
                        'lock_negative = 0.004\n',
                        "centre_forces = { 2 = -60.0, 5 = 147.15, 8 = -40.0 }\n"
                        "joint_moments = { 4 = 2.0 }", "derived"),
    "rigid_modules_unlocking": ("9 rigid modules, hinged-rigid +-0.004, loads of both signs",
                                dict(ei=100.0, n=9, half="false"),
                                '[connection]\nkind = "hinged-rigid"\nlock_positive = 0.004\n'
                                'lock_negative = 0.006\n',
                                "centre_forces = { 2 = -60.0, 5 = 147.15, 8 = -40.0 }\n"
                                "joint_moments = { 4 = 2.0 }", None),
}

CLEAN_TOLERANCES = {
    "joints[].displacement": {"rule": "atol", "value": 1e-9, "scale": "max |displacement|",
                              "reason": "a physical scale: 1e-9 of the largest displacement "
                              "(the solver's own round-off is about 1e-13 of it)"},
    "joints[].slope_left/slope_right/rotation/relative_rotation": {
        "rule": "atol", "value": 1e-9, "scale": "max |slope|",
        "reason": "1e-9 of the largest slope; a locked joint sits at its stop to round-off"},
    "joints[].moment": {"rule": "atol", "value": 1e-9, "scale": "max |moment|, |end moment|",
                        "reason": "1e-9 of the largest moment"},
    "joints[].state": {"rule": "equal", "reason": "the joint states are discrete"},
    "members[].end_shears": {"rule": "atol", "value": 1e-9, "scale": "max |end shear|",
                             "reason": "1e-9 of the largest end shear"},
    "members[].end_moments": {"rule": "atol", "value": 1e-9, "scale": "max |moment|, |end moment|",
                              "reason": "1e-9 of the largest moment"},
    "members[].heave/pitch": {"rule": "atol", "value": 1e-9,
                              "scale": "max |displacement| (heave), max |slope| (pitch)",
                              "reason": "as displacements and slopes"},
    "events": {"rule": "equal joints and changes; load factors atol 1e-9",
               "reason": "events are found to round-off; events within 1e-8 of each other are "
                         "simultaneous (ties, pontoon/path/loadpath.py TIE) and compared as a set"},
}


def _cases() -> list[tuple[str, str, str]]:
    """(id, description, toml text) of every clean case."""
    out = []
    for path in sorted(REFERENCE.glob("*.toml")):
        out.append((f"clean_{path.stem}", f"golden/reference/cases/{path.name}", path.read_text()))
    for cid, (what, mod, conn, loads, coef) in EXTRA.items():
        solve = ('[solve]\nformulation = "beams"\ncoefficients = "derived"\n' if coef else
                 '[solve]\nformulation = "rigid-modules"\n')
        out.append((f"clean_{cid}", what, _MODULE.format(**mod) + conn + "[loads]\n" + loads
                    + "\n" + solve))
    return out


def _solve_cli(toml: Path, out: Path) -> None:
    import contextlib
    import io

    from pontoon.cli import main
    with contextlib.redirect_stdout(io.StringIO()):
        status = main(["solve", str(toml), "--json", str(out)])
    if status != 0:
        raise RuntimeError(f"pontoon solve {toml} exited {status}")


def build(progress=print):
    import json

    from pontoon.io.inputs import load_case
    for cid, what, text in _cases():
        progress(f"clean {cid}")
        with tempfile.TemporaryDirectory(prefix="conformance-clean-") as tmp:
            toml = Path(tmp) / "case.toml"
            toml.write_text(text)
            _solve_cli(toml, Path(tmp) / "result.json")
            data = (Path(tmp) / "result.json").read_bytes()
            structure, opts = load_case(toml)
        result = json.loads(data)
        form, coef = opts.get("formulation", "rigid-modules"), opts.get("coefficients", "derived")
        checks = {k: float(v) for k, v in crosscheck.cross_checks(structure, result, form,
                                                                    coef).items()}
        bad = crosscheck.failures(checks, coef, form)
        if bad:
            raise RuntimeError(f"{cid}: cross-checks fail: { {k: checks[k] for k in bad} }")
        files = {"input/case.toml": text.encode(), "expected/result.json": data}
        case_variants = []
        if form == "beams" and coef == "derived":
            for e in variants.ERRATA:
                v = variants.solve_with(structure, e)
                if all(c.status == "pass" for c in compare_result(result, v, CLEAN_TOLERANCES)):
                    continue          # this erratum does not change this case's answer
                name = e.name.split()[0].replace(":", "_").replace("/", "_")
                files[f"variants/{name}.json"] = (json.dumps(v, indent=1) + "\n").encode()
                case_variants.append({"name": e.name, "output": "result.json",
                                      "file": f"variants/{name}.json", "explains": e.describe(),
                                      "reference": "docs/errata.md",
                                      "source": "pontoon clean solver with this decimal in "
                                                "place of the derived difference "
                                                "(pontoon/conformance/variants.py)"})
        case = {"id": cid, "kind": "clean", "program": "pontoon-solve", "format": "toml",
                "description": what, "inputs": {"case.toml": "input/case.toml"}, "stdin": None,
                "main_input": "input/case.toml",
                "outputs": {"result.json": {
                    "file": "expected/result.json", "compare": "result-json",
                    "schema": "schema/result.schema.json",
                    "source": "THIS SOLVER'S OWN RESULT (pontoon solve case.toml --json), not a "
                              "thesis value; cross-checked when generated (cross_checks)",
                    "arithmetic": "IEEE double"}},
                "cross_checks": checks, "variants": case_variants,
                "tolerances": CLEAN_TOLERANCES, "options": {"formulation": form,
                                                            "coefficients": coef}}
        yield case, files
