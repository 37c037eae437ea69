"""The audit's ALPHA1 entries (symbolic/audit_fortran.py, eq 3.35: a rigid joint's constraint
theta_i = ALPHA1 + theta_ip1) against the Fortran listings themselves (legacy/sources): the
derived text names the value the program's first ``ALPHA1=`` statement sets (0: rigid; EP: locked
at its stop), and says the value is never used exactly when no ``CALL COND`` of the program takes
ALPHA1.  Seed 8117's survivor audit_fortran.py:111 (``rhs == "0"`` -> ``!=``: the two texts
swapped) fails it."""
from __future__ import annotations

import re
from pathlib import Path

import pytest

from symbolic.audit_fortran import fortran_entries

SOURCES = Path(__file__).resolve().parents[1] / "legacy" / "sources"


def _listing(program: str) -> list[str]:
    return [ln for ln in (SOURCES / f"{program}.f").read_text().splitlines()
            if ln[:1] not in ("C", "c", "*")]


@pytest.mark.parametrize("program", ["HINGE", "RIGID", "RIGID1", "RIGID2"])
def test_alpha1_s_derived_text_names_the_listing_s_value_and_whether_cond_uses_it(program):
    entry = {e.id: e for e in fortran_entries()}[f"{program}:MAIN:ALPHA1"]
    lines = _listing(program)
    first = next(ln.split("=", 1)[1].strip() for ln in lines if ln.strip().startswith("ALPHA1="))
    used = any(re.search(r"CALL\s+COND\s*\(.*\bALPHA1\b", ln) for ln in lines)
    assert entry.printed == f"ALPHA1={first}"
    if first == "0":
        assert entry.derived == "0 (rigid, eq 3.35)"
    else:
        assert first == "EP"
        assert entry.derived.startswith("EP: theta_i - theta_ip1 = EP, the joint locked at its stop")
    assert ("never used" in entry.derived) == (not used)
    assert entry.status == "agrees"
