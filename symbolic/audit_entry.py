"""One audit entry: a printed form beside its derivation, with a verdict and its evidence."""
from __future__ import annotations

from dataclasses import asdict, dataclass, field

CLASSES = ("text", "code", "rounding", "ocr", "undecidable")
#: what each class means (the headline of the errata counts ``code`` only)
CLASS_MEANING = {
    "code": "an error in a program: a wrong coefficient or a wrong subroutine",
    "rounding": "a decimal that is its fraction correctly rounded to the digits printed (within "
                "half a unit of its last digit): not an error of the code, though its residue "
                "matters where PONTOON keeps it (legacy/QUIRKS.md, quirk 17)",
    "text": "a typo in the thesis text only; the programs are right",
    "ocr": "an artefact of the OCR text",
    "undecidable": "the text does not decide",
}
STATUSES = ("agrees", "differs")


@dataclass
class Entry:
    """An audited item.

    ``status`` is ``agrees`` or ``differs``; a difference has ``cls`` (the JSON ``class``): ``text``
    (a typo in the thesis text only, the programs are right), ``code`` (the program computes it
    wrong: a wrong coefficient or subroutine), ``rounding`` (a decimal that rounds its fraction
    correctly to the digits printed: not an error, though its residue can matter), ``ocr`` (an artefact of the OCR text), ``undecidable`` (the
    text does not decide it). ``kind`` says what sort of item or difference it is.
    """

    id: str
    location: str
    item: str
    printed: str
    derived: str
    status: str
    cls: str | None = None
    evidence: str = ""
    kind: str = ""
    effect: object = None
    literals: tuple[str, ...] = field(default_factory=tuple)

    def __post_init__(self) -> None:
        if self.status not in STATUSES:
            raise ValueError(f"{self.id}: status {self.status!r} is not one of {STATUSES}")
        if self.status == "differs" and self.cls not in CLASSES:
            raise ValueError(f"{self.id}: a difference needs a class in {CLASSES}, got {self.cls!r}")
        if self.status == "agrees" and self.cls is not None:
            raise ValueError(f"{self.id}: an agreeing item has no class")

    @property
    def program(self) -> str | None:
        """``PONTOON``, ``HINGE``... for a listing location, None for the thesis text."""
        head = self.location.split(":")[0]
        return head if ":" in self.location else None

    @property
    def line(self) -> int | None:
        """The BASIC line number of a PONTOON location."""
        if self.program == "PONTOON":
            return int(self.location.split(":")[1].split(".")[0])
        return None

    @property
    def equation(self) -> str | None:
        """The equation number of a thesis-text location (``"4.54"``)."""
        if self.location.startswith("eq "):
            return self.location[3:].split(" ")[0]
        return None

    def to_json(self) -> dict:
        """The JSON form: id, program or text, line and/or equation, printed, derived, class..."""
        d = {"id": self.id}
        if self.program:
            d["program"] = self.program
            if self.line is not None:
                d["line"] = self.line
            else:
                d["routine"] = self.location.split(":", 1)[1]
        else:
            d["text"] = self.location
            if self.equation:
                d["equation"] = self.equation
        d.update({"item": self.item, "printed": self.printed, "derived": self.derived,
                  "status": self.status, "class": self.cls, "kind": self.kind,
                  "evidence": self.evidence})
        if self.cls in ("code", "rounding"):
            d["effect"] = self.effect if self.effect is not None else "not yet measured"
        return d


__all__ = ["Entry", "CLASSES", "CLASS_MEANING", "STATUSES", "asdict"]
