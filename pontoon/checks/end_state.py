"""``check_end_state(structure, result)``: a solved end state against its independently assembled QP.

This is the check that ``pontoon solve --check`` and the property tests use.  The QP comes from
pontoon.checks.qp_chain (its own unknowns, module heave and pitch, its own assembly from the
input data, eqs 3.2-3.5 and 3.20), never from the arrays of the formulation that produced
``result``; an assembly error in either makes them disagree (tests/test_checks_independent_qp.py
plants one on each side).  The QP's own answer is checked too: its KKT residuals.

Differences are relative to the natural scale of each kind of value:

* ``heave``: max |z| of the two answers;
* ``pitch`` and ``rotation`` (joint relative rotations): the rotation scale max(|theta|, |phi|,
  max|z| / min arm), so that a rigid chain's round-off rotations (1e-18) are not relative errors;
* ``moment``: max(|mu|, the force scale times the largest arm);
* ``hinge_force`` (the force each hinge passes to the module on its right, the reported T_L):
  the force scale, max of the hinge forces and the loads.

A mat (pontoon.model.mat.Mat, with its MatResult) is compared with pontoon.checks.mat_end_state,
the mat's QP assembled from its plan geometry (module heave, pitch and roll; connectors as
equalities at the edge middles, stops as inequalities): ``heave``, ``pitch`` and ``roll``, the
rotations over max(|theta|, |phi|, max|z| / the largest arm).  The moments are not compared there:
where locked loops make them indeterminate the two may pick different valid sets.

Only the rigid-module formulation has this QP: the beam formulation's element shapes change with
the joint states, so its end state minimises no fixed energy (docs/method.md section 6).
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from pontoon.checks import qp_chain
from pontoon.model.results import Result
from pontoon.model.structure import Structure


@dataclass
class EndStateCheck:
    """Relative ``differences`` (name -> value) between a result and the independent QP, the QP's
    relative ``kkt`` residuals, and the ``tol`` they are held to; ``qp`` is the QP's end state."""

    differences: dict[str, float]
    kkt: dict[str, float]
    tol: float
    qp: object = field(repr=False, default=None)

    @property
    def worst(self) -> tuple[str, float]:
        items = list(self.differences.items()) + [(f"kkt {k}", v) for k, v in self.kkt.items()]
        return max(items, key=lambda kv: kv[1] if np.isfinite(kv[1]) else np.inf)

    @property
    def ok(self) -> bool:
        return all(v <= self.tol for v in self.differences.values()) and all(
            v <= self.tol for v in self.kkt.values())

    def summary(self) -> str:
        """One line: pass/fail, the worst value and every difference."""
        name, value = self.worst
        parts = ", ".join(f"{k} {v:.1e}" for k, v in {**self.differences, **{
            f"kkt {k}": v for k, v in self.kkt.items()}}.items())
        verdict = "passed" if self.ok else "FAILED"
        return f"end-state check {verdict} (tolerance {self.tol:.0e}; worst {name} {value:.2e}): {parts}"

    def raise_if_failed(self) -> "EndStateCheck":
        if not self.ok:
            raise ArithmeticError(self.summary())
        return self


def _rel(a: np.ndarray, b: np.ndarray, scale: float) -> float:
    a, b = np.asarray(a, float), np.asarray(b, float)
    if a.shape != b.shape:
        return float("inf")
    return float(np.abs(a - b).max(initial=0.0) / max(scale, 1e-300))


def _amax(*arrays) -> float:
    return max(float(np.abs(np.asarray(a, float)).max(initial=0.0)) for a in arrays)


def check_end_state(structure: Structure, result: Result, tol: float = 1e-7) -> EndStateCheck:
    """Compare ``result`` (from pontoon.solver.solve, rigid-module formulation) with the QP end
    state of ``structure`` assembled by pontoon.checks.qp_chain; see the module docstring."""
    from pontoon.model.mat import Mat
    if isinstance(structure, Mat):
        return _check_mat(structure, result, tol)
    if result.formulation != "rigid-modules":
        raise ValueError(f"the end-state check applies to the rigid-module formulation only, not "
                         f"{result.formulation!r} (a beam end state minimises no fixed energy)")
    qp = qp_chain.end_state(structure)
    f = result.final
    n = structure.n
    arm = (np.array([m.length for m in structure.modules]) + structure.gap) / 2
    ld = structure.loads
    loads = _amax(ld.joint_forces, ld.centre_forces, ld.uniform * structure.lengths)
    zs = _amax(qp.heave, result.heave)
    rs = max(_amax(qp.pitch, result.pitch, qp.rotation, f.relative_rotation), zs / arm.min())
    fs = max(_amax(qp.hinge_force, f.end_shear), loads)
    ms = max(_amax(qp.moment, f.moment), fs * arm.max())
    diffs = {
        "heave": _rel(qp.heave, result.heave, zs),
        "pitch": _rel(qp.pitch, result.pitch, rs),
        "rotation": _rel(qp.rotation, f.relative_rotation, rs),
        "moment": _rel(qp.moment, f.moment, ms),
        "hinge_force": _rel(qp.hinge_force[1:n], np.asarray(f.end_shear)[1:, 0], fs),
    }
    return EndStateCheck(diffs, dict(qp.solution.kkt), tol, qp)


def _check_mat(mat, result, tol: float) -> EndStateCheck:
    from pontoon.checks import mat_end_state
    qp = mat_end_state.end_state(mat)
    f = result.final
    zs = _amax(qp.heave, f.heave)
    arm = max(float(np.max(mat.length)), float(np.max(mat.breadth))) / 2
    rs = max(_amax(qp.pitch, f.pitch, qp.roll, f.roll), zs / arm)
    diffs = {"heave": _rel(qp.heave, f.heave, zs), "pitch": _rel(qp.pitch, f.pitch, rs),
             "roll": _rel(qp.roll, f.roll, rs)}
    return EndStateCheck(diffs, dict(qp.kkt), tol, qp)
