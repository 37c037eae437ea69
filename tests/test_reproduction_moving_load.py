"""The report's moving-load section (pontoon/reproduction/sections/moving_load.py, thesis section
4.1.10.2) built in the test with its figures recorded (their data, not their pixels): the table
and the numbers of its text read back from the shapes drawn, the clean sweep's mirror symmetry,
the whole structure's PONT.DAT line by line against Appendix H's, and the pont.out parser on
Appendix H's printed fields (golden/appendix_h.py)."""
from __future__ import annotations

import contextlib
import io

import numpy as np
import pytest

from golden import appendix_h as gh
from pontoon.reproduction.sections import moving_load as ml

pytest.importorskip("matplotlib")
port = pytest.importorskip("legacy.pontoon")

TEMPLATE = ml.CASE.read_text(encoding="latin-1")


@pytest.fixture(scope="module")
def built():
    import pontoon.reproduction.report as report
    from pontoon.sweep import figures

    drawn: dict[str, list] = {"shapes": [], "mirror": [], "envelope": [], "shape_figure": []}

    def recorder(key):
        def record(*args, **kwargs):
            drawn[key].append((args, kwargs))
            return b"not rendered"
        return record

    def shape_figure(name, title, x, shapes, labels, caption, **kwargs):
        drawn["shape_figure"].append((name, title, x, shapes, labels, caption))
        return report.Figure(name, b"not rendered", caption)

    real_run, real_sweep = port.run, ml.clean_sweep

    def run(text, **kwargs):                 # the port's runs: their pont.out, in order
        out = real_run(text, **kwargs)
        drawn["port_runs"].append((text, kwargs, out[0]))
        return out

    def clean_sweep():
        drawn["sweep"] = real_sweep()
        return drawn["sweep"]

    drawn["port_runs"] = []
    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(figures, "shapes_figure", recorder("shapes"))
        mp.setattr(figures, "mirror_figure", recorder("mirror"))
        mp.setattr(figures, "envelope_figure", recorder("envelope"))
        mp.setattr(ml, "shape_figure", shape_figure)
        mp.setattr(port, "run", run)
        mp.setattr(ml, "clean_sweep", clean_sweep)
        with contextlib.redirect_stderr(io.StringIO()) as err:
            s = ml.build()
    drawn["stderr"] = err.getvalue()
    return s, drawn


def test_the_whole_structure_s_pont_dat_changes_only_type_joints_and_loads():
    half = TEMPLATE.replace("\x1a", "").splitlines()
    for unit in (1, 8, 15):
        text = ml.whole_structure_pont_dat(unit, TEMPLATE)
        assert text.endswith("\r\n\x1a") and "\r\n" in text
        lines = text[:-1].split("\r\n")[:-1]
        assert len(lines) == 12 + 15
        assert lines[0] == " 2" + half[0][2:]              # structure type 2: the whole structure
        assert lines[1].startswith(" 16") and lines[1][3:] == half[1][3:]     # 16 joints
        assert lines[2:12] == half[2:12]                     # every other number spelled as there
        assert [ln.strip() for ln in lines[12:]] == ["12000" if u == unit else "0"
                                                     for u in range(1, 16)]


def test_a_template_without_pontinput1_s_layout_is_refused():
    with pytest.raises(ValueError) as e:
        ml.whole_structure_pont_dat(1, TEMPLATE.replace("Structure type", "Structure kind", 1))
    assert str(e.value) == f"{ml.CASE} does not have PONTINPUT1's layout"
    # the second rule on its own: the first line right, the second not the joints' count
    assert "Nodes" in TEMPLATE.splitlines()[1]
    with pytest.raises(ValueError) as e:
        ml.whole_structure_pont_dat(1, TEMPLATE.replace("Nodes", "Members", 1))
    assert str(e.value) == f"{ml.CASE} does not have PONTINPUT1's layout"


