"""The conformance suite (conformance/) and its runner (pontoon conformance).

* every case's expected output carries its source, and every tolerance its reason;
* regenerating the suite from the originals (gfortran, pcbasic) and the solver reproduces it;
* the project's own command line, run as an external --exe, passes the whole suite;
* a copy of the project with one coefficient changed fails, and the report names the cases and
  fields it breaks (and the erratum, where the change is one of the thesis's wrong decimals);
* the result schema accepts every expected result and rejects a broken one.
"""
from __future__ import annotations

import json
import os
import shlex
import shutil
import sys
from pathlib import Path

import pytest

from pontoon.conformance import compare, generate
from pontoon.conformance.runner import command_runner, run_case, run_suite
from pontoon.conformance.suite import SUITE, load_suite

ROOT = Path(__file__).resolve().parents[1]
ADAPTER = f"{shlex.quote(sys.executable)} -m pontoon.conformance.adapter {{job}}"
JOBS = max(2, os.cpu_count() or 1)


def _env(root: Path) -> dict:
    env = dict(os.environ)
    env["PYTHONPATH"] = str(root) + os.pathsep + env.get("PYTHONPATH", "")
    return env


def _runner(root: Path = ROOT):
    """The adapter of the project at ``root`` as an external command."""
    base = command_runner(ADAPTER)
    env = _env(root)

    def run(job):
        old = dict(os.environ)
        os.environ.update(env)
        try:
            return base(job)
        finally:
            os.environ.clear()
            os.environ.update(old)
    return run


def test_every_expected_output_carries_its_source_and_every_tolerance_its_reason():
    cases = load_suite()
    assert {c.kind for c in cases} == {"legacy", "clean", "bad-input"}
    for c in cases:
        for name, spec in c.outputs.items():
            assert spec["source"].strip(), (c.id, name)
            assert (c.folder / spec["file"]).is_file(), (c.id, name)
            if c.kind == "legacy":
                assert any(s in spec["source"] for s in ("gfortran", "pcbasic", "the thesis")), c.id
            if c.kind == "clean":
                assert "THIS SOLVER'S OWN" in spec["source"], c.id
        for name, tol in c.tolerances.items():
            assert tol.get("reason", "").strip(), (c.id, name)
        for v in c.variants:
            assert v["explains"].strip() and v["source"].strip() and (c.folder / v["file"]).is_file()
        if c.kind == "clean":
            data = json.loads((c.folder / "case.json").read_text())
            assert data["cross_checks"], c.id
        if c.kind == "bad-input":
            assert c.expect_error["source"] and c.expect_error["exit_status"] == 2


def test_regenerating_the_suite_from_the_originals_reproduces_it(tmp_path, fortran_exes, run_basic):
    # fortran_exes / run_basic: the oracle fixtures skip locally without gfortran or pcbasic
    # and fail under CI (tests/conftest.py)
    generate.generate(tmp_path, progress=lambda m: None)
    assert generate.differences(SUITE, tmp_path) == []


def test_the_projects_own_command_line_passes_the_whole_suite(fortran_exes, run_basic):
    results = run_suite(load_suite(), _runner(), jobs=JOBS)
    failed = {r.case.id: [c.as_dict() for c in r.checks if c.status == "fail"] or r.error
              for r in results if r.status != "pass"}
    assert failed == {}
    assert len(results) == len(load_suite())


def _copy_project(dest: Path) -> Path:
    for pkg in ("pontoon", "symbolic", "legacy", "golden"):
        shutil.copytree(ROOT / pkg, dest / pkg, ignore=shutil.ignore_patterns("__pycache__"))
    return dest


PLANT_01524 = '''

# PLANTED by tests/test_conformance.py: the printed .01524 restored in the derived coefficients
_matrices = DERIVED.matrices


def _planted(ends):
    A, B, p = _matrices(ends)
    if Ends(ends) == Ends.PINNED_FIXED:
        B = B.copy()
        B[2, 2] = _matrices(Ends.PINNED_PINNED)[1][2, 2] + .01524
    return A, B, p


DERIVED.matrices = _planted
'''


def test_a_planted_erratum_fails_and_the_report_names_cases_fields_and_the_erratum(tmp_path):
    copy = _copy_project(tmp_path / "copy")
    elements = copy / "pontoon" / "formulations" / "elements.py"
    elements.write_text(elements.read_text() + PLANT_01524)
    cases = load_suite(kinds=("clean",))
    results = run_suite(cases, _runner(copy), jobs=JOBS)
    failed = {r.case.id: r for r in results if r.status == "fail"}
    # every beam case with derived coefficients whose answer the decimal changes fails ...
    sensitive = {c.id for c in cases if any(v["name"].startswith("PONTOON:329/435")
                                            for v in c.variants)}
    assert sensitive and sensitive <= set(failed)
    for cid in sensitive:
        fields = {c.field for c in failed[cid].checks if c.status == "fail"}
        assert "joints[].displacement" in fields
        assert [e["name"] for e in failed[cid].explained_by] == ["PONTOON:329/435 .01524"]
    # ... the printed-coefficient beam cases fail too (their member end forces use the element
    # matrices, subroutines 6-9, which the plant changed), with no erratum to explain them ...
    printed = {c.id for c in cases if c.options["coefficients"] == "printed"
               and c.options["formulation"] == "beams"}
    assert set(failed) - sensitive == printed
    assert all(not failed[cid].explained_by for cid in printed)
    # ... and rigid modules, which have no element matrices, still pass
    assert all(r.status == "pass" for r in results if r.case.options["formulation"] ==
               "rigid-modules")


