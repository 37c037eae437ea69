"""Tests of golden/: the transcriptions against the thesis text, their physical sanity, the
pont.out parser and the digit-by-digit comparison."""
from __future__ import annotations

import os
from decimal import Decimal
from pathlib import Path

import pytest

from golden import appendix_h as ah
from golden import section_4_1_10_1 as s41
from golden import section_4_1_10_2 as s42
from golden import tables

ROOT = Path(__file__).resolve().parents[1]
THESIS = ROOT.parent / "shared" / "seed" / "articulations-in-floating-arrays.txt"


@pytest.fixture(scope="module")
def thesis_lines() -> list[str]:
    """The thesis OCR text as lines (1-based line n is element n - 1)."""
    if not THESIS.exists():
        if os.environ.get("CI"):
            pytest.fail(f"{THESIS} is missing (CI is set: the thesis must sit beside the clone)")
        pytest.skip(f"{THESIS} is missing: clone beside ../shared to check the transcription")
    return THESIS.read_text(encoding="utf-8").splitlines()


@pytest.fixture(scope="module")
def golden() -> list[ah.Field]:
    return ah.load()


def by_key(fields):
    return {f.key: f for f in fields}


# ---------------------------------------------------------------- the transcription


def test_appendix_h_has_exactly_300_fields_in_printed_order(golden):
    assert len(golden) == ah.N_FIELDS == 300
    keys = [f.key for f in golden]
    assert len(set(keys)) == 300
    expected = []
    for c in range(1, 6):
        expected.append((c, "R", None, None))
        for j in range(1, 10):
            expected += [(c, k, j, None) for k in ("DEFL.Y", "ROTN.Z", "COND.")]
        for m in range(1, 9):
            for j in (m, m + 1):
                expected += [(c, k, j, m) for k in ("SHEAR.Y", "MOMENT.Z")]
    assert keys == expected
    lines = [f.line for f in golden]
    assert lines == sorted(lines)
    assert ah.THESIS_LINES[0] < lines[0] and lines[-1] == ah.THESIS_LINES[1]


def test_every_numeric_field_parses_as_an_exact_decimal(golden):
    """And every field of a kind prints the same count of decimals (a lost digit would show):
    R 16, DEFL.Y and ROTN.Z 6, SHEAR.Y and MOMENT.Z 4."""
    places = {"R": 16, "DEFL.Y": 6, "ROTN.Z": 6, "SHEAR.Y": 4, "MOMENT.Z": 4, "COND.": 0}
    for f in golden:
        assert f.places == places[f.kind], f
        if f.kind == "COND.":
            assert f.value is None and f.text in ("pin", "fixed (-)", "fixed (+)")
        else:
            assert isinstance(f.value, Decimal), f


def test_every_golden_text_occurs_on_the_thesis_line_it_cites(golden, thesis_lines):
    for f in golden:
        line = thesis_lines[f.line - 1]
        assert f.text in line.split("\t") or f.text in line.split(), (f, line)


def test_each_thesis_line_of_appendix_h_holds_exactly_the_fields_that_cite_it(golden, thesis_lines):
    """Rebuild every cited line from its fields (joint/member numbers, then the texts) and compare
    it, blank-normalised, with the thesis line: no printed number is left out or invented."""
    from itertools import groupby
    for line, group in groupby(golden, key=lambda f: f.line):
        fs = list(group)
        printed = " ".join(thesis_lines[line - 1].split())
        if fs[0].kind == "R":
            assert len(fs) == 1 and printed.endswith("= " + fs[0].text.lstrip()), printed
            continue
        if fs[0].member is None:
            ints = [fs[0].joint]
        elif fs[0].joint == fs[0].member:
            ints = [fs[0].member, fs[0].joint]
        else:
            ints = [fs[0].joint]
        rebuilt = " ".join([str(i) for i in ints] + [f.text for f in fs])
        assert rebuilt == printed, (line, rebuilt, printed)


def test_parsing_the_thesis_print_of_appendix_h_gives_the_transcription(golden, thesis_lines):
    first, last = ah.THESIS_LINES
    parsed = ah.parse_report("\n".join(thesis_lines[first - 1:last]))
    assert [(p.key, p.text) for p in parsed] == [(g.key, g.text) for g in golden]


