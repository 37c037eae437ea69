"""Errors raised by the clean solver.

Every input error names the field, the value and the rule (DESIGN.md, "Input that is wrong").
"""
from __future__ import annotations

import math
import re
from typing import Any

import numpy as np


#: the range of the magnitude of every real input (limits.py says why; kept here, below the model,
#: so that the checks need no import of it)
SMALLEST, LARGEST = 1e-30, 1e30


class _Missing:
    """The value of a required key that the input does not give: shown as ``(missing)``."""

    def __repr__(self) -> str:
        return "(missing)"


MISSING = _Missing()


class ValidationError(ValueError):
    """An input field breaks a rule. ``field``, ``value`` and ``rule`` are kept as attributes."""

    def __init__(self, field: str, value: Any, rule: str):
        self.field, self.value, self.rule = field, value, rule
        text = repr(value.item() if isinstance(value, np.generic) else value)  # 1.0, not np.float64(1.0)
        if isinstance(value, int) and not isinstance(value, bool) and len(text) > 15:
            digits = text.lstrip("-")          # a huge count: 1.845e+19, not its 20 digits
            text = f"{'-' if value < 0 else ''}{digits[0]}.{digits[1:4]}e+{len(digits) - 1}"
        if len(text) > 120:     # a long list or table: its start, and how long it is
            text = f"{text[:100]} ... ({len(value) if hasattr(value, '__len__') else '?'} items)"
        super().__init__(f"{field} = {text}: {rule}")


class SingularSystemError(ArithmeticError):
    """The equilibrium system is singular or indefinite: no unique static answer exists."""


class CyclingError(RuntimeError):
    """The hinged-rigid load path revisits a state or exceeds its event budget."""


def finite(field: str, value: Any) -> float:
    """``value`` as a float; ValidationError unless it is a finite real number.

    A string or a boolean is not a number here even when ``float()`` would take it (``"0.6"``,
    ``true``): a case file that spells a length as a string has a mistake in it.  Readers of text
    files convert their tokens with :func:`number` first."""
    if isinstance(value, (str, bytes, bool, np.bool_)) or value is None:
        raise ValidationError(field, value, "must be a real number") from None
    try:
        x = float(value)
    except (TypeError, ValueError):
        raise ValidationError(field, value, "must be a real number") from None
    if not math.isfinite(x):
        raise ValidationError(field, value, "must be finite (not NaN or infinity)")
    if x != 0 and not SMALLEST <= abs(x) <= LARGEST:
        raise ValidationError(field, value, f"must be 0 or between {SMALLEST:g} and {LARGEST:g} in "
                              "magnitude (pontoon computes in double precision: see "
                              "pontoon/model/limits.py)")
    return x


def positive(field: str, value: Any) -> float:
    """``value`` as a float; ValidationError unless it is finite and > 0."""
    x = finite(field, value)
    if x <= 0:
        raise ValidationError(field, value, "must be positive")
    return x


def non_negative(field: str, value: Any) -> float:
    """``value`` as a float; ValidationError unless it is finite and >= 0."""
    x = finite(field, value)
    if x < 0:
        raise ValidationError(field, value, "must not be negative")
    return x


#: a real number as Fortran's list-directed READ and GW-BASIC write it: ASCII digits, an optional
#: point, an optional E/D exponent; no ``_`` digit separators and no other scripts' digits, which
#: Python's float() would take ("0_0.6", "\u0661\u0665") and gfortran refuses ("Bad real number")
REAL = re.compile(r"[+-]?([0-9]+\.?[0-9]*|\.[0-9]+)([eEdD][+-]?[0-9]+)?")
#: the spellings of infinity and NaN that float() takes; they are reported as not finite
NON_FINITE = re.compile(r"[+-]?(inf|infinity|nan)", re.IGNORECASE)


def number(field: str, token: str) -> float:
    """A finite float from the text ``token`` of an input file (Fortran ``D`` exponents allowed;
    only the ASCII digits 0-9, see :data:`REAL`)."""
    text = str(token).strip()
    if NON_FINITE.fullmatch(text):
        raise ValidationError(field, token, "must be finite (not NaN or infinity)")
    if not REAL.fullmatch(text):
        raise ValidationError(field, token, "must be a real number (digits 0-9, an optional "
                              "point and exponent)")
    x = float(text.replace("D", "E").replace("d", "e"))
    if not math.isfinite(x):
        raise ValidationError(field, token, "must be finite: it overflows double precision "
                              "(the largest double is 1.797e308)")
    return x
