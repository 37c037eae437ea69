"""pontoon.sweep.store line by line (its module docstring states the rules): which folders a sweep
may write into, what the manifest holds, how a batch is named and read back, which stale files a
reopened folder drops, and how the summary files are replaced (only the ones pontoon wrote, the
manifest knowing old and new digests while they are replaced).  Hand-made rows and folders; no
case is solved, so each test takes milliseconds."""
from __future__ import annotations

import hashlib
import json
import os

import pytest

from pontoon.errors import ValidationError
from pontoon.sweep import store
from pontoon.sweep.store import Store, read


def _row(case: int, position: int = 1) -> dict:
    """A row of the schema: case ``case`` at ``position``, one joint list of length 2."""
    return {"case": case, "position": position, "magnitude": 1.5 * case, "sample": case % 2,
            "events": 3, "unlocks": 1, "solves": 4, "error": "", "max_displacement": 0.25,
            "max_displacement_joint": 2, "max_abs_moment": 7.0, "max_moment_joint": 1,
            "min_freeboard": 0.1, "lock_positive": [0.01, 0.02], "lock_negative": [0.03, 0.04],
            "displacement": [0.1, 0.2], "displacement_max": [0.1, 0.25],
            "displacement_min": [-0.1, 0.0], "moment": [1.0, -2.0], "moment_abs_max": [3.0, 7.0],
            "state": [1, -1], "ever_locked": [True, False]}


def _refusal(folder, fingerprint="fp") -> str:
    with pytest.raises(ValidationError) as err:
        Store.check(folder, fingerprint)
    return str(err.value)


def test_a_new_folder_an_empty_one_and_one_holding_only_the_lock_may_be_written(tmp_path):
    assert Store.check(tmp_path / "new", "fp") is None
    (tmp_path / "empty").mkdir()
    assert Store.check(tmp_path / "empty", "fp") is None
    (tmp_path / "empty" / store.LOCK).write_text("")
    assert Store.check(tmp_path / "empty", "fp") is None
    assert not (tmp_path / "new").exists()          # check writes nothing


@pytest.mark.parametrize("names,shown", [
    (["b.txt"], "b.txt"),
    (["c", "a", "b"], "a, b, c"),
    (["d", "c", "b", "a"], "a, b, c, ..."),
    (["x", store.LOCK], "x"),                       # the lock is not counted as the user's
])
def test_a_folder_of_other_files_is_refused_naming_the_first_three(tmp_path, names, shown):
    folder = tmp_path / "out"
    folder.mkdir()
    for name in names:
        (folder / name).write_text("mine")
    assert _refusal(folder) == (f"--out = '{folder}': is a non-empty folder that is not a sweep's "
                                f"(it holds {shown} and no sweep.json); give a new or empty "
                                "folder: nothing of yours is deleted or overwritten")
    assert sorted(p.name for p in folder.iterdir()) == sorted(names)


@pytest.mark.parametrize("manifest", ['{"writer": "a spreadsheet", "fingerprint": "fp"}',
                                      '["pontoon sweep"]', "not json", '{"fingerprint": "fp"}'])
def test_a_manifest_pontoon_did_not_write_is_refused(tmp_path, manifest):
    (tmp_path / "sweep.json").write_text(manifest)
    assert _refusal(tmp_path) == (f"--out = '{tmp_path}': holds a sweep.json that pontoon sweep "
                                  "did not write; give a new or empty folder")


def test_a_sweep_of_another_spec_is_refused_and_one_of_this_spec_is_reopened(tmp_path):
    doc = {"writer": "pontoon sweep", "fingerprint": "abc", "spec": {"k": 1}, "files": {}}
    (tmp_path / "sweep.json").write_text(json.dumps(doc))
    assert _refusal(tmp_path, "abd") == (f"--out = '{tmp_path}': holds a sweep of a different "
                                         "spec (or base case); its results are kept: give a new "
                                         "folder for this spec")
    assert Store.check(tmp_path, "abc") == doc
    with pytest.raises(ValidationError, match=r"^results = "):
        Store.check(tmp_path, "abd", field="results")


