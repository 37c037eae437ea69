"""A convex QP, solved and checked: the engine of the independent end-state checks.

    minimise   1/2 x^T P x + q^T x
    subject to G x = h          (equalities: hinges, rigid joints, a symmetric half's axis)
               C x <= d         (inequalities: the stops of hinged-rigid joints)

Solved by Clarabel (an interior-point method), then *polished*: the inequalities that Clarabel
leaves at their bound are taken as equalities and the equality-constrained KKT system is solved
directly (sparse LU, or least squares when the active constraints are dependent, as locked loops
of a mat make them; then the multipliers of that exact point are refitted with the inequalities'
signs, by bounded least squares, since the minimum-norm ones may pull).  The polished point is kept only if its own KKT residuals are no worse than
Clarabel's.  Nothing of a QP solver is trusted: ``kkt`` are the residuals of the point returned,
computed here from P, q, G, h, C, d alone (``residuals``).

This module knows nothing of pontoons; pontoon.checks.qp_chain and pontoon.checks.mat_end_state
assemble the problems from the structures' input data.
"""
from __future__ import annotations

import warnings
from dataclasses import dataclass

import numpy as np
import scipy.linalg
import scipy.sparse as sp
import scipy.sparse.linalg as spla
from scipy.optimize import lsq_linear


@dataclass
class QP:
    """The problem: ``P`` (symmetric positive semi-definite), ``q``; equalities ``G x = h``;
    inequalities ``C x <= d`` (sparse matrices, numpy vectors)."""

    P: sp.csc_matrix
    q: np.ndarray
    G: sp.csr_matrix
    h: np.ndarray
    C: sp.csr_matrix
    d: np.ndarray


@dataclass
class QPSolution:
    """Minimiser ``x``, multipliers ``y`` of the equalities and ``z`` (>= 0) of the inequalities
    (stationarity P x + q + G^T y + C^T z = 0), the relative KKT residuals ``kkt`` and how the point
    was obtained (``method``: 'clarabel' or 'clarabel+polish')."""

    x: np.ndarray
    y: np.ndarray
    z: np.ndarray
    kkt: dict[str, float]
    method: str

    @property
    def worst(self) -> float:
        return max(self.kkt.values())


def residuals(qp: QP, x: np.ndarray, y: np.ndarray, z: np.ndarray) -> dict[str, float]:
    """Relative KKT residuals of (x, y, z).

    stationarity: |P x + q + G^T y + C^T z| over the force scale max(|q|, |P x|, |G^T y|, |C^T z|);
    primal: |G x - h| and max(C x - d, 0) over the size of the constraint terms |G| |x| + |h|;
    dual: max(-z, 0) and complementarity: |z_i (d - C x)_i|, both over (multiplier scale) x
    (constraint scale), the multiplier scale never below the force scale over the row scale (so
    that round-off multipliers of inactive stops are not residuals of order one).
    """
    P, q, G, h, C, d = qp.P, qp.q, qp.G, qp.h, qp.C, qp.d
    terms = [P @ x, q, G.T @ y, C.T @ z]
    stat = np.abs(sum(terms))
    force = max(max(np.abs(t).max(initial=0.0) for t in terms), 1e-300)
    geq = abs(G) @ np.abs(x) + np.abs(h)
    gin = abs(C) @ np.abs(x) + np.abs(d)
    size = max(geq.max(initial=0.0), gin.max(initial=0.0), 1e-300)
    slack = d - C @ x
    primal = max(np.abs(G @ x - h).max(initial=0.0), (-slack).max(initial=0.0)) / size
    rows = max(abs(G).max() if G.nnz else 0.0, abs(C).max() if C.nnz else 0.0) or 1.0
    mult = max(np.abs(y).max(initial=0.0), np.abs(z).max(initial=0.0), force / rows)
    dual = max(0.0, (-z).max(initial=0.0)) / mult
    comp = np.abs(z * slack).max(initial=0.0) / (mult * size)
    return {"stationarity": float(stat.max(initial=0.0) / force), "primal": float(primal),
            "dual": float(dual), "complementarity": float(comp)}


