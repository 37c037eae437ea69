"""The Appendix H text report (PONTOON's pont.out, appendix G lines 24-52 and 96-108).

One block per load step ("cycle"): the cumulative load factor R(s) at the end of the step, the
displacement, rotation and state of every joint, and the shear and moment at both ends of every
member, all accumulated up to R(s).  Numbers are printed as the thesis prints them in Appendix H:
6 decimals for displacements and rotations, 4 for forces (the program's PRINT USING images
"#####.#####" are OCR-damaged in the listing).  Only digits that mean something are printed
(docs/user-guide.md, "Which digits mean something"): a value that rounds to zero has no sign
(``0.0000``, never ``-0.0000``: the sign of a round-off), and a load factor R has 10
significant digits (the path's load factors are good to about 1e-13 relative; the digits
below are round-off, and differ between the fast and the full path).  The JSON result keeps
every digit.  The rotation column is, as PONTOON prints it,
the joint rotation accumulated while the joint was locked (a pinned joint has no rotation DOF).
The events are listed after the header, before the cycles.

The report copies PONTOON's format, words included, and says so in its header: the COND. column
holds PONTOON's words ("pin" for a free end, a hinge or an open hinged-rigid joint, "fixed (+)"
/ "fixed (-)" for a locked one, "fixed (+)" for the axis of a symmetric half as PONTOON labels
it, J(N) = 1, line 60); rigid and elastic joints, which PONTOON does not have, print "rigid" and
"elastic".  The structure line is PONTOON's S$(M0) text: "SYMMETRIC STRUCTURE" for a symmetric
half (M0 = 1) and, for a whole structure (M0 = 2), "ANTISYMMETRIC STRUCTURE", which is what
PONTOON prints for any whole structure, symmetric or not.  The JSON result
(pontoon.io.result_json, docs/results.md) names every joint state for what it is.
"""
from __future__ import annotations

import numpy as np

from pontoon.model import Structure
from pontoon.model.results import Result

#: PONTOON's S$(M0) (appendix G line 4): M0 = 1 a symmetric half, M0 = 2 any whole structure
STRUCTURE = {True: "SYMMETRIC STRUCTURE", False: "ANTISYMMETRIC STRUCTURE"}
FORMAT_NOTE = ("(PONTOON'S PONT.OUT FORMAT AND WORDS: THE LINE ABOVE IS ITS S$(M0) TEXT, "
               "ANTISYMMETRIC = ANY WHOLE STRUCTURE; COND. PIN = FREE END, HINGE OR OPEN JOINT, "
               "FIXED = LOCKED; ROTN.Z ACCUMULATES ONLY WHILE LOCKED)")


def _num(x: float) -> str:
    """GW-BASIC PRINT of a number: a leading space for non-negative values, up to 16 digits."""
    text = f"{float(x):.16g}"
    if "e" in text or "E" in text:
        text = repr(float(x))
    if text.startswith("0."):
        text = text[1:]
    elif text.startswith("-0."):
        text = "-" + text[2:]
    return (" " if x >= 0 else "") + text


#: significant digits of a load factor in the report (the path's values are good to ~1e-13)
FACTOR_DIGITS = 10


def _factor(x: float) -> str:
    """A load factor R as _num prints it, to FACTOR_DIGITS significant digits."""
    return _num(float(f"{float(x):.{FACTOR_DIGITS}g}"))


#: a fixed-decimal value is first rounded to this many more decimals than it prints
GUARD_PLACES = 4


def _fixed(x: float, width: int, places: int) -> str:
    """``x`` with ``places`` decimals right-aligned in ``width``.  It is rounded first to
    GUARD_PLACES more decimals, below the path's precision, so that a value on a half-way point
    (a load of simple fractions: -0.0203125) prints the same whatever its last bits (a value
    within 5e-(places + 5) of a half-way point may round either way, the same way on either
    path); a value that rounds to zero is printed without a sign (``-0.0000`` is the sign of a
    round-off)."""
    text = f"{round(float(x), places + GUARD_PLACES):{width}.{places}f}"
    return f"{0.0:{width}.{places}f}" if float(text) == 0 else text