def test_open_writes_the_manifest_once_and_keeps_it_on_reopening(tmp_path):
    folder = tmp_path / "a" / "b"                  # parents are created
    with Store.open(folder, "fp1", {"what": "first"}) as s:
        assert s.manifest == {"writer": "pontoon sweep", "fingerprint": "fp1",
                              "spec": {"what": "first"}, "files": {}}
    on_disk = json.loads((folder / "sweep.json").read_text())
    assert on_disk == s.manifest
    assert (folder / "parts").is_dir() and (folder / ".sweep.lock").exists()
    with Store.open(folder, "fp1", {"what": "second"}) as s2:
        assert s2.manifest["spec"] == {"what": "first"}      # the folder's own, not rewritten
    assert json.loads((folder / "sweep.json").read_text()) == on_disk


def test_reopening_drops_a_killed_run_s_temporary_parts_and_keeps_the_finished_ones(tmp_path):
    with Store.open(tmp_path, "fp", {}) as s:
        kept = s.write_batch([_row(0)])
    parts = tmp_path / "parts"
    for stale in (".part-000000001-x.parquet.abc.tmp", ".tmp-part-2"):
        (parts / stale).write_bytes(b"half")
    (parts / "notes.txt").write_text("not a temporary file")
    with Store.open(tmp_path, "fp", {}):
        pass
    assert sorted(p.name for p in parts.iterdir()) == sorted([kept.name, "notes.txt"])


def test_close_releases_the_lock_once(tmp_path):
    s = Store.open(tmp_path, "fp", {})
    s.close()
    s.close()                                       # a second close does nothing
    assert s._lock is None
    with Store.open(tmp_path, "fp", {}):            # the folder can be opened again
        pass


def test_batches_are_named_by_their_first_case_and_read_back_sorted(tmp_path):
    with Store.open(tmp_path, "fp", {}) as s:
        late = s.write_batch([_row(13, 4), _row(12, 3)])      # a batch's rows in any order
        early = s.write_batch([_row(0), _row(1, 2)])
        assert s.done() == {0, 1, 12, 13}
        assert [p.name for p in s.part_files()] == sorted([late.name, early.name])
        table = s.table()
    for path, first in ((late, 13), (early, 0)):       # the first row's case
        head, case, tail = path.name.split("-")
        assert head == "part" and case == f"{first:09d}" and len(tail) == len("01234567.parquet")
        assert tail.endswith(".parquet") and all(c in "0123456789abcdef" for c in tail[:8])
    assert table.column("case").to_pylist() == [0, 1, 12, 13]
    assert table.column("position").to_pylist() == [1, 2, 3, 4]
    assert table.column("magnitude").to_pylist() == [0.0, 1.5, 18.0, 19.5]
    assert table.column("state").to_pylist() == [[1, -1]] * 4
    assert table.column("ever_locked").to_pylist() == [[True, False]] * 4
    assert table.column("moment").to_pylist() == [[1.0, -2.0]] * 4
    assert read(tmp_path).equals(table)
    assert read(tmp_path / "nowhere").num_rows == 0


