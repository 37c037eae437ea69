"""Audit of PONTOON (appendix G): every formula statement against the exact derivation.

Subroutines 5 (pinned-pinned assembly), 6-9 (member matrices KB), 10-13 (fixed-end terms),
14-21 (what a lock or unlock adds), 22 (continuous beam); plus the member-end forces (71-77),
the sums over the cycles (86-94), subroutine 3's joint angle and load factors, and the lines that
set up the symmetric half structure (56, 60). Structural items are in :data:`MANUAL`.
"""
from __future__ import annotations

from fractions import Fraction
from functools import lru_cache

import sympy as sp

from symbolic.audit_entry import Entry
from symbolic.basic_expr import AF_j, M_j, decimal_literals, parse_basic
from symbolic.elements.derive import member_end_load_terms, stiffness_matrix, transition, load_vector
from symbolic.ends import Ends
from symbolic.pontoon_code import (BEAM_ASSEMBLY_LINES, FEF_SUBROUTINE, KB_SUBROUTINE, TRANSITIONS,
                                   kb_matrix, statements)
from symbolic.printed.pontoon import LINES, TEXT, subroutine_of
from symbolic.symbols import p

KB_ENDS = {v: k for k, v in KB_SUBROUTINE.items()}
FEF_ENDS = {v: k for k, v in FEF_SUBROUTINE.items()}

#: the correct value of each wrong decimal literal, with the sign it has in the line that adds
#: it (lines 329, 377, 382; the subtracting lines 435, 416, 421 carry the opposite sign)
WRONG_LITERALS = {".01524": Fraction(16, 105), ".081": Fraction(-1, 120), ".03333": Fraction(-1, 30)}
#: rounded decimals: literal -> the fraction it stands for
ROUNDED_LITERALS = {".0976": Fraction(41, 420), ".0274": Fraction(23, 840), ".1524": Fraction(16, 105),
                    ".1143": Fraction(4, 35), ".0333": Fraction(1, 30), ".0107": Fraction(3, 280),
                    ".0083": Fraction(1, 120), ".1357": Fraction(19, 140)}


def _derived(line: int, idx) -> tuple[sp.Expr, str] | None:
    """The exact value (KB), or increment (K, F, T1..), the statement at ``line`` should have."""
    sub = subroutine_of(line)
    if sub == 5 or (sub == 22 and line in BEAM_ASSEMBLY_LINES):
        ends = Ends.PINNED_PINNED if sub == 5 else Ends.BUILTIN_BUILTIN
        S, P = stiffness_matrix(ends), load_vector(ends)
        why = f"{ends.name} element, thesis {ends.thesis_section}"
        if isinstance(idx, tuple):
            return S[idx], why
        joint = {2: AF_j, 3: M_j}.get(idx, 0)
        return P[idx] + joint, why + " (+ the joint load of the element's right joint)"
    if sub in KB_ENDS:
        e = KB_ENDS[sub]
        return stiffness_matrix(e)[idx], f"(A + B) of the {e.name} element, thesis {e.thesis_section}"
    if sub in FEF_ENDS:
        e = FEF_ENDS[sub]
        return member_end_load_terms(e)[idx], f"eq 4.81 load terms of the {e.name} element"
    if sub in TRANSITIONS and sub != 5:
        before, after = TRANSITIONS[sub]
        dK, dF = transition(before, after)
        why = f"({after.name}) - ({before.name})"
        return (dK[idx], why) if isinstance(idx, tuple) else (dF[idx], why)
    return None


def _monomial_coeffs(expr: sp.Expr) -> dict:
    expr = sp.expand(expr)
    out = {}
    for term in sp.Add.make_args(expr):
        c, m = term.as_coeff_Mul()
        out[m] = out.get(m, 0) + c
    return out


