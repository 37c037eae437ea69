"""The report's "clean solver" section (pontoon/reproduction/sections/clean_solver.py), each part
called on its own, its tables, counts, figure and text read back against independent facts:
Appendix H's printed fields (golden/appendix_h.py), Table 1 (legacy/cases/table1/T1PARAM), the
PONT.DAT the legacy port is given for section 4.1.10.2, and hand-made inputs.

The figures are not rendered (``png`` is replaced by a recorder of the matplotlib figure), so
that their curves, labels and titles can be read back and the file stays cheap."""
from __future__ import annotations

import numpy as np
import pytest

from golden import appendix_h as gh
from golden import section_4_1_10_1 as g4
from pontoon.reproduction.report import Section
from pontoon.reproduction.sections import clean_solver as cs
from tests.figure_recorder import close_figures, record_figures

pytest.importorskip("matplotlib")
pytest.importorskip("legacy.pontoon")

T1PARAM = cs.ROOT / "legacy" / "cases" / "table1" / "T1PARAM"


def _run(part):
    """``part`` on a fresh Section, with every solve() and every figure it makes recorded."""
    import pontoon

    solves = []
    real = pontoon.solve

    def spy(st, *args, **kwargs):
        result = real(st, *args, **kwargs)
        solves.append((st, args, kwargs, result))
        return result

    s = Section("clean_solver", "test")
    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(pontoon, "solve", spy)
        figures = record_figures(mp, cs)
        part(s)
    yield s, solves, figures
    close_figures(figures)


@pytest.fixture(scope="module")
def appendix_h():
    yield from _run(cs._appendix_h)


@pytest.fixture(scope="module")
def chapter3():
    yield from _run(cs._chapter3)


@pytest.fixture(scope="module")
def moving_load():
    yield from _run(cs._moving_load)


@pytest.fixture(scope="module")
def section_4_1_10_1():
    yield from _run(cs._section_4_1_10_1)


# ---- _largest_differences on hand-made reports -------------------------------------------

def test_largest_differences_per_kind_by_hand():
    port = {(1, "R", None, None): 0.5, (2, "R", None, None): 1.0,
            (1, "DEFL.Y", 3, None): 0.2, (1, "DEFL.Y", 4, None): -0.4,
            (2, "SHEAR.Y", 2, 3): 0.0, (2, "COND.", 2, None): 7.0}
    ours = {(1, "R", None, None): 0.5, (2, "R", None, None): 0.9,
            (1, "DEFL.Y", 3, None): 0.25, (1, "DEFL.Y", 4, None): -0.4,
            (1, "DEFL.Y", 5, None): 9.0,                  # not in the port's: not compared
            (2, "SHEAR.Y", 2, 3): 0.5, (2, "COND.", 2, None): 0.0}
    rows = cs._largest_differences(port, ours)
    # kinds in the fixed order R, DEFL.Y, ROTN.Z, SHEAR.Y, MOMENT.Z; absent kinds (ROTN.Z,
    # MOMENT.Z) and kinds outside the list (COND.) give no row
    assert [r[0] for r in rows] == ["R", "DEFL.Y", "SHEAR.Y"]
    r, d, sh = rows
    assert r[:7] == ["R", 2, 2, "", "", 1.0, 0.9] and r[7] == pytest.approx(0.1 / 1.0)
    assert d[:7] == ["DEFL.Y", 2, 1, 3, "", 0.2, 0.25] and d[7] == pytest.approx(0.05 / 0.4)
    # every port value of the kind zero: the difference is not scaled (scale 1)
    assert sh[:7] == ["SHEAR.Y", 1, 2, 2, 3, 0.0, 0.5] and sh[7] == pytest.approx(0.5)


# ---- Appendix H --------------------------------------------------------------------------

def _golden_events():
    """(R, joint, change) of each Appendix H cycle, from the printed R and the COND. changes."""
    golden = gh.load()
    r = {f.cycle: float(f.value) for f in golden if f.kind == "R"}
    cond = {(f.cycle, f.joint): f.text for f in golden if f.kind == "COND."}
    before = {j: "pin" for j in range(1, 10)}
    before[9] = "fixed (+)"                  # the axis member is built in from the start (line 60)
    out = []
    for c in sorted(r):
        for j in range(1, 10):
            now = cond[c, j]
            if now != before[j]:
                sign = "-" if "(-)" in now + before[j] else "+"
                out.append((r[c], j, f"{'unlock' if now == 'pin' else 'lock'} {sign}"))
                before[j] = now
    return out