def test_a_changed_coefficient_that_no_erratum_explains_fails_unexplained(tmp_path):
    copy = _copy_project(tmp_path / "copy")
    printed = copy / "pontoon" / "formulations" / "printed.py"
    text = printed.read_text()
    assert "(3, 2, -3, -2, -3 / 35, 2)" in text
    printed.write_text(text.replace("(3, 2, -3, -2, -3 / 35, 2)", "(3, 2, -3, -2, -3 / 36, 2)"))
    cases = [c for c in load_suite(kinds=("clean",)) if c.options["coefficients"] == "printed"
             and c.options["formulation"] == "beams"]
    results = run_suite(cases, _runner(copy), jobs=JOBS)
    assert results and all(r.status == "fail" and not r.explained_by for r in results)


def test_a_port_that_writes_other_bytes_is_told_which_line_and_by_how_much(tmp_path):
    case = load_suite(select="hinge_table1")[0]

    def off_by_one_digit(job):
        status, out, err = _runner()(job)
        fort1 = Path(job["workdir"]) / "fort.1"
        fort1.write_text(fort1.read_text().replace("0.14715E+03", "0.14716E+03", 1))
        return status, out, err
    r = run_case(case, off_by_one_digit)
    bad = [c for c in r.checks if c.status == "fail"]
    assert r.status == "fail" and [c.field for c in bad] == ["fort.1"]
    assert bad[0].where.startswith("line ") and "only in their numbers" in bad[0].note


def test_a_port_with_x87_arithmetic_is_explained_not_just_failed():
    case = next(c for c in load_suite(select="pontoon_appendix_h") if c.id == "pontoon_appendix_h")

    def x87_port(job):
        from legacy import pontoon as port
        text = (Path(job["workdir"]) / "PONT.DAT").read_bytes().decode("latin-1")
        out, _ = port.run(text, masks="printed", arithmetic="x87")
        (Path(job["workdir"]) / "pont.out").write_bytes(out.encode("latin-1"))
        return 0, "", ""
    r = run_case(case, x87_port)
    assert r.status == "fail"
    assert [e["name"] for e in r.explained_by] == ["arithmetic x87"]


def test_result_schema_accepts_every_expected_result_and_rejects_a_broken_one():
    jsonschema = pytest.importorskip("jsonschema")
    schema = json.loads((SUITE / "schema" / "result.schema.json").read_text())
    validator = jsonschema.Draft202012Validator(schema)
    results = [json.loads((c.folder / c.outputs["result.json"]["file"]).read_text())
               for c in load_suite(kinds=("clean",))]
    for r in results:
        validator.validate(r)
    broken = json.loads(json.dumps(results[0]))
    broken["joints"][1]["state"] = "pin"
    assert not validator.is_valid(broken)
    broken = json.loads(json.dumps(results[0]))
    del broken["members"][0]["end_shears"]
    assert not validator.is_valid(broken)


def test_compare_result_holds_each_field_to_its_tolerance():
    case = load_suite(select="clean_table1_hinged_rigid")[0]
    exp = json.loads((case.folder / "expected" / "result.json").read_text())
    got = json.loads(json.dumps(exp))
    scale = max(abs(j["displacement"]) for j in exp["joints"])
    got["joints"][3]["displacement"] += 0.5e-9 * scale          # within 1e-9 of the scale
    assert all(c.status == "pass" for c in compare.compare_result(exp, got, case.tolerances))
    got["joints"][3]["displacement"] += 2e-9 * scale            # beyond it
    bad = [c for c in compare.compare_result(exp, got, case.tolerances) if c.status == "fail"]
    assert [c.field for c in bad] == ["joints[].displacement"] and bad[0].where == "joint 4"


@pytest.mark.parametrize("argv,text", [
    (["--exe", "x", "--kind", "nonsense"], "--kind"),
    (["--exe", "x", "--suite", "/nonexistent"], "--suite"),
    (["--exe", "x", "--select", "no-such-case"], "no case"),
    (["--exe", "x", "--jobs", "0"], "--jobs"),
])
def test_command_line_refusals(argv, text, capsys):
    from pontoon.cli import main
    assert main(["conformance", *argv]) == 2
    err = capsys.readouterr().err
    assert text in err and len(err.strip().splitlines()) == 1


def test_command_line_reports_in_json_and_markdown(tmp_path, capsys):
    from pontoon.cli import main
    js, md = tmp_path / "r.json", tmp_path / "r.md"
    old = os.environ.get("PYTHONPATH")
    os.environ["PYTHONPATH"] = str(ROOT) + (os.pathsep + old if old else "")
    try:
        status = main(["conformance", "--exe", ADAPTER, "--select", "clean_table1", "--json",
                       str(js), "--md", str(md), "--quiet"])
    finally:
        os.environ.pop("PYTHONPATH") if old is None else os.environ.update(PYTHONPATH=old)
    assert status == 0
    report = json.loads(js.read_text())
    assert report["summary"]["failed"] == 0 and report["summary"]["cases"] == 4
    assert "4 of 4 cases pass" in md.read_text()
