"""`pontoon solve` on wrong input: one line on stderr naming the field, the value and the rule,
exit status 2, no traceback, and no output file written, not even in part (DESIGN.md, "Input that
is wrong").  The inputs are small hand-made variations of golden/reference/case-format.toml,
of the Appendix H PONT.DAT (tests/test_pontoon_cli.py) and of the Table 1 Fortran files
(legacy/cases/table1); each variation breaks one rule."""
import os
import subprocess
import sys
import tempfile
from pathlib import Path

import pytest

from pontoon.cli import main

ROOT = Path(__file__).resolve().parents[1]
T1 = ROOT / "legacy" / "cases" / "table1"
PARAMS = (T1 / "T1PARAM").read_text()

CASE = """[water]
density = 1000.0
g = 9.81

[module]
length = 0.6
breadth = 0.28
height = 0.2
draft = 0.03

[structure]
modules = 3

[connection]
kind = "hinged-rigid"
lock_positive = 0.01
lock_negative = 0.01

[loads]
centre_forces = { 2 = 100.0 }
"""

# the Appendix H PONT.DAT as PONTINPUT1 writes it
from test_pontoon_cli import APPENDIX_H_DAT as DAT  # noqa: E402


def _solve(argv, capsys) -> tuple[int, str]:
    """Exit status and stderr of ``pontoon solve ARGV``; no traceback may appear."""
    rc = main(["solve", *map(str, argv)])
    err = capsys.readouterr().err
    assert "Traceback" not in err
    return rc, err


def _edit(text: str, old: str, new: str) -> str:
    assert old in text, old
    return text.replace(old, new, 1)


def _case(tmp_path, text: str) -> Path:
    path = tmp_path / "case.toml"
    path.write_text(text)
    return path


def test_the_unbroken_inputs_solve(tmp_path, capsys):
    """The bases of the variations below are valid: each failure is the edit's doing."""
    assert _solve([_case(tmp_path, CASE)], capsys)[0] == 0
    (tmp_path / "PONT.DAT").write_text(DAT)
    assert _solve(["--pont-dat", tmp_path / "PONT.DAT"], capsys)[0] == 0
    assert _solve(["--fortran", T1 / "T1PARAM", T1 / "T1LOAD", "--pontoons", 9,
                   "--connection", "elastic", "--ke", 100], capsys)[0] == 0


# --- the TOML case file -----------------------------------------------------------------------

