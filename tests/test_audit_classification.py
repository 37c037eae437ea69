"""How the PONTOON audit classifies a printed statement that differs from its derivation
(symbolic.audit_pontoon._judge), on statements made up for the purpose: the printed listing
itself has no statement with a term that no decimal of it explains, so the audit's own run never
takes that branch (the coverage map; fresh sample seed 4207: audit_pontoon.py:84 deleted
survived, 'not executed')."""
from __future__ import annotations

from types import SimpleNamespace

import sympy as sp

from symbolic.audit_pontoon import _judge

X, L = sp.symbols("X L")


def test_a_term_no_printed_decimal_explains_is_a_code_error():
    st = SimpleNamespace(rhs="K(1, 1) + KK(I) * L / 3 + X")
    status, cls, kind, evidence = _judge(st, X * L / 3 + X, X * L / 3)
    assert (status, cls, kind) == ("differs", "code", "wrong term")
    assert evidence == "term X: printed 1, derived 0"


def test_a_decimal_within_half_a_unit_of_its_last_digit_is_a_rounding():
    st = SimpleNamespace(rhs="K(1, 1) + .3333 * X")
    status, cls, kind, _ = _judge(st, sp.Rational("0.3333") * X, X / 3)
    assert (status, cls, kind) == ("differs", "rounding", "rounded decimal")


def test_a_decimal_beyond_half_a_unit_is_a_wrong_coefficient():
    st = SimpleNamespace(rhs="K(1, 1) + .3334 * X")
    status, cls, kind, _ = _judge(st, sp.Rational("0.3334") * X, X / 3)
    assert (status, cls, kind) == ("differs", "code", "wrong coefficient")


def test_an_exact_statement_agrees():
    assert _judge(SimpleNamespace(rhs="X / 3"), X / 3, X / 3)[:3] == ("agrees", None, "exact")
