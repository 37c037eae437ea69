"""pontoon.sweep.envelope over hand-made sweep rows (pontoon/sweep/store.py's SCHEMA): per joint
the largest displacement and uplift, the largest |moment|, p_lock and p_locked_end (a joint
locked - counts as locked), per load position and magnitude the counts and extremes, with a
failed case counted and not enveloped; and the chain's joint positions with unequal modules
and a gap.

The degenerate data this replaces: the sweep tests envelope real runs of table 1 (equal modules,
every case solved, every row's extremes in the same joints), so max and min, a mean, a state
sign or a failed count could be swapped unseen.  Every expected number is worked out by hand
from the four rows below."""
from __future__ import annotations

import csv
import io
import math

import pyarrow as pa
import pytest

from pontoon.io.inputs import load_case
from pontoon.sweep.envelope import envelope
from pontoon.sweep.store import SCHEMA

CASE = """[[modules]]
length = 0.5
breadth = 0.28
height = 0.2
draft = 0.03
[[modules]]
length = 0.7
breadth = 0.28
height = 0.2
draft = 0.03
[[modules]]
length = 0.4
breadth = 0.28
height = 0.2
draft = 0.03
[structure]
gap = 0.05
[connection]
kind = "hinged-rigid"
lock_positive = 0.01
"""
NAN4 = [math.nan] * 4


def _row(case, position, magnitude, error="", wmax=NAN4, wmin=NAN4, mabs=NAN4, ever=(0,) * 4,
         state=(0,) * 4, maxd=math.nan, mam=math.nan, fb=math.nan, events=0):
    return {"case": case, "position": position, "magnitude": magnitude, "sample": 0,
            "events": events, "unlocks": 0, "solves": 1, "error": error,
            "max_displacement": maxd, "max_displacement_joint": 0, "max_abs_moment": mam,
            "max_moment_joint": 0, "min_freeboard": fb, "lock_positive": [0.01] * 4,
            "lock_negative": [0.01] * 4, "displacement": NAN4, "displacement_max": list(wmax),
            "displacement_min": list(wmin), "moment": NAN4, "moment_abs_max": list(mabs),
            "state": list(state), "ever_locked": [bool(e) for e in ever]}


ROWS = [
    _row(0, 1, 10.0, wmax=[0.1, 0.3, 0.2, 0.0], wmin=[0.0, -0.05, 0.0, -0.2],
         mabs=[0.0, 5.0, 2.0, 0.0], ever=(0, 1, 0, 0), state=(0, 1, 0, 0), maxd=0.3, mam=5.0,
         fb=0.02, events=2),
    _row(1, 1, 10.0, wmax=[0.2, 0.1, 0.25, 0.05], wmin=[-0.1, 0.0, 0.0, 0.0],
         mabs=[0.0, 1.0, 7.0, 0.0], ever=(0, 1, 1, 0), state=(0, 0, -1, 0), maxd=0.25, mam=7.0,
         fb=0.01, events=5),
    _row(2, 2, 10.0, error="ValueError: a planted failure"),
    _row(3, 2, 20.0, wmax=[0.0, 0.4, 0.1, 0.0], wmin=[0.0, 0.0, 0.0, -0.3],
         mabs=[0.0, 3.0, 3.0, 0.0], ever=(0, 0, 1, 0), state=(0, 0, 1, 0), maxd=0.4, mam=3.0,
         fb=-0.01, events=1),
]


@pytest.fixture(scope="module")
def env(tmp_path_factory):
    p = tmp_path_factory.mktemp("env") / "case.toml"
    p.write_text(CASE)
    structure = load_case(p)[0]
    # listed out of order: the by-load rows come sorted by position, then magnitude
    order = [3, 0, 2, 1]
    return envelope(pa.Table.from_pylist([ROWS[i] for i in order], schema=SCHEMA), structure, 6)


def test_counts_and_per_joint_extremes(env):
    assert (env.cases, env.failed, env.total) == (3, 1, 6)
    assert env.displacement_max.tolist() == [0.2, 0.4, 0.25, 0.05]
    assert env.displacement_min.tolist() == [-0.1, -0.05, 0.0, -0.3]
    assert env.moment_abs_max.tolist() == [0.0, 5.0, 7.0, 0.0]
    assert env.p_lock.tolist() == pytest.approx([0.0, 2 / 3, 2 / 3, 0.0], rel=1e-15)
    assert env.p_locked_end.tolist() == pytest.approx([0.0, 1 / 3, 2 / 3, 0.0], rel=1e-15)
    # joints at 0, 0.5, 0.5 + 0.05 + 0.7, 1.25 + 0.05 + 0.4: module ends, gaps between
    assert env.x.tolist() == pytest.approx([0.0, 0.5, 1.25, 1.7], rel=1e-15)
    assert env.worst == 1


def test_by_load_rows(env):
    assert env.by_load == [[1, 10.0, 2, 0.3, 7.0, 0.01, 3.5, 0],
                           [2, 10.0, 1, None, None, None, None, 1],
                           [2, 20.0, 1, 0.4, 3.0, -0.01, 1.0, 0]]


def test_the_json_and_the_joint_table(env):
    doc = env.to_json()
    assert (doc["max_displacement"], doc["max_displacement_joint"], doc["max_abs_moment"]) \
        == (0.4, 2, 7.0)
    assert doc["by_load"][1] == {"position": 2, "magnitude": 10.0, "cases": 1,
                                 "max_displacement": None, "max_abs_moment": None,
                                 "min_freeboard": None, "mean_events": None, "failed": 1}
    rows = list(csv.reader(io.StringIO(env.joints_csv().decode())))
    assert rows[0] == ["joint", "x", "displacement_max", "displacement_min", "moment_abs_max",
                       "p_lock", "p_locked_end"]
    assert [r[0] for r in rows[1:]] == ["1", "2", "3", "4"]
    assert [float(v) for v in rows[3][2:]] == pytest.approx([0.25, 0.0, 7.0, 2 / 3, 2 / 3])
