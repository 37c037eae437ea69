"""The "Mat arrays" section of ``pontoon reproduce``: it runs, its tables, figures and counts are
there, and what it states holds (the thesis's methods lose the symmetries section 3.4.5 names,
the 4 x 15 mat is the 15-unit chain, the interpolated load steps are the solver's)."""
from __future__ import annotations

import io

import numpy as np
import pytest

from golden import chapter_5_mat as g5
from pontoon.reproduction import mat_cases as mc


@pytest.fixture(scope="module")
def section():
    from pontoon.reproduction.sections import mat_arrays

    return mat_arrays.build()


def test_section_is_registered_and_runs(section):
    from pontoon.reproduction.sections import SECTIONS

    assert "mat_arrays" in SECTIONS
    assert section.summary["available"] is True
    assert section.summary["cases"] == 8


def test_one_table_and_one_figure_per_experiment_with_every_load(section):
    tables = {t.name: t for t in section.tables}
    figures = {f.name: f for f in section.figures}
    for case, printed in zip(mc.experiment_cases(), g5.CASES):
        t = tables[f"mat_{case.key}"]
        assert t.columns[:2] == ["load kg", "locked rotations"] and len(t.columns) == 2 + 15
        assert [r[0] for r in t.rows] == list(case.loads_kg)
        assert t.rows[0][0] == float(printed.load_min) and t.rows[-1][0] == float(printed.load_max)
        assert printed.figures[0] in t.caption and printed.figures[1] in t.caption
        assert f"mat_{case.key}" in figures
        if case.connection == "hinged":
            assert all(r[1] == 0 for r in t.rows)
        else:   # the hinged-rigid mat locks rotations as the load grows
            assert t.rows[-1][1] > 0 and section.summary[f"{case.key}_events"] > 0
    assert {"mat_methods_heave", "mat_4x15_vs_chain", "mat_series2_pontoon8_plan",
            "mat_series2_pontoon3_plan"} <= set(figures)
    assert len(section.figures) == 12 and len(section.tables) == 11


def test_series2_end_states_are_the_qp_s(section):
    t = next(t for t in section.tables if t.name == "mat_series2_end_state")
    assert [r[0] for r in t.rows] == [6, 7, 8, 3]
    for pontoon, kg, events, locked, diff, kkt, _ in t.rows:
        assert events > 0 and locked > 0
        assert diff < 1e-9 and kkt < 1e-9


def test_figures_are_readable_pngs(section):
    from PIL import Image

    for f in section.figures:
        with Image.open(io.BytesIO(f.png)) as im:
            assert im.format == "PNG" and im.size[0] > 600 and im.size[1] > 200


def test_the_loaded_pontoon_moves_most_and_the_clean_answer_keeps_the_load_s_mirrors(section):
    assert section.summary["loaded_pontoon_moves_most"] == 8
    assert section.summary["clean_mirror_residual"] < 1e-10


def test_methods_table_names_the_symmetry_each_loses(section):
    rows = {(r[0], r[2]): r for r in next(t for t in section.tables if t.name == "mat_methods").rows}
    along, across = 3, 4
    assert rows[8, "clean"][along] < 1e-10 and rows[8, "clean"][across] < 1e-10
    assert rows[8, "a"][along] > 1e-3 and rows[8, "a"][across] < 1e-10
    assert rows[8, "b"][across] > 1e-3 and rows[8, "b"][along] < 1e-10
    assert rows[8, "c"][along] > 1e-3 and rows[8, "c"][across] > 1e-3
    for p in (6, 7):
        assert rows[p, "a"][across] < 1e-10 < 1e-3 < rows[p, "b"][across]
    assert rows[3, "b"][along] < 1e-10 < 1e-3 < rows[3, "a"][along]
    for p in (8, 6, 7, 3):
        assert rows[p, "clean"][6] == 0.0
        for m in "abc":
            assert rows[p, m][6] > 1.0      # every method is off by more than 1 mm
    assert section.summary["method_b_max_relative_error"] > 1.0


def test_4x15_mat_is_the_15_unit_chain(section):
    t = next(t for t in section.tables if t.name == "mat_4x15_vs_chain")
    assert [r[0] for r in t.rows] == list(range(1, 16))
    assert section.summary["mat_4x15_max_abs_diff_m"] < 1e-9
    for unit, chain_events, mat_events, *_ in t.rows:
        assert chain_events > 0 and mat_events == 4 * chain_events