def _judge(st, printed: sp.Expr, derived: sp.Expr) -> tuple[str, str | None, str, str]:
    """status, class, kind, evidence for one statement."""
    diff = sp.expand(printed - derived)
    lits = decimal_literals(st.rhs)
    if diff == 0:
        return "agrees", None, "exact", "equal to the derivation, term by term"
    pc, dc = _monomial_coeffs(printed), _monomial_coeffs(derived)
    notes, worst = [], "rounded decimal"
    for m in sorted(set(pc) | set(dc), key=str):
        a, b = pc.get(m, 0), dc.get(m, 0)
        if a == b:
            continue
        lit = next((x for x in lits if abs(sp.Rational(x)) == abs(a)), None)
        if lit is None:
            worst = "wrong term"
            notes.append(f"term {m}: printed {a}, derived {b}")
            continue
        digits = len(lit.split(".")[1])
        half = sp.Rational(1, 2 * 10**digits)
        err = abs(a - b)
        if err <= half:
            notes.append(f"{lit} stands for {abs(b)} = {float(abs(b)):.7f}: error {float(err):.2e} "
                         f"({float(err / abs(b)):.1e} relative), within half a unit of its last "
                         f"printed digit")
        else:
            worst = "wrong coefficient"
            notes.append(f"term {m}: printed {a} ({lit}), derived {b} = {float(b):.6f}: "
                         f"{'wrong sign and ' if a * b < 0 else ''}off by {float(a - b):+.5f}")
    # a decimal within half a unit of its last printed digit is a correct rounding, not an error
    return "differs", "rounding" if worst == "rounded decimal" else "code", worst, "; ".join(notes)