def test_appendix_h_header_is_the_printed_input(thesis_lines):
    h = ah.header()
    assert (h["M0"], h["joints"], h["members"]) == (1, 9, 8)
    assert h["E"] == Decimal("21000000000") and h["I"] == Decimal("3.2")
    assert h["K"] == Decimal("12000") and h["length"] == 12
    assert (h["positive_rotation"], h["negative_rotation"]) == (Decimal("0.01"), Decimal("-0.01"))
    assert h["member_loads"] == {8: Decimal("12000")}
    for item in ah.header_items():
        assert item.text in thesis_lines[item.line - 1], item


# ---------------------------------------------------------------- physical sanity of the print


def test_load_factor_r_increases_over_the_cycles_up_to_one(golden):
    r = [f.value for f in golden if f.kind == "R"]
    assert len(r) == 5 and all(a < b for a, b in zip(r, r[1:]))
    assert 0 < r[0] and r[-1] <= 1 and abs(r[-1] - 1) < Decimal("1e-15")


def test_symmetry_axis_joint_9_is_locked_with_zero_rotation_and_sinks_more_each_cycle(golden):
    g = by_key(golden)
    for c in range(1, 6):
        assert g[(c, "COND.", 9, None)].text == "fixed (+)"  # PONTOON line 60: J(N) = 1
        assert g[(c, "ROTN.Z", 9, None)].value == 0
    w = [g[(c, "DEFL.Y", 9, None)].value for c in range(1, 6)]
    assert all(0 < a < b for a, b in zip(w, w[1:]))  # downward load, positive deflection


def test_free_end_joint_1_carries_no_shear_and_no_moment(golden):
    g = by_key(golden)
    for c in range(1, 6):
        assert g[(c, "SHEAR.Y", 1, 1)].value == 0
        assert g[(c, "MOMENT.Z", 1, 1)].value == 0


def test_shear_is_continuous_at_unloaded_pinned_joints(golden):
    """Both member ends at a joint print the same shear: every joint in cycle 1 and joints 2-4
    (never locked, far from the locked ones) in every cycle.  Joints next to a joint that changed
    state print different shears in later cycles (e.g. cycle 2 joint 6: 293.7943 / 293.8638)."""
    g = by_key(golden)
    pairs = [(1, j) for j in range(2, 9)] + [(c, j) for c in range(2, 6) for j in (2, 3, 4)]
    for c, j in pairs:
        assert g[(c, "SHEAR.Y", j, j - 1)].text == g[(c, "SHEAR.Y", j, j)].text, (c, j)


def _pinned_before(g, c: int, j: int) -> bool:
    """Joint j was pinned at the end of cycle c - 1 (COND. is the state after a cycle's event;
    before cycle 1 every joint is open except the symmetry joint 9, PONTOON lines 58-60)."""
    return j != 9 if c == 1 else g[(c - 1, "COND.", j, None)].text == "pin"


def test_moment_and_rotation_do_not_change_in_a_cycle_that_a_joint_starts_pinned(golden):
    """PONTOON adds each cycle's increments (lines 86-94); a pinned joint gets no moment and no
    rotation increment (FA(I+1) = 0, lines 111-112), so both member-end moments and ROTN.Z at it
    print the previous cycle's values (0 before cycle 1): e.g. joint 7 keeps -1945.3101 /
    -1945.9689 and 0.002118 through cycles 4-5 after it unlocked in cycle 3."""
    g = by_key(golden)
    checked = 0
    for c in range(1, 6):
        for j in range(1, 9):
            if not _pinned_before(g, c, j):
                continue
            keys = [(c, "ROTN.Z", j, None)] + [(c, "MOMENT.Z", j, m) for m in (j - 1, j)
                                                if 1 <= m <= 8]
            for key in keys:
                before = Decimal(0) if c == 1 else g[(c - 1,) + key[1:]].value
                assert g[key].value == before, key
                checked += 1
    assert checked > 80


def _relative_rotation(g, c: int, j: int) -> Decimal:
    """Slope of member j minus slope of member j - 1 from the printed deflections (members are
    nearly rigid: EI / (K L^4) is about 270); member 8 is the half member, L / 2 = 6 m."""
    ln = {m: Decimal(12) for m in range(1, 8)} | {8: Decimal(6)}
    w = {i: g[(c, "DEFL.Y", i, None)].value for i in (j - 1, j, j + 1)}
    return (w[j + 1] - w[j]) / ln[j] - (w[j] - w[j - 1]) / ln[j - 1]


