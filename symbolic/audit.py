"""The audit: every printed formula and coefficient beside its exact derivation, classified.

``build()`` returns every :class:`~symbolic.audit_entry.Entry` (PONTOON, the Fortran programs,
the thesis text of chapters 3 and 4); ``errata()`` the ones that differ. For each code erratum the
effect is measured with the legacy port (:mod:`symbolic.effect`): PONTOON run as printed and with
that one literal (both lines of its add/subtract pair) or that one subroutine corrected, on
Appendix H, on section 4.1.10.1's example and on a continuous beam. ``to_json`` / ``to_markdown``
render the result; ``pontoon audit`` (``pontoon/commands/audit.py``) prints and writes them.
"""
from __future__ import annotations

import copy
import json
from functools import lru_cache

from symbolic import effect as E
from symbolic.audit_entry import CLASS_MEANING, Entry
from symbolic.audit_pontoon import ROUNDED_LITERALS, WRONG_LITERALS, entries as pontoon_entries
from symbolic.audit_pontoon import side_by_side
from symbolic.audit_fortran import fortran_entries
from symbolic.audit_text import chapter3_entries, chapter4_entries

EXACT_ALL = {**{k: v for k, v in ROUNDED_LITERALS.items()}, **WRONG_LITERALS}


def correction_for(key: str) -> E.Correction:
    """The correction that removes one erratum: a literal (``'.01524'``) or a patch name."""
    if key in WRONG_LITERALS:
        return E.Correction({key: WRONG_LITERALS[key]}, label=f"{key} -> {WRONG_LITERALS[key]}")
    if key in ROUNDED_LITERALS:
        return E.Correction({key: ROUNDED_LITERALS[key]}, label=f"{key} -> {ROUNDED_LITERALS[key]}")
    if key == "wrong":
        return E.Correction(dict(WRONG_LITERALS), label="the three wrong decimals corrected")
    if key == "exact_solve":
        return E.Correction(exact_solve=True, label="exact solve, y'_N = 0 at the axis")
    if key == "beam_end_fef":
        return E.Correction(beam_end_fef=True, label="subroutines 11/12 for the end members")
    if key == "all":
        return E.Correction(dict(EXACT_ALL), beam_end_fef=True, label="every coefficient exact, "
                            "subroutines 11/12 for the continuous beam's end members")
    raise KeyError(key)


@lru_cache(maxsize=None)
def measured_effect(key: str) -> dict:
    """The measured effect of one correction (cached; needs legacy.pontoon)."""
    corr = correction_for(key)
    out = {"correction": corr.label}
    out.update(E.measure(corr))
    return out


SHORT = {"appendix_h": "Appendix H", "section_4_1_10_1": "4.1.10.1 (EI=17000)",
         "beam_M0_3": "beam M0=3"}


def _changed(h: dict) -> bool:
    return (not h["same_event_sequence"]) or any((v or 0) > 0 for v in h["max_rel_change"].values())


