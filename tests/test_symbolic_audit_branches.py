"""The audit's branches that its own run on the fixed data never takes (symbolic/audit.py), on
made-up effects and entries: an unknown correction, an effect without a case, a correction that
changes nothing, a changed event sequence, an entry without a correctable literal, the port not
importable, the markdown's per-case lines, and the table's effect line.

Each expected text is written here from the documented meaning (the docstrings of
symbolic/audit.py and docs/errata.md's columns), not taken from a run of the audit.
"""
from __future__ import annotations

from fractions import Fraction

import pytest

from symbolic import audit, effect
from symbolic.audit_entry import Entry


# -- correction_for: every key the errata use, and a refusal --------------------------------------

def test_each_wrong_decimal_is_corrected_to_the_fraction_of_its_pair():
    """.01524 stands for 16/105, .081 for -1/120, .03333 for -1/30 (docs/errata.md, findings)."""
    want = {".01524": Fraction(16, 105), ".081": Fraction(-1, 120), ".03333": Fraction(-1, 30)}
    for lit, value in want.items():
        c = audit.correction_for(lit)
        assert c.literals == {lit: value}
        assert (c.exact_solve, c.beam_end_fef) == (False, False)
        assert c.label == f"{lit} -> {value}"
    both = audit.correction_for("wrong")
    assert both.literals == want and not both.exact_solve and not both.beam_end_fef
    assert both.label == "the three wrong decimals corrected"


def test_a_rounded_decimal_is_corrected_to_its_fraction():
    c = audit.correction_for(".0083")            # 1/120 rounded to 4 places
    assert c.literals == {".0083": Fraction(1, 120)} and c.label == ".0083 -> 1/120"


def test_the_subroutine_corrections_patch_a_subroutine_and_no_literal():
    solve = audit.correction_for("exact_solve")
    assert (solve.literals, solve.exact_solve, solve.beam_end_fef) == ({}, True, False)
    assert solve.label == "exact solve, y'_N = 0 at the axis"
    fef = audit.correction_for("beam_end_fef")
    assert (fef.literals, fef.exact_solve, fef.beam_end_fef) == ({}, False, True)
    every = audit.correction_for("all")
    assert every.beam_end_fef and not every.exact_solve
    # every decimal exact: the three wrong ones and the 8 rounded ones (26 lines)
    assert set(every.literals) == {".01524", ".081", ".03333", ".0976", ".0274", ".1524",
                                   ".1143", ".0333", ".0107", ".0083", ".1357"}
    assert every.literals[".01524"] == Fraction(16, 105)


def test_an_unknown_correction_is_refused_by_name():
    with pytest.raises(KeyError, match="'.0999'"):
        audit.correction_for(".0999")


# -- summary: the effect column --------------------------------------------------------------------

def _case(**over):
    case = {"same_event_sequence": True, "max_rel_change": {"y": 0.0, "rt": None},
            "load_factors": {"printed": [0.1, 1.0], "corrected": [0.2, 1.0]},
            "equilibrium": {k: {"shear_at_last_joint": 1.0, "max_moment_jump": 2.0}
                            for k in ("printed", "corrected")}}
    case.update(over)
    return case


def test_an_effect_without_a_measured_case_shows_its_status():
    assert audit.summary({"status": "not yet measured: legacy.pontoon is not importable"}) == \
        "not yet measured: legacy.pontoon is not importable"
    assert audit.summary({"correction": "x"}) == "not yet measured"


def test_a_correction_that_changes_nothing_says_so():
    eff = {"appendix_h": _case(), "beam_M0_3": _case()}
    assert audit.summary(eff) == "no change in any case measured"
    # a change in any one final array counts, and so does a changed event sequence alone
    moved = {"appendix_h": _case(max_rel_change={"y": 0.0, "ml": 1e-9})}
    assert audit.summary(moved).startswith("Appendix H: R(1) 0.1000->0.2000, same events")
    events = {"appendix_h": _case(same_event_sequence=False)}
    assert "events differ (2->2 cycles)" in audit.summary(events)


