"""The sympy symbols shared by every derivation (one element of chapter 4; one pontoon of chapter 3).

``mu`` is the coordinate along an element, 0 at the left joint i and ``L`` at the right joint j
(thesis 4.1.4, x = x_i + mu). ``EI`` the bending rigidity, ``K`` the foundation modulus per unit
length (PONTOON's ``KK(I)``), ``p`` the uniform load per unit length (PONTOON's ``P(I)``).
Deflection y is positive downward, in the direction of a positive load (Appendix H: the loaded
joint 8 moves +0.0746 under P(8) = +12000); rotation is y' = dy/dmu, positive when the deflection
grows towards the next joint.
"""
import sympy as sp

mu = sp.Symbol("mu", real=True)
L = sp.Symbol("L", positive=True)
EI = sp.Symbol("EI", positive=True)
K = sp.Symbol("K", positive=True)
p = sp.Symbol("p", real=True)