MANUAL: list[dict] = [
    dict(line=56, item="LL: length of the last member of the symmetric half structure",
         printed="IF M0 = 1 THEN LL = L / 2", derived="L/2: the symmetry axis cuts the central "
         "module (an odd number of modules, 15 in section 4.1.10.2) in half", status="agrees",
         evidence="Appendix H: 9 joints, 8 members, the last of length 6 = 12/2"),
    dict(line=60, item="symmetry axis: joint N locked, member N-1 made pinned-built-in",
         printed="IF M0 = 1 THEN J(N) = 1: SS = N: L = LL: GOSUB 319: L = LP",
         derived="at a symmetry axis the slope is zero and the shear is zero (a sliding clamp): "
         "y'_N = 0 must be imposed", status="differs", cls="undecidable", kind="boundary condition",
         evidence="the rotation of joint N stays an unknown (J(N) = 1 keeps its row), so the "
         "equations alone would make the axis moment-free; the slope is held near zero only "
         "because the factorisation never reduces row 2N (lines 120, 133; legacy QUIRK 2), which "
         "leaves FA(2N) ~ 1e-16. The thesis says the axis joint 'can carry bending moment but can "
         "not carry shear' (4.1.9), which is the sliding clamp: whether the unreduced row is meant "
         "as the restraint the text does not decide. Measured: with exact coefficients the printed "
         "factorisation equals an exact solve with y'_N = 0 (1e-12 relative); with the printed "
         "coefficients it does not (R(4) 0.46070 vs 0.46409)", correction="exact_solve"),
    dict(line=176, item="joint angle rate TT(I): OCR of the last term", printed="FA(2*I1)",
         derived="FA(2 * I - 1): y_I, the deflection of the joint itself", status="differs",
         cls="ocr", kind="OCR", suffix="ocr", evidence="the formula is (y_I - y_{I+1})/L2 - "
         "(y_{I-1} - y_I)/L, the difference of the two chord slopes; I1 is the loop variable of "
         "subroutine 2 and would hold a stale value; the '-' was lost in the OCR "
         "(legacy/sources/PONTOON.BAS repairs it)"),
    dict(line=176, item="joint angle rate TT(I): chord slopes, not end slopes",
         printed="TT(I)=(FA(2*I-1)-FA(2*I+1))/L2-(FA(2*I-3)-FA(2*I-1))/L",
         derived="theta_left - theta_right with the element end slopes: for a pinned-built-in "
         "member right of the joint y'(0) = -3/(2L) y_i + 3/(2L) y_j - y_j'/2 (eq 4.37), not the "
         "chord slope (y_j - y_i)/L", status="differs", cls="undecidable", kind="modelling",
         suffix="angle", evidence="chapter 4 never defines the joint angle; the chord slope is "
         "the rigid-body rotation of a module, and for pinned-pinned members (eq 4.5) the two "
         "agree. Next to a locked joint they differ; which one the locking angle limits is a "
         "modelling choice the text does not make"),
    dict(line=173, item="L2: length right of the joint (half member at the axis)",
         printed="IF M0 = 1 AND N = 3 THEN L2 = L / 2 ELSE L2 = L", derived="L2 = LL for "
         "I = N - 1 (line 175); the N = 3 case is the same condition", status="agrees",
         evidence="line 175 sets L2 = LL for I = N - 1 in every case"),
    dict(line=175, item="L2 = LL for the last joint before the axis", printed="IF I = N - 1 "
         "THEN L2 = LL", derived="member N-1 has length LL", status="agrees", evidence="line 56"),
    dict(line=177, item="load factor to reach the positive stop", printed="P1 = (T1 - T(I)) / TT(I)",
         derived="(theta_stop - theta_now) / (d theta / dR): linear in R within a cycle",
         status="agrees", evidence="the system is linear within a cycle"),
    dict(line=180, item="load factor to reach the negative stop", printed="P2 = (T2 - T(I)) / TT(I)",
         derived="as line 177 with T2", status="agrees", evidence="as line 177"),
    dict(line=197, item="joint angle after the cycle", printed="T(I) = T(I) + R(S) * TT(I)",
         derived="theta += R * d theta / dR", status="agrees", evidence="superposition"),
    dict(line=472, item="continuous beam: member 1 made pinned-built-in (GOSUB 409)",
         printed="IF I = 1 THEN GOSUB 409", derived="a free end needs no change (natural boundary "
         "conditions of the built-in-built-in element); PONTOON makes it a pinned end with no "
         "rotation dof, which also leaves its moment zero", status="agrees", kind="modelling",
         evidence="enters subroutine 19 past its J1, I assignments (legacy QUIRK 8), so it also "
         "adds lines 416 and 421 with their wrong coefficients (their entries carry the effect)"),
    dict(line=473, item="continuous beam: member N-1 made built-in-pinned (GOSUB 390)",
         printed="IF I = N - 1 THEN GOSUB 390", derived="as line 472, at the right end",
         status="agrees", kind="modelling", evidence="subroutine 18 has only rounded decimals"),
    dict(line=477, item="continuous beam: KB of member 1 is pinned-built-in", printed="IF I = 1 "
         "THEN GOSUB 248", derived="consistent with line 472", status="agrees", evidence="line 472"),
    dict(line=478, item="continuous beam: KB of member N-1 is built-in-pinned",
         printed="IF I = N - 1 THEN GOSUB 265", derived="consistent with line 473",
         status="agrees", evidence="line 473"),
    dict(line=486, item="continuous beam: fixed-end terms of every member from subroutine 13",
         printed="GOSUB 312", derived="members 1 and N-1 are pinned-built-in / built-in-pinned "
         "(lines 472-473, 477-478): their terms are subroutines 11 / 12 (T1 -3pL/8, T2 +5pL/8, "
         "M2 -pL^2/8 for member 1)", status="differs", cls="code", kind="wrong subroutine",
         evidence="line 486 follows lines 477-478 unconditionally; with a distributed load on an "
         "end member its end forces do not balance (measured below)", correction="beam_end_fef"),
    dict(line=73, item="member end shear at the left end", printed="T1(I) = T1(I) + KB(1, J) * FA(IXJ)",
         derived="T_L = ((A+B) delta - P)_1 (eq 4.81)", status="agrees", evidence="eq 4.81"),
    dict(line=74, item="member end moment at the left end", printed="M1(I) = M1(I) + KB(2, J) * FA(IXJ)",
         derived="M_L = ((A+B) delta - P)_2", status="agrees", evidence="eq 4.81"),
    dict(line=75, item="member end shear at the right end", printed="T2(I) = T2(I) - KB(3, J) * FA(IXJ)",
         derived="T_R = -((A+B) delta - P)_3", status="agrees", evidence="eq 4.81"),
    dict(line=76, item="member end moment at the right end", printed="M2(I) = M2(I) - KB(4, J) * FA(IXJ)",
         derived="M_R = -((A+B) delta - P)_4", status="agrees", evidence="eq 4.81"),
    dict(line=86, item="deflections summed over the cycles", printed="Y(I) = Y(I) + FA(2 * I - 1) * R(S)",
         derived="superposition of the cycles' increments (linear within a cycle)", status="agrees",
         evidence="4.1.1: 'the sum of stored internal stress in different loading steps'"),
]
MANUAL += [
    dict(line=14, item="positive locking rotation", printed="T1 = ABS(VAL(D$))", derived="the "
         "positive stop +eps (hinged-rigid, eq 3.36-3.37 / 4.1.8)", status="agrees",
         evidence="sign forced positive whatever is typed"),
    dict(line=15, item="negative locking rotation", printed="T2 = -ABS(VAL(D$))", derived="the "
         "negative stop -eps", status="agrees", evidence="sign forced negative"),
    dict(line=16, item="member length", printed="L = ABS(VAL(D$))", derived="L > 0",
         status="agrees", evidence="input"),
    dict(line=57, item="joint loads of joint 1", printed="F(1) = AF(1): F(2) = M(1)",
         derived="the load vector of eq 4.70 starts with [F_1, M_1]", status="agrees",
         evidence="eq 4.70; the other joints' loads are added in subroutine 5 (lines 227-228)"),
    dict(line=456, item="continuous beam: joint loads of joint 1", printed="F(1) = AF(1): F(2) = M(1)",
         derived="as line 57", status="agrees", evidence="eq 4.70"),
    dict(line=58, item="bending rigidity", printed="EI(I) = EE * AI(I)", derived="EI = E * I",
         status="agrees", evidence="4.1.2"),
    dict(line=457, item="continuous beam: bending rigidity", printed="EI(I) = EE * AI(I)",
         derived="EI = E * I", status="agrees", evidence="4.1.2"),
    dict(line=178, item="load factors below 1e-6 are not events", printed="IF P1 <= .000001 OR "
         "P1 > XJ THEN 180", derived="the smallest positive load factor to reach a stop",
         status="agrees", kind="tolerance", evidence="a numerical threshold, not a formula: a joint "
         "already at its stop (P1 ~ 0) or moving away (P1 < 0) is skipped"),
    dict(line=181, item="load factors below 1e-6 are not events (negative stop)",
         printed="IF P2 > YJ OR P2 <= .000001 THEN 183", derived="as line 178", status="agrees",
         kind="tolerance", evidence="as line 178"),
    dict(line=198, item="joints within a relative 1e-6 (locked) or 1e-5 (hinged) of a stop "
         "change state in the same cycle", printed="RR = .000001: IF J(I) = 0 THEN RR = .00001",
         derived="simultaneous events (symmetric joints) at one load factor", status="agrees",
         kind="tolerance", evidence="a numerical tie rule, not a formula; lines 199-206 apply it"),
    dict(line=200, item="angle snapped to the negative stop", printed="T(I) = T2",
         derived="theta = -eps at the event", status="agrees", kind="tolerance", evidence="line 198"),
    dict(line=204, item="angle snapped to the positive stop", printed="T(I) = T1",
         derived="theta = +eps at the event", status="agrees", kind="tolerance", evidence="line 198"),
    dict(line=71, item="member end forces reset for the cycle", printed="T1(I) = 0: M1(I) = 0: "
         "T2(I) = 0: M2(I) = 0", derived="per-cycle increments start at 0", status="agrees",
         evidence="lines 73-76 accumulate"),
    dict(line=479, item="continuous beam: member end forces reset", printed="T1(I) = 0: M1(I) = 0: "
         "T2(I) = 0: M2(I) = 0", derived="as line 71", status="agrees", evidence="line 71"),
]
for _ln in (481, 482, 483, 484):
    MANUAL.append(dict(line=_ln, item="continuous beam: member end force " +
                       ("T1 M1 T2 M2".split()[_ln - 481]), printed=f"as line {_ln - 408}",
                       derived=f"eq 4.81, as line {_ln - 408}", status="agrees",
                       evidence=f"the same statement as line {_ln - 408}"))
