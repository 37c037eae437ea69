"""Chapter 5's mat experiments (section 5.2.2, figures 5.33-5.49) and figure 6.10: what the text prints.

The 3 x 5 mat of Table 4 pontoons, test series 1 (hinged: universal joints) and test series 2
(hinged-rigid, "the action is in both axes", Table 4's angle 0.011765 rad), each with loads on
pontoon 6, 7, 8 or 3. **The thesis prints no measured number for the mat**: the displacements
are in figures 5.34-5.49 only (images, not in the text), and figure 5.33 (the numbering) has no
caption in the text. What is printed is transcribed here, each with its phrase (an exact
substring of thesis line ``line``): the arrangement, each case's loaded pontoon, load range and
figures, and the one qualitative observation the text makes about the results (line 1595).
Golden values come only from the thesis text.
"""
from __future__ import annotations

from dataclasses import dataclass
from decimal import Decimal


@dataclass(frozen=True)
class Fact:
    """A printed number: ``key``, ``value`` in ``unit``, the printed ``text`` and its ``line``."""

    key: str
    value: Decimal
    unit: str
    text: str
    line: int


@dataclass(frozen=True)
class Case:
    """One loading of the mat: ``series`` (1 hinged, 2 hinged-rigid), ``pontoon`` loaded,
    ``load_min``..``load_max`` (kg, from the captions), the two ``figures`` (rows, columns),
    and where each is printed: ``list_text``/``list_line`` (section 5.2.2's list) and
    ``caption_text``/``caption_line`` (the rows figure's caption)."""

    series: int
    connection: str
    pontoon: int
    load_min: Decimal
    load_max: Decimal
    figures: tuple[str, str]
    list_text: str
    list_line: int
    caption_text: str
    caption_line: int


FACTS: tuple[Fact, ...] = (
    Fact("pontoons", Decimal(15), "", "consisted of a fifteen-pontoon arrangement", 1581),
    Fact("rows", Decimal(3), "", "in three rows and five columns", 1581),
    Fact("columns", Decimal(5), "", "in three rows and five columns", 1581),
    Fact("abaqus_load", Decimal(15), "kg", "ABAQUS result when 15 kg load apply on central pontoon",
         2294),
)

#: The observation section 5.2.2.1 makes of every figure (line 1595): the joints nearest the
#: load move most.
NEAREST_MOVE_MOST = ("the displacement of the joints nearest to the loading point has greater "
                     "magnitude than the displacement of the other joints", 1595)
#: Figure 6.10 (ABAQUS, hinged, central load) is compared with figures 5.38-39 (line 1672).
ABAQUS_COMPARED = ("These can be compared with the experimental results which are given in "
                   "figure 5.38-39", 1672)


def _case(series, pontoon, lo, hi, figs, list_line, caption_range, caption_line):
    conn = "hinged" if series == 1 else "hinged-rigid"
    return Case(series, conn, pontoon, Decimal(lo), Decimal(hi), figs,
                f"- Load applied to pontoon {pontoon}, figures {figs[0]} & {figs[1]}", list_line,
                f"Figure {figs[0]} Displacement of different rows when load ({caption_range}) "
                f"applied on pontoon {pontoon} ({conn} connection)", caption_line)


CASES: tuple[Case, ...] = (
    _case(1, 6, 2, 18, ("5.34", "5.35"), 1587, "2 - 18kg", 2169),
    _case(1, 7, 2, 18, ("5.36", "5.37"), 1588, "2 - 18kg", 2179),
    _case(1, 8, 2, 18, ("5.38", "5.39"), 1590, "2 - 18kg", 2189),
    _case(1, 3, 2, 18, ("5.40", "5.41"), 1591, "2 - 18kg", 2199),
    _case(2, 6, 2, 20, ("5.42", "5.43"), 1601, "2 - 20kg", 2209),
    _case(2, 7, 2, 30, ("5.44", "5.45"), 1602, "2 - 30kg", 2219),
    _case(2, 8, 1, 30, ("5.46", "5.47"), 1603, "1 -30kg", 2229),
    _case(2, 3, 2, 30, ("5.48", "5.49"), 1604, "2 - 30kg", 2239),
)


def facts() -> dict[str, Fact]:
    """The printed numbers of the arrangement by key."""
    return {f.key: f for f in FACTS}


def cases(series: int | None = None) -> list[Case]:
    """The eight loadings of section 5.2.2 (or one series' four), in the text's order."""
    return [c for c in CASES if series is None or c.series == series]
