"""Section 4.1.10.2 of the thesis: the printed facts of the full-size example (Appendix H's case).

Thesis text lines 1463-1483: 60 pontoons of Table 3 in 4 rows and 15 columns, rigid across and
hinged-rigid along, so 15 pontoon units of 12 m x 12 m in line; two 72000 kg loads (12000 kg/m)
moved from unit 1 to unit 15; Appendix H is the step calculation with the load on unit 8.
Each :class:`Fact` keeps the printed phrase (an exact substring of thesis line ``line``) beside
its value.  Golden values come only from the thesis text.
"""
from __future__ import annotations

from dataclasses import dataclass
from decimal import Decimal


@dataclass(frozen=True)
class Fact:
    """A number printed in the text: ``key``, parsed ``value`` in ``unit``, the printed phrase
    ``text`` and its thesis ``line``."""

    key: str
    value: Decimal
    unit: str
    text: str
    line: int


FACTS: tuple[Fact, ...] = (
    Fact("total_length", Decimal("180"), "m", "total size 180m by 12m", 1465),
    Fact("total_width", Decimal("12"), "m", "total size 180m by 12m", 1465),
    Fact("pontoons", Decimal("60"), "", "consisting of 60 pontoons", 1465),
    Fact("rows", Decimal("4"), "", "4 rows, 15 columns", 1465),
    Fact("columns", Decimal("15"), "", "4 rows, 15 columns", 1465),
    Fact("units", Decimal("15"), "", "15 pontoon units in an in-line array", 1465),
    Fact("pontoons_per_unit", Decimal("4"), "", "made up of 4 single pontoons", 1465),
    Fact("unit_length", Decimal("12"), "m", "a pontoon unit is 12m by 12m", 1465),
    Fact("unit_width", Decimal("12"), "m", "a pontoon unit is 12m by 12m", 1465),
    Fact("load_count", Decimal("2"), "", "Two 72000 kg loads (12000 kg/m)", 1465),
    Fact("load_mass", Decimal("72000"), "kg", "Two 72000 kg loads (12000 kg/m)", 1465),
    Fact("load_per_length", Decimal("12000"), "kg/m", "Two 72000 kg loads (12000 kg/m)", 1465),
    Fact("appendix_h_loaded_unit", Decimal("8"), "",
         "when the load is applied on unit pontoon eight is given as an example in appendix H",
         1481),
    Fact("draft_own_weight", Decimal("0.5"), "m", "The draft of this structure is 0.5m with own "
         "weight", 1483),
    Fact("draft_loaded", Decimal("0.85"), "m", "the draft will increase up to 0.85m", 1483),
    Fact("freeboard_loaded", Decimal("1.15"), "m", "the freeboard of the structure will be 1.15m",
         1483),
)


def facts() -> dict[str, Fact]:
    """The printed facts of section 4.1.10.2 by key."""
    return {f.key: f for f in FACTS}