for _ln, _txt in ((64, "IF I = N - 1 THEN L = LL"), (84, "L = LP"), (225, "IF I = N - 1 THEN L = LL"),
                  (232, "IF I = N - 1 THEN L = LP"), (369, "IF I = N - 1 THEN L = LL"),
                  (384, "IF I = N - 1 THEN L = LP"), (408, "IF I = N - 1 THEN L = LL"),
                  (423, "IF I = N - 1 THEN L = LP")):
    MANUAL.append(dict(line=_ln, item="member length: LL for member N-1, L for the others",
                       printed=_txt, derived="the element's own length (LL = L/2 for the last "
                       "member of a symmetric half structure, line 56)", status="agrees",
                       kind="length", evidence="subroutines 16 and 21 (element SS) do not switch "
                       "to LL (legacy QUIRK 7), but they never act on member N-1 of a half "
                       "structure: joint N is locked there (line 60), so a lock of joint N-1 goes "
                       "to subroutine 17 and an unlock to 19, which switch"))
for _ln, _name in ((87, "RT(I) rotations"), (88, "TL(I)"), (89, "ML(I)"), (90, "TR(I)"), (91, "MR(I)"),
                   (93, "Y(N)"), (94, "RT(N)")):
    MANUAL.append(dict(line=_ln, item=f"{_name} summed over the cycles", printed=TEXT.get(_ln, ""),
                       derived="superposition, as line 86", status="agrees", evidence="line 86"))


