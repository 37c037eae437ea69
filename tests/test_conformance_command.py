"""``pontoon conformance`` against ports that are wrong in known ways, on single cheap cases of
the committed suite (conformance/cases/): what the command prints (the count line and one FAIL
line per failing case, naming the failed fields or the error, and the known difference that
explains it), the Markdown report's failure section, and the runner's verdict on a port that
exits non-zero, writes nothing, writes no JSON, or outlives its timeout.  The expected lines are
written from the command's documented format (pontoon/commands/conformance.py) and from each
case's committed case.json; before these, only the suite's whole runs (slow, left out of the
mutation map) reached the failure branches.
"""
from __future__ import annotations

import json
import shlex
import sys
from pathlib import Path

from pontoon.cli import main
from pontoon.conformance.runner import command_runner, run_case
from pontoon.conformance.suite import SUITE, load_suite

BAD = "bad_toml_unknown_key"         # expects exit 2, one line naming module.colour = 3
X87 = SUITE / "cases" / "pontinput1_appendix_h" / "variants" / "PONT.DAT.x87"


def _sh(script: str) -> str:
    return f"sh -c {shlex.quote(script)}"


def _run(capsys, exe: str, select: str, *extra: str) -> tuple[int, list[str], str]:
    rc = main(["conformance", "--exe", exe, "--select", select, "--quiet", "--jobs", "1", *extra])
    out, err = capsys.readouterr()
    return rc, out.splitlines(), err


def test_a_port_that_answers_a_bad_input_as_the_rules_say_passes(capsys):
    rc, out, err = _run(capsys, _sh("echo 'error: module.colour is unknown' >&2; exit 2"), BAD)
    assert (rc, err) == (0, "")
    assert out == ["1 of 1 cases pass, 0 fail (0 explained by a known difference)"]


def test_a_port_that_accepts_a_bad_input_silently_fails_on_exit_status_and_stderr(tmp_path,
                                                                                  capsys):
    md = tmp_path / "r.md"
    rc, out, _ = _run(capsys, "true", BAD, "--md", str(md))
    assert rc == 1
    assert out == ["0 of 1 cases pass, 1 fail (0 explained by a known difference)",
                   f"  FAIL {BAD}: exit_status, stderr"]
    text = md.read_text().splitlines()
    i = text.index("## Failures")
    assert text[i + 2:i + 6] == [f"### {BAD} (bad-input, pontoon-solve)", "",
                                 "case file: unknown key", ""]
    assert "| exit_status |  |  |  | 2 | 0 |  |" in text
    assert "| stderr |  |  |  | one line | 0 lines |  |" in text
    assert "**0 of 1 cases pass**; 1 fail (0 of them explained by a known difference)." in text
    assert "| bad-input | 0 | 1 | 0 |" in text


def test_a_port_that_writes_an_output_for_a_bad_input_fails_on_output(capsys):
    rc, out, _ = _run(capsys, _sh('echo x > "$1"; echo "error: no" >&2; exit 2') + " port {output}",
                      BAD)
    assert rc == 1 and out[1] == f"  FAIL {BAD}: output"


def test_a_port_that_cannot_be_started_fails_with_the_error(tmp_path, capsys):
    md = tmp_path / "r.md"
    rc, out, _ = _run(capsys, str(tmp_path / "no-such-port"), BAD, "--md", str(md))
    why = f"FileNotFoundError: [Errno 2] No such file or directory: '{tmp_path / 'no-such-port'}'"
    assert rc == 1 and out[1] == f"  FAIL {BAD}: {why}"
    assert f"Error: {why}" in md.read_text().splitlines()


def test_a_port_with_a_known_difference_is_told_which_one_explains_it(tmp_path, capsys):
    """A port that writes Appendix H's PONT.DAT with x87 doubles (the case's committed variant):
    it fails on PONT.DAT, and the variant "arithmetic x87" explains it (its case.json)."""
    md = tmp_path / "r.md"
    rc, out, _ = _run(capsys, f"cp {shlex.quote(str(X87))} {{workdir}}/PONT.DAT",
                      "pontinput1_appendix_h", "--md", str(md))
    assert rc == 1
    assert out == ["0 of 1 cases pass, 1 fail (1 explained by a known difference)",
                   "  FAIL pontinput1_appendix_h: PONT.DAT; explained by arithmetic x87"]
    case = json.loads((X87.parents[1] / "case.json").read_text())["variants"][0]
    assert (f"Explained by **arithmetic x87**: {case['explains']} ({case['reference']})"
            in md.read_text().splitlines())