def _clarabel(qp: QP) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    import clarabel
    ne, ni = qp.G.shape[0], qp.C.shape[0]
    settings = clarabel.DefaultSettings()
    settings.verbose = False
    settings.tol_gap_abs = settings.tol_gap_rel = 1e-12
    settings.tol_feas = 1e-12
    settings.tol_ktratio = 1e-10
    settings.max_iter = 400
    A = sp.vstack([qp.G, qp.C]).tocsc()
    cones = ([clarabel.ZeroConeT(ne)] if ne else []) + ([clarabel.NonnegativeConeT(ni)] if ni else [])
    sol = clarabel.DefaultSolver(sp.triu(qp.P).tocsc(), qp.q, A, np.concatenate([qp.h, qp.d]),
                                 cones, settings).solve()
    x, s = np.array(sol.x), np.array(sol.z)
    if not np.all(np.isfinite(x)):
        raise ArithmeticError(f"Clarabel returned no finite point (status {sol.status})")
    return x, s[:ne], s[ne:]


def _polish(qp: QP, x: np.ndarray, z: np.ndarray):
    """Solve the KKT system with the inequalities that are (nearly) tight at ``x`` as equalities."""
    slack = qp.d - qp.C @ x
    scale = abs(qp.C) @ np.abs(x) + np.abs(qp.d) + 1e-300
    act = np.flatnonzero((slack <= 1e-7 * scale) & (z > 0))
    A = sp.vstack([qp.G, qp.C[act]]).tocsc()
    b = np.concatenate([qp.h, qp.d[act]])
    n, m = qp.P.shape[0], A.shape[0]
    K = sp.bmat([[qp.P, A.T], [A, None]], format="csc")
    rhs = np.concatenate([-qp.q, b])
    sol = None
    try:
        with np.errstate(all="ignore"), warnings.catch_warnings():
            warnings.simplefilter("ignore", spla.MatrixRankWarning)   # dependent rows: lstsq below
            sol = spla.spsolve(K, rhs)
        if not np.all(np.isfinite(sol)) or np.abs(K @ sol - rhs).max() > 1e-9 * max(
                np.abs(rhs).max(), 1e-300):
            sol = None
    except (RuntimeError, ValueError):
        sol = None
    if sol is None and n + m <= 4000:
        # dependent active constraints (a mat's locked loops): solve with an independent subset
        # of them (pivoted QR of A^T picks it); the point is the same, the multipliers of the
        # rows left out are 0 and are refitted below
        Ad = A.toarray()
        _, R, piv = scipy.linalg.qr(Ad.T, mode="economic", pivoting=True)
        rank = int((np.abs(np.diag(R)) > 1e-12 * abs(R[0, 0])).sum()) if R.size else 0
        keep = np.sort(piv[:rank])
        Ki = sp.bmat([[qp.P, A[keep].T], [A[keep], None]], format="csc")
        try:
            part = spla.spsolve(Ki, np.concatenate([-qp.q, b[keep]]))
        except (RuntimeError, ValueError):
            part = None
        if part is not None and np.all(np.isfinite(part)):
            sol = np.zeros(n + m)
            sol[:n] = part[:n]
            sol[n + keep] = part[n:]
        else:
            sol = np.linalg.lstsq(K.toarray(), rhs, rcond=None)[0]
    if sol is None:
        return None
    ne = qp.G.shape[0]
    x, y, za = sol[:n], sol[n:n + ne], sol[n + ne:]
    if (za < 0).any() and n + m <= 4000:
        # dependent active rows (a mat's locked loops): the least-squares multipliers are the
        # minimum-norm ones and may pull; the stationary point x is exact, so take multipliers
        # for it with the inequalities' signs (bounded least squares, an active-set method)
        M = sp.hstack([qp.G.T, qp.C[act].T]).toarray()
        lb = np.concatenate([np.full(ne, -np.inf), np.zeros(len(act))])
        fit = lsq_linear(M, -(qp.P @ x + qp.q), bounds=(lb, np.full(m, np.inf)), method="bvls")
        y, za = fit.x[:ne], fit.x[ne:]
    zz = np.zeros(qp.C.shape[0])
    zz[act] = za
    return x, y, zz


def solve(qp: QP) -> QPSolution:
    """Clarabel, then the active-set polish when it does at least as well (see module docstring)."""
    x, y, z = _clarabel(qp)
    best = QPSolution(x, y, z, residuals(qp, x, y, z), "clarabel")
    polished = _polish(qp, x, z)
    if polished is not None:
        cand = QPSolution(*polished, residuals(qp, *polished), "clarabel+polish")
        if cand.worst <= max(best.worst, 1e-12):
            best = cand
    return best