CASE_ERRORS = [
    ("unknown key", ("draft = 0.03", "draft = 0.03\ncolour = 3"),
     "module.colour = 3", "is not a known key; known: ['EI', 'breadth', 'draft', 'height', 'length', 'mass']"),
    ("string for a length", ("length = 0.6", 'length = "0.6"'),
     "module.length = '0.6'", "must be a real number"),
    ("boolean for a length", ("length = 0.6", "length = true"),
     "module.length = True", "must be a real number"),
    ("negative length", ("length = 0.6", "length = -0.6"), "module.length = -0.6", "must be positive"),
    ("zero breadth", ("breadth = 0.28", "breadth = 0.0"), "module.breadth = 0.0", "must be positive"),
    ("draft above height", ("draft = 0.03", "draft = 0.3"),
     "module.draft = 0.3", "must not exceed module.height = 0.2"),
    ("NaN draft", ("draft = 0.03", "draft = nan"), "module.draft = nan", "must be finite (not NaN or infinity)"),
    ("infinite length", ("length = 0.6", "length = inf"), "module.length = inf", "must be finite (not NaN or infinity)"),
    ("NaN load", ("{ 2 = 100.0 }", "{ 2 = nan }"), "loads.centre_forces[2] = nan", "must be finite (not NaN or infinity)"),
    ("infinite load in a list", ("{ 2 = 100.0 }", "[0.0, -inf, 0.0]"),
     "loads.centre_forces[2] = -inf", "must be finite (not NaN or infinity)"),
    ("boolean load", ("{ 2 = 100.0 }", "[0.0, true, 0.0]"),
     "loads.centre_forces[2] = True", "must be a real number"),
    # eq 3.5: GM_L = d/2 + L^2/(12 d) - D/2 = 0.015 + 0.01/0.36 - 0.1 = -0.0572222
    ("negative metacentric height", ("length = 0.6", "length = 0.1"), "module.height = 0.2",
     "gives a metacentric height GM_L = -0.0572222 that is not positive (the module is unstable in pitch)"),
    ("lock angle 0", ("lock_positive = 0.01", "lock_positive = 0.0"),
     "connection.lock_positive = 0.0", "must be a positive magnitude (the lock angle)"),
    ("negative lock angle", ("lock_negative = 0.01", "lock_negative = -0.01"),
     "connection.lock_negative = -0.01", "must be a positive magnitude (the lock angle)"),
    ("NaN lock angle", ("lock_positive = 0.01", "lock_positive = nan"),
     "connection.lock_positive = nan", "must be finite (not NaN or infinity)"),
    ("load on module 4 of 3", ("{ 2 = 100.0 }", "{ 4 = 100.0 }"),
     "loads.centre_forces[4] = 100.0", "module 4 does not exist (there are 3)"),
    ("load on module 0", ("{ 2 = 100.0 }", "{ 0 = 100.0 }"),
     "loads.centre_forces[0] = 100.0", "module 0 does not exist (there are 3)"),
    ("load list one short", ("{ 2 = 100.0 }", "[0.0, 100.0]"),
     "loads.centre_forces = [0.0, 100.0]", "must list 3 values"),
    ("joint load list of module length", ("centre_forces = { 2 = 100.0 }",
                                          "joint_forces = [0.0, 100.0, 0.0]"),
     "loads.joint_forces = [0.0, 100.0, 0.0]", "must list 4 values"),
    ("elastic joint without stiffness",
     ('kind = "hinged-rigid"\nlock_positive = 0.01\nlock_negative = 0.01', 'kind = "elastic"'),
     "connection.stiffness = (missing)", "is required for kind = 'elastic'"),
    ("negative stiffness",
     ('kind = "hinged-rigid"\nlock_positive = 0.01\nlock_negative = 0.01',
      'kind = "elastic"\nstiffness = -5.0'), "connection.stiffness = -5.0", "must not be negative"),
    ("stiffness on a hinged-rigid joint", ("lock_negative = 0.01", "lock_negative = 0.01\nstiffness = 50.0"),
     "connection.stiffness = 50.0", "applies only to kind = 'elastic' (this joint is 'hinged-rigid')"),
    ("lock angle on an elastic joint",
     ('kind = "hinged-rigid"\nlock_positive = 0.01', 'kind = "elastic"\nstiffness = 5.0\nlock_positive = 0.01'),
     "connection.lock_positive = 0.01", "applies only to kind = 'hinged-rigid' (this joint is 'elastic')"),
    ("unknown connection kind", ('kind = "hinged-rigid"', 'kind = "welded"'),
     "connection.kind = 'welded'", "must be one of ['elastic', 'hinged', 'hinged-rigid', 'rigid']"),
    ("zero modules", ("modules = 3", "modules = 0"), "structure.modules = 0",
     "must be a positive integer (the number of copies of [module])"),
    ("fractional modules", ("modules = 3", "modules = 2.5"), "structure.modules = 2.5",
     "must be a positive integer (the number of copies of [module])"),
    ("boolean modules", ("modules = 3", "modules = true"), "structure.modules = True",
     "must be a positive integer (the number of copies of [module])"),
    ("symmetric_half as a string", ("modules = 3", 'modules = 3\nsymmetric_half = "no"'),
     "structure.symmetric_half = 'no'", "must be true or false"),
    ("negative gap", ("modules = 3", "modules = 3\ngap = -0.01"), "structure.gap = -0.01",
     "must not be negative"),
    ("zero water density", ("density = 1000.0", "density = 0.0"), "water.density = 0.0",
     "must be positive"),
    ("weight density beyond the range of inputs", ("density = 1000.0\ng = 9.81", "density = 1e300\ng = 1e300"),
     "water.density = 1e+300", "must be 0 or between 1e-30 and 1e+30 in magnitude (pontoon computes in double precision: see pontoon/model/limits.py)"),
    ("weight density overflows", ("density = 1000.0\ng = 9.81", "density = 1e30\ng = 1e30"),
     "water.density*water.g = 1.0000000000000001e+60", "must lie between 1e-30 and 1e+30, as every input does (the weight density; pontoon/model/limits.py)"),
    ("interior joint index out of range", ("[loads]", "[[joints]]\nindex = 4\nkind = \"rigid\"\n\n[loads]"),
     "joints[1].index = 4", "must be an interior joint 2..3"),
    ("joint given twice", ("[loads]", "[[joints]]\nindex = 2\nkind = \"rigid\"\n\n"
                                      "[[joints]]\nindex = 2\nkind = \"hinged\"\n\n[loads]"),
     "joints[2].index = 2", "is given twice (also joints[1])"),
    ("[module] and [[modules]] together", ("[structure]", "[[modules]]\nlength = 1.0\n\n[structure]"),
     "case.module = {'length': 0.6, 'breadth': 0.28, 'height': 0.2, 'draft': 0.03}", "give either a [module] table or a [[modules]] list, not both"),
    ("loads not a table", ("[loads]\ncentre_forces = { 2 = 100.0 }\n", ""), None, None),
    ("unknown formulation", ("[loads]", '[solve]\nformulation = "fem"\n\n[loads]'),
     "solve.formulation = 'fem'", "must be one of ['rigid-modules', 'beams']"),
]


@pytest.mark.parametrize("edit,field,rule", [c[1:] for c in CASE_ERRORS if c[2]],
                         ids=[c[0] for c in CASE_ERRORS if c[2]])
def test_wrong_case_file_names_field_value_and_rule(tmp_path, capsys, edit, field, rule):
    out = tmp_path / "never.json"
    rc, err = _solve([_case(tmp_path, _edit(CASE, *edit)), "--json", out], capsys)
    assert rc == 2
    assert err == f"pontoon solve: error: {field}: {rule}\n"      # the whole line, nothing else
    assert not out.exists()


