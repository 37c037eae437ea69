"""The errata: every formula and coefficient the programs use, re-derived exactly (symbolic/).

``symbolic.audit`` sets each printed form beside its sympy derivation and classifies each
difference (text: a typo in the thesis text only; code: the program computes it wrong and the
results change; ocr: an artefact of the OCR text; undecidable). For each code erratum the legacy
PONTOON port is rerun with that one coefficient corrected, on Appendix H and on section
4.1.10.1's case: how many of Appendix H's printed fields then still come out, and how the load
factors move. The full list is ``pontoon audit --md FILE`` (docs/errata.md).
"""
from __future__ import annotations

from pontoon.reproduction.report import Section, Table


def _fields(effect) -> str:
    try:
        f = effect["appendix_h"]["appendix_h_fields"]
        return f"{f['printed_coefficients']['matched']} -> {f['corrected']['matched']}"
    except (KeyError, TypeError):
        return ""


def _r1(effect) -> str:
    try:
        lf = effect["appendix_h"]["load_factors"]
        return f"{lf['printed'][0]:.7f} -> {lf['corrected'][0]:.7f}"
    except (KeyError, TypeError, IndexError):
        return ""


def build() -> Section:
    from symbolic import audit

    s = Section("errata", "Errata: the printed formulas against their exact derivation")
    s.text.append(__doc__.split("\n\n", 1)[1].replace("\n", " "))
    counts = audit.counts(audit.build(measure_effects=False))
    errata = audit.errata(measure_effects=True)
    s.summary.update({k: v for k, v in counts.items()})
    code = [e for e in errata if e.cls == "code"]
    s.tables.append(Table("errata_code", ["id", "item", "printed", "derived", "kind",
                                          "Appendix H fields (printed -> corrected coefficient)",
                                          "R(1) of Appendix H (printed -> corrected)"],
                          [[e.id, e.item, e.printed, e.derived, e.kind, _fields(e.effect),
                            _r1(e.effect)] for e in code],
                          "Errors in the code that change results, each measured alone on the "
                          "legacy port (IEEE model)"))
    s.tables.append(Table("errata_other", ["id", "class", "location", "printed", "derived", "evidence"],
                          [[e.id, e.cls, e.location, e.printed, e.derived, e.evidence]
                           for e in errata if e.cls != "code"],
                          "Typos of the thesis text, OCR artefacts and undecidable items"))
    s.text.append(f"{counts['checked']} items checked: {counts['agrees']} agree; "
                  f"{counts['code']} code errata, {counts['text']} text typos, {counts['ocr']} OCR "
                  f"artefacts, {counts['undecidable']} undecidable. The three wrong decimals "
                  "(.01524, -.081, -.03333 in subroutines 14-21) are in Appendix H itself: with "
                  "them corrected the port no longer reproduces its printed fields, and they "
                  "explain its non-zero shear at the symmetry axis and the moment jump at joint 8.")
    return s
