"""Checks that any solved end state must pass, in either formulation (``pontoon solve --check``).

* **Vertical equilibrium**: the foundation's reactions sum to the applied loads.  The reaction of
  module m is K_m times the integral of its displacement (the Winkler foundation of chapter 4,
  K = rho g b; for a rigid module the integral is L z_m, so the reaction is the heave stiffness
  A z_m of eq 3.3); the loads are every joint force, centre force and uniform load.  In a
  symmetric half the centre module counts half, its loads too.  Computed from the reported
  displacements and slopes (pontoon.model.shape) and the input, not from the solver's matrices.
* **Joint conditions** (section 4.1.8, docs/method.md section 2): an open hinged-rigid joint lies
  within its stops and carries no moment; a locked one sits at its stop and the stop pushes
  (moment >= 0 at +, <= 0 at -) unless the joint is reported 'held'; a hinge and a free end
  carry no moment; a rigid joint does not rotate; an elastic joint's moment is k phi.

Each value is relative to its natural scale (stated beside it); ``tol`` holds them all.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from pontoon.model.results import Result
from pontoon.model.shape import module_shapes
from pontoon.model.structure import Kind, Structure


@dataclass
class Check:
    """One check: its ``name``, the relative ``value`` it measured, ``tol``, and ``detail``."""

    name: str
    value: float
    tol: float
    detail: str

    @property
    def ok(self) -> bool:
        return bool(self.value <= self.tol)

    def line(self) -> str:
        verdict = "ok" if self.ok else "FAILED"
        return f"{self.name}: {self.value:.2e} (tolerance {self.tol:.0e}) {verdict}; {self.detail}"


def applied_load(structure: Structure) -> tuple[float, float]:
    """(sum of the loads, sum of their magnitudes); a symmetric half's centre module counts half."""
    ld = structure.loads
    share = np.ones(structure.n)
    if structure.symmetric_half:
        share[-1] = 0.5
    parts = np.concatenate([ld.joint_forces, share * ld.centre_forces,
                            share * ld.uniform * structure.lengths])
    return float(parts.sum()), float(np.abs(parts).sum())


def vertical_equilibrium(structure: Structure, result: Result, tol: float = 1e-9) -> Check:
    """|sum of foundation reactions - sum of loads| relative to the sum of the load magnitudes."""
    shapes = module_shapes(structure, result)
    K = np.array([h.foundation for h in structure.hydro])
    reactions = K * shapes.integral()
    total, scale = applied_load(structure)
    value = abs(float(reactions.sum()) - total) / max(scale, 1e-300)
    return Check("vertical equilibrium", value, tol,
                 f"loads {total:.6g}, foundation reactions {float(reactions.sum()):.6g} "
                 "(relative to the sum of the load magnitudes)")


def joint_conditions(structure: Structure, result: Result, tol: float = 1e-7) -> Check:
    """The worst violation of the joint conditions; rotations relative to the rotation scale
    max(|phi|, lock angles, max|displacement| / shortest module), moments relative to the
    largest joint moment."""
    f = result.final
    n = structure.n
    phi, mu = np.asarray(f.relative_rotation, float), np.asarray(f.moment, float)
    up, lo = np.zeros(n + 1), np.zeros(n + 1)
    kinds = [None] + [c.kind for c in structure.connections] + [None]
    for j, c in enumerate(structure.connections, start=1):
        if c.kind == Kind.HINGED_RIGID:
            up[j], lo[j] = c.lock_positive, c.lock_negative
    finite = np.concatenate([up[np.isfinite(up)], lo[np.isfinite(lo)]])
    rs = max(float(np.abs(phi).max(initial=0.0)), float(finite.max(initial=0.0)),
             float(np.abs(f.displacement).max(initial=0.0)) / float(structure.lengths.min()),
             1e-300)
    ms = max(float(np.abs(mu).max(initial=0.0)), 1e-300)
    labels = f.labels()
    worst, where = 0.0, "none"

    def note(value: float, text: str) -> None:
        nonlocal worst, where
        if value > worst:
            worst, where = value, text

    ends = [0] if structure.symmetric_half else [0, n]
    for j in ends:
        note(abs(mu[j]) / ms, f"joint {j + 1} (free end) moment {mu[j]:.3g}")
    for j in range(1, n):
        kind, state = kinds[j], labels[j]
        if kind == Kind.HINGED or state == "open":
            note(abs(mu[j]) / ms, f"joint {j + 1} ({state}) moment {mu[j]:.3g}")
        if state == "open":
            note(max(phi[j] - up[j], -lo[j] - phi[j], 0.0) / rs,
                 f"joint {j + 1} (open) rotation {phi[j]:.6g} beyond its stops")
        if kind == Kind.RIGID:
            note(abs(phi[j]) / rs, f"joint {j + 1} (rigid) rotation {phi[j]:.3g}")
        if kind == Kind.ELASTIC:
            k = structure.connections[j - 1].stiffness
            note(abs(mu[j] - k * phi[j]) / ms, f"joint {j + 1} (elastic) moment - k phi")
        if state.startswith(("locked", "held")):
            sign = 1.0 if state.endswith("+") else -1.0
            stop = up[j] if sign > 0 else -lo[j]
            note(abs(phi[j] - stop) / rs, f"joint {j + 1} ({state}) rotation {phi[j]:.6g} "
                 f"off its stop {stop:.6g}")
            if state.startswith("locked"):
                note(max(-sign * mu[j], 0.0) / ms,
                     f"joint {j + 1} ({state}) moment {mu[j]:.3g} pulls")
    return Check("joint conditions", worst, tol, f"worst: {where}")