def test_joints_lock_and_unlock_at_the_printed_rotation_limit_of_0_01(golden):
    """At every lock (COND. turns fixed in a cycle) and unlock (fixed turns pin) the relative
    rotation of the two members from the printed deflections is the limit 0.01 of the header,
    to the rounding of four 6-decimal deflections (0.5e-6 each, divided by the lengths), with
    'fixed (-)' on the side of a positive slope difference.  Except the last cycle's lock of
    joint 5: that cycle is cut at R = 1 (PONTOON line 196) after the event's joint state was
    already set (lines 189/194), so joint 5 prints 'fixed (-)' at 0.00956, short of the limit."""
    g = by_key(golden)
    limit = ah.header()["positive_rotation"]
    events = []
    for c in range(1, 6):
        for j in range(2, 9):
            was = "pin" if c == 1 else g[(c - 1, "COND.", j, None)].text
            now = g[(c, "COND.", j, None)].text
            if was != now:
                events.append((c, j, was, now))
    assert [(c, j) for c, j, *_ in events] == [(1, 7), (2, 8), (3, 7), (4, 6), (5, 5)]
    for c, j, was, now in events:
        rel = _relative_rotation(g, c, j)
        ln = (12, 12) if j < 8 else (12, 6)
        bound = Decimal("0.5e-6") * 2 * (Decimal(1) / ln[0] + Decimal(1) / ln[1])
        lock = now if now != "pin" else was
        assert (rel > 0) == (lock == "fixed (-)"), (c, j, rel)
        if c < 5:
            assert abs(abs(rel) - limit) <= bound, (c, j, rel)
        else:
            assert Decimal("0.0095") < rel < limit - 100 * bound


# ---------------------------------------------------------------- parse_report and compare


def _using(value: Decimal, mask_int: int = 5, places: int = 5) -> str:
    """GW-BASIC PRINT USING '#####.#####' (leading 0 before the point, '%' on overflow)."""
    s = f"{value:.{places}f}"
    width = mask_int + 1 + places
    return s.rjust(width) if len(s) <= width else "%" + s


def _basic_print(value: Decimal) -> str:
    """GW-BASIC PRINT of a positive number below 1: ' .123' (sign blank, no leading zero)."""
    s = str(value)
    return " " + (s[1:] if s.startswith("0.") else s) + " "


def synthetic_report(cycles: dict[int, dict]) -> str:
    """A pont.out written in PONTOON's layout (appendix G lines 24-107) from given values."""
    out = ["IN THE NAME OF GOD", "ANALYSIS OF THE FLOATING STRUCTUR", "SYMMETRIC STRUCTURE",
           "NUMBER OF JOINTS: 3", "NUMBER OF MEMBERS: 2", "CONSTANT E 21000000000 ALL",
           "MEMBER PROPERTIES:", "CONSTANT I 3.2 ALL", "SPRING COEFICENT:", "CONSTANT K 12000 ALL",
           "RIGID ROTATIONS:", "POSETIVE ROTATION: .01 ", "NEGATIVE ROTATION:-.01 ",
           "CONSTANT MEMBERS LENGTH: 12 ALL", "LOADING CASES:", "MEMBERS LOADS:", "P( 2 )= 12000 "]
    for s, cyc in cycles.items():
        out += ["CYCLE LOADS;", f"R( {s} )={_basic_print(cyc['R'])}", " ",
                "  DISPLACEMENTS OF ALL JOINTS:", "  JNT  DEFL.Y    ROTN.Z    COND."]
        for i, (y, rt, cond) in enumerate(cyc["joints"], start=1):
            out.append(f"{i:5d}{_using(y)}{_using(rt)}    {cond}")
        out += [" ", " FORCES AT END OF MEMBERS", " MBR JNT  SHEAR.Y    MOMENT.Z"]
        for i, (tl, ml, tr, mr) in enumerate(cyc["members"], start=1):
            out.append(f"{i:5d}{_using(tl)}{_using(ml)}")
            out.append(f"{i + 1:5d}{_using(tr)}{_using(mr)}")
        out.append("*****")
    return "\n".join(out) + "\n"