def test_appendix_h_rows_are_the_three_coefficient_and_rule_choices(appendix_h):
    s, solves, _ = appendix_h
    assert [t.name for t in s.tables] == ["clean_appendix_h", "clean_vs_port_appendix_h"]
    rows = s.tables[0].rows
    assert [r[:2] for r in rows] == [["printed", "pontoon"], ["printed", "physical"],
                                     ["derived", "physical"]]
    assert [(a, k) for _, a, k, _ in solves] == [(("beams", "printed"), {"rules": "pontoon"}),
                                                (("beams", "printed"), {"rules": "physical"}),
                                                (("beams", "derived"), {"rules": "physical"})]
    for st, *_ in solves:                     # Appendix H: the symmetric half, 8 members
        assert st.symmetric_half and st.n == 8
    for coef, rules, matched, consistent, _ in rows:
        assert s.summary[f"appendix_h_{coef}_{rules}_matched"] == matched
        assert 0 < matched <= consistent <= 300
    # "follows the legacy program through cycles 1-3": 60 printed fields a cycle
    assert rows[0][2] >= 3 * 60
    assert rows[0][2] > rows[1][2] and rows[0][2] > rows[2][2]


def test_appendix_h_events_with_pontoon_s_rules_are_the_printed_cycles(appendix_h):
    s, _, _ = appendix_h
    events = [e.split() for e in s.tables[0].rows[0][4].split("; ")]
    golden = _golden_events()
    assert [(int(j), f"{c} {d}") for _, j, c, d in events] == [(j, ch) for _, j, ch in golden]
    for (lf, _, _, _), (r, _, _) in list(zip(events, golden))[:3]:
        assert lf == f"{r:.10f}"               # cycles 1-3 to the 10 decimals shown
    # cycle 4: "R(4) = .46070 printed against .46409" (the text, PONTOON quirk 17)
    assert golden[3][0] == pytest.approx(0.46070, abs=5e-6)
    assert float(events[3][0]) == pytest.approx(0.46409, abs=5e-6)
    assert "R(4) = .46070 printed against .46409" in " ".join(s.text)
    # with the physical rules the unlock comes later than the printed one (quirk 12)
    physical = [e.split() for e in s.tables[0].rows[1][4].split("; ")]
    assert [e[1:] for e in physical[:3]] == [e[1:] for e in events[:3]]
    assert float(physical[2][0]) > float(events[2][0])


def test_appendix_h_port_table_counts_every_printed_field_of_each_kind(appendix_h):
    s, _, _ = appendix_h
    golden = gh.load()
    t = s.tables[1]
    assert [r[0] for r in t.rows] == ["R", "DEFL.Y", "ROTN.Z", "SHEAR.Y", "MOMENT.Z"]
    for kind, n, cycle, joint, member, port, ours, rel in t.rows:
        values = [float(f.value) for f in golden if f.kind == kind]
        assert n == len(values)                     # the port prints every field Appendix H does
        assert 1 <= cycle <= 5
        assert (joint == "") == (kind == "R") and (member == "") == (kind in ("R", "DEFL.Y", "ROTN.Z"))
        # the port reproduces the printed values (300 of 300), so the scale is Appendix H's
        assert rel == pytest.approx(abs(port - ours) / max(abs(v) for v in values), rel=1e-3)
    r = t.rows[0]
    assert r[2] == 4 and r[5] == pytest.approx(0.46070, abs=5e-6)


# ---- section 4.1.10.1 ----------------------------------------------------------------------

def test_section_4_1_10_1_rows_cover_each_formulation_and_load_with_every_thesis_step(section_4_1_10_1):
    s, solves, _ = section_4_1_10_1
    (t,) = s.tables
    combos = [("beams", "printed"), ("beams", "derived"), ("rigid-modules", "derived")]
    assert [a for _, a, _, _ in solves] == [c for c in combos for _ in ("uniform", "centre")]
    for st, *_ in solves:                      # nine pontoons, EI = 17000 as the caption says
        assert st.n == 9 and {m.EI for m in st.modules} == {17000.0}
    assert "EI = 17000" in t.caption
    steps = [st for st in g4.steps() if st.events]
    by_combo: dict = {}
    for row in t.rows:
        by_combo.setdefault(tuple(row[:3]), []).append(row[3:])
    assert list(by_combo) == [(f, c if f == "beams" else "n/a", load)
                              for f, c in combos for load in ("uniform", "centre")]
    for combo, rows in by_combo.items():
        shown = [(r[0], r[2]) for r in rows if r[0] != ""]
        assert shown == [(st.step, ", ".join(sorted(
            f"{e.joint} {e.action} {'+' if e.direction == 'positive' else '-'}" for e in st.events)))
            for st in steps], combo
    # derived coefficients lock each mirror pair in one event, printed ones split some (the text)
    notes = {combo: " ".join(r[5] for r in rows) for combo, rows in by_combo.items()}
    assert "2 events" not in notes["beams", "derived", "centre"]
    assert "2 events" in notes["beams", "printed", "centre"] + notes["beams", "printed", "uniform"]