def test_a_long_value_is_shortened_in_the_message(tmp_path, capsys):
    text = _edit(CASE, "{ 2 = 100.0 }", "[" + ", ".join(["1.5"] * 500) + "]")
    rc, err = _solve([_case(tmp_path, text)], capsys)
    assert rc == 2 and "loads.centre_forces = [1.5, 1.5" in err and "... (500 items): must list 3 values" in err
    assert len(err) < 250


@pytest.mark.parametrize("load,field", [
    ("joint_forces = { 4 = 10.0 }", "loads.joint_forces[4] = 10.0"),
    ("joint_moments = { 4 = 1.0 }", "loads.joint_moments[4] = 1.0"),
    ("centre_moments = { 3 = 1.0 }", "loads.centre_moments[3] = 1.0"),
], ids=["joint force", "joint moment", "centre moment on the axis module"])
def test_symmetric_half_loaded_beyond_its_axis(tmp_path, capsys, load, field):
    text = _edit(_edit(CASE, "modules = 3", "modules = 3\nsymmetric_half = true"),
                 "centre_forces = { 2 = 100.0 }", f"centre_forces = {{ 2 = 100.0 }}\n{load}")
    rc, err = _solve([_case(tmp_path, text)], capsys)
    assert rc == 2 and field in err and "must be 0 in a symmetric half" in err
    assert _solve([_case(tmp_path, _edit(text, load, ""))], capsys)[0] == 0


def test_loads_given_as_a_number_not_a_table(tmp_path, capsys):
    rc, err = _solve([_case(tmp_path, "loads = 3\n" + CASE.split("[loads]")[0])], capsys)
    assert rc == 2 and "loads = 3: must be a table" in err


@pytest.mark.parametrize("value", ["3", "[]"])
def test_modules_not_a_list_of_tables(tmp_path, capsys, value):
    rc, err = _solve([_case(tmp_path, f"modules = {value}\n")], capsys)
    assert rc == 2 and f"modules = {value}: must be a non-empty list of tables" in err


def test_structure_modules_disagrees_with_the_modules_list(tmp_path, capsys):
    text = _edit(CASE, "[module]", "[[modules]]")
    assert _solve([_case(tmp_path, text)], capsys)[0] == 2      # modules = 3, one table
    assert "structure.modules = 3: must equal the number of [[modules]] tables 1" in \
        _solve([_case(tmp_path, text)], capsys)[1]
    one = _edit(_edit(text, "modules = 3", "modules = 1"), "{ 2 = 100.0 }", "{ 1 = 100.0 }")
    assert _solve([_case(tmp_path, one)], capsys)[0] == 0


def test_empty_case_file(tmp_path, capsys):
    rc, err = _solve([_case(tmp_path, "")], capsys)
    assert rc == 2 and "case.module = None" in err and "[module] table or [[modules]] list" in err


def test_toml_syntax_error_gives_the_line(tmp_path, capsys):
    rc, err = _solve([_case(tmp_path, _edit(CASE, "breadth = 0.28", "breadth = = 0.28"))], capsys)
    assert rc == 2 and "case file = " in err and "is not valid TOML" in err
    assert "line 7" in err


def test_case_file_not_utf8(tmp_path, capsys):
    path = tmp_path / "case.toml"
    path.write_bytes(b"\xff\xfe[module]\n")
    rc, err = _solve([path], capsys)
    assert rc == 2 and "case file = " in err and "is not utf-8 text" in err


def test_missing_case_file(tmp_path, capsys):
    rc, err = _solve([tmp_path / "nowhere.toml"], capsys)
    assert rc == 2 and f"case file = '{tmp_path / 'nowhere.toml'}': does not exist" in err


def test_directory_given_as_case_file(tmp_path, capsys):
    rc, err = _solve([tmp_path], capsys)
    assert rc == 2 and f"case file = '{tmp_path}': is a directory, not a file" in err


# --- PONTOON's PONT.DAT -----------------------------------------------------------------------