D = Decimal
CYCLES = {
    1: {"R": D(".1074984088234942"),
        "joints": [(D("-0.0000152"), D(0), "pin"), (D("0.074641"), D("0.0021184"), "fixed (-)"),
                   (D("0.074643"), D(0), "fixed (+)")],
        "members": [(D("-737.1422"), D("11519.6418"), D("-52117.721"), D("478846.4062"))]},
    2: {"R": D(".9999999999999999"),
        "joints": [(D("-0.039282"), D("0.007642"), "pin"), (D("1234.5"), D("-1234.5"), "pin"),
                   (D("12345.5"), D(0), "fixed (+)")],
        "members": [(D("-0.00000001"), D(0), D("99999.99999"), D("-99999.5"))]},
}


def test_parse_report_round_trips_a_report_in_the_programs_layout():
    text = synthetic_report(CYCLES)
    parsed = ah.parse_report(text)
    assert len(parsed) == 2 * (1 + 3 * 3 + 2 * 2)
    got = by_key(parsed)
    for s, cyc in CYCLES.items():
        assert got[(s, "R", None, None)].text == str(cyc["R"])[1:]
        for j, (y, rt, cond) in enumerate(cyc["joints"], start=1):
            assert got[(s, "DEFL.Y", j, None)].text == _using(y).strip()
            assert got[(s, "ROTN.Z", j, None)].text == _using(rt).strip()
            assert got[(s, "COND.", j, None)].text == cond
        for m, (tl, ml, tr, mr) in enumerate(cyc["members"], start=1):
            for j, sh, mo in ((m, tl, ml), (m + 1, tr, mr)):
                assert got[(s, "SHEAR.Y", j, m)].value == round(sh, 5)
                assert got[(s, "MOMENT.Z", j, m)].value == round(mo, 5)
    # run-together fields ('   -737.1422011519.64180') and overflow ('%-52117.72100')
    assert "-737.1422011519.64180" in text and "%-52117.72100" in text
    assert got[(1, "MOMENT.Z", 2, 1)].text == "%478846.40620"


def test_parse_report_rejects_a_line_it_cannot_read_instead_of_skipping_it():
    text = synthetic_report(CYCLES)
    assert "    1   -0.03928" in text
    text = text.replace("    1   -0.03928", "    3   -0.03928")
    with pytest.raises(ValueError, match="joint"):
        ah.parse_report(text)
    with pytest.raises(ValueError):
        ah.parse_report(synthetic_report(CYCLES).replace("11519.64180", "11519.64x80"))


def test_compare_counts_layout_as_equal_and_a_changed_digit_as_a_mismatch(golden):
    def relayout(f: ah.Field) -> ah.Field:
        t = f.text.replace("0.", ".", 1) if f.text.startswith(("0.", "-0.")) else f.text
        t = t.upper() if f.kind == "COND." else t
        return ah.Field(f.cycle, f.kind, f.joint, f.member, t, None)

    same = [relayout(f) for f in golden]
    assert same[1].text == "-.000015"
    c = ah.compare(golden, same)
    assert (c.matched, c.total, c.mismatches, c.consistent) == (300, 300, [], 300)

    changed = list(same)
    changed[1] = ah.Field(1, "DEFL.Y", 1, None, "-.000016", None)  # one digit
    changed[-1] = ah.Field(5, "MOMENT.Z", 9, 8, "478846.4063", None)
    c = ah.compare(golden, changed)
    assert c.matched == 298 and [e.text for e, _ in c.mismatches] == ["-0.000015", "478846.4062"]
    assert c.consistent == 298
    assert "expected '478846.4062' (thesis line 5191), got '478846.4063'" in c.report()


