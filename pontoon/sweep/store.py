"""The sweep's output folder: a manifest, one Parquet file per finished batch, the summary files.

Layout of ``--out DIR``::

    sweep.json                  the manifest: writer, spec fingerprint, the spec, summary files
    parts/part-<first>-<uuid>.parquet   one per finished batch, one row per case
    envelope.csv, envelope.json the envelope summary (pontoon.sweep.envelope)
    figures/*.png               the figures (pontoon.sweep.figures)
    .sweep.lock                 held (flock) while a run writes

Rules (DESIGN.md: nothing of the user's is deleted or overwritten, nothing is written half):

- DIR must be new, empty, or a sweep folder of the same spec (its manifest's fingerprint); any
  other non-empty folder, or a sweep of another spec, is refused before any case runs.
- A batch is written to a hidden temporary file in ``parts/``, flushed to disk (fsync), then
  renamed into place: a part exists whole or not at all, so a killed run loses only the batches
  still being computed.  A rerun reads the case ids of the parts and skips them.
- Summary files are replaced only if they are the ones pontoon wrote (their SHA-256 is kept in
  the manifest); a file the user put in DIR is never touched.
"""
from __future__ import annotations

import fcntl
import hashlib
import json
import os
import uuid
from pathlib import Path

import pyarrow as pa
import pyarrow.compute as pc
import pyarrow.parquet as pq

from pontoon.errors import ValidationError
from pontoon.io.atomic import write_atomic
from pontoon.sweep.evaluate import PER_JOINT

MANIFEST = "sweep.json"
WRITER = "pontoon sweep"
LOCK = ".sweep.lock"
PARTS = "parts"
_TMP = ".tmp-"

_FLOAT_LISTS = {"lock_positive", "lock_negative", "displacement", "displacement_max",
                "displacement_min", "moment", "moment_abs_max"}
SCHEMA = pa.schema(
    [("case", pa.int64()), ("position", pa.int32()), ("magnitude", pa.float64()),
     ("sample", pa.int64()), ("events", pa.int32()), ("unlocks", pa.int32()),
     ("solves", pa.int32()), ("error", pa.string()), ("max_displacement", pa.float64()),
     ("max_displacement_joint", pa.int32()), ("max_abs_moment", pa.float64()),
     ("max_moment_joint", pa.int32()), ("min_freeboard", pa.float64())]
    + [(name, pa.list_(pa.float64() if name in _FLOAT_LISTS else
                       pa.int8() if name == "state" else pa.bool_())) for name in PER_JOINT])


def _atomic_write(path: Path, data: bytes) -> None:
    write_atomic(path, data, durable=True)


