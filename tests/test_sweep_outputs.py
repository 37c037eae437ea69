"""pontoon.sweep.outputs on hand-made rows: which shape the moving-load figure draws for each
position (the first magnitude's first lock sample of a grid, the first case of a random sweep),
a position whose every case failed left out, a position the spec lists twice drawn once; and
which figures write_summary makes (envelope or plan, lock probability when a joint is
hinged-rigid, the moving load for 2..40 positions of a chain) with which labels and title.
Sample A (seed 10418): outputs.py:31 ``if hit.size and p not in positions:`` deleted survived."""
from __future__ import annotations

from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pyarrow as pa
import pytest

from pontoon.io.inputs import load_case
from pontoon.sweep import outputs
from pontoon.sweep.spec import from_dict
from pontoon.sweep.store import SCHEMA

ROOT = Path(__file__).resolve().parents[1]
TABLE1 = ROOT / "golden" / "reference" / "cases" / "table1_hinged_rigid.toml"
HINGED = ROOT / "golden" / "reference" / "cases" / "table1_hinged.toml"


def _rows(*cases, joints: int = 10) -> pa.Table:
    """Rows (case, position, magnitude, sample, error) of a 9-module chain (or ``joints`` - 1);
    joint k of a case's displacement is case + k / 100, so that every row's shape is its own."""
    rows = []
    for case, position, magnitude, sample, error in cases:
        w = [case + k / 100 for k in range(joints)]
        rows.append({"case": case, "position": position, "magnitude": magnitude, "sample": sample,
                     "events": 0, "unlocks": 0, "solves": 1, "error": error,
                     "max_displacement": max(w), "max_displacement_joint": joints,
                     "max_abs_moment": 0.0, "max_moment_joint": 1, "min_freeboard": 0.1,
                     "lock_positive": [0.0] * joints, "lock_negative": [0.0] * joints,
                     "displacement": w, "displacement_max": w, "displacement_min": w,
                     "moment": [0.0] * joints, "moment_abs_max": [0.0] * joints,
                     "state": [0] * joints, "ever_locked": [False] * joints})
    return pa.Table.from_pylist(rows, schema=SCHEMA)


def _spec(load: dict, sweep: dict | None = None, locks: dict | None = None, base=TABLE1):
    data = {"load": load}
    if sweep:
        data["sweep"] = sweep
    if locks:
        data["locks"] = locks
    return from_dict(data, load_case(base)[0])


def test_a_grid_draws_the_first_magnitude_s_first_sample_once_per_position_that_solved():
    spec = _spec({"kind": "centre_force", "positions": [3, 1, 2, 3], "magnitudes": [10.0, 20.0]},
                 locks={"tolerance": 0.001, "samples": 2})
    table = _rows((0, 3, 20.0, 0, ""), (1, 3, 10.0, 1, ""), (2, 3, 10.0, 0, ""), (3, 1, 10.0, 0, ""),
                  (4, 2, 10.0, 0, "CyclingError: x"), (5, 2, 20.0, 0, ""), (6, 1, 10.0, 0, ""))
    positions, shapes, magnitude = outputs.moving_load_shapes(table, spec)
    assert magnitude == 10.0
    assert positions == [3, 1]             # 2: its one case at 10.0, sample 0, failed; 3 once
    assert [s[0] for s in shapes] == [2.0, 3.0]
    np.testing.assert_allclose(shapes[0], [2 + k / 100 for k in range(10)])


def test_a_random_sweep_draws_the_first_case_at_each_position_whatever_its_magnitude():
    spec = _spec({"kind": "centre_force", "positions": [1, 2], "magnitude_range": [5.0, 15.0]},
                 sweep={"mode": "random", "cases": 4})
    table = _rows((0, 2, 7.5, 0, ""), (1, 1, 12.0, 0, "error"), (2, 1, 9.0, 0, ""), (3, 2, 6.0, 0, ""))
    positions, shapes, magnitude = outputs.moving_load_shapes(table, spec)
    assert (positions, [s[0] for s in shapes], magnitude) == ([1, 2], [2.0, 0.0], None)
    spec = _spec({"kind": "centre_force", "positions": [1, 2], "magnitudes": [8.0, 9.0]},
                 sweep={"mode": "random", "cases": 4})
    positions, shapes, magnitude = outputs.moving_load_shapes(table, spec)
    assert (positions, [s[0] for s in shapes], magnitude) == ([1, 2], [2.0, 0.0], 8.0)


