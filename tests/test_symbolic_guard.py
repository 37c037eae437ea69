"""The symfem-style guard: every formula or coefficient the programs use has an audit entry.

The list of audited items (symbolic.audit) is compared with what a scan of the sources finds:
legacy/sources/PONTOON.BAS (the transcribed appendix G) when it exists, else appendix G's lines
of the thesis text, and the Fortran sources legacy/sources/*.f. A formula line is a statement
that assigns one of the model's quantities (stiffness, loads, end forces, joint angles, lengths,
rigidities, hydrostatic and constraint coefficients); every decimal literal anywhere is either in
an audited line or in an exempt line listed below with its reason.
"""
from __future__ import annotations

import os
import re
from pathlib import Path

import pytest

from symbolic import audit
from symbolic.printed.pontoon import LINES

ROOT = Path(__file__).resolve().parents[1]
BAS = ROOT / "legacy" / "sources" / "PONTOON.BAS"
THESIS = ROOT.parent / "shared" / "seed" / "articulations-in-floating-arrays.txt"

#: statements assigning one of these are formulas (PONTOON names)
FORMULA = re.compile(r"^(K|KB|F|T1|T2|M1|M2|TT|EI|Y|RT|TL|ML|TR|MR|T|P1|P2|LL|L2|L)\s*(\(|=)")
#: lines whose numbers are not formula coefficients, with the reason
EXEMPT = {
    **{n: "input flags and file reading (lines 6-23)" for n in range(6, 24) if n not in (14, 15, 16)},
    **{n: "report printing (subroutine 1, lines 96-108)" for n in range(96, 109)},
    **{n: "banded Cholesky (subroutine 2): '.5' turns a dof number into its joint number, "
          "I/2 + .5; the solve is checked against pcbasic by the legacy port and against an exact "
          "solve by the effect of PONTOON:60" for n in range(109, 171)},
}


def _source_lines() -> dict[int, str]:
    if BAS.exists():
        text = BAS.read_text(encoding="latin-1")
    elif THESIS.exists():
        text = "\n".join(THESIS.read_text(encoding="utf-8").splitlines()[4327:4966])
    else:
        if os.environ.get("CI"):
            pytest.fail(f"neither {BAS} nor {THESIS} exists")
        pytest.skip("no PONTOON source to scan")
    out = {}
    for raw in text.splitlines():
        s = raw.replace("\\quad", " ").strip().strip("$").strip()
        m = re.match(r"^(\d+)\s+(.*)$", s)
        if m and int(m.group(1)) <= 488:
            out.setdefault(int(m.group(1)), m.group(2).strip().strip("$"))
    return out


def _formula_statements(body: str) -> list[str]:
    out = []
    for part in re.split(r":(?=(?:[^\"]*\"[^\"]*\")*[^\"]*$)", body):
        part = re.sub(r"^\s*(IF .*? THEN|ELSE|FOR .*? TO [^:]*)\s*", "", part.strip())
        for q in re.split(r"\bTHEN\b|\bELSE\b", part):
            q = q.strip()
            if FORMULA.match(q) and "=" in q:
                out.append(q)
    return out


def _decimals(s: str) -> list[str]:
    return re.findall(r"(?<![\w.])(\d*\.\d+)(?![\w.])", s)


@pytest.fixture(scope="module")
def items():
    return audit.build(measure_effects=False)


def test_every_pontoon_formula_line_has_an_audit_entry(items):
    covered = {e.line for e in items if e.program == "PONTOON"}
    src = _source_lines()
    missing = [(n, body) for n, body in sorted(src.items())
               if n not in EXEMPT and _formula_statements(body) and n not in covered]
    assert not missing, f"formula lines of PONTOON without an audit entry: {missing}"


def test_every_decimal_coefficient_of_pontoon_is_audited_or_exempt(items):
    covered = {e.line for e in items if e.program == "PONTOON"}
    src = _source_lines()
    missing = [(n, _decimals(b)) for n, b in sorted(src.items())
               if _decimals(b) and n not in covered and n not in EXEMPT]
    assert not missing, f"decimal literals of PONTOON outside any audit entry: {missing}"


