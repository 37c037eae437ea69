"""Built-in-pinned element (thesis 4.1.4.4 and 4.1.5.4, eqs 4.56-4.58; PONTOON subroutines 8, 12,
15, 16).

Definition: "the same as the previous case but the location of joint j and i will be reversed"
(4.1.4.4): the cubic in (L - mu) without a (L - mu)^2 term, i.e. y''(L) = 0, zero moment at the
pinned end j; degrees of freedom y_i, y_i', y_j.
"""
from symbolic.ends import Ends
from symbolic.elements._definition import ElementDefinition
from symbolic.symbols import L, mu

DEFINITION = ElementDefinition(
    ends=Ends.BUILTIN_PINNED,
    source="thesis 4.1.4.4 (mirror of 4.1.4.3): y = A (L-mu)^3 + B (L-mu) + C",
    ansatz=((L - mu)**3, L - mu, mu**0),
    dofs=(0, 1, 2),
)