def test_the_effect_line_names_each_changed_case_in_the_table_s_order():
    eff = {"correction": "c",
           "appendix_h": _case(),                                      # unchanged: left out
           "section_4_1_10_1": _case(same_event_sequence=False,
                                     load_factors={"printed": [0.0775, 0.5, 1.0],
                                                   "corrected": [0.08, 1.0]},
                                     thesis_load_factors={"printed_coefficients": {"matched": 5},
                                                          "corrected": {"matched": 3}}),
           "beam_M0_3": _case(max_rel_change={"y": 0.0123},
                              equilibrium={"printed": {"shear_at_last_joint": 2000.0,
                                                       "max_moment_jump": 0.5},
                                           "corrected": {"shear_at_last_joint": 0.0,
                                                         "max_moment_jump": 0.25}})}
    parts = audit.summary(eff).split("; ")
    assert parts[0] == ("4.1.10.1 (EI=17000): R(1) 0.0775->0.0800, events differ (3->2 cycles), "
                        "max dY/Y 0, axis/end shear 1->1, moment jump 2->2, printed load factors "
                        "reproduced 5->3 of 6")
    assert parts[1] == ("beam M0=3: R(1) 0.1000->0.2000, same events, max dY/Y 0.012, "
                        "axis/end shear 2000->0, moment jump 0.5->0.25")
    assert len(parts) == 2


def test_no_load_factor_means_no_r1_in_the_effect_line():
    eff = {"appendix_h": _case(same_event_sequence=False,
                               load_factors={"printed": [], "corrected": [0.3]})}
    assert audit.summary(eff).startswith("Appendix H: events differ (0->1 cycles), max dY/Y 0,")


def test_the_largest_change_of_each_kind_names_its_cycle_joint_member_and_thesis_line():
    big = {"DEFL.Y": {"cycle": 5, "joint": 8, "member": 0, "printed": ".0746", "corrected": ".0750",
                      "thesis_line": 5140},
           "MOMENT.Z": {"cycle": 3, "joint": 9, "member": 8, "printed": "-1.5", "corrected": "-1.25",
                        "thesis_line": 5111}}
    eff = {"appendix_h": _case(max_rel_change={"y": 0.5},
                               appendix_h_fields={"printed_coefficients": {"matched": 294},
                                                  "corrected": {"matched": 290}},
                               appendix_h_numbers_changed={"largest": big})}
    text = audit.summary(eff)
    assert text.endswith(", fields 294->290/300, "
                         "largest DEFL.Y change cycle 5 j8: .0746 -> .0750 (thesis line 5140), "
                         "largest MOMENT.Z change cycle 3 j9 m8: -1.5 -> -1.25 (thesis line 5111)")


# -- the evidence's sentence on Appendix H, and _attach --------------------------------------------

def test_the_evidence_says_appendix_h_does_not_show_an_erratum_that_changes_no_field():
    same = {"appendix_h": _case(appendix_h_fields={"printed_coefficients": {"matched": 294},
                                                   "corrected": {"matched": 294}})}
    assert audit._golden_statement(same) == " Appendix H does not show it (no printed field changes)."
    more = {"appendix_h": _case(appendix_h_fields={"printed_coefficients": {"matched": 294},
                                                   "corrected": {"matched": 296}})}
    assert audit._golden_statement(more) == " Appendix H does not show it (no printed field changes)."
    fewer = {"appendix_h": _case(appendix_h_fields={"printed_coefficients": {"matched": 294},
                                                    "corrected": {"matched": 293}})}
    assert audit._golden_statement(fewer).startswith(" Appendix H itself contains it: the port as "
                                                     "printed reproduces 294 of the 300")
    assert audit._golden_statement({"beam_M0_3": _case()}) == ""
    assert audit._golden_statement({}) == ""


def _entry(cls="code", literals=(".081",), status="differs", evidence="as printed."):
    return Entry("X:1", "PONTOON:377", "item", "p", "d", status, cls, evidence, "k",
                 literals=literals)


