"""An output folder that pontoon may write into without ever deleting what it did not write.

``pontoon reproduce --out DIR`` writes many files (report.md, report.html, figures/, tables/,
summary.json).  The rules (DESIGN.md, "Input that is wrong": nothing of the user's is deleted or
overwritten):

- DIR may be new, empty, or a folder that pontoon wrote before: one holding the marker file
  ``.pontoon-output.json``, which lists every file pontoon put there with its SHA-256.  Any other
  non-empty folder (a checkout, a home folder, ``.``) is refused before anything is computed.
- In a folder pontoon wrote before, a listed file whose contents changed since (the user edited
  it) is the user's now: the folder is refused, naming that file.  Files that are not listed
  (the user's notes beside the report) are never touched; a new file whose name they already
  hold is refused.
- Everything is first written whole into a staging folder inside DIR; only then are the files
  moved into place, each by one atomic rename, and the previous output's files that the new one
  does not have are removed (they are listed in the marker, unchanged, hence pontoon's).  A
  failure while staging leaves DIR as it was.  The marker is rewritten before the renames (it
  then accepts old and new contents) and after them, so an interrupted run can be repeated.
- DIR itself is never removed, renamed or re-created: its permissions, owner and inode stay.  The
  files get the usual mode (0666 less the umask), the folders 0777 less the umask.
"""
from __future__ import annotations

import hashlib
import json
import os
import shutil
import tempfile
from pathlib import Path, PurePosixPath

from pontoon.errors import ValidationError
from pontoon.io.atomic import usual_mode, write_atomic

MARKER = ".pontoon-output.json"
WRITER = "pontoon"
_STAGING = ".pontoon-staging-"


