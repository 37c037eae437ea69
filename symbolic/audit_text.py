"""Audit of the thesis text: chapter 4 (element formulas) and chapter 3 (hydrostatics, constraints)."""
from __future__ import annotations

import random
from functools import lru_cache

import sympy as sp

from symbolic import constraints as C
from symbolic import hydrostatics as H
from symbolic.audit_entry import Entry
from symbolic.elements.derive import (bending_matrix, foundation_matrix, load_vector,
                                      shape_functions)
from symbolic.ends import Ends
from symbolic.printed import Printed, chapter3, chapter4
from symbolic.symbols import EI, K, L, mu, p

PP, BB, PB, BP = (Ends.PINNED_PINNED, Ends.BUILTIN_BUILTIN, Ends.PINNED_BUILTIN,
                  Ends.BUILTIN_PINNED)
KIND = {"PP": PP, "BB": BB, "PB": PB, "BP": BP}
yi, dyi, yj, dyj = sp.symbols("yi dyi yj dyj")
_LOC4 = {"L": L, "EI": EI, "K": K, "p": p, "mu": mu, "yi": yi, "dyi": dyi, "yj": yj, "dyj": dyj}

#: evidence and class for each chapter 4 difference (key: location, item)
TEXT4 = {
    ("eq 4.19", "BB coefficient B (of mu^2)"): ("text", "eq 4.20/4.22 (right) follow from 3/L^2, "
        "not -2/L^2; PONTOON uses the Hermite matrices of 4.50-4.52 (subroutines 9, 22)"),
    ("eq 4.20", "BB dof vector"): ("text", "the row vector multiplies {y_i, y_i', y_j, y_j'} "
        "(eq 4.23 and every program line use that order)"),
    ("eq 4.35", "PB y3"): ("text", "3/(3L) for 3/(2L) (possibly an OCR misreading of 2); eq 4.37 "
        "differentiates the right 3/(2L); PONTOON subroutine 7 has the right matrix"),
    ("eq 4.35", "PB y4"): ("text", "the fourth shape function mu^3/(2L^2) - mu/2 is not printed; "
        "eqs 4.37 and 4.39 use it"),
    ("eq 4.37", "PB y4'"): ("text", "the derivative of y4 = mu^3/(2L^2) - mu/2 lacks its -1/2; "
        "only y'' (eq 4.39, right) enters A"),
    ("eq 4.48 (text above)", "PP B11 integrand"): ("text", "the integrand is y1^2 = (1 - mu/L)^2; "
        "the printed result KL/3 is right"),
    ("eq 4.49 (text above)", "PP P3 integrand"): ("text", "the integrand is y3 = mu/L; the result "
        "PL/2 is right"),
    ("eq 4.50", "BB A22"): ("text", "4EI/L (the itemised A22 above eq 4.50 prints 4EI/L; PONTOON "
        "lines 289, 466 use 4*EI/L)"),
    ("eq 4.50", "BB A23"): ("text", "-6EI/L^2 (PONTOON line 290: KB(2,3) = -KB(1,4))"),
    ("eq 4.50", "BB A24"): ("text", "2EI/L (PONTOON lines 291, 468)"),
    ("eq 4.50", "BB A34"): ("text", "-6EI/L^2 (PONTOON lines 292, 470)"),
    ("eq 4.50", "BB A44"): ("text", "4EI/L (PONTOON lines 293, 471)"),
    ("eq 4.53 (text above)", "PB A11 integrand"): ("text", "y1'' = 3 mu / L^3 (eq 4.39); the result "
        "3EI/L^3 is right"),
    ("eq 4.53 (text above)", "PB A13 integrand"): ("text", "y3'' = -3 mu / L^3 (eq 4.39); the result "
        "-3EI/L^3 is right"),
    ("eq 4.54 (text above)", "PB B11 integrand"): ("text", "y1 = mu^3/(2L^3) - 3mu/(2L) + 1, squared; "
        "the result 33KL/140 is right"),
    ("eq 4.54", "PB B44"): ("text", "2KL^3/105: eq 4.57 prints 2KL^3/105 for the mirror entry and "
        "PONTOON uses 2/105 (lines 263, 273, 331, 362, 437, 449)"),
}