def test_only_code_rounding_and_the_exact_solve_get_an_effect(monkeypatch):
    calls = []
    monkeypatch.setattr(effect, "available", lambda: True)
    shown = _case(appendix_h_fields={"printed_coefficients": {"matched": 294},
                                     "corrected": {"matched": 200}})
    monkeypatch.setattr(audit, "measured_effect", lambda k: calls.append(k) or {"appendix_h": shown})
    for e in (_entry(cls="text"), _entry(cls="ocr"), _entry(cls="undecidable"),
              _entry(cls=None, status="agrees", literals=(".081",)),
              _entry(cls="code", literals=()), _entry(cls="code", literals=("something else",))):
        assert audit._attach(e, True).effect is None and e.evidence == "as printed."
    assert calls == []
    e = audit._attach(_entry(cls="undecidable", literals=("exact_solve",)), True)
    assert calls == ["exact_solve"] and isinstance(e.effect, dict)
    e = audit._attach(_entry(cls="rounding", literals=("not a key", ".0083")), True)
    assert calls == ["exact_solve", ".0083"]
    # the sentence on the add/subtract pair is for the three wrong decimals only
    assert "Not an OCR artefact" not in e.evidence
    e = audit._attach(_entry(literals=(".081",)), True)
    assert e.evidence.startswith("as printed. Appendix H")
    assert e.evidence.endswith(" Not an OCR artefact: the same wrong value stands in both lines "
                               "of the add/subtract pair, and the port with it reproduces "
                               "Appendix H.")


def test_without_the_port_an_erratum_is_not_yet_measured(monkeypatch):
    monkeypatch.setattr(effect, "available", lambda: False)
    monkeypatch.setattr(audit, "measured_effect", lambda k: pytest.fail("measured"))
    assert audit._attach(_entry(), True).effect == "not yet measured"
    assert audit._attach(_entry(), False).effect == \
        "not yet measured (effect measurement switched off)"


def test_an_unimportable_port_is_not_available_and_measures_nothing(monkeypatch):
    import sys
    monkeypatch.setitem(sys.modules, "legacy.pontoon", None)     # import raises ImportError
    assert effect.available() is False
    assert effect.measure(effect.Correction()) == \
        {"status": "not yet measured: legacy.pontoon is not importable"}


# -- headline and counts ---------------------------------------------------------------------------

def test_the_headline_says_one_ocr_artefact_in_the_singular():
    c = {"checked": 10, "agrees": 4, "code": 1, "rounding": 2, "text": 1, "ocr": 1, "undecidable": 1}
    assert audit.headline(c) == (
        "Checked 10 items: 4 agree; 1 are errors in the code (wrong coefficients or a wrong "
        "subroutine); 2 are decimals that round their fractions correctly to the digits printed "
        "(not errors); 1 text typos, 1 OCR artefact, 1 undecidable.")
    assert ", 2 OCR artefacts, " in audit.headline({**c, "ocr": 2})
    assert ", 0 OCR artefacts, " in audit.headline({**c, "ocr": 0})


def test_counts_counts_each_class_and_the_agreeing_items():
    items = [_entry(cls="code"), _entry(cls="code"), _entry(cls="ocr"), _entry(cls="rounding"),
             _entry(cls=None, status="agrees"), _entry(cls="text"), _entry(cls="undecidable")]
    assert audit.counts(items) == {"checked": 7, "agrees": 1, "text": 1, "code": 2,
                                   "rounding": 1, "ocr": 1, "undecidable": 1}


# -- the markdown's per-case lines and the 4.1.10.1 finding ----------------------------------------