def _ei(value: float | None) -> str:
    """An EI as PONTOON prints it, or `` none`` for a module that gives none."""
    return " none" if value is None else _num(value)


def header(structure: Structure) -> list[str]:
    s, n = structure, structure.n
    joints = n + 1
    lines = ["IN THE NAME OF GOD", "ANALYSIS OF THE FLOATING STRUCTUR",
             STRUCTURE[s.symmetric_half], FORMAT_NOTE, f"NUMBER OF JOINTS:{_num(joints)}",
             f"NUMBER OF MEMBERS:{_num(n)}"]
    EI = [m.EI for m in s.modules]
    K = [h.foundation for h in s.hydro]
    lines.append("MEMBER PROPERTIES:")
    if all(e == EI[0] for e in EI):
        lines.append(f"CONSTANT EI{_ei(EI[0])} ALL")
    else:      # some modules may give no EI (the rigid-module formulation needs none)
        lines += [f"EI({i + 1})={_ei(e)}" for i, e in enumerate(EI)]
    lines.append("SPRING COEFICENT:")
    if all(k == K[0] for k in K):
        lines.append(f"CONSTANT K{_num(K[0])} ALL")
    else:
        lines += [f"K({i + 1})={_num(k)}" for i, k in enumerate(K)]
    lines.append("CONNECTIONS:")
    for j, c in enumerate(s.connections, start=2):
        extra = ""
        if c.stiffness is not None:
            extra = f" k={_num(c.stiffness)}"
        if c.lock_positive is not None:
            extra = f" +{_num(c.lock_positive).strip()} -{_num(c.lock_negative).strip()}"
        lines.append(f"JOINT {j}: {c.kind.name.lower().replace('_', '-')}{extra}")
    L = s.lengths
    lines.append(f"CONSTANT MEMBERS LENGTH:{_num(L[0])} ALL" if np.all(L == L[0])
                 else "MEMBERS LENGTH: " + " ".join(_num(v) for v in L))
    lines.append("LOADING CASES:")
    ld = s.loads
    for name, arr, unit in (("P", ld.uniform, "MEMBERS LOADS:"), ("FC", ld.centre_forces,
                            "MEMBER CENTRE LOADS:"), ("F", ld.joint_forces, "JOINT LOADS:"),
                            ("M", ld.joint_moments, "JOINT MOMENTS:")):
        if np.any(arr != 0):
            lines.append(unit)
            lines += [f"{name}({i + 1})={_num(v)}" for i, v in enumerate(arr) if v != 0]
    return lines


def report(structure: Structure, result: Result) -> str:
    """The whole report text for ``result`` of ``structure``."""
    lines = header(structure)
    lines.append(f"FORMULATION: {result.formulation}  COEFFICIENTS: {result.coefficients}")
    lines.append("EVENTS:")
    for e in result.events:
        lines.append(f"R={_factor(e.load_factor)} JOINT {e.joint + 1} {e.change}")
    for s, step in enumerate(result.steps, start=1):
        lines += ["CYCLE LOADS;", f"R({_num(s)} )={_factor(step.load_factor)}", " ",
                  "  DISPLACEMENTS OF ALL JOINTS:", "  JNT  DEFL.Y    ROTN.Z    COND."]
        rot = step.dof_rotation if step.dof_rotation is not None else step.rotation
        labels = step.conds()
        for j in range(len(step.displacement)):
            lines.append(f"{j + 1:5d} {_fixed(step.displacement[j], 12, 6)} {_fixed(rot[j], 12, 6)}"
                         f"    {labels[j]}")
        lines += [" ", " FORCES AT END OF MEMBERS", " MBR JNT  SHEAR.Y    MOMENT.Z"]
        for m in range(len(step.end_shear)):
            for end, (label, joint) in enumerate(((f"{m + 1:5d}", m + 1), (f"{'':5s}", m + 2))):
                lines.append(f"{label}{joint:5d} {_fixed(step.end_shear[m, end], 14, 4)} "
                             f"{_fixed(step.end_moment[m, end], 14, 4)}")
        lines.append("*****")
    return "\n".join(lines) + "\n"
