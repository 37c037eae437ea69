"""Constrained equilibrium with a diagonal stiffness: K u + G^T lam = f, G u - D lam = t.

K is diagonal and positive (the hydrostatic springs of rigid modules, eq 3.46), so the
multipliers solve the Schur complement system S lam = G K^-1 f - t with S = G K^-1 G^T + D,
sparse, symmetric and positive semi-definite; the displacements follow as
u = K^-1 (f - G^T lam).  S is singular exactly when the active constraints are dependent (locked
or rigid connectors around a closed loop of modules): the displacements are still unique, the
multipliers are not.

No step needs a nonsingular matrix:

* ``SchurSolve`` factors S + delta I (sparse LU, SuperLU in symmetric mode with diagonal
  pivots; delta = 1e-10 times the largest diagonal entry) and iterates
  lam <- lam + (S + delta I)^-1 (b - S lam) (iterated regularization) until the residual stops
  falling.  Each step shrinks the error component of eigenvalue s by delta / (s + delta), so the
  residual reaches round-off in 2 to 5 steps (measured on 6 x 6 to 100 x 100 mats).  The
  dependent directions (the null space of S) are invisible to S and to u, but round-off in them
  is amplified by 1/delta (measured: 3e-15/delta relative), so lam is a solution, not yet the
  minimum-norm one.  The number of pivots of the factorization below 1e3 delta counts the
  dependent constraints (``nullity``).
* ``min_norm_multipliers`` then gives the minimum-norm lam with G^T lam = r exactly as
  lam = G v with (G^T G) v = r solved by the same iteration: every lam of that form lies in
  range(G), and round-off in v along null(G) is multiplied by G, which annihilates it.  Measured:
  the projection of the result onto range(G) changes it by round-off only.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp
from scipy.sparse.linalg import splu

from pontoon.errors import SingularSystemError

REGULARIZATION = 1e-10
MAX_STEPS = 60
NULL_PIVOT = 1e3
#: a probe entry above this (relative) marks a multiplier that statics does not fix
UNDETERMINED = 1e-7


def _factor(M: sp.spmatrix, what: str):
    scale = float(np.abs(M.diagonal()).max(initial=0.0)) or 1.0
    delta = REGULARIZATION * scale
    try:
        lu = splu((M + delta * sp.identity(M.shape[0], format="csc")).tocsc(),
                  permc_spec="MMD_AT_PLUS_A", diag_pivot_thresh=0.0,
                  options={"SymmetricMode": True})
    except RuntimeError as exc:
        raise SingularSystemError(f"{what} could not be factorized: {exc}") from None
    return lu, delta


def _iterate(M: sp.spmatrix, lu, b: np.ndarray) -> tuple[np.ndarray, int]:
    """Iterated regularization for the consistent system M x = b (M PSD); (x, steps)."""
    x = np.zeros_like(b)
    norm_b = float(np.abs(b).max(initial=0.0))
    if norm_b == 0.0:
        return x, 0
    r, best = b.copy(), np.inf
    for step in range(1, MAX_STEPS + 1):
        x += lu.solve(r)
        r = b - M @ x
        res = float(np.abs(r).max())
        if res <= 1e-15 * norm_b or res > 0.5 * best:
            break
        best = res
    if not np.all(np.isfinite(x)):
        raise SingularSystemError("mat constraint system is singular (non-finite multipliers)")
    return x, step


@dataclass
class SchurSolve:
    """The factorized Schur complement of one active set (see the module docstring)."""

    S: sp.csc_matrix
    lu: object
    delta: float
    nullity: int = 0
    steps: int = 0
    _undetermined: np.ndarray | None = None

    @classmethod
    def factor(cls, G: sp.csr_matrix, kinv: np.ndarray, D: np.ndarray) -> "SchurSolve":
        S = (G @ sp.diags(kinv) @ G.T + sp.diags(D)).tocsc()
        if S.shape[0] == 0:
            return cls(S, None, 0.0)
        lu, delta = _factor(S, "mat constraint system")
        nullity = int((np.abs(lu.U.diagonal()) < NULL_PIVOT * delta).sum())
        return cls(S, lu, delta, nullity)

    def solve(self, b: np.ndarray) -> np.ndarray:
        """A lam with S lam = b (b in range(S)); unique when ``nullity`` is 0."""
        if self.lu is None:
            return np.zeros(0)
        lam, self.steps = _iterate(self.S, self.lu, b)
        return lam

    def undetermined(self, probes: int = 3) -> np.ndarray:
        """The rows whose multiplier S does not fix: the support of null(S), found by inverse
        iteration with the regularized factor from ``probes`` seeded random vectors (each step
        multiplies a null component by 1/delta, one of eigenvalue s by 1/(s + delta); three
        steps).  Entries above UNDETERMINED of a probe's largest count; a row wrongly counted
        only enlarges the programme of pontoon.formulations.mat_rates, never changes it."""
        if not self.nullity:
            return np.zeros(0, dtype=np.int64)
        if self._undetermined is None:
            X = np.random.default_rng(0).standard_normal((self.S.shape[0], probes))
            for _ in range(3):
                X = self.lu.solve(X)
                X /= np.abs(X).max(axis=0)
            self._undetermined = np.flatnonzero(np.abs(X).max(axis=1) > UNDETERMINED)
        return self._undetermined


def min_norm_multipliers(G: sp.csr_matrix, r: np.ndarray, probes: int = 0):
    """The minimum-norm lam with G^T lam = r (r must lie in range(G^T): an equilibrium state),
    and ``probes`` null-space vectors of G^T (v - P v for unit-normal random v, P the
    projection onto range(G)), which show which components of lam are not determined."""
    if G.shape[0] == 0:
        return np.zeros(0), np.zeros((probes, 0))
    H = (G.T @ G).tocsc()
    lu, _ = _factor(H, "mat constraint system (G^T G)")
    v, _ = _iterate(H, lu, r)
    out = []
    for seed in range(1, probes + 1):
        w = np.random.default_rng(seed).standard_normal(G.shape[0])
        y, _ = _iterate(H, lu, G.T @ w)
        out.append(w - G @ y)
    return G @ v, np.array(out).reshape(probes, G.shape[0])


def independent_rows(A: sp.spmatrix) -> np.ndarray:
    """Indices of a maximal set of linearly independent rows of ``A``: the rows whose pivot in
    the regularized symmetric factorization of A A^T stays above NULL_PIVOT delta (elimination
    with diagonal pivots is Cholesky: a pivot vanishes exactly when its row lies in the span of
    the rows eliminated before it)."""
    A = sp.csr_matrix(A)
    if A.shape[0] == 0:
        return np.zeros(0, dtype=np.int64)
    M = (A @ A.T).tocsc()
    lu, delta = _factor(M, "row independence (A A^T)")
    small = np.abs(lu.U.diagonal()) < NULL_PIVOT * delta
    return np.sort(np.argsort(lu.perm_r)[~small])
