"""The audit (symbolic/audit*.py): PONTOON's coefficients against the derivation, the chapter 3
algebra, the output files, and the measured effect of the code errata on the legacy port."""
from __future__ import annotations

import json
import random
import re

import pytest
import sympy as sp

from symbolic import audit, constraints as C, hydrostatics as H
from symbolic.elements import Ends, element_matrices
from symbolic.pontoon_code import TRANSITIONS, increment

WRONG_LINES = {329, 435, 377, 416, 382, 421}


@pytest.fixture(scope="module")
def items():
    return audit.build(measure_effects=False)


def test_every_pontoon_decimal_is_a_rounded_fraction_except_three_add_subtract_pairs(items):
    pont = [e for e in items if e.program == "PONTOON" and e.cls in ("code", "rounding")]
    wrong = {e.line for e in pont if e.kind == "wrong coefficient"}
    rounded = {e.line for e in pont if e.kind == "rounded decimal"}
    assert wrong == WRONG_LINES
    assert len(rounded) == 26
    # the exact fractions of the rounded ones, checked against the element matrices themselves
    S = {e: element_matrices(e)(1.0, 0.0, 1.0)[0] for e in Ends}
    assert abs(S[Ends.PINNED_BUILTIN][0, 0] - S[Ends.PINNED_PINNED][0, 0] + 0.0976) < 5e-5
    assert abs(S[Ends.BUILTIN_PINNED][0, 0] - S[Ends.PINNED_PINNED][0, 0] - 0.1524) < 5e-5
    assert abs(S[Ends.PINNED_BUILTIN][2, 2] - S[Ends.PINNED_PINNED][2, 2] - 0.01524) > 0.1


def test_member_matrices_and_fixed_end_terms_of_subroutines_6_to_13_are_exact(items):
    for e in items:
        if e.program == "PONTOON" and e.line is not None and 237 <= e.line <= 317:
            assert e.status == "agrees", e.id


def test_unlock_subroutines_subtract_exactly_what_the_lock_subroutines_add():
    for lock, unlock in ((14, 20), (15, 18), (16, 21), (17, 19)):
        assert TRANSITIONS[lock] == TRANSITIONS[unlock][::-1]
        k1, f1, _ = increment(lock)
        k2, f2, _ = increment(unlock)
        assert (k1 + k2).applyfunc(sp.expand) == sp.zeros(4, 4)
        assert (f1 + f2).applyfunc(sp.expand) == sp.zeros(4, 1)


def test_printed_lock_paths_to_built_in_built_in_disagree_by_the_wrong_coefficients():
    """Through 0-----1 (subroutines 14, 17) or 1-----0 (16, 15): the (y_j, y_j) entry differs by
    the K*L coefficients .01524 - .1143 against -.0976 + .1357; derived both give 4/105."""
    via_pb = increment(14)[0] + increment(17)[0]
    via_bp = increment(16)[0] + increment(15)[0]
    K, L = sp.Symbol("K", positive=True), sp.Symbol("L", positive=True)
    R = sp.Rational
    assert sp.expand(via_pb[2, 2] - via_bp[2, 2]) == \
        (R("0.01524") - R("0.1143") - (-R("0.0976") + R("0.1357"))) * K * L
    assert abs(float(-R("0.0976") + R("0.1357")) - 4 / 105) < 1e-4


@pytest.mark.parametrize("seed", [3, 4])
def test_constraint_insertion_gives_the_solution_of_plain_elimination(seed):
    rnd = random.Random(seed)
    n, i = 5, 1
    M = sp.Matrix(n, n, lambda r, c: sp.Rational(rnd.randint(-5, 5), rnd.randint(1, 3)))
    Kx = M.T * M + sp.eye(n)
    pv = sp.Matrix([sp.Rational(rnd.randint(-9, 9)) for _ in range(n)])
    a, b, g, s = (sp.Rational(rnd.randint(-7, 7), rnd.randint(1, 3)) for _ in range(4))
    A, rhs = C.thesis_insert(Kx, pv, i, a, b, g, s)
    x = A.LUsolve(rhs)
    Kc, pc, T, t0 = C.eliminate(Kx, pv, i, a, b, g, s)
    assert x == T * Kc.LUsolve(pc) + t0
    # and it is the constrained minimum: the constraint holds, the Lagrange conditions hold
    assert x[i] == a + b * x[i + 1] + g * x[i + 2] + s * x[i + 3]
    r = Kx * x - pv
    lam = -r[i]
    grad_c = sp.zeros(n, 1)
    grad_c[i], grad_c[i + 1], grad_c[i + 2], grad_c[i + 3] = 1, -b, -g, -s
    assert r + lam * grad_c == sp.zeros(n, 1)