def test_cycles_reads_r_deflections_and_conditions_of_appendix_h():
    out, _ = port.run(TEMPLATE, masks="appendix-h")
    cycles = ml._cycles(out)
    golden = gh.load()
    assert sorted(cycles) == [1, 2, 3, 4, 5]
    for f in golden:
        c = cycles[f.cycle]
        if f.kind == "R":
            assert c["R"] == pytest.approx(float(f.value), rel=1e-15)
        elif f.kind == "DEFL.Y":
            assert c["DEFL.Y"][f.joint] == pytest.approx(float(f.value), abs=5e-7)
        elif f.kind == "COND.":
            assert c["COND."][f.joint] == f.text
    assert all(len(c["DEFL.Y"]) == len(c["COND."]) == 9 for c in cycles.values())


def test_the_table_is_read_from_the_shapes_drawn(built):
    s, drawn = built
    (t,) = s.tables
    assert t.name == "moving_load" and len(t.columns) == 7
    ((args, _),) = [d for d in drawn["shapes"] if "legacy PONTOON port" in d[0][3]]
    x, finals, labels, _title = args
    assert list(x) == [12.0 * j for j in range(16)]                 # 16 joints, 12 m units
    assert labels == [f"load on unit {u}" for u in range(1, 16)]
    assert [r[0] for r in t.rows] == list(range(1, 16))
    for (unit, cycles, port_max, port_at, locked, clean_max, clean_at), y in zip(t.rows, finals):
        assert len(y) == 16 and cycles >= 1 and 0 <= locked <= 14
        assert port_max == float(np.max(y)) and port_at == int(np.argmax(y)) + 1
        assert port_at in (unit, unit + 1)          # the largest deflection is at the loaded unit
        assert clean_at in (unit, unit + 1)
    # the clean sweep is mirror-symmetric: unit u and unit 16-u, joint j and joint 17-j
    for a, b in zip(t.rows, t.rows[::-1]):
        assert a[5] == pytest.approx(b[5], abs=1e-6)
        assert a[6] + b[6] == 17 or a[6] == b[6] == 8 or {a[6], b[6]} == {8, 9}


def test_the_text_and_summary_state_the_numbers_of_the_table(built):
    s, drawn = built
    rows = s.tables[0].rows
    ((args, _),) = [d for d in drawn["shapes"] if "legacy PONTOON port" in d[0][3]]
    finals = args[1]
    ends, interior = (rows[0][2], rows[-1][2]), [r[2] for r in rows[1:14]]
    ratio = [min(ends) / max(interior), max(ends) / min(interior)]
    text = " ".join(s.text)
    assert (f"the end sinks {ends[0]:.4f} m (unit 1) and {ends[1]:.4f} m (unit 15): "
            f"{ratio[0]:.2f} to {ratio[1]:.2f} times the largest deflection under an interior "
            f"unit ({min(interior):.4f} to {max(interior):.4f} m, units 2-14)") in text
    assert f"The clean solver's sweep gives {rows[0][5]:.4f} m at both ends." in text
    mirror = max(float(np.max(np.abs(finals[k] - finals[14 - k][::-1]))) for k in range(15))
    assert f"unit u and on unit 16-u give deflected shapes that differ by up to {mirror:.4f} m" in text
    assert s.summary["units"] == 15 and s.summary["runs"] == 15 and s.summary["sweep_cases"] == 15
    assert s.summary["mirror_residual_m"] == round(mirror, 6) and mirror > 1e-3
    assert s.summary["max_deflection_m"] == round(max(float(np.max(y)) for y in finals), 6)
    assert s.summary["end_to_interior_ratio"] == [round(r, 3) for r in ratio]
    assert s.summary["sweep_mirror_residual_m"] < 1e-9
    assert 0 <= s.summary["sweep_locked_joints_at_end"] <= 15 * 14