def summary(effect: dict) -> str:
    """One line for the table: each case where the correction changes anything."""
    if "appendix_h" not in effect:
        return effect.get("status", "not yet measured")
    parts = []
    for key, h in effect.items():
        if key not in SHORT or not _changed(h):
            continue
        r0, r1 = h["load_factors"]["printed"], h["load_factors"]["corrected"]
        eq0, eq1 = h["equilibrium"]["printed"], h["equilibrium"]["corrected"]
        bits = [f"R(1) {r0[0]:.4f}->{r1[0]:.4f}" if r0 and r1 else "",
                "same events" if h["same_event_sequence"] else
                f"events differ ({len(r0)}->{len(r1)} cycles)",
                f"max dY/Y {h['max_rel_change']['y']:.2g}",
                f"axis/end shear {eq0['shear_at_last_joint']:.4g}->{eq1['shear_at_last_joint']:.4g}",
                f"moment jump {eq0['max_moment_jump']:.4g}->{eq1['max_moment_jump']:.4g}"]
        f = h.get("appendix_h_fields")
        if f:
            bits.append(f"fields {f['printed_coefficients']['matched']}->{f['corrected']['matched']}/300")
        tl = h.get("thesis_load_factors")
        if tl:
            bits.append(f"printed load factors reproduced {tl['printed_coefficients']['matched']}"
                        f"->{tl['corrected']['matched']} of 6")
        big = h.get("appendix_h_numbers_changed", {}).get("largest", {})
        for kind in ("DEFL.Y", "SHEAR.Y", "MOMENT.Z"):
            if kind in big:
                b = big[kind]
                where = f"j{b['joint']}" + (f" m{b['member']}" if b["member"] else "")
                bits.append(f"largest {kind} change cycle {b['cycle']} {where}: {b['printed']} -> "
                            f"{b['corrected']} (thesis line {b['thesis_line']})")
        parts.append(f"{SHORT[key]}: " + ", ".join(b for b in bits if b))
    return "; ".join(parts) if parts else "no change in any case measured"


def _golden_statement(effect: dict) -> str:
    h = effect.get("appendix_h", {})
    f = h.get("appendix_h_fields")
    if not f:
        return ""
    a, b = f["printed_coefficients"]["matched"], f["corrected"]["matched"]
    if b < a:
        return (f" Appendix H itself contains it: the port as printed reproduces {a} of the 300 "
                f"printed fields (IEEE double; 300 with the x87 model), corrected only {b}.")
    return " Appendix H does not show it (no printed field changes)."


def _attach(e: Entry, measure: bool) -> Entry:
    if e.cls not in ("code", "rounding") and not (e.cls == "undecidable"
                                                 and e.literals == ("exact_solve",)):
        return e
    keys = [k for k in e.literals if k in WRONG_LITERALS or k in ROUNDED_LITERALS
            or k in ("exact_solve", "beam_end_fef")]
    if not keys:
        return e
    if not measure or not E.available():
        e.effect = "not yet measured" + ("" if measure else " (effect measurement switched off)")
        return e
    eff = measured_effect(keys[0])
    e.effect = eff
    e.evidence = e.evidence.rstrip(".") + "." + _golden_statement(eff)
    if keys[0] in WRONG_LITERALS:
        e.evidence += (" Not an OCR artefact: the same wrong value stands in both lines of the "
                       "add/subtract pair, and the port with it reproduces Appendix H.")
    return e


@lru_cache(maxsize=None)
def build(measure_effects: bool = True) -> tuple[Entry, ...]:
    """Every audited item, effects attached to the code errata when ``measure_effects``."""
    items = [*pontoon_entries(), *fortran_entries(), *chapter4_entries(), *chapter3_entries()]
    return tuple(_attach(copy.copy(e), measure_effects) for e in items)


def errata(measure_effects: bool = True) -> list[Entry]:
    """The items that differ from the derivation."""
    return [e for e in build(measure_effects) if e.status == "differs"]


def counts(items) -> dict:
    out = {"checked": len(items), "agrees": sum(e.status == "agrees" for e in items)}
    for c in ("text", "code", "rounding", "ocr", "undecidable"):
        out[c] = sum(e.cls == c for e in items)
    return out


def headline(c: dict) -> str:
    """The counts in one sentence: how many formulas are wrong, and the rest apart."""
    return (f"Checked {c['checked']} items: {c['agrees']} agree; {c['code']} are errors in the "
            f"code (wrong coefficients or a wrong subroutine); {c['rounding']} are decimals that "
            f"round their fractions correctly to the digits printed (not errors); {c['text']} "
            f"text typos, {c['ocr']} OCR artefact{'s' if c['ocr'] != 1 else ''}, "
            f"{c['undecidable']} undecidable.")


