"""Chapter 4 (section 4.1, thesis text lines 887-1335): the printed element formulas.

Transcribed from the OCR text (LaTeX) into plain expressions, entry by entry, keeping every
printed value, right or wrong: ``P`` of the thesis is ``p`` here, ``mu`` the element coordinate.
Matrices printed "Symmetric" are transcribed as their upper triangle. Where an equation prints an
intermediate integrand as well as a result, the integrand is its own item (``"B11 integrand"``).
"""
from __future__ import annotations

from symbolic.printed import Printed

_E = Printed

SHAPE = [
    _E("eq 4.8", "PP y1", "1 - mu/L"), _E("eq 4.8", "PP y2", "0"),
    _E("eq 4.8", "PP y3", "mu/L"), _E("eq 4.8", "PP y4", "0"),
    _E("eq 4.19", "BB coefficient A (of mu^3)", "-2/L**3*(yj - yi) + 1/L**2*(dyi + dyj)"),
    _E("eq 4.19", "BB coefficient B (of mu^2)", "-2/L**2*(yj - yi) - 1/L*(2*dyi + dyj)"),
    _E("eq 4.20", "BB dof vector", "[dyi, yi, dyj, yj]",
       note="printed {y_i', y_i, y_j', y_j}; eqs 4.23, 4.26 print [y_i, y_i', y_j, y_j']"),
    _E("eq 4.22", "BB y1", "(2*mu**3 - 3*L*mu**2 + L**3)/L**3"),
    _E("eq 4.22", "BB y2", "(mu**3 - 2*L*mu**2 + L**2*mu)/L**2"),
    _E("eq 4.22", "BB y3", "(-2*mu**3 + 3*L*mu**2)/L**3"),
    _E("eq 4.22", "BB y4", "(mu**3 - L*mu**2)/L**2"),
    _E("eq 4.26", "BB y1'", "(6*mu**2 - 6*L*mu)/L**3"),
    _E("eq 4.26", "BB y2'", "(3*mu**2 - 4*L*mu + L**2)/L**2"),
    _E("eq 4.26", "BB y3'", "(-6*mu**2 + 6*L*mu)/L**3"),
    _E("eq 4.26", "BB y4'", "(3*mu**2 - 2*L*mu)/L**2"),
    _E("eq 4.28", "BB y1''", "(12*mu - 6*L)/L**3"),
    _E("eq 4.28", "BB y2''", "(6*mu - 4*L)/L**2"),
    _E("eq 4.28", "BB y3''", "(-12*mu + 6*L)/L**3"),
    _E("eq 4.28", "BB y4''", "(6*mu - 2*L)/L**2"),
    _E("eq 4.34", "PB coefficient A (of mu^3)", "1/(2*L**3)*(yi - yj) + 1/(2*L**2)*dyj"),
    _E("eq 4.34", "PB coefficient B (of mu)", "-3/(2*L)*(yi - yj) - dyj/2"),
    _E("eq 4.35", "PB y1", "mu**3/(2*L**3) - 3*mu/(2*L) + 1"),
    _E("eq 4.35", "PB y2", "0"),
    _E("eq 4.35", "PB y3", "-mu**3/(2*L**3) + 3*mu/(3*L)"),
    _E("eq 4.35", "PB y4", "missing", note="the row vector of eq 4.35 prints three entries"),
    _E("eq 4.37", "PB y1'", "3*mu**2/(2*L**3) - 3/(2*L)"),
    _E("eq 4.37", "PB y3'", "-3*mu**2/(2*L**3) + 3/(2*L)"),
    _E("eq 4.37", "PB y4'", "3*mu**2/(2*L**2)"),
    _E("eq 4.39", "PB y1''", "3*mu/L**3"),
    _E("eq 4.39", "PB y3''", "-3*mu/L**3"),
    _E("eq 4.39", "PB y4''", "3*mu/L**2"),
]