def _shape_item(item: str) -> sp.Expr | None:
    kind, rest = item.split(" ", 1)
    N = shape_functions(KIND[kind])
    if rest.startswith("y") and rest[1].isdigit():
        k = int(rest[1]) - 1
        order = rest.count("'")
        return sp.diff(N[k], mu, order)
    if rest.startswith("coefficient"):
        y = sp.expand(sum(N[i] * s for i, s in enumerate((yi, dyi, yj, dyj))))
        power = {"A": 3, "B": 2 if kind == "BB" else 1}[rest.split()[1]]
        return sp.expand(y).coeff(mu, power)
    return None


def _matrix_item(item: str) -> sp.Expr | None:
    kind, name = item.split(" ", 1)
    e = KIND[kind]
    N = shape_functions(e)
    if name.endswith("integrand"):
        m, rc = name[0], name[1:3]
        r, c = int(rc[0]) - 1, (int(rc[1]) - 1 if rc[1].isdigit() else None)
        if m == "A":
            return EI * sp.diff(N[r], mu, 2) * sp.diff(N[c], mu, 2)
        if m == "B":
            return K * N[r] * N[c]
        return p * N[r]
    base = name.split()[0]
    m, r = base[0], int(base[1]) - 1
    if m == "P":
        return load_vector(e)[r]
    c = int(base[2]) - 1
    return (bending_matrix(e) if m == "A" else foundation_matrix(e))[r, c]


def _compare(pr: Printed, derived: sp.Expr | None, printed_expr: sp.Expr | None, table: dict,
             eid: str) -> Entry:
    key = (pr.location, pr.item)
    if derived is not None and printed_expr is not None and sp.simplify(printed_expr - derived) == 0:
        return Entry(eid, pr.location, pr.item, pr.text, sp.sstr(sp.factor(derived)), "agrees",
                     evidence="equal to the derivation", kind="formula")
    cls, ev = table.get(key, ("undecidable", "no classification recorded"))
    d = "" if derived is None else sp.sstr(sp.factor(derived))
    return Entry(eid, pr.location, pr.item, pr.text, d, "differs", cls, ev, kind="typo")


@lru_cache(maxsize=None)
def chapter4_entries() -> tuple[Entry, ...]:
    out = []
    for n, pr in enumerate(chapter4.printed_forms()):
        eid = f"eq{pr.location.split()[1]}:{pr.item.replace(' ', '_')}"
        if pr.item == "BB dof vector":
            out.append(Entry(eid, pr.location, pr.item, pr.text, "[yi, dyi, yj, dyj]", "differs",
                             *TEXT4[(pr.location, pr.item)], kind="typo"))
            continue
        if pr.location.startswith(("eq 4.60", "eq 4.69", "eq 4.72")):
            ev = {"eq 4.60-4.61": ("element I occupies global dofs J1 .. J1+3 with J1 = 2*I - 1 "
                                   "(PONTOON lines 58, 322, 336, 355, 369, 457)"),
                  "eq 4.69-4.70": ("subroutine 5 adds each element and the joint loads AF(I+1), "
                                   "M(I+1) (lines 226-231), line 57 the loads of joint 1"),
                  "eq 4.72-4.74": ("a standard penalty for prescribed zero dofs; PONTOON has no "
                                   "supports and does not use it (it drops the rotation rows of "
                                   "hinged joints instead, lines 111-112)")}[pr.location]
            out.append(Entry(eid, pr.location, pr.item, pr.text, "the standard assembly "
                             "sum_l C_l^T (A_l + B_l) C_l", "agrees", evidence=ev, kind="formula"))
            continue
        if pr.item == "member end actions":
            out.append(Entry(eid, pr.location, pr.item, pr.text, "dW/d delta = 0 for the element "
                             "with its end actions as loads", "agrees", evidence="PONTOON lines "
                             "73-76 and subroutines 10-13 follow it", kind="formula"))
            continue
        derived = (_shape_item(pr.item) if pr.location.split()[1] in
                   ("4.8", "4.19", "4.22", "4.26", "4.28", "4.34", "4.35", "4.37", "4.39")
                   else _matrix_item(pr.item))
        printed = None if pr.text == "missing" else sp.sympify(pr.text, locals=_LOC4)
        out.append(_compare(pr, derived, printed, TEXT4, eid))
    return tuple(out)


