"""Pinned-pinned element (thesis 4.1.4.1, eqs 4.2-4.13; PONTOON subroutines 5, 6, 10).

Definition: y = A*mu + B (eq 4.2); degrees of freedom y_i, y_j only. The rotations of a pinned end
are not degrees of freedom (eq 4.8: y_2 = y_4 = 0); the slope is the chord slope (eq 4.5).
"""
from symbolic.ends import Ends
from symbolic.elements._definition import ElementDefinition
from symbolic.symbols import mu

DEFINITION = ElementDefinition(
    ends=Ends.PINNED_PINNED,
    source="thesis 4.1.4.1, eq 4.2 (y = A mu + B), dofs eq 4.3-4.4",
    ansatz=(mu, mu**0),
    dofs=(0, 2),
)
