"""Chapter 3 (thesis text lines 401-886): printed hydrostatics and constraint algebra.

Transcribed from the OCR text into plain expressions. Symbols: rho, g, L, b, D (height), d
(draft); alpha, beta, gamma, psi, alpha1, beta1, gamma1 the constraint coefficients; A, B the
hydrostatic stiffnesses; F1.., M1.. the loads. The equation numbers 3.35-3.39 occur twice in the
thesis (section 3.3.4.2 and again 3.3.4.3 / 3.4.1): the location says which.
"""
from __future__ import annotations

from symbolic.printed import Printed

_E = Printed

HYDROSTATICS = [
    _E("eq 3.2", "one pontoon: heave-pitch stiffness matrix", "[[A, 0], [0, B]]"),
    _E("eq 3.39 (sec 3.4.1)", "one pontoon: heave-pitch-roll stiffness matrix",
       "[[A, 0, 0], [0, B, 0], [0, 0, C]]"),
    _E("eq 3.3", "A (heave)", "rho*g*L*b"),
    _E("eq 3.4", "B (pitch)", "rho*g*L*b*d*GM_l"),
    _E("eq 3.5", "GM_l", "d/2 + L**2/(12*d) - D/2"),
    _E("eq 3.40 (sec 3.4.1)", "A (heave)", "rho*g*L*b"),
    _E("eq 3.41 (sec 3.4.1)", "B (pitch)", "rho*g*L*b*d*GM_t",
       note="printed with GM_t; eq 3.4 has GM_l"),
    _E("eq 3.42 (sec 3.4.1)", "C (roll)", "rho*g*L*b*d*GM_t"),
    _E("eq 3.43 (sec 3.4.1)", "GM (labelled GM_t)", "d/2 + L**2/(12*d) - D/2",
       note="printed 'G M_t = d/2 + L^2/(12d) - D/2'"),
    _E("eq 3.44 (sec 3.4.1)", "GM_t", "d/2 + b**2/(12*d) - D/2"),
]

#: symbol lists that name a quantity wrongly (label errata: the formulas beside them are checked above)
SYMBOLS = [
    _E("symbol list (sec 3.3.1)", "GM_t", "GM_t is longitudinal metacentric height",
       note="eq 3.4 and 3.5 use GM_l for the longitudinal height"),
    _E("symbol list (sec 3.4.1)", "L (twice)",
       "L is length of pontoon; L is distance between two pontoons",
       note="the second L is L1, the gap of eqs 3.47-3.48"),
]

CONSTRAINTS = [
    _E("eq 3.20", "hinge: joint continuity", "z_i + (L+L1)/2*theta_i + (L+L1)/2*theta_ip1 - z_ip1"),
    _E("eq 3.21", "hinge: solved for z_i", "-(L+L1)/2*theta_i + z_ip1 - (L+L1)/2*theta_ip1"),
    _E("eq 3.22", "alpha", "0"), _E("eq 3.22", "beta", "(L+L1)/2"),
    _E("eq 3.22", "gamma", "1"), _E("eq 3.22", "psi", "-(L+L1)/2"),
    _E("eq 3.34-3.35 (sec 3.3.4.2)", "rigid: alpha1, beta1, gamma1", "0, 0, 1"),
    _E("eq 3.35 (sec 3.3.4.3)", "hinged-rigid inequality", "-eps >= theta_ip1 - theta_i >= eps"),
    _E("eq 3.11", "q_r", "p_r - alpha*K_ri"),
    _E("eq 3.12", "row j, coefficient of x_j", "beta**2*K_ii + beta*K_ij + beta*K_ji + K_jj"),
    _E("eq 3.15", "row i", "-K_ii*x_i + beta*K_ii*x_j + gamma*K_ii*x_k + psi*K_ii*x_l = -alpha*K_ii"),
    _E("eq 3.17", "row j RHS", "beta*q_i + q_j + alpha*beta*K_ii"),
    _E("eq 3.18", "row k, coefficient of x_i", "lambda*K_ii",
       note="printed '\\lambda K_{ii} x_i'"),
    _E("eq 3.24", "row j of 3.27, RHS", "M1 + beta*F1 + alpha*beta*A"),
    _E("eq 3.26", "row l of 3.27, coefficient of theta_2", "beta",
       note="printed '+ \\beta \\theta_2'"),
    _E("eq 3.36 (sec 3.3.4.2)", "rigid row i", "-beta*A*theta1 + beta*A*theta2 = -alpha1*beta*A"),
]

