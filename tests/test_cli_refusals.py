"""Refusals of the command line that no other test triggered (found by the coverage map of
scripts/coverage_map.py: lines no test executed): each gives exit status 2 and one line on
stderr naming the field, the value and the rule (DESIGN.md, "Input that is wrong"), and writes
nothing.  In-process through pontoon.cli.main, so each costs milliseconds."""
from __future__ import annotations

from pathlib import Path

import pytest

from pontoon.cli import main

ROOT = Path(__file__).resolve().parents[1]
TABLE1 = ROOT / "golden" / "reference" / "cases" / "table1_hinged_rigid.toml"
SPEC = f"""[base]
case = "{TABLE1}"
[load]
kind = "centre_force"
positions = [1, 5]
magnitudes = [10.0]
"""
MAT = """[mat]
rows = 2
columns = 2

[module]
length = 0.6
breadth = 0.28
height = 0.2
draft = 0.03

[connection.row]
kind = "hinged"

[connection.column]
kind = "hinged"

[[loads.module]]
module = 1
force = 9.81
"""


def refused(capsys, argv: list[str], line: str, folder: Path) -> None:
    """``pontoon ARGV`` exits 2 with exactly ``line`` on stderr and leaves ``folder`` as it was."""
    before = sorted(p.name for p in folder.iterdir())
    rc = main([str(a) for a in argv])
    err = capsys.readouterr().err
    assert rc == 2, err
    assert err.splitlines() == [line], err
    assert sorted(p.name for p in folder.iterdir()) == before


@pytest.mark.parametrize("option,value,rule", [
    ("--processes", "0", "must be at least 1"),
    ("--processes", "-3", "must be at least 1"),
    ("--max-cases", "0", "must be at least 1"),
    ("--scheduler", " ", "must be an address tcp://HOST:PORT"),
])
def test_a_sweep_backend_option_out_of_range_is_refused_before_the_out_folder_exists(
        tmp_path, capsys, option, value, rule):
    spec = tmp_path / "spec.toml"
    spec.write_text(SPEC)
    shown = repr(int(value)) if option != "--scheduler" else repr(value)
    refused(capsys, ["sweep", spec, "--out", tmp_path / "out", option, value],
            f"pontoon sweep: error: {option} = {shown}: {rule}", tmp_path)


def test_a_sweep_with_one_case_and_one_process_allowed_is_not_refused():
    """The rules' boundary: ``--max-cases 1`` and ``--processes 1`` (a pool of one) pass the
    checks (pontoon.commands.sweep._backend, the backend chosen without starting it)."""
    import argparse

    from pontoon.commands.sweep import _backend
    args = argparse.Namespace(processes=1, max_cases=1, scheduler=None, in_process=False)
    assert _backend(args) == ("processes", 1)
    args = argparse.Namespace(processes=None, max_cases=1, scheduler="tcp://h:1", in_process=False)
    assert _backend(args) == ("scheduler", None)


def test_a_mat_with_the_pontoon_rules_is_refused(tmp_path, capsys):
    """With ``--formulation beams`` the chain's check of the rules (rigid modules) is passed,
    and the mat's own check refuses them before the formulation's."""
    case = tmp_path / "mat.toml"
    case.write_text(MAT)
    refused(capsys, ["solve", case, "--formulation", "beams", "--rules", "pontoon",
                     "--json", tmp_path / "r.json"],
            "pontoon solve: error: --rules = 'pontoon': a mat follows the 'physical' rules only",
            tmp_path)


def test_a_mat_with_a_report_is_refused_by_name(tmp_path, capsys):
    case = tmp_path / "mat.toml"
    case.write_text(MAT)
    refused(capsys, ["solve", case, "--report", tmp_path / "r.txt", "--json", tmp_path / "r.json"],
            f"pontoon solve: error: --report = '{tmp_path / 'r.txt'}': the Appendix H report is for "
            "chains; a mat writes --json and --plot", tmp_path)


