"""Independent end-state check: the hinged-rigid end state as a convex quadratic programme.

For the rigid-module formulation (pontoon.formulations.rigid) the end state at load factor 1 minimises the
potential energy over the hinge displacements w (hinges hold identically in these unknowns):

    minimise   1/2 w^T (K + sum_elastic k_j c_j c_j^T) w - f^T w
    subject to c_j w = 0                          (rigid joints; the symmetry axis of a half)
               -lock_negative_j <= c_j w <= lock_positive_j   (hinged-rigid joints)

with phi_j = c_j w the relative rotation of joint j.  The problem is strictly convex (K is
positive definite), so its minimiser is unique; the load path must end on it.  Solved with
Clarabel (interior point) when installed, else scipy's SLSQP (small problems only).  A QP
solver's answer is never trusted: ``QPResult.kkt`` holds the residuals of the KKT conditions
(stationarity, primal and dual feasibility, complementarity), each relative to its natural scale,
and ``QPResult.check(tol)`` raises unless they are all below ``tol``.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp

from pontoon.model import Kind
from pontoon.formulations.rigid import RigidModules


@dataclass
class QPResult:
    """The QP minimiser ``w``, the joint moments ``mu`` (multipliers, sagging positive), the joint
    rotations ``phi``, the solver used and the KKT residuals ``kkt`` (name -> relative value).
    On a symmetric half (``Structure.symmetric_half``) the last entry of ``mu`` is the multiplier
    of the axis condition w_n = w_(n-1), not the axis joint's moment; pontoon compares only ``w``
    (and the KKT residuals) with the load path (pontoon.conformance.crosscheck.qp_end_state)."""

    w: np.ndarray
    mu: np.ndarray
    phi: np.ndarray
    solver: str
    kkt: dict[str, float]

    def check(self, tol: float = 1e-7) -> "QPResult":
        bad = {k: v for k, v in self.kkt.items() if not v <= tol}
        if bad:
            raise ArithmeticError(f"QP answer of {self.solver} fails its KKT check: {bad} > {tol}")
        return self


def _problem(model: RigidModules):
    st, n = model.structure, model.n
    rows, cols, vals = [], [], []
    for m in range(n):
        for i in range(2):
            for j in range(2):
                rows.append(m + i); cols.append(m + j); vals.append(model.kmod[m, i, j])
    P = sp.coo_matrix((vals, (rows, cols)), shape=(n + 1, n + 1)).tocsc()
    C = sp.lil_matrix((n + 1, n + 1))
    for j in range(n + 1):
        for off in range(3):
            col = j - 1 + off
            if 0 <= col <= n and model.c[j, off] != 0:
                C[j, col] = model.c[j, off]
    C = C.tocsr()
    eq, up, lo, ineq = [], [], [], []
    for j, c in enumerate(st.connections, start=1):
        if c.kind == Kind.RIGID:
            eq.append(j)
        elif c.kind == Kind.ELASTIC and c.stiffness > 0:
            P = P + c.stiffness * (C[j].T @ C[j])
        elif c.kind == Kind.HINGED_RIGID:
            ineq.append(j); up.append(c.lock_positive); lo.append(c.lock_negative)
    if st.symmetric_half:
        eq.append(n)
    return sp.csc_matrix(P), -model.f, C, eq, ineq, np.array(up, float), np.array(lo, float)


def solve_qp(model: RigidModules, solver: str = "auto") -> QPResult:
    """Minimise the potential energy of ``model`` subject to the stops; see the module docstring."""
    P, q, C, eq, ineq, up, lo = _problem(model)
    n1 = model.n + 1
    # each finite stop is a row (an infinite one is no constraint; the other stop still is)
    upper = [j for j, u in zip(ineq, up) if np.isfinite(u)]
    lower = [j for j, v in zip(ineq, lo) if np.isfinite(v)]
    A = sp.vstack([C[eq], C[upper], -C[lower]]).tocsc() if (eq or upper or lower) \
        else sp.csc_matrix((0, n1))
    b = np.concatenate([np.zeros(len(eq)), up[np.isfinite(up)], lo[np.isfinite(lo)]])
    ne, nu, ni = len(eq), len(upper), len(upper) + len(lower)
    if solver == "auto":
        try:
            import clarabel  # noqa: F401
            solver = "clarabel"
        except ImportError:
            solver = "slsqp"
    if solver == "clarabel":
        import clarabel
        settings = clarabel.DefaultSettings()
        settings.verbose = False
        settings.tol_gap_abs = settings.tol_gap_rel = 1e-12
        settings.tol_feas = 1e-12
        settings.tol_ktratio = 1e-10
        cones = [c for c in ([clarabel.ZeroConeT(ne)] if ne else [])
                 + ([clarabel.NonnegativeConeT(ni)] if ni else [])]
        sol = clarabel.DefaultSolver(sp.triu(P).tocsc(), q, A, b, cones, settings).solve()
        w, y = np.array(sol.x), np.array(sol.z)
    elif solver == "slsqp":
        from scipy.optimize import minimize
        Pd, Ad = P.toarray(), A.toarray()
        cons = []
        if ne:
            cons.append({"type": "eq", "fun": lambda x: -Ad[:ne] @ x, "jac": lambda x: -Ad[:ne]})
        if ni:
            cons.append({"type": "ineq", "fun": lambda x: b[ne:] - Ad[ne:] @ x,
                         "jac": lambda x: -Ad[ne:]})
        x0 = np.linalg.solve(Pd, -q)
        res = minimize(lambda x: 0.5 * x @ Pd @ x + q @ x, x0, jac=lambda x: Pd @ x + q,
                       constraints=cons, method="SLSQP", options={"ftol": 1e-15, "maxiter": 500})
        w = res.x
        y = _multipliers(Pd, q, Ad, b, w, ne)
    else:
        raise ValueError(f"solver = {solver!r}: must be 'auto', 'clarabel' or 'slsqp'")
    mu = np.zeros(n1)
    mu[eq] = y[:ne]
    mu[upper] += y[ne:ne + nu]
    mu[lower] -= y[ne + nu:]
    phi = C @ w
    for j, c in enumerate(model.structure.connections, start=1):
        if c.kind == Kind.ELASTIC:
            mu[j] = c.stiffness * phi[j]     # the spring's moment
    return QPResult(w, mu, phi, solver, kkt_residuals(P, q, A, b, ne, w, y))


def _multipliers(P, q, A, b, w, ne):
    """Least-squares multipliers on the active set (for solvers that do not return them)."""
    slack = b - A @ w
    active = np.ones(len(b), bool)
    active[ne:] = slack[ne:] <= 1e-9 * max(1.0, np.abs(b).max(initial=1.0))
    y = np.zeros(len(b))
    if active.any():
        y[active] = np.linalg.lstsq(A[active].T, -(P @ w + q), rcond=None)[0]
    return y


def kkt_residuals(P, q, A, b, ne, w, y) -> dict[str, float]:
    """Relative KKT residuals of (w, y) for min 1/2 w'Pw + q'w s.t. A[:ne]w = b, A[ne:]w <= b."""
    grad = P @ w + q
    stat = grad + A.T @ y
    scale_f = max(np.abs(q).max(initial=0.0), np.abs(P @ w).max(initial=0.0), 1e-300)
    slack = b - A @ w
    scale_x = max(np.abs(b).max(initial=0.0), (abs(A) @ np.abs(w)).max(initial=0.0), 1e-300)
    prim = max(np.abs(slack[:ne]).max(initial=0.0), (-slack[ne:]).max(initial=0.0))
    # The scale of a multiplier: the largest one, but never less than the force scale over the
    # constraint rows' scale. Dividing by the largest multiplier alone would turn round-off
    # multipliers (1e-15, when no stop is active) into residuals of order one.
    amax = float(abs(A).max()) if A.shape[0] else 0.0
    amax = amax or 1.0
    ymax = max(np.abs(y).max(initial=0.0), scale_f / amax, 1e-300)
    dual = max(0.0, (-y[ne:]).max(initial=0.0)) / ymax
    comp = np.abs(y[ne:] * slack[ne:]).max(initial=0.0) / max(ymax * scale_x, 1e-300)
    return {"stationarity": float(np.abs(stat).max() / scale_f), "primal": float(prim / scale_x),
            "dual": float(dual), "complementarity": float(comp)}