@pytest.mark.parametrize("n,i", [(5, 0), (6, 1), (7, 3)])
def test_constraint_insertion_is_elimination_symbolically(n, i):
    assert C.equivalence_identity(n, i)


def test_fortran_cond_is_the_thesis_procedure_for_alpha_zero():
    Kx = sp.Matrix(5, 5, lambda r, c: sp.Symbol(f"k{min(r, c)}{max(r, c)}"))
    pv = sp.Matrix(5, 1, lambda r, c: sp.Symbol(f"p{r}"))
    be, ga, ps = sp.symbols("be ga ps")
    A1, b1 = C.thesis_insert(Kx, pv, 1, 0, be, ga, ps)
    A2, b2 = C.fortran_cond(Kx, pv, 1, 0, be, ga, ps)
    assert (A1 - A2).applyfunc(sp.expand) == sp.zeros(5, 5)
    assert (b1 - b2).applyfunc(sp.expand) == sp.zeros(5, 1)


def test_modified_matrix_3_33_for_three_pontoons_as_printed():
    A, _ = C.modified_matrix("3.33")
    Ah, Bh = sp.Symbol("A"), sp.Symbol("B")
    be, ga, ps = C.BETA, C.GAMMA, C.PSI
    printed = sp.Matrix([[-Ah, be*Ah, 0, ga*be*Ah + ps*Ah, ga**2*Ah, ga*ps*Ah],
                         [be*Ah, Bh, 0, 0, 0, 0], [0, 0, -Ah, be*Ah, ga*Ah, ps*Ah],
                         [ga*be*Ah + ps*Ah, 0, be*Ah, Bh, 0, 0], [ga**2*Ah, 0, ga*Ah, 0, Ah, 0],
                         [ga*ps*Ah, 0, ps*Ah, 0, 0, Bh]])
    assert (A - printed).applyfunc(sp.expand) == sp.zeros(6, 6)


def test_a_modified_matrix_of_no_printed_equation_is_refused_by_name():
    with pytest.raises(ValueError, match=r"^eq must be one of 3.27, 3.28, 3.33, 3.39, 3.39-3, "
                                         r"got '3.29'$"):
        C.modified_matrix("3.29")


def test_hydrostatic_pitch_stiffness_from_first_principles_is_eq_3_4():
    gm = H.d / 2 + H.L**2 / (12 * H.d) - H.D / 2          # eq 3.5 as printed
    assert sp.simplify(H.pitch_stiffness() - H.rho * H.g * H.L * H.b * H.d * gm) == 0
    # Table 1: 0.6 x 0.28 x 0.2 m, draft 0.03 m, fresh water, kgf units (g = 1)
    v = {H.rho: 1000, H.g: 1, H.L: sp.Rational(6, 10), H.b: sp.Rational(28, 100),
         H.D: sp.Rational(2, 10), H.d: sp.Rational(3, 100)}
    assert H.heave_stiffness().subs(v) == 168                 # kgf/m
    # by hand: GM_l = 0.015 + 0.36/0.36 - 0.1 = 0.915 m, B = 5.04 kg * 0.915 m = 4.6116 kgf m
    assert H.pitch_stiffness().subs(v) == sp.Rational("4.6116")


def test_every_difference_has_a_class_and_evidence(items):
    for e in items:
        d = e.to_json()
        for key in ("id", "printed", "derived", "class", "evidence", "status"):
            assert key in d
        assert ("program" in d) != ("text" in d)
        if e.status == "differs":
            assert d["class"] in ("text", "code", "rounding", "ocr", "undecidable") and e.evidence
            if d["class"] in ("code", "rounding"):
                assert "effect" in d
    assert len({e.id for e in items}) == len(items)


