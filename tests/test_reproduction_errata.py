"""The errata section's effect sentences and tables (pontoon/reproduction/sections/errata.py) on
hand-made effect records of the shape symbolic.effect measures: which cases get a sentence,
what each sentence says, the thresholds it applies, and the rows the two tables make."""
from __future__ import annotations

from types import SimpleNamespace

from pontoon.reproduction.sections import errata as er


def _case(same=True, y=0.0, r=(0.1075, 0.1075), shear=(0.0, 0.0), jump=(0.0, 0.0),
          fields=(300, 300), thesis=(5, 5), cycles=None):
    lf = {"printed": [r[0]] + [0.5] * ((cycles or (1, 1))[0] - 1),
          "corrected": [r[1]] + [0.5] * ((cycles or (1, 1))[1] - 1)}
    return {"same_event_sequence": same, "max_rel_change": {"y": y, "m": None},
            "load_factors": lf,
            "equilibrium": {"printed": {"shear_at_last_joint": shear[0], "max_moment_jump": jump[0]},
                            "corrected": {"shear_at_last_joint": shear[1], "max_moment_jump": jump[1]}},
            "appendix_h_fields": {"printed_coefficients": {"matched": fields[0]},
                                  "corrected": {"matched": fields[1]}},
            "thesis_load_factors": {"printed_coefficients": {"matched": thesis[0]},
                                    "corrected": {"matched": thesis[1]}}}


def test_a_case_counts_as_changed_by_its_event_sequence_or_any_positive_change():
    assert not er._changed(_case())
    assert er._changed(_case(same=False))
    assert er._changed(_case(y=1e-12))
    h = _case()
    h["max_rel_change"]["m"] = 2.0
    assert er._changed(h)
    h["max_rel_change"] = {"y": 0.0, "m": -1.0}
    assert not er._changed(h)


def test_the_appendix_h_sentence_names_fields_r1_shear_and_the_deflection():
    h = _case(y=0.0123, r=(0.1074984, 0.1177350), shear=(-52.5, 0.0), fields=(300, 251))
    assert er._case_effect("appendix_h", h) == (
        "fields 300 -> 251 of 300; R(1) 0.1075 -> 0.1177; axis shear -52.5 -> 0; "
        "largest deflection change 0.012 (relative)")
    # R(1) is named only when it moves by 5e-5 or more (the 4th decimal)
    assert "R(1)" not in er._case_effect("appendix_h", _case(y=0.1, r=(0.1, 0.1 + 4e-5)))
    assert "R(1) 0.1000 -> 0.1001" in er._case_effect("appendix_h", _case(y=0.1, r=(0.1, 0.1 + 6e-5)))


def test_the_section_4_1_10_1_sentence_names_load_factors_and_cycles_when_the_path_changes():
    same = _case(y=0.5, thesis=(5, 3))
    assert er._case_effect("section_4_1_10_1", same) == (
        "printed load factors reproduced 5 -> 3 of 6; largest deflection change 0.5 (relative)")
    other = _case(same=False, y=0.25, thesis=(5, 4), cycles=(10, 9))
    assert er._case_effect("section_4_1_10_1", other) == (
        "printed load factors reproduced 5 -> 4 of 6; cycles 10 -> 9; largest deflection change "
        "0.25 (relative)")


def test_the_beam_sentence_names_end_shear_and_moment_jump():
    h = _case(y=0.031, shear=(12.5, 0.0), jump=(3.25, 0.0))
    assert er._case_effect("beam_M0_3", h) == (
        "end shear 12.5 -> 0, moment jump 3.25 -> 0; largest deflection change 0.031 (relative)")


def test_effects_gives_a_sentence_per_changed_case_and_nothing_else():
    assert er.effects(None) == {"appendix_h": "", "section_4_1_10_1": "", "beam_M0_3": ""}
    assert er.effects("not measured") == er.effects(None)
    got = er.effects({"appendix_h": _case(), "beam_M0_3": _case(y=0.5)})
    assert got["appendix_h"] == "" and got["section_4_1_10_1"] == ""
    assert got["beam_M0_3"].startswith("end shear")
    assert list(got) == [k for k, _ in er.CASES]


def test_r1_moves_and_fields_lost_at_their_thresholds_and_on_missing_records():
    assert er._r1_moves({"appendix_h": _case(r=(0.1, 0.1 + 6e-5))})
    assert not er._r1_moves({"appendix_h": _case(r=(0.1, 0.1 + 4e-5))})
    assert er._r1_moves({"appendix_h": _case(r=(0.1, 0.1 - 6e-5))})
    for broken in (None, {}, {"appendix_h": {}}, {"appendix_h": {"load_factors": {"printed": [],
                                                                                  "corrected": []}}}):
        assert not er._r1_moves(broken)
        assert not er._fields_lost(broken)
    assert er._fields_lost({"appendix_h": _case(fields=(300, 299))})
    assert not er._fields_lost({"appendix_h": _case(fields=(300, 300))})
    assert not er._fields_lost({"appendix_h": _case(fields=(250, 251))})


