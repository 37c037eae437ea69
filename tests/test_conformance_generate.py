"""The conformance suite's generator (pontoon/conformance/generate.py and the case builders
cases_clean, cases_bad, cases_legacy), on the parts that are cheap to run: two clean cases and
every bad-input case regenerated and compared byte for byte with the committed suite; the legacy
cases' input files and dialogues, one Fortran case run under gfortran, the PONTOON port's x87 and
IEEE variants of a generated case and the Appendix H transcription case, each against its
committed files; the command's refusal to replace a folder it did not write, its --check and
its rewrite.  The committed suite is the specification other ports are held to (its bytes are
its format), and its legacy expected outputs come from the transcribed originals under gfortran
and pcbasic (case.json "source"); the whole regeneration (about 2 minutes, with pcbasic) is
tests/test_conformance.py::test_regenerating_the_suite_from_the_originals_reproduces_it.
"""
from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest

from pontoon.conformance import cases_bad, cases_clean, cases_legacy, generate
from pontoon.conformance.suite import SUITE

CLEAN = ("clean_beams_half_hinged_rigid", "clean_table1_hinged")


def _files(folder: Path) -> dict[str, bytes]:
    return {str(p.relative_to(folder)): p.read_bytes() for p in sorted(folder.rglob("*"))
            if p.is_file()}


def _none(progress):
    return iter(())


def test_two_clean_cases_and_every_bad_case_regenerate_the_committed_suite(tmp_path, monkeypatch):
    """A beams case with the symmetric half (its cross-checks: half equals whole; its variants:
    three errata restored) and a rigid-modules case (the QP end state); every bad-input case."""
    every = cases_clean._cases()
    chosen = [c for c in every if c[0] in CLEAN]
    assert len(chosen) == 2
    monkeypatch.setattr(cases_clean, "_cases", lambda: chosen)
    monkeypatch.setattr(cases_legacy, "build", _none)
    said: list[str] = []
    ids = generate.generate(tmp_path, said.append)
    committed = json.loads((SUITE / "suite.json").read_text())
    bad = [c for c in committed["cases"] if c.startswith("bad_")]
    assert ids == [c[0] for c in chosen] + bad and len(bad) == 77
    assert said[:2] == [f"clean {c[0]}" for c in chosen]
    assert said[2:] == ["bad-input cases (tests/test_cli_errors.py)"]
    suite = json.loads((tmp_path / "suite.json").read_text())
    assert suite == {**committed, "cases": ids}
    for cid in ids:
        assert _files(tmp_path / "cases" / cid) == _files(SUITE / "cases" / cid), cid
    half = json.loads((tmp_path / "cases" / "clean_beams_half_hinged_rigid" / "case.json").read_text())
    assert set(half["cross_checks"]) == {"half_equals_whole"} and len(half["variants"]) == 3
    rigid = json.loads((tmp_path / "cases" / "clean_table1_hinged" / "case.json").read_text())
    assert set(rigid["cross_checks"]) == {"equilibrium", "qp_kkt_max", "qp_displacement"}


def test_the_legacy_cases_inputs_and_dialogues_are_the_committed_ones():
    specs = cases_legacy.fortran_cases()
    assert len(specs) == 15 and len({s[0] for s in specs}) == 15
    for cid, program, files, dialogue, what in specs:
        case = json.loads((SUITE / "cases" / cid / "case.json").read_text())
        assert (case["program"], case["description"]) == (program, what), cid
        for name, text in files.items():
            assert (SUITE / "cases" / cid / "input" / name).read_bytes() == text.encode("latin-1")
        assert (SUITE / "cases" / cid / "input" / "stdin.txt").read_bytes() == dialogue.encode()


def test_one_fortran_case_run_under_gfortran_gives_the_committed_expected_files(tmp_path):
    if shutil.which("gfortran") is None:
        pytest.skip("gfortran is not installed")
    from legacy import oracle
    exe = oracle.compile_fortran("HINGE", tmp_path)
    spec = next(s for s in cases_legacy.fortran_cases() if s[0] == "hinge_np3")
    case, data = cases_legacy._fortran_case(*spec, {"HINGE": exe})
    folder = SUITE / "cases" / "hinge_np3"
    assert case == json.loads((folder / "case.json").read_text())
    assert data == {k: v for k, v in _files(folder).items() if k != "case.json"}