def test_the_all_corrections_section_lists_the_beam_and_4_1_10_1_with_4_decimals(monkeypatch):
    def case(name, lf0, lf1):
        return {"case": name, "load_factors": {"printed": lf0, "corrected": lf1},
                "equilibrium": {"printed": {"max_shear_jump": 923.2236, "max_moment_jump": 57207.34},
                                "corrected": {"max_shear_jump": 0.5, "max_moment_jump": 1e-9}}}
    whole = {"beam_M0_3": case("the beam", [1.0], [1.0]),
             "section_4_1_10_1": case("the example", [0.07754, 0.12979], [0.08])}
    monkeypatch.setattr(effect, "available", lambda: True)
    monkeypatch.setattr(audit, "measured_effect", lambda k: whole if k == "all" else {})
    monkeypatch.setattr(audit, "_findings", lambda: [])
    monkeypatch.setattr(audit, "summary", lambda e: "SUMMARY")
    monkeypatch.setattr(audit, "build", lambda measure=True: (_entry(),))   # no derivation
    monkeypatch.setattr(audit, "side_by_side", lambda: [])
    md = audit.to_markdown(True)
    section = md.split("## All corrections together\n\nSUMMARY.\n\n")[1].split("\n\n")[0]
    assert section.splitlines() == [
        "- the beam: load factors 1.0000 -> 1.0000; largest shear jump 923.2 -> 0.5, moment jump "
        "5.721e+04 -> 1e-09",
        "- the example: load factors 0.0775, 0.1298 -> 0.0800; largest shear jump 923.2 -> 0.5, "
        "moment jump 5.721e+04 -> 1e-09"]


def test_the_4_1_10_1_finding_without_its_case_says_not_measured():
    assert audit._finding_4_1_10_1({"appendix_h": {}}) == "- Section 4.1.10.1: not measured."


def test_the_4_1_10_1_finding_states_the_cycles_and_the_factors_reproduced():
    s = {"case": "the example", "load_factors": {"printed": [0.1] * 7, "corrected": [0.2, 0.5, 1.0]},
         "thesis_load_factors": {"printed_coefficients": {"matched": 5, "which": ["0.0775", "1"]},
                                 "corrected": {"matched": 3, "which": ["0.0775"]}}}
    text = audit._finding_4_1_10_1({"section_4_1_10_1": s})
    assert text.startswith("- Section 4.1.10.1 (the example): as printed the port gives 7 cycles "
                           "and 5 of the 6 printed load factors (0.0775, 1); with every "
                           "coefficient exact it gives 3 cycles")
    assert "R = 0.2000, 0.5000, 1.0000, and 3 of the 6 (0.0775):" in text


# -- the terminal table ----------------------------------------------------------------------------

def test_the_table_prints_the_errata_or_every_item_and_the_headline(monkeypatch):
    items = (_entry(cls="code"), _entry(cls=None, status="agrees"))
    items[0].effect = {"appendix_h": _case()}
    monkeypatch.setattr(audit, "build", lambda measure=True: items)
    short = audit.table(True).splitlines()
    assert short[0].split() == ["id", "class", "kind", "printed", "->", "derived"]
    assert set(short[1]) == {"-"} and len(short[1]) == len(short[0])
    assert short[2].split() == ["X:1", "code", "k", "p", "->", "d"]
    assert short[3].split(None, 1) == ["effect:", "no change in any case measured"]
    assert short[4] == audit.headline(audit.counts(items))
    assert len(short) == 5
    full = audit.table(True, show_all=True).splitlines()
    assert len(full) == 6 and full[4].split() == ["X:1", "agrees", "k", "p", "->", "d"]


# -- the errata tables: groups, counts, and the rows without an effect after those with one --------

