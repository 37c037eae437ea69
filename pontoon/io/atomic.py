"""Files written whole or not at all: the one writer every command uses.

A file is first written to a temporary file beside its target (same folder, so the final rename
cannot cross file systems), given the usual mode (0666 less the umask, not mkstemp's 0600) and
only then renamed over the target in one atomic step.  A failure at any point removes the
temporary file and leaves the target as it was (DESIGN.md, "Input that is wrong": nothing is
written half).  ``durable=True`` also flushes the data and the folder entry to disk, for files a
killed run must find complete (the sweep's parts and manifest, pontoon.sweep.store).
"""
from __future__ import annotations

import os
import tempfile
from pathlib import Path

from pontoon.errors import ValidationError


def usual_mode(folder: bool = False) -> int:
    """0666 (files) or 0777 (folders) less the process's umask."""
    mask = os.umask(0)
    os.umask(mask)
    return (0o777 if folder else 0o666) & ~mask


def _stage(target: Path, data: str | bytes, durable: bool) -> str:
    """``data`` in a temporary file beside ``target``, with the usual mode; its path."""
    fd, tmp = tempfile.mkstemp(dir=target.parent, prefix=f".{target.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as fh:
            fh.write(data.encode("utf-8") if isinstance(data, str) else data)
            if durable:
                fh.flush()
                os.fsync(fh.fileno())
        os.chmod(tmp, usual_mode())
    except BaseException:
        os.unlink(tmp)
        raise
    return tmp


def _sync_folder(folder: Path) -> None:
    fd = os.open(folder, os.O_RDONLY)
    try:
        os.fsync(fd)
    finally:
        os.close(fd)


def write_atomic(target: str | Path, data: str | bytes, durable: bool = False) -> None:
    """Replace ``target`` by ``data`` (text is written as UTF-8) in one rename; OSError if it
    cannot be written, with ``target`` unchanged."""
    target = Path(target)
    tmp = _stage(target, data, durable)
    try:
        os.replace(tmp, target)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise
    if durable:
        _sync_folder(target.parent)


def write_all(files: list[tuple[str, Path, str | bytes]]) -> None:
    """Write every ``(option, path, data)`` whole or none at all: every file is staged first and
    the renames follow only when all are staged (a failure of a later rename, after an earlier
    one succeeded, is the one case left).  ValidationError naming the option and the path if one
    cannot be written (nothing was written)."""
    staged: list[tuple[str, Path]] = []
    opt, target = "output", Path()
    try:
        for opt, target, data in files:
            staged.append((_stage(Path(target), data, durable=False), Path(target)))
        for (tmp, target), (opt, _, _) in zip(staged, files):
            os.replace(tmp, target)
    except OSError as exc:
        raise ValidationError(opt, str(target), f"cannot be written: {exc.strerror or exc} "
                              "(nothing was written)") from None
    finally:
        for tmp, _ in staged:
            if os.path.exists(tmp):
                os.unlink(tmp)