def _digest(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


def test_summary_files_are_written_whole_and_recorded_by_their_digest(tmp_path):
    with Store.open(tmp_path, "fp", {}) as s:
        s.write_files({"envelope.csv": b"a,b\n", "figures/one.png": b"png1"})
        assert (tmp_path / "figures" / "one.png").read_bytes() == b"png1"
        manifest = json.loads((tmp_path / "sweep.json").read_text())
        assert manifest["files"] == {"envelope.csv": [_digest(b"a,b\n")],
                                     "figures/one.png": [_digest(b"png1")]}
        s.write_files({"envelope.csv": b"a,b\n1,2\n"})          # its own file: replaced
        assert (tmp_path / "envelope.csv").read_bytes() == b"a,b\n1,2\n"
        manifest = json.loads((tmp_path / "sweep.json").read_text())
        assert manifest["files"]["envelope.csv"] == [_digest(b"a,b\n1,2\n")]
        assert manifest["files"]["figures/one.png"] == [_digest(b"png1")]


@pytest.mark.parametrize("make", ["user file", "changed", "folder", "symlink", "dangling symlink",
                                  "symlink to pontoon's bytes"])
def test_a_summary_file_pontoon_did_not_write_is_refused_and_left_alone(tmp_path, make):
    with Store.open(tmp_path, "fp", {}) as s:
        s.write_files({"envelope.csv": b"pontoon's\n"})
        target = tmp_path / "envelope.json"
        if make == "user file":
            target.write_text("the user's\n")
        elif make == "changed":
            target = tmp_path / "envelope.csv"
            target.write_text("edited by the user\n")
        elif make == "folder":
            target.mkdir()
        elif make == "symlink":
            (tmp_path / "elsewhere").write_text("the user's\n")
            target.symlink_to(tmp_path / "elsewhere")
        elif make == "dangling symlink":        # exists() is False: the link itself is the user's
            target.symlink_to(tmp_path / "nowhere")
        else:                                   # the bytes are known, but the link is the user's
            target = tmp_path / "envelope.csv"
            (tmp_path / "elsewhere").write_text("pontoon's\n")
            target.unlink()
            target.symlink_to(tmp_path / "elsewhere")
        before = json.loads((tmp_path / "sweep.json").read_text())
        with pytest.raises(ValidationError) as err:
            s.write_files({"envelope.csv": b"new\n", "envelope.json": b"{}\n"})
        assert str(err.value) == (f"--out = '{tmp_path}': {target.name} exists and is not the "
                                  "file pontoon sweep wrote there; move it away (it is not "
                                  "overwritten)")
        assert json.loads((tmp_path / "sweep.json").read_text()) == before
        if make in ("user file", "changed"):
            assert target.read_text() in ("the user's\n", "edited by the user\n")
        if make != "changed":          # nothing was written: not even the file it could replace
            assert (tmp_path / "envelope.csv").read_bytes() == b"pontoon's\n"
        if "symlink" in make:
            assert target.is_symlink()
        if make == "symlink":
            assert (tmp_path / "elsewhere").read_text() == "the user's\n"


def test_while_a_summary_file_is_replaced_the_manifest_knows_its_old_and_new_digest(tmp_path,
                                                                                   monkeypatch):
    """A run killed between the manifest's save and the file's rename leaves a file whose digest
    the manifest knows, either way, so the next run may replace it."""
    with Store.open(tmp_path, "fp", {}) as s:
        s.write_files({"envelope.csv": b"old\n"})
        real = store._atomic_write

        def killed(path, data):
            if path.name == "envelope.csv":
                raise KeyboardInterrupt
            real(path, data)
        monkeypatch.setattr(store, "_atomic_write", killed)
        with pytest.raises(KeyboardInterrupt):
            s.write_files({"envelope.csv": b"new\n"})
    manifest = json.loads((tmp_path / "sweep.json").read_text())
    assert manifest["files"]["envelope.csv"] == sorted([_digest(b"old\n"), _digest(b"new\n")])
    monkeypatch.setattr(store, "_atomic_write", real)
    with Store.open(tmp_path, "fp", {}) as s:
        s.write_files({"envelope.csv": b"newer\n"})
    assert (tmp_path / "envelope.csv").read_bytes() == b"newer\n"
    assert os.path.exists(tmp_path / "sweep.json")


def test_the_folder_is_checked_again_once_its_lock_is_held(tmp_path, monkeypatch):
    """Another sweep may write the folder while this one waits for the lock: the check before the
    lock is repeated under it, and this sweep is refused."""
    real = store.fcntl.flock

    def another_sweep_first(fd, op):
        if op & store.fcntl.LOCK_EX:
            (tmp_path / "sweep.json").write_text(json.dumps({"writer": "pontoon sweep",
                                                             "fingerprint": "other"}))
        real(fd, op)
    monkeypatch.setattr(store.fcntl, "flock", another_sweep_first)
    fds = len(os.listdir("/proc/self/fd"))
    with pytest.raises(ValidationError, match="holds a sweep of a different spec"):
        Store.open(tmp_path, "fp", {})
    assert json.loads((tmp_path / "sweep.json").read_text())["fingerprint"] == "other"
    assert len(os.listdir("/proc/self/fd")) == fds      # the refused open let go of its lock
    monkeypatch.setattr(store.fcntl, "flock", real)
    (tmp_path / "sweep.json").unlink()
    with Store.open(tmp_path, "fp", {}):                # nothing of this process holds it
        pass