MATRICES = [
    # 4.1.5.1 pinned-pinned
    _E("eq 4.48 (text above)", "PP B11 integrand", "K*(1 - mu/L)"),
    _E("eq 4.48 (text above)", "PP B13 integrand", "K*mu/L*(1 - mu/L)"),
    _E("eq 4.48", "PP B11", "K*L/6*2"), _E("eq 4.48", "PP B13", "K*L/6*1"),
    _E("eq 4.48", "PP B33", "K*L/6*2"),
    _E("eq 4.49 (text above)", "PP P3 integrand", "p*(1 - mu/L)"),
    _E("eq 4.49", "PP P1", "p*L/2"), _E("eq 4.49", "PP P2", "0"),
    _E("eq 4.49", "PP P3", "p*L/2"), _E("eq 4.49", "PP P4", "0"),
    # 4.1.5.2 built-in-built-in
    _E("eq 4.50", "BB A11", "EI*12/L**3"), _E("eq 4.50", "BB A12", "EI*6/L**2"),
    _E("eq 4.50", "BB A13", "-EI*12/L**3"), _E("eq 4.50", "BB A14", "EI*6/L**2"),
    _E("eq 4.50", "BB A22", "EI*4/L**2"), _E("eq 4.50", "BB A23", "-EI*6/L**3"),
    _E("eq 4.50", "BB A24", "EI*2/L**2"), _E("eq 4.50", "BB A33", "EI*12/L**3"),
    _E("eq 4.50", "BB A34", "-EI*6/L**3"), _E("eq 4.50", "BB A44", "EI*4/L**2"),
    _E("eq 4.50 (text above)", "BB A22 itemised", "4*EI/L"),
    _E("eq 4.51", "BB B11", "K/420*156*L"), _E("eq 4.51", "BB B12", "K/420*22*L**2"),
    _E("eq 4.51", "BB B13", "K/420*54*L"), _E("eq 4.51", "BB B14", "-K/420*13*L**2"),
    _E("eq 4.51", "BB B22", "K/420*4*L**3"), _E("eq 4.51", "BB B23", "K/420*13*L**2"),
    _E("eq 4.51", "BB B24", "-K/420*3*L**3"), _E("eq 4.51", "BB B33", "K/420*156*L"),
    _E("eq 4.51", "BB B34", "-K/420*22*L**2"), _E("eq 4.51", "BB B44", "K/420*4*L**3"),
    _E("eq 4.52", "BB P1", "p*L/2"), _E("eq 4.52", "BB P2", "p*L**2/12"),
    _E("eq 4.52", "BB P3", "p*L/2"), _E("eq 4.52", "BB P4", "-p*L**2/12"),
    # 4.1.5.3 pinned-built-in
    _E("eq 4.53 (text above)", "PB A11 integrand", "EI*(3/L**3)**2"),
    _E("eq 4.53 (text above)", "PB A13 integrand", "EI*(3/L**3*mu)*(-3/L**3)"),
    _E("eq 4.53", "PB A11", "3*EI/L**3"), _E("eq 4.53", "PB A13", "-3*EI/L**3"),
    _E("eq 4.53", "PB A14", "3*EI/L**2"), _E("eq 4.53", "PB A33", "3*EI/L**3"),
    _E("eq 4.53", "PB A34", "-3*EI/L**2"), _E("eq 4.53", "PB A44", "3*EI/L"),
    _E("eq 4.54 (text above)", "PB B11 integrand", "K*(mu**3/(2*L**3) + 3*mu/(2*L) + 1)"),
    _E("eq 4.54", "PB B11", "33*K*L/140"), _E("eq 4.54", "PB B13", "39*K*L/280"),
    _E("eq 4.54", "PB B14", "-11*K*L**2/280"), _E("eq 4.54", "PB B33", "17*K*L/35"),
    _E("eq 4.54", "PB B34", "-3*K*L**2/35"), _E("eq 4.54", "PB B44", "2*K*L**3/35"),
    _E("eq 4.55", "PB P1", "3*p*L/8"), _E("eq 4.55", "PB P2", "0"),
    _E("eq 4.55", "PB P3", "5*p*L/8"), _E("eq 4.55", "PB P4", "-p*L**2/8"),
    # 4.1.5.4 built-in-pinned
    _E("eq 4.56", "BP A11", "3*EI/L**3"), _E("eq 4.56", "BP A12", "3*EI/L**2"),
    _E("eq 4.56", "BP A13", "-3*EI/L**3"), _E("eq 4.56", "BP A22", "3*EI/L"),
    _E("eq 4.56", "BP A23", "-3*EI/L**2"), _E("eq 4.56", "BP A33", "3*EI/L**3"),
    _E("eq 4.57", "BP B11", "17*K*L/35"), _E("eq 4.57", "BP B12", "3*K*L**2/35"),
    _E("eq 4.57", "BP B13", "39*K*L/280"), _E("eq 4.57", "BP B22", "2*K*L**3/105"),
    _E("eq 4.57", "BP B23", "11*K*L**2/280"), _E("eq 4.57", "BP B33", "33*K*L/140"),
    _E("eq 4.58", "BP P1", "5*p*L/8"), _E("eq 4.58", "BP P2", "p*L**2/8"),
    _E("eq 4.58", "BP P3", "3*p*L/8"), _E("eq 4.58", "BP P4", "0"),
]

END_FORCES = [
    _E("eq 4.81", "member end actions", "[TL, ML, -TR, -MR] = (A + B)*delta - P"),
]

ASSEMBLY = [
    _E("eq 4.60-4.61", "connection matrix", "delta_i = C_i u: [y_i, y_i', y_j, y_j'] are u's rows "
       "2i-1, 2i, 2i+1, 2i+2"),
    _E("eq 4.69-4.70", "global matrix and load vector", "R = sum R_l; T = sum S_l + [F1 M1 F2 M2 ... Mn]"),
    _E("eq 4.72-4.74", "supports by a large number on the diagonal", "R* = R + A_(2i-1) + A_(2j)"),
]


def printed_forms() -> list[Printed]:
    """Every chapter 4 printed form transcribed here."""
    return SHAPE + MATRICES + END_FORCES + ASSEMBLY
