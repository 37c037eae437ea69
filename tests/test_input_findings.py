"""Issue 12's findings 2-5, 9-11, each with the input the issue describes (finding 1:
tests/test_output_dir.py; finding 6: tests/test_cycling_rule.py; 7 and 8 belong to the
output engineer).  Each test was seen to fail before its fix."""
from __future__ import annotations

import os
import shutil
import stat
import subprocess
import sys
import warnings
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np
import pytest

from pontoon.cli import main
from pontoon.errors import ValidationError
from pontoon.model import Connection, Loads, Module, Structure
from pontoon.model.limits import MAX_MODULES, check_modules

ROOT = Path(__file__).resolve().parents[1]
T1 = ROOT / "legacy" / "cases" / "table1"
from test_cli_errors import CASE, DAT, _edit  # noqa: E402


def _solve(argv, capsys) -> tuple[int, str]:
    rc = main(["solve", *map(str, argv), "--progress", "never"])
    err = capsys.readouterr().err
    assert "Traceback" not in err
    return rc, err


def _case(tmp_path: Path, text: str) -> Path:
    path = tmp_path / "case.toml"
    path.write_text(text)
    return path


JOINTS = """
[[joints]]
index = 2
kind = "rigid"

[[joints]]
index = 5
kind = "rigid"

[[joints]]
index = 9
kind = "elastic"
stiffness = 50.0
"""


# --- finding 2: a missing key is named, and a joint by its number --------------------------

def test_missing_draft_is_named_not_an_internal_error(tmp_path, capsys):
    rc, err = _solve([_case(tmp_path, _edit(CASE, "draft = 0.03\n", ""))], capsys)
    assert rc == 2
    assert "module.draft = (missing): is required (a module table gives length, breadth, " \
           "height, draft)" in err


@pytest.mark.parametrize("key,kind", [("stiffness = 50.0\n", "elastic")])
def test_missing_joint_key_names_the_joint_by_its_number(tmp_path, capsys, key, kind):
    """Before: 'joints[3]' (the third entry) and 'connection.stiffness = None'."""
    text = _edit(CASE, "modules = 3", "modules = 12").replace("[loads]", JOINTS + "\n[loads]")
    assert _solve([_case(tmp_path, text)], capsys)[0] == 0
    rc, err = _solve([_case(tmp_path, _edit(text, key, ""))], capsys)
    assert rc == 2 and f"joint 9.stiffness = (missing): is required for kind = '{kind}'" in err


def test_missing_lock_angle_is_named(tmp_path, capsys):
    rc, err = _solve([_case(tmp_path, _edit(_edit(CASE, "lock_positive = 0.01\n", ""),
                                            "lock_negative = 0.01\n", ""))], capsys)
    assert rc == 2 and "connection.lock_positive = (missing): is required" in err


# --- finding 3: counts are bounded, with the memory a larger structure needs ---------------

@pytest.mark.parametrize("count,shown", [("18446744073709551616", "1.844e+19"),
                                         ("2147483648", "2147483648"), ("1000001", "1000001")])
def test_module_count_beyond_the_limit_is_refused_with_its_memory(tmp_path, capsys, count, shown):
    rc, err = _solve([_case(tmp_path, _edit(CASE, "modules = 3", f"modules = {count}"))], capsys)
    assert rc == 2 and f"structure.modules = {shown}: is more than the largest structure " \
                       f"pontoon accepts, {MAX_MODULES:,} modules" in err
    assert "of memory" in err or "more memory than any computer has" in err


@pytest.mark.parametrize("value,rule", [("1e400", "must be a finite number"),
                                        ("1e308", "is more than the largest structure"),
                                        ("1e9", "is more than the largest structure")])
def test_pont_dat_joint_count_is_bounded(tmp_path, capsys, value, rule):
    dat = tmp_path / "PONT.DAT"
    dat.write_text(_edit(DAT, " 9            ; Number", f" {value}  ; Number"))
    rc, err = _solve(["--pont-dat", dat], capsys)
    assert rc == 2 and "PONT.DAT line 2 (N) = " in err and rule in err


def test_the_python_api_applies_the_same_limit():
    with pytest.raises(ValidationError, match="is more than the largest structure"):
        Loads(MAX_MODULES + 1)
    with pytest.raises(ValidationError, match="is more than the largest structure"):
        Structure.uniform(Module(0.6, 0.28, 0.2, 0.03), 2**31, Connection.hinged(), Loads(3))
    assert check_modules("n", MAX_MODULES) == MAX_MODULES


def test_the_fortran_pontoon_count_is_bounded(capsys):
    rc, err = _solve(["--fortran", T1 / "T1PARAM", T1 / "T1LOAD", "--pontoons", 2**40,
                      "--connection", "hinged"], capsys)
    assert rc == 2 and "--pontoons = 1099511627776: is more than the largest structure" in err


