"""Read the arithmetic of a PONTOON (GW-BASIC) statement into an exact sympy expression.

``EI(I)``, ``KK(I)``, ``P(I)``, ``L`` become the symbols of :mod:`symbolic.symbols`; ``AF(I + 1)``
and ``M(I + 1)`` (joint force and moment at the element's right joint) become ``AF_j``, ``M_j``;
``^`` is the power. Decimal literals are kept exact (``.0976`` -> 976/10000, ``literals='exact'``)
or as the value GW-BASIC gives them (``literals='single'``): without a ``#`` suffix a constant of
at most 7 digits is single precision even under ``DEFDBL A-Z`` (PONTOON line 2), so ``.0976`` is
the nearest binary single, widened exactly to double; its exact value is taken here. (Assumption:
GW-BASIC's MBF single rounds the decimal to the nearest 24-bit mantissa, like IEEE float32; the
legacy port can confirm it under pcbasic.) Integer literals (3, 33, 140) are exact either way.
"""
from __future__ import annotations

import re
from functools import lru_cache

import numpy as np
import sympy as sp
from sympy.parsing.sympy_parser import parse_expr

from symbolic.symbols import EI, K, L, p

AF_j = sp.Symbol("AF_j", real=True)
M_j = sp.Symbol("M_j", real=True)

_NAMES = [(re.compile(r"\bEI\(\s*I\s*\)"), "EI"), (re.compile(r"\bKK\(\s*I\s*\)"), "K"),
          (re.compile(r"\bP\(\s*I\s*\)"), "p"), (re.compile(r"\bAF\(\s*I\s*\+\s*1\s*\)"), "AF_j"),
          (re.compile(r"\bM\(\s*I\s*\+\s*1\s*\)"), "M_j")]
_DECIMAL = re.compile(r"(?<![\w.])(\d*\.\d+)(?![\w.])")
LOCALS = {"EI": EI, "K": K, "p": p, "L": L, "AF_j": AF_j, "M_j": M_j}


def decimal_literals(text: str) -> list[str]:
    """The decimal literals (with a point) in a statement, as printed."""
    return _DECIMAL.findall(text)


def literal_value(lit: str, literals: str = "exact") -> sp.Rational:
    """The exact rational a printed decimal stands for (``exact``) or GW-BASIC's single (``single``)."""
    if literals == "exact":
        return sp.Rational(lit)
    if literals == "single":
        return sp.Rational(float(np.float32(lit)))
    raise ValueError(f"literals must be 'exact' or 'single', got {literals!r}")


@lru_cache(maxsize=None)
def parse_basic(text: str, literals: str = "exact") -> sp.Expr:
    """An arithmetic expression of the listing as an exact sympy expression."""
    s = text
    for rx, name in _NAMES:
        s = rx.sub(name, s)
    s = _DECIMAL.sub(lambda m: f"Rational({literal_value(m.group(1), literals).p},"
                               f"{literal_value(m.group(1), literals).q})", s)
    s = s.replace("^", "**")
    return sp.expand(parse_expr(s, local_dict={**LOCALS, "Rational": sp.Rational}))
