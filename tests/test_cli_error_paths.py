"""The commands' error paths that no test reached (the coverage map of scripts/coverage_map.py:
the ``except`` branches of pontoon/commands/solve.py, solve_mat.py, sweep.py and reproduce.py).
Each failure is planted below the command line (a monkeypatched solver or writer), and the test
checks what the command's docstring promises: the exit status (2 wrong input or a system with no
unique answer, 3 a bug, 4 a failed ``--check``, 130 interrupted), the one line on stderr naming
the field, the value and the rule, and what is (not) written.  In-process through
pontoon.cli.main, so each costs milliseconds."""
from __future__ import annotations

import json
from pathlib import Path

import pytest

from pontoon.cli import main
from pontoon.errors import CyclingError, SingularSystemError, ValidationError

from test_cli_refusals import SPEC, TABLE1  # noqa: E402 - the same case and sweep spec
MAT = """[mat]
rows = 1
columns = 2
[module]
length = 0.6
breadth = 0.28
height = 0.2
draft = 0.03
[[loads.module]]
module = 1
force = 9.81
"""


def _run(capsys, argv) -> tuple[int, list[str], str]:
    rc = main([str(a) for a in argv])
    cap = capsys.readouterr()
    assert "Traceback" not in cap.err
    return rc, cap.err.splitlines(), cap.out


def _raising(exc):
    def raise_it(*args, **kwargs):
        raise exc
    return raise_it


# --- pontoon solve ----------------------------------------------------------------------------
@pytest.mark.parametrize("exc,where", [
    (SingularSystemError("the stiffness matrix is singular"), "--formulation = 'rigid-modules'"),
    (CyclingError("the load path revisits a state"), "--rules = 'physical'"),
], ids=["singular", "cycling"])
def test_a_system_with_no_unique_answer_names_the_choice_that_met_it(tmp_path, capsys,
                                                                     monkeypatch, exc, where):
    import pontoon.commands.solve as solve
    monkeypatch.setattr(solve, "_solve", _raising(exc))
    rc, err, _ = _run(capsys, ["solve", TABLE1, "--json", tmp_path / "r.json"])
    assert rc == 2 and err == [f"pontoon solve: error: {where}: {exc}"]
    assert list(tmp_path.iterdir()) == []


def test_an_os_error_while_solving_is_one_line_naming_the_file(tmp_path, capsys, monkeypatch):
    import pontoon.commands.solve as solve
    monkeypatch.setattr(solve, "_solve", _raising(OSError(28, "No space left on device",
                                                          "/tmp/x")))
    rc, err, _ = _run(capsys, ["solve", TABLE1, "--json", tmp_path / "r.json"])
    assert rc == 2 and err == ["pontoon solve: error: /tmp/x: No space left on device"]
    assert list(tmp_path.iterdir()) == []


def test_pontoon_traceback_shows_a_bug_s_traceback(tmp_path, capsys, monkeypatch):
    """The docstring: status 3 and one line for a bug, unless PONTOON_TRACEBACK=1 (then the
    exception itself propagates, for its traceback)."""
    import pontoon.commands.solve as solve
    monkeypatch.setattr(solve, "_solve", _raising(KeyError("simulated bug")))
    monkeypatch.setenv("PONTOON_TRACEBACK", "1")
    with pytest.raises(KeyError, match="simulated bug"):
        main(["solve", str(TABLE1), "--json", str(tmp_path / "r.json")])
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("which", ["folder", "file"])
def test_an_output_in_an_unwritable_place_is_refused_before_solving(tmp_path, capsys,
                                                                    monkeypatch, which):
    """The tests run as root, for whom everything is writable: ``os.access`` answers no for the
    folder (or the existing file) alone."""
    import pontoon.commands.solve as solve
    out = tmp_path / "r.json"
    if which == "file":
        out.write_text("earlier\n")
    denied = tmp_path if which == "folder" else out
    real_access = solve.os.access
    monkeypatch.setattr(solve.os, "access",
                        lambda p, mode: Path(p) != denied and real_access(p, mode))
    monkeypatch.setattr(solve, "_solve", _raising(AssertionError("solved")))
    rc, err, _ = _run(capsys, ["solve", TABLE1, "--json", out])
    rule = (f"must be in a writable folder ({tmp_path} is not writable)" if which == "folder"
            else "exists and is not writable")
    assert rc == 2 and err == [f"pontoon solve: error: --json = '{out}': {rule}"]
    assert sorted(p.name for p in tmp_path.iterdir()) == ([] if which == "folder" else ["r.json"])
    if which == "file":
        assert out.read_text() == "earlier\n"


def test_a_mat_whose_check_fails_writes_its_files_and_exits_4(tmp_path, capsys, monkeypatch):
    """pontoon.commands.solve_mat: a failed ``--check`` prints the check, writes the files asked
    for, says so on stderr and exits 4."""
    import pontoon.commands.solve_mat as solve_mat
    monkeypatch.setattr(solve_mat, "checks", lambda mat, result: (["check planted (FAILED)"], False))
    (tmp_path / "mat.toml").write_text(MAT)
    out = tmp_path / "r.json"
    rc, err, stdout = _run(capsys, ["solve", tmp_path / "mat.toml", "--json", out, "--check"])
    assert rc == 4
    assert err == ["pontoon solve: a check failed (exit status 4; the files asked for are written)"]
    assert "check planted (FAILED)" in stdout.splitlines()
    assert json.loads(out.read_text())["format"] == "pontoon.mat-result/1"


