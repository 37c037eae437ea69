"""Tests of golden/: the transcriptions against the thesis text, their physical sanity, the
pont.out parser and the digit-by-digit comparison."""
from __future__ import annotations

import os
from decimal import Decimal
from pathlib import Path

import pytest

from golden import appendix_h as ah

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
    for f in golden:
        if f.kind == "COND.":
            assert f.value is None and f.text in ("pin", "fixed (-)", "fixed (+)")
        else:
            assert isinstance(f.value, Decimal), f


def test_every_golden_text_occurs_on_the_thesis_line_it_cites(golden, thesis_lines):
    for f in golden:
        line = thesis_lines[f.line - 1]
        assert f.text in line.split("\t") or f.text in line.split(), (f, line)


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


def test_moment_is_zero_at_joints_that_were_pinned_in_every_earlier_cycle(golden):
    """COND. is the state at the end of a cycle; a joint pinned through cycles 1..c-1 has carried
    no moment increment, so both member ends at it print 0 in cycle c."""
    g = by_key(golden)
    checked = 0
    for c in range(1, 6):
        for j in range(1, 9):
            if all(g[(s, "COND.", j, None)].text == "pin" for s in range(1, c)):
                for m in (j - 1, j):
                    if 1 <= m <= 8:
                        assert g[(c, "MOMENT.Z", j, m)].value == 0, (c, j, m)
                        checked += 1
    assert checked > 40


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
    assert ah.field_matches(f("fixed (-)", "COND."), f("Fixed(-)", "COND."))
    assert not ah.field_matches(f("fixed (-)", "COND."), f("fixed (+)", "COND."))
    c = ah.compare([f("0.1")], [])
    assert (c.matched, c.total, c.mismatches) == (0, 1, [(f("0.1"), None)])
