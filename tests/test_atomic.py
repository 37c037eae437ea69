"""pontoon.io.atomic: a file is written whole or not at all (DESIGN.md, "Input that is wrong":
nothing is written half); a failure while staging or renaming leaves the target as it was and no
temporary file beside it, and the failure reaches the caller."""
from __future__ import annotations

import os
import stat

import pytest

from pontoon.io import atomic
from pontoon.io.atomic import write_atomic


def _listing(folder):
    return sorted(p.name for p in folder.iterdir())


def test_text_is_written_as_utf8_with_the_usual_mode(tmp_path):
    target = tmp_path / "out.txt"
    write_atomic(target, "Δ = 1\n")
    assert target.read_bytes() == "Δ = 1\n".encode("utf-8")
    mask = os.umask(0)
    os.umask(mask)
    assert stat.S_IMODE(target.stat().st_mode) == 0o666 & ~mask
    write_atomic(target, b"\x00\xff", durable=True)
    assert target.read_bytes() == b"\x00\xff" and _listing(tmp_path) == ["out.txt"]


def test_a_failure_while_staging_leaves_the_target_and_no_temporary_file(tmp_path, monkeypatch):
    target = tmp_path / "out.txt"
    target.write_text("the user's\n")

    def fail(*a, **k):
        raise OSError(28, "No space left on device")
    monkeypatch.setattr(atomic.os, "chmod", fail)
    with pytest.raises(OSError, match="No space left"):
        write_atomic(target, "new\n")
    assert target.read_text() == "the user's\n" and _listing(tmp_path) == ["out.txt"]


def test_a_failure_of_the_rename_leaves_the_target_and_no_temporary_file(tmp_path, monkeypatch):
    target = tmp_path / "out.txt"
    target.write_text("the user's\n")

    def fail(*a, **k):
        raise OSError(18, "Invalid cross-device link")
    monkeypatch.setattr(atomic.os, "replace", fail)
    with pytest.raises(OSError, match="cross-device"):
        write_atomic(target, "new\n")
    assert target.read_text() == "the user's\n" and _listing(tmp_path) == ["out.txt"]
