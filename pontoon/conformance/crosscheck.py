"""Physical cross-checks of a clean case's expected result, run when the suite is generated.

The clean cases' expected outputs are this solver's own results, so each is checked when it is
written by something that does not share the solver's answer:

* vertical equilibrium: the foundation reactions sum to the loads (rigid modules: sum A z;
  beams: sum K L times the mean deflection of each element's cubic, which the end deflections
  and slopes determine exactly: (y_i + y_j)/2 + L (r_i - r_j)/12);
* rigid modules: the end state of the convex QP (pontoon.checks.qp, KKT residuals checked);
* a symmetric half: the whole structure it stands for, solved as a whole.

The residuals are written into case.json ("cross_checks"); the generator refuses a case whose
derived-coefficient result fails one (printed coefficients: the residual is recorded, it is the
errata's effect, docs/errata.md).
"""
from __future__ import annotations

import numpy as np

from pontoon.model import Structure

LIMIT = 1e-9


def _loads_total(st: Structure) -> float:
    ld, L = st.loads, st.lengths
    per_module = ld.centre_forces + ld.uniform * L
    if st.symmetric_half:
        per_module = per_module.copy()
        per_module[-1] /= 2
    return float(per_module.sum() + ld.joint_forces.sum())


def equilibrium(st: Structure, result: dict, formulation: str) -> float:
    """|reactions - loads| / |loads| of the JSON ``result`` of ``st``."""
    joints, members = result["joints"], result["members"]
    if formulation == "rigid-modules":
        A = np.array([h.heave for h in st.hydro])
        if st.symmetric_half:
            A[-1] /= 2
        reaction = float(sum(a * m["heave"] for a, m in zip(A, members)))
    else:
        K = np.array([h.foundation for h in st.hydro])
        L = st.lengths
        reaction = 0.0
        for m in range(st.n):
            yi, yj = joints[m]["displacement"], joints[m + 1]["displacement"]
            ri, rj = joints[m]["slope_right"], joints[m + 1]["slope_left"]
            reaction += K[m] * L[m] * ((yi + yj) / 2 + L[m] * (ri - rj) / 12)
    total = _loads_total(st)
    return abs(reaction - total) / max(abs(total), 1e-300)


def qp_end_state(st: Structure, result: dict) -> dict:
    """The rigid-module QP end state against ``result``: KKT residuals and the largest joint
    displacement difference over the largest displacement."""
    from pontoon.checks.qp import solve_qp
    from pontoon.formulations.rigid import RigidModules
    qp = solve_qp(RigidModules(st))
    w = np.array([j["displacement"] for j in result["joints"]])
    scale = max(np.abs(w).max(), 1e-300)
    return {"qp_kkt_max": max(qp.kkt.values()),
            "qp_displacement": float(np.abs(qp.w - w).max() / scale)}


def half_equals_whole(st: Structure, result: dict, formulation: str, coefficients: str) -> float:
    """max |w_half - w_whole| / max |w| over the half's joints (the axis joint excepted)."""
    from pontoon.io.result_json import to_dict
    from pontoon.solver import solve
    whole = to_dict(solve(st.mirrored(), formulation, coefficients))
    n = st.n
    a = np.array([j["displacement"] for j in result["joints"][:n]])
    b = np.array([j["displacement"] for j in whole["joints"][:n]])
    return float(np.abs(a - b).max() / max(np.abs(b).max(), 1e-300))


def cross_checks(st: Structure, result: dict, formulation: str, coefficients: str) -> dict:
    """Every check that applies, name -> residual (see the module docstring)."""
    out: dict[str, float] = {}
    if not (st.symmetric_half and formulation == "beams"):
        out["equilibrium"] = equilibrium(st, result, formulation)
    if formulation == "rigid-modules":
        out.update(qp_end_state(st, result))
    if st.symmetric_half:
        out["half_equals_whole"] = half_equals_whole(st, result, formulation, coefficients)
    return out


def failures(checks: dict, coefficients: str, formulation: str) -> list[str]:
    """The checks above LIMIT that are not the printed coefficients' known errata effect."""
    if formulation == "beams" and coefficients == "printed":
        return []
    return [k for k, v in checks.items() if not v <= (1e-7 if k == "qp_kkt_max" else LIMIT)]
