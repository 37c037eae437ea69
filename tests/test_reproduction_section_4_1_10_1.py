"""The report's section 4.1.10.1 (pontoon/reproduction/sections/section_4_1_10_1.py) built in
the test, its figure recorded: every match the table claims re-judged from the row's own numbers
against the thesis's printed R (golden/section_4_1_10_1.py), the counts of its text and summary
recounted from the table, and the shapes figure's joints, cycles and labels."""
from __future__ import annotations

import numpy as np
import pytest

from golden import section_4_1_10_1 as golden
from pontoon.reproduction.sections import section_4_1_10_1 as sec

pytest.importorskip("matplotlib")
pytest.importorskip("legacy.pontoon")


@pytest.fixture(scope="module")
def built():
    drawn = []
    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(sec, "shape_figure", lambda *a, **k: drawn.append((a, k)) or "figure")
        s = sec.build()
    return s, drawn


def _r4(text: str) -> str:
    return f"{float(text):.4f}"


def test_every_match_the_table_claims_is_the_row_s_own_numbers(built):
    s, _ = built
    (t,) = s.tables
    assert t.name == "section_4_1_10_1_events" and len(t.columns) == 7
    steps = [st for st in golden.steps() if st.r is not None]
    assert [r[0] for r in t.rows if r[0] != ""] == [st.step for st in steps]
    assert [r[1] for r in t.rows if r[0] != ""] == [st.r_text for st in steps]
    assert [r[3] for r in t.rows] == list(range(1, 11))            # each port cycle once, in order
    groups, current = [], None
    for row in t.rows:
        if row[0] != "":
            current = [row[1], []]
            groups.append(current)
        current[1].append(row)
    for thesis_r, rows in groups:
        *firsts, last = rows
        matched = _r4(last[4]) == _r4(thesis_r)
        assert last[6].startswith("R and events" if matched else
                                  f"events; R {_r4(last[4])} misses {thesis_r} in the 4th decimal")
        if firsts:
            assert last[6].endswith(f"(with cycle{'s' if len(firsts) > 1 else ''} "
                                    f"{', '.join(str(r[3]) for r in firsts)})")
        for r in firsts:
            pct = 100 * (1 - float(r[4]) / float(last[4]))
            assert r[6].startswith(f"first joint of the pair, {pct:.1f} % before the second")
            assert ("the second is the cut at R = 1" in r[6]) == (float(last[4]) == 1.0)
        for r in rows:
            assert len(r[4].split(".")[1]) == 6


def test_the_summary_and_text_recount_the_table(built):
    s, _ = built
    rows = s.tables[0].rows
    steps = [st for st in golden.steps() if st.r is not None]
    lasts = [rows[i] for i in range(len(rows)) if i + 1 == len(rows) or rows[i + 1][0] != ""]
    matched = sum(r[6].startswith("R and events") for r in lasts)
    strict = sum(_r4(rows[k][4]) == _r4(st.r_text) for k, st in enumerate(steps))
    assert s.summary == {"printed_load_factors": len(steps), "load_factors_matched": matched,
                         "event_sets_matched": len(lasts), "port_cycles": len(rows),
                         "load_factors_matched_one_cycle_per_step": strict}
    assert (len(steps), matched, len(rows), strict) == (6, 5, 10, 2)    # five of six, ten cycles
    text = s.text[-1]
    assert text.startswith(f"Matched: {matched} of the 6 printed load factors and 6 of the 6 "
                           "sets of joint events")
    assert f"Taken one port cycle per thesis step, {strict} of the 6 load factors match." in text
    # the early first joints of the pairs the comparison matched (steps 4 and 5)
    pairs = [(rows[4][4], rows[5][4]), (rows[6][4], rows[7][4])]
    pct = [100 * (1 - float(a) / float(b)) for a, b in pairs]
    assert (f"the first locks {min(pct):.0f}-{max(pct):.0f} % earlier "
            f"({'; '.join(f'{float(a):.4f} against {float(b):.4f}' for a, b in pairs)})") in text


def test_the_shapes_figure_draws_each_cycle_on_the_ten_joints(built):
    s, drawn = built
    ((args, kwargs),) = drawn
    name, title, x, shapes, labels, caption = args
    assert name == "section_4_1_10_1_shapes" and "figs 4.6-4.12" in title
    assert np.allclose(x, 0.6 * np.arange(10))
    assert len(shapes) == 10 and all(len(y) == 10 for y in shapes)
    rows = s.tables[0].rows
    assert labels == [f"cycle {r[3]}, R = {float(r[4]):.4f}" for r in rows]
    assert kwargs == {"xlabel": "position along the nine pontoons (m)", "mm": True,
                      "legend_outside": True}
    # 15 kg on pontoon 5, between joints 5 and 6: the deepest point is there, and grows
    for y in shapes:
        assert int(np.argmax(y)) in (4, 5) and y.max() > 0
    assert all(a.max() < b.max() for a, b in zip(shapes, shapes[1:]))
    assert s.figures == ["figure"]


# ---- _event_rows on hand-made port cycles (the real port splits only pairs, and never a step
# into three cycles, never misses an R inside a split pair, never stops before step 6) ---------

def _cycle(r: str, *events):
    from pontoon.reproduction.sections.common import script_module

    return script_module("fit_4_1_10_1").Cycle(r, frozenset(events), ())


NEG, POS = "negative", "positive"
CYCLES = [_cycle("0.0700", (7, "lock", NEG)), _cycle("0.0775", (4, "lock", NEG)),       # step 1
          _cycle("0.1298", (5, "lock", POS), (6, "lock", POS)),                         # step 2
          _cycle("0.1400", (4, "unlock", NEG)), _cycle("0.1520", (7, "unlock", NEG)),   # step 3
          _cycle("0.3296", (3, "lock", NEG), (8, "lock", NEG)),                         # step 4
          _cycle("0.6000", (2, "lock", NEG)), _cycle("0.6500"), _cycle("0.6915", (9, "lock", NEG)),
          _cycle("0.9500", (4, "lock", POS)), _cycle("1.0", (7, "lock", POS))]          # step 6