# --- pontoon sweep ----------------------------------------------------------------------------
def _sweep(tmp_path, capsys, monkeypatch, exc=None):
    import pontoon.sweep.runner as runner
    if exc is not None:
        monkeypatch.setattr(runner, "run", _raising(exc))
    (tmp_path / "spec.toml").write_text(SPEC)
    return _run(capsys, ["sweep", tmp_path / "spec.toml", "--out", tmp_path / "out",
                         "--in-process", "--quiet"])


def test_an_interrupted_sweep_says_where_its_cases_are_and_exits_130(tmp_path, capsys, monkeypatch):
    rc, err, _ = _sweep(tmp_path, capsys, monkeypatch, KeyboardInterrupt())
    assert rc == 130 and err == [f"pontoon sweep: interrupted; the cases written so far are in "
                                 f"{tmp_path / 'out'}: rerun the same command to resume"]


def test_a_sweep_s_os_error_is_one_line_naming_the_file(tmp_path, capsys, monkeypatch):
    rc, err, _ = _sweep(tmp_path, capsys, monkeypatch, OSError(28, "No space left on device",
                                                             "/tmp/x"))
    assert rc == 2 and err == ["pontoon sweep: error: /tmp/x: No space left on device"]


def test_a_sweep_s_bug_is_one_line_and_exit_3_or_its_traceback(tmp_path, capsys, monkeypatch):
    monkeypatch.delenv("PONTOON_TRACEBACK", raising=False)
    rc, err, _ = _sweep(tmp_path, capsys, monkeypatch, KeyError("simulated bug"))
    assert rc == 3 and err == ["pontoon sweep: internal error: KeyError: 'simulated bug' (what "
                               "was written is kept; set PONTOON_TRACEBACK=1 for the traceback)"]
    monkeypatch.setenv("PONTOON_TRACEBACK", "1")
    with pytest.raises(KeyError, match="simulated bug"):
        _sweep(tmp_path, capsys, monkeypatch, KeyError("simulated bug"))


def test_a_sweep_with_failed_cases_says_how_many_and_exits_3(tmp_path, capsys, monkeypatch):
    """Two of the spec's two cases fail (the solver raises): their rows are written with the
    reason, the command says 2 failed and exits 3."""
    import pontoon.solver
    monkeypatch.setattr(pontoon.solver, "solve", _raising(SingularSystemError("planted")))
    rc, err, out = _sweep(tmp_path, capsys, monkeypatch)
    assert rc == 3
    assert len(out.splitlines()) == 1 and out.startswith("sweep: 2 of 2 cases in ")  # no "largest"
    assert err == ["pontoon sweep: 2 case(s) failed; their rows give the reason (column 'error')"]
    # each row: the reason, no events, every number NaN and no joint named (docs/sweep.md: lists
    # per joint 1..n+1, Table 1's 9 modules: 10 joints)
    import math

    from pontoon.sweep.store import read
    rows = read(tmp_path / "out").to_pylist()
    assert sorted(r["case"] for r in rows) == [0, 1]
    for r in rows:
        assert r["error"] == "SingularSystemError: planted"
        assert (r["events"], r["unlocks"], r["solves"]) == (0, 0, 0)
        assert (r["max_displacement_joint"], r["max_moment_joint"]) == (0, 0)
        for name in ("displacement", "displacement_max", "displacement_min", "moment",
                     "moment_abs_max"):
            assert len(r[name]) == 10 and all(math.isnan(v) for v in r[name])
        assert r["state"] == [0] * 10 and r["ever_locked"] == [False] * 10
        assert all(math.isnan(r[k]) for k in ("max_displacement", "max_abs_moment",
                                               "min_freeboard"))
    # the envelope of no solved case: counts, and null (NaN) everywhere; the joints' x are the
    # module lengths and gaps of the base case (0.6 m modules, gap 0.01 m)
    env = json.loads((tmp_path / "out" / "envelope.json").read_text())
    assert (env["cases"], env["failed"], env["total"]) == (0, 2, 2)
    assert env["max_displacement"] is env["max_displacement_joint"] is env["max_abs_moment"] is None
    assert env["joints"]["x"] == pytest.approx([j * 0.6 + max(j - 1, 0) * 0.01 for j in range(10)])
    for name in ("displacement_max", "displacement_min", "moment_abs_max", "p_lock", "p_locked_end"):
        assert env["joints"][name] == [None] * 10, name
    assert [(b["position"], b["cases"], b["failed"], b["max_displacement"], b["mean_events"])
            for b in env["by_load"]] == [(1, 1, 1, None, None), (5, 1, 1, None, None)]


# --- pontoon reproduce ------------------------------------------------------------------------
@pytest.mark.parametrize("exc,line", [
    (OSError(28, "No space left on device"), "--out = 'OUT': cannot be written: No space left on "
                                             "device"),
    (ValidationError("--out", "OUT", "report.md exists and pontoon did not write it"),
     "--out = 'OUT': report.md exists and pontoon did not write it"),
], ids=["os error", "refused while writing"])
def test_a_reproduction_that_cannot_be_written_is_one_line_and_exit_2(tmp_path, capsys,
                                                                      monkeypatch, exc, line):
    import pontoon.reproduction.report as report
    from pontoon.reproduction import sections
    out = tmp_path / "rep"
    if isinstance(exc, ValidationError):
        exc = ValidationError(exc.field, str(out), exc.rule)
    monkeypatch.setitem(sections.SECTIONS, "errata",
                        ("Errata", lambda: report.Section("errata", "E", ["text"], [])))
    monkeypatch.setattr(report, "write_report", _raising(exc))
    rc, err, _ = _run(capsys, ["reproduce", "--out", out, "--only", "errata"])
    assert rc == 2 and err == ["pontoon reproduce: error: " + line.replace("OUT", str(out))]
    assert not out.exists()