DAT_LINES = DAT.splitlines(keepends=True)
DAT_ERRORS = [
    ("empty", "", "PONT.DAT after line 0 (M0) = 'end of file'", "is missing"),
    ("ends before M3", "".join(DAT_LINES[:5]), "PONT.DAT after line 5 (M3) = 'end of file'", "is missing"),
    ("ends before the load codes", "".join(DAT_LINES[:10]), "PONT.DAT after line 10 (M6 M7 M8 M9 M10) = 'end of file'", "is missing"),
    ("ends inside the loads", "".join(DAT_LINES[:15]), "PONT.DAT after line 15 (P(4)) = 'end of file'",
     "is missing"),
    ("E not a number", _edit(DAT, " 21000000000", " abc"), "PONT.DAT line 3 (E) = ' abc  ; Modulus of Elasticity'",
     "must start with a number"),
    ("a load code not a number", _edit(DAT, " 1             0             0", " 1  x  0"),
     "PONT.DAT line 11 (M7) = 'x'", "must be a real number, 0 or 1 (a load code)"),
    ("a load code 2", _edit(DAT, " 1             0             0             0             1",
                            " 1  2  0  0  1"), "PONT.DAT line 11 (M7) = '2'",
     "must be 0 or 1 (a load code: PONTINPUT1 lines 72-83 set it to 1 or leave it 0)"),
    ("four load codes", _edit(DAT, " 1             0             0             0             1",
                              " 1 0 0 0"), "PONT.DAT line 11 (M6 M7 M8 M9 M10) = ' 1 0 0 0'",
     "must hold the five load codes M6 M7 M8 M9 M10"),
    ("N = 0", _edit(DAT, " 9            ; Number", " 0            ; Number"),
     "PONT.DAT line 2 (N) = 0", "must be at least 2 joints (one member)"),
    ("N = 1", _edit(DAT, " 9            ; Number", " 1            ; Number"),
     "PONT.DAT line 2 (N) = 1", "must be at least 2 joints (one member)"),
    ("N = 2.5", _edit(DAT, " 9            ; Number", " 2.5          ; Number"),
     "PONT.DAT line 2 (N) = 2.5", "must be a whole number"),
    ("structure type 4", _edit(DAT, " 1            ; Structure", " 4            ; Structure"),
     "PONT.DAT line 1 (M0) = 4", "must be 1 (symmetric), 2 (any) or 3 (continuous)"),
    ("member length 0", _edit(DAT, " 12           ; Member", " 0            ; Member"),
     "PONT.DAT line 10 (L) = 0.0", "member length must be positive"),
    ("E = 0", _edit(DAT, " 21000000000", " 0"), "PONT.DAT lines 3, 5 (E, I) = 0.0",
     "E*I must be positive, between 1e-30 and 1e+30 as every input (pontoon/model/limits.py)"),
    ("E overflows", _edit(DAT, " 21000000000", " 1E400"), "PONT.DAT line 3 (E) = '1E400'",
     "must be a finite number (it overflows double precision)"),
    ("E*I beyond the range", _edit(DAT, " 21000000000", " 1E30"),
     "PONT.DAT lines 3, 5 (E, I) = 3.2000000000000003e+30", "E*I must be positive, between 1e-30 and 1e+30 as every input (pontoon/model/limits.py)"),
    ("K = 0", _edit(DAT, " 12000\n .01", " 0\n .01"), "PONT.DAT line 7 (K) = 0.0",
     "foundation modulus must be positive"),
    ("lock angle 0", _edit(DAT, " .01          ; Positive", " 0            ; Positive"),
     "PONT.DAT line 8 (T1) = 0.0", "lock angle must be positive"),
]


@pytest.mark.parametrize("text,field,rule", [c[1:] for c in DAT_ERRORS],
                         ids=[c[0] for c in DAT_ERRORS])
def test_wrong_pont_dat_names_field_value_and_rule(tmp_path, capsys, text, field, rule):
    dat = tmp_path / "PONT.DAT"
    dat.write_text(text, encoding="latin-1")
    out = tmp_path / "never.txt"
    rc, err = _solve(["--pont-dat", dat, "--report", out], capsys)
    assert rc == 2 and err == f"pontoon solve: error: {field}: {rule}\n"
    assert not out.exists()


def test_pont_dat_ends_at_ctrl_z(tmp_path, capsys):
    """GW-BASIC stops at the Ctrl-Z that PONTINPUT1 writes last: a value missing before it is
    missing, not the text 'Ctrl-Z'."""
    dat = tmp_path / "PONT.DAT"
    dat.write_text("".join(DAT_LINES[:-1]) + "\x1a", encoding="latin-1")
    rc, err = _solve(["--pont-dat", dat], capsys)
    assert rc == 2 and "PONT.DAT after line 19 (P(8)) = 'end of file': is missing" in err
    dat.write_text(DAT + "\x1a", encoding="latin-1")
    assert _solve(["--pont-dat", dat], capsys)[0] == 0


def test_case_file_with_a_byte_order_mark_reads(tmp_path, capsys):
    path = tmp_path / "case.toml"
    path.write_text("\ufeff" + CASE, encoding="utf-8")
    assert _solve([path], capsys)[0] == 0


def test_missing_and_directory_pont_dat(tmp_path, capsys):
    rc, err = _solve(["--pont-dat", tmp_path / "PONT.DAT"], capsys)
    assert rc == 2 and "PONT.DAT = " in err and "does not exist" in err
    rc, err = _solve(["--pont-dat", tmp_path], capsys)
    assert rc == 2 and "PONT.DAT = " in err and "is a directory, not a file" in err


# --- the Fortran programs' parameter and load files -------------------------------------------