def _digest(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


class Store:
    """An open sweep folder (see the module docstring); ``with Store.open(...) as store``."""

    def __init__(self, folder: Path, manifest: dict, lock_fd: int):
        self.folder, self.manifest, self._lock = folder, manifest, lock_fd

    # -- opening ---------------------------------------------------------------------------
    @staticmethod
    def check(folder: str | Path, fingerprint: str, field: str = "--out") -> dict | None:
        """Refuse ``folder`` unless a sweep of ``fingerprint`` may write there; its manifest
        (None for a new or empty folder).  Nothing is written."""
        out = Path(folder)
        if out.exists() and not out.is_dir():
            raise ValidationError(field, str(out), "exists and is not a folder")
        if not out.exists():
            return None
        entries = sorted(p.name for p in out.iterdir() if p.name != LOCK)
        if not entries:
            return None
        if MANIFEST not in entries:
            shown = ", ".join(entries[:3]) + (", ..." if len(entries) > 3 else "")
            raise ValidationError(field, str(out), f"is a non-empty folder that is not a sweep's "
                                  f"(it holds {shown} and no {MANIFEST}); give a new or empty "
                                  "folder: nothing of yours is deleted or overwritten")
        try:
            manifest = json.loads((out / MANIFEST).read_text(encoding="utf-8"))
            ok = manifest.get("writer") == WRITER
        except (OSError, ValueError, AttributeError):
            ok = False
        if not ok:
            raise ValidationError(field, str(out), f"holds a {MANIFEST} that pontoon sweep did "
                                  "not write; give a new or empty folder")
        if manifest.get("fingerprint") != fingerprint:
            raise ValidationError(field, str(out), "holds a sweep of a different spec (or base "
                                  "case); its results are kept: give a new folder for this spec")
        return manifest

    @classmethod
    def open(cls, folder: str | Path, fingerprint: str, description: dict,
             field: str = "--out") -> "Store":
        """Check ``folder``, create it (and its manifest) if new, and hold its lock."""
        out = Path(folder)
        manifest = cls.check(out, fingerprint, field)
        out.mkdir(parents=True, exist_ok=True)
        fd = os.open(out / LOCK, os.O_RDWR | os.O_CREAT, 0o666)
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            os.close(fd)
            raise ValidationError(field, str(out), "is being written by another pontoon sweep "
                                  "(its lock is held); wait for it or use another folder") from None
        store = cls(out, None, fd)
        try:                     # a refusal or failure from here on lets go of the lock
            manifest = cls.check(out, fingerprint, field)      # again, under the lock
            if manifest is None:
                manifest = {"writer": WRITER, "fingerprint": fingerprint, "spec": description,
                            "files": {}}
                _atomic_write(out / MANIFEST, (json.dumps(manifest, indent=1, sort_keys=True)
                                               + "\n").encode())
            (out / PARTS).mkdir(exist_ok=True)
            # a killed run's unfinished batch (pontoon.io.atomic's temporary files; ".tmp-*" of
            # sweeps written before it)
            for stale in [*(out / PARTS).glob(".*.tmp"), *(out / PARTS).glob(_TMP + "*")]:
                stale.unlink()
        except BaseException:
            store.close()
            raise
        store.manifest = manifest
        return store

    def close(self) -> None:
        if self._lock is not None:
            fcntl.flock(self._lock, fcntl.LOCK_UN)
            os.close(self._lock)
            self._lock = None

    def __enter__(self) -> "Store":
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    # -- parts -------------------------------------------------------------------------------
    def part_files(self) -> list[Path]:
        return sorted((self.folder / PARTS).glob("part-*.parquet"))

    def done(self) -> set[int]:
        """The case ids already written."""
        ids: set[int] = set()
        for p in self.part_files():
            ids.update(pq.read_table(p, columns=["case"]).column("case").to_pylist())
        return ids

    def write_batch(self, rows: list[dict]) -> Path:
        """One finished batch, written whole (temporary file, fsync, rename)."""
        table = pa.Table.from_pylist(rows, schema=SCHEMA)
        sink = pa.BufferOutputStream()
        pq.write_table(table, sink)
        path = self.folder / PARTS / f"part-{rows[0]['case']:09d}-{uuid.uuid4().hex[:8]}.parquet"
        _atomic_write(path, sink.getvalue().to_pybytes())
        return path

    def table(self) -> pa.Table:
        """Every row written so far, sorted by case id."""
        return read(self.folder)

    # -- summary files -------------------------------------------------------------------------
    def write_files(self, files: dict[str, bytes]) -> None:
        """Write summary files (relative path -> bytes), each whole; refuse to replace a file
        that pontoon did not write (or that changed since)."""
        known = self.manifest.setdefault("files", {})
        for name in files:
            target = self.folder / name
            if target.is_symlink() or (target.exists() and (
                    not target.is_file() or _digest(target.read_bytes()) not in known.get(name, []))):
                raise ValidationError("--out", str(self.folder), f"{name} exists and is not the "
                                      "file pontoon sweep wrote there; move it away (it is not "
                                      "overwritten)")
        new = {name: _digest(data) for name, data in files.items()}
        for name, digest in new.items():     # old and new accepted while the files are replaced
            known[name] = sorted(set(known.get(name, [])) | {digest})
        self._save_manifest()
        for name, data in files.items():
            target = self.folder / name
            target.parent.mkdir(parents=True, exist_ok=True)
            _atomic_write(target, data)
        for name, digest in new.items():
            known[name] = [digest]
        self._save_manifest()

    def _save_manifest(self) -> None:
        _atomic_write(self.folder / MANIFEST,
                      (json.dumps(self.manifest, indent=1, sort_keys=True) + "\n").encode())


def read(folder: str | Path) -> pa.Table:
    """The rows of a finished (or partial) sweep folder, sorted by case id, without its lock."""
    parts = sorted((Path(folder) / PARTS).glob("part-*.parquet"))
    if not parts:
        return SCHEMA.empty_table()
    t = pa.concat_tables([pq.read_table(p, schema=SCHEMA) for p in parts])
    return t.take(pc.sort_indices(t, [("case", "ascending")]))
