"""pontoon/reproduction/mat_cases.py's hand-typed mats and chain against their sources (no
solve): Table 4's pontoon as legacy/cases/table1/T1PARAM has it, the lock angles, the gap the
docstring states, the load each case puts on the structure (kg * g on one pontoon; 12000 kgf per
metre over one 12 m unit), the cases of golden/chapter_5_mat.py in the thesis's order, and the
refusals' sentences."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from golden import chapter_5_mat as g5
from pontoon.model.mat import COLUMN, ROW
from pontoon.model.structure import Kind
from pontoon.reproduction import mat_cases as mc

T1PARAM = [float(v) for v in (Path(__file__).resolve().parents[1] / "legacy" / "cases" / "table1"
                              / "T1PARAM").read_text().split()]
L, B, D, T, D1, D2, L1, H, G, RO = T1PARAM


@pytest.mark.parametrize("kind", ["hinged", "hinged-rigid"])
def test_the_experiment_mat_is_table_4_s_pontoons_with_the_load_on_one(kind):
    mat = mc.experiment_mat(kind, 7, 12.0)
    assert (mat.rows, mat.n) == (3, 15)
    assert set(mat.length) == {L} and set(mat.breadth) == {B}
    assert set(mat.height) == {D} and set(mat.draft) == {T}
    assert mat.gap == L1 == mc.GAP and (mat.water.density, mat.water.g) == (RO, G)
    force = np.zeros(15)
    force[6] = 12.0 * G
    assert np.array_equal(mat.loads.force, force)
    e = mat.edges
    assert len(e.kind) == 3 * 4 + 2 * 5                    # 12 connectors along, 10 across
    want = Kind.HINGED if kind == "hinged" else Kind.HINGED_RIGID
    assert set(e.kind) == {int(want)}
    if kind == "hinged-rigid":                             # Table 4's angle, both rotations
        assert np.allclose(e.lock_positive, 2 * (D1 - D2) / H, atol=5e-7)
        assert np.array_equal(e.lock_positive, e.lock_negative)
        assert mc.LOCK == 0.011765
    assert {int(d) for d in e.direction} == {ROW, COLUMN}


def test_an_unknown_connection_is_refused():
    with pytest.raises(ValueError) as e:
        mc.connection("rigid")
    assert str(e.value) == "connection 'rigid': 'hinged' or 'hinged-rigid'"
    assert mc.connection("hinged-rigid", 0.02).lock_positive == 0.02


def test_the_4x15_mat_carries_12000_kgf_per_metre_on_its_unit():
    for unit, rows in ((8, (1, 2, 3, 4)), (1, (1, 2)), (15, (3,))):
        mat = mc.mat_4x15(unit, rows=rows)
        assert (mat.rows, mat.n) == (4, 60)
        assert set(mat.length) == {12.0} and set(mat.breadth) == {3.0}
        assert set(mat.height) == {2.0} and set(mat.draft) == {0.5}
        assert (mat.water.density, mat.water.g, mat.gap) == (1000.0, 1.0, 0.0)
        p = mat.loads.pressure.reshape(4, 15)
        assert float(np.sum(p) * 12.0 * 3.0) == pytest.approx(12000.0 * 12.0)
        assert sorted(zip(*np.nonzero(p))) == [(r - 1, unit - 1) for r in rows]
    e = mc.mat_4x15().edges
    assert set(e.kind[e.direction == ROW]) == {int(Kind.HINGED_RIGID)}
    assert set(e.kind[e.direction == COLUMN]) == {int(Kind.RIGID)}
    assert np.all(e.lock_positive[e.direction == ROW] == 0.01) and mc.LOCK_4x15 == 0.01
    # by default the unit's load is spread over all four rows (the docstring)
    assert sorted(zip(*np.nonzero(mc.mat_4x15(5).loads.pressure.reshape(4, 15)))) == [(r, 4) for r in range(4)]
    low = mc.mat_4x15(lock=0.005).edges
    assert np.all(low.lock_negative[low.direction == ROW] == 0.005)


def test_the_15_unit_chain_is_the_same_load_on_12_m_units():
    st = mc.chain_15(4)
    assert st.n == 15 and st.gap == 0.0 and (st.water.density, st.water.g) == (1000.0, 1.0)
    for m in st.modules:
        assert (m.length, m.breadth, m.height, m.draft) == (12.0, 12.0, 2.0, 0.5)
        assert m.mass == 1000.0 * 12.0 * 12.0 * 0.5
    u = np.zeros(15)
    u[3] = 12000.0
    assert np.array_equal(st.loads.uniform, u)
    assert [(c.kind, c.lock_positive, c.lock_negative) for c in st.connections] == \
        [(Kind.HINGED_RIGID, 0.01, 0.01)] * 14
    assert mc.chain_15().loads.uniform[7] == 12000.0            # unit 8 by default


@pytest.mark.parametrize("call, message", [
    (lambda: mc.mat_4x15(0), "unit 0: the structure has units 1..15"),
    (lambda: mc.mat_4x15(16), "unit 16: the structure has units 1..15"),
    (lambda: mc.mat_4x15(8, rows=()), "rows (): the structure has rows 1..4"),
    (lambda: mc.mat_4x15(8, rows=(0, 1)), "rows (0, 1): the structure has rows 1..4"),
    (lambda: mc.mat_4x15(8, rows=(5,)), "rows (5,): the structure has rows 1..4"),
    (lambda: mc.chain_15(16), "unit 16: the structure has units 1..15"),
    (lambda: mc.position(0), "pontoon 0: the mat has pontoons 1..15"),
    (lambda: mc.position(16), "pontoon 16: the mat has pontoons 1..15"),
    (lambda: mc.experiment_mat("hinged", 16, 1.0), "pontoon 16: the mat has pontoons 1..15"),
    (lambda: mc.load_steps(0, 2), "load range 0 - 2 kg: must be 0 < lo <= hi"),
])
def test_what_is_not_on_the_structure_is_refused_in_one_sentence(call, message):
    with pytest.raises(ValueError) as e:
        call()
    assert str(e.value) == message


def test_the_cases_are_the_thesis_s_in_its_order_with_its_ranges():
    cases = mc.experiment_cases()
    assert len(cases) == len(g5.cases()) == 8
    for case, printed in zip(cases, g5.cases()):
        assert case.key == f"series{printed.series}_pontoon{printed.pontoon}"
        assert (case.series, case.connection, case.pontoon) == (printed.series, printed.connection,
                                                                printed.pontoon)
        lo, hi = float(printed.load_min), float(printed.load_max)
        assert case.loads_kg[0] == lo and case.loads_kg[-1] == hi
        assert all(b - a == 2.0 for a, b in zip(case.loads_kg[1:], case.loads_kg[2:]))
        assert case.figures == printed.figures
    assert [c.series for c in mc.experiment_cases(2)] == [2] * 4
    assert mc.load_steps(2, 18) == tuple(float(v) for v in range(2, 19, 2))
    assert mc.load_steps(3, 7) == (3.0, 4.0, 6.0)
    # a range of one load (lo == hi is allowed: 0 < lo <= hi), odd and even, and an even range
    # whose top is not on the 2 kg grid (every 2 kg from lo, up to hi)
    assert mc.load_steps(4, 4) == (4.0,) and mc.load_steps(5, 5) == (5.0,)
    assert mc.load_steps(2, 7) == mc.load_steps(2, 7.5) == (2.0, 4.0, 6.0)
    assert [mc.position(p) for p in (1, 5, 6, 15)] == [(0, 0), (0, 4), (1, 0), (2, 4)]


def test_a_case_is_a_fixed_record_of_the_thesis_s_table():
    """MatCase is frozen (sample A's survivor mat_cases.py:47, frozen=True -> False): a case of
    the thesis's table cannot be changed in place, and cases are hashable values, equal when
    their fields are (so they serve as keys and set members: eight distinct cases)."""
    import dataclasses

    cases = mc.experiment_cases()
    with pytest.raises(dataclasses.FrozenInstanceError):
        cases[0].pontoon = 9
    assert cases[0].pontoon == g5.cases()[0].pontoon
    assert len(set(cases)) == 8 and {c: c.key for c in cases}[cases[3]] == cases[3].key
    assert hash(mc.experiment_cases()[5]) == hash(cases[5]) and mc.experiment_cases()[5] == cases[5]
