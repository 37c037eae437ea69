"""What the report's sections show, read back from their data: figure 4.18 on the half structure's
geometry with both series, section 4.1.10.1 aligned by event, the chapter 3 figures' numbering."""
from __future__ import annotations

import numpy as np
import pytest

from golden import appendix_h as gh
from golden import section_4_1_10_1 as golden

pytest.importorskip("matplotlib")
port = pytest.importorskip("legacy.pontoon")


@pytest.fixture(scope="module")
def fig_4_18():
    from pontoon.reproduction.sections import appendix_h as ah

    out, _ = port.run(ah.CASE.read_text(encoding="latin-1"), masks="appendix-h", arithmetic="x87")
    return ah.cycles_figure_data(gh.load(), out)


def test_fig_4_18_puts_the_axis_at_90_m_the_middle_of_unit_8(fig_4_18):
    # Appendix H: 8 members, 12 m units, the last member half the centre unit (thesis 4.1.10.2)
    assert list(fig_4_18["x"]) == [0, 12, 24, 36, 48, 60, 72, 84, 90]


def test_fig_4_18_draws_the_port_beside_the_golden_values(fig_4_18):
    assert len(fig_4_18["golden"]) == len(fig_4_18["port"]) == 5
    # Appendix H's last cycle, joint 9 (thesis line 5171): 0.331376 m at the axis
    assert fig_4_18["golden"][-1][-1] == pytest.approx(0.331376, abs=5e-7)
    for g, p in zip(fig_4_18["golden"], fig_4_18["port"]):
        assert len(g) == len(p) == 9
        assert np.max(np.abs(g - p)) <= 5e-7            # half a unit of the 6 printed decimals


@pytest.fixture(scope="module")
def events_4_1_10_1():
    from pontoon.reproduction.sections import section_4_1_10_1 as sec
    from pontoon.reproduction.sections.common import script_module

    fit = script_module("fit_4_1_10_1")
    cycles = fit.port_events(sec.CASE.read_text(encoding="latin-1"), arithmetic="x87")
    return sec._event_rows(cycles, fit.score(cycles))


def _events(text: str) -> set[str]:
    return {e.strip() for e in text.split(";") if e.strip()}


def test_4_1_10_1_each_port_cycle_stands_under_the_step_whose_events_it_has(events_4_1_10_1):
    rows, _ = events_4_1_10_1
    steps = {st.step: st for st in golden.steps() if st.r is not None}
    current = None
    for step, _r, thesis_events, cycle, port_r, port_events, how in rows:
        if step != "":
            current = _events(thesis_events)
            assert current == {f"{e.joint} {e.action} {e.direction}" for e in steps[step].events}
        if cycle != "":
            assert _events(port_events) <= current, (cycle, port_events, current)
            assert "D" not in port_r and len(port_r.split(".")[1]) == 6   # 0.077540, not 7.75D-02
    assert sum(1 for r in rows if r[3] != "") == 10               # every port cycle shown once


def test_4_1_10_1_says_the_first_joint_of_a_pair_locks_12_to_15_percent_earlier(events_4_1_10_1):
    _, early = events_4_1_10_1
    pairs = {step: (round(a, 4), round(b, 4)) for a, b, step in early}
    assert pairs == {4: (0.2887, 0.3296), 5: (0.5891, 0.6915)}
    for a, b, _ in early:
        assert 0.12 <= 1 - a / b <= 0.15


def test_clean_solver_steps_are_set_beside_the_thesis_by_event_not_by_index():
    from pontoon.reproduction.sections.clean_solver import align_by_event

    thesis = [(1, 0.08, {(4, "lock -"), (7, "lock -")}), (2, 0.13, {(5, "lock +"), (6, "lock +")}),
              (3, 1.0, {(4, "lock +"), (7, "lock +")})]
    ours = [(0.07, [(7, "lock -")]), (0.075, [(4, "lock -")]),       # a pair in two events
            (0.10, [(2, "lock -")]),                                  # no thesis step has it
            (0.12, [(5, "lock +"), (6, "lock +")])]
    rows = align_by_event(thesis, ours)
    assert [r[0] for r in rows] == [1, "", 2, 3]
    assert rows[0][3:5] == [0.075, "4 lock -, 7 lock -"] and "2 events" in rows[0][5]
    assert rows[1][3:5] == [0.10, "2 lock -"] and rows[1][5].startswith("blank: the thesis prints")
    assert rows[2][3:] == [0.12, "5 lock +, 6 lock +", ""]
    assert rows[3][3] == "" and rows[3][5].startswith("blank: the load path reaches R = 1")


def test_chapter3_mirror_pairs_share_a_colour_and_differ_in_line_and_marker():
    from pontoon.reproduction.sections.chapter3 import mirror_style

    n = 9
    for i in range(1, n + 1):
        a, b = mirror_style(i, n), mirror_style(n + 1 - i, n)
        assert a["color"] == b["color"]
        if i != n + 1 - i:
            assert (a["ls"], a["marker"]) != (b["ls"], b["marker"])
    assert len({mirror_style(i, n)["color"] for i in range(1, n + 1)}) == 5


def test_chapter3_caption_names_the_joints_rigid1_lets_past_minus_ep():
    """RIGID1 locks only at +EP (legacy/QUIRKS.md RIGID1 quirk 1): under the upward load joints 2
    and 7 (DTE numbering) go far past -EP, and 3 and 6 just past it at 2 kg, as the port's fort.1
    shows; none passes +EP."""
    from pontoon.reproduction.sections import chapter3 as ch

    runs = [ch.run_program("RIGID1", -float(w)) for w in ch.LOADS_KG]
    ep = 0.011765
    assert ch.beyond_lock(runs, ep) == [2, 3, 6, 7]
    dte = np.array([r["DTE"] for r in runs])
    assert dte[:, [1, 6]].min() < -2 * ep and dte.max() <= ep * (1 + 1e-3)
    figure = ch._figure("RIGID1", "fig 3.4", ch.LOADS_KG, runs, ep)
    assert "Joints 2, 3, 6 and 7 run past the lock line -EP" in figure.caption
    assert "RIGID1 quirk 1" in figure.caption


def test_align_by_event_tells_a_partial_group_at_the_end_from_a_step_with_other_joints():
    """The two blank-row rules that the case above never reaches: a thesis step whose events
    begin our last steps but do not finish before R = 1 (the partial row, with what is missing),
    and one whose first event is ours but whose second is not, followed by other steps (no event
    here has these joints: the row is blank and our steps stand on their own rows)."""
    from pontoon.reproduction.sections.clean_solver import align_by_event

    thesis = [(1, 0.2, {(3, "lock +"), (8, "lock +")}),      # only 3 is ours, and 2 follows it
              (2, 0.3, {(3, "lock +")}),
              (3, 0.5, {(2, "lock -")}),
              (4, 0.9, {(5, "lock -"), (6, "lock -")})]       # 5 locks, 6 never does: R = 1
    ours = [(0.21, [(3, "lock +")]), (0.52, [(2, "lock -")]), (0.875, [(5, "lock -")])]
    rows = align_by_event(thesis, ours)
    assert rows == [
        [1, 0.2, "3 lock +, 8 lock +", "", "", "blank: no event here has these joints"],
        [2, 0.3, "3 lock +", 0.21, "3 lock +", ""],
        [3, 0.5, "2 lock -", 0.52, "2 lock -", ""],
        [4, 0.9, "5 lock -, 6 lock -", 0.875, "5 lock -", "6 lock -: no such event before R = 1"]]