def test_reports_that_cannot_be_written_are_refused_and_neither_is_written(tmp_path, capsys):
    md, js = tmp_path / "r.md", tmp_path / "missing" / "r.json"
    rc, out, err = _run(capsys, "true", BAD, "--md", str(md), "--json", str(js))
    assert rc == 2 and out == []
    assert err == (f"pontoon conformance: error: --json = '{js}': cannot be written: No such "
                   "file or directory (nothing was written)\n")
    assert list(tmp_path.iterdir()) == []


def test_a_clean_case_whose_port_exits_non_zero_and_writes_nothing():
    case = load_suite(select="clean_table1_hinged_rigid")[0]
    r = run_case(case, lambda job: (3, "", "starting\nno memory\n"))
    assert r.status == "fail"
    first, second = r.checks[0], r.checks[1]
    assert (first.field, first.status, first.expected, first.got, first.note) == (
        "exit_status", "fail", 0, 3, "no memory")
    # no result.json reads as None, which is not a JSON object
    assert (second.field, second.status, second.note) == ("result.json", "fail", "not a JSON object")
    assert r.explained_by == []


def test_a_legacy_case_whose_port_writes_no_file_is_told_so():
    case = load_suite(select="hinge_table1")[0]
    r = run_case(case, lambda job: (0, "", ""))
    by = {c.field: c for c in r.checks}
    assert r.status == "fail" and (by["fort.1"].status, by["fort.1"].note) == (
        "fail", "the port wrote no such output")


def test_a_clean_case_whose_port_writes_something_that_is_not_json():
    case = load_suite(select="clean_table1_hinged_rigid")[0]

    def port(job):
        Path(job["output"]).write_text("{not json")
        return 0, "", ""
    r = run_case(case, port)
    assert r.status == "fail"
    assert [(c.field, c.status, c.note) for c in r.checks] == [
        ("result.json", "fail", "not a JSON object")]


def test_a_port_that_outlives_its_timeout_is_stopped_and_told_so():
    run = command_runner(f"{shlex.quote(sys.executable)} -c 'import time; time.sleep(30)'", 0.5)
    case = load_suite(select=BAD)[0]
    r = run_case(case, run)
    by = {c.field: c for c in r.checks}
    assert r.status == "fail" and by["exit_status"].got == -1
    assert by["stderr"].got == "timed out after 0.5 s"


def test_the_markdown_cells_show_floats_to_four_digits_and_cut_long_text_at_sixty():
    """report._fmt: a float with 4 significant digits; text up to 60 characters whole, longer
    text cut to its first 57 and '...' (60 in all)."""
    from pontoon.conformance.report import _fmt
    assert _fmt(0.000123456) == "0.0001235" and _fmt(2.0) == "2" and _fmt(3) == "3"
    sixty = "x" * 59 + "y"
    assert _fmt(sixty) == sixty
    assert _fmt(sixty + "z") == "x" * 57 + "..."


def test_without_quiet_each_finished_case_is_a_progress_line_with_its_verdict(capsys):
    """stderr: ``[k/n] id: status`` as each case finishes (k counts them, in the order they
    finish), with the known difference that explains a failure."""
    rc = main(["conformance", "--exe", f"cp {shlex.quote(str(X87))} {{workdir}}/PONT.DAT",
               "--select", "pontinput1_appendix_h", "--jobs", "1"])
    assert rc == 1
    assert capsys.readouterr().err.splitlines() == [
        "[1/1] pontinput1_appendix_h: fail (explained: arithmetic x87)"]
    rc = main(["conformance", "--exe", "true", "--select", "bad_fortran_breadth", "--jobs", "2"])
    err = capsys.readouterr().err.splitlines()
    assert rc == 1 and [ln[:6] for ln in err] == ["[1/2] ", "[2/2] "]
    assert sorted(ln[6:] for ln in err) == ["bad_fortran_breadth_nan: fail",
                                            "bad_fortran_breadth_not_a_number: fail"]