# --- finding 4: --report when only some modules give EI ------------------------------------

def test_report_when_only_some_modules_give_ei(tmp_path, capsys):
    text = CASE.replace("[module]", "[[modules]]").replace("[structure]\nmodules = 3\n", "")
    first = text.split("[[modules]]")[1].split("\n\n")[0]
    text = text.replace("[[modules]]" + first, "[[modules]]" + first + "\nEI = 1.0e4\n\n"
                        "[[modules]]" + first + "\n\n[[modules]]" + first, 1)
    out = tmp_path / "r.txt"
    rc, err = _solve([_case(tmp_path, text), "--report", out], capsys)
    assert rc == 0, err
    lines = out.read_text().splitlines()
    assert "EI(1)= 10000" in lines and "EI(2)= none" in lines


# --- finding 5: no RuntimeWarning; overflowing inputs named as such ------------------------

BEAM = _edit(CASE, "draft = 0.03", "draft = 0.03\nEI = 1.0e4")


@pytest.mark.parametrize("edit,field", [
    (('kind = "hinged-rigid"\nlock_positive = 0.01\nlock_negative = 0.01',
      'kind = "elastic"\nstiffness = 1e-300'), "connection.stiffness = 1e-300"),
    (("modules = 3", "modules = 3\ngap = 1e300"), "structure.gap = 1e+300"),
    (("lock_positive = 0.01", "lock_positive = 5e-324"), "connection.lock_positive = 5e-324"),
    (("lock_positive = 0.01", "lock_positive = 1.7e308"), "connection.lock_positive = 1.7e+308"),
    (("{ 2 = 100.0 }", "{ 2 = 1e308 }"), "loads.centre_forces[2] = 1e+308"),
], ids=["stiffness 1e-300", "gap 1e300", "lock 5e-324", "lock 1.7e308", "load 1e308"])
@pytest.mark.parametrize("formulation", ["rigid-modules", "beams"])
def test_extreme_inputs_are_refused_without_a_warning(tmp_path, capsys, edit, field, formulation):
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        rc, err = _solve([_case(tmp_path, _edit(BEAM, *edit)), "--formulation", formulation],
                         capsys)
    assert rc == 2 and field in err and "must be 0 or between 1e-30 and 1e+30" in err
    assert "singular" not in err


def test_inputs_at_the_ends_of_the_range_solve_without_a_warning(tmp_path, capsys):
    """1e-30 and 1e30 are accepted: the range's products stay inside double precision."""
    for edit in [("{ 2 = 100.0 }", "{ 2 = 1e30 }"), ("lock_positive = 0.01", "lock_positive = 1e-30"),
                 ("lock_positive = 0.01", "lock_positive = 1e30"),
                 ("modules = 3", "modules = 3\ngap = 1e-30")]:
        for formulation in ("rigid-modules", "beams"):
            with warnings.catch_warnings():
                warnings.simplefilter("error")
                rc, err = _solve([_case(tmp_path, _edit(BEAM, *edit)), "--formulation",
                                  formulation], capsys)
            assert rc == 0, (edit, formulation, err)


@pytest.mark.parametrize("file,line,value,field", [
    ("L", 1, "1e308", "LOADS F(1) = 1e+308"),      # times G overflowed in numpy (fuzz, 08:15)
    ("P", 9, "1e31", "PARAMS G = 1e+31"),
    ("L", 2, "1e-31", "LOADS F(2) = 1e-31"),
], ids=["load 1e308", "G 1e31", "load 1e-31"])
def test_fortran_values_are_range_checked_before_arithmetic(tmp_path, capsys, file, line, value,
                                                            field):
    texts = {"P": (T1 / "T1PARAM").read_text(), "L": (T1 / "T1LOAD").read_text()}
    lines = texts[file].splitlines()
    lines[line - 1] = value
    texts[file] = "\n".join(lines) + "\n"
    for name, text in texts.items():
        (tmp_path / name).write_text(text)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        rc, err = _solve(["--fortran", tmp_path / "P", tmp_path / "L", "--pontoons", 9,
                          "--connection", "hinged"], capsys)
    assert rc == 2 and err.count("\n") == 1
    assert f"{field}: must be 0 or between 1e-30 and 1e+30" in err


def test_range_rule_applies_to_numpy_load_arrays():
    with pytest.raises(ValidationError, match=r"loads.uniform\[2\] = 1e-300: must be 0 or between"):
        Loads(3, uniform=np.array([0.0, 1e-300, 0.0]))


# --- finding 10: strict numbers; PONT.DAT errors name the line and the item -----------------

