"""The "Mat arrays" section of ``pontoon reproduce``: it runs, its tables, figures and counts are
there, and what it states holds (the thesis's methods lose the symmetries section 3.4.5 names,
the 4 x 15 mat is the 15-unit chain, the interpolated load steps are the solver's)."""
from __future__ import annotations

import io
from pathlib import Path

import numpy as np
import pytest

from golden import chapter_5_mat as g5
from pontoon.reproduction import mat_cases as mc


@pytest.fixture(scope="module")
def built():
    """The section built once, with what it hands its helpers recorded (each helper still runs):
    the clean solves, the thesis's methods, the kept-mirror residuals and the three figures."""
    from legacy import mat_methods as mm
    from pontoon import solver
    from pontoon.reproduction import mat_plots
    from pontoon.reproduction.sections import mat_arrays

    seen: dict[str, list] = {k: [] for k in ("solve", "methods", "kept", "profiles", "plan_views",
                                             "mat_and_chain")}

    def spy(key, real):
        def call(*args, **kwargs):
            out = real(*args, **kwargs)
            seen[key].append((args, kwargs, out))
            return out
        return call
    with pytest.MonkeyPatch.context() as mp:
        for key, module, name in (("solve", solver, "solve"), ("methods", mm, "solve"),
                                  ("kept", mat_arrays, "_kept_mirror"),
                                  ("profiles", mat_plots, "profiles"),
                                  ("plan_views", mat_plots, "plan_views"),
                                  ("mat_and_chain", mat_plots, "mat_and_chain")):
            mp.setattr(module, name, spy(key, getattr(module, name)))
        s = mat_arrays.build()
    return s, seen


@pytest.fixture(scope="module")
def section(built):
    return built[0]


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
        # the largest heave to the same 4 decimals of a mm as the row (not within them)
        assert section.summary[f"{case.key}_max_heave_mm"] == pytest.approx(max(top[2:]), abs=1e-9)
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


# ---- session 8: what the section hands its helpers, against Table 4 and its own tables -------

T1PARAM = [float(v) for v in (Path(__file__).resolve().parents[1] / "legacy" / "cases" / "table1"
                              / "T1PARAM").read_text().split()]


def test_each_profile_figure_is_its_case_s_loads_and_states_on_table_4_s_pontoons(built):
    """profiles(name, title, caption, loads, states, L, b, gap) per case: Table 4's L and b
    (legacy/cases/table1/T1PARAM), the gap of mat_cases, the case's loads, and states whose heave
    is the case table's row by row (4 decimals of a mm); the title names the range and pontoon."""
    s, seen = built
    L, B, _D, _T, _D1, _D2, L1 = T1PARAM[:7]
    calls = seen["profiles"]
    assert len(calls) == 8
    tables = {t.name: t for t in s.tables}
    for case, (args, kwargs, _) in zip(mc.experiment_cases(), calls):
        name, title, caption, loads, states, length, breadth, gap = args
        assert not kwargs and name == f"mat_{case.key}"
        assert (length, breadth, gap) == (L, B, L1)
        assert list(loads) == list(case.loads_kg) and len(states) == len(loads)
        lo, hi = case.loads_kg[0], case.loads_kg[-1]
        assert f"{lo:g}-{hi:g} kg on pontoon {case.pontoon}" in title
        assert f"load on pontoon {case.pontoon}" in caption
        for row, (z, _t, _p) in zip(tables[f"mat_{case.key}"].rows, states):
            assert z.shape == (3, 5)
            assert 1000 * z.ravel() == pytest.approx(row[2:], abs=5e-5)
    # each case's event count is its own solve's (series 1, hinged, has none)
    for case, (args, _, result) in zip(mc.experiment_cases(), seen["solve"][:8]):
        assert args[0].loads.force[case.pontoon - 1] == max(case.loads_kg) * mc.G
        assert s.summary[f"{case.key}_events"] == len(result.events)
    assert [s.summary[f"{c.key}_events"] > 0 for c in mc.experiment_cases()] == [False] * 4 + [True] * 4


def test_the_mirror_residual_is_the_largest_kept_mirror_at_each_case_s_largest_load(built):
    s, seen = built
    kept = seen["kept"]
    assert [args[0] for args, _, _ in kept] == [c.pontoon for c in mc.experiment_cases()]
    for (args, _, _), (pargs, _, _) in zip(kept, seen["profiles"]):
        last = pargs[4][-1]                                    # the state at the largest load
        assert all(a is b for a, b in zip(args[1:], last))
    worst = max(out for _, _, out in kept)
    assert s.summary["clean_mirror_residual"] == worst
    assert f"keeps each such mirror to {worst:.1e} of the largest displacement" in " ".join(s.text)


def test_series2_summary_and_text_are_the_end_state_table_s_largest(section):
    t = next(t for t in section.tables if t.name == "mat_series2_end_state")
    cases = {c.pontoon: c for c in mc.experiment_cases(2)}
    for pontoon, kg, *_ in t.rows:
        assert kg == max(cases[pontoon].loads_kg)
    diff, kkt = max(r[4] for r in t.rows), max(r[5] for r in t.rows)
    assert section.summary["series2_max_path_vs_qp_m"] == diff
    assert section.summary["series2_max_kkt"] == kkt
    assert (f"end state is the convex QP's to {diff:.1e} m, and the QP's KKT residuals are below "
            f"{kkt:.1e}.") in " ".join(section.text)


