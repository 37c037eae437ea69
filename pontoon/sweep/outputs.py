"""The summary files of a sweep folder: the envelope tables and the figures (see store.py)."""
from __future__ import annotations

import numpy as np
import pyarrow as pa
import pyarrow.compute as pc

from pontoon.sweep import envelope as _envelope
from pontoon.sweep.envelope import Envelope, per_joint
from pontoon.sweep.layouts import layout_of
from pontoon.sweep.spec import Spec
from pontoon.sweep.store import Store

#: a moving-load figure is drawn when the load visits at most this many positions
MAX_SHAPES = 40


def moving_load_shapes(table: pa.Table, spec: Spec) -> tuple[list[int], list[np.ndarray], float]:
    """Final deflected shape for each load position at the first magnitude and the first lock
    sample (the grid's sample 0; in a random sweep the first case at that position)."""
    magnitude = spec.load.magnitudes[0] if spec.load.magnitudes else None
    ok = table.filter(pc.equal(table.column("error"), ""))
    if magnitude is not None and spec.mode == "grid":
        ok = ok.filter(pc.and_(pc.equal(ok.column("magnitude"), magnitude),
                               pc.equal(ok.column("sample"), 0)))
    shapes, positions = [], []
    pos = ok.column("position").to_numpy()
    w = per_joint(ok, "displacement")
    for p in spec.load.positions:
        hit = np.flatnonzero(pos == p)
        if hit.size and p not in positions:
            positions.append(p)
            shapes.append(w[hit[0]])
    return positions, shapes, magnitude


def write_summary(store: Store, spec: Spec) -> Envelope:
    """Compute the envelope of what ``store`` holds and write its tables and figures there."""
    table = store.table()
    env = _envelope.envelope(table, spec.base, spec.total)
    files = _envelope.files(env)
    try:
        from pontoon.sweep import figures
    except ModuleNotFoundError:          # matplotlib is the [plot] extra
        figures = None
    layout = layout_of(spec.base)
    if figures is not None and env.cases:
        hr = layout.hinged_rigid_slots()
        if layout.kind == "mat":
            files["figures/envelope.png"] = figures.plan_figure(env, spec.base)
        else:
            files["figures/envelope.png"] = figures.envelope_figure(env)
        if hr.any():
            files["figures/lock_probability.png"] = figures.lock_figure(
                env, hr, "slot (2 per connector: bending, twist)" if layout.kind == "mat" else
                "joint (1-based; joint 1 is the left end)")
        positions, shapes, magnitude = moving_load_shapes(table, spec)
        if layout.kind == "chain" and 1 < len(shapes) <= MAX_SHAPES:
            what = spec.load.kind.replace("_", " ")
            files["figures/moving_load.png"] = figures.shapes_figure(
                layout.x(), shapes,
                [f"{'joint' if spec.load.kind == 'joint_force' else 'module'} {p}"
                 for p in positions],
                f"Final deflected shape with the {what} {magnitude:g} at each position")
    store.write_files(files)
    return env