def test_event_rows_say_how_each_group_of_cycles_matches_its_step():
    """Step 1 a pair matched (its first joint 100 (1 - .07 / .0775) = 9.7 % earlier, counted as
    early); step 3 a pair whose R misses (not counted); step 5 three cycles ("cycles 7, 8"), not
    counted as a pair; step 6 a pair whose second is the cut at R = 1 (not counted)."""
    from types import SimpleNamespace

    sc = SimpleNamespace(groups=((1, 2), (3,), (4, 5), (6,), (7, 8, 9), (10, 11)),
                         r_match=(True, True, False, True, True, True))
    rows, early = sec._event_rows(CYCLES, sc)
    first = "first joint of the pair, {} % before the second: the thesis prints no R for it"
    assert rows == [
        [1, "0.0775", "4 lock negative; 7 lock negative", 1, "0.070000", "7 lock negative",
         first.format("9.7")],
        ["", "", "", 2, "0.077500", "4 lock negative", "R and events (with cycle 1)"],
        [2, "0.1298", "5 lock positive; 6 lock positive", 3, "0.129800",
         "5 lock positive; 6 lock positive", "R and events"],
        [3, "0.1512", "4 unlock negative; 7 unlock negative", 4, "0.140000", "4 unlock negative",
         first.format("7.9")],
        ["", "", "", 5, "0.152000", "7 unlock negative",
         "events; R 0.1520 misses 0.1512 in the 4th decimal (with cycle 4)"],
        [4, "0.3296", "3 lock negative; 8 lock negative", 6, "0.329600",
         "3 lock negative; 8 lock negative", "R and events"],
        [5, "0.6915", "2 lock negative; 9 lock negative", 7, "0.600000", "2 lock negative",
         first.format("13.2")],
        ["", "", "", 8, "0.650000", "", first.format("6.0")],
        ["", "", "", 9, "0.691500", "9 lock negative", "R and events (with cycles 7, 8)"],
        [6, "1", "4 lock positive; 7 lock positive", 10, "0.950000", "4 lock positive",
         first.format("5.0") + "; the second is the cut at R = 1 (line 196, legacy/QUIRKS.md "
         "PONTOON quirk 4)"],
        ["", "", "", 11, "1.000000", "7 lock positive", "R and events (with cycle 10)"]]
    assert early == [(0.07, 0.0775, 1)]


def test_event_rows_leave_unmatched_steps_blank_and_list_the_cycles_after_the_last_match():
    from types import SimpleNamespace

    sc = SimpleNamespace(groups=((1, 2), (3,)), r_match=(True, True, False, False, False, False))
    rows, early = sec._event_rows(CYCLES, sc)
    assert [r[0] for r in rows[:3]] == [1, "", 2]
    blank = [r for r in rows if r[6] == "no port cycle gives these events"]
    assert [r[:4] for r in blank] == [[3, "0.1512", "4 unlock negative; 7 unlock negative", ""],
                                      [4, "0.3296", "3 lock negative; 8 lock negative", ""],
                                      [5, "0.6915", "2 lock negative; 9 lock negative", ""],
                                      [6, "1", "4 lock positive; 7 lock positive", ""]]
    after = rows[3 + 4:]
    assert [r[3] for r in after] == list(range(4, 12))
    assert all(r[:3] == ["", "", ""] and r[6] == "after the thesis's last step" for r in after)
    assert after[0][4:6] == ["0.140000", "4 unlock negative"]
    assert early == [(0.07, 0.0775, 1)]


def test_only_a_second_joint_at_r_1_itself_is_the_cut():
    """A pair of step 6 whose second joint locks at R = 0.999, a real lock below the cut: no note
    on the cut, and the pair counts as early (100 (1 - .95 / .999) = 4.9 %)."""
    from types import SimpleNamespace

    cycles = CYCLES[:10] + [_cycle("0.9990", (7, "lock", POS))]
    sc = SimpleNamespace(groups=((1, 2), (3,), (4, 5), (6,), (7, 8, 9), (10, 11)),
                         r_match=(True, True, False, True, True, True))
    rows, early = sec._event_rows(cycles, sc)
    assert rows[-2][6] == "first joint of the pair, 4.9 % before the second: the thesis prints no R for it"
    assert early == [(0.07, 0.0775, 1), (0.95, 0.999, 6)]


def test_the_section_opens_with_what_it_runs(built):
    """The module docstring's description, on one line, before the matched-counts paragraph."""
    s, _ = built
    assert (s.key, s.title) == ("section_4_1_10_1",
                                "Section 4.1.10.1: load-factor events of the experimental example")
    opening, matched = s.text
    assert opening.startswith("Nine Table 2 pontoons, 15 kg on pontoon 5. The thesis prints no EI")
    assert "EI = 17000 kgf m^2" in opening and "\n" not in opening
    assert matched.startswith("Matched: ")


def test_with_no_step_matched_every_cycle_is_listed_after_the_steps():
    """A port whose cycles make up no thesis step: six blank step rows, then all eleven cycles."""
    from types import SimpleNamespace

    rows, early = sec._event_rows(CYCLES, SimpleNamespace(groups=(), r_match=(False,) * 6))
    assert [r[6] for r in rows[:6]] == ["no port cycle gives these events"] * 6
    assert [r[3] for r in rows[6:]] == list(range(1, 12))
    assert rows[6][4:] == ["0.070000", "7 lock negative", "after the thesis's last step"]
    assert early == []
