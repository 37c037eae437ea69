"""Where a solved state lies outside the model's validity (docs/method.md section 10, "Validity").

The model is linear and small-angle and keeps each module's waterplane as it is at rest
(eqs 3.2-3.5, section 4.1.1: the foundation K = rho g b acts whatever the displacement).  That
holds only while

* every module's bottom stays in the water: no point of it rises more than its draft d;
* every module's deck stays dry: no point of it sinks more than its freeboard D - d;
* every slope stays small: |dz/dx| <= SMALL_ANGLE.

A state that breaks one of these is still the model's answer, so it is returned, with a warning
(stderr and the result's notes), never an error.  Points checked: both ends and the middle of
every module (pontoon.model.shape; for a cubic beam element the largest slope is at an end or
at its one inflection point, which is checked too).
"""
from __future__ import annotations

import numpy as np

from pontoon.model.results import Result
from pontoon.model.shape import module_shapes
from pontoon.model.structure import Structure

#: The largest slope (rad) the small-angle model is used for: at 0.1 rad, 1 - cos = 0.5 % and
#: (tan - angle)/angle = 0.33 %, the size of the linearisation's error in the hydrostatic
#: restoring moment and in the lever arms; the errors grow as the square of the angle.
SMALL_ANGLE = 0.1

#: At most this many modules are named in one warning; the rest are counted.
NAMED = 5


def _modules(idx: np.ndarray, one: str, many: str) -> str:
    """'module 3 leaves' / 'modules 1, 2 and 7 more leave'."""
    names = ", ".join(str(int(i) + 1) for i in idx[:NAMED])
    more = f" and {len(idx) - NAMED} more" if len(idx) > NAMED else ""
    return (f"module {names} {one}" if len(idx) == 1 else f"modules {names}{more} {many}")


#: The note of a structure whose modules' draft and height the input does not give (a PONT.DAT:
#: appendix G gives each member's length, foundation modulus K and EI only, and its modules stand
#: in with draft = height = 1, pontoon.io.pont_dat): the checks that need them are not made.
NO_DEPTHS_NOTE = ("validity: the water-line checks (bottom leaves the water, deck submerged) were "
                  "not made: a PONT.DAT gives no module draft or height (appendix G); the slopes "
                  f"were checked against the small-angle limit {SMALL_ANGLE} rad")


def validity_warnings(structure: Structure, result: Result, depths: bool = True) -> list[str]:
    """One warning per kind of violation (leaves the water, deck submerged, large rotation), each
    naming the worst module, its value and the limit it breaks; [] when the state is valid.

    ``depths``: whether the modules' draft and height are the input's; when False (a PONT.DAT's
    stand-in modules) only the slopes are checked (a warning must be true or absent: with the
    stand-in's freeboard of 0 every sinking module would be 'submerged'), and the caller adds
    :data:`NO_DEPTHS_NOTE` to the notes."""
    shapes = module_shapes(structure, result)
    t = np.array([0.0, 0.5, 1.0])
    z = shapes.at(t)                                  # (n, 3) downward positive
    draft = np.array([m.draft for m in structure.modules])
    free = np.array([m.height - m.draft for m in structure.modules])
    L = shapes.length
    # slopes at the ends and at the inflection point of each cubic (where z'' = 0)
    # z(x) = z0 + s0 x + b x^2 + a x^3 on each span
    chord = (shapes.z1 - shapes.z0) / L
    b = (3 * chord - 2 * shapes.s0 - shapes.s1) / L
    a = (shapes.s0 + shapes.s1 - 2 * chord) / L**2
    with np.errstate(divide="ignore", invalid="ignore"):
        xi = np.where(a != 0, -b / (3 * a), 0.0)
    xi = np.clip(np.nan_to_num(xi), 0.0, L)
    s_mid = shapes.s0 + 2 * b * xi + 3 * a * xi**2
    slope = np.max(np.abs(np.stack([shapes.s0, shapes.s1, s_mid], 1)), axis=1)
    out = []
    rise = -z.min(axis=1)
    bad = np.flatnonzero(rise > draft) if depths else np.zeros(0, int)
    if bad.size:
        w = bad[np.argmax(rise[bad] - draft[bad])]
        out.append(f"warning: {_modules(bad, 'leaves', 'leave')} the water: module {w + 1} rises "
                   f"{rise[w]:.4g}, more than its draft {draft[w]:.4g} (the model keeps the "
                   "waterplane; its answer is not valid there)")
    sink = z.max(axis=1)
    bad = np.flatnonzero(sink > free) if depths else np.zeros(0, int)
    if bad.size:
        w = bad[np.argmax(sink[bad] - free[bad])]
        out.append(f"warning: {_modules(bad, 'submerges its', 'submerge their')} deck: module {w + 1} sinks "
                   f"{sink[w]:.4g}, more than its freeboard (height - draft) {free[w]:.4g} "
                   "(the model keeps the waterplane; its answer is not valid there)")
    bad = np.flatnonzero(slope > SMALL_ANGLE)
    if bad.size:
        w = bad[np.argmax(slope[bad])]
        out.append(f"warning: {_modules(bad, 'rotates', 'rotate')} beyond the small-angle limit "
                   f"{SMALL_ANGLE} rad: module {w + 1} reaches a slope of {slope[w]:.4g} rad "
                   "(docs/method.md section 10)")
    return out