def _digest(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


def _file_digest(path: Path) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as fh:
        for block in iter(lambda: fh.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def _safe_relative(field: str, folder: Path, name: str) -> PurePosixPath:
    rel = PurePosixPath(name)
    if rel.is_absolute() or not rel.parts or any(p in ("", ".", "..") for p in rel.parts):
        raise ValidationError(field, f"{folder / MARKER}", f"lists {name!r}, which is not a file "
                              "inside the folder (the marker was not written by pontoon)")
    return rel


def _read_marker(field: str, folder: Path) -> dict[str, list[str]]:
    """The files a previous run listed in ``folder``'s marker: relative path -> accepted digests."""
    path = folder / MARKER
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
        files = data["files"]
        if data.get("writer") != WRITER or not isinstance(files, dict):
            raise ValueError
        listed = {str(_safe_relative(field, folder, k)): ([v] if isinstance(v, str) else list(v))
                  for k, v in files.items()}
    except ValidationError:
        raise
    except (OSError, ValueError, KeyError, TypeError):
        raise ValidationError(field, str(folder), f"holds a {MARKER} that pontoon did not write "
                              "(it cannot be read as pontoon's list of its files); nothing was "
                              "written") from None
    return listed


def check(folder: str | Path, field: str = "--out") -> dict[str, list[str]]:
    """Refuse ``folder`` unless pontoon may write into it; returns the files pontoon wrote there
    before (empty for a new or empty folder).  Call it before the long computation, and again
    (through :func:`replace_contents`) just before writing."""
    out = Path(folder)
    if not out.exists():
        if out.is_symlink():
            raise ValidationError(field, str(out), "is a dangling symbolic link")
        parent = out.absolute().parent
        while not parent.exists():
            parent = parent.parent
        if not parent.is_dir():
            raise ValidationError(field, str(out), f"cannot be created: {parent} is not a folder")
        if not os.access(parent, os.W_OK | os.X_OK):
            raise ValidationError(field, str(out), f"cannot be created: {parent} is not writable")
        return {}
    if not out.is_dir():
        raise ValidationError(field, str(out), "exists and is not a folder (pontoon writes a "
                              "folder of files there; nothing was written)")
    if not os.access(out, os.W_OK | os.X_OK):
        raise ValidationError(field, str(out), "is not a writable folder")
    entries = [p for p in out.iterdir() if not p.name.startswith(_STAGING)]
    if not entries:
        return {}
    if not (out / MARKER).is_file():
        shown = ", ".join(sorted(p.name for p in entries)[:3])
        raise ValidationError(field, str(out), f"is a non-empty folder that pontoon did not write "
                              f"(it holds {shown}{', ...' if len(entries) > 3 else ''} and no "
                              f"{MARKER}); give a new or empty folder: nothing of yours is ever "
                              "deleted or overwritten")
    listed = _read_marker(field, out)
    for name, digests in sorted(listed.items()):
        path = out / name
        if path.is_symlink() or (path.exists() and not path.is_file()):
            raise ValidationError(field, str(out), f"{name} is no longer the file pontoon wrote "
                                  "there; move it away or choose another folder")
        if path.exists() and _file_digest(path) not in digests:
            raise ValidationError(field, str(out), f"{name} was changed since pontoon wrote it; "
                                  "move it away or choose another folder (it is not overwritten)")
    return listed


def _write_marker(out: Path, files: dict[str, list[str]]) -> None:
    text = json.dumps({"writer": WRITER, "note": "files pontoon wrote here, with their SHA-256; "
                       "pontoon replaces only these", "files": files}, indent=1, sort_keys=True)
    write_atomic(out / MARKER, text + "\n")


def replace_contents(folder: str | Path, files: dict[str, bytes], field: str = "--out") -> Path:
    """Write ``files`` (relative POSIX path -> bytes) into ``folder`` under the rules of this
    module: whole, replacing pontoon's own earlier output there, touching nothing else."""
    out = Path(folder)
    file_mode, dir_mode = usual_mode(), usual_mode(folder=True)
    old = check(out, field)
    new = {str(_safe_relative(field, out, name)): data for name, data in files.items()}
    if MARKER in new:
        raise ValueError(f"{MARKER} is pontoon's marker, not an output file")
    for name in new:
        target = out / name
        if name not in old and (target.exists() or target.is_symlink()):
            raise ValidationError(field, str(out), f"{name} exists and pontoon did not write it; "
                                  "move it away or choose another folder (it is not overwritten)")
        for parent in PurePosixPath(name).parents:
            p = out / parent
            if str(parent) != "." and (p.exists() or p.is_symlink()) and not (p.is_dir() and
                                                                               not p.is_symlink()):
                raise ValidationError(field, str(out), f"{parent} exists and is not a folder")
    created = not out.exists()
    out.mkdir(parents=True, exist_ok=True)
    if created:
        os.chmod(out, dir_mode)
    stage = Path(tempfile.mkdtemp(prefix=_STAGING, dir=out))
    try:
        for name, data in new.items():
            path = stage / name
            path.parent.mkdir(parents=True, exist_ok=True)
            path.write_bytes(data)
            os.chmod(path, file_mode)
        digests = {name: _digest(data) for name, data in new.items()}
        both = {name: sorted(set(old.get(name, [])) | ({digests[name]} if name in digests else
                                                        set())) for name in set(old) | set(new)}
        _write_marker(out, both)
        for name in sorted(new):
            target = out / name
            for parent in reversed(PurePosixPath(name).parents):
                if str(parent) != "." and not (out / parent).is_dir():
                    (out / parent).mkdir()
                    os.chmod(out / parent, dir_mode)
            os.replace(stage / name, target)
        for name in sorted(set(old) - set(new)):      # pontoon's, unchanged (checked above)
            (out / name).unlink(missing_ok=True)
            for parent in PurePosixPath(name).parents:
                if str(parent) == "." or any((out / parent).iterdir()):
                    break
                (out / parent).rmdir()
        _write_marker(out, {name: [d] for name, d in digests.items()})
    finally:
        shutil.rmtree(stage, ignore_errors=True)
    return out