def test_compare_rule_on_single_fields():
    def f(text, kind="DEFL.Y"):
        return ah.Field(1, kind, 1, None, text, None)

    assert ah.field_matches(f("-0.000015"), f("-.000015"))
    assert ah.field_matches(f("-0.0000", "SHEAR.Y"), f("0.00000", "SHEAR.Y"))
    assert ah.field_matches(f("-52117.7210", "SHEAR.Y"), f("%-52117.72100", "SHEAR.Y"))
    assert not ah.field_matches(f("-0.000015"), f("-0.000016"))
    assert not ah.field_matches(f("-0.000015"), f("-0.00002"))  # 5-decimal rounding of it
    assert ah.field_consistent(f("-0.000015"), f("-0.00002"))
    assert not ah.field_consistent(f("-0.000015"), f("-0.00003"))
    assert not ah.field_matches(f("0.000020"), f("0.00002"))  # 6th digit not printed
    sh = "SHEAR.Y"
    assert ah.field_matches(f("-1.0659", sh), f("-1.06590", sh))
    assert ah.field_matches(f("-1.0659", sh), f("-1.06593", sh))
    assert ah.field_matches(f("-1.0659", sh), f("-1.065851", sh))
    assert not ah.field_matches(f("-1.0659", sh), f("-1.06585", sh))  # tie: either way
    assert ah.field_consistent(f("-1.0659", sh), f("-1.06585", sh))
    assert not ah.field_matches(f("-1.0659", sh), f("-1.06596", sh))
    assert ah.field_matches(f("-0.0000", sh), f("0.00004", sh))
    assert ah.field_matches(f(".9999999999999999", "R"), f(".99999999999999994", "R"))
    assert ah.field_matches(f("fixed (-)", "COND."), f("Fixed(-)", "COND."))
    assert not ah.field_matches(f("fixed (-)", "COND."), f("fixed (+)", "COND."))
    c = ah.compare([f("0.1")], [])
    assert (c.matched, c.total, c.mismatches) == (0, 1, [(f("0.1"), None)])


# ---------------------------------------------------------------- section 4.1.10.1


def test_section_4_1_10_1_texts_occur_on_the_lines_they_cite(thesis_lines):
    assert s41.LOAD_TEXT in thesis_lines[s41.LOAD_LINE - 1]
    for st in s41.steps():
        line = thesis_lines[st.line - 1]
        for text in (st.changes_text, st.r_text, st.load_text, st.events_text, st.figure_text):
            if text is not None:
                assert text in line, (st.step, text)
    assert thesis_lines[1429 - 1].endswith("**4.1.10.1 Example for experimental dimensions**")


def test_section_4_1_10_1_load_factors_increase_and_each_load_is_r_times_15_kg():
    r = s41.r_values()
    assert r == [Decimal(x) for x in ("0.0775", "0.1298", "0.1512", "0.3296", "0.6915", "1")]
    assert all(a < b for a, b in zip(r, r[1:]))
    for st in s41.steps():
        assert st.step == s41.steps().index(st) + 1
        if st.r is not None:
            assert st.r == Decimal(st.r_text) and st.load_kg == st.r * s41.LOAD_KG, st.step
            assert Decimal(st.load_text.split()[0].split("-")[0]) == st.load_kg


def _ends(state: dict[int, str], element: int) -> str:
    """End conditions of an element from the states of its joints (element e: joints e, e+1)."""
    left = "rigid" if state[element] != "open" else "hinged"
    right = "rigid" if state[element + 1] != "open" else "hinged"
    return f"{left}-{right}"


def test_section_4_1_10_1_element_changes_follow_from_the_joint_events():
    """Replaying the printed lock/unlock events joint by joint gives exactly the printed element
    end-condition changes at the start of the next step (and none at step 1)."""
    state = {j: "open" for j in range(1, s41.N_JOINTS + 1)}
    elements = range(1, s41.N_PONTOONS + 1)
    before = {e: _ends(state, e) for e in elements}
    for st in s41.steps():
        changes = {c.element: (c.before, c.after) for c in st.changes}
        derived = {e: (before[e], _ends(state, e)) for e in elements
                   if before[e] != _ends(state, e)}
        assert changes == derived, st.step
        before = {e: _ends(state, e) for e in elements}
        for ev in st.events:
            assert ev.joint not in (1, s41.N_JOINTS), "end joints are free"
            if ev.action == "lock":
                assert state[ev.joint] == "open", (st.step, ev)
                state[ev.joint] = ev.direction
            else:
                assert ev.action == "unlock" and state[ev.joint] == ev.direction, (st.step, ev)
                state[ev.joint] = "open"
    # final state (step 7): joints 2, 3, 8, 9 negative, 4-7 positive; symmetric about pontoon 5
    assert [state[j] for j in range(1, 11)] == (
        ["open"] + ["negative"] * 2 + ["positive"] * 4 + ["negative"] * 2 + ["open"])


# ---------------------------------------------------------------- Tables 1-4


def test_tables_1_to_4_texts_occur_on_the_lines_they_cite(thesis_lines):
    rs = tables.rows()
    assert [(t, len([r for r in rs if r.table == t])) for t in tables.TABLES] == [(t, 7) for t in
                                                                                  range(1, 5)]
    for r in rs:
        assert thesis_lines[r.caption_line - 1] == f"Table {r.table}"
        assert thesis_lines[r.line - 1].split("\t")[1] == r.text, r
        assert r.text.split()[0 if r.unit != "deg" else 2] == str(r.value), r