def test_the_errata_tables_group_by_class_and_put_the_measured_effects_first():
    changed = {"appendix_h": _case(max_rel_change={"y": 0.5})}
    unchanged = {"appendix_h": _case()}
    a = _entry(cls="code"); a.id, a.effect = "A", unchanged
    b = _entry(cls="code"); b.id, b.effect = "B", changed
    c = _entry(cls="rounding"); c.id, c.effect = "C", unchanged
    d = _entry(cls="ocr", literals=()); d.id, d.printed = "D", "x | y"
    agrees = _entry(cls=None, status="agrees"); agrees.id = "E"
    lines = audit._errata_tables([a, b, c, d, agrees])
    heads = [ln for ln in lines if ln.startswith("## ")]
    assert heads == ["## Errors in the code (2)", "## Decimals that round their fractions correctly (1)",
                     "## Typos of the thesis text, OCR artefacts and undecidable items (1)"]
    rows = [ln.split(" | ")[0][2:] for ln in lines if ln.startswith("| ") and not ln.startswith("| id")]
    assert rows == ["B", "A", "C", "D"]            # within a group, the measured effect first
    code = lines[lines.index(heads[0]):lines.index(heads[1])]
    assert code[2] == audit.ERRATA_GROUPS[0][2]
    assert "1 without a measured effect: correcting one changes no number in any case measured." in code
    # a group with no measured effect at all gets no such sentence: its rows are the table
    rounding = lines[lines.index(heads[1]):lines.index(heads[2])]
    assert not any("without a measured effect" in ln for ln in rounding)
    rest = lines[lines.index(heads[2]):]
    assert rest[2].startswith("| id | location |")      # no note under the third title
    # id, location, printed (its '|' escaped), derived, class, kind, evidence, effect (none)
    assert "| D | PONTOON:377 | x \\| y | d | ocr | k | as printed. |  |" in rest
    assert lines[-1] == ""


# -- the public defaults: effects measured unless told not to (the audit's docstring) --------------

def test_the_audit_measures_the_effects_by_default(monkeypatch):
    seen = []
    monkeypatch.setattr(effect, "available", lambda: False)      # nothing is run
    monkeypatch.setattr(audit, "side_by_side", lambda: [])
    monkeypatch.setattr(audit, "build", lambda measure_effects: seen.append(measure_effects) or ())
    audit.errata(), audit.to_json(), audit.to_markdown(), audit.table()
    assert seen == [True] * 5                 # table() builds twice: the rows and the counts


def test_build_attaches_effects_by_default_and_the_table_lists_only_the_errata(monkeypatch):
    flags = []
    one = (_entry(), _entry(cls=None, status="agrees"))
    for name in ("pontoon_entries", "fortran_entries", "chapter4_entries", "chapter3_entries"):
        monkeypatch.setattr(audit, name, lambda: ())
    monkeypatch.setattr(audit, "pontoon_entries", lambda: one)
    monkeypatch.setattr(audit, "_attach", lambda e, measure: flags.append(measure) or e)
    audit.build.cache_clear()
    try:
        assert [e.status for e in audit.build()] == ["differs", "agrees"]
        assert flags == [True, True]
        assert len(audit.table(False).splitlines()) == 4       # head, rule, one erratum, headline
    finally:
        audit.build.cache_clear()


def test_the_audit_document_holds_the_counts_the_errata_every_item_and_the_whole_effect(monkeypatch):
    import json
    items = (_entry(cls="code"), _entry(cls=None, status="agrees"), _entry(cls="text"))
    monkeypatch.setattr(audit, "build", lambda measure_effects=True: items)
    monkeypatch.setattr(audit, "side_by_side", lambda: [{"line": 329}])
    monkeypatch.setattr(audit, "measured_effect", lambda k: {"correction": f"fix {k}"})
    monkeypatch.setattr(effect, "available", lambda: True)
    doc = json.loads(audit.to_json(True))
    assert doc["counts"] == {"checked": 3, "agrees": 1, "text": 1, "code": 1, "rounding": 0,
                             "ocr": 0, "undecidable": 0}
    assert [e["class"] for e in doc["errata"]] == ["code", "text"]
    assert [e["status"] for e in doc["checked"]] == ["differs", "agrees", "differs"]
    assert doc["whole_effect"] == {"correction": "fix all"}
    assert doc["side_by_side"] == [{"line": 329}]
    assert set(doc["classes"]) == {"code", "rounding", "text", "ocr", "undecidable"}
    assert json.loads(audit.to_json(False))["whole_effect"] == "not yet measured"
    monkeypatch.setattr(effect, "available", lambda: False)
    assert json.loads(audit.to_json(True))["whole_effect"] == "not yet measured"