def test_the_pontoon_port_s_variants_of_a_generated_case_are_the_committed_ones():
    folder = SUITE / "cases" / "pontoon_generated_case006"
    text = cases_legacy._decode("case006")["PONT.DAT"]
    assert (folder / "input" / "PONT.DAT").read_bytes() == text.encode("latin-1")
    for model in ("x87", "ieee"):
        assert cases_legacy._pontoon_port(text, "printed", model) == (
            folder / "variants" / f"PONT.OUT.{model}").read_bytes()


def test_the_appendix_h_transcription_case_is_the_committed_one():
    case, data = cases_legacy._appendix_h_thesis_case()
    folder = SUITE / "cases" / "pontoon_appendix_h_thesis"
    assert case == json.loads((folder / "case.json").read_text())
    assert data == {k: v for k, v in _files(folder).items() if k != "case.json"}


_BAD_BUILD = cases_bad.build


def _committed_run(cid: str, name: str):
    """A stand-in for oracle.run_basic: the original's output as the committed case holds it."""
    from legacy.oracle import OracleRun

    def run(program, inputs, stdin, source=None, timeout=None):
        data = (SUITE / "cases" / cid / "expected" / name).read_bytes()
        return OracleRun(program, 0, "", "", {name: data})
    return run


@pytest.mark.parametrize("cid", ["pontinput1_appendix_h", "pontoon_generated_case006"])
def test_the_pcbasic_cases_builders_give_the_committed_case_around_the_original_s_output(
        cid, monkeypatch):
    """The BASIC cases with the pcbasic run (minutes) replaced by its committed output: the
    builder adds the inputs, the ports' arithmetic variants where they differ from the original,
    the sources and options, and gives the committed case folder."""
    name = "PONT.DAT" if cid.startswith("pontinput1") else "PONT.OUT"
    monkeypatch.setattr(cases_legacy.oracle, "run_basic", _committed_run(cid, name))
    if cid.startswith("pontinput1"):
        case, data = cases_legacy._pontinput1_case()
    else:
        text = cases_legacy._decode("case006")["PONT.DAT"]
        case, data = cases_legacy._pontoon_case(
            cid, "PONTOON as printed on a generated PONT.DAT with locking and unlocking "
            "(tests/recordings/pcbasic_pontoon/case006.txt)", text.encode("latin-1"), False,
            "printed")
    folder = SUITE / "cases" / cid
    assert case == json.loads((folder / "case.json").read_text())
    assert data == {k: v for k, v in _files(folder).items() if k != "case.json"}


def _one_bad(progress):
    progress("one")
    yield next(_BAD_BUILD(lambda m: None))


def test_the_command_refuses_a_folder_it_did_not_write_then_checks_and_rewrites_a_suite(
        tmp_path, monkeypatch, capsys):
    monkeypatch.setattr(cases_legacy, "build", _none)
    monkeypatch.setattr(cases_clean, "build", _none)
    monkeypatch.setattr(cases_bad, "build", _one_bad)
    theirs = tmp_path / "theirs"
    (theirs / "cases").mkdir(parents=True)
    (theirs / "cases" / "mine.txt").write_text("the user's\n")
    assert generate.main(["--out", str(theirs)]) == 2
    err = capsys.readouterr().err
    assert err == (f"generate: error: --out {theirs}: holds a cases/ folder but no suite.json of a "
                   "pontoon conformance suite: refusing to replace what this command did not "
                   "write\n")
    assert _files(theirs) == {"cases/mine.txt": b"the user's\n"}
    # an older suite: its cases/ and suite.json are replaced, its README is kept
    ours = tmp_path / "ours"
    (ours / "cases" / "old_case").mkdir(parents=True)
    (ours / "suite.json").write_text('{"format": "pontoon conformance suite 1", "cases": []}\n')
    (ours / "README.md").write_text("kept\n")
    assert generate.main(["--out", str(ours)]) == 0
    first = next(_BAD_BUILD(lambda m: None))[0]["id"]
    assert capsys.readouterr().out == f"wrote 1 cases to {ours / 'cases'}\n"
    assert sorted(p.name for p in (ours / "cases").iterdir()) == [first]
    assert (ours / "README.md").read_text() == "kept\n"
    assert json.loads((ours / "suite.json").read_text())["cases"] == [first]
    assert generate.main(["--out", str(ours), "--check"]) == 0
    assert capsys.readouterr().out == "the suite is up to date\n"
    (ours / "cases" / first / "case.json").write_text("{}\n")
    (ours / "cases" / "extra").mkdir()
    (ours / "cases" / "extra" / "x").write_text("x")
    assert generate.main(["--out", str(ours), "--check"]) == 1
    assert capsys.readouterr().out.splitlines() == [f"only in {ours}: cases/extra/x",
                                                    f"differs: cases/{first}/case.json"]


