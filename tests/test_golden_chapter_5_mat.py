"""golden/chapter_5_mat.py against the thesis text: every transcribed phrase on the line it cites,
and the values parsed from it."""
from __future__ import annotations

import os
import re
from pathlib import Path

import pytest

from golden import chapter_5_mat as g5

ROOT = Path(__file__).resolve().parents[1]
THESIS = ROOT.parent / "shared" / "seed" / "articulations-in-floating-arrays.txt"


@pytest.fixture(scope="module")
def lines() -> list[str]:
    if not THESIS.exists():
        if os.environ.get("CI"):
            pytest.fail(f"{THESIS} is missing (CI is set: the thesis must sit beside the clone)")
        pytest.skip(f"{THESIS} is missing: clone beside ../shared to check the transcription")
    return THESIS.read_text(encoding="utf-8").splitlines()


def test_every_phrase_is_on_its_line(lines):
    for f in g5.FACTS:
        assert f.text in lines[f.line - 1], f
    for c in g5.CASES:
        assert c.list_text == lines[c.list_line - 1].strip(), c
        assert c.caption_text == lines[c.caption_line - 1].strip(), c
    for text, line in (g5.NEAREST_MOVE_MOST, g5.ABAQUS_COMPARED):
        assert text in lines[line - 1]


def test_values_are_those_of_the_phrases():
    words = {"fifteen": 15, "three": 3, "five": 5, "15": 15}
    f = g5.facts()
    assert f["pontoons"].value == f["rows"].value * f["columns"].value == 15
    for fact in g5.FACTS:
        assert any(w in fact.text and v == fact.value for w, v in words.items()), fact
    for c in g5.CASES:
        lo, hi = (int(v) for v in re.search(r"\((\d+) ?- ?(\d+)kg\)", c.caption_text).groups())
        assert (lo, hi) == (c.load_min, c.load_max)
        assert f"pontoon {c.pontoon} ({c.connection} connection)" in c.caption_text
    assert [c.pontoon for c in g5.cases(1)] == [c.pontoon for c in g5.cases(2)] == [6, 7, 8, 3]
    assert [c.figures[0] for c in g5.CASES] == [f"5.{k}" for k in range(34, 50, 2)]