def to_json(measure_effects: bool = True) -> str:
    items = build(measure_effects)
    doc = {
        "title": "Errata of 'Articulations in floating arrays': printed forms against the exact "
                 "derivation (symbolic/, sympy)",
        "classes": dict(CLASS_MEANING),
        "counts": counts(items),
        "whole_effect": measured_effect("all") if (measure_effects and E.available()) else
        "not yet measured",
        "errata": [e.to_json() for e in items if e.status == "differs"],
        "checked": [e.to_json() for e in items],
        "side_by_side": side_by_side(),
    }
    return json.dumps(doc, indent=1, default=float)


def _factors(values) -> str:
    """Load factors for a reader: 4 decimals (the JSON keeps them in full)."""
    return ", ".join(f"{v:.4f}" for v in values)


def _md_cell(s: object) -> str:
    return str(s).replace("|", "\\|").replace("\n", " ")


def to_markdown(measure_effects: bool = True) -> str:
    items = build(measure_effects)
    c = counts(items)
    lines = ["# Errata of the thesis and its programs", "",
             "Generated by `pontoon audit --md docs/errata.md` from `symbolic/` (do not edit by "
             "hand). Each printed formula or coefficient the programs use is compared with its exact "
             "sympy derivation; the JSON (`pontoon audit --json FILE`) has every item with its "
             "evidence and the measured effects in full.", "",
             headline(c), "",
             "Classes: " + "; ".join(f"**{k}** {v}" for k, v in CLASS_MEANING.items()) + ".", ""]
    if measure_effects and E.available():
        lines += _findings()
        w = measured_effect("all")
        lines += ["## All corrections together", "", summary(w) + ".", ""]
        for key, title in (("beam_M0_3", "continuous beam"), ("section_4_1_10_1", "4.1.10.1")):
            if key in w:
                eq = w[key]["equilibrium"]
                lf = w[key]["load_factors"]
                lines.append(f"- {w[key]['case']}: load factors {_factors(lf['printed'])} -> "
                             f"{_factors(lf['corrected'])}; largest shear jump "
                             f"{eq['printed']['max_shear_jump']:.4g} -> "
                             f"{eq['corrected']['max_shear_jump']:.4g}, moment jump "
                             f"{eq['printed']['max_moment_jump']:.4g} -> "
                             f"{eq['corrected']['max_moment_jump']:.4g}")
        lines.append("")
    lines += _errata_tables(items)
    lines += ["", "## PONTOON's decimal coefficients beside the fractions they stand for", "",
              "| line | entry | printed | exact | exact decimal | verdict |", "|---|---|---|---|---|---|"]
    for r in side_by_side():
        lines.append(f"| {r['line']} | {r['target']} | {r['printed']} | {r['exact']} | "
                     f"{r['exact_decimal']} | {r['verdict']} |")
    lines += ["", "## Items that agree", "", "| id | location | item |", "|---|---|---|"]
    for e in items:
        if e.status == "agrees":
            lines.append(f"| {_md_cell(e.id)} | {_md_cell(e.location)} | {_md_cell(e.item)} |")
    return "\n".join(lines) + "\n"


def _has_effect(e: Entry) -> bool:
    return isinstance(e.effect, dict) and summary(e.effect) != "no change in any case measured"


ERRATA_GROUPS = (
    ("Errors in the code", lambda e: e.cls == "code",
     "Each measured alone on the legacy port (IEEE double) where it has an effect: on Appendix H, "
     "on section 4.1.10.1's case and on the continuous beam (M0 = 3)."),
    ("Decimals that round their fractions correctly", lambda e: e.cls == "rounding",
     "Within half a unit of their last printed digit, so not errors of the code; their residue "
     "is what the effect column measures (and what PONTOON keeps in a skipped pivot's column, "
     "legacy/QUIRKS.md quirk 17)."),
    ("Typos of the thesis text, OCR artefacts and undecidable items",
     lambda e: e.cls in ("text", "ocr", "undecidable"), ""),
)


