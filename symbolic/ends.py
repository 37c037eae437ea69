"""The four element end conditions of thesis section 4.1.4 and their numbering in PONTOON.

Numbering: ``Ends`` follows the order of the thesis sections 4.1.4.1-4.1.4.4 and 4.1.5.1-4.1.5.4
(pinned-pinned, built-in-built-in, pinned-built-in, built-in-pinned), PINNED_PINNED = 0.

PONTOON (appendix G) numbers them differently: it never stores an element code, it decides from
the states of the element's two joints, ``J(I)`` (left) and ``J(I+1)`` (right), 0 = pin, +1/-1 =
locked (``J$(J+1)`` prints "fixed (-)", "pin", "fixed (+)"), lines 65-70 and 78-83. Its element
subroutines come in the order PP, PB, BP, BB: 6 (``0-----0``), 7 (``0-----1``), 8 (``1-----0``),
9 (``1-----1``) for the element matrices and 10, 11, 12, 13 for the fixed-end forces, i.e.
subroutine = 6 + 2*left_builtin + right_builtin. ``Ends.pontoon_kb_subroutine`` gives it.
"""
from __future__ import annotations

from enum import IntEnum


class Ends(IntEnum):
    """End conditions of one element (left end i at mu = 0, right end j at mu = L)."""

    PINNED_PINNED = 0    #: thesis 4.1.4.1 / 4.1.5.1; PONTOON subroutines 6, 10 (``0-----0``)
    BUILTIN_BUILTIN = 1  #: thesis 4.1.4.2 / 4.1.5.2; PONTOON subroutines 9, 13 (``1-----1``)
    PINNED_BUILTIN = 2   #: thesis 4.1.4.3 / 4.1.5.3; PONTOON subroutines 7, 11 (``0-----1``)
    BUILTIN_PINNED = 3   #: thesis 4.1.4.4 / 4.1.5.4; PONTOON subroutines 8, 12 (``1-----0``)

    @property
    def left_builtin(self) -> bool:
        """True if the left end (joint i) is built in (its joint is locked)."""
        return self in (Ends.BUILTIN_BUILTIN, Ends.BUILTIN_PINNED)

    @property
    def right_builtin(self) -> bool:
        """True if the right end (joint j) is built in."""
        return self in (Ends.BUILTIN_BUILTIN, Ends.PINNED_BUILTIN)

    @classmethod
    def from_joints(cls, left_locked: bool, right_locked: bool) -> "Ends":
        """The element kind PONTOON uses between a left and a right joint (lines 65-70)."""
        return {(False, False): cls.PINNED_PINNED, (True, True): cls.BUILTIN_BUILTIN,
                (False, True): cls.PINNED_BUILTIN, (True, False): cls.BUILTIN_PINNED}[
                    (bool(left_locked), bool(right_locked))]

    @property
    def pontoon_kb_subroutine(self) -> int:
        """PONTOON subroutine that builds this element's matrix KB (6-9); fixed-end forces are +4."""
        return 6 + 2 * int(self.left_builtin) + int(self.right_builtin)

    @property
    def pontoon_code(self) -> int:
        """PONTOON's order as a number, 2*left_builtin + right_builtin (PP 0, PB 1, BP 2, BB 3);
        ``pontoon.formulations.elements.Ends`` numbers its members this way."""
        return 2 * int(self.left_builtin) + int(self.right_builtin)

    @property
    def thesis_section(self) -> str:
        """Section of chapter 4 that derives this element's matrices."""
        return f"4.1.5.{int(self) + 1}"

    @property
    def label(self) -> str:
        """PONTOON's picture of the element: 0 = pinned end, 1 = built-in end."""
        return f"{int(self.left_builtin)}-----{int(self.right_builtin)}"