#: PONTOON's dispatch lines, as printed (legacy/sources/PONTOON.BAS = appendix G): line ->
#: (condition, GOSUB target). What each should call follows from the element kinds.
DISPATCH = {
    66: ("J(I) = 0, J(I + 1) = 0", 234), 67: ("J(I) = 0, J(I + 1) <> 0", 248),
    69: ("J(I) <> 0, J(I + 1) = 0", 265), 70: ("J(I) <> 0, J(I + 1) <> 0", 281),
    79: ("J(I) = 0, J(I + 1) = 0", 295), 80: ("J(I) = 0, J(I + 1) <> 0", 300),
    82: ("J(I) <> 0, J(I + 1) = 0", 306), 83: ("J(I) <> 0, J(I + 1) <> 0", 312),
    213: ("lock SS, J(SS - 1) = 0", 319), 214: ("lock SS, J(SS - 1) <> 0", 333),
    215: ("lock SS, J(SS + 1) = 0", 352), 216: ("lock SS, J(SS + 1) <> 0", 366),
    218: ("unlock SS, J(SS - 1) = 0", 425), 219: ("unlock SS, J(SS - 1) <> 0", 386),
    220: ("unlock SS, J(SS + 1) = 0", 439), 221: ("unlock SS, J(SS + 1) <> 0", 405),
}


