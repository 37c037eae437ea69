"""Strict types for command-line numbers: what the input files accept, nothing more.

``float()`` and ``int()`` take ``"1_0"`` (ten) and other scripts' digits (``"\u0661\u0665"`` is
fifteen); a command line that spells a number so has a mistake in it (issue 12, finding 10).
argparse names the type in its message: ``--ke = '1_0': must be a real number``.
"""
from __future__ import annotations

import argparse

from pontoon.errors import REAL, ValidationError, number


def real(text: str) -> float:
    """A finite real number in ASCII digits (an optional point and E/D exponent)."""
    try:
        return number("value", text)
    except ValidationError as exc:
        raise argparse.ArgumentTypeError(f"{text!r}: {exc.rule}") from None


def count(text: str) -> int:
    """A whole number in ASCII digits."""
    t = text.strip()
    if t.isascii() and t[1:].isdigit() and t[0] in "+-" or t.isascii() and t.isdigit():
        return int(t)
    if t.isascii() and REAL.fullmatch(t):
        raise argparse.ArgumentTypeError(f"{text!r}: must be a whole number")
    raise argparse.ArgumentTypeError(f"{text!r}: must be a whole number in the digits 0-9")
