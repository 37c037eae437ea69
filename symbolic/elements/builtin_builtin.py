"""Built-in-built-in element (thesis 4.1.4.2, eqs 4.14-4.29; PONTOON subroutines 9, 13, 22).

Definition: y = A mu^3 + B mu^2 + C mu + D (eq 4.14); degrees of freedom y_i, y_i', y_j, y_j'
(eqs 4.15-4.18). The shape functions are the Hermite cubics.
"""
from symbolic.ends import Ends
from symbolic.elements._definition import ElementDefinition
from symbolic.symbols import mu

DEFINITION = ElementDefinition(
    ends=Ends.BUILTIN_BUILTIN,
    source="thesis 4.1.4.2, eq 4.14 (cubic), dofs eqs 4.15-4.18",
    ansatz=(mu**3, mu**2, mu, mu**0),
    dofs=(0, 1, 2, 3),
)