def _errata_tables(items) -> list[str]:
    """The differences in groups (code, rounding, the rest); within a group those with a measured
    effect first, then the ones whose correction changes nothing measured."""
    head = ["| id | location | printed | derived | class | kind | evidence | effect |",
            "|---|---|---|---|---|---|---|---|"]
    lines = []
    differs = [e for e in items if e.status == "differs"]
    for title, member, note in ERRATA_GROUPS:
        group = [e for e in differs if member(e)]
        lines += [f"## {title} ({len(group)})", ""] + ([note, ""] if note else [])
        with_effect = [e for e in group if _has_effect(e)]
        without = [e for e in group if e not in with_effect]
        for part, rows in (("", with_effect), ("without a measured effect", without)):
            if not rows:
                continue
            if part and with_effect:
                lines += [f"{len(rows)} {part}: correcting one changes no number in any case "
                          "measured." if isinstance(rows[0].effect, dict) else
                          f"{len(rows)} {part}:", ""]
            lines += head
            for e in rows:
                eff = summary(e.effect) if isinstance(e.effect, dict) else (e.effect or "")
                lines.append("| " + " | ".join(_md_cell(x) for x in (
                    e.id, e.location, e.printed, e.derived, e.cls, e.kind, e.evidence, eff)) + " |")
            lines.append("")
    return lines


def _finding_4_1_10_1(allc: dict) -> str:
    s = allc.get("section_4_1_10_1")
    if not s:
        return "- Section 4.1.10.1: not measured."
    t = s["thesis_load_factors"]
    r0, r1 = s["load_factors"]["printed"], s["load_factors"]["corrected"]
    return (f"- Section 4.1.10.1 ({s['case']}): as printed the port gives {len(r0)} cycles and "
            f"{t['printed_coefficients']['matched']} of the 6 printed load factors "
            f"({', '.join(t['printed_coefficients']['which'])}); with every coefficient exact it "
            f"gives {len(r1)} cycles (mirror pairs together, as the thesis describes the steps), "
            f"R = {', '.join(f'{x:.4f}' for x in r1)}, and {t['corrected']['matched']} of the 6 "
            f"({', '.join(t['corrected']['which'])}): the printed 0.3296 and 0.6915 are reproduced "
            f"only by the program with the printed coefficients. (`symbolic.effect.ei_scan`: no EI between "
            f"5000 and 60000 makes the exact-coefficient program give more than 3 of the 6.)")