@pytest.mark.parametrize("key", ['"1_0"', '"\u0663"', '" 2"', '"+2"'])
def test_toml_load_keys_are_ascii_module_numbers(tmp_path, capsys, key):
    text = _edit(_edit(CASE, "modules = 3", "modules = 12"), "{ 2 = 100.0 }", f"{{ {key} = 100.0 }}")
    rc, err = _solve([_case(tmp_path, text)], capsys)
    assert rc == 2 and "keys must be 1-based module numbers written in the digits 0-9" in err


@pytest.mark.parametrize("token", ["0_0.6", "\u0661\u0665", "1_0"])
def test_fortran_files_refuse_what_gfortran_refuses(tmp_path, capsys, token):
    params = (T1 / "T1PARAM").read_text().replace("0.6", token, 1)
    (tmp_path / "P").write_text(params)
    rc, err = _solve(["--fortran", tmp_path / "P", T1 / "T1LOAD", "--pontoons", 9,
                      "--connection", "hinged"], capsys)
    assert rc == 2 and f"PARAMS L = '{token}': must be a real number" in err


@pytest.mark.parametrize("option", [["--pontoons", "1_0"], ["--pontoons", "\u0661\u0665"],
                                    ["--pontoons", "9", "--ke", "1_0"]])
def test_command_line_numbers_are_strict(capsys, option):
    with pytest.raises(SystemExit) as exc:
        main(["solve", "--fortran", str(T1 / "T1PARAM"), str(T1 / "T1LOAD"), *option,
              "--connection", "elastic"])
    err = capsys.readouterr().err
    assert exc.value.code == 2 and err.count("\n") == 1
    assert f"{option[-2]} = '{option[-1]}': must be a" in err


@pytest.mark.parametrize("old,new,where", [
    (" 12000\n", " 1e400\n", "PONT.DAT line 7 (K) = '1e400'"),
    (" 12000\n", " 1e-300\n", "PONT.DAT line 7 (K) = 1e-300"),
    (" 12           ; Member", " 1e-200       ; Member", "PONT.DAT line 10 (L) = 1e-200"),
    (" 0\n 12000\n", " 0\n 1e308\n", "PONT.DAT line 20 (P(8)) = 1e+308"),
])
def test_pont_dat_errors_name_the_line_and_item(tmp_path, capsys, old, new, where):
    """Before: 'loads.uniform[3] = inf' and 'module.height' for a file that has neither."""
    dat = tmp_path / "PONT.DAT"
    dat.write_text(_edit(DAT, old, new))
    rc, err = _solve(["--pont-dat", dat], capsys)
    assert rc == 2 and where in err
    assert "module." not in err and "loads." not in err


# --- finding 9: the Fortran ports stop with a clear error on '/' and ',' --------------------

@pytest.mark.parametrize("answer", ["/", ","])
def test_fortran_port_stops_cleanly_on_a_slash_or_comma(tmp_path, answer):
    for f in T1.iterdir():
        shutil.copy(f, tmp_path)
    proc = subprocess.run([sys.executable, "-m", "legacy.hinge"], cwd=tmp_path,
                          input=f"T1PARAM\n{answer}\nT1LOAD\n", capture_output=True, text=True,
                          timeout=60, env=dict(os.environ, PYTHONPATH=str(ROOT)))
    assert proc.returncode == 2 and "Traceback" not in proc.stderr
    assert proc.stderr.startswith("At line 25 of file HINGE.f (unit = 5, file = 'stdin')\n"
                                  "Port stopped (the original would go on with an undefined "
                                  "value): READ(5,*)")


# --- finding 1, the other command: pontoon audit writes files with the usual mode ----------

def test_audit_writes_files_with_the_usual_mode(tmp_path, capsys):
    old = os.umask(0o022)
    try:
        assert main(["audit", "--no-effect", "--md", str(tmp_path / "e.md")]) == 0
    finally:
        os.umask(old)
    assert stat.S_IMODE((tmp_path / "e.md").stat().st_mode) == 0o644


# --- finding 11: three pcbasic runs at once on a fresh machine ------------------------------

@pytest.mark.parametrize("start", range(3))
def test_three_pcbasic_runs_at_once_from_a_fresh_home(tmp_path, monkeypatch, run_basic, start):
    """Each start has its own empty HOME, as a fresh machine has; before the fix one of three
    runs failed with FileExistsError in about 1 of 8 such starts."""
    from legacy import oracle
    monkeypatch.setenv("HOME", str(tmp_path))
    for name in ("XDG_DATA_HOME", "XDG_CONFIG_HOME"):
        monkeypatch.delenv(name, raising=False)
    monkeypatch.setattr(oracle, "_PCBASIC_READY", False)
    dialogue = (ROOT / "legacy" / "cases" / "appendix_h" / "PONTINP1.in").read_bytes()
    dialogue = dialogue.decode("latin-1")                # CR LF kept, as the dialogue is typed
    with ThreadPoolExecutor(max_workers=3) as pool:      # as tests/test_basic_originals.py does
        runs = list(pool.map(lambda _: run_basic("PONTINP1", {}, dialogue), range(3)))
    assert [r.returncode for r in runs] == [0, 0, 0], [r.stderr[-300:] for r in runs]
    assert all("PONT.DAT" in {k.upper() for k in r.files} for r in runs)
    assert all("FileExistsError" not in r.stderr for r in runs)
    assert (tmp_path / ".local" / "share" / "pcbasic-2.0").is_dir()