#: the printed modified matrices (rows as printed) and right-hand sides
MATRIX_3_27 = ("[[-A, beta*A, gamma*A, psi*A], [beta*A, B, 0, 0], [gamma*A, 0, A, 0], "
               "[psi*A, 0, 0, B]]")
RHS_3_27 = ("[-alpha*A, M1 + beta*F1 + alpha*beta*A, F2 + gamma*F1 + alpha*gamma*A, "
            "M2 + psi*F1 + alpha*psi*A]")
MATRIX_3_28 = ("[[-A, beta*A, gamma*A, psi*A, 0, 0], [beta*A, B, 0, 0, 0, 0], "
               "[gamma*A, 0, A, 0, 0, 0], [psi*A, 0, 0, B, 0, 0], [0, 0, 0, 0, A, 0], "
               "[0, 0, 0, 0, 0, B]]")
RHS_3_28 = ("[-alpha*A, M1 + beta*F1 + alpha*beta*A, F2 + gamma*F1 + alpha*gamma*A, "
            "M2 + psi*F1 + alpha*psi*A, F3, M3]")
MATRIX_3_33 = ("[[-A, beta*A, 0, gamma*beta*A + psi*A, gamma**2*A, gamma*psi*A], "
               "[beta*A, B, 0, 0, 0, 0], [0, 0, -A, beta*A, gamma*A, psi*A], "
               "[gamma*beta*A + psi*A, 0, beta*A, B, 0, 0], [gamma**2*A, 0, gamma*A, 0, A, 0], "
               "[gamma*psi*A, 0, psi*A, 0, 0, B]]")
RHS_3_33 = ("[-alpha*A, M1 + beta*F1 + alpha*beta*A, -alpha*A, "
            "(M2 + psi*F1 + alpha*psi*A) + beta*(F2 + gamma*F1 + alpha*gamma*A), "
            "F3 + gamma*(F2 + gamma*F1 + alpha*gamma*A), M3 + psi*(F2 + gamma*F1 + alpha*gamma*A)]")
MATRIX_3_39 = ("[[-A, 0, gamma*A, beta*A + psi*A], [0, B, 0, B], [gamma*A, 0, A, 0], "
               "[beta*A + psi*A, B, 0, B]]")
RHS_3_39 = ("[-alpha*A, -alpha1*B, F2 + gamma*F1 + alpha*gamma*A, "
            "(M1 + beta*F1 + alpha*beta*A) + (M2 + psi*F1 + alpha*psi*A)]")

MODIFIED = [
    _E("eq 3.27", "matrix (2 pontoons, hinged)", MATRIX_3_27),
    _E("eq 3.27", "right-hand side", RHS_3_27),
    _E("eq 3.28", "matrix (3 pontoons, first hinge)", MATRIX_3_28),
    _E("eq 3.28", "right-hand side", RHS_3_28),
    _E("eq 3.33", "matrix (3 pontoons, hinged)", MATRIX_3_33),
    _E("eq 3.33", "right-hand side", RHS_3_33),
    _E("eq 3.39 (sec 3.3.4.2)", "matrix (2 pontoons, rigid)", MATRIX_3_39),
    _E("eq 3.39 (sec 3.3.4.2)", "right-hand side", RHS_3_39),
]
