"""Audit of the Fortran programs HINGE, ELASTIC, RIGID, RIGID1, RIGID2 (thesis appendices A-E):
hydrostatic stiffnesses, constraint coefficients, locking angle, spring matrix, joint kinematics,
and SUBROUTINE COND against the constraint algebra of chapter 3."""
from __future__ import annotations

from functools import lru_cache

import sympy as sp

from symbolic import constraints as C
from symbolic import hydrostatics as H
from symbolic.audit_entry import Entry
from symbolic.printed import fortran

FORTRAN = ("HINGE", "ELASTIC", "RIGID", "RIGID1", "RIGID2")


def _statement(program: str, startswith: str) -> str | None:
    """The printed statement (symbolic/printed/fortran.py) of ``program`` starting so."""
    return fortran.statement(program, startswith)


@lru_cache(maxsize=None)
def fortran_entries() -> tuple[Entry, ...]:
    out = []
    ro, g, Lf, B, T, D = sp.symbols("RO G L B T D")
    L1f = sp.Symbol("L1")
    loc = {"RO": ro, "G": g, "L": Lf, "B": B, "T": T, "D": D, "L1": L1f}
    heave = H.heave_stiffness().subs({H.rho: ro, H.g: g, H.L: Lf, H.b: B})
    pitch = H.pitch_stiffness().subs({H.rho: ro, H.g: g, H.L: Lf, H.b: B, H.d: T, H.D: D})
    for prog in FORTRAN:
        for name, derived, what in (("AA=", heave, "A, eq 3.3"), ("BB=", pitch, "B, eqs 3.4-3.5"),
                                    ("BETA=", -(Lf + L1f) / 2, "beta, eq 3.21"),
                                    ("PSI=", -(Lf + L1f) / 2, "psi, eq 3.21"),
                                    ("GAMA=", sp.Integer(1), "gamma"), ("ALPHA=", sp.Integer(0), "alpha")):
            s = _statement(prog, name)
            if s is None:
                continue
            val = sp.sympify(s.split("=", 1)[1].replace("**", "**"), locals=loc)
            eid = f"{prog}:MAIN:{name[:-1]}"
            if sp.simplify(val - derived) == 0:
                out.append(Entry(eid, f"{prog}:MAIN", what, s, sp.sstr(derived), "agrees",
                                 evidence="T is the draft d, D the height", kind="formula"))
            elif sp.simplify(val - derived / g) == 0:
                out.append(Entry(eid, f"{prog}:MAIN", what, s, sp.sstr(derived), "agrees",
                                 evidence="without G: this program keeps loads in kgf (its loop "
                                 "76 multiplying the loads by G is commented out), so RO*L*B is "
                                 "the same stiffness in kgf/m", kind="units"))
            else:
                out.append(Entry(eid, f"{prog}:MAIN", what, s, sp.sstr(derived), "differs",
                                 "undecidable", "no derivation matches", kind="formula"))
        s = _statement(prog, "EP=")
        if s is not None:
            four = "2*2" in s.replace(" ", "")
            out.append(Entry(f"{prog}:MAIN:EP", f"{prog}:MAIN", "locking angle EP from the joint "
                             "geometry D1, D2, H", s, "not derivable: the thesis gives no joint "
                             "geometry (Table 1 prints only the angle 0.011765)", "differs",
                             "undecidable", ("twice the 2*(D1-D2)/H of ELASTIC, RIGID1, RIGID2; "
                             "this program only prints EP (WR1), so no result depends on it")
                             if four else ("the stop angle of the hinged-rigid joints" if
                             prog in ("RIGID1", "RIGID2") else "printed only (WR1)"),
                             kind="geometry"))
    # COND: the same routine in HINGE, ELASTIC, RIGID; without the symmetrising copies in RIGID1/2
    # Table-1-like exact rationals (A, B in kgf/m and kgf m, c = (L+L1)/2, e = EP): fast and exact
    A_, B_, c, e = sp.Rational(168), sp.Rational(7, 5), sp.Rational(61, 200), sp.Rational(11765, 10**6)

    def run(cond, sym=True, alpha_rigid=e):
        Km, pv = C.pontoon_matrix(3, A_, B_), C.loads(3)
        for i in (0, 2):
            Km, pv = cond(Km, pv, i, 0, -c, 1, -c) if sym is None else cond(Km, pv, i, 0, -c, 1, -c, sym)
        Km, pv = (cond(Km, pv, 3, alpha_rigid, 0, 1, 0) if sym is None
                  else cond(Km, pv, 3, alpha_rigid, 0, 1, 0, sym))
        return Km.LUsolve(pv).applyfunc(sp.simplify)

    exact = run(C.thesis_insert, None)
    sym_ok = (run(C.fortran_cond, True) - exact).applyfunc(sp.simplify) == sp.zeros(6, 1)
    nosym_ok = (run(C.fortran_cond, False) - exact).applyfunc(sp.simplify) == sp.zeros(6, 1)
    sym_ok0 = (run(C.fortran_cond, True, 0) - run(C.thesis_insert, None, 0)).applyfunc(sp.simplify) == sp.zeros(6, 1)
    for prog in FORTRAN:
        if not any(p == prog and r == "COND" for p, r, _, _ in fortran.STATEMENTS):
            continue
        if prog in ("RIGID1", "RIGID2"):
            out.append(Entry(f"{prog}:COND", f"{prog}:COND", "constraint insertion, rows s keep x_i",
                             "COND without A(S,I+1)=A(I+1,S) ... A(S,I)=A(I,S)", "eqs 3.10-3.19",
                             "agrees" if nosym_ok else "differs", None if nosym_ok else "undecidable",
                             "computed exactly for 3 pontoons, two hinges and one joint locked at "
                             "alpha1 = EP: the same solution as the thesis procedure (rows s keep x_i, an "
                             "unknown fixed by the constraint row, so p_s needs no -alpha K_si)",
                             kind="algorithm"))
        else:
            out.append(Entry(f"{prog}:COND", f"{prog}:COND", "constraint insertion (eqs 3.10-3.19)",
                             "SUBROUTINE COND (appendix A-C)", "symbolic.constraints.thesis_insert",
                             "agrees" if sym_ok0 else "differs", None if sym_ok0 else "undecidable",
                             "matrix identical to eqs 3.12-3.19 for any symmetric K; the load "
                             "vector too when ALPHA = 0, which holds for every call in this program "
                             f"(measured equal: {sym_ok0}). Latent: with ALPHA != 0 it would omit "
                             "-ALPHA*K_si in the rows it symmetrises and use -ALPHA*(BETA+GAMA+PSI)*"
                             f"K_ii for -ALPHA*K_ii (equal to exact with alpha != 0: {sym_ok})",
                             kind="algorithm"))
    for prog in FORTRAN:
        for name, val, why in (("ALPHA1=", None, "rigid constraint theta_i = alpha1 + theta_ip1"),
                               ("BETA1=", sp.Integer(0), "rigid constraint: no z_ip1 term"),
                               ("GAMA1=", sp.Integer(1), "rigid constraint: theta_ip1 coefficient"),
                               ("PSI1=", sp.Integer(0), "rigid constraint: no fourth term")):
            s = _statement(prog, name)
            if s is None:
                continue
            rhs = s.split("=", 1)[1].strip()
            if val is None:
                ok = rhs in ("0", "EP")
                d = ("0 (rigid, eq 3.35)" if rhs == "0" else "EP: theta_i - theta_ip1 = EP, the "
                     "joint locked at its stop" + ("" if prog in ("RIGID1", "RIGID2") else
                     " (never used: no COND call takes ALPHA1 here)"))
            else:
                ok, d = sp.sympify(rhs) == val, sp.sstr(val)
            out.append(Entry(f"{prog}:MAIN:{name[:-1]}", f"{prog}:MAIN", why, s, d,
                             "agrees" if ok else "differs", None if ok else "undecidable",
                             "eq 3.35" if ok else "unexpected value", kind="formula"))
    for prog in ("RIGID1", "RIGID2"):
        for name in ("ALPHA1=-EP", "ALPHA1=EP"):
            s = _statement(prog, name)
            if s is not None and s.replace(" ", "") == name:
                out.append(Entry(f"{prog}:MAIN:{name}", f"{prog}:MAIN", "locked joint: constraint "
                                 "offset by the stop", s, "theta_ip1 - theta_i = +EP when C > 0 "
                                 "(DTE > 0), -EP otherwise", "agrees",
                                 evidence="C = EP/DTE has the sign of DTE", kind="formula"))
        for name in ("C1=", "C2="):
            s = _statement(prog, name)
            if s is not None:
                out.append(Entry(f"{prog}:MAIN:{name[:-1]}", f"{prog}:MAIN", "load multiplier to "
                                 "reach the stop at a joint next to the loaded module", s,
                                 "EP / (joint angle per unit load): linear in the load", "agrees",
                                 evidence="the system is linear in the load; only the sign of the "
                                 "C with the larger |C| is used (IF (C.GT.0): the direction in "
                                 "which joints lock), not its value", kind="formula"))
    for prog in FORTRAN:
        for name, d in (("DIS2(I)=", "z + (L+L1)/2 theta"), ("DTE(I)=", "theta_ip1 - theta_i, the "
                        "joint angle of eqs 3.36-3.37")):
            s = _statement(prog, name)
            if s is not None:
                out.append(Entry(f"{prog}:DEF:{name[:-4]}", f"{prog}:DEF", "joint kinematics", s, d,
                                 "agrees", evidence="eq 3.20", kind="formula"))
    s = _statement("ELASTIC", "AG(2*I,2*I)=")
    if s is not None:
        out.append(Entry("ELASTIC:MAIN:AG", "ELASTIC:MAIN", "rotational spring between pontoons",
                         "AG(2I,2I)=CE*KE, AG(2I,2I+2)=-CE*KE, AG(2I+2,2I)=-CE*KE, AG(2I+2,2I+2)=CE*KE",
                         "KE [[1, -1], [-1, 1]] on (theta_i, theta_ip1): energy KE (theta_ip1 - "
                         "theta_i)^2 / 2", "agrees", evidence="CE = 1", kind="formula"))
    for prog in FORTRAN:
        s = _statement(prog, "DIS1(I)=")
        if s is not None:
            out.append(Entry(f"{prog}:DEF", f"{prog}:DEF", "pontoon end deflections",
                             s, "z -+ (L+L1)/2 theta: the joint positions of eq 3.20", "agrees",
                             evidence="DEF is called with Y = L, Z = L1", kind="formula"))
    return tuple(out)