# --- the sweep spec: the refusals tests/test_sweep_spec.py does not reach (the coverage map's
# lines of pontoon/sweep/spec.py that no test executed); each line as docs/sweep.md states
# the rule, the whole line compared
HINGED = ROOT / "golden" / "reference" / "cases" / "table1_hinged.toml"
LOCKS = "[locks]\ntolerance = 0.001\n"
RANDOM = "[sweep]\nmode = \"random\"\ncases = 3\n"
SPEC_REFUSALS = [
    ("keep_base_loads not a flag", SPEC + "keep_base_loads = 1\n",
     "load.keep_base_loads = 1: must be true or false"),
    ("positions from after to", SPEC.replace("[1, 5]", "{from = 5, to = 2}"),
     "load.positions = {'from': 5, 'to': 2}: 'from' must not exceed 'to'"),
    ("positions an empty list", SPEC.replace("[1, 5]", "[]"),
     'load.positions = []: must be a non-empty list of module numbers, "all" or a table '
     "{from = ..., to = ...}"),
    ("positions a number", SPEC.replace("[1, 5]", "3"),
     'load.positions = 3: must be a non-empty list of module numbers, "all" or a table '
     "{from = ..., to = ...}"),
    ("a position not whole", SPEC.replace("[1, 5]", "[1, 2.5]"),
     "load.positions[2] = 2.5: must be a whole module number"),
    ("positions missing", SPEC.replace("positions = [1, 5]\n", ""),
     'load.positions = None: is required: the modules or joints the load visits (a list, "all" '
     "or {from = ..., to = ...})"),
    ("magnitude_range not a pair", SPEC.replace("magnitudes = [10.0]", "magnitude_range = [1.0]")
     + RANDOM, "load.magnitude_range = [1.0]: must be [low, high]"),
    ("magnitude_range reversed", SPEC.replace("magnitudes = [10.0]", "magnitude_range = [5.0, 1.0]")
     + RANDOM, "load.magnitude_range = [5.0, 1.0]: low must not exceed high"),
    ("magnitudes and magnitude_range", SPEC + "magnitude_range = [1.0, 5.0]\n" + RANDOM,
     "load.magnitudes = [10.0]: give magnitudes or magnitude_range, not both"),
    ("magnitudes missing", SPEC.replace("magnitudes = [10.0]\n", ""),
     "load.magnitudes = None: is required (a list of forces per length or forces, positive down)"),
    ("locks without a hinged-rigid joint", SPEC.replace(str(TABLE1), str(HINGED)) + LOCKS,
     "locks = {'tolerance': 0.001}: the base case has no hinged-rigid joint whose lock angles "
     "could vary"),
    ("truncate with a uniform draw", SPEC + LOCKS + 'distribution = "uniform"\ntruncate = 2.0\n',
     'locks.truncate = 2.0: applies only to distribution = "normal"'),
    ("lock samples in a random sweep", SPEC + LOCKS + "samples = 2\n" + RANDOM,
     'locks.samples = 2: applies only to sweep.mode = "grid" (a random sweep draws new angles '
     "for every case)"),
    ("base not a table", SPEC.replace("[base]\n", "base = 3\n[bases]\n"),
     "base = 3: a [base] table with case = FILE (or pont_dat = FILE) is required"),
    ("beams without EI", SPEC.replace(str(TABLE1), "NOEI").replace("[load]", 'formulation = "beams"\n[load]'),
     "base.formulation = 'beams': needs module.EI in the base case"),
    ("sweep not a table", "sweep = 3\n" + SPEC, "sweep = 3: must be a table"),
    ("load missing", SPEC[:SPEC.index("[load]")], "load = None: a [load] table is required"),
    ("locks not a table", "locks = 3\n" + SPEC, "locks = 3: must be a table"),
    ("case and pont_dat", SPEC.replace("[load]", 'pont_dat = "PONT.DAT"\n[load]'),
     f"base = {{'case': '{TABLE1}', 'pont_dat': 'PONT.DAT'}}: must name exactly one of case (a "
     "TOML case file) and pont_dat (a PONTOON PONT.DAT)"),
    ("case an empty name", SPEC.replace(f'"{TABLE1}"', '""'), "base.case = '': must be a file name"),
]