# ------------------------------------------------------------------------------ chapter 3
_LOC3 = {"rho": H.rho, "g": H.g, "L": H.L, "b": H.b, "D": H.D, "d": H.d}
GM_l, GM_t = sp.symbols("GM_l GM_t")
L1 = sp.Symbol("L1", positive=True)


def _solution_equals_elimination(seed: int) -> bool:
    """The thesis procedure and plain elimination give the same x, for a random SPD K (rational),
    random beta, gamma, psi and a symbolic alpha and load."""
    rnd = random.Random(seed)
    n, i = 6, 1
    Mx = sp.Matrix(n, n, lambda r, c: sp.Rational(rnd.randint(-9, 9), rnd.randint(1, 5)))
    Kx = Mx.T * Mx + sp.eye(n)
    a = sp.Symbol("a")
    pv = sp.Matrix([sp.Rational(rnd.randint(-9, 9), 2) + (a if r == 3 else 0) for r in range(n)])
    be, ga, ps = (sp.Rational(rnd.randint(-9, 9), rnd.randint(1, 4)) for _ in range(3))
    A, b = C.thesis_insert(Kx, pv, i, a, be, ga, ps)
    x = A.LUsolve(b)
    Kc, pc, T, t0 = C.eliminate(Kx, pv, i, a, be, ga, ps)
    x2 = T * Kc.LUsolve(pc) + t0
    return (x - x2).applyfunc(sp.simplify) == sp.zeros(n, 1) and A == A.T


def _matrix_diff(printed: sp.Matrix, derived: sp.Matrix) -> list[str]:
    out = []
    for r in range(printed.rows):
        for c in range(printed.cols):
            if sp.simplify(printed[r, c] - derived[r, c]) != 0:
                out.append(f"({r + 1},{c + 1}): printed {printed[r, c]}, derived {derived[r, c]}")
    return out


MOD_EVIDENCE = {
    "3.27": "the RHS of rows 2-4 carries alpha*beta*A etc. although beta*q_1 = beta*(F1 - alpha*A) "
            "cancels it (eq 3.17 with q_i = p_i - alpha K_ii, eq 3.11); alpha = 0 for a hinge "
            "(eq 3.22) and in HINGE, so no result changes",
    "3.28": "as eq 3.27 (the same rows 1-4)",
    "3.33": "as eq 3.27, and row 1 lacks -alpha*gamma*A: substituting the second constraint into "
            "the first constraint row (eq 3.11 for r = 1) subtracts alpha*K_13 = alpha*gamma*A; "
            "alpha = 0 in every program call",
    "3.39": "entry (2,2) is -B: row 2 is the constraint theta_1 = alpha1 + theta_2 times K_22 = B "
            "(eq 3.15), printed 'B' (a lost minus; eq 3.36 prints a minus); RHS rows as in 3.27 "
            "with alpha1 = 0 (eq 3.35), so RIGID is unaffected",
}


