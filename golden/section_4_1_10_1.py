"""Section 4.1.10.1 of the thesis: the load-factor events of the experimental-dimension example.

Thesis text lines 1429-1462: nine pontoons in line (Table 2 dimensions; hinged-rigid angle
0.011765 rad), a 15 kg load at the centre of pontoon 5.  Elements are the pontoons 1-9, joints
1-10 (joint i is the left end of element i; fig 4.5), so joints 1 and 10 are the free ends.
The text walks through seven loading steps: at the start of each step the stiffness matrices of
the elements beside the joints that changed are modified (end conditions), then the step's load
factor R (cumulative, a fraction of the 15 kg) is reached at which further joints lock or unlock.

Each :class:`Step` keeps the printed text of every phrase it was parsed from (``*_text``, exact
substrings of thesis line ``line``) beside the parsed values.  End conditions are written as in
the thesis, left end first: 'hinged-hinged' ("both ends hinged"), 'hinged-rigid', 'rigid-hinged',
'rigid-rigid' ("both ends rigid"); hinged = pinned, rigid = built-in in DESIGN.md's words.
Golden values come only from the thesis text.
"""
from __future__ import annotations

from dataclasses import dataclass
from decimal import Decimal

LOAD_KG = Decimal("15")       # line 1431, LOAD_TEXT
LOAD_TEXT = "A 15 kg load is applied on the centre of pontoon number five"
LOAD_LINE = 1431
N_PONTOONS = 9                # line 1431: "nine pontoons in-line"
N_JOINTS = 10                 # fig 4.5 (not in the text): N_PONTOONS + 1, ends 1 and 10 free
LOADED_PONTOON = 5
END_CONDITIONS = ("hinged-hinged", "hinged-rigid", "rigid-hinged", "rigid-rigid")


@dataclass(frozen=True)
class ElementChange:
    """Element ``element``'s end conditions change from ``before`` to ``after`` at a step start."""

    element: int
    before: str
    after: str


@dataclass(frozen=True)
class JointEvent:
    """Joint ``joint`` locks or unlocks (``action``) in ``direction`` ('negative'/'positive').

    ``direction_printed`` is False when the text does not say it (the unlocks of step 3: joints 4
    and 7 leave the negative lock of step 1).
    """

    joint: int
    action: str
    direction: str
    direction_printed: bool = True


@dataclass(frozen=True)
class Step:
    """One loading step of section 4.1.10.1 (thesis line ``line``).

    ``changes``: element end-condition changes at the start of the step (from ``changes_text``);
    ``r``: the load factor at the end of the step (``r_text``), None for the final step;
    ``load_kg``: the load printed for it (``load_text``), R x 15 kg;
    ``events``: the joints that change state at that load (``events_text``);
    ``figure``: the figure the text cites for the step (``figure_text``).
    """

    step: int
    line: int
    changes_text: str
    changes: tuple[ElementChange, ...]
    r_text: str | None
    r: Decimal | None
    load_text: str | None
    load_kg: Decimal | None
    events_text: str
    events: tuple[JointEvent, ...]
    figure_text: str | None


def _ch(elements, before, after):
    return tuple(ElementChange(e, b, a) for e, b, a in zip(elements, before, after))


HH, HR, RH, RR = END_CONDITIONS

STEPS: tuple[Step, ...] = (
    Step(1, 1449,
         "In the first loading step all elements are connected together with hinged joints",
         (),
         "0.0775", Decimal("0.0775"), "1.1625 kg", Decimal("1.1625"),
         "joints 4 and 7 become locked in the negative direction",
         (JointEvent(4, "lock", "negative"), JointEvent(7, "lock", "negative")),
         "Fig 4.6"),
    Step(2, 1451,
         "The stiffness matrices of elements 3, 4, 6, and 7 are changed from both ends hinged to "
         "hinged-rigid, rigid-hinged, hinged-rigid and rigid-hinged respectively",
         _ch((3, 4, 6, 7), (HH,) * 4, (HR, RH, HR, RH)),
         "0.1298", Decimal("0.1298"), "1.947-kg load", Decimal("1.947"),
         "joints 5 and 6 become locked in the positive direction",
         (JointEvent(5, "lock", "positive"), JointEvent(6, "lock", "positive")),
         "Fig 4.7"),
    Step(3, 1453,
         "the stiffness matrices of elements 4, 5, and 6 will change respectively from "
         "rigid-hinged, both ends hinged and hinged-rigid to both ends rigid",
         _ch((4, 5, 6), (RH, HH, HR), (RR,) * 3),
         "0.1512", Decimal("0.1512"), "2.268 kg", Decimal("2.268"),
         "will unlock joints 4 and 7",
         (JointEvent(4, "unlock", "negative", False), JointEvent(7, "unlock", "negative", False)),
         "Fig 4.8"),
    Step(4, 1455,
         "the stiffness matrix of elements 3, 4, 6, and 7 change from hinged-rigid, both ends "
         "rigid, both ends rigid, and rigid-hinged to both ends hinged, hinged-rigid, "
         "rigid-hinged, and both ends hinged respectively",
         _ch((3, 4, 6, 7), (HR, RR, RR, RH), (HH, HR, RH, HH)),
         "0.3296", Decimal("0.3296"), "4.944 kg", Decimal("4.944"),
         "will lock joints 3 and 8 in the negative direction",
         (JointEvent(3, "lock", "negative"), JointEvent(8, "lock", "negative")),
         "Fig 4.9"),
    Step(5, 1457,
         "The stiffness matrices of elements 2, 3, 7 and 8 change from both ends hinged to "
         "hinged-rigid, rigid-hinged, hinged-rigid, and rigid-hinged respectively",
         _ch((2, 3, 7, 8), (HH,) * 4, (HR, RH, HR, RH)),
         "0.6915", Decimal("0.6915"), "10.3725 kg", Decimal("10.3725"),
         "will lock joints 2 and 9 in the negative direction",
         (JointEvent(2, "lock", "negative"), JointEvent(9, "lock", "negative")),
         "Fig 4.10"),
    # The text cites "Fig 4.9" again for step 6 (doubtful: steps 1-5 cite 4.6-4.10 in order and
    # step 7 cites 4.11); kept as printed.
    Step(6, 1459,
         "the stiffness matrices of elements 1, 2, 8, and 9 will change from both ends hinged, "
         "hinged-rigid, rigid-hinged, and both ends hinged to hinged-rigid, both ends rigid, "
         "both ends rigid, and rigid-hinged respectively",
         _ch((1, 2, 8, 9), (HH, HR, RH, HH), (HR, RR, RR, RH)),
         "1", Decimal("1"), "15 kg", Decimal("15"),
         "will lock joints 4 and 7 in the positive direction",
         (JointEvent(4, "lock", "positive"), JointEvent(7, "lock", "positive")),
         "Fig 4.9"),
    Step(7, 1461,
         "the stiffness matrix of elements 3, 4, 6 and 7 will be changed from rigid-hinged, "
         "hinged-rigid, rigid-hinged and hinged-rigid to both ends rigid",
         _ch((3, 4, 6, 7), (RH, HR, RH, HR), (RR,) * 4),
         None, None, None, None,
         "no further changes will occur in the form of connections for this load (15 kg)",
         (),
         "Fig 4.11"),
)


def steps() -> tuple[Step, ...]:
    """The seven loading steps of section 4.1.10.1, in order."""
    return STEPS


def r_values() -> list[Decimal]:
    """The printed load factors R: 0.0775, 0.1298, 0.1512, 0.3296, 0.6915, 1."""
    return [s.r for s in STEPS if s.r is not None]
