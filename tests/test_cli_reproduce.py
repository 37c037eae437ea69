"""``pontoon reproduce`` itself (pontoon/commands/reproduce.py), with the sections and the report
writer replaced by stand-ins so that it runs in milliseconds: an unknown --only refused with the
sections to choose from, a folder that is not an earlier reproduction refused before any section
runs, one progress line before and one after each section (the summary's first four plain
values), the report's line at the end, the order of --only kept, and the writer's refusals.
Before these only the 7-minute whole reproduction (tests/test_reproduce.py, outside the map's
entry for pontoon/commands/) ran the command past --list."""
from __future__ import annotations

import re
from types import SimpleNamespace

import pytest

import pontoon.reproduction.report as report_module
import pontoon.reproduction.sections as sections_module
from pontoon.cli import main
from pontoon.errors import ValidationError


@pytest.fixture
def fake(monkeypatch):
    """Two sections; each build records its call; write_report records what it was given."""
    built, written = [], []

    def section(key, summary):
        def build():
            built.append(key)
            return SimpleNamespace(key=key, summary=summary)
        return build
    monkeypatch.setattr(sections_module, "SECTIONS", {
        "first": ("The first section", section("first", {"a": 1, "flag": True, "b": 2.5, "t": "x",
                                                          "rows": [1, 2], "c": 3, "d": 4})),
        "second": ("The second section", section("second", {}))})

    def write(out, title, sections):
        written.append((out, title, [s.key for s in sections]))
        return out.parent / "where-it-was-written"      # the command prints what it is told
    monkeypatch.setattr(report_module, "write_report", write)
    return SimpleNamespace(built=built, written=written, monkeypatch=monkeypatch)


def _run(capsys, *argv):
    rc = main(["reproduce", *map(str, argv)])
    out, err = capsys.readouterr()
    return rc, out.splitlines(), err.splitlines()


def test_every_section_runs_in_order_with_a_line_before_and_after_it(tmp_path, capsys, fake):
    out = tmp_path / "rep"
    rc, lines, err = _run(capsys, "--out", out)
    assert (rc, err) == (0, [])
    assert fake.built == ["first", "second"]
    assert fake.written == [(out, "Articulations in floating arrays: the thesis reproduced",
                             ["first", "second"])]
    assert lines[0] == "[1/2] The first section ..."
    assert re.fullmatch(r"      done in \d+\.\d s  a=1, b=2\.5, t=x, c=3", lines[1]), lines[1]
    assert lines[2] == "[2/2] The second section ..."
    assert re.fullmatch(r"      done in \d+\.\d s  ", lines[3]), lines[3]
    where = re.escape(str(tmp_path / "where-it-was-written"))
    assert re.fullmatch(rf"report written to {where}/report\.md and report\.html "
                        r"\(\d+\.\d s in all\)", lines[4]), lines[4]
    assert len(lines) == 5


def test_only_runs_the_sections_named_in_their_order(tmp_path, capsys, fake):
    rc, lines, _ = _run(capsys, "--out", tmp_path / "rep", "--only", "second", "--only", "first")
    assert rc == 0 and fake.built == ["second", "first"]
    assert lines[0] == "[1/2] The second section ..." and lines[2] == "[2/2] The first section ..."
    assert fake.written[0][2] == ["second", "first"]


def test_an_unknown_section_is_refused_with_the_choices(tmp_path, capsys, fake):
    rc, lines, err = _run(capsys, "--out", tmp_path / "rep", "--only", "first", "--only", "third",
                          "--only", "fourth")
    assert (rc, lines) == (2, [])
    assert err == ["pontoon reproduce: --only 'third' is not a section; choose from first, second"]
    assert fake.built == [] and not (tmp_path / "rep").exists()


def test_a_folder_that_is_not_a_reproduction_is_refused_before_any_section(tmp_path, capsys, fake):
    out = tmp_path / "mine"
    out.mkdir()
    (out / "notes.txt").write_text("mine")
    rc, lines, err = _run(capsys, "--out", out)
    assert (rc, lines, fake.built) == (2, [], [])
    assert len(err) == 1 and err[0].startswith(f"pontoon reproduce: error: --out = '{out}': ")
    assert (out / "notes.txt").read_text() == "mine"


@pytest.mark.parametrize("failure,line", [
    (ValidationError("--out", "X", "holds report.md, which pontoon did not write"),
     "pontoon reproduce: error: --out = 'X': holds report.md, which pontoon did not write"),
    (OSError(28, "No space left on device"),
     "pontoon reproduce: error: --out = '{out}': cannot be written: No space left on device"),
])
def test_a_report_that_cannot_be_written_is_one_line_and_exit_2(tmp_path, capsys, fake, failure, line):
    def fail(out, title, sections):
        raise failure
    fake.monkeypatch.setattr(report_module, "write_report", fail)
    out = tmp_path / "rep"
    rc, lines, err = _run(capsys, "--out", out, "--only", "second")
    assert rc == 2 and err == [line.replace("{out}", str(out))]
    assert lines[0] == "[1/1] The second section ..."       # one section of the two asked for
    assert lines[-1].startswith("      done in ")         # the sections ran; nothing claims a report
