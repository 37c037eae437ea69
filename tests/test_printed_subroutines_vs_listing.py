"""pontoon.formulations.printed's tables of PONTOON's subroutines 14-17 (the stiffness and force
changes when an element end locks) against the program's own statements, read from the listing
legacy/sources/PONTOON.BAS (thesis appendix G, transcribed), and subroutines 18-21 (unlocking)
as the negatives of 15, 17, 14 and 16, which is how pontoon.formulations.printed applies them.

Each statement ``K(J1 + r, j) = K(J1 + r, j) <expr>`` adds ``<expr>`` to the element's entry
(r, r + j - 4) of its 4x4 matrix (PONTOON's band storage: column 4 is the diagonal), each
``F(J1 + r) = F(J1 + r) <expr>`` to its force r; ``<expr>`` is evaluated here as GW-BASIC does it,
a decimal literal in single precision (printed.S), for unit and non-unit EI, KK, L and P
separately, and compared with ``printed.difference`` of one element.  The listing, not the table,
is the reference (the table was transcribed from it)."""
from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest

from pontoon.formulations.printed import S, difference

LISTING = Path(__file__).resolve().parents[1] / "legacy" / "sources" / "PONTOON.BAS"
STIFFNESS = re.compile(r"^K\(J1(?: \+ (\d))?, (\d)\) = K\(J1(?: \+ \d)?, \d\) (.+)$")
FORCE = re.compile(r"^F\(J1(?: \+ (\d))?\) = F\(J1(?: \+ \d)?\) (.+)$")
#: (EI, KK, L, P) probes: each coefficient alone, then all at once at lengths that are not 1
PROBES = [(1.0, 0.0, 1.0, 0.0), (0.0, 1.0, 1.0, 0.0), (0.0, 0.0, 1.0, 1.0),
          (7.0, 0.0, 1.7, 0.0), (0.0, 3.0, 0.6, 0.0), (0.0, 0.0, 2.3, 5.0), (50.0, 294.3, 0.6, 12.0)]
#: unlocking: subroutine -> the locking one whose terms it subtracts
UNLOCK = {18: 15, 19: 17, 20: 14, 21: 16}


def _subroutines() -> dict[int, list[str]]:
    """The statements (line numbers stripped) of each ``REM SUBROUTINE NO.n`` up to its RETURN."""
    out: dict[int, list[str]] = {}
    current = None
    for raw in LISTING.read_text(encoding="latin-1").splitlines():
        number, _, text = raw.partition(" ")
        head = re.match(r"REM SUBROUTINE NO\.(\d+)", text)
        if head:
            current = int(head.group(1))
            out[current] = []
        elif current is not None:
            out[current].append(text.strip())
            if text.strip() == "RETURN":
                current = None
    return out


def _basic(expr: str, EI: float, KK: float, L: float, P: float) -> float:
    """A term of the listing evaluated with single-precision decimal literals (printed.S)."""
    py = expr.replace("EI(I)", "EI").replace("KK(I)", "KK").replace("P(I)", "P").replace("^", "**")
    py = re.sub(r"(?<![\w.])(\d*\.\d+)", r"S(\1)", py)
    return eval(py, {"S": S}, {"EI": EI, "KK": KK, "L": L, "P": P})   # noqa: S307 (our listing)


def _from_listing(statements: list[str], EI: float, KK: float, L: float, P: float):
    dk, df = np.zeros((4, 4)), np.zeros(4)
    terms = 0
    for text in statements:
        k, f = STIFFNESS.match(text), FORCE.match(text)
        if k:
            r, j = int(k.group(1) or 0), int(k.group(2))
            c = r + j - 4
            value = _basic("0 " + k.group(3), EI, KK, L, P)
            dk[r, c] += value
            if r != c:
                dk[c, r] += value
            terms += 1
        elif f:
            df[int(f.group(1) or 0)] += _basic("0 " + f.group(2), EI, KK, L, P)
            terms += 1
    return dk, df, terms


SUBS = _subroutines()


@pytest.mark.parametrize("sub", [14, 15, 16, 17])
def test_locking_subroutine_equals_the_listing(sub):
    statements = SUBS[sub]
    # every statement that changes K or F is one the parser read (none skipped unread)
    changing = [s for s in statements if s.startswith(("K(", "F("))]
    for EI, KK, L, P in PROBES:
        want_k, want_f, terms = _from_listing(statements, EI, KK, L, P)
        assert terms == len(changing) and terms >= 9
        got_k, got_f = difference(sub, *(np.array([v]) for v in (EI, KK, L, P)))
        scale = max(np.abs(want_k).max(), 1e-300)
        np.testing.assert_allclose(got_k[0], want_k, rtol=0, atol=1e-12 * scale)
        np.testing.assert_allclose(got_f[0], want_f, rtol=0, atol=1e-12 * max(np.abs(want_f).max(), 1e-300))


@pytest.mark.parametrize("sub", sorted(UNLOCK))
def test_unlocking_subroutine_is_the_negative_of_its_locking_one(sub):
    for EI, KK, L, P in PROBES:
        want_k, want_f, terms = _from_listing(SUBS[sub], EI, KK, L, P)
        assert terms >= 9
        got_k, got_f = difference(UNLOCK[sub], *(np.array([v]) for v in (EI, KK, L, P)))
        np.testing.assert_allclose(-got_k[0], want_k, rtol=0, atol=1e-12 * max(np.abs(want_k).max(), 1e-300))
        np.testing.assert_allclose(-got_f[0], want_f, rtol=0, atol=1e-12 * max(np.abs(want_f).max(), 1e-300))


def test_a_wrong_listing_term_is_seen():
    """The comparison can fail: the listing's statement 326 with .0976 read as .0967."""
    statements = [s.replace(".0976", ".0967") if s.startswith("K(J1, 4)") else s for s in SUBS[14]]
    want_k, _, _ = _from_listing(statements, 0.0, 1.0, 1.0, 0.0)
    got_k, _ = difference(14, np.zeros(1), np.ones(1), np.ones(1), np.zeros(1))
    assert abs(got_k[0, 0, 0] - want_k[0, 0]) > 1e-4
