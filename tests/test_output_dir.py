"""Issue 12 finding 1: ``pontoon reproduce --out DIR`` never deletes or overwrites what pontoon did
not write (pontoon/io/output_dir.py).  Before the fix, ``--out .`` in a scratch folder removed the
user's keep.txt and sub/, exited 0 and reset the folder's mode to 0700."""
from __future__ import annotations

import hashlib
import json
import os
import stat
import subprocess
import sys
from pathlib import Path

import pytest

from pontoon.cli import main
from pontoon.errors import ValidationError
from pontoon.io.output_dir import MARKER, check, replace_contents
from pontoon.reproduction.report import Section, Table, write_report


def _user_folder(tmp_path: Path) -> Path:
    folder = tmp_path / "mine"
    (folder / "sub").mkdir(parents=True)
    (folder / "keep.txt").write_text("my notes\n")
    (folder / "sub" / "data.csv").write_text("1,2\n")
    os.chmod(folder, 0o750)
    return folder


def _snapshot(folder: Path) -> dict:
    return {str(p.relative_to(folder)): (p.read_bytes() if p.is_file() else None,
                                         stat.S_IMODE(p.stat().st_mode))
            for p in sorted(folder.rglob("*"))} | {".": stat.S_IMODE(folder.stat().st_mode)}


def _sections(text: str) -> list[Section]:
    return [Section("s", "S", [text], [Table("t", ["a"], [[1]])])]


def test_reproduce_into_a_users_folder_is_refused_before_anything_runs(tmp_path, capsys):
    folder = _user_folder(tmp_path)
    before = _snapshot(folder)
    assert main(["reproduce", "--out", str(folder)]) == 2
    captured = capsys.readouterr()
    assert captured.out == ""                       # refused before the first section started
    assert captured.err.count("\n") == 1
    assert f"--out = '{folder}'" in captured.err
    assert "non-empty folder that pontoon did not write" in captured.err
    assert _snapshot(folder) == before


def test_reproduce_out_dot_in_a_scratch_folder_deletes_nothing(tmp_path):
    """The issue's case, as a real process: ``--out .`` in a folder holding keep.txt and sub/."""
    folder = _user_folder(tmp_path)
    before = _snapshot(folder)
    proc = subprocess.run([sys.executable, "-m", "pontoon.cli", "reproduce", "--out", "."],
                          cwd=folder, capture_output=True, text=True, timeout=120)
    assert proc.returncode == 2 and "Traceback" not in proc.stderr
    assert "--out = '.'" in proc.stderr and proc.stderr.count("\n") == 1
    assert _snapshot(folder) == before


def test_an_empty_folder_keeps_its_mode_and_files_get_the_usual_mode(tmp_path):
    folder = tmp_path / "empty"
    folder.mkdir()
    os.chmod(folder, 0o751)
    old = os.umask(0o022)
    try:
        write_report(folder, "T", _sections("first"))
    finally:
        os.umask(old)
    assert stat.S_IMODE(folder.stat().st_mode) == 0o751
    for p in folder.rglob("*"):
        assert stat.S_IMODE(p.stat().st_mode) == (0o755 if p.is_dir() else 0o644), p
    assert json.loads((folder / MARKER).read_text())["writer"] == "pontoon"


def test_an_earlier_reproduction_is_replaced_and_the_users_files_beside_it_stay(tmp_path):
    out = tmp_path / "rep"
    replace_contents(out, {"report.md": b"one", "figures/a.png": b"A", "figures/old.png": b"O"})
    (out / "notes.txt").write_text("mine")          # the user's file beside the report
    replace_contents(out, {"report.md": b"two", "figures/a.png": b"B"})
    assert (out / "report.md").read_bytes() == b"two"
    assert (out / "figures" / "a.png").read_bytes() == b"B"
    assert not (out / "figures" / "old.png").exists()     # pontoon's own, no longer written
    assert (out / "notes.txt").read_text() == "mine"
    assert sorted(p.name for p in out.iterdir()) == [MARKER, "figures", "notes.txt", "report.md"]


def test_a_file_the_user_edited_in_an_earlier_reproduction_is_not_overwritten(tmp_path):
    out = tmp_path / "rep"
    replace_contents(out, {"report.md": b"one"})
    (out / "report.md").write_text("my edits")
    with pytest.raises(ValidationError, match="report.md was changed since pontoon wrote it"):
        replace_contents(out, {"report.md": b"two"})
    assert (out / "report.md").read_text() == "my edits"


def test_a_users_file_in_the_way_of_a_new_output_file_is_not_overwritten(tmp_path):
    out = tmp_path / "rep"
    replace_contents(out, {"report.md": b"one"})
    (out / "summary.json").write_text("mine")
    with pytest.raises(ValidationError, match="summary.json exists and pontoon did not write it"):
        replace_contents(out, {"report.md": b"two", "summary.json": b"{}"})
    assert (out / "summary.json").read_text() == "mine"
    assert (out / "report.md").read_bytes() == b"one"      # nothing written half


@pytest.mark.parametrize("marker", ["not json", '{"files": {"../../etc": "x"}, "writer": "pontoon"}',
                                    '{"files": {}}'])
def test_a_forged_or_foreign_marker_does_not_open_a_folder(tmp_path, marker):
    folder = _user_folder(tmp_path)
    (folder / MARKER).write_text(marker)
    before = _snapshot(folder)
    with pytest.raises(ValidationError):
        check(folder)
    assert _snapshot(folder) == before


