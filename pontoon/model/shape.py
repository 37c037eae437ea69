"""The deflected shape of each module of a chain, from a solve's end state (or any step).

Rigid modules (thesis chapter 3) are straight: module m has heave z_m at its centre and pitch
theta_m, so z(x) = z_m + theta_m (x - x_m).  Beams (chapter 4) are cubics on each element: every
element shape of section 4.1.8 is a polynomial of degree 3 at most, so the element's end
displacements and end slopes (the State's ``displacement`` and ``slope``) give it exactly as a
Hermite cubic.  Positions: module m starts at the sum of the lengths (and, for rigid modules,
the gaps) before it.  In a symmetric half the last module is the centre module; the half
structure stops at its centre, the axis, which is where this shape stops too.

Used by the validity warnings (pontoon.checks.validity), the equilibrium check
(pontoon.checks.solution) and the plot of ``pontoon solve --plot`` (pontoon.io.plots).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from pontoon.model.results import Result, State
from pontoon.model.structure import Structure


@dataclass
class ModuleShapes:
    """Per module m: its span ``x0[m]..x1[m]`` (to the axis for the centre module of a half),
    ``length`` of that span, end displacements ``z0``, ``z1`` and end slopes ``s0``, ``s1``
    (downward positive, slopes dz/dx), and ``share``: the fraction of the module this span is
    (1/2 for the centre module of a symmetric half, else 1)."""

    x0: np.ndarray
    x1: np.ndarray
    z0: np.ndarray
    z1: np.ndarray
    s0: np.ndarray
    s1: np.ndarray
    share: np.ndarray

    @property
    def length(self) -> np.ndarray:
        return self.x1 - self.x0

    def at(self, t: np.ndarray) -> np.ndarray:
        """Displacement at the fractions ``t`` (k values in 0..1) of every span: (n, k)."""
        t = np.asarray(t, float)[None, :]
        L = self.length[:, None]
        h00, h10 = 2 * t**3 - 3 * t**2 + 1, t**3 - 2 * t**2 + t
        h01, h11 = -2 * t**3 + 3 * t**2, t**3 - t**2
        return (h00 * self.z0[:, None] + h10 * L * self.s0[:, None]
                + h01 * self.z1[:, None] + h11 * L * self.s1[:, None])

    def integral(self) -> np.ndarray:
        """The integral of the displacement over every span (exact for cubics)."""
        L = self.length
        return L * (self.z0 + self.z1) / 2 + L**2 * (self.s0 - self.s1) / 12


def module_shapes(structure: Structure, result: Result, state: State | None = None) -> ModuleShapes:
    """The shape of every module of ``structure`` in ``state`` (default: the end state)."""
    s = state or result.final
    n = structure.n
    L = structure.lengths
    share = np.ones(n)
    if result.formulation == "rigid-modules":
        step = L + structure.gap
        x0 = np.concatenate([[0.0], np.cumsum(step)[:-1]])
        x1 = x0 + L
        if state is not None and state is not result.final:
            raise ValueError("rigid modules: the heave and pitch are kept for the end state only")
        z, th = np.asarray(result.heave, float), np.asarray(result.pitch, float)
        if structure.symmetric_half:
            x1[-1] = x0[-1] + L[-1] / 2
            share[-1] = 0.5
        xc = x0 + L / 2
        return ModuleShapes(x0, x1, z + th * (x0 - xc), z + th * (x1 - xc), th.copy(), th.copy(),
                            share)
    x0 = np.concatenate([[0.0], np.cumsum(L)[:-1]])
    x1 = x0 + L
    if structure.symmetric_half:
        x1[-1] = x0[-1] + L[-1] / 2
        share[-1] = 0.5
    w, sl = s.displacement, s.slope
    return ModuleShapes(x0, x1, w[:-1].copy(), w[1:].copy(), sl[:-1, 1].copy(), sl[1:, 0].copy(),
                        share)