@pytest.mark.parametrize("text,line", [c[1:] for c in SPEC_REFUSALS], ids=[c[0] for c in SPEC_REFUSALS])
def test_a_bad_sweep_spec_is_one_line_naming_field_value_and_rule(tmp_path, capsys, text, line):
    if "NOEI" in text:          # a base case without module.EI
        (tmp_path / "noei.toml").write_text("[module]\nlength = 0.6\nbreadth = 0.28\n"
                                            "height = 0.2\ndraft = 0.03\n[structure]\nmodules = 3\n")
        text = text.replace("NOEI", str(tmp_path / "noei.toml"))
    spec = tmp_path / "spec.toml"
    spec.write_text(text)
    refused(capsys, ["sweep", spec, "--out", tmp_path / "out", "--in-process"],
            f"pontoon sweep: error: {line}", tmp_path)


def test_a_sweep_over_a_pont_dat_solves_its_beams(tmp_path):
    """``[base] pont_dat`` (docs/sweep.md): the PONT.DAT's structure (section 4.1.10.1's whole
    structure of 9 pontoons) with the beam formulation."""
    from pontoon.io.pont_dat import read_pont_dat
    from pontoon.sweep import load_spec
    from symbolic.effect import section_4_1_10_1_dat
    (tmp_path / "PONT.DAT").write_text(section_4_1_10_1_dat())
    (tmp_path / "spec.toml").write_text('[base]\npont_dat = "PONT.DAT"\n[load]\npositions = [1]\n'
                                        "magnitudes = [1.0]\n")
    spec = load_spec(tmp_path / "spec.toml")
    assert spec.formulation == "beams" and spec.source["kind"] == "pont_dat"
    assert spec.base.n == 9 == read_pont_dat(section_4_1_10_1_dat()).n


# --- the TOML case file: refusals of pontoon/io/inputs.py no test reached (the coverage map)
BASE = """[module]
length = 0.6
breadth = 0.28
height = 0.2
draft = 0.03
[structure]
modules = 3
"""
CASE_REFUSALS = [
    ("module not a table", "module = 3\n[structure]\nmodules = 3\n", "module = 3: must be a table"),
    ("module without its length", BASE.replace("length = 0.6\n", ""),
     "module.length = (missing): is required (a module table gives length, breadth, height, draft)"),
    ("loads a number", BASE + "[loads]\ncentre_forces = 3\n",
     "loads.centre_forces = 3: must be a list or a table index = value"),
    ("a load key not in digits 0-9", BASE + "[loads]\ncentre_forces = { 1_0 = 2.0 }\n",
     "loads.centre_forces = '1_0': keys must be 1-based module numbers written in the digits 0-9"),
    ("connection not a table", "connection = 3\n" + BASE, "connection = 3: must be a table"),
    ("joints not a list", "joints = 3\n" + BASE, "joints = 3: must be a list of tables ([[joints]])"),
    ("a joint not a table", "joints = [3]\n" + BASE, "joints[1] = 3: must be a table"),
    ("modules a fraction", BASE.replace("modules = 3", "modules = 2.5"),
     "structure.modules = 2.5: must be a positive integer (the number of copies of [module])"),
    ("modules a boolean", BASE.replace("modules = 3", "modules = true"),
     "structure.modules = True: must be a positive integer (the number of copies of [module])"),
]


@pytest.mark.parametrize("text,line", [c[1:] for c in CASE_REFUSALS], ids=[c[0] for c in CASE_REFUSALS])
def test_a_bad_case_file_is_one_line_naming_field_value_and_rule(tmp_path, capsys, text, line):
    case = tmp_path / "case.toml"
    case.write_text(text)
    refused(capsys, ["solve", case, "--json", tmp_path / "r.json"], f"pontoon solve: error: {line}",
            tmp_path)