def test_tables_1_2_4_print_the_same_experimental_pontoon():
    assert tables.pontoon(1) == tables.pontoon(2) == tables.pontoon(4)
    assert tables.pontoon(1) != tables.pontoon(3)
    with pytest.raises(ValueError, match="table 5"):
        tables.table(5)


@pytest.mark.parametrize("n", tables.TABLES)
def test_table_mass_is_the_displaced_fresh_water_and_degrees_match_radians(n):
    """Archimedes with fresh water (1000 kg/m^3) gives the printed mass exactly; the printed
    degrees are the printed radians converted and rounded to the printed 3 decimals."""
    import math
    p = tables.pontoon(n)
    assert p["mass"] == Decimal(1000) * p["length"] * p["width"] * p["draft"]
    assert 0 < p["draft"] < p["height"]
    deg = float(p["lock_angle_rad"]) * 180 / math.pi
    assert Decimal(f"{deg:.3f}") == p["lock_angle_deg"]


def test_appendix_h_input_fits_the_full_size_pontoon_unit_of_table_3():
    """Appendix H's member length is the pontoon length of Table 3, and its foundation modulus
    K (kgf/m per m) is fresh water's 1000 kgf/m^3 times the unit width, 4 pontoons x 3 m."""
    h, p = ah.header(), tables.pontoon(3)
    assert h["length"] == p["length"]
    assert h["K"] == 1000 * 4 * p["width"]


# ---------------------------------------------------------------- parse_report on pcbasic output

# Appendix G's subroutine NO.1 (program lines 96-108, the statements that write each cycle of
# pont.out), verbatim, driven by a few assignments instead of the solver.  (S is double under
# DEFDBL A-Z, and GW-BASIC refuses a double FOR variable with "Type mismatch", so S counts with
# GOTO as in PONTOON's lines 61-62 and 95.)
PRINT_CYCLE_BAS = """10 DEFDBL A-Z: DEFINT I-J
20 DIM Y(3), RT(3), TL(2), ML(2), TR(2), MR(2), J(3), R(2)
30 J$(0) = "fixed (-)": J$(1) = "pin": J$(2) = "fixed (+)": N = 3
40 OPEN "O", #1, "PONT.OUT"
50 R(1) = .1074984088234942#: R(2) = .5#
60 Y(1) = -.0000152#: Y(2) = .074641#: Y(3) = 12345.5#
61 RT(1) = 0: RT(2) = .0021184#: RT(3) = -1234.5#
70 TL(1) = -737.1422#: ML(1) = 11519.6418#: TR(1) = -52117.721#: MR(1) = 478846.4062#
80 TL(2) = -.00000001#: ML(2) = 0: TR(2) = 99999.5#: MR(2) = -99999.5#
90 J(1) = 0: J(2) = -1: J(3) = 1
92 S = 0
93 S = S + 1: GOSUB 96: IF S < 2 THEN 93
95 CLOSE: SYSTEM
96 REM SUBROUTINE NO.1
97 PRINT #1, "CYCLE LOADS;": R(S) = R(S) + R(S - 1)
98 PRINT #1, "R("; S; ")="; R(S)
99 PRINT #1, " ": PRINT #1, "  DISPLACEMENTS OF ALL JOINTS:"
100 PRINT #1, "  JNT  DEFL.Y    ROTN.Z    COND."
101 FOR I = 1 TO N: PRINT #1, USING "#####"; I; : PRINT #1, USING "#####.#####"; Y(I); RT(I); : PRINT #1, "    "; J$(J(I) + 1): NEXT I
102 PRINT #1, " ": PRINT #1, " FORCES AT END OF MEMBERS"
103 PRINT #1, " MBR JNT  SHEAR.Y    MOMENT.Z"
104 FOR I = 1 TO N - 1
105 PRINT #1, USING "#####"; I; : PRINT #1, USING "#####.#####"; TL(I); : PRINT #1, USING "#####.#####"; ML(I)
106 PRINT #1, USING "#####"; I + 1; : PRINT #1, USING "#####.#####"; TR(I); : PRINT #1, USING "#####.#####"; MR(I)
107 NEXT: PRINT #1, "*****"
108 RETURN
"""


