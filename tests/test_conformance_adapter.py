"""pontoon/conformance/adapter.py: this project as the implementation under test.  The command
line it builds for each input format the suite uses (conformance/README.md: toml, pont-dat,
fortran-files with the case's options), its refusals, and the legacy ports it runs, on single
committed cases whose expected outputs come from the originals under gfortran and pcbasic."""
from __future__ import annotations

import json
import os
import shlex
import sys
from pathlib import Path

import pytest

from pontoon.conformance import adapter
from pontoon.conformance.runner import command_runner, run_case
from pontoon.conformance.suite import load_suite

ADAPTER = f"{shlex.quote(sys.executable)} -m pontoon.conformance.adapter {{job}}"
ROOT = Path(__file__).resolve().parents[1]


def test_each_format_becomes_the_pontoon_solve_command_line_for_it():
    assert adapter._solve_argv({"format": "toml", "input": "in/case.toml", "output": "o.json"}) == [
        "solve", "in/case.toml", "--json", "o.json"]
    assert adapter._solve_argv({"format": "pont-dat", "input": "in/PONT.DAT", "output": "o.json"}) == [
        "solve", "--pont-dat", "in/PONT.DAT", "--json", "o.json"]
    job = {"format": "fortran-files", "output": "o.json",
           "inputs": {"PARAMS": "w/PARAMS", "LOADS": "w/LOADS"},
           "options": {"fortran": {"pontoons": 9, "connection": "elastic", "ke": 100.0}}}
    assert adapter._solve_argv(job) == ["solve", "--fortran", "w/PARAMS", "w/LOADS", "--pontoons",
                                        "9", "--connection", "elastic", "--ke", "100.0", "--json",
                                        "o.json"]
    job["options"] = {}
    assert adapter._solve_argv(job) == ["solve", "--fortran", "w/PARAMS", "w/LOADS", "--json",
                                        "o.json"]
    with pytest.raises(SystemExit) as stop:
        adapter._solve_argv({"format": "fortran-dialogue", "output": "o.json"})
    assert str(stop.value.code) == "adapter: format 'fortran-dialogue' is not one this project reads"


@pytest.mark.parametrize("argv", [[], ["a.json", "b.json"]])
def test_anything_but_one_job_file_is_a_usage_error(capsys, argv):
    assert adapter.main(argv) == 2
    assert capsys.readouterr().err == "usage: python -m pontoon.conformance.adapter JOB.json\n"


def test_a_bad_fortran_input_is_solved_with_the_case_s_options_and_refused(tmp_path, capsys):
    """bad_fortran_negative_gap: PARAMS L1 < 0 with --pontoons 9 --connection hinged; the
    refusal names PARAMS L1 (without the options it would name --pontoons instead)."""
    case = load_suite(select="bad_fortran_negative_gap")[0]
    job = {"kind": "bad-input", "format": "fortran-files", "output": str(tmp_path / "r.json"),
           "inputs": {n: str(case.path(p)) for n, p in case.inputs.items()},
           "options": case.options}
    (tmp_path / "job.json").write_text(json.dumps(job))
    assert adapter.main([str(tmp_path / "job.json")]) == 2
    err = capsys.readouterr().err
    assert err.startswith("pontoon solve: error: PARAMS L1 = -") and err.count("\n") == 1
    assert not (tmp_path / "r.json").exists()


@pytest.mark.parametrize("cid", ["hinge_np3", "pontinput1_appendix_h"])
def test_the_legacy_ports_pass_a_legacy_case_through_the_adapter(cid, monkeypatch):
    """The Fortran port (HINGE: fort.1 and the screen, as gfortran's run of the original) and
    PONTINPUT1 with the case's arithmetic 'mbf' (PONT.DAT as pcbasic's run of the original)."""
    # the adapter runs as a subprocess: it must import this tree's pontoon and legacy
    monkeypatch.setenv("PYTHONPATH", str(ROOT) + os.pathsep + os.environ.get("PYTHONPATH", ""))
    (case,) = [c for c in load_suite(select=cid) if c.id == cid]
    r = run_case(case, command_runner(ADAPTER, 120.0))
    assert r.status == "pass", [c for c in r.checks if c.status == "fail"]