@pytest.mark.parametrize("argv,line", [
    (["--timeout", "0"], "pontoon conformance: error: --timeout = 0.0: must be positive"),
    (["--timeout", "-5"], "pontoon conformance: error: --timeout = -5.0: must be positive"),
    (["--timeout", "nan"], "pontoon conformance: error: --timeout = nan: must be positive"),
    (["--jobs", "-1"], "pontoon conformance: error: --jobs = -1: must be at least 1"),
])
def test_pontoon_conformance_refuses_a_timeout_or_jobs_out_of_range(tmp_path, capsys, monkeypatch,
                                                                    argv, line):
    monkeypatch.chdir(tmp_path)
    refused(capsys, ["conformance", "--exe", "x", "--json", tmp_path / "r.json", *argv], line,
            tmp_path)


def test_pontoon_reproduce_lists_its_sections(capsys):
    """``pontoon reproduce --list``: one line per section of pontoon.reproduction.sections
    (key, then title), the report's order."""
    from pontoon.reproduction.sections import SECTIONS
    assert main(["reproduce", "--list"]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert [ln.split()[0] for ln in lines] == list(SECTIONS) and len(SECTIONS) > 5
    assert all(ln.split(None, 1)[1] == title for ln, (title, _) in zip(lines, SECTIONS.values()))


def test_pontoon_rules_with_check_say_the_joint_conditions_are_not_checked(tmp_path, capsys):
    """``--check`` with ``--rules pontoon``: PONTOON locks on chord rotations, so its joints need
    not sit at their stops; the check says so instead of failing them."""
    from test_pontoon_cli import APPENDIX_H_DAT
    (tmp_path / "PONT.DAT").write_text(APPENDIX_H_DAT)
    rc = main(["solve", "--pont-dat", str(tmp_path / "PONT.DAT"), "--rules", "pontoon", "--check"])
    out = capsys.readouterr().out
    assert rc == 0
    assert "check joint conditions: not checked (PONTOON's rules lock on chord rotations, so its " \
        "joints need not sit at their stops)" in out.splitlines()


# --- the mat case file: refusals of pontoon/io/mat_case.py no test reached (the coverage map);
# MAT is a 2 x 2 hinged mat (modules 1..4) with a force on module 1
POINT = "\n[[loads.point]]\nat = [1, 2]\nx = 0.1\ny = 0.0\nforce = 1.0\n"
MAT_REFUSALS = [
    ("a module load by number and by position", MAT.replace("module = 1\n", "module = 1\nat = [1, 1]\n"),
     "loads.module[1] = {'module': 1, 'at': [1, 1], 'force': 9.81}: give either module = k or "
     "at = [row, column]"),
    ("a module load by neither", MAT.replace("module = 1\n", ""),
     "loads.module[1] = {'force': 9.81}: give either module = k or at = [row, column]"),
    ("a load past the last module", MAT.replace("module = 1\n", "module = 5\n"),
     "loads.module[1].module = 5: must be a module number 1..4"),
    ("a load at a row past the last", MAT.replace("module = 1\n", "at = [3, 1]\n"),
     "loads.module[1].at = [3, 1]: must be [row, column] with 1 <= row <= 2, 1 <= column <= 2"),
    ("a point load without its x", MAT + POINT.replace("x = 0.1\n", ""),
     "loads.point[1].x = None: is required"),
    ("connections not a list", "connections = 3\n" + MAT,
     "connections = 3: must be a list of tables ([[connections]])"),
    ("connections past the last module", MAT + '[[connections]]\nmodules = [4, 5]\nkind = "rigid"\n',
     "connections[1].modules = [4, 5]: must be two module numbers 1..4"),
    ("connections of one module", MAT + '[[connections]]\nmodules = [2]\nkind = "rigid"\n',
     "connections[1].modules = [2]: must be two module numbers 1..4"),
    ("a connection overridden twice", MAT + '[[connections]]\nmodules = [1, 2]\nkind = "rigid"\n'
     '[[connections]]\nmodules = [2, 1]\nkind = "hinged"\n',
     "connections[2].modules = [2, 1]: is overridden twice"),
    ("rows missing", MAT.replace("rows = 2\n", ""), "mat.rows = None: is required"),
    ("rows a flag", MAT.replace("rows = 2\n", "rows = true\n"),
     "mat.rows = True: must be a whole number >= 1"),
    ("no module table", MAT[:MAT.index("[module]")] + MAT[MAT.index("[connection.row]"):],
     "case.module = None: a [module] table is required for a mat"),
    # a table given as a number or a string: each of mat_case._keys' callers names its table
    ("water a number", "water = 1000.0\n" + MAT, "water = 1000.0: must be a table"),
    ("mat a number", "mat = 2\n" + MAT[MAT.index("[module]"):], "mat = 2: must be a table"),
    ("module a number", "module = 0.6\n" + MAT[:MAT.index("[module]")] + MAT[MAT.index("[connection.row]"):],
     "module = 0.6: must be a table"),
    ("connection a string", 'connection = "hinged"\n' + MAT[:MAT.index("[connection.row]")]
     + MAT[MAT.index("[[loads.module]]"):], "connection = 'hinged': must be a table"),
    ("connection.row a string", MAT.replace('[connection.row]\nkind = "hinged"\n\n[connection.column]',
                                            '[connection]\nrow = "hinged"\n\n[connection.column]'),
     "connection.row = 'hinged': must be a table"),
    ("a connections entry a number", "connections = [3]\n" + MAT, "connections[1] = 3: must be a table"),
    # the model's refusals renamed to the table they came from, and every rule on its own
    ("a row lock angle negative", MAT.replace('[connection.row]\nkind = "hinged"\n',
                                              '[connection.row]\nkind = "hinged-rigid"\nlock_positive = -0.01\n'),
     "connection.row.lock_positive = -0.01: must be a positive magnitude (the lock angle)"),
    ("an override's twist lock angle 0", MAT + '[[connections]]\nmodules = [1, 3]\nkind = "hinged-rigid"\n'
     "lock_positive = 0.01\ntwist_lock_positive = 0.0\n",
     "connections[1].twist_lock_positive = 0.0: must be a positive magnitude (the lock angle)"),
    ("an override of modules that are not neighbours", MAT + '[[connections]]\nmodules = [1, 4]\nkind = "rigid"\n',
     "connections.modules = '[1, 4]': must join two neighbouring modules (1-based numbers)"),
    ("the beam formulation", MAT + '[solve]\nformulation = "beams"\n',
     "solve.formulation = 'beams': a mat is solved with 'rigid-modules'"),
    ("coefficients for a mat", MAT + '[solve]\ncoefficients = "printed"\n',
     "solve.coefficients = 'printed': is not a known key; known: ['formulation']"),
    ("a point load without its y", MAT + POINT.replace("y = 0.0\n", ""), "loads.point[1].y = None: is required"),
    ("a point load without its force", MAT + POINT.replace("force = 1.0\n", ""),
     "loads.point[1].force = None: is required"),
    ("a module's EI", MAT.replace("draft = 0.03\n", "draft = 0.03\nEI = 5.0\n"),
     "module.EI = 5.0: is not a known key; known: ['breadth', 'draft', 'height', 'length', 'mass']"),
    ("columns 0", MAT.replace("columns = 2\n", "columns = 0\n"), "mat.columns = 0: must be a whole number >= 1"),
    ("columns missing", MAT.replace("columns = 2\n", ""), "mat.columns = None: is required"),
    ("at a position not whole", MAT.replace("module = 1\n", "at = [1, 1.0]\n"),
     "loads.module[1].at = [1, 1.0]: must be [row, column] with 1 <= row <= 2, 1 <= column <= 2"),
    ("at a column past the last", MAT.replace("module = 1\n", "at = [1, 3]\n"),
     "loads.module[1].at = [1, 3]: must be [row, column] with 1 <= row <= 2, 1 <= column <= 2"),
    ("at row 0", MAT.replace("module = 1\n", "at = [0, 1]\n"),
     "loads.module[1].at = [0, 1]: must be [row, column] with 1 <= row <= 2, 1 <= column <= 2"),
    ("module 0", MAT.replace("module = 1\n", "module = 0\n"), "loads.module[1].module = 0: must be a module number 1..4"),
    ("module a flag", MAT.replace("module = 1\n", "module = true\n"),
     "loads.module[1].module = True: must be a module number 1..4"),
    ("a module load's unknown key", MAT.replace("module = 1\n", "module = 1\nyaw = 2.0\n"),
     "loads.module[1].yaw = 2.0: is not a known key; known: ['at', 'force', 'module', 'pitch_moment', "
     "'pressure', 'roll_moment']"),
    ("a module load's force a string", MAT.replace("force = 9.81", 'force = "9.81"'),
     "loads.module[1].force = '9.81': must be a real number"),
    ("connections of module 0", MAT + '[[connections]]\nmodules = [0, 1]\nkind = "rigid"\n',
     "connections[1].modules = [0, 1]: must be two module numbers 1..4"),
    ("connections of a flag", MAT + '[[connections]]\nmodules = [true, 2]\nkind = "rigid"\n',
     "connections[1].modules = [True, 2]: must be two module numbers 1..4"),
    ("connections of three modules", MAT + '[[connections]]\nmodules = [1, 2, 3]\nkind = "rigid"\n',
     "connections[1].modules = [1, 2, 3]: must be two module numbers 1..4"),
    ("water's unknown key", "[water]\nrho = 1000.0\n" + MAT, "water.rho = 1000.0: is not a known key; known: ['density', 'g']"),
    ("mat's unknown key", MAT.replace("rows = 2\n", "rows = 2\nsize = 3\n"),
     "mat.size = 3: is not a known key; known: ['columns', 'gap', 'rows']"),
    ("loads' unknown key", MAT.replace("[[loads.module]]", "[[loads.line]]\nmodule = 1\n[[loads.module]]"),
     "loads.line = [{'module': 1}]: is not a known key; known: ['module', 'point']"),
    ("a chain's table in a mat", "structure = 1\n" + MAT,
     "case.structure = 1: is not a known key; known: ['connection', 'connections', 'loads', 'mat', "
     "'module', 'solve', 'water']"),
]


@pytest.mark.parametrize("text,line", [c[1:] for c in MAT_REFUSALS], ids=[c[0] for c in MAT_REFUSALS])
def test_a_bad_mat_case_file_is_one_line_naming_field_value_and_rule(tmp_path, capsys, text, line):
    case = tmp_path / "mat.toml"
    case.write_text(text)
    refused(capsys, ["solve", case, "--json", tmp_path / "r.json"], f"pontoon solve: error: {line}",
            tmp_path)


def test_a_mat_case_at_the_rules_boundaries_is_read():
    """The last module by number and by position, a connection override given in either order:
    accepted (the rules' boundaries of the refusals above)."""
    import tomllib

    from pontoon.io.mat_case import mat_from_case
    text = (MAT.replace("module = 1\n", "module = 4\n") + POINT.replace("[1, 2]", "[2, 2]")
            + '[[connections]]\nmodules = [4, 3]\nkind = "rigid"\n')
    mat, _ = mat_from_case(tomllib.loads(text))
    assert list(mat.loads.force) == [0.0, 0.0, 0.0, 9.81]
    assert list(mat.loads.point_module) == [3]
    e = mat.edges
    rigid = [(int(a), int(b)) for a, b, k in zip(e.a, e.b, e.kind) if k != e.kind[0]]
    assert rigid == [(2, 3)]


def test_an_argparse_error_no_pattern_names_quotes_the_whole_command_line(tmp_path, capsys,
                                                                         monkeypatch):
    """pontoon.cli.Parser.error: a message none of _ARGPARSE's forms matches (an ambiguous
    abbreviation) is given with the command line as its value, exit 2, nothing written."""
    argv = ["solve", "--p", "x"]
    monkeypatch.setattr("sys.argv", ["pontoon", *argv])
    monkeypatch.chdir(tmp_path)
    with pytest.raises(SystemExit) as info:
        main(argv)
    assert info.value.code == 2
    (line,) = capsys.readouterr().err.splitlines()      # the options matched may grow
    assert line.startswith("pontoon solve: error: command line = 'solve --p x': ambiguous "
                           "option: --p could match --")
    assert line.endswith(" (see pontoon solve --help)") and "--plot" in line
    assert list(tmp_path.iterdir()) == []