@pytest.mark.parametrize("text", ["not json", '{"cases": []}', '["pontoon conformance suite"]',
                                  '{"format": "another suite"}'])
def test_a_suite_json_that_is_not_this_suite_s_is_not_taken_for_one(tmp_path, text):
    (tmp_path / "suite.json").write_text(text)
    assert generate._is_suite(tmp_path) is False
    (tmp_path / "suite.json").write_text('{"format": "pontoon conformance suite 1"}')
    assert generate._is_suite(tmp_path) is True


def test_every_clean_case_s_input_is_the_committed_one():
    """cases_clean._cases (the golden reference cases and the EXTRA ones written from their
    parameters): each case file as committed, description and all, without solving."""
    every = cases_clean._cases()
    committed = json.loads((SUITE / "suite.json").read_text())["cases"]
    assert [c[0] for c in every] == [c for c in committed if c.startswith("clean_")]
    for cid, what, text in every:
        folder = SUITE / "cases" / cid
        assert (folder / "input" / "case.toml").read_text() == text, cid
        assert json.loads((folder / "case.json").read_text())["description"] == what, cid


def test_the_generator_refuses_a_clean_case_whose_cross_checks_or_solve_fail(monkeypatch):
    """cases_clean.build: a clean case's expected result is the solver's own, so a failed
    cross-check (or a solve that does not exit 0) stops the generation, naming the case and the
    residual, instead of committing the result."""
    chosen = [c for c in cases_clean._cases() if c[0] == "clean_table1_hinged"]
    monkeypatch.setattr(cases_clean, "_cases", lambda: chosen)
    monkeypatch.setattr(cases_clean.crosscheck, "cross_checks",
                        lambda *a: {"equilibrium": 2e-9, "qp_kkt_max": 1e-12})
    with pytest.raises(RuntimeError, match=r"^clean_table1_hinged: cross-checks fail: "
                                           r"\{'equilibrium': 2e-09\}$"):
        list(cases_clean.build(lambda msg: None))
    import pontoon.cli
    monkeypatch.setattr(pontoon.cli, "main", lambda argv: 3)
    with pytest.raises(RuntimeError, match=r"^pontoon solve .*case\.toml exited 3$"):
        list(cases_clean.build(lambda msg: None))


def test_bad_cases_of_the_same_name_get_numbered_ids(monkeypatch):
    """cases_bad.build's ids are unique: a second and a third row of the same name (after the
    slug: case and punctuation dropped) get _2 and _3."""
    import types
    t = cases_bad._errors_module()
    rows = [("Lock angle 0", ("lock_positive = 0.01", "lock_positive = 0.0"), "f", "must be positive"),
            ("lock angle: 0", ("lock_positive = 0.01", "lock_positive = 0.0"), "f", "must be positive"),
            ("LOCK ANGLE 0", ("lock_positive = 0.01", "lock_positive = 0.0"), "f", "must be positive"),
            ("lock-angle 0", ("lock_positive = 0.01", "lock_positive = 0.0"), "f", "must be positive")]
    fake = types.SimpleNamespace(CASE_ERRORS=rows, DAT_ERRORS=[], FORTRAN_ERRORS=[], CASE=t.CASE,
                                 _edit=t._edit)
    monkeypatch.setattr(cases_bad, "_errors_module", lambda: fake)
    ids = [case["id"] for case, _ in cases_bad.build(lambda msg: None)]
    assert ids == ["bad_toml_lock_angle_0", "bad_toml_lock_angle__0", "bad_toml_lock_angle_0_2",
                   "bad_toml_lock_angle_0_3"]