def test_a_failure_while_staging_leaves_the_earlier_output_as_it_was(tmp_path, monkeypatch):
    out = tmp_path / "rep"
    write_report(out, "T", _sections("first"))
    before = _snapshot(out)

    def broken(self, data):
        raise OSError(28, "No space left on device")
    monkeypatch.setattr(Path, "write_bytes", broken)
    with pytest.raises(OSError):
        write_report(out, "T", _sections("second"))
    monkeypatch.undo()
    assert _snapshot(out) == before


def test_a_file_given_as_out_is_refused(tmp_path, capsys):
    target = tmp_path / "report.txt"
    target.write_text("mine")
    assert main(["reproduce", "--out", str(target)]) == 2
    assert "exists and is not a folder" in capsys.readouterr().err
    assert target.read_text() == "mine"


# --- the refusals of check() and replace_contents() that no test reached (the coverage map):
# each names the field, the folder and the rule, and leaves the disk as it was
def _refused(out, rule: str, field: str = "--out", files=None) -> None:
    with pytest.raises(ValidationError) as exc:
        if files is None:
            check(out, field)
        else:
            replace_contents(out, files, field)
    assert (exc.value.field, exc.value.value, exc.value.rule) == (field, str(out), rule)


def test_a_dangling_symbolic_link_as_out_is_refused_and_kept(tmp_path):
    out = tmp_path / "link"
    out.symlink_to(tmp_path / "nowhere")
    _refused(out, "is a dangling symbolic link", field="--plot-dir")
    assert out.is_symlink() and not (tmp_path / "nowhere").exists()


def test_a_new_out_under_a_file_is_refused_naming_the_file(tmp_path):
    (tmp_path / "notes.txt").write_text("mine")
    out = tmp_path / "notes.txt" / "a" / "rep"
    _refused(out, f"cannot be created: {tmp_path / 'notes.txt'} is not a folder")
    assert (tmp_path / "notes.txt").read_text() == "mine"


def test_a_new_out_whose_nearest_existing_parent_is_not_writable_is_refused(tmp_path, monkeypatch):
    """The nearest folder that exists is the one asked (the tests run as root, for whom every
    folder is writable: ``os.access`` answers no for that folder alone)."""
    import pontoon.io.output_dir as od
    asked = []

    def access(path, mode):
        asked.append(Path(path))
        return Path(path) != tmp_path
    monkeypatch.setattr(od.os, "access", access)
    _refused(tmp_path / "a" / "b", f"cannot be created: {tmp_path} is not writable")
    assert asked == [tmp_path] and not (tmp_path / "a").exists()


def test_an_existing_out_that_is_not_writable_is_refused(tmp_path, monkeypatch):
    import pontoon.io.output_dir as od
    out = tmp_path / "rep"
    out.mkdir()
    monkeypatch.setattr(od.os, "access", lambda path, mode: Path(path) != out)
    _refused(out, "is not a writable folder")
    _refused(out, "is not a writable folder", files={"report.md": b"x"})
    assert list(out.iterdir()) == []


def test_a_listed_file_replaced_by_a_folder_or_a_link_is_refused_and_kept(tmp_path):
    out = tmp_path / "rep"
    replace_contents(out, {"report.md": b"one", "tables/t.csv": b"1\n"})
    (out / "report.md").unlink()
    (out / "report.md").mkdir()
    (out / "report.md" / "mine.txt").write_text("mine")
    _refused(out, "report.md is no longer the file pontoon wrote there; move it away or choose "
             "another folder")
    assert (out / "report.md" / "mine.txt").read_text() == "mine"
    (out / "report.md" / "mine.txt").unlink()
    (out / "report.md").rmdir()
    (out / "report.md").symlink_to(tmp_path / "elsewhere")
    _refused(out, "report.md is no longer the file pontoon wrote there; move it away or choose "
             "another folder")


def test_the_marker_is_not_an_output_file(tmp_path):
    with pytest.raises(ValueError, match=r"\.pontoon-output\.json is pontoon's marker"):
        replace_contents(tmp_path / "rep", {MARKER: b"{}"})
    assert not (tmp_path / "rep").exists()


def test_a_new_file_under_a_users_file_is_refused_by_the_parent_s_name(tmp_path):
    out = tmp_path / "rep"
    replace_contents(out, {"report.md": b"one"})
    (out / "tables").write_text("mine")
    _refused(out, "tables exists and is not a folder", files={"tables/t.csv": b"1\n"})
    assert (out / "tables").read_text() == "mine" and (out / "report.md").read_bytes() == b"one"


def test_an_earlier_output_s_emptied_subfolders_are_removed_and_the_users_kept(tmp_path):
    """A file of the earlier output that the new one lacks is removed, and so is each folder it
    leaves empty (pontoon made it); a folder that still holds a user's file stays."""
    out = tmp_path / "rep"
    replace_contents(out, {"report.md": b"one", "figures/a/f.png": b"p", "tables/t.csv": b"1"})
    (out / "tables" / "mine.txt").write_text("mine")
    replace_contents(out, {"report.md": b"two"})
    assert not (out / "figures").exists()
    assert sorted(p.name for p in (out / "tables").iterdir()) == ["mine.txt"]
    assert json.loads((out / MARKER).read_text())["files"] == {
        "report.md": [hashlib.sha256(b"two").hexdigest()]}