def test_pontoon_audit_writes_json_and_markdown_whole(tmp_path, capsys):
    from pontoon.cli import main
    j, m = tmp_path / "e.json", tmp_path / "e.md"
    assert main(["audit", "--no-effect", "--json", str(j), "--md", str(m)]) == 0
    doc = json.loads(j.read_text())
    assert {e["line"] for e in doc["errata"] if e.get("program") == "PONTOON"
            and e["kind"] == "wrong coefficient"} == WRONG_LINES
    assert "| PONTOON:329 |" in m.read_text()
    assert "PONTOON:329" in capsys.readouterr().out
    bad = tmp_path / "missing" / "e.json"
    assert main(["audit", "--no-effect", "--json", str(bad)]) == 2
    assert not bad.exists() and not bad.parent.exists()
    good = tmp_path / "only.json"          # a bad --md target: nothing is written at all
    assert main(["audit", "--no-effect", "--json", str(good), "--md", str(bad)]) == 2
    assert not good.exists()
    assert [p.name for p in tmp_path.iterdir()] and not any(p.name.endswith(".tmp")
                                                            for p in tmp_path.iterdir())


def test_checked_in_errata_list_every_erratum(items):
    """docs/errata.md is generated by `pontoon audit --md docs/errata.md`: it must be current."""
    from pathlib import Path
    md = (Path(__file__).resolve().parents[1] / "docs" / "errata.md").read_text()
    for e in items:
        if e.status == "differs":
            assert f"| {e.id} |" in md, f"{e.id} missing from docs/errata.md: regenerate it"


def test_three_rigidly_connected_pontoons_move_as_one_raft():
    """'3.39-3' (hinges, then rigid joints, by the thesis procedure) against a rigid raft:
    z(x) = z_c + theta x with x = -2a, 0, 2a; heave and pitch equilibrium of the whole raft."""
    A, b = C.modified_matrix("3.39-3")
    a = sp.Rational(61, 200)                                # (L + L1)/2 for Table 1
    vals = {sp.Symbol("A"): 168, sp.Symbol("B"): sp.Rational(23058, 5000), C.ALPHA: 0,
            C.BETA: -a, C.GAMMA: 1, C.PSI: -a, C.ALPHA1: 0, C.BETA1: 0, C.GAMMA1: 1}
    loads = {sp.Symbol("F1"): 3, sp.Symbol("F2"): 0, sp.Symbol("F3"): 12, sp.Symbol("M1"): 1,
             sp.Symbol("M2"): 0, sp.Symbol("M3"): -2}
    x = A.subs(vals).LUsolve(b.subs(vals).subs(loads))
    z, th = [x[0], x[2], x[4]], [x[1], x[3], x[5]]
    assert th[0] == th[1] == th[2]
    zc, t = sp.symbols("zc t")
    xs = [-2 * a, 0, 2 * a]
    Av, Bv = vals[sp.Symbol("A")], vals[sp.Symbol("B")]
    F, M = [3, 0, 12], [1, 0, -2]
    raft = sp.solve([sum(Av * (zc + xi * t) for xi in xs) - sum(F),
                     sum(Av * xi * (zc + xi * t) + Bv * t for xi in xs)
                     - sum(f * xi + m for f, xi, m in zip(F, xs, M))], [zc, t])
    assert th[0] == raft[t]
    assert z == [raft[zc] + xi * raft[t] for xi in xs]


def _source_decimals() -> dict[int, str]:
    """PONTOON.BAS lines of subroutines 14-21 (lines 319-455) with a decimal foundation term,
    read from the transcribed source, not from the audit: line -> the decimal."""
    from legacy import oracle

    out = {}
    for text in (oracle.SOURCES / "PONTOON.BAS").read_text(encoding="latin-1").splitlines():
        m = re.match(r"(\d+) K\(.*[-+] (\.\d+) \* KK\(I\)", text)
        if m and 319 <= int(m.group(1)) <= 455:
            out[int(m.group(1))] = m.group(2)
    return out