# ---- chapter 3 as rigid modules ------------------------------------------------------------

def test_chapter3_structure_is_table_1_under_15_kg_lifting_pontoon_5(chapter3):
    s, solves, _ = chapter3
    ((st, args, _, _),) = solves
    assert args == ("rigid-modules",)
    L, B, D, T, D1, D2, L1, H, G, RO = (float(v) for v in T1PARAM.read_text().split())
    assert st.n == 9 and st.gap == L1
    for m in st.modules:
        assert (m.length, m.breadth, m.height, m.draft) == (L, B, D, T)
        assert m.mass == pytest.approx(RO * L * B * T, rel=1e-12)     # 5.04 kg, Table 1
    for c in st.connections:
        assert c.lock_positive == c.lock_negative == pytest.approx(2 * (D1 - D2) / H, abs=5e-7)
    assert (st.water.density, st.water.g) == (RO, G)
    expected = np.zeros(9)
    expected[4] = -15.0 * G                          # upward: positive is downward
    assert np.array_equal(st.loads.centre_forces, expected)


def test_chapter3_figure_draws_the_eight_inner_joints_to_15_kg_with_the_stops(chapter3):
    s, solves, figures = chapter3
    result = solves[0][3]
    (fig,) = figures
    (ax,) = fig.axes
    curves = [ln for ln in ax.lines if ln.get_label().startswith("joint")]
    assert [ln.get_label() for ln in curves] == [f"joint {j}" for j in range(2, 10)]
    for ln in curves:
        x = ln.get_xdata()
        assert x[0] == 0.0 and x[-1] == pytest.approx(15.0)       # kg: load factor 1 is 15 kg
        assert len(x) == len(result.steps) + 1
    for k, j in enumerate(range(2, 10)):           # joint j's curve is its relative rotation
        assert np.allclose(curves[k].get_ydata()[1:],
                           [st.relative_rotation[j - 1] for st in result.steps])
    stops = sorted(ln.get_ydata()[0] for ln in ax.lines if not ln.get_label().startswith("joint"))
    assert stops == pytest.approx([-0.011765, 0.011765])
    assert curves[0].get_color() == curves[-1].get_color()        # joints 2 and 9 mirror
    assert "upward load" in ax.get_xlabel() and "(kg)" in ax.get_xlabel()
    assert "relative rotation" in ax.get_ylabel()
    assert s.figures[0].name == "clean_chapter3_relative_pitch"
    assert "inner joints are 2-9" in s.figures[0].caption
    assert "joint k and 11-k" in s.figures[0].caption
    assert "(joints 1 and 10 are the free ends, so the inner joints are 2-9)" in s.figures[0].caption
    assert [t.get_text() for t in ax.get_legend().get_texts()] == [f"joint {j}" for j in range(2, 10)]


def test_chapter3_counts_the_events_and_unlocks_it_states(chapter3):
    s, solves, _ = chapter3
    result = solves[0][3]
    unlocks = [e for e in result.events if e.change.startswith("unlock")]
    locks = [e for e in result.events if e.change.startswith("lock")]
    assert len(unlocks) + len(locks) == len(result.events)
    assert unlocks                       # the load path unlocks, which RIGID1/RIGID2 cannot
    assert s.summary == {"chapter3_events": len(result.events), "chapter3_unlocks": len(unlocks)}
    assert (f"{len(result.events)} events, {len(unlocks)} of them unlocks") in s.text[-1]
    # the final state carries the load: rho g L b sum(heave) = -15 kg g (vertical equilibrium)
    L, B = 0.6, 0.28
    assert 1000.0 * L * B * float(np.sum(result.heave)) == pytest.approx(-15.0, rel=1e-9)


# ---- the moving load with derived coefficients ---------------------------------------------

