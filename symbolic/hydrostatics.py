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


def stiffness_matrix(dofs: int = 2) -> sp.Matrix:
    """Hydrostatic stiffness of (z, theta) or (z, theta, phi) from the waterplane integrals:
    K_zz = rho g A_wp, K_z.theta = rho g int x dA, K_theta.theta = rho g (int x^2 dA + V(z_B - z_G)),
    K_theta.phi = rho g int x y dA, with the waterplane the rectangle |x| <= L/2, |y| <= b/2
    centred under the centre of gravity (eqs 3.2, 3.39 of section 3.4.1)."""
    x, y = sp.symbols("x y", real=True)

    def wp(f):
        return sp.integrate(sp.integrate(f, (x, -L / 2, L / 2)), (y, -b / 2, b / 2))

    arm = volume() * (d / 2 - D / 2)
    full = sp.Matrix([[wp(1), wp(x), wp(y)], [wp(x), wp(x**2) + arm, wp(x * y)],
                      [wp(y), wp(x * y), wp(y**2) + arm]]) * rho * g
    return sp.expand(full[:dofs, :dofs])