def _dispatch_entries() -> list[Entry]:
    """Which subroutine each dispatch line should call, from the element kinds: an element's
    ends are built in where its joints are locked (4.1.8); a lock or unlock of joint SS changes
    member SS-1 (SS is its right end) and member SS (SS is its left end)."""
    from symbolic.pontoon_code import TRANSITION_SUBROUTINE
    from symbolic.printed.pontoon import SUBROUTINE_STARTS
    out = []
    for line, (cond, target) in DISPATCH.items():
        other_locked = "<>" in cond.split(",")[-1]
        if line < 100:
            left, right = "J(I) <>" in cond, other_locked
            e = Ends.from_joints(left, right)
            sub = KB_SUBROUTINE[e] if line < 75 else FEF_SUBROUTINE[e]
            what = f"{'KB' if line < 75 else 'fixed-end terms'} of a {e.name} member"
        else:
            lock = cond.startswith("lock")
            if "SS - 1" in cond:        # member SS-1: joint SS is its right end
                before, after = Ends.from_joints(other_locked, not lock), Ends.from_joints(other_locked, lock)
            else:                        # member SS: joint SS is its left end
                before, after = Ends.from_joints(not lock, other_locked), Ends.from_joints(lock, other_locked)
            sub = TRANSITION_SUBROUTINE[(before, after)]
            what = f"member {'SS-1' if 'SS - 1' in cond else 'SS'}: {before.name} -> {after.name}"
        want = SUBROUTINE_STARTS[sub]
        ok = want == target
        out.append(Entry(f"PONTOON:{line}", f"PONTOON:{line}", f"dispatch ({cond})",
                         f"GOSUB {target}", f"GOSUB {want} (subroutine {sub}: {what})",
                         "agrees" if ok else "differs", None if ok else "code",
                         "element kind from the joint states (symbolic.ends.Ends.from_joints) and "
                         "the transition table of subroutines 14-21", kind="dispatch"))
    return out


def _manual_entries() -> list[Entry]:
    out = []
    for m in MANUAL:
        eid = f"PONTOON:{m['line']}" + (f".{m['suffix']}" if m.get("suffix") else "")
        out.append(Entry(eid, f"PONTOON:{m['line']}", m["item"], m["printed"], m["derived"],
                         m["status"], m.get("cls"), m["evidence"], m.get("kind", "structure"),
                         literals=(m["correction"],) if m.get("correction") else ()))
    return out


@lru_cache(maxsize=None)
def entries() -> tuple[Entry, ...]:
    """Every audited PONTOON statement (effects not yet attached: see :mod:`symbolic.audit`)."""
    out = []
    for line, _, text in LINES:
        sub = subroutine_of(line)
        if sub is None or sub == 3:
            continue
        sts = [s for s in statements(line) if s.target.startswith(("K(", "KB(", "F(", "T1(", "T2(",
                                                                    "M1(", "M2("))]
        if sub == 22 and line not in BEAM_ASSEMBLY_LINES:
            continue
        for n, st in enumerate(sts):
            idx = st.local_index()
            d = _derived(line, idx)
            if d is None:
                continue
            derived, why = d
            if st.target.startswith("KB("):
                printed = kb_matrix(KB_ENDS[sub])[idx]
            else:
                printed = parse_basic(st.increment_text)
                if st.target.startswith(("T1(", "T2(", "M1(", "M2(")):
                    printed = sp.diff(printed, p) * p
                    derived = sp.expand(derived)
            status, cls, kind, evidence = _judge(st, printed, sp.expand(derived))
            where = f"subroutine {sub}" + (f" ({'start' if TRANSITIONS[sub][0] is None else TRANSITIONS[sub][0].name} -> {TRANSITIONS[sub][1].name})" if sub in TRANSITIONS else "")
            eid = f"PONTOON:{line}" + (f".{n + 1}" if len(sts) > 1 else "")
            lits = tuple(x for x in decimal_literals(st.rhs))
            out.append(Entry(eid, f"PONTOON:{line}", f"{where}: {st.target}",
                             f"{st.target} = {st.rhs}", f"{sp.sstr(derived)}  [{why}]", status, cls,
                             evidence, kind, literals=lits))
    out.extend(_manual_entries())
    out.extend(_dispatch_entries())
    return tuple(out)


def side_by_side() -> list[dict]:
    """Every decimal coefficient of subroutines 14-21 beside the exact fraction it stands for."""
    rows = []
    for e in entries():
        for lit in e.literals:
            if not lit.startswith("."):
                continue
            exact = WRONG_LITERALS.get(lit) or ROUNDED_LITERALS.get(lit)
            rows.append({"line": e.line, "target": e.item.split(": ", 1)[-1], "printed": lit,
                         "exact": f"{abs(exact).numerator}/{abs(exact).denominator}",
                         "exact_decimal": f"{float(abs(exact)):.7f}",
                         "verdict": "wrong" if lit in WRONG_LITERALS else "rounded"})
    return rows