def test_parse_report_reads_the_pont_out_that_pcbasic_writes_with_appendix_g_statements(tmp_path):
    """The real interpreter's layout (CR LF, Ctrl-Z, 5 decimals, '%' overflow, numbers run
    together): every parsed number is the assigned value rounded to 5 decimals (no ties)."""
    import subprocess
    from conftest import require_tool

    pcbasic = require_tool("pcbasic")
    (tmp_path / "CYCLE.BAS").write_bytes(PRINT_CYCLE_BAS.replace("\n", "\r\n").encode("ascii"))
    subprocess.run([pcbasic, "CYCLE.BAS", "--interface=none", "--quit=True"], cwd=tmp_path,
                   check=True, timeout=60, capture_output=True)
    raw = (tmp_path / "PONT.OUT").read_bytes().decode("latin-1")
    assert "\r\n" in raw and raw.endswith("\x1a")
    assert "611519.6418011519.64180" not in raw  # member 1's first line is '    1 -737.14220...'
    assert "    1 -737.1422011519.64180" in raw and "%-52117.72100" in raw
    fields = ah.parse_report(raw)
    assert len(fields) == 2 * (1 + 3 * 3 + 2 * 2 * 2)
    got = by_key(fields)
    assert got[(1, "R", None, None)].text == ".1074984088234942"
    assert abs(got[(2, "R", None, None)].value - D(".6074984088234942")) < D("1e-15")
    joints = {1: ("-.0000152", "0", "pin"), 2: (".074641", ".0021184", "fixed (-)"),
              3: ("12345.5", "-1234.5", "fixed (+)")}
    ends = {(1, 1): ("-737.1422", "11519.6418"), (2, 1): ("-52117.721", "478846.4062"),
            (2, 2): ("-.00000001", "0"), (3, 2): ("99999.5", "-99999.5")}
    q = D("0.00001")
    for s in (1, 2):
        for j, (y, rt, cond) in joints.items():
            assert got[(s, "DEFL.Y", j, None)].value == D(y).quantize(q)
            assert got[(s, "ROTN.Z", j, None)].value == D(rt).quantize(q)
            assert got[(s, "COND.", j, None)].text == cond
        for (j, m), (sh, mo) in ends.items():
            assert got[(s, "SHEAR.Y", j, m)].value == D(sh).quantize(q)
            assert got[(s, "MOMENT.Z", j, m)].value == D(mo).quantize(q)
    assert got[(1, "SHEAR.Y", 3, 2)].text == "99999.50000"
    assert got[(1, "MOMENT.Z", 3, 2)].text == "%-99999.50000"


# ---------------------------------------------------------------- section 4.1.10.2


def test_section_4_1_10_2_texts_occur_on_the_lines_they_cite(thesis_lines):
    for f in s42.FACTS:
        line = thesis_lines[f.line - 1]
        assert f.text in line, f
        words = {"2": "Two", "8": "eight"}
        assert str(f.value) in f.text or words.get(str(f.value), "?") in f.text, f


def test_section_4_1_10_2_fits_table_3_and_appendix_h():
    """The printed sizes agree with each other, with Table 3 and with Appendix H's input: 60 =
    4 x 15 pontoons, 180 m = 15 units x 12 m, unit width = 4 x 3 m, freeboard = height - draft;
    Appendix H's half structure (load on the middle unit 8 of 15) has 8 members, the last one
    half a unit, carrying the printed 12000 kg/m, i.e. 12000 x 6 = 72000 kg on the half."""
    f = {k: v.value for k, v in s42.facts().items()}
    p = tables.pontoon(3)
    h = ah.header()
    assert f["pontoons"] == f["rows"] * f["columns"] == f["units"] * f["pontoons_per_unit"]
    assert f["total_length"] == f["units"] * p["length"] == f["units"] * f["unit_length"]
    assert f["total_width"] == f["unit_width"] == f["rows"] * p["width"]
    assert f["draft_own_weight"] == p["draft"]
    assert f["freeboard_loaded"] == p["height"] - f["draft_loaded"]
    assert f["appendix_h_loaded_unit"] == (f["units"] + 1) / 2 == h["members"]
    assert h["member_loads"] == {8: f["load_per_length"]}
    assert f["load_per_length"] * h["length"] / 2 == f["load_mass"]