def _fortran(tmp_path, capsys, params=PARAMS, loads=None, extra=("--pontoons", 9,
                                                                   "--connection", "hinged")):
    (tmp_path / "P").write_text(params)
    lpath = T1 / "T1LOAD" if loads is None else tmp_path / "F"
    if loads is not None:
        lpath.write_text(loads)
    return _solve(["--fortran", tmp_path / "P", lpath, *extra], capsys)


FORTRAN_ERRORS = [
    ("nine parameters", dict(params="\n".join(PARAMS.split()[:9])), "PARAMS = 9",
     "must hold exactly the 10 values ['L', 'B', 'D', 'T', 'D1', 'D2', 'L1', 'H', 'G', 'RO'], one a line"),
    ("eleven parameters", dict(params=PARAMS + "5.0\n"), "PARAMS = 11", "must hold exactly the 10 values ['L', 'B', 'D', 'T', 'D1', 'D2', 'L1', 'H', 'G', 'RO'], one a line"),
    ("two values on a line", dict(params=_edit(PARAMS, "0.6\n0.28\n", "0.6 0.28\n")),
     "PARAMS line 1 = '0.6 0.28'", "must hold one value (the Fortran programs READ one value a line and skip the rest)"),
    ("two loads on a line", dict(loads="0 0\n" * 9), "LOADS line 1 = '0 0'", "must hold one value (the Fortran programs READ one value a line and skip the rest)"),
    ("breadth not a number", dict(params=_edit(PARAMS, "0.28", "abc")), "PARAMS B = 'abc'",
     "must be a real number (digits 0-9, an optional point and exponent)"),
    ("breadth NaN", dict(params=_edit(PARAMS, "0.28", "NaN")), "PARAMS B = 'NaN'", "must be finite (not NaN or infinity)"),
    ("zero length", dict(params=_edit(PARAMS, "0.6\n", "0.0\n")), "PARAMS L = 0.0", "must be positive"),
    ("draft above height", dict(params=_edit(PARAMS, "0.03", "0.3")), "PARAMS T = 0.3",
     "must not exceed module.height = 0.2"),
    ("negative gap", dict(params=_edit(PARAMS, "\n0.01\n", "\n-0.01\n")), "PARAMS L1 = -0.01",
     "must not be negative"),
    ("H = 0 with locks", dict(params=_edit(PARAMS, "0.01\n0.2\n", "0.01\n0\n"),
                              extra=("--pontoons", 9, "--connection", "hinged-rigid")),
     "PARAMS H = 0.0", "must be positive"),
    ("D1 below D2", dict(params=_edit(PARAMS, "0.0061765", "0.004"),
                         extra=("--pontoons", 9, "--connection", "hinged-rigid")),
     "PARAMS D1, D2, H = (0.004, 0.005, 0.2)", "must give a positive lock angle 2*(D1-D2)/H"),
    ("load file one short", dict(loads="0\n" * 17), "LOADS = 17",
     "must hold 2*NP = 18 values for --pontoons 9 (force and moment per pontoon)"),
    ("load file for 9 with --pontoons 8", dict(extra=("--pontoons", 8, "--connection", "hinged")),
     "LOADS = 18", "must hold 2*NP = 16 values for --pontoons 8 (force and moment per pontoon)"),
    ("a load not a number", dict(loads="0\n" * 8 + "15kg\n" + "0\n" * 9), "LOADS F(9) = '15kg'",
     "must be a real number (digits 0-9, an optional point and exponent)"),
    ("--pontoons 0", dict(extra=("--pontoons", 0, "--connection", "hinged")), "--pontoons = 0",
     "must be a positive integer"),
    ("--pontoons -3", dict(extra=("--pontoons", -3, "--connection", "hinged")), "--pontoons = -3",
     "must be a positive integer"),
    ("elastic without --ke", dict(extra=("--pontoons", 9, "--connection", "elastic")),
     "--ke = None", "is required with --connection elastic"),
    ("elastic with a negative --ke", dict(extra=("--pontoons", 9, "--connection", "elastic",
                                                 "--ke", -1)), "--ke = -1.0", "must not be negative"),
    ("--ke without elastic", dict(extra=("--pontoons", 9, "--connection", "rigid", "--ke", 5)),
     "--ke = 5.0", "applies only to --connection elastic"),
    ("without --pontoons", dict(extra=("--connection", "hinged")), "--fortran = ",
     "needs --pontoons N and --connection"),
    ("without --connection", dict(extra=("--pontoons", 9)), "--fortran = ",
     "needs --pontoons N and --connection"),
    ("negative --ei for beams", dict(extra=("--pontoons", 9, "--connection", "hinged",
                                            "--formulation", "beams", "--ei", -2)),
     "--ei = -2.0", "must be positive"),
    ("beams without --ei", dict(extra=("--pontoons", 9, "--connection", "hinged",
                                       "--formulation", "beams")),
     "structure.modules[1].EI = None", "is required by the beam formulation"),
]


@pytest.mark.parametrize("kw,field,rule", [c[1:] for c in FORTRAN_ERRORS],
                         ids=[c[0] for c in FORTRAN_ERRORS])
