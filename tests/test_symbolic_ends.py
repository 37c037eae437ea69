"""symbolic.ends.Ends and the subroutine tables of symbolic.pontoon_code, read back against the
listing's own pictures (appendix G: each element subroutine opens with a REM line drawing the
element, 0 = pinned end, 1 = built-in end, ``0-----0 ----> 0-----1`` for a transition) and against
the thesis's section titles (4.1.5.1-4.1.5.4)."""
from __future__ import annotations

import re
from pathlib import Path

import pytest

from symbolic.ends import Ends
from symbolic.pontoon_code import KB_SUBROUTINE, TRANSITION_SUBROUTINE, TRANSITIONS
from symbolic.printed.pontoon import subroutine_of

ROOT = Path(__file__).resolve().parents[1]
BAS = ROOT / "legacy" / "sources" / "PONTOON.BAS"
THESIS = ROOT.parent / "shared" / "seed" / "articulations-in-floating-arrays.txt"


def _pictures() -> dict[int, list[str]]:
    """subroutine -> the element pictures of its REM line, as the listing prints them."""
    out = {}
    for raw in BAS.read_text(encoding="latin-1").splitlines():
        m = re.match(r"^(\d+) '\s+([01]-----[01](?:\s+-+>\s+[01]-----[01])?)\s*$", raw)
        if m:
            out[subroutine_of(int(m.group(1)))] = re.findall(r"[01]-----[01]", m.group(2))
    return out


def test_each_element_kind_draws_itself_as_the_listing_draws_its_kb_subroutine():
    pics = _pictures()
    for ends, sub in KB_SUBROUTINE.items():
        assert pics[sub] == [ends.label], (sub, ends)
    assert [e.label for e in (Ends.PINNED_PINNED, Ends.PINNED_BUILTIN, Ends.BUILTIN_PINNED,
                              Ends.BUILTIN_BUILTIN)] == ["0-----0", "0-----1", "1-----0", "1-----1"]


def test_each_transition_subroutine_is_the_change_its_rem_line_draws():
    pics = _pictures()
    drawn = {sub: p for sub, p in pics.items() if len(p) == 2}
    assert set(drawn) == set(range(14, 22))
    for sub, (before, after) in TRANSITIONS.items():
        if before is None:
            continue
        assert drawn[sub] == [before.label, after.label], sub
        assert TRANSITION_SUBROUTINE[(before, after)] == sub


def test_pontoon_numbers_the_element_kinds_2_left_plus_right():
    """The docstring's order: PP 0, PB 1, BP 2, BB 3, as pontoon.formulations.elements.Ends."""
    from pontoon.formulations import elements
    want = {Ends.PINNED_PINNED: 0, Ends.PINNED_BUILTIN: 1, Ends.BUILTIN_PINNED: 2,
            Ends.BUILTIN_BUILTIN: 3}
    for e, code in want.items():
        assert e.pontoon_code == code
        assert int(elements.Ends[e.name.replace("BUILTIN", "FIXED")]) == code
        assert e.pontoon_kb_subroutine == 6 + code


def test_each_kind_s_thesis_section_is_the_one_titled_with_its_ends():
    if not THESIS.exists():
        pytest.skip("thesis text not beside the worktree")
    titles = {m.group(1): m.group(2) for m in re.finditer(
        r"^#### (4\.1\.5\.\d) Potential energy for element with (.*)$",
        THESIS.read_text(encoding="utf-8"), re.M)}
    words = {Ends.PINNED_PINNED: "both ends pinned", Ends.BUILTIN_BUILTIN: "both ends built-in",
             Ends.PINNED_BUILTIN: "one end pinned and one end built-in",
             Ends.BUILTIN_PINNED: "one end built-in and the other end pinned"}
    for e, w in words.items():
        assert titles[e.thesis_section] == w