def test_moving_load_runs_each_unit_of_the_port_s_structure_and_is_mirror_symmetric(moving_load):
    from pontoon.io.pont_dat import read_pont_dat
    from pontoon.reproduction.sections import moving_load as ml

    s, solves, _ = moving_load
    assert len(solves) == 15
    template = ml.CASE.read_text(encoding="latin-1")
    for unit, (st, args, _, _) in enumerate(solves, 1):
        assert args == ("beams", "derived")
        dat = read_pont_dat(ml.whole_structure_pont_dat(unit, template))
        assert st.n == dat.n == 15
        assert np.array_equal(st.loads.uniform, dat.loads.uniform)      # 12000 on unit `unit`
        for a, b in zip(st.modules, dat.modules):
            assert (a.length, a.EI) == (b.length, pytest.approx(b.EI, rel=1e-12))
            assert a.breadth * st.water.density * st.water.g == pytest.approx(
                b.breadth * dat.water.density * dat.water.g, rel=1e-12)
        assert [(c.kind, c.lock_positive, c.lock_negative) for c in st.connections] == \
            [(c.kind, c.lock_positive, c.lock_negative) for c in dat.connections]
    finals = [r.final.displacement for *_, r in solves]
    worst = max(float(np.max(np.abs(finals[u] - finals[14 - u][::-1]))) for u in range(15))
    scale = max(float(np.max(np.abs(f))) for f in finals)
    assert worst < 1e-9 * scale
    assert s.summary["moving_load_mirror_residual_m"] < 1e-9
    assert "(the original: 0.03 m)" in s.text[-1] and "unit u and unit 16-u" in s.text[-1]


# ---- build(), the parts' texts, the figure's title, Table 3's module (session 8) ------------

def test_build_opens_with_the_docstring_s_list_and_runs_the_four_parts_in_order(monkeypatch):
    """build() with each part replaced by a recorder (the parts have their own fixtures above):
    one section, the module docstring's list of what it compares first, then the four parts in
    the docstring's order (Appendix H, 4.1.10.1, chapter 3, the moving load)."""
    called = []
    for name in ("_appendix_h", "_section_4_1_10_1", "_chapter3", "_moving_load"):
        monkeypatch.setattr(cs, name, lambda s, name=name: called.append((name, s)))
    s = cs.build()
    assert (s.key, s.title) == ("clean_solver", "The clean solver on the thesis's examples")
    assert [n for n, _ in called] == ["_appendix_h", "_section_4_1_10_1", "_chapter3", "_moving_load"]
    assert all(sec is s for _, sec in called)
    (text,) = s.text
    assert text.startswith("- Appendix H with the printed coefficients and PONTOON's own event rules")
    assert "- Section 4.1.10.1 in both formulations" in text
    assert text.endswith("- The moving load with derived coefficients: mirror symmetric, unlike the original.\n")


def test_section_4_1_10_1_text_says_the_corrected_model_has_no_step_6_before_r_1(section_4_1_10_1):
    """The part's one paragraph, and its claim held by the table: with the derived coefficients
    (both formulations) thesis step 6 (joints 4 and 7 at R = 1) has no event of ours."""
    s, _, _ = section_4_1_10_1
    (text,) = s.text
    assert text.startswith("The clean solver with the derived coefficients locks each mirror pair in one event")
    assert "the corrected model has no event before R = 1" in text
    (t,) = s.tables
    step6 = [r for r in t.rows if r[3] == 6]
    assert len(step6) == 6                                    # one per formulation and load
    for r in step6:
        if r[1] in ("derived", "n/a"):
            assert r[6:8] == ["", ""] and r[8].startswith("blank: the load path reaches R = 1")


def test_chapter3_figure_has_its_title(chapter3):
    _, _, figures = chapter3
    (ax,) = figures[0].axes
    assert ax.get_title() == ("Clean solver, rigid modules, Table 1: locking and unlocking "
                              "(cf. thesis figs 3.4d, 3.5d)")


def test_moving_load_units_are_table_3_s_12_m_units_2_m_high_at_0_5_m_draft(moving_load):
    """Thesis Table 3 (section 4.1.10.2): length 12, height 2, draft 0.5 m; the unit 12 m wide."""
    _, solves, _ = moving_load
    for st, *_ in solves:
        for m in st.modules:
            assert (m.length, m.breadth, m.height, m.draft) == (12.0, 12.0, 2.0, 0.5)
        assert (st.water.density, st.water.g) == (1000.0, 1.0) and not st.symmetric_half
