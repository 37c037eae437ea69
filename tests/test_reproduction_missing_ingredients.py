"""What the report's sections say and skip when an ingredient is missing (the legacy port, an
input file, the mat solver), and the event table's rows for thesis steps without a port cycle
and port cycles after the thesis's last step: branches the full build never takes here."""
from __future__ import annotations

import sys
from pathlib import Path
from types import SimpleNamespace

from golden import section_4_1_10_1 as golden
from pontoon.reproduction.sections import appendix_h as ah
from pontoon.reproduction.sections import moving_load as ml
from pontoon.reproduction.sections import section_4_1_10_1 as sec

NOWHERE = Path("/nonexistent/PONT.DAT")


def test_appendix_h_without_its_input_says_so_and_runs_nothing(monkeypatch):
    monkeypatch.setattr(ah, "CASE", NOWHERE)
    monkeypatch.setattr(ah, "_runs", lambda notes: (_ for _ in ()).throw(AssertionError("ran")))
    s = ah.build()
    assert s.text[-1] == f"The input {NOWHERE} is not in this checkout: nothing was run."
    assert s.summary == {"golden_fields": 300} and not s.tables and not s.figures


def test_appendix_h_without_the_port_draws_the_printed_values_alone(monkeypatch):
    monkeypatch.setattr(ah, "optional", lambda name: None)
    monkeypatch.setattr(ah, "have_tool", lambda name: False)
    monkeypatch.setattr(ah, "png", lambda fig: b"")
    s = ah.build()
    assert "The legacy PONTOON port (legacy/pontoon.py) is not in this build." in s.text
    assert s.summary["fig_4_18_series"] == ["golden"] and "legacy_port_matched" not in s.summary
    assert [t.name for t in s.tables] == ["appendix_h_counts"] and s.tables[0].rows == []
    assert [f.name for f in s.figures] == ["appendix_h_fig_4_18"]      # no reconciliation table


def test_the_moving_load_s_port_runs_need_the_port_and_the_input(monkeypatch):
    monkeypatch.setattr(ml, "optional", lambda name: None)
    assert ml._port_runs() is None
    monkeypatch.undo()
    monkeypatch.setattr(ml, "CASE", NOWHERE)
    assert ml._port_runs() is None


def test_section_4_1_10_1_without_the_port_says_so(monkeypatch):
    monkeypatch.setattr(sec, "optional", lambda name: None)
    s = sec.build()
    assert s.text[-1] == "The legacy PONTOON port or the reconstructed case is missing: nothing was run."
    assert not s.tables and not s.figures and not s.summary
    monkeypatch.undo()
    monkeypatch.setattr(sec, "CASE", NOWHERE)
    assert sec.build().text[-1].endswith("nothing was run.")


def test_thesis_steps_without_a_cycle_and_cycles_after_the_last_step_get_their_rows():
    steps = [st for st in golden.steps() if st.r is not None]

    def cycle(r):
        return SimpleNamespace(r=r, events=[(4, "lock", "negative")], r4=lambda: f"{float(r):.4f}")
    cycles = [cycle("0.077540"), cycle("0.5"), cycle("0.75")]
    sc = SimpleNamespace(groups=[(1,)], r_match=[True] + [False] * (len(steps) - 1))
    rows, early = sec._event_rows(cycles, sc)
    assert early == []
    assert rows[0][:4] == [steps[0].step, steps[0].r_text, rows[0][2], 1]
    assert rows[0][6] == "R and events"
    for row, st in zip(rows[1:len(steps)], steps[1:]):
        assert row[0] == st.step and row[3:] == ["", "", "", "no port cycle gives these events"]
    assert rows[len(steps):] == [["", "", "", c, f"{float(cycles[c - 1].r):.6f}",
                                  "4 lock negative", "after the thesis's last step"] for c in (2, 3)]


def test_the_mat_section_without_the_mat_solver_says_so(monkeypatch):
    from pontoon.reproduction.sections import mat_arrays

    monkeypatch.setitem(sys.modules, "pontoon.model.mat", None)       # import fails
    s = mat_arrays.build()
    assert s.summary == {"available": False}
    assert s.text[-1].startswith("The mat solver is not available (") and s.text[-1].endswith(
        "): nothing was run.")
    assert s.text[1].startswith("Choices the thesis does not print: Figure 5.33's numbering")
    assert not s.tables and not s.figures
