"""Tables 1-4 of the thesis: the parameters of one pontoon (golden data, golden/tables.txt).

Table 1 (section 3.3, thesis lines 685-692) is the experimental pontoon the Fortran programs of
appendices A-E were run with; Table 2 (section 4.1.10.1, lines 1435-1443) the same pontoon in the
PONTOON example; Table 3 (section 4.1.10.2, lines 1469-1477) the full-size pontoon of Appendix H's
example (a pontoon unit is four of them side by side: 12 m x 12 m); Table 4 (section 5.1.1,
lines 1499-1507) the 1:100 plywood models of the experiments.  Tables 1, 2 and 4 print the same
numbers.  Units as printed: m, kg (mass), rad and degrees for the hinged-rigid angle.
Golden values come only from the thesis text.
"""
from __future__ import annotations

from dataclasses import dataclass
from decimal import Decimal
from importlib import resources

KEYS = ("length", "width", "height", "draft", "mass", "lock_angle_rad", "lock_angle_deg")
UNITS = {"length": "m", "width": "m", "height": "m", "draft": "m", "mass": "kg",
         "lock_angle_rad": "rad", "lock_angle_deg": "deg"}
TABLES = (1, 2, 3, 4)


@dataclass(frozen=True)
class TableRow:
    """One printed value: table number, key, the printed cell ``text``, parsed ``value`` (as
    printed, in ``unit``), thesis ``line`` of the row and ``caption_line`` of "Table n"."""

    table: int
    key: str
    text: str
    value: Decimal
    unit: str
    line: int
    caption_line: int


def rows() -> list[TableRow]:
    """Every row of Tables 1-4 in printed order (from golden/tables.txt)."""
    text = resources.files("golden").joinpath("tables.txt").read_text(encoding="utf-8")
    out = []
    for ln in text.splitlines():
        if not ln.strip() or ln.startswith("#"):
            continue
        table, caption_line, line, key, cell, value, unit = ln.split("\t")
        if key not in KEYS or UNITS[key] != unit:
            raise ValueError(f"golden/tables.txt: key {key!r} with unit {unit!r} is not one of "
                             f"{UNITS}")
        out.append(TableRow(int(table), key, cell, Decimal(value), unit, int(line),
                            int(caption_line)))
    return out


def table(n: int) -> dict[str, TableRow]:
    """Table ``n`` (1-4) as {key: TableRow}."""
    if n not in TABLES:
        raise ValueError(f"table {n!r}: the thesis's pontoon tables are {TABLES}")
    return {r.key: r for r in rows() if r.table == n}


def pontoon(n: int) -> dict[str, Decimal]:
    """Table ``n`` as plain values: length, width, height, draft (m), mass (kg),
    lock_angle_rad (rad) and lock_angle_deg (degrees), exactly as printed."""
    return {k: r.value for k, r in table(n).items()}