def _findings() -> list[str]:
    """The main findings in prose, with the measured numbers."""
    w = {k: measured_effect(k)["appendix_h"] for k in (".01524", ".081", ".03333", "wrong")}
    allc = measured_effect("all")
    h = allc["appendix_h"]
    fef = measured_effect("beam_end_fef")["beam_M0_3"]
    beam_y = E.run(E.beam_dat(), correction_for("all")).y
    settle = float(max(abs(beam_y - 1.0)))          # p/K = 12000/12000 = 1
    eq = h["equilibrium"]
    return [
        "## Findings", "",
        "- PONTOON's element matrices (subroutines 6-9), fixed-end terms (10-13), first assembly (5) "
        "and continuous-beam assembly (22, lines 458-471) are exact: every fraction equals the "
        "derivation.",
        "- The lock/unlock differences (subroutines 14-21) carry 4-digit decimals for the "
        "foundation terms. 26 of them are the derived fractions rounded correctly; three are wrong, "
        "each in both lines of its add/subtract pair: `.01524` for 16/105 = 0.15238 (lines 329, "
        "435), `.081` for -1/120 = -0.00833 (lines 377, 416) and `.03333` for -1/30 (lines 382, "
        "421, sign). The unlock subroutines subtract exactly what the lock subroutines add, so the "
        "errors persist while a member stays in the state, and a built-in-built-in member holds "
        "different matrices depending on which end locked first.",
        f"- Appendix H contains all three: the port with the printed coefficients reproduces it "
        f"(300/300 fields with the x87 model), and correcting `.01524` alone leaves "
        f"{w['.01524']['appendix_h_fields']['corrected']['matched']}, `.081` "
        f"{w['.081']['appendix_h_fields']['corrected']['matched']}, `.03333` "
        f"{w['.03333']['appendix_h_fields']['corrected']['matched']} of the 300 printed fields "
        f"(IEEE double model: {w['.01524']['appendix_h_fields']['printed_coefficients']['matched']}"
        f" as printed).",
        f"- They explain Appendix H's odd features: the shear at the symmetry axis (member 8 at "
        f"joint 9, -3272.5105 in the last cycle, where symmetry requires 0) is the `.01524` error "
        f"(corrected: {w['.01524']['equilibrium']['corrected']['shear_at_last_joint']:.3g}); the "
        f"moment jumps at locked joints with no applied moment (joint 8: 371991.3633 against "
        f"314784.0261) come from `.081` and `.03333`; the remaining shear jumps (up to "
        f"{w['wrong']['equilibrium']['corrected']['max_shear_jump']:.0f} after the three "
        f"corrections) from the rounding of the other decimals. With every coefficient exact the "
        f"joints balance to {max(eq['corrected']['max_shear_jump'], eq['corrected']['max_moment_jump']):.1g} "
        f"and the axis shear is {eq['corrected']['shear_at_last_joint']:.1g}; the events keep their "
        f"order and R(1) moves from {h['load_factors']['printed'][0]:.4f} to "
        f"{h['load_factors']['corrected'][0]:.4f}.",
        f"- The continuous-beam mode (M0 = 3) adds `.081`/`.03333` through subroutine 19 and gives "
        f"its end members the fixed-end terms of a built-in-built-in member (line 486): a free beam "
        f"under a uniform load p, which must settle uniformly by p/K, does not (end shear "
        f"{fef['equilibrium']['printed']['shear_at_last_joint']:.0f} at a free end, deflections "
        f"1.017 ... 0.986 for p/K = 1); with every coefficient exact and subroutines 11/12 for the "
        f"end members it settles by p/K everywhere (largest |y - p/K| = {settle:.1g}).",
        _finding_4_1_10_1(allc),
        "- The thesis text has 31 typos the programs do not share (eqs 3.22, 3.24, 3.26, 3.33, "
        "3.36, 3.39, 3.41, 3.43, 4.19, 4.20, 4.35, 4.37, 4.50, 4.54 ..., and the symbol lists of "
        "sections 3.3.1 and 3.4.1: GM_t called longitudinal, L listed twice), one OCR artefact in "
        "line 176, and the chapter 3 constraint insertion is exactly plain elimination of the "
        "constrained dof (computed); COND of the Fortran programs is that procedure for the "
        "alpha = 0 they use, and the RIGID1/RIGID2 variant is exact for a joint locked at +-EP.",
        "",
    ]


def table(measure_effects: bool = True, show_all: bool = False) -> str:
    """The errata (or every item) as a plain-text table for the terminal."""
    rows = [e for e in build(measure_effects) if show_all or e.status == "differs"]
    head = f"{'id':<34} {'class':<11} {'kind':<18} printed -> derived"
    out = [head, "-" * len(head)]
    for e in rows:
        out.append(f"{e.id:<34} {(e.cls or 'agrees'):<11} {e.kind[:18]:<18} "
                   f"{e.printed[:60]} -> {e.derived[:60]}")
        if isinstance(e.effect, dict):
            out.append(f"{'':<34} effect: {summary(e.effect)}")
    c = counts(build(measure_effects))
    out.append(headline(c))
    return "\n".join(out)


__all__ = ["build", "errata", "to_json", "to_markdown", "table", "measured_effect", "correction_for"]
