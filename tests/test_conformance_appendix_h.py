"""The suite's Appendix H case (conformance/cases/pontoon_appendix_h_thesis: a PONT.OUT held to
the 300 fields the thesis prints, golden.appendix_h.compare) through ``pontoon conformance``
and through pontoon.conformance.compare.compare_appendix_h: before these, only the suite's whole
runs (left out of the mutation map as too slow) reached the runner's branch for it and the
comparison's verdicts.  The report that passes is the transcribed original's (legacy/pontoon.py,
--masks appendix-h, x87 arithmetic: what produced Appendix H), about a second to run."""
from __future__ import annotations

import shlex

import pytest

from pontoon.cli import main
from pontoon.conformance.compare import compare_appendix_h
from pontoon.conformance.suite import SUITE

CASE = "pontoon_appendix_h_thesis"


@pytest.fixture(scope="module")
def report() -> str:
    from legacy.pontoon import run
    dat = (SUITE / "cases" / CASE / "input" / "PONT.DAT").read_text(encoding="latin-1")
    return run(dat, masks="appendix-h", arithmetic="x87")[0]


def _planted(report: str) -> str:
    """Cycle 1, joint 1's deflection printed -0.000016 instead of the thesis's -0.000015."""
    line = "    1  -0.000015   0.000000    pin"
    assert report.count(line) == 1
    return report.replace(line, "    1  -0.000016   0.000000    pin")


def test_the_original_s_report_reproduces_every_printed_field(report):
    check, = compare_appendix_h(report.encode("latin-1"))
    assert (check.field, check.status, check.error, check.tolerance, check.where) == \
        ("appendix-h-fields", "pass", 0.0, 0.0, "")
    assert check.note == "300 of 300 printed fields reproduced"


def test_one_wrong_digit_names_its_cycle_field_and_thesis_line(report):
    check, = compare_appendix_h(_planted(report).encode("latin-1"))
    assert (check.status, check.error, check.tolerance) == ("fail", 1.0, 0.0)
    # golden/appendix_h.txt: line 5010, cycle 1, DEFL.Y of joint 1, printed -0.000015
    assert check.where == "cycle 1 DEFL.Y (thesis line 5010)"
    assert (check.expected, check.got) == ("-0.000015", "-0.000016")
    assert check.note == "299 of 300 printed fields reproduced"


def test_no_report_or_one_that_is_not_a_report_fails_saying_which(report):
    check, = compare_appendix_h(None)
    assert (check.status, check.note) == ("fail", "the port wrote no PONT.OUT")
    cut = report.replace("    1  -0.000015   0.000000    pin", "    7  -0.000015   0.000000    pin")
    check, = compare_appendix_h(cut.encode("latin-1"))
    assert check.status == "fail" and check.error is None
    assert check.note.startswith("cannot be read as a PONTOON report: ")


def _run(capsys, exe: str) -> tuple[int, list[str]]:
    rc = main(["conformance", "--exe", exe, "--select", CASE, "--quiet", "--jobs", "1"])
    return rc, capsys.readouterr().out.splitlines()


def test_pontoon_conformance_holds_a_port_s_pont_out_to_the_thesis_fields(tmp_path, capsys, report):
    good, bad = tmp_path / "good.out", tmp_path / "bad.out"
    good.write_text(report, encoding="latin-1")
    bad.write_text(_planted(report), encoding="latin-1")
    rc, out = _run(capsys, f"cp {shlex.quote(str(good))} {{workdir}}/pont.out")   # any case
    assert (rc, out) == (0, ["1 of 1 cases pass, 0 fail (0 explained by a known difference)"])
    rc, out = _run(capsys, f"cp {shlex.quote(str(bad))} {{workdir}}/PONT.OUT")
    assert (rc, out) == (1, ["0 of 1 cases pass, 1 fail (0 explained by a known difference)",
                             f"  FAIL {CASE}: appendix-h-fields"])
    rc, out = _run(capsys, "true")
    assert (rc, out[1]) == (1, f"  FAIL {CASE}: appendix-h-fields")