def test_wrong_fortran_input_names_field_value_and_rule(tmp_path, capsys, monkeypatch, kw, field,
                                                        rule):
    if field.endswith(" = "):        # the value is the two file names: given short, relative
        monkeypatch.chdir(tmp_path)
        Path("P").write_text(kw.get("params", PARAMS))
        Path("L").write_text((T1 / "T1LOAD").read_text())
        rc, err = _solve(["--fortran", "P", "L", *kw["extra"]], capsys)
        field += "['P', 'L']"
    else:
        rc, err = _fortran(tmp_path, capsys, **kw)
    assert rc == 2 and err == f"pontoon solve: error: {field}: {rule}\n"


def test_missing_fortran_file(tmp_path, capsys):
    rc, err = _solve(["--fortran", tmp_path / "P", T1 / "T1LOAD", "--pontoons", 9,
                      "--connection", "hinged"], capsys)
    assert rc == 2 and f"PARAMS = '{tmp_path / 'P'}': does not exist" in err


@pytest.mark.parametrize("argv,what", [
    (["--pontoons", "1.5"], "--pontoons = '1.5': must be a whole number"),
    (["--pontoons", "9", "--connection", "welded"], "--connection = 'welded': must be one of"),
], ids=["--pontoons 1.5", "--connection welded"])
def test_option_values_argparse_rejects(capsys, argv, what):
    with pytest.raises(SystemExit) as exc:
        main(["solve", "--fortran", str(T1 / "T1PARAM"), str(T1 / "T1LOAD"), *argv])
    assert exc.value.code == 2
    err = capsys.readouterr().err
    assert what in err and "Traceback" not in err


# --- conflicting options ----------------------------------------------------------------------

def test_case_and_pont_dat_together(tmp_path, capsys):
    (tmp_path / "PONT.DAT").write_text(DAT)
    rc, err = _solve([_case(tmp_path, CASE), "--pont-dat", tmp_path / "PONT.DAT"], capsys)
    assert rc == 2 and "input = [" in err
    assert "give exactly one of CASE, --pont-dat FILE or --fortran PARAMS LOADS" in err


def test_case_and_fortran_together(tmp_path, capsys):
    rc, err = _solve([_case(tmp_path, CASE), "--fortran", T1 / "T1PARAM", T1 / "T1LOAD",
                      "--pontoons", 9, "--connection", "hinged"], capsys)
    assert rc == 2 and "give exactly one of CASE, --pont-dat FILE or --fortran PARAMS LOADS" in err


def test_no_input_at_all(capsys):
    rc, err = _solve([], capsys)
    assert rc == 2 and "input = []" in err and "give exactly one of" in err


@pytest.mark.parametrize("option,value", [("--pontoons", "3"), ("--connection", "rigid"),
                                          ("--ke", "5"), ("--ei", "1e4")])
def test_fortran_options_without_fortran(tmp_path, capsys, option, value):
    rc, err = _solve([_case(tmp_path, CASE), option, value], capsys)
    shown = {"--pontoons": "3", "--connection": "'rigid'", "--ke": "5.0", "--ei": "10000.0"}[option]
    assert rc == 2
    assert err == f"pontoon solve: error: {option} = {shown}: applies only to --fortran PARAMS LOADS\n"


def test_pontoon_rules_with_rigid_modules(tmp_path, capsys):
    """The command's own refusal, before the solver's (which names ``rules``, not the option)."""
    rc, err = _solve([_case(tmp_path, CASE), "--rules", "pontoon"], capsys)
    assert rc == 2 and err == ("pontoon solve: error: --rules = 'pontoon': applies to the beam "
                               "formulation only (PONTOON's rules act on beam elements)\n")


# --- output files: whole or not at all --------------------------------------------------------

def _leftovers(folder: Path) -> list[str]:
    return sorted(p.name for p in folder.iterdir()) if folder.is_dir() else []


def test_json_into_missing_folder_writes_neither_file(tmp_path, capsys):
    case = _case(tmp_path, CASE)
    report = tmp_path / "r.txt"
    rc, err = _solve([case, "--report", report, "--json", tmp_path / "nope" / "r.json"], capsys)
    assert rc == 2 and "--json = " in err and "must be in an existing folder" in err
    assert _leftovers(tmp_path) == ["case.toml"]


def test_report_below_a_file_writes_neither_file(tmp_path, capsys):
    case = _case(tmp_path, CASE)
    rc, err = _solve([case, "--json", tmp_path / "r.json", "--report", case / "r.txt"], capsys)
    assert rc == 2 and "--report = " in err and "must be in an existing folder" in err
    assert _leftovers(tmp_path) == ["case.toml"]


def test_output_that_is_a_folder(tmp_path, capsys):
    (tmp_path / "out").mkdir()
    rc, err = _solve([_case(tmp_path, CASE), "--json", tmp_path / "out"], capsys)
    assert rc == 2 and "--json = " in err and "is a directory, not a file" in err
    assert _leftovers(tmp_path / "out") == []


