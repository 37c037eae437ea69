"""The printed forms: every coefficient and formula the thesis and its programs use, transcribed
with its location, as text exactly as printed (OCR text of the thesis, markup removed).

``Printed(location, item, text)``; ``location`` is ``"eq 4.54"`` for an equation of the text,
``"PONTOON:329"`` for a line of the GW-BASIC listing (appendix G), ``"HINGE:COND"`` (program,
subroutine) or ``"HINGE:MAIN"`` for the Fortran listings (appendices A-E).
"""
from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Printed:
    """One printed form: where it is, what it is, and its text as printed."""

    location: str
    item: str
    text: str
    note: str = ""

    @property
    def program(self) -> str | None:
        """The program name for a listing location (``"PONTOON"``), ``None`` for the thesis text."""
        return self.location.split(":")[0] if ":" in self.location else None

    @property
    def line(self) -> int | None:
        """The BASIC line number for a ``PONTOON:<line>`` location."""
        if self.program == "PONTOON":
            return int(self.location.split(":")[1])
        return None
