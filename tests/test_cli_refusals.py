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
magnitudes = [147.15]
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
