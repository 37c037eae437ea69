"""Hydrostatic stiffness of one wall-sided box pontoon, from first principles (thesis 3.3.1, 3.4.1).

A box of length L, breadth b, height D floating at draft d in water of density rho:

* heave: a sinkage z adds the buoyancy rho g (L b) z            -> A = rho g L b       (eqs 3.3, 3.40)
* pitch: restoring moment rho g (I_wp + V (z_B - z_G)) theta, with the waterplane second moment
  I_wp = b L^3 / 12, displaced volume V = L b d, centre of buoyancy z_B = d/2 above the keel and
  centre of gravity z_G = D/2 (the thesis's "- D/2": mass at half height, an assumption it does
  not state)                                                      -> B = rho g V GM_l    (eqs 3.4, 3.41)
* roll: the same with I_wp = L b^3 / 12                         -> C = rho g V GM_t    (eq 3.42)

GM_l = z_B + I_wp/V - z_G = d/2 + L^2/(12 d) - D/2 (eqs 3.5, 3.43), GM_t = d/2 + b^2/(12 d) - D/2
(eq 3.44). These are exact identities; the functions return sympy expressions.
"""
from __future__ import annotations

import sympy as sp

rho, g, L, b, D, d = sp.symbols("rho g L b D d", positive=True)


def volume() -> sp.Expr:
    """Displaced volume L b d."""
    return L * b * d


def heave_stiffness() -> sp.Expr:
    """dF/dz: the waterplane area times rho g."""
    return rho * g * L * b


def pitch_stiffness() -> sp.Expr:
    """dM/dtheta about the longitudinal axis: rho g (I_wp + V (z_B - z_G))."""
    return sp.expand(rho * g * (b * L**3 / 12 + volume() * (d / 2 - D / 2)))


def roll_stiffness() -> sp.Expr:
    """dM/dphi: rho g (L b^3/12 + V (z_B - z_G))."""
    return sp.expand(rho * g * (L * b**3 / 12 + volume() * (d / 2 - D / 2)))


def metacentric_height_longitudinal() -> sp.Expr:
    """GM_l = KB + BM_l - KG."""
    return d / 2 + (b * L**3 / 12) / volume() - D / 2


def metacentric_height_transverse() -> sp.Expr:
    """GM_t = KB + BM_t - KG."""
    return d / 2 + (L * b**3 / 12) / volume() - D / 2