@pytest.mark.parametrize("name", ["", "sub/", "sub/.."])
def test_output_that_names_no_file(tmp_path, capsys, name):
    (tmp_path / "sub").mkdir()
    rc, err = _solve([_case(tmp_path, CASE), "--json", name], capsys)
    assert rc == 2 and f"--json = '{name}': must name a file" in err
    assert _leftovers(tmp_path) == ["case.toml", "sub"] and _leftovers(tmp_path / "sub") == []


def test_written_files_have_the_usual_permissions(tmp_path, capsys, monkeypatch):
    """Written through a temporary file, but not with its mode 0600: 0666 less the umask."""
    monkeypatch.chdir(tmp_path)
    umask = os.umask(0o022)
    try:
        rc, _ = _solve([_case(tmp_path, CASE), "--json", "r.json", "--report", "r.txt"], capsys)
    finally:
        os.umask(umask)
    assert rc == 0 and _leftovers(tmp_path) == ["case.toml", "r.json", "r.txt"]
    assert {(tmp_path / f).stat().st_mode & 0o777 for f in ("r.json", "r.txt")} == {0o644}


def test_json_and_report_to_the_same_file(tmp_path, capsys):
    out = tmp_path / "r.out"
    rc, err = _solve([_case(tmp_path, CASE), "--json", out, "--report", out], capsys)
    assert rc == 2 and "--report = " in err and "must differ from --json" in err
    assert not out.exists()


def test_output_onto_the_input_file(tmp_path, capsys):
    case = _case(tmp_path, CASE)
    rc, err = _solve([case, "--json", case], capsys)
    assert rc == 2 and "--json = " in err and "must not be an input file" in err
    assert case.read_text() == CASE


@pytest.mark.skipif(os.name != "posix" or os.geteuid() == 0,
                    reason="needs POSIX permissions that bind (not root)")
def test_report_into_read_only_folder_writes_neither_file(tmp_path, capsys):
    locked = tmp_path / "locked"
    locked.mkdir()
    locked.chmod(0o500)
    try:
        rc, err = _solve([_case(tmp_path, CASE), "--json", tmp_path / "r.json",
                          "--report", locked / "r.txt"], capsys)
    finally:
        locked.chmod(0o700)
    assert rc == 2 and "--report = " in err and "must be in a writable folder" in err
    assert _leftovers(tmp_path) == ["case.toml", "locked"] and _leftovers(locked) == []


def test_failure_while_writing_the_second_file_leaves_neither(tmp_path, capsys, monkeypatch):
    """The second file cannot be created (as on a full disk, or a folder that a root user still
    cannot write): the first, already written in full to its temporary file, is not put in place
    either, and no temporary file is left behind."""
    real = tempfile.mkstemp
    calls = []

    def mkstemp(*args, **kwargs):
        calls.append(kwargs.get("prefix"))
        if len(calls) == 2:
            raise PermissionError(13, "Permission denied", str(tmp_path / "r.txt"))
        return real(*args, **kwargs)

    monkeypatch.setattr(tempfile, "mkstemp", mkstemp)
    rc, err = _solve([_case(tmp_path, CASE), "--json", tmp_path / "r.json",
                      "--report", tmp_path / "r.txt"], capsys)
    assert len(calls) == 2
    assert rc == 2 and "Permission denied" in err and "nothing was written" in err
    assert _leftovers(tmp_path) == ["case.toml"]


def test_failed_input_leaves_an_existing_output_untouched(tmp_path, capsys):
    out = tmp_path / "r.json"
    out.write_text("earlier results\n")
    rc, _ = _solve([_case(tmp_path, _edit(CASE, "length = 0.6", "length = -0.6")), "--json", out],
                   capsys)
    assert rc == 2 and out.read_text() == "earlier results\n"


def test_unexpected_failure_is_one_line_and_writes_nothing(tmp_path, capsys, monkeypatch):
    """A bug below the command line (here: the report raises) gives one line and status 3, not a
    traceback, and leaves no output (the JSON, though ready, is not written)."""
    import pontoon.io.report

    def broken(*args, **kwargs):
        raise KeyError("simulated bug")

    monkeypatch.setattr(pontoon.io.report, "report", broken)
    monkeypatch.delenv("PONTOON_TRACEBACK", raising=False)
    rc, err = _solve([_case(tmp_path, CASE), "--json", tmp_path / "r.json",
                      "--report", tmp_path / "r.txt"], capsys)
    assert rc == 3 and "internal error: KeyError" in err and "simulated bug" in err
    assert _leftovers(tmp_path) == ["case.toml"]


# --- systems with no unique answer ------------------------------------------------------------