@pytest.fixture
def written(monkeypatch):
    """write_summary with the envelope, its tables and the figures replaced by recorders."""
    pytest.importorskip("matplotlib")
    from pontoon.sweep import figures
    calls = []
    for name in ("envelope_figure", "plan_figure", "lock_figure", "shapes_figure"):
        monkeypatch.setattr(figures, name, lambda *a, _n=name: (calls.append((_n, a)), _n.encode())[1])
    monkeypatch.setattr(outputs._envelope, "envelope", lambda table, base, total: SimpleNamespace(
        cases=table.num_rows))
    monkeypatch.setattr(outputs._envelope, "files", lambda env: {"envelope.csv": b"csv"})

    def run(spec, table):
        store = SimpleNamespace(table=lambda: table, files=None)
        store.write_files = lambda files: setattr(store, "files", files)
        outputs.write_summary(store, spec)
        return store.files, calls
    return run


def test_a_chain_sweep_writes_its_envelope_lock_and_moving_load_figures(written):
    spec = _spec({"kind": "joint_force", "positions": [2, 5], "magnitudes": [30.0]})
    files, calls = written(spec, _rows((0, 2, 30.0, 0, ""), (1, 5, 30.0, 0, "")))
    assert sorted(files) == ["envelope.csv", "figures/envelope.png", "figures/lock_probability.png",
                             "figures/moving_load.png"]
    assert files["figures/moving_load.png"] == b"shapes_figure"
    (_, lock), (_, shape) = [c for c in calls if c[0] in ("lock_figure", "shapes_figure")]
    assert lock[2] == "joint (1-based; joint 1 is the left end)"
    x, shapes, labels, title = shape
    assert labels == ["joint 2", "joint 5"]
    assert title == "Final deflected shape with the joint force 30 at each position"
    np.testing.assert_allclose(x[:2], [0.0, 0.6])
    assert len(shapes) == 2


def test_one_position_no_hinged_rigid_joint_or_no_case_draw_fewer_figures(written):
    spec = _spec({"kind": "centre_force", "positions": [4], "magnitudes": [1.5]}, base=HINGED)
    files, calls = written(spec, _rows((0, 4, 1.5, 0, "")))
    assert sorted(files) == ["envelope.csv", "figures/envelope.png"]       # one shape: no figure
    spec = _spec({"kind": "centre_force", "positions": [4, 5], "magnitudes": [1.5]}, base=HINGED)
    files, calls = written(spec, _rows((0, 4, 1.5, 0, ""), (1, 5, 1.5, 0, "")))
    assert sorted(files) == ["envelope.csv", "figures/envelope.png", "figures/moving_load.png"]
    assert calls[-1][1][2] == ["module 4", "module 5"]
    assert calls[-1][1][3] == "Final deflected shape with the centre force 1.5 at each position"
    files, _ = written(spec, _rows())
    assert sorted(files) == ["envelope.csv"]                               # no case yet


def test_the_moving_load_figure_is_drawn_for_up_to_40_positions(written):
    from pontoon.model import Connection, Loads, Module, Structure
    base = Structure([Module(0.6, 0.28, 0.2, 0.03)] * 41, [Connection.hinged_rigid(0.01)] * 40,
                     Loads(41))
    assert outputs.MAX_SHAPES == 40
    for count, drawn in ((40, True), (41, False)):
        spec = from_dict({"load": {"kind": "centre_force", "positions": list(range(1, count + 1)),
                                   "magnitudes": [1.0]}}, base)
        files, calls = written(spec, _rows(*[(k, k + 1, 1.0, 0, "") for k in range(count)], joints=42))
        assert ("figures/moving_load.png" in files) is drawn, count
        if drawn:
            assert len(calls[-1][1][1]) == 40


def test_a_mat_sweep_writes_its_plan_and_its_slots_lock_figure_and_no_moving_load(written):
    from pontoon.model import Module
    from pontoon.model.mat import Mat, MatConnection
    mat = Mat.grid(2, 3, Module(0.6, 0.28, 0.2, 0.03), MatConnection("hinged-rigid", lock_positive=0.01),
                   MatConnection("hinged"))
    spec = from_dict({"load": {"kind": "centre_force", "positions": [1, 5], "magnitudes": [2.0]}}, mat)
    files, calls = written(spec, _rows((0, 1, 2.0, 0, ""), (1, 5, 2.0, 0, ""), joints=6))
    assert sorted(files) == ["envelope.csv", "figures/envelope.png", "figures/lock_probability.png"]
    assert files["figures/envelope.png"] == b"plan_figure"
    (_, (env, hr, xlabel)), = [c for c in calls if c[0] == "lock_figure"]
    assert xlabel == "slot (2 per connector: bending, twist)"
    assert list(hr) == list(np.repeat(mat.edges.kind == mat.edges.kind[0], 2))
