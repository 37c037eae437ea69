"""Pinned-built-in element (thesis 4.1.4.3, eqs 4.30-4.40; PONTOON subroutines 7, 11, 14, 17).

Definition: y = A mu^3 + B mu + C (eq 4.30): the cubic without a mu^2 term, i.e. the cubic with
y''(0) = 0, zero moment at the pinned end i; degrees of freedom y_i, y_j, y_j' (eqs 4.31-4.33).
"""
from symbolic.ends import Ends
from symbolic.elements._definition import ElementDefinition
from symbolic.symbols import mu

DEFINITION = ElementDefinition(
    ends=Ends.PINNED_BUILTIN,
    source="thesis 4.1.4.3, eq 4.30 (y = A mu^3 + B mu + C), dofs eqs 4.31-4.33",
    ansatz=(mu**3, mu, mu**0),
    dofs=(0, 2, 3),
)