@pytest.mark.parametrize("edit,field", [
    # rho g = 1e-320 passed as positive, and the pitch stiffness rho g L b d GM_L (eq 3.4) was a
    # denormal that made the solve overflow; now the input is refused as out of range
    (("density = 1000.0\ng = 9.81", "density = 1e-320\ng = 1.0"), "water.density = 1e-320"),
    # a rotational spring of 5e-324 (the smallest double): its compliance 1/k was infinite
    (('kind = "hinged-rigid"\nlock_positive = 0.01\nlock_negative = 0.01',
      'kind = "elastic"\nstiffness = 5e-324'), "connection.stiffness = 5e-324"),
    (("density = 1000.0\ng = 9.81", "density = 5e-324\ng = 1.0"), "water.density = 5e-324"),
], ids=["denormal water", "denormal spring", "water that underflows"])
def test_denormal_inputs_are_refused_as_out_of_range(tmp_path, capsys, edit, field):
    text = _edit(_edit(CASE, *edit), "draft = 0.03", "draft = 0.03\nEI = 1.0e4")
    out = tmp_path / "never.json"
    rc, err = _solve([_case(tmp_path, text), "--formulation", "beams", "--json", out], capsys)
    assert rc == 2 and field in err and "must be 0 or between 1e-30 and 1e+30 in magnitude" in err
    assert not out.exists()


# --- the installed command: exit status and stderr of a real process --------------------------

@pytest.mark.parametrize("argv,text", [
    (["solve", "MISSING.toml"], "case file = 'MISSING.toml': does not exist"),
    (["solve", "--fortran", str(T1 / "T1PARAM"), str(T1 / "T1LOAD"), "--pontoons", "0",
      "--connection", "hinged"], "--pontoons = 0: must be a positive integer"),
], ids=["missing case", "--pontoons 0"])
def test_process_exit_status_and_no_traceback(tmp_path, argv, text):
    proc = subprocess.run([sys.executable, "-m", "pontoon.cli", *argv], cwd=tmp_path,
                          capture_output=True, text=True, timeout=60)
    assert proc.returncode == 2
    assert text in proc.stderr and "Traceback" not in proc.stderr
    assert proc.stdout == ""


# --- the Python entry points: the same rules, as ValidationError ------------------------------

def _api_cases():
    from pontoon.model import Connection, Loads, Module, Structure, Water
    m = Module(0.6, 0.28, 0.2, 0.03)
    hinge = Connection.hinged()
    return [
        ("connection as a string", lambda: Structure([m] * 3, ["hinged", "rigid"], Loads(3)),
         "structure.connections[2] = 'hinged'", "must be a Connection"),
        ("connection dict with an unknown key",
         lambda: Structure([m] * 3, [dict(kind="rigid", colour=1)] * 2, Loads(3)),
         "structure.connections[2].colour = 1", "is not a known key"),
        ("loads as a list", lambda: Structure([m] * 3, [hinge] * 2, [0.0, 1.0, 0.0]),
         "structure.loads = [0.0, 1.0, 0.0]", "must be a Loads"),
        ("water as a number", lambda: Structure([m] * 3, [hinge] * 2, Loads(3), 1000.0),
         "structure.water = 1000.0", "must be a Water"),
        ("loads for 2 modules on 3", lambda: Structure([m] * 3, [hinge] * 2, Loads(2)),
         "loads.n = 2", "must equal the number of modules 3"),
        ("too few connections", lambda: Structure([m] * 3, [hinge], Loads(3)),
         "structure.connections = 1", "must hold n-1 = 2 connections for 3 modules"),
        ("module count as a string", lambda: Loads("3"), "loads.n = '3'",
         "must be a positive whole number of modules"),
        ("module count True", lambda: Loads(True), "loads.n = True",
         "must be a positive whole number of modules"),
        ("load array of strings", lambda: Loads(3, uniform=["1", "2", "3"]),
         "loads.uniform[1] = '1'", "must be a real number"),
        ("NaN in a numpy load array", lambda: Loads(3, joint_forces=[0.0, float("nan"), 0.0, 0.0]),
         "loads.joint_forces[2] = nan", "must be finite"),
        ("string for g", lambda: Water(1000.0, "9.81"), "water.g = '9.81'", "must be a real number"),
        ("infinite EI", lambda: Module(0.6, 0.28, 0.2, 0.03, EI=float("inf")),
         "module.EI = inf", "must be finite"),
        ("negative lock angle given as -inf", lambda: Connection.hinged_rigid(float("inf"), -float("inf")),
         "connection.lock_negative = -inf", "must be a positive magnitude"),
        ("length beyond the range of inputs", lambda: Structure.uniform(Module(1e200, 1.0, 1.0, 0.5), 2,
                                                                          hinge, Loads(2)),
         "module.length = 1e+200", "must be 0 or between 1e-30 and 1e+30 in magnitude"),
        ("fractional n", lambda: Structure.uniform(m, 2.5, hinge, Loads(2)), "structure.n = 2.5",
         "must be a positive whole number"),
    ]


@pytest.mark.parametrize("index", range(15), ids=lambda i: _api_cases()[i][0])
def test_python_entry_points_name_field_value_and_rule(index):
    from pontoon.errors import ValidationError
    _, make, field, rule = _api_cases()[index]
    with pytest.raises(ValidationError) as exc:
        make()
    assert field in str(exc.value) and rule in str(exc.value)


def test_python_entry_point_cases_are_all_run():
    assert len(_api_cases()) == 15
