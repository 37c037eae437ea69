"""The report's Appendix H section (pontoon/reproduction/sections/appendix_h.py) built in the
test without pcbasic (``have_tool`` answers no: the emulator's runs take minutes and have their
own tests) and with its figure recorded: the counts table against the mismatch tables and the
300 printed fields (golden/appendix_h.py), figure 4.18's curves against the printed
deflections, and the reconciliation's numbers against Appendix H and the text's own claims."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from golden import appendix_h as gh
from pontoon.reproduction.sections import appendix_h as ah
from tests.figure_recorder import close_figures, record_figures

pytest.importorskip("matplotlib")
pytest.importorskip("legacy.pontoon")


@pytest.fixture(scope="module")
def built():
    with pytest.MonkeyPatch.context() as mp:
        figures = record_figures(mp, ah)
        mp.setattr(ah, "have_tool", lambda name: False)
        s = ah.build()
    yield s, figures
    close_figures(figures)


def test_the_counts_table_has_a_row_per_spelling_and_arithmetic_and_agrees_with_the_mismatches(built):
    s, _ = built
    golden = gh.load()
    assert s.summary["golden_fields"] == len(golden) == 300
    counts = s.tables[0]
    assert counts.name == "appendix_h_counts"
    stems = [Path(n).stem.lower().replace("-", "_") for n in ah.SPELLINGS]
    keys = [f"port_{a.replace('-', '_')}_{stem}" for stem in stems for a in ah.ARITHMETIC]
    assert [r[0] for r in counts.rows] == keys
    mismatches = {t.name: t for t in s.tables[1:] if t.name.startswith("appendix_h_mismatches_")}
    for key, what, matched, total, consistent in counts.rows:
        assert total == 300 and matched <= consistent <= 300
        assert s.summary[f"{key}_matched"] == matched
        name = f"appendix_h_mismatches_{key}"
        assert (name in mismatches) == (matched < 300)
        if matched < 300:
            assert len(mismatches[name].rows) == 300 - matched
            assert mismatches[name].folded
        arith = next(a for a in ah.ARITHMETIC if key.startswith(f"port_{a.replace('-', '_')}_"))
        assert f"--arithmetic {arith} " in what
    # the x87 port on the exact spelling reproduces every printed digit (legacy/QUIRKS.md)
    assert s.summary["legacy_port_matched"] == 300 == counts.rows[0][2]
    assert s.summary["fig_4_18_axis_x_m"] == 90.0
    assert s.summary["fig_4_18_series"] == ["golden", "port"]
    assert any(t.startswith("pcbasic is not installed here") for t in s.text)
    assert s.text[0].startswith("Appendix H prints 300 fields")


def test_figure_4_18_draws_the_printed_and_the_port_s_deflections_of_each_cycle(built):
    s, figures = built
    golden = gh.load()
    ((ax, *_),) = [f.axes for f in figures]
    curves = [ln for ln in ax.lines if ln.get_label().startswith("cycle")]
    assert [ln.get_label() for ln in curves] == [f"cycle {c}, {w}" for c in range(1, 6)
                                                 for w in ("Appendix H", "port")]
    for c in range(1, 6):
        printed = [float(f.value) for f in golden if f.kind == "DEFL.Y" and f.cycle == c]
        for ln in curves[2 * c - 2:2 * c]:
            assert list(ln.get_xdata()) == [0, 12, 24, 36, 48, 60, 72, 84, 90]
            assert ln.get_ydata() == pytest.approx(printed, abs=5e-7)
        assert curves[2 * c - 2].get_linestyle() == "None"          # the printed values as marks
        assert curves[2 * c - 2].get_color() is not None
    axis = [ln for ln in ax.lines if not ln.get_label().startswith("cycle")]
    assert len(axis) == 1 and list(axis[0].get_xdata()) == [90, 90]
    assert ax.yaxis_inverted() and "+ down" in ax.get_ylabel()
    assert "fig 4.18" in ax.get_title()
    assert s.figures[0].name == "appendix_h_fig_4_18"


def test_the_reconciliation_s_numbers_are_appendix_h_s_and_agree_once_exact(built):
    s, _ = built
    golden = gh.load()
    (t,) = [t for t in s.tables if t.name == "appendix_h_vs_moving_load"]
    half_p, half_e, whole_p, whole_e = t.rows
    assert [r[:2] for r in t.rows] == [["symmetric half (Appendix H)", "printed"],
                                       ["symmetric half (Appendix H)", "exact"],
                                       ["whole, 15 units, load on unit 8", "printed"],
                                       ["whole, 15 units, load on unit 8", "exact"]]
    r1 = next(float(f.value) for f in golden if f.kind == "R" and f.cycle == 1)
    axis = next(float(f.value) for f in golden if f.kind == "DEFL.Y" and f.cycle == 5 and f.joint == 9)
    at84 = next(float(f.value) for f in golden if f.kind == "DEFL.Y" and f.cycle == 5 and f.joint == 8)
    assert half_p[2] == 5 and half_p[3] == f"{r1:.6f}"
    assert float(half_p[5]) == pytest.approx(axis, abs=1.5e-6)       # 0.331376 at 90 m
    assert float(half_p[4]) == pytest.approx(at84, abs=1.5e-6)       # joint 8 at 84 m
    assert whole_p[6] == "0.326730"         # the moving-load table's unit 8 (the docstring)
    for r in (half_p, half_e):
        assert r[6] == "" and r[5] != ""
    for r in (whole_p, whole_e):
        assert r[5] == "" and r[6] != ""
    # "with every coefficient exact the two agree"
    exact = [float(half_e[4]), float(whole_e[4]), float(whole_e[6])]
    assert max(exact) - min(exact) < 1e-5
    assert whole_e[3] == whole_p[3] and abs(float(half_e[3]) - float(whole_e[3])) <= 1.5e-6
    text = s.text[-1]
    assert text.startswith(f"Appendix H's largest deflection, {half_p[5]} m, and the moving-load "
                           f"table's {whole_p[6]} m for unit 8")
    assert f"joint 8 at 84 m ({half_p[4]} m)" in text
    assert f"its first load factor is {half_p[3]} where the whole structure's is {whole_p[3]}" in text
    assert f"takes {whole_p[2]} cycles to the half's {half_p[2]}" in text
    assert (f"{half_e[4]} m at 84 m in the half, {whole_e[4]} and {whole_e[6]} m at 84 and 96 m "
            "in the whole") in text


def test_joint_positions_are_seven_units_and_a_half():
    assert ah.JOINT_X.tolist() == [0, 12, 24, 36, 48, 60, 72, 84, 90]
    data = ah.cycles_figure_data(gh.load(), None)
    assert data["port"] == [] and len(data["golden"]) == 5
    assert all(len(y) == 9 for y in data["golden"])


def test_the_original_under_pcbasic_is_run_with_both_masks_and_a_timeout_is_said(monkeypatch):
    """The pcbasic branch of _runs with the emulator replaced (its real runs take minutes and are
    tested in test_report_html): what it is given, the rows it makes, the note on a timeout."""
    from legacy import oracle

    calls = []

    class Run:
        def text(self, name):
            assert name == "PONT.OUT"
            return "pont.out text"

    def run_basic(program, inputs, source=None, timeout=None):
        calls.append((program, inputs, source, timeout))
        if len(calls) == 2:
            raise oracle.OracleTimeout("too slow")
        return Run()

    monkeypatch.setattr(ah, "optional", lambda name: None)          # no port runs
    monkeypatch.setattr(ah, "have_tool", lambda name: name == "pcbasic")
    monkeypatch.setattr(oracle, "run_basic", run_basic)
    notes: list[str] = []
    runs = ah._runs(notes)
    assert [c[0] for c in calls] == ["PONTOON", "PONTOON"]
    for (_, inputs, source, timeout), masks in zip(calls, ("printed", "appendix-h")):
        assert inputs == {"PONT.DAT": ah.CASE.read_bytes(),
                          "PCBASIC.INI": (ah.CASES / "PCBASIC.INI").read_bytes()}
        assert source == oracle.pontoon_source(masks) and timeout == ah.PCBASIC_TIMEOUT == 900.0
    (key, what, out), = runs
    assert key == "pcbasic_printed_masks" and out == "pont.out text"
    assert "printed output masks, on PONT-exact.DAT" in what and "with /D" in what
    assert notes == ["pcbasic did not finish PONTOON (appendix-h masks) within 900 s on this "
                     "machine (it takes seconds on an idle one): that row of the original under "
                     "the emulator is missing."]


def test_the_figure_s_legend_axis_note_and_joint_axis(built):
    _, figures = built
    ax = figures[0].axes[0]
    assert len(ax.get_legend().get_texts()) == 10
    (note,) = ax.texts
    assert note.get_text() == "axis of symmetry: joint 9,\nthe middle of unit 8 (90 m)"
    assert note.xy[0] == 90.0
    (top,) = ax.child_axes
    assert [t.get_text() for t in top.get_xticklabels()] == [str(j) for j in range(1, 10)]
    assert list(top.get_xticks()) == [0, 12, 24, 36, 48, 60, 72, 84, 90]


def test_deflections_are_ordered_by_cycle_and_joint_whatever_the_order_of_the_fields():
    """The parsed report lists its fields in print order, which is already by cycle and joint;
    here they come shuffled, with other kinds between them."""
    from types import SimpleNamespace as F

    fields = [F(kind="DEFL.Y", cycle=2, joint=3, value="0.5"), F(kind="ROTN.Z", cycle=1, joint=1, value="9"),
              F(kind="DEFL.Y", cycle=1, joint=2, value="-0.25"), F(kind="DEFL.Y", cycle=2, joint=1, value="0.125"),
              F(kind="DEFL.Y", cycle=1, joint=1, value="0.75"), F(kind="DEFL.Y", cycle=2, joint=2, value="1.5"),
              F(kind="R", cycle=1, joint=None, value="0.2")]
    got = ah._deflections(fields)
    assert [y.tolist() for y in got] == [[0.75, -0.25], [0.125, 1.5, 0.5]]


def test_figure_4_18_draws_only_the_port_cycles_there_are(monkeypatch):
    """Three printed cycles and a port that stopped after two, on three joints at 0, 12, 18 m:
    three mark curves, two port curves, the axis at the last joint, one top tick per joint, the
    axis note a tenth of the largest deflection above zero."""
    import matplotlib.pyplot as plt

    seen = record_figures(monkeypatch, ah, returns=b"png")
    golden = [np.array([0.1, 0.2, 0.3]), np.array([0.2, 0.4, 0.5]), np.array([0.1, 0.3, 0.4])]
    port = [np.array([0.1, 0.2, 0.31]), np.array([0.2, 0.41, 0.5])]
    x = np.array([0.0, 12.0, 18.0])
    ah.cycles_figure({"x": x, "golden": golden, "port": port})
    (fig,) = seen
    ax = fig.axes[0]
    curves = [ln for ln in ax.lines if ln.get_label().startswith("cycle")]
    assert [ln.get_label() for ln in curves] == ["cycle 1, Appendix H", "cycle 1, port",
                                                 "cycle 2, Appendix H", "cycle 2, port",
                                                 "cycle 3, Appendix H"]
    for ln, y in zip(curves, [golden[0], port[0], golden[1], port[1], golden[2]]):
        assert list(ln.get_xdata()) == list(x) and list(ln.get_ydata()) == list(y)
    (axis,) = [ln for ln in ax.lines if not ln.get_label().startswith("cycle")]
    assert list(axis.get_xdata()) == [18.0, 18.0]
    (note,) = ax.texts
    assert note.xy == pytest.approx((18.0, -0.05))                    # -0.1 * max 0.5
    (top,) = [a for a in fig.axes[0].child_axes]
    assert [t.get_text() for t in top.get_xticklabels()] == ["1", "2", "3"]
    assert list(top.get_xticks()) == list(x)
    assert len(ax.get_legend().get_texts()) == 5
    plt.close(fig)


# ---- session 8: the notes of _runs in the text, the paragraph on missed fields and its claims,
# the figure's x labels -----------------------------------------------------------------------

def test_what_could_not_be_run_is_said_in_the_text_after_the_count(monkeypatch):
    """build() with _runs replaced by one that runs nothing and leaves a note (as a pcbasic
    timeout does): the note stands after the opening sentence, the counts table is empty, the
    figure has the printed values alone, and no port count is claimed."""
    note = "pcbasic did not finish PONTOON (printed masks) within 900 s on this machine."
    monkeypatch.setattr(ah, "_runs", lambda notes: notes.append(note) or [])
    monkeypatch.setattr(ah, "have_tool", lambda name: True)
    monkeypatch.setattr(ah, "reconcile", lambda s: None)
    figures = record_figures(monkeypatch, ah)
    s = ah.build()
    close_figures(figures)
    assert s.text[0].startswith("Appendix H prints 300 fields") and s.text[1] == note
    assert s.text[2].startswith("Why fields are missed")            # pcbasic is there: no such line
    assert s.tables[0].name == "appendix_h_counts" and s.tables[0].rows == []
    assert s.summary["fig_4_18_series"] == ["golden"] and "legacy_port_matched" not in s.summary


def test_the_paragraph_on_missed_fields_holds_on_the_mismatch_tables(built):
    """'MBF double arithmetic (pcbasic) and plain IEEE double miss the last digits of the
    16-digit R values; PONT.DAT as PONTINPUT1 writes it under pcbasic spells .01 so that it is
    read in single precision, which moves every R in the 8th digit': on the exact spelling the
    x87 port has no mismatch and the other two miss all five R values by less than 1e-9
    (relative); on PONT.DAT every arithmetic misses R(1)-R(4) by 1e-9 to 1e-7 (R(5) is the
    cut at R = 1, missed only in its spelling)."""
    s, _ = built
    (why,) = [t for t in s.text if t.startswith("Why fields are missed")]
    assert "lines 101, 105 and 106 print 5 decimals where Appendix H has 6 (joints) and 4" in why
    tables = {t.name[len("appendix_h_mismatches_"):]: t for t in s.tables
              if t.name.startswith("appendix_h_mismatches_")}
    assert "port_x87_pont_exact" not in tables

    def r_moves(key):
        rows = [r for r in tables[key].rows if r[1] == "R"]
        assert [r[0] for r in rows] == [1, 2, 3, 4, 5], key
        return [abs(float(r[5]) / float(r[4]) - 1) for r in rows]
    for key in ("port_ieee_pont_exact", "port_mbf_double_pont_exact"):
        assert max(r_moves(key)) < 1e-9
    for key in ("port_x87_pont", "port_ieee_pont", "port_mbf_double_pont"):
        *moved, cut = r_moves(key)                 # R(5) is the cut at R = 1 either way
        assert all(1e-9 < d < 1e-7 for d in moved) and cut < 1e-15, key


def test_figure_4_18_labels_its_position_axis_and_its_joint_axis(built):
    _, figures = built
    ax = figures[0].axes[0]
    assert ax.get_xlabel() == "position along the half structure (m)"
    (top,) = ax.child_axes
    assert top.get_xlabel() == "joint"