def test_rounding_and_code_counts_against_an_independent_count(items):
    """The headline's counts, recounted from the source text and the numeric element matrices:
    a 4-digit decimal within half a unit of its last digit of an entry of a difference of two
    element matrices (K = L = 1, EI = 0) is a rounding; every other decimal line is an error of
    the code, and so is line 486 (the continuous beam's fixed-end terms)."""
    import itertools

    import numpy as np

    S = {e: np.array(element_matrices(e)(1.0, 0.0, 1.0)[0], dtype=float) for e in Ends}
    entries = {abs(v) for a, b in itertools.permutations(Ends, 2) for v in (S[a] - S[b]).ravel()}
    decimals = _source_decimals()
    assert len(decimals) == 32
    rounded = {line for line, d in decimals.items()
               if len(d) == 5 and min(abs(float(d) - v) for v in entries) <= 5e-5}
    wrong = set(decimals) - rounded
    assert wrong == WRONG_LINES
    pont = {e.line: e.cls for e in items if e.program == "PONTOON" and e.status == "differs"
            and e.cls in ("code", "rounding")}
    assert {line for line, c in pont.items() if c == "rounding"} == rounded
    assert {line for line, c in pont.items() if c == "code"} == wrong | {486}
    c = audit.counts(items)
    assert (c["code"], c["rounding"]) == (len(wrong) + 1, len(rounded)) == (7, 26)
    assert "7 are errors in the code" in audit.headline(c)


# -- docs/errata.md is current --------------------------------------------------------------------
# docs/errata.md is the audit's output as checked in (``pontoon audit --md docs/errata.md``, with
# the effects measured): every cell the audit computes without measuring must be what the audit
# computes now.  A currency check (regression data, like the generated symbolic/element_code.py):
# it makes the suite notice an audit change that alters a verdict's text (a derived form, a kind,
# an evidence sentence, a headline count, a side-by-side decimal) without changing which items
# differ, which test_checks_survivors.py checks.  When it fails on purpose, regenerate the file.

def _md_cells(row: str) -> list[str]:
    inner = row.strip()[2:-2]
    out, cur, i = [], "", 0
    while i < len(inner):                       # split on " | " but not on an escaped "\|"
        if inner.startswith(" | ", i) and not inner[:i].endswith("\\"):
            out.append(cur)
            cur, i = "", i + 3
            continue
        cur += inner[i]
        i += 1
    return out + [cur]


@pytest.fixture(scope="module")
def md() -> str:
    from pathlib import Path
    return (Path(__file__).resolve().parents[1] / "docs" / "errata.md").read_text(encoding="utf-8")


def _md_table(md: str, head: str) -> list[list[str]]:
    lines = md.splitlines()
    rows = []
    for n, ln in enumerate(lines):
        if ln == head:
            for r in lines[n + 2:]:
                if not r.startswith("| "):
                    break
                rows.append(_md_cells(r))
    return rows


def test_the_headline_counts_are_the_audit_s(md, items):
    assert audit.headline(audit.counts(items)) in md.splitlines()


def test_every_erratum_row_is_the_audit_s_entry(md, items):
    rows = {r[0]: r for r in _md_table(md, "| id | location | printed | derived | class | kind | "
                                         "evidence | effect |")}
    differs = [e for e in items if e.status == "differs"]
    assert set(rows) == {e.id for e in differs}
    for e in differs:
        want = [audit._md_cell(x) for x in (e.id, e.location, e.printed, e.derived, e.cls, e.kind)]
        assert rows[e.id][:6] == want, e.id
        # measured, the evidence gains sentences on Appendix H after its own (audit._attach)
        own = audit._md_cell(e.evidence)
        assert rows[e.id][6] == own or rows[e.id][6].startswith(own.rstrip(".") + ". "), e.id


def test_every_agreeing_item_is_listed_as_the_audit_has_it(md, items):
    rows = _md_table(md, "| id | location | item |")
    want = [[audit._md_cell(x) for x in (e.id, e.location, e.item)] for e in items
            if e.status == "agrees"]
    assert rows == want


def test_the_side_by_side_decimals_are_the_audit_s(md):
    rows = _md_table(md, "| line | entry | printed | exact | exact decimal | verdict |")
    want = [[str(r[k]) for k in ("line", "target", "printed", "exact", "exact_decimal", "verdict")]
            for r in audit.side_by_side()]
    assert rows == want and len(rows) >= 32
