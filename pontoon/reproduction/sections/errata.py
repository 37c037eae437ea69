"""The errata: every formula and coefficient the programs use, re-derived exactly (symbolic/).

``symbolic.audit`` sets each printed form beside its sympy derivation and classifies each
difference: **code**, an error of a program (a wrong coefficient, a wrong subroutine);
**rounding**, a decimal that is its fraction correctly rounded to the digits printed (not an
error, though its residue can matter); **text**, a typo of the thesis text only; **ocr**; and
**undecidable**. Each code erratum and each rounded decimal is measured alone on the legacy
PONTOON port (IEEE double), corrected in every line that carries it, on the three cases where it
can show: Appendix H, section 4.1.10.1's reconstructed case and the continuous beam (M0 = 3),
which only ``pontoon audit`` otherwise prints. The full list is ``pontoon audit --md FILE``
(docs/errata.md).
"""
from __future__ import annotations

from pontoon.reproduction.report import Section, Table

CASES = (("appendix_h", "Appendix H"), ("section_4_1_10_1", "section 4.1.10.1"),
         ("beam_M0_3", "continuous beam M0 = 3"))


def _changed(h: dict) -> bool:
    return (not h["same_event_sequence"]) or any((v or 0) > 0 for v in h["max_rel_change"].values())


def _case_effect(key: str, h: dict) -> str:
    """What one correction changes in one case, in the numbers a reader knows from that case."""
    r0, r1 = h["load_factors"]["printed"], h["load_factors"]["corrected"]
    eq0, eq1 = h["equilibrium"]["printed"], h["equilibrium"]["corrected"]
    bits = []
    if key == "appendix_h":
        f = h["appendix_h_fields"]
        bits.append(f"fields {f['printed_coefficients']['matched']} -> {f['corrected']['matched']} "
                    "of 300")
        if r0 and r1 and abs(r0[0] - r1[0]) >= 5e-5:
            bits.append(f"R(1) {r0[0]:.4f} -> {r1[0]:.4f}")
        bits.append(f"axis shear {eq0['shear_at_last_joint']:.4g} -> {eq1['shear_at_last_joint']:.4g}")
    elif key == "section_4_1_10_1":
        t = h["thesis_load_factors"]
        bits.append(f"printed load factors reproduced {t['printed_coefficients']['matched']} -> "
                    f"{t['corrected']['matched']} of 6")
        if not h["same_event_sequence"]:
            bits.append(f"cycles {len(r0)} -> {len(r1)}")
    else:
        bits.append(f"end shear {eq0['shear_at_last_joint']:.4g} -> {eq1['shear_at_last_joint']:.4g}, "
                    f"moment jump {eq0['max_moment_jump']:.4g} -> {eq1['max_moment_jump']:.4g}")
    bits.append(f"largest deflection change {h['max_rel_change']['y']:.2g} (relative)")
    return "; ".join(bits)


def effects(effect) -> dict[str, str]:
    """Per case (Appendix H, 4.1.10.1, beam): what the correction changes, '' where nothing."""
    if not isinstance(effect, dict):
        return {key: "" for key, _ in CASES}
    return {key: _case_effect(key, effect[key]) if key in effect and _changed(effect[key]) else ""
            for key, _ in CASES}


def _r1_moves(effect) -> bool:
    try:
        lf = effect["appendix_h"]["load_factors"]
        return abs(lf["printed"][0] - lf["corrected"][0]) >= 5e-5
    except (KeyError, TypeError, IndexError):
        return False


def _fields_lost(effect) -> bool:
    try:
        f = effect["appendix_h"]["appendix_h_fields"]
        return f["corrected"]["matched"] < f["printed_coefficients"]["matched"]
    except (KeyError, TypeError):
        return False


def _code_table(code) -> Table:
    rows = []
    for e in code:
        eff = effects(e.effect)
        rows.append([e.id, e.printed, e.derived, e.kind, *(eff[k] or "no change" for k, _ in CASES)])
    return Table("errata_code", ["id", "printed", "derived", "kind",
                                 *(f"effect on {title}" for _, title in CASES)], rows,
                 "Errors in the code: each corrected alone (in every line that carries it) on the "
                 "legacy port, IEEE double", code=("printed", "derived"))


def _rounding_table(rounding) -> Table:
    """One row per decimal literal (it stands in 2-4 lines), its effect where it has one."""
    by_literal: dict[str, list] = {}
    for e in rounding:
        by_literal.setdefault(e.evidence.split(" stands for")[0], []).append(e)
    rows = []
    for literal, group in by_literal.items():
        e = group[0]
        stands = e.evidence.split(" stands for ", 1)[1].split(":")[0]
        eff = effects(e.effect)
        rows.append([literal, stands, ", ".join(str(g.line) for g in group),
                     *(eff[k] or "no change" for k, _ in CASES)])
    return Table("errata_rounding", ["decimal", "stands for", "PONTOON lines",
                                     *(f"effect of the exact fraction on {t}" for _, t in CASES)],
                 rows, "Decimals that round their fractions correctly (not errors): what the "
                 "exact fraction changes, measured alone", code=("decimal",))


def build() -> Section:
    from symbolic import audit

    s = Section("errata", "Errata: the printed formulas against their exact derivation")
    s.text.append(__doc__.split("\n\n", 1)[1])
    counts = audit.counts(audit.build(measure_effects=False))
    errata = audit.errata(measure_effects=True)
    s.summary.update(dict(counts))
    code = [e for e in errata if e.cls == "code"]
    rounding = [e for e in errata if e.cls == "rounding"]
    lines = sorted({e.line for e in code if e.kind == "wrong coefficient"})
    s.text.append(f"{audit.headline(counts)} The {len(code)} errors of the code are "
                  f"{sum(e.kind == 'wrong coefficient' for e in code)} lines with wrong "
                  f"coefficients (three decimals, each in both lines of its add/subtract pair: "
                  f"PONTOON lines {', '.join(map(str, lines))}) and line 486 (the continuous "
                  "beam's end members get a built-in-built-in member's fixed-end terms). The three "
                  "wrong decimals (`.01524`, `-.081`, `-.03333` in subroutines 14-21) are in Appendix "
                  "H itself: with them corrected the port no longer reproduces its printed fields, "
                  "and they explain its non-zero shear at the symmetry axis and the moment jump at "
                  "joint 8. Line 486 changes nothing in Appendix H or section 4.1.10.1 (neither "
                  "uses M0 = 3): its effect is on the continuous beam, whose free ends it leaves "
                  "unbalanced.")
    s.tables.append(_code_table(code))
    moved = sum(1 for e in rounding if _r1_moves(e.effect))
    lost = sum(1 for e in rounding if _fields_lost(e.effect))
    s.text.append(f"The {len(rounding)} rounded decimals are their fractions to the 4 decimals "
                  f"printed. Making one exact moves Appendix H's printed digits in {lost} of them "
                  "(Appendix H was computed with the rounded values), moves its R(1) at the 4th "
                  f"decimal in {moved}, and changes section 4.1.10.1's load path only where a "
                  "near-tie of mirror joints turns (legacy/quirks/PONTOON-asymmetry.md).")
    s.tables.append(_rounding_table(rounding))
    s.tables.append(Table("errata_other", ["id", "class", "location", "printed", "derived", "evidence"],
                          [[e.id, e.cls, e.location, e.printed, e.derived, e.evidence]
                           for e in errata if e.cls not in ("code", "rounding")],
                          "Typos of the thesis text, OCR artefacts and undecidable items",
                          code=("printed", "derived")))
    return s