def test_a_gap_longer_than_a_module_is_refused(tmp_path, capsys):
    """Found by the fuzz: gap = 1e30 (inside the input range) with rigid joints gave a
    RuntimeWarning (inf - inf) in the deflected shape."""
    rc, err = _solve([_case(tmp_path, _edit(CASE, "modules = 3", "modules = 3\ngap = 1e30"))],
                     capsys)
    assert rc == 2 and "structure.gap = 1e+30: must not exceed the shortest module length 0.6" in err
    assert _solve([_case(tmp_path, _edit(CASE, "modules = 3", "modules = 3\ngap = 0.6"))],
                  capsys)[0] == 0


# --- the PONT.DAT stand-in module: no warning that rests on a draft or height it lacks ------

APPENDIX_H_DAT = ROOT / "legacy" / "cases" / "appendix_h" / "PONT-exact.DAT"


def test_pont_dat_gets_no_water_line_warning_only_a_note(tmp_path, capsys):
    """Appendix H's PONT.DAT: its stand-in modules (draft = height = 1, freeboard 0) made every
    sinking module 'submerge its deck'; PONT.DAT gives no draft or height, so the water-line
    checks are not made and the notes say so."""
    out = tmp_path / "r.json"
    rc = main(["solve", "--pont-dat", str(APPENDIX_H_DAT), "--json", str(out), "--progress", "never"])
    captured = capsys.readouterr()
    assert rc == 0 and captured.err == ""
    import json
    notes = json.loads(out.read_text())["notes"]
    assert any("water-line checks" in n and "PONT.DAT gives no module draft or height" in n
               for n in notes)
    assert "water-line checks" in captured.out and "warning" not in captured.out


def test_pont_dat_slopes_are_still_checked(tmp_path, capsys):
    """The small-angle check needs no draft or height: a PONT.DAT loaded 1000 times harder
    still warns of it."""
    lines = APPENDIX_H_DAT.read_text().splitlines()
    loads_from = next(k for k, line in enumerate(lines) if line.startswith("; Load-Codes")) + 1
    for k in range(loads_from, len(lines)):
        if lines[k].strip() not in ("", "\x1a"):
            lines[k] = f" {float(lines[k].split()[0]) * 1000:g}"
    dat = tmp_path / "PONT.DAT"
    dat.write_text("\n".join(lines) + "\n")
    rc, err = _solve(["--pont-dat", dat], capsys)
    assert rc == 0 and "beyond the small-angle limit 0.1 rad" in err
    assert "submerge their deck" not in err and "leave the water" not in err


# --- the printed coefficients' size rule (docs/fuzz.md, run 3) ------------------------------

def test_printed_coefficients_are_refused_beyond_pontinput1s_300_nodes(tmp_path, capsys):
    """Printed coefficients solve the whole structure at every event (their matrix depends on
    the order of past events): 1 001 nodes took 53 s of CPU, so beyond the 300 nodes of the
    largest PONT.DAT PONTINPUT1 writes they are refused at once, before any solve; 300 nodes
    are accepted."""
    from pontoon.solver import build

    def chain(members):
        return Structure.uniform(Module(3.0, 1.0, 0.4, 0.2, EI=1e4), members,
                                 Connection.hinged_rigid(0.002), Loads(members))
    assert build(chain(299), "beams", "printed").printed
    with pytest.raises(ValidationError, match="applies to at most 300 nodes"):
        build(chain(300), "beams", "printed")
    case = _case(tmp_path, '[module]\nlength = 3.0\nbreadth = 1.0\nheight = 0.4\ndraft = 0.2\n'
                 'EI = 1e4\n\n[structure]\nmodules = 1000\n\n[connection]\nkind = "hinged-rigid"\n'
                 'lock_positive = 0.002\n\n[loads]\ncentre_forces = { "7" = 10.0 }\n')
    out = tmp_path / "out.json"
    rc, err = _solve([case, "--formulation", "beams", "--coefficients", "printed", "--json", out],
                     capsys)
    assert rc == 2 and err == ("pontoon solve: error: coefficients = 'printed': applies to at "
                               "most 300 nodes (PONTOON's; the largest PONT.DAT PONTINPUT1 "
                               "writes), this structure has 1001: use 'derived'\n")
    assert not out.exists()