def test_the_code_table_has_a_row_per_erratum_and_no_change_where_none():
    e = SimpleNamespace(id="E1", printed=".01524", derived="1/6", kind="wrong coefficient",
                        effect={"appendix_h": _case(y=0.5), "section_4_1_10_1": _case(),
                                "beam_M0_3": _case()})
    t = er._code_table([e, SimpleNamespace(id="E2", printed="a", derived="b", kind="k", effect=None)])
    assert t.name == "errata_code" and t.code == ("printed", "derived")
    assert t.columns == ["id", "printed", "derived", "kind", "effect on Appendix H",
                         "effect on section 4.1.10.1", "effect on continuous beam M0 = 3"]
    assert t.rows[0][:4] == ["E1", ".01524", "1/6", "wrong coefficient"]
    assert t.rows[0][4].startswith("fields 300 -> 300 of 300") and t.rows[0][5:] == ["no change"] * 2
    assert t.rows[1] == ["E2", "a", "b", "k", "no change", "no change", "no change"]


def test_the_rounding_table_has_one_row_per_decimal_with_its_lines():
    def rounded(line, literal=".1524", effect=None):
        return SimpleNamespace(line=line, effect=effect,
                               evidence=f"{literal} stands for 8/52.5: rounded correctly")
    t = er._rounding_table([rounded(329), rounded(359), rounded(402, "-.3333"),
                            rounded(511, "-.3333", {"beam_M0_3": _case(y=0.2, shear=(1.0, 0.0))})])
    assert t.name == "errata_rounding" and t.code == ("decimal",)
    assert [r[:3] for r in t.rows] == [[".1524", "8/52.5", "329, 359"], ["-.3333", "8/52.5", "402, 511"]]
    assert t.rows[0][3:] == ["no change"] * 3
    # the effect shown is that of the literal's first line
    assert t.rows[1][3:] == ["no change"] * 3
    assert t.columns[3:] == [f"effect of the exact fraction on {title}" for _, title in er.CASES]


def test_build_states_the_counts_of_the_errata_it_is_given(monkeypatch):
    """build() on a stand-in audit (symbolic.audit's errata replaced by five records): the
    sentences count them and the three tables sort them by class."""
    from symbolic import audit

    def erratum(i, cls, kind="", line=0, effect=None, literal=".1524"):
        return SimpleNamespace(id=f"E{i}", cls=cls, kind=kind, line=line, effect=effect,
                               printed=f"p{i}", derived=f"d{i}", location=f"L{i}",
                               evidence=f"{literal} stands for 8/52.5: rounded")
    lost = {"appendix_h": _case(y=0.1, fields=(300, 290))}
    moved = {"appendix_h": _case(y=0.1, r=(0.1, 0.2))}
    errata = [erratum(1, "code", "wrong coefficient", 359), erratum(2, "code", "wrong coefficient", 329),
              erratum(3, "code", "wrong subroutine", 486),
              erratum(4, "rounding", line=100, effect=lost), erratum(5, "rounding", line=101, effect=moved,
                                                                    literal="-.081"),
              erratum(6, "text"), erratum(7, "ocr")]
    monkeypatch.setattr(audit, "build", lambda measure_effects: ["entries"])
    monkeypatch.setattr(audit, "counts", lambda entries: {"checked": 9, "code": 3})
    monkeypatch.setattr(audit, "headline", lambda counts: f"HEAD {counts['checked']}.")
    monkeypatch.setattr(audit, "errata", lambda measure_effects: errata if measure_effects else [])
    s = er.build()
    assert s.summary == {"checked": 9, "code": 3}
    assert s.text[1].startswith("HEAD 9. The 3 errors of the code are 2 lines with wrong "
                                "coefficients (three decimals, each in both lines of its "
                                "add/subtract pair: PONTOON lines 329, 359) and line 486")
    assert s.text[2].startswith("The 2 rounded decimals are their fractions")
    assert "printed digits in 1 of them" in s.text[2] and "4th decimal in 1, and" in s.text[2]
    assert [t.name for t in s.tables] == ["errata_code", "errata_rounding", "errata_other"]
    assert [r[0] for r in s.tables[0].rows] == ["E1", "E2", "E3"]
    assert [r[0] for r in s.tables[1].rows] == [".1524", "-.081"]
    assert s.tables[2].rows == [["E6", "text", "L6", "p6", "d6", ".1524 stands for 8/52.5: rounded"],
                                ["E7", "ocr", "L7", "p7", "d7", ".1524 stands for 8/52.5: rounded"]]


def test_build_counts_without_measuring_and_measures_the_errata_once(monkeypatch):
    """The counts come from the audit without measured effects (measuring runs the port on three
    cases per erratum); the errata's effects are measured, once."""
    from symbolic import audit

    calls = []
    monkeypatch.setattr(audit, "build", lambda measure_effects: calls.append(("build", measure_effects)) or [])
    monkeypatch.setattr(audit, "counts", lambda entries: {"checked": 0})
    monkeypatch.setattr(audit, "headline", lambda counts: "HEAD.")
    monkeypatch.setattr(audit, "errata", lambda measure_effects: calls.append(("errata", measure_effects)) or [])
    s = er.build()
    assert calls == [("build", False), ("errata", True)]
    assert s.text[0].startswith("``symbolic.audit`` sets each printed form beside its sympy derivation")
    assert s.text[1].startswith("HEAD. The 0 errors of the code are 0 lines")
