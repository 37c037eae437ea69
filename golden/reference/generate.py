"""Regenerate the reference cases: ``python -m golden.reference.generate``.

Writes ``golden/reference/cases/<name>.toml`` (case files in the format of
``golden/reference/case-format.toml``) and ``<name>.json`` (the clean solver's output for it).
THE JSON FILES ARE THIS SOLVER'S OWN RESULTS, not the thesis's: test vectors for other ports.
``tests/test_pontoon_reference.py`` checks each against the legacy ports (HINGE, RIGID) or the
QP end state wherever those apply, and that the solver still reproduces them.
"""
from __future__ import annotations

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent / "cases"

TABLE1_SI = """[water]
density = 1000.0
g = 9.81
[module]
length = 0.6
breadth = 0.28
height = 0.2
draft = 0.03
mass = 5.04
EI = {EI}
[structure]
modules = 9
gap = {gap}
"""
TABLE1_KGF = TABLE1_SI.replace("g = 9.81", "g = 1.0")
APPENDIX_H = """# Appendix H (section 4.1.10.2): symmetric half, kgf units, K = 1000 * 12 = 12000 kgf/m per m
[water]
density = 1000.0
g = 1.0
[module]
length = 12.0
breadth = 12.0
height = 2.0
draft = 0.5
EI = 6.72e10
[structure]
modules = 8
symmetric_half = true
[connection]
kind = "hinged-rigid"
lock_positive = 0.01
lock_negative = 0.01
[loads]
uniform = { 8 = 12000.0 }
"""
LOAD_5 = "[loads]\ncentre_forces = {{ 5 = {F} }}\n"


def _solve(name: str, body: str, formulation: str, coefficients: str = "derived") -> None:
    text = (f"# reference case {name}: input for pontoon solve; the .json beside it is the clean\n"
            f"# solver's own output (not a thesis value)\n" + body +
            f'[solve]\nformulation = "{formulation}"\ncoefficients = "{coefficients}"\n')
    path = HERE / f"{name}.toml"
    path.write_text(text)
    from pontoon.io.inputs import load_case
    from pontoon.io.result_json import to_dict
    from pontoon.solver import solve
    structure, opts = load_case(path)
    result = solve(structure, opts["formulation"], opts["coefficients"])
    data = to_dict(result, steps="all")
    data["source"] = ("pontoon clean solver, this repository: its own result (a test vector for "
                      "other ports), not a value printed in the thesis")
    (HERE / f"{name}.json").write_text(json.dumps(data, indent=1) + "\n")


def cases() -> dict[str, tuple[str, str, str]]:
    hr = '[connection]\nkind = "hinged-rigid"\nlock_positive = 0.011765\nlock_negative = 0.011765\n'
    out = {
        "table1_hinged": (TABLE1_SI.format(EI=1.0, gap=0.01) + LOAD_5.format(F=147.15),
                          "rigid-modules", "derived"),
        "table1_rigid": (TABLE1_SI.format(EI=1.0, gap=0.01) + '[connection]\nkind = "rigid"\n'
                         + LOAD_5.format(F=147.15), "rigid-modules", "derived"),
        "table1_elastic_100": (TABLE1_SI.format(EI=1.0, gap=0.01) + '[connection]\nkind = '
                               '"elastic"\nstiffness = 100.0\n' + LOAD_5.format(F=147.15),
                               "rigid-modules", "derived"),
        "table1_hinged_rigid": (TABLE1_SI.format(EI=1.0, gap=0.01) + hr + LOAD_5.format(F=147.15),
                                "rigid-modules", "derived"),
        "section_4_1_10_1_beams_derived": (TABLE1_KGF.format(EI=17000.0, gap=0.0) + hr
                                           + LOAD_5.format(F=15.0), "beams", "derived"),
        "section_4_1_10_1_beams_printed": (TABLE1_KGF.format(EI=17000.0, gap=0.0) + hr
                                           + LOAD_5.format(F=15.0), "beams", "printed"),
        "appendix_h_beams_printed": (APPENDIX_H, "beams", "printed"),
        "appendix_h_beams_derived": (APPENDIX_H, "beams", "derived"),
        "appendix_h_rigid_modules": (APPENDIX_H, "rigid-modules", "derived"),
    }
    mixed = TABLE1_SI.format(EI=200.0, gap=0.0) + hr + (
        '[[joints]]\nindex = 3\nkind = "rigid"\n[[joints]]\nindex = 6\nkind = "elastic"\n'
        'stiffness = 40.0\n[[joints]]\nindex = 8\nkind = "hinged"\n'
        "[loads]\ncentre_forces = { 2 = 30.0, 5 = 120.0, 7 = 60.0 }\n"
        "uniform = { 9 = 80.0 }\njoint_forces = { 4 = 20.0 }\njoint_moments = { 6 = 3.0 }\n"
        "centre_moments = { 1 = -2.0 }\n")
    out["mixed_rigid_modules"] = (mixed, "rigid-modules", "derived")
    out["mixed_beams_derived"] = (mixed, "beams", "derived")
    half = TABLE1_SI.format(EI=200.0, gap=0.02).replace("modules = 9", "modules = 5\n"
                                                        "symmetric_half = true") + hr + \
        "[loads]\ncentre_forces = { 5 = 150.0, 2 = 20.0 }\nuniform = { 3 = 40.0 }\n"
    out["half_hinged_rigid_rigid_modules"] = (half, "rigid-modules", "derived")
    return out


def main() -> None:
    HERE.mkdir(exist_ok=True)
    for name, (body, form, coef) in cases().items():
        _solve(name, body, form, coef)
        print(f"wrote {name}.toml / .json")


if __name__ == "__main__":
    main()