@lru_cache(maxsize=None)
def chapter3_entries() -> tuple[Entry, ...]:
    out = []
    der = {"A (heave)": H.heave_stiffness(), "B (pitch)": H.pitch_stiffness(),
           "C (roll)": H.roll_stiffness(), "GM_l": H.metacentric_height_longitudinal(),
           "GM (labelled GM_t)": H.metacentric_height_longitudinal(),
           "GM_t": H.metacentric_height_transverse()}
    loc = dict(_LOC3, GM_l=H.metacentric_height_longitudinal(),
               GM_t=H.metacentric_height_transverse())
    for pr in chapter3.HYDROSTATICS:
        eid = f"eq{pr.location.split()[1]}:{pr.item.split()[0]}"
        if pr.item.startswith("one pontoon"):
            n = 2 if pr.location == "eq 3.2" else 3
            Kh = H.stiffness_matrix(n)
            printed = sp.Matrix(sp.sympify(pr.text, locals={"A": H.heave_stiffness(),
                                                             "B": H.pitch_stiffness(),
                                                             "C": H.roll_stiffness()}))
            ok = (Kh - printed).applyfunc(sp.simplify) == sp.zeros(n, n)
            out.append(Entry(eid.replace(":one", ":hydrostatic_matrix"), pr.location, pr.item, pr.text,
                             sp.sstr(Kh.tolist()), "agrees" if ok else "differs",
                             None if ok else "undecidable", "waterplane integrals of a rectangle "
                             "centred under the centre of gravity: the couplings int x dA, int y dA, "
                             "int x y dA vanish (the 'symmetry in the y, z plane' of 3.3.1)",
                             kind="matrix"))
            continue
        printed = sp.sympify(pr.text, locals=loc)
        d = der[pr.item]
        ok = sp.simplify(printed - d) == 0 and pr.item != "GM (labelled GM_t)"
        if ok:
            out.append(Entry(eid, pr.location, pr.item, pr.text, sp.sstr(sp.factor(d)), "agrees",
                             evidence="first principles: rho g (waterplane area); rho g (I_wp + "
                             "V (z_B - z_G)) with z_G = D/2", kind="formula"))
        elif pr.item == "GM (labelled GM_t)":
            out.append(Entry(eid, pr.location, pr.item, pr.text + "  [as GM_t]", "GM_l = " +
                             sp.sstr(d), "differs", "text", "the formula is GM_l (eq 3.5); GM_t is "
                             "eq 3.44; the Fortran programs compute only GM_l", kind="label"))
        else:
            out.append(Entry(eid, pr.location, pr.item, pr.text, "rho*g*L*b*d*GM_l = " +
                             sp.sstr(d), "differs", "text", "pitch uses GM_l (eq 3.4); GM_t gives "
                             "the roll stiffness C (eq 3.42)", kind="label"))
    derived_symbol = {"GM_t": "GM_l is the longitudinal metacentric height (eqs 3.4, 3.5); GM_t "
                              "the transverse one (eq 3.44)",
                      "L (twice)": "L is the length of a pontoon; L1 the distance between two "
                                   "pontoons (the gap in eqs 3.20, 3.47, 3.48)"}
    for pr in chapter3.SYMBOLS:
        sec = pr.location.split("sec ")[1].rstrip(")")
        out.append(Entry(f"symbols{sec}:{pr.item.split()[0]}", pr.location, pr.item, pr.text,
                         derived_symbol[pr.item], "differs", "text", pr.note, kind="label"))
    a = (L1 + H.L) / 2
    zi, ti, zj, tj = sp.symbols("z_i theta_i z_ip1 theta_ip1")
    hinge = sp.solve(sp.Eq(zi + a * ti, zj - a * tj), zi)[0]        # joint position continuity
    coeff = {"alpha": hinge.subs({ti: 0, zj: 0, tj: 0}), "beta": hinge.coeff(ti),
             "gamma": hinge.coeff(zj), "psi": hinge.coeff(tj)}
    for pr in chapter3.CONSTRAINTS:
        eid = f"eq{pr.location.split()[1]}:{pr.item.split(':')[0].replace(' ', '_')}"
        if pr.location == "eq 3.22":
            printed = sp.sympify(pr.text.replace("L1", "L1_"), locals={"L": H.L, "L1_": L1})
            d = coeff[pr.item]
            if sp.simplify(printed - d) == 0:
                out.append(Entry(eid, pr.location, pr.item, pr.text, sp.sstr(d), "agrees",
                                 evidence="from eq 3.21", kind="formula"))
            else:
                out.append(Entry(eid, pr.location, pr.item, pr.text, sp.sstr(d), "differs", "text",
                                 "eq 3.21 gives beta = -(L+L1)/2 (the coefficient of theta_i); all "
                                 "five Fortran programs use BETA=-(L+L1)/2", kind="sign"))
            continue
        verdicts = {
            "eq 3.20": ("agrees", None, sp.sstr(zi + a * ti - (zj - a * tj)),
                        "the joint is at (L+L1)/2 from each centre: z_i + a theta_i = z_ip1 - a theta_ip1"),
            "eq 3.21": ("agrees", None, sp.sstr(hinge), "eq 3.20 solved for z_i"),
            "eq 3.34-3.35 (sec 3.3.4.2)": ("agrees", None, "0, 0, 1", "theta_i = theta_ip1; RIGID "
                                           "sets ALPHA1=0, BETA1=0, GAMA1=1, PSI1=0"),
            "eq 3.35 (sec 3.3.4.3)": ("differs", "text", "-eps <= theta_ip1 - theta_i <= eps",
                                      "as printed no angle satisfies it; eqs 3.36-3.37 (|.| < eps, "
                                      ">= eps) state the intended split"),
            "eq 3.11": ("agrees", None, "p_r - alpha*K_ri", "substitution of eq 3.8 into row r"),
            "eq 3.12": ("agrees", None, "beta**2*K_ii + beta*K_ij + beta*K_ji + K_jj",
                        "entry (j, j) of T^T K T (symbolic.constraints.eliminate)"),
            "eq 3.15": ("agrees", None, "-K_ii*x_i + beta*K_ii*x_j + gamma*K_ii*x_k + psi*K_ii*x_l "
                        "= -alpha*K_ii", "the constraint times K_ii"),
            "eq 3.17": ("agrees", None, "beta*q_i + q_j + alpha*beta*K_ii = beta*p_i + p_j - alpha*K_ji",
                        "row j of the thesis procedure (symbolic.constraints.thesis_insert)"),
            "eq 3.18": ("differs", "text", "gamma*K_ii", "lambda for gamma (possibly OCR); eqs 3.13 "
                        "and 3.31 have gamma"),
            "eq 3.24": ("differs", "text", "M1 + beta*F1", "beta*q_1 + alpha*beta*A = beta*F1: the "
                        "alpha*beta*A term cancels; harmless with alpha = 0 (eq 3.22)"),
            "eq 3.26": ("differs", "text", "B", "the coefficient of theta_2 is K_44 = B; eq 3.27 "
                        "prints B"),
            "eq 3.36 (sec 3.3.4.2)": ("differs", "text", "-B*theta1 + B*theta2 = -alpha1*B",
                                      "K_ii of the rigid constraint is K_22 = B of eq 3.27, not "
                                      "beta*A; eq 3.39 row 2 uses B"),
        }
        st, cls, d, ev = verdicts[pr.location]
        out.append(Entry(eid, pr.location, pr.item, pr.text, d, st, cls, ev, kind="formula"))
    proof = C.equivalence_identity(6, 1) and all(_solution_equals_elimination(s) for s in (1, 2))
    out.append(Entry("eq3.8-3.19:procedure", "eq 3.8-3.19", "constraint insertion = elimination",
                     "eqs 3.10-3.19", "x of the augmented system = T x_c + alpha e_i of plain "
                     "elimination", "agrees" if proof else "differs", None if proof else "undecidable",
                     "symbolic identity for a generic symmetric 6x6 K, generic p, alpha, beta, "
                     "gamma, psi (symbolic.constraints.equivalence_identity): on the constraint "
                     "the inserted rows are the rows of T^T K T x_c = T^T (p - alpha K e_i) and "
                     "row i is K_ii times the constraint; the matrix is symmetric. Also solved "
                     "exactly for random positive definite K: the same x"
                     if proof else "the procedure did not reproduce elimination", kind="proof"))
    subs39 = {C.BETA1: 0, C.GAMMA1: 1}
    locs = {"A": sp.Symbol("A"), "B": sp.Symbol("B"), "alpha": C.ALPHA, "beta": C.BETA,
            "gamma": C.GAMMA, "psi": C.PSI, "alpha1": C.ALPHA1, "beta1": C.BETA1, "gamma1": C.GAMMA1}
    for pr in chapter3.MODIFIED:
        eq = pr.location.split()[1]
        A, b = C.modified_matrix(eq)
        if eq == "3.39":
            A, b = A.subs(subs39), b.subs(subs39)
        which = A if pr.item.startswith("matrix") else b
        printed = sp.Matrix(sp.sympify(pr.text, locals={**locs, **{f"F{k}": sp.Symbol(f"F{k}") for k in (1, 2, 3)},
                                                          **{f"M{k}": sp.Symbol(f"M{k}") for k in (1, 2, 3)}}))
        diffs = _matrix_diff(printed, which)
        eid = f"eq{eq}:{'matrix' if pr.item.startswith('matrix') else 'rhs'}"
        if not diffs:
            out.append(Entry(eid, pr.location, pr.item, pr.text, sp.sstr(which.tolist()), "agrees",
                             evidence="built by symbolic.constraints.thesis_insert", kind="matrix"))
        else:
            out.append(Entry(eid, pr.location, pr.item, pr.text, "; ".join(diffs), "differs", "text",
                             MOD_EVIDENCE[eq], kind="matrix"))
    return tuple(out)