def test_audited_pontoon_text_is_the_source_text(items):
    """Each audited line carries the literals the source has (catches a transcription drift)."""
    src = _source_lines()
    printed = {n: t for n, _, t in LINES}
    for n, t in printed.items():
        if n in src:
            assert sorted(_decimals(t)) == sorted(_decimals(src[n])), n


def test_every_pontoon_coefficient_line_of_subroutines_5_to_22_is_judged(items):
    judged = {e.line for e in items if e.program == "PONTOON" and e.kind in
              ("exact", "rounded decimal", "wrong coefficient")}
    src = _source_lines()
    for n, body in src.items():
        if 223 <= n <= 471 and re.match(r"^(K|KB|F)\(", body) and \
                re.search(r"EI\(I\)|KK\(I\)|P\(I\)", body):
            assert n in judged, n


FORTRAN_FORMULA = re.compile(r"^(AA|BB|EP|ALPHA1?|BETA1?|GAMA1?|PSI1?|C1|C2|DTE\(I\)|DIS1\(I\)|"
                             r"DIS2\(I\)|AG\(2\*I(\+2)?,2\*I(\+2)?\))=")


@pytest.mark.parametrize("program", ["HINGE", "ELASTIC", "RIGID", "RIGID1", "RIGID2"])
def test_every_fortran_formula_has_an_audit_entry(items, program):
    path = ROOT / "legacy" / "sources" / f"{program}.f"
    if not path.exists():
        if os.environ.get("CI"):
            pytest.fail(f"{path} is missing")
        pytest.skip(f"{path} not transcribed")
    mine = [e for e in items if e.program == program]
    texts = {e.printed.replace(" ", "") for e in mine}
    for raw in path.read_text().splitlines():
        if raw[:1] in "Cc*" or len(raw) < 7:
            continue
        stmt = raw[6:].strip().replace(" ", "")
        if FORTRAN_FORMULA.match(stmt) and not stmt.startswith("AG("):
            assert any(stmt == t or stmt in t for t in texts), f"{program}: {stmt} not audited"
    if "SUBROUTINE COND" in path.read_text():
        assert any(e.location == f"{program}:COND" for e in mine)


@pytest.mark.parametrize("program", ["HINGE", "ELASTIC", "RIGID", "RIGID1", "RIGID2"])
def test_printed_fortran_table_is_the_transcribed_source(program):
    """symbolic/printed/fortran.py holds exactly the formula statements and COND of each .f."""
    from symbolic.printed.fortran import STATEMENTS
    path = ROOT / "legacy" / "sources" / f"{program}.f"
    if not path.exists():
        if os.environ.get("CI"):
            pytest.fail(f"{path} is missing")
        pytest.skip(f"{path} not transcribed")
    found, in_cond = [], False
    for raw in path.read_text().splitlines():
        if raw[:1] in "Cc*" or len(raw) < 7:
            continue
        st = raw[6:].strip()
        n = st.replace(" ", "")
        if n.startswith("SUBROUTINECOND"):
            in_cond = True
        if FORTRAN_FORMULA.match(n) or (in_cond):
            found.append(st)
        if in_cond and n == "END":
            in_cond = False
    table = [st for p, _, st, _ in STATEMENTS if p == program]
    assert found == table


def test_audited_dispatch_lines_are_the_source_lines():
    from symbolic.audit_pontoon import DISPATCH
    src = _source_lines()
    for line, (_, target) in DISPATCH.items():
        assert re.search(rf"GOSUB\s+{target}\b", src[line]), (line, src[line])
    # and every GOSUB into subroutines 6-21 from the main loop or subroutine 4 is audited
    for n, body in src.items():
        for t in re.findall(r"GOSUB\s+(\d+)", body):
            if 234 <= int(t) <= 452 and (60 < n < 96 or 211 <= n <= 222):
                assert n in DISPATCH, (n, body)
