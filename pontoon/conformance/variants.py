"""Known differences of the clean solver: its answer with one erratum of the thesis restored.

PONTOON (appendix G) changes its global matrix by decimal differences between element matrices
(subroutines 14-21, pontoon/formulations/printed.py).  Three of those decimals are wrong
(docs/errata.md; symbolic/audit_pontoon.py WRONG_LITERALS): ``.01524`` where the derived
difference is 16/105 (lines 329, 435), ``-.081`` where it is 1/120 (377, 416) and ``-.03333`` where
it is 1/30 (382, 421), as :meth:`Erratum.exact` computes them.  In the derived coefficients an element's
matrix after a change of its end conditions is the matrix before it plus the exact difference;
restoring an erratum puts the printed decimal in place of that exact difference, so the target
element matrix becomes ``B_source + printed``.  A port that carried one of these decimals into
its derived coefficients gives this variant's answer: the conformance runner names the erratum.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from pontoon.formulations.elements import DERIVED, Coefficients, Ends
from pontoon.formulations.printed import SUB14, SUB17


@dataclass(frozen=True)
class Erratum:
    """One wrong decimal of PONTOON: its lines, the printed value, the difference it stands for
    (from ``source`` to ``target`` end conditions) and its local entry (row, col)."""

    name: str
    lines: str
    printed: float
    source: Ends
    target: Ends
    entry: tuple[int, int]

    def exact(self) -> float:
        """The derived difference the decimal stands for (B_target - B_source at the entry)."""
        r, c = self.entry
        return float(DERIVED.matrices(self.target)[1][r, c] - DERIVED.matrices(self.source)[1][r, c])

    def describe(self) -> str:
        return (f"PONTOON lines {self.lines} print {self.printed} where the derived difference "
                f"of the element matrices ({self.source.name} -> {self.target.name}, entry "
                f"{self.entry}) is {self.exact():.6g} (docs/errata.md)")


def _entry(table, literal: float) -> tuple[int, int]:
    for r, c, _a, _pa, b, _pb in table:
        if abs(b - literal) < 1e-9:
            return r, c
    raise LookupError(literal)


ERRATA = [
    Erratum("PONTOON:329/435 .01524", "329, 435", .01524, Ends.PINNED_PINNED,
            Ends.PINNED_FIXED, _entry(SUB14, float(np.float32(.01524)))),
    Erratum("PONTOON:377/416 -.081", "377, 416", -.081, Ends.PINNED_FIXED,
            Ends.FIXED_FIXED, _entry(SUB17, float(np.float32(-.081)))),
    Erratum("PONTOON:382/421 -.03333", "382, 421", -.03333,
            Ends.PINNED_FIXED, Ends.FIXED_FIXED, _entry(SUB17, float(np.float32(-.03333)))),
]


class RestoredErratum(Coefficients):
    """The derived coefficients with ``erratum`` restored (see the module docstring)."""

    def __init__(self, erratum: Erratum, base: Coefficients = DERIVED):
        self.erratum, self.base = erratum, base
        self.name = f"derived with {erratum.name} restored"

    def matrices(self, ends: Ends):
        A, B, p = self.base.matrices(ends)
        e = self.erratum
        if Ends(ends) == e.target:
            B = B.copy()
            r, c = e.entry
            B[r, c] = B[c, r] = self.base.matrices(e.source)[1][r, c] + e.printed
        return A, B, p

    def shape(self, ends, xi):
        return self.base.shape(ends, xi)

    def slope(self, ends, xi):
        return self.base.slope(ends, xi)


def solve_with(structure, erratum: Erratum) -> dict:
    """The JSON result (pontoon.io.result_json.to_dict) of ``structure`` in the beam formulation
    with ``erratum`` restored in the derived coefficients."""
    from pontoon.formulations.beams import BeamModules
    from pontoon.io.result_json import to_dict
    from pontoon.path.loadpath import load_path
    from pontoon.solver import to_result
    model = BeamModules(structure, RestoredErratum(erratum))
    return to_dict(to_result(model, load_path(model), "beams", "derived"))
