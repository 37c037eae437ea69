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


def test_a_decimal_exactly_half_a_unit_off_is_still_a_rounding():
    """'within half a unit of its last printed digit' includes the half: .13 for 1/8 = .125."""
    st = SimpleNamespace(rhs="K(1, 1) + .13 * X")
    status, cls, kind, evidence = _judge(st, sp.Rational("0.13") * X, X / 8)
    assert (status, cls, kind) == ("differs", "rounding", "rounded decimal")
    assert evidence.startswith(".13 stands for 1/8 = 0.1250000: error 5.00e-03 (4.0e-02 relative)")


def test_a_wrong_sign_is_named_in_the_evidence():
    st = SimpleNamespace(rhs="K(1, 1) - .0333 * X")
    status, cls, kind, evidence = _judge(st, -sp.Rational("0.0333") * X, X / 30)
    assert (status, cls, kind) == ("differs", "code", "wrong coefficient")
    assert evidence == ("term X: printed -333/10000 (.0333), derived 1/30 = 0.033333: wrong sign "
                        "and off by -0.06663")
    same_sign = _judge(SimpleNamespace(rhs=".0334 * X"), sp.Rational("0.0334") * X, X / 30)[3]
    assert "wrong sign" not in same_sign
    # a term the derivation lacks altogether is off, not of the wrong sign
    absent = _judge(SimpleNamespace(rhs="X / 3 + .05 * L"), X / 3 + sp.Rational("0.05") * L, X / 3)
    assert absent[:3] == ("differs", "code", "wrong coefficient")
    assert absent[3] == "term L: printed 1/20 (.05), derived 0 = 0.000000: off by +0.05000"


def test_an_exact_statement_agrees():
    assert _judge(SimpleNamespace(rhs="X / 3"), X / 3, X / 3)[:3] == ("agrees", None, "exact")


def test_a_fortran_formula_no_derivation_matches_is_undecidable(monkeypatch):
    """symbolic.audit_fortran on statements made up for the purpose: every printed Fortran
    formula matches its derivation, so the audit's own run never takes the 'no derivation
    matches' and 'unexpected value' branches.  The COND comparison is replaced by an identity
    (it is what tests/test_symbolic_audit.py checks) to keep this cheap."""
    from symbolic import audit_fortran as AF
    wrong = {("HINGE", "AA="): "AA=2*RO*G*L*B", ("RIGID", "BB="): "BB=RO*G*L*B*T",
             ("HINGE", "GAMA1="): "GAMA1=2", ("RIGID1", "ALPHA1="): "ALPHA1=3"}
    printed = AF._statement
    monkeypatch.setattr(AF, "_statement", lambda prog, s: wrong.get((prog, s)) or printed(prog, s))
    same = SimpleNamespace(pontoon_matrix=lambda n, a, b: sp.eye(2 * n),
                           loads=lambda n: sp.ones(2 * n, 1),
                           thesis_insert=lambda K, p, *a: (K, p), fortran_cond=lambda K, p, *a: (K, p))
    monkeypatch.setattr(AF, "C", same)
    got = {e.id: e for e in AF.fortran_entries.__wrapped__()}
    for eid in ("HINGE:MAIN:AA", "RIGID:MAIN:BB"):
        e = got[eid]
        assert (e.status, e.cls, e.evidence, e.kind) == ("differs", "undecidable",
                                                         "no derivation matches", "formula")
    for eid in ("HINGE:MAIN:GAMA1", "RIGID1:MAIN:ALPHA1"):
        e = got[eid]
        assert (e.status, e.cls, e.evidence) == ("differs", "undecidable", "unexpected value")
    # the rest as in the audit's own run: the same formulas in the other programs agree
    assert (got["ELASTIC:MAIN:AA"].status, got["RIGID2:MAIN:ALPHA1"].status) == ("agrees", "agrees")
    assert got["HINGE:MAIN:GAMA"].status == "agrees" and got["RIGID:MAIN:AA"].status == "agrees"
