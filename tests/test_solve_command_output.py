"""What ``pontoon solve`` prints when it succeeds, line by line (pontoon/commands/solve.py: run and
_checks; its module docstring): the validity warnings on stderr, one ``pontoon solve: `` line
each and the same texts in the result's notes (a PONT.DAT's also says which checks it could not
make); on stdout the summary, then the check lines in their order (equilibrium, the joint
conditions, the end state), then one ``wrote FILE (what)`` line per file in the order of the
options; exit 0.  Before these the tests read single lines of it by substring."""
from __future__ import annotations

import json
from pathlib import Path

import pytest

from pontoon.cli import main

ROOT = Path(__file__).resolve().parents[1]
TABLE1 = ROOT / "golden" / "reference" / "cases" / "table1_hinged_rigid.toml"


def _run(capsys, argv) -> tuple[int, list[str], list[str]]:
    rc = main(["solve", *map(str, argv)])
    out, err = capsys.readouterr()
    return rc, out.splitlines(), err.splitlines()


def test_a_rigid_solve_prints_its_summary_its_three_checks_and_what_it_wrote(tmp_path, capsys):
    pytest.importorskip("matplotlib")
    js, rep, png = tmp_path / "r.json", tmp_path / "r.txt", tmp_path / "r.png"
    rc, out, err = _run(capsys, [TABLE1, "--plot", png, "--check", "--report", rep, "--json", js])
    assert (rc, err) == (0, [])
    from pontoon.io.summary import summary
    from pontoon.io.inputs import load_case
    from pontoon.solver import solve
    structure, _ = load_case(TABLE1)
    text = summary(structure, solve(structure, "rigid-modules"), "physical").splitlines()
    assert out[:len(text)] == text
    checks, wrote = out[len(text):len(text) + 3], out[len(text) + 3:]
    assert checks[0].startswith("check vertical equilibrium: ") and checks[0].count(" ok; ") == 1
    assert checks[1].startswith("check joint conditions: ") and " ok; " in checks[1]
    assert checks[2].startswith("check end state against the independent QP: passed")
    assert "end-state check" not in checks[2]
    # the order of the options: json, report, plot (solve.py: _check_outputs)
    assert wrote == [f"wrote {js} (json)", f"wrote {rep} (report)", f"wrote {png} (plot)"]
    assert js.exists() and rep.exists() and png.exists()


def test_pontoon_s_rules_check_two_things_and_say_which_two_they_do_not(tmp_path, capsys):
    """Beams with PONTOON's rules: equilibrium only; the joint conditions are not checked (its
    joints lock on chord rotations) and no QP applies to beams: both say so, in this order."""
    from test_pontoon_cli import APPENDIX_H_DAT
    dat = tmp_path / "PONT.DAT"
    dat.write_text(APPENDIX_H_DAT)
    js = tmp_path / "r.json"
    rc, out, err = _run(capsys, ["--pont-dat", dat, "--rules", "pontoon", "--check", "--json", js])
    assert rc == 0
    i = next(k for k, line in enumerate(out) if line.startswith("check "))
    assert out[i].startswith("check vertical equilibrium: ") and " ok; " in out[i]
    assert out[i + 1:] == [
        "check joint conditions: not checked (PONTOON's rules lock on chord rotations, so its "
        "joints need not sit at their stops)",
        "check end state against the QP: not applicable (beams: the element shapes change with "
        "the joint states, so no fixed energy is minimised)",
        f"wrote {js} (json)"]
    from pontoon.checks.validity import NO_DEPTHS_NOTE
    notes = json.loads(js.read_text())["notes"]
    assert notes[-1] == NO_DEPTHS_NOTE and err == []     # the depth note last; no warning


def test_each_validity_warning_is_one_stderr_line_and_a_note(tmp_path, capsys):
    """Five hinged modules, 20 kN on the centre one (tests/test_solve_command.py: three kinds of
    warning): stderr holds exactly the warnings, each once, as the notes hold them (after the
    solver's own notes, which are not warnings); a case file gives depths, so no note says the
    depth checks were not made."""
    case = tmp_path / "case.toml"
    case.write_text('[water]\ndensity = 1000.0\ng = 9.81\n[module]\nlength = 2.0\nbreadth = 1.0\n'
                    'height = 0.5\ndraft = 0.2\n[structure]\nmodules = 5\n[connection]\n'
                    'kind = "hinged"\n[loads]\ncentre_forces = { 3 = 20000.0 }\n')
    js = tmp_path / "r.json"
    rc, out, err = _run(capsys, [case, "--json", js])
    notes = json.loads(js.read_text())["notes"]
    from pontoon.checks.validity import NO_DEPTHS_NOTE
    warnings = [n for n in notes if n.startswith("warning: ")]
    assert rc == 0 and len(warnings) == 3 and NO_DEPTHS_NOTE not in notes
    assert notes[-3:] == warnings                       # after the solver's own notes
    assert err == [f"pontoon solve: {n}" for n in warnings]
    assert out[-1] == f"wrote {js} (json)"