def test_4x15_mat_is_rigid_across_hinged_rigid_along_and_rolls_as_one_body():
    """With the unit's load on rows 1 and 2 only, the mat rolls as one rigid body (every column's
    heaves linear across, with one slope) while the column-mean heave is still the chain's: a
    mat hinged across would not (measured: its column-mean heave is then 0.020 m off the chain)."""
    from pontoon.model.mat import COLUMN, ROW
    from pontoon.model.structure import Kind
    from pontoon.solver import solve

    mat = mc.mat_4x15(8, rows=(1, 2))
    e = mat.edges
    assert set(e.kind[e.direction == COLUMN]) == {int(Kind.RIGID)}
    assert set(e.kind[e.direction == ROW]) == {int(Kind.HINGED_RIGID)}
    assert np.all(e.lock_positive[e.direction == ROW] == 0.01)
    assert np.all(e.lock_negative[e.direction == ROW] == 0.01)
    z = solve(mat).final.heave.reshape(mc.UNIT_ROWS, mc.UNITS)
    chain = solve(mc.chain_15(8), "rigid-modules").heave
    assert np.max(np.abs(z.mean(axis=0) - chain)) < 1e-9 * np.max(np.abs(chain))
    steps = np.diff(z, axis=0)
    assert np.max(np.abs(steps - steps[0, 0])) < 1e-9 * np.max(np.abs(chain))
    assert abs(steps[0, 0]) > 1e-3 * np.max(np.abs(chain))      # it does roll


def test_interpolated_loads_are_the_solver_s_own_answers():
    """The section solves one load path to the largest load and interpolates between events;
    a path solved to each intermediate load gives the same state."""
    from pontoon.reproduction.sections.mat_arrays import response
    from pontoon.solver import solve

    top, loads = 30.0, (1.0, 7.0, 13.0, 22.0, 30.0)
    result = solve(mc.experiment_mat("hinged-rigid", 8, top))
    got = response(result, loads, top)
    for kg, ((z, t, p), locked) in zip(loads, got):
        final = solve(mc.experiment_mat("hinged-rigid", 8, kg)).final
        scale = np.max(np.abs(final.heave))
        assert np.max(np.abs(z.ravel() - final.heave)) < 1e-10 * scale
        assert np.max(np.abs(t.ravel() - final.pitch)) < 1e-9 * np.max(np.abs(final.pitch))
        assert np.max(np.abs(p.ravel() - final.roll)) < 1e-9 * max(np.max(np.abs(final.roll)), 1e-12)
        assert locked == int(np.count_nonzero(final.states))


def test_case_data_refuses_what_is_not_on_the_mat():
    with pytest.raises(ValueError, match="pontoons 1..15"):
        mc.position(16)
    with pytest.raises(ValueError, match="units 1..15"):
        mc.chain_15(0)
    with pytest.raises(ValueError, match="0 < lo <= hi"):
        mc.load_steps(3, 2)
    assert mc.load_steps(1, 30) == (1.0,) + tuple(float(v) for v in range(2, 31, 2))
    assert [mc.position(p) for p in (6, 7, 8, 3)] == [(1, 0), (1, 1), (1, 2), (0, 2)]


def test_every_heave_row_carries_its_load(section):
    """Vertical equilibrium of every row of every experiment table: the fifteen pontoons'
    buoyancy rho g L b sum(z) carries the load kg g (the connectors are internal), i.e.
    sum(z in mm) = kg / (rho L b) * 1000 with Table 4's L = 0.6, b = 0.28, rho = 1000; each heave
    is printed to 4 decimals of a mm."""
    for case in mc.experiment_cases():
        t = next(t for t in section.tables if t.name == f"mat_{case.key}")
        for kg, _locked, *z in t.rows:
            assert all(round(v, 4) == v for v in z)
            assert sum(z) == pytest.approx(kg / (1000.0 * 0.6 * 0.28) * 1000.0, abs=15 * 5e-5), (case.key, kg)
        top = t.rows[-1]
        assert section.summary[f"{case.key}_max_heave_mm"] == pytest.approx(max(top[2:]), abs=1e-4)
        r, c = mc.position(case.pontoon)
        assert max(top[2:]) == top[2 + 5 * r + c]            # the loaded pontoon sinks most


def test_methods_table_names_the_mirrors_each_load_keeps_and_the_text_counts(section):
    rows = next(t for t in section.tables if t.name == "mat_methods").rows
    keeps = {r[0]: r[1] for r in rows}
    assert keeps == {8: "both and the turn", 6: "across", 7: "across", 3: "along"}
    assert [r[2] for r in rows if r[0] == 8] == ["clean", "a", "b", "c"]
    assert set(section.summary["methods_mirrors_pontoon8"]) == {"clean", "a", "b", "c"}
    for r in rows:       # the heave under the 18 kg: the clean solver's is the loaded pontoon's
        if r[2] == "clean":
            assert r[7] > 0
    text = " ".join(section.text)
    assert f"holds in {section.summary['loaded_pontoon_moves_most']} of the 8 cases" in text
    assert f"locking at +-{mc.LOCK} rad" in text
    t = next(t for t in section.tables if t.name == "mat_4x15_vs_chain")
    for unit, _ce, _me, chain_max, mat_max, diff in t.rows:
        assert chain_max == pytest.approx(mat_max, abs=2e-6) and diff < 1e-9