def test_the_figures_show_the_units_the_thesis_figures_show(built):
    s, drawn = built
    assert [f.name for f in s.figures] == [
        "moving_load_units_1_2_3", "moving_load_units_4_6_8", "moving_load_all",
        "moving_load_mirror", "moving_load_sweep", "moving_load_envelope"]
    ((args, _),) = [d for d in drawn["shapes"] if "legacy PONTOON port" in d[0][3]]
    finals = args[1]
    for (name, title, x, shapes, labels, caption), units, fig in zip(
            drawn["shape_figure"], ((1, 2, 3), (4, 6, 8)), ("4.13-4.15", "4.16")):
        assert labels == [f"load on unit {u}" for u in units]
        assert all(y is finals[u - 1] for y, u in zip(shapes, units))
        assert list(x) == [12.0 * j for j in range(16)]
        assert f"figs {fig}" in title and f"figures {fig}" in caption
    ((margs, _),) = drawn["mirror"]
    assert margs[1] is finals and list(margs[0]) == [12.0 * j for j in range(16)]
    sweep = [d for d in drawn["shapes"] if "sweep" in d[0][3]]
    assert len(sweep) == 1 and len(sweep[0][0][1]) == 15
    assert sweep[0][0][2] == [f"load on unit {u}" for u in range(1, 16)]
    ((eargs, ekw),) = drawn["envelope"]
    assert ekw == {"force": "(kgf m)"}
    assert "cf. thesis figure 4.17" in s.figures[2].caption


# ---- session 8: the port's columns from its own pont.out, the clean columns from the sweep's
# shapes, the sweep's summary from its table, the build without the port, the sweep's refusal --

def _clean_shapes(drawn):
    (sweep,) = [d for d in drawn["shapes"] if "sweep" in d[0][3]]
    return sweep[0][1]


def test_the_section_opens_with_the_docstring_s_description(built):
    s, _ = built
    assert s.text[0].startswith("The structure (Table 3; Appendix H's input): 15 pontoon units of "
                                "12 m in line, E = 2.1e10, I = 3.2, K = 12000,")
    assert s.text[0].endswith("Figure 4.18 (the load steps with the load on unit 8) is in the "
                              "Appendix H section. ") and "\n" not in s.text[0]


def test_the_port_columns_are_each_run_s_last_cycle(built):
    """Each unit's run of the port (recorded) read with golden.appendix_h's parser in the test:
    its number of cycles, the last cycle's largest DEFL.Y and its joint, and the joints whose
    last COND. is not 'pin'."""
    s, drawn = built
    runs = drawn["port_runs"]
    assert len(runs) == 15
    for row, (text, kwargs, out) in zip(s.tables[0].rows, runs):
        assert text == ml.whole_structure_pont_dat(row[0], TEMPLATE) and kwargs == {"masks": "appendix-h"}
        fields = gh.parse_report(out)
        last = max(f.cycle for f in fields)
        assert row[1] == len({f.cycle for f in fields}) == last
        defl = {f.joint: float(f.value) for f in fields if f.kind == "DEFL.Y" and f.cycle == last}
        assert sorted(defl) == list(range(1, 17))
        top = max(defl.values())
        assert row[2] == top and row[3] == min(j for j, v in defl.items() if v == top)
        cond = [f.text.strip() for f in fields if f.kind == "COND." and f.cycle == last]
        assert len(cond) == 16 and row[4] == sum(c != "pin" for c in cond)
    assert any(r[4] > 0 for r in s.tables[0].rows)             # locks are counted, not all pins


def test_the_clean_columns_are_the_sweep_s_largest_deflection_and_its_joint(built):
    s, drawn = built
    clean = _clean_shapes(drawn)
    for row, w in zip(s.tables[0].rows, clean):
        assert row[5] == round(float(np.max(w)), 6)
        assert row[6] == int(np.argmax(w)) + 1 or abs(w[row[6] - 1] - np.max(w)) <= 1e-9 * np.max(w)


def test_the_sweep_summary_is_its_table_s(built):
    """The largest deflection of the 15 shapes, and the joints whose final state is not free
    (JointState.FREE = 0) counted over the sweep's table, read with pyarrow in the test."""
    s, drawn = built
    clean = _clean_shapes(drawn)
    spec, table = drawn["sweep"]
    assert s.summary["sweep_max_deflection_m"] == round(max(float(np.max(w)) for w in clean), 6)
    states = table.column("state").to_pylist()
    assert len(states) == 15 and all(len(st) == 16 for st in states)
    locked = sum(v != 0 for st in states for v in st)
    assert s.summary["sweep_locked_joints_at_end"] == locked and 0 < locked < 15 * 16