def test_the_methods_run_on_table_4_s_pontoon_with_18_kg_on_the_loaded_one(built):
    """Each method's call: Table 4's pontoon (L, b, D, d, the gap, rho, g of T1PARAM), the 3 x 5
    mat as n = 5 along, m = 3 rows, 18 kg on the loaded pontoon alone; beside the clean solver on
    the hinged mat under the same 18 kg g."""
    from legacy import mat_methods as mm

    s, seen = built
    L, B, D, T, _D1, _D2, L1, _H, G, RO = T1PARAM
    calls = seen["methods"]
    assert [args[0] for args, _, _ in calls] == list(mm.METHODS) * 4
    pontoons = [8, 6, 7, 3]
    for k, (args, kwargs, _) in enumerate(calls):
        method, pt, n, m, force = args
        assert not kwargs and (n, m) == (5, 3)
        assert (pt.L, pt.b, pt.D, pt.d, pt.L1, pt.rho, pt.g) == (L, B, D, T, L1, RO, G)
        r, c = mc.position(pontoons[k // 3])
        want = np.zeros((3, 5))
        want[r, c] = 18.0
        assert np.array_equal(force, want)
    clean = seen["solve"][8:12]                  # after the eight experiments, one per pontoon
    for (args, _, result), p in zip(clean, pontoons):
        (mat,) = args
        want = np.zeros(15)
        want[p - 1] = 18.0 * G
        assert np.array_equal(mat.loads.force, want) and set(mat.edges.kind) == {0}   # hinged
    # each method's largest relative error over the four loads, to 6 decimals
    for i, method in enumerate(mm.METHODS):
        worst = 0.0
        for k, (_, _, result) in enumerate(clean):
            right = result.final.heave.reshape(3, 5)
            got = calls[3 * k + i][2].z
            worst = max(worst, float(np.max(np.abs(got - right))) / float(np.max(np.abs(right))))
        assert s.summary[f"method_{method}_max_relative_error"] == round(worst, 6)


def test_the_methods_mirrors_of_pontoon_8_are_the_table_s_along_and_across(section):
    rows = [r for r in next(t for t in section.tables if t.name == "mat_methods").rows if r[0] == 8]
    assert section.summary["methods_mirrors_pontoon8"] == {r[2]: [r[3], r[4]] for r in rows}
    assert section.summary["methods_mirrors_pontoon8"]["a"][0] > 1e-3          # (a): along lost


def test_the_4x15_figure_is_unit_8_s_chain_and_mat_at_the_unit_centres(built):
    s, seen = built
    ((args, _, _),) = seen["mat_and_chain"]
    name, title, caption, x, chain, mat_rows = args
    assert list(x) == [6.0 + 12.0 * k for k in range(15)]                   # 12 m units
    assert int(np.argmax(chain)) == 7 and np.asarray(mat_rows).shape == (4, 15)
    assert "load on unit 8" in title
    pairs = seen["solve"][12:]
    assert len(pairs) == 30 and s.summary["mat_4x15_runs"] == 15
    table = next(t for t in s.tables if t.name == "mat_4x15_vs_chain").rows
    for unit, row in enumerate(table, 1):
        (_, _, mat), (chain_args, _, chain_res) = pairs[2 * unit - 2], pairs[2 * unit - 1]
        assert chain_args[1:] == ("rigid-modules",)
        assert row[1:5] == [len(chain_res.events), len(mat.events), round(float(chain_res.heave.max()), 6),
                            round(float(mat.final.heave.max()), 6)]
        if unit == 8:
            assert np.array_equal(chain, chain_res.heave)


def test_each_methods_row_is_its_method_s_answer_beside_the_clean_one(built):
    """Every row of the methods table rebuilt from the recorded answers: the mirror residuals of
    legacy.mat_methods.mirrors, the largest |heave - clean| and the heave under the load in mm to
    4 decimals; and the centre's plan view shows those heaves with pontoon 8 marked."""
    from legacy import mat_methods as mm

    s, seen = built
    rows = next(t for t in s.tables if t.name == "mat_methods").rows
    calls, clean = seen["methods"], seen["solve"][8:12]
    assert len(rows) == 16
    for k, p in enumerate([8, 6, 7, 3]):
        r, c = mc.position(p)
        f = clean[k][2].final
        right = tuple(v.reshape(3, 5) for v in (f.heave, f.pitch, f.roll))
        answers = [("clean", right)] + [(m, (sol.z, sol.theta, sol.phi))
                                        for m, sol in zip(mm.METHODS, (calls[3 * k + i][2] for i in range(3)))]
        for row, (label, got) in zip(rows[4 * k:4 * k + 4], answers):
            sym = mm.mirrors(*got)
            err = float(np.max(np.abs(got[0] - right[0])))
            assert row[0] == p and row[2] == label
            assert row[3:6] == [sym["along"], sym["across"], sym["turn"]]
            assert row[6:] == [round(1000 * err, 4), round(1000 * float(got[0][r, c]), 4)]
    ((args, kwargs, _),) = seen["plan_views"]
    name, title, caption, panels, loaded = args
    assert name == "mat_methods_heave" and loaded == mc.position(8) == (1, 2) and "18 kg on pontoon 8" in title
    assert [label for label, _ in panels] == ["clean solver (correct)"] + [
        f"method ({m}) of section 3.4.3" for m in mm.METHODS]
    assert np.array_equal(panels[0][1], clean[0][2].final.heave.reshape(3, 5))
    assert all(z is calls[i][2].z for i, (_, z) in enumerate(panels[1:]))
