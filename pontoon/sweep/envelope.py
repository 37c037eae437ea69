"""The envelope of a sweep: per joint the extremes over all cases, and how likely each joint locks.

From the rows of pontoon.sweep.evaluate (cases that failed are counted, not enveloped):

- per joint: the largest displacement (+ down) and the largest uplift over every case and load
  path, the largest |moment|, the fraction of cases in which the joint locks at some point of
  the load path (``p_lock``) and is locked at the end (``p_locked_end``);
- per load position and magnitude: cases, the largest displacement and |moment|, the least
  freeboard, the mean number of events and the failed cases.
"""
from __future__ import annotations

import csv
import io
import json
from dataclasses import dataclass

import numpy as np
import pyarrow as pa
import pyarrow.compute as pc


def per_joint(table: pa.Table, name: str) -> np.ndarray:
    """The list column ``name`` as a (rows, joints) array."""
    col = table.column(name).combine_chunks()
    if len(col) == 0:
        return np.zeros((0, 0))
    flat = pc.list_flatten(col).to_numpy(zero_copy_only=False)
    return flat.reshape(len(col), -1)


@dataclass
class Envelope:
    """See the module docstring; arrays per joint 1..n+1 (``x``: their positions along the
    structure), ``by_load``: rows (position, magnitude, cases, max displacement, max |moment|,
    min freeboard, mean events, failed)."""

    cases: int
    failed: int
    total: int
    x: np.ndarray
    displacement_max: np.ndarray
    displacement_min: np.ndarray
    moment_abs_max: np.ndarray
    p_lock: np.ndarray
    p_locked_end: np.ndarray
    by_load: list[list]

    @property
    def worst(self) -> int | None:
        """0-based point of the largest displacement (None without a solved case)."""
        if not self.cases or not np.isfinite(self.displacement_max).any():
            return None
        return int(np.nanargmax(self.displacement_max))

    def to_json(self) -> dict:
        arr = {k: [None if not np.isfinite(v) else float(v) for v in getattr(self, k)]
               for k in ("x", "displacement_max", "displacement_min", "moment_abs_max",
                         "p_lock", "p_locked_end")}
        worst = None
        if self.cases and np.isfinite(self.displacement_max).any():
            worst = int(np.nanargmax(self.displacement_max))
        return {"cases": self.cases, "failed": self.failed, "total": self.total,
                "max_displacement": arr["displacement_max"][worst] if worst is not None else None,
                "max_displacement_joint": worst + 1 if worst is not None else None,
                "max_abs_moment": max((v for v in arr["moment_abs_max"] if v is not None),
                                      default=None),
                "joints": arr,
                "by_load": [dict(zip(BY_LOAD_COLUMNS, r)) for r in self.by_load]}

    def joints_csv(self) -> bytes:
        """Per joint (a chain), or per module then per slot (a mat: two tables in one file)."""
        buf = io.StringIO()
        w = csv.writer(buf)
        points = (self.x, self.displacement_max, self.displacement_min)
        slots = (self.moment_abs_max, self.p_lock, self.p_locked_end)
        if len(self.x) == len(self.moment_abs_max):
            w.writerow(["joint", "x", "displacement_max", "displacement_min", "moment_abs_max",
                        "p_lock", "p_locked_end"])
            for j in range(len(self.x)):
                w.writerow([j + 1] + [repr(float(a[j])) for a in points + slots])
            return buf.getvalue().encode()
        w.writerow(["module", "x", "displacement_max", "displacement_min"])
        for j in range(len(self.x)):
            w.writerow([j + 1] + [repr(float(a[j])) for a in points])
        w.writerow(["slot", "connector", "rotation", "moment_abs_max", "p_lock", "p_locked_end"])
        for k in range(len(self.moment_abs_max)):
            w.writerow([k + 1, k // 2 + 1, ("bending", "twist")[k % 2]]
                       + [repr(float(a[k])) for a in slots])
        return buf.getvalue().encode()

    def by_load_csv(self) -> bytes:
        buf = io.StringIO()
        w = csv.writer(buf)
        w.writerow(BY_LOAD_COLUMNS)
        w.writerows(self.by_load)
        return buf.getvalue().encode()


BY_LOAD_COLUMNS = ["position", "magnitude", "cases", "max_displacement", "max_abs_moment",
                   "min_freeboard", "mean_events", "failed"]


def envelope(table: pa.Table, structure, total: int) -> Envelope:
    """The envelope of the rows ``table`` of a sweep over ``structure`` (``total`` cases)."""
    from pontoon.sweep.layouts import layout_of

    ok = table.filter(pc.equal(table.column("error"), ""))
    layout = layout_of(structure)
    if ok.num_rows:
        wmax = per_joint(ok, "displacement_max").max(axis=0)
        wmin = per_joint(ok, "displacement_min").min(axis=0)
        mabs = per_joint(ok, "moment_abs_max").max(axis=0)
        p_lock = per_joint(ok, "ever_locked").mean(axis=0)
        p_end = (per_joint(ok, "state") != 0).mean(axis=0)
    else:
        wmax = wmin = np.full(layout.points(), np.nan)
        mabs = p_lock = p_end = np.full(len(layout.hinged_rigid_slots()), np.nan)
    by_load = []
    pos = table.column("position").to_numpy()
    mag = table.column("magnitude").to_numpy()
    err = np.array([e != "" for e in table.column("error").to_pylist()], bool)
    cols = {k: table.column(k).to_numpy() for k in ("max_displacement", "max_abs_moment",
                                                   "min_freeboard", "events")}
    for p, m in sorted({(int(a), float(b)) for a, b in zip(pos, mag)}):
        sel = (pos == p) & (mag == m)
        good = sel & ~err
        by_load.append([p, m, int(sel.sum()),
                        float(cols["max_displacement"][good].max()) if good.any() else None,
                        float(cols["max_abs_moment"][good].max()) if good.any() else None,
                        float(cols["min_freeboard"][good].min()) if good.any() else None,
                        float(cols["events"][good].mean()) if good.any() else None,
                        int((sel & err).sum())])
    return Envelope(ok.num_rows, table.num_rows - ok.num_rows, total, layout.x(),
                    wmax, wmin, mabs, p_lock, p_end, by_load)


def files(env: Envelope) -> dict[str, bytes]:
    """The envelope's files in the sweep folder."""
    return {"envelope.json": (json.dumps(env.to_json(), indent=1) + "\n").encode(),
            "envelope_joints.csv": env.joints_csv(),
            "envelope_by_load.csv": env.by_load_csv()}