def test_without_the_port_only_the_clean_sweep_is_drawn(built, monkeypatch):
    """build() when _port_runs finds no port or no input (its own test is in
    test_reproduction_missing_ingredients.py): the sentence, available = False, no table, and the
    sweep's two figures only (the sweep of the fixture reused, not run again)."""
    from pontoon.sweep import figures

    _, drawn = built
    monkeypatch.setattr(ml, "_port_runs", lambda: None)
    monkeypatch.setattr(ml, "clean_sweep", lambda: drawn["sweep"])
    monkeypatch.setattr(figures, "shapes_figure", lambda *a, **k: b"not rendered")
    monkeypatch.setattr(figures, "envelope_figure", lambda *a, **k: b"not rendered")
    s = ml.build()
    assert s.text[1] == ("The legacy PONTOON port or Appendix H's PONT.DAT is missing: only the "
                         "clean solver's sweep was run.")
    assert len(s.text) == 2 and not s.tables
    assert [f.name for f in s.figures] == ["moving_load_sweep", "moving_load_envelope"]
    assert s.summary["available"] is False and s.summary["sweep_cases"] == 15
    assert "units" not in s.summary and "mirror_residual_m" not in s.summary


@pytest.mark.parametrize("complete, failed", [(False, 0), (True, 1)])
def test_a_sweep_that_did_not_complete_is_not_drawn(monkeypatch, complete, failed):
    from types import SimpleNamespace

    from pontoon.sweep import runner

    summary = SimpleNamespace(complete=complete, failed=failed)
    monkeypatch.setattr(runner, "run", lambda spec, out, how, progress: summary)
    with pytest.raises(RuntimeError) as e:
        ml.clean_sweep()
    assert str(e.value) == f"the moving-load sweep did not complete: {summary}"


def test_the_section_s_sweep_runs_quietly(built):
    """The in-process sweep inside ``pontoon reproduce`` draws no progress bar of its own."""
    _, drawn = built
    assert drawn["stderr"] == ""


def test_the_end_sentence_on_hand_made_port_rows(built, monkeypatch):
    """The port's rows replaced by hand-made ones in which unit 2 has the largest interior
    deflection and unit 14 the smallest (on the real runs neither is an extreme): the sentence's
    numbers by hand, 0.5 / 0.4 = 1.25 and 0.6 / 0.2 = 3.00, and the mirror 0.4 - 0.2 = 0.2 m."""
    from pontoon.sweep import figures

    _, drawn = built
    top = {1: 0.6, 2: 0.4, 14: 0.2, 15: 0.5}
    rows = [[u, 3, top.get(u, 0.3), u, 2] for u in range(1, 16)]
    finals = [np.full(16, top.get(u, 0.3)) for u in range(1, 16)]
    monkeypatch.setattr(ml, "_port_runs", lambda: (finals, rows))
    monkeypatch.setattr(ml, "clean_sweep", lambda: drawn["sweep"])
    monkeypatch.setattr(ml, "shape_figure", lambda *a, **k: "figure")
    for name in ("shapes_figure", "mirror_figure", "envelope_figure"):
        monkeypatch.setattr(figures, name, lambda *a, **k: b"not rendered")
    s = ml.build()
    assert ("With the load on an end unit the end sinks 0.6000 m (unit 1) and 0.5000 m (unit 15): "
            "1.25 to 3.00 times the largest deflection under an interior unit (0.2000 to 0.4000 m, "
            "units 2-14).") in s.text[1]
    assert "differ by up to 0.2000 m" in s.text[2]
    assert s.summary["end_to_interior_ratio"] == [1.25, 3.0]
    assert s.summary["max_deflection_m"] == 0.6 and s.summary["mirror_residual_m"] == 0.2
