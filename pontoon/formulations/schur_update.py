"""The Schur complement of a mat's active rows, factorized once and updated by a border
(Woodbury / capacitance matrix) as slots lock and unlock (issue 11 for mats).

pontoon.formulations.schur solves S lam = b with S = G K^-1 G^T + D over the active rows of
one set of slot modes, by iterated regularization with a factor of M = S + delta I.  An event of
the load path locks or unlocks one slot: one row joins or leaves the active set.  Here a factor
of M0 = S0 + delta0 I for a *base* set A0 is kept, and M = S_A + delta0 I for the current set A
is solved exactly through the bordered system over the rows A0, the added rows Q = A \\ A0
(unknowns y_Q) and one multiplier s_j per removed row j in R = A0 \\ A::

    [ M0    C     E_R ] [x ]   [b_P]      C = S(A0, Q)  (the coupling of the added rows),
    [ C^T   M_QQ  0   ] [y_Q] = [b_Q]     M_QQ = S(Q, Q) + delta0 I,
    [ E_R^T 0     0   ] [s ]   [ 0 ]      E_R: the unit columns of the removed rows,

(b_P is b on the kept rows and 0 on the removed ones): the last block row holds x_j = 0, and
s_j absorbs row j's equation, so (x on the kept rows, y_Q) solves M x = b.  With the border
B = [C, E_R] (|A0| x k, k = |Q| + |R|) and W = M0^-1 B (one solve with the kept factor per
border column, computed once per changed row and kept until the next refactorization), the
capacitance matrix Z = blockdiag(M_QQ, 0) - B^T W (k x k, dense) gives

    y = Z^-1 ([b_Q; 0] - W^T b_P),     x = M0^-1 b_P - W y.

Which changes a border can take: an added row's column S(A0, q) = G_A0 K^-1 g_q lies in
range(S0), orthogonal to null(S0), and so does a removed row's unit column where the row's
multiplier is determined in the base; M0^-1 of either is bounded by 1 / (the smallest nonzero
eigenvalue of S0).  A removed row inside a locked loop of the base (a row of the support of
null(S0), SchurSolve.undetermined) has a unit column along null(S0): M0^-1 amplifies it by
1 / delta0 = 1e10 / |S0|, the capacitance matrix holds 1/delta0 terms whose differences carry
the answer, and round-off of 1e-16 / delta0 relative remains in it.  Measured on a 6 x 6 mat
with every slot locked and 6 slots of its loops released: the probes of the undetermined rows
then find |S x| / |x| of 1e-9 instead of 2e-18 (a fresh factorization), on the threshold of
the null test, and steps of the probes' iteration made it worse.  Such a set is not bordered:
``KeptSchur.borders`` says no and the caller refactorizes (an unlock inside a locked loop).

A solve costs one solve with the kept factor, two products with W (O(|A0| k)) and a k x k
solve, instead of a factorization (about 30 solves' worth, measured on 20 x 20 to 100 x 100
benchmark mats).  The iterated regularization around M (pontoon.formulations.schur._iterate)
uses the exact S_A for its residual, so the multipliers it returns solve S_A lam = b to the same
round-off as a fresh factorization (1e-15 relative, measured); M0's near-null directions
(delta0 ~ 1e-10 |S|) amplify round-off in the border by up to 1/delta0, which the iteration
removes (it is a preconditioner there, not the answer).  A residual above DRIFT after the
iteration, or a border wider than ``max_border`` rows, makes the caller refactorize at the
current set (``KeptSchur.for_rows``).

Where the current rows are dependent (locked loops) the factor's pivots of the current S are
not at hand; ``nullity`` is found by the same inverse iteration that finds the undetermined
rows (SchurSolve.undetermined: three seeded probes, three steps): a probe that S maps to
below NULL_PIVOT * delta0 of itself (an eigenvalue of S below the threshold at which
SchurSolve counts a pivot as null) lies in null(S).  The iteration's first step is
X <- M^-1 X, its other two X <- delta0 M^-1 X computed as X - M^-1 (S X) (the same steps in
exact arithmetic): through the border, M^-1 X carries errors of ~1e-16 / delta0 = 1e-6 of its
null-space part in every other direction, which the plain steps regenerate at each step
(measured on the 40 x 40 benchmark mat: rows at 1.2e-7 of a probe, above UNDETERMINED, that a
fresh factorization puts at 6e-14, after 3, 6 or 10 steps alike); in the difference form the
error is relative to |S X|, which the first step has made small.
"""
from __future__ import annotations

import warnings

import numpy as np
import scipy.linalg as la
import scipy.sparse as sp

from pontoon.errors import SingularSystemError
from pontoon.formulations.schur import NULL_PIVOT, UNDETERMINED, SchurSolve, _iterate

#: a bordered solve whose residual stays above this (relative to |b|) after the iteration is
#: drift: the caller refactorizes (a fresh factorization reaches 1e-15, measured)
DRIFT = 1e-13
#: refactorize when the border (rows added and removed since the last factorization) is wider
MAX_BORDER = 48


class _Operator:
    """S_A as a product ``S @ x = G (K^-1 G^T x) + D x`` (no matrix formed)."""

    def __init__(self, G: sp.csr_matrix, kinv: np.ndarray, d: np.ndarray):
        self.G, self.GT, self.kinv, self.d = G, G.T.tocsr(), kinv, d
        self.shape = (G.shape[0], G.shape[0])

    def __matmul__(self, x: np.ndarray) -> np.ndarray:
        if x.ndim == 1:
            return self.G @ (self.kinv * (self.GT @ x)) + self.d * x
        return self.G @ (self.kinv[:, None] * (self.GT @ x)) + self.d[:, None] * x


class _Inverse:
    """``solve(r)``: what pontoon.formulations.schur._iterate asks of a factor."""

    def __init__(self, apply):
        self.solve = apply


class BorderedSchur:
    """The solve of S_A lam = b for the current active rows through the kept factor of the
    base rows and a border (see the module docstring); the interface of SchurSolve (``solve``,
    ``nullity``, ``undetermined``, ``steps``, ``delta``)."""

    def __init__(self, kept: "KeptSchur", S: _Operator, keep: tuple[np.ndarray, np.ndarray],
                 add: np.ndarray, W: np.ndarray, BtW: np.ndarray, GQ: sp.csr_matrix):
        self.kept, self.S, self.delta = kept, S, kept.base.delta
        self.steps = 0
        self._undetermined: np.ndarray | None = None
        self._nullity: int | None = None
        self.size = S.shape[0]
        self.keep_cur, self.keep_base = keep      # current row keep_cur[i] is base row keep_base[i]
        self.add_cur, self.nq = add, len(add)     # the added rows: the first nq border columns
        self.W = W
        k = W.shape[1]
        Z = -BtW
        if self.nq:
            Z[:self.nq, :self.nq] += (GQ @ sp.diags(kept.kinv) @ GQ.T).toarray() \
                + self.delta * np.eye(self.nq)
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("error", la.LinAlgWarning)     # singular: refactorize
                self.Z = la.lu_factor(0.5 * (Z + Z.T), check_finite=False) if k else None
        except (ValueError, la.LinAlgError, la.LinAlgWarning) as exc:
            raise SingularSystemError(f"mat capacitance matrix: {exc}") from None
        self.inverse = _Inverse(self._apply)

    # -- M^-1 through the border ----------------------------------------------------------------
    def _apply(self, b: np.ndarray) -> np.ndarray:
        """M^-1 b for the current rows (b: one vector or columns)."""
        kept = self.kept
        bP = np.zeros((kept.size,) + b.shape[1:])
        bP[self.keep_base] = b[self.keep_cur]
        x0 = kept.base.lu.solve(bP)
        out = np.empty_like(b, dtype=float)
        if self.Z is None:
            out[self.keep_cur] = x0[self.keep_base]
            return out
        rhs = -(self.W.T @ bP)
        rhs[:self.nq] += b[self.add_cur]
        y = la.lu_solve(self.Z, rhs, check_finite=False)
        xP = x0 - self.W @ y
        out[self.keep_cur] = xP[self.keep_base]
        out[self.add_cur] = y[:self.nq]
        return out

    def solve(self, b: np.ndarray) -> np.ndarray:
        """A lam with S lam = b (b in range(S)), by iterated regularization with M^-1 through
        the border; the caller checks ``residual`` (drift)."""
        lam, self.steps = _iterate(self.S, self.inverse, b)
        return lam

    def residual(self, lam: np.ndarray, b: np.ndarray) -> float:
        """|b - S lam| relative to |b|."""
        nb = float(np.abs(b).max(initial=0.0))
        return float(np.abs(b - self.S @ lam).max(initial=0.0)) / nb if nb else 0.0

    # -- what SchurSolve's factor gives: nullity and the undetermined rows -----------------------
    def _probe(self) -> None:
        if self.nq == 0 and self.kept.base.nullity == 0:
            # rows removed from independent rows stay independent: nothing to probe
            self._nullity, self._undetermined = 0, np.zeros(0, dtype=np.int64)
            return
        X = np.random.default_rng(0).standard_normal((self.size, 3))
        X = self._apply(X)
        X /= np.abs(X).max(axis=0)
        for _ in range(2):
            X -= self._apply(self.S @ X)        # delta M^-1 X, as X - M^-1 S X
            X /= np.abs(X).max(axis=0)
        ratio = np.abs(self.S @ X).max(axis=0)        # |S x| for |x| = 1: in null(S) if small
        null = ratio < NULL_PIVOT * self.delta
        self._nullity = int(null.sum())
        self._undetermined = (np.flatnonzero(np.abs(X).max(axis=1) > UNDETERMINED)
                              if self._nullity else np.zeros(0, dtype=np.int64))

    @property
    def nullity(self) -> int:
        """1 or more where the current rows are dependent (probes in null(S)), else 0."""
        if self._nullity is None:
            self._probe()
        return self._nullity

    def undetermined(self, probes: int = 3) -> np.ndarray:
        """The rows whose multiplier S does not fix (as SchurSolve.undetermined)."""
        if self._nullity is None:
            self._probe()
        return self._undetermined


class KeptSchur:
    """A factorization of the Schur complement of base rows ``ids`` (global row numbers: heave
    rows 0..E-1, slot s at E + s) kept across events, and the border columns computed so far."""

    def __init__(self, ids: np.ndarray, G: sp.csr_matrix, kinv: np.ndarray, d: np.ndarray,
                 rows_total: int):
        self.ids, self.kinv = ids, kinv
        self.size = len(ids)
        self.G = G
        self.base = SchurSolve.factor(G, kinv, d)
        self.pos = np.full(rows_total, -1, dtype=np.int64)
        self.pos[ids] = np.arange(len(ids))
        self._cols: dict[int, np.ndarray] = {}
        #: the base rows whose multiplier the base does not fix (the support of null(S0))
        self.loose = np.zeros(rows_total, bool)
        if self.base.nullity:
            self.loose[ids[self.base.undetermined()]] = True

    def removed(self, ids: np.ndarray) -> np.ndarray:
        """The base rows that the current rows ``ids`` (sorted global numbers) lack."""
        mark = np.zeros(len(self.pos), bool)
        mark[ids] = True
        return self.ids[~mark[self.ids]]

    def borders(self, ids: np.ndarray) -> bool:
        """Whether the current rows ``ids`` can be solved through a border: no removed row lies
        in a locked loop of the base (``loose``), where its unit column would carry M0's
        1 / delta0 amplification into the capacitance matrix and cancel it there (see the
        module docstring)."""
        return not self.loose[self.removed(ids)].any()

    def _columns(self, gids: np.ndarray, GQ: sp.csr_matrix | None) -> list[np.ndarray]:
        """M0^-1 of the border columns of the global rows ``gids``: S(A0, q) of an added row
        (``GQ``: their rows of G) or the unit column of a removed base row (``GQ`` None); each
        solved once (one solve with the kept factor for all new ones) and cached until the
        next factorization."""
        new = [i for i, g in enumerate(gids) if int(g) not in self._cols]
        if new:
            if GQ is None:
                B = np.zeros((self.size, len(new)))
                B[self.pos[gids[new]], np.arange(len(new))] = 1.0
            else:
                B = (self.G @ sp.diags(self.kinv) @ GQ[new].T).toarray()
            X = self.base.lu.solve(B)
            for c, i in enumerate(new):
                self._cols[int(gids[i])] = X[:, c].copy()
        return [self._cols[int(g)] for g in gids]

    def _border_T(self, GQ: sp.csr_matrix, rem_ids: np.ndarray) -> sp.csr_matrix:
        """B^T (k x |A0|, sparse): the couplings S(Q, A0) and the unit rows of the removed
        rows."""
        r = len(rem_ids)
        E = sp.csr_matrix((np.ones(r), (np.arange(r), self.pos[rem_ids])), shape=(r, self.size))
        return sp.vstack([GQ @ sp.diags(self.kinv) @ self.G.T, E], format="csr")

    def bordered(self, ids: np.ndarray, G: sp.csr_matrix, d: np.ndarray) -> BorderedSchur:
        """The solve for the current rows ``ids`` (sorted global numbers; G and D of them)."""
        in_base = self.pos[ids] >= 0
        keep_cur = np.flatnonzero(in_base)
        add_cur = np.flatnonzero(~in_base)
        rem_ids = self.removed(ids)
        GQ = G[add_cur]
        cols = self._columns(ids[add_cur], GQ) + self._columns(rem_ids, None)
        W = np.stack(cols, 1) if cols else np.zeros((self.size, 0))
        return BorderedSchur(self, _Operator(G, self.kinv, d),
                             (keep_cur, self.pos[ids[keep_cur]]), add_cur, W,
                             np.asarray(self._border_T(GQ, rem_ids) @ W), GQ)

    def border_width(self, ids: np.ndarray) -> int:
        """Rows added and removed between the base rows and ``ids``."""
        return len(np.setxor1d(ids, self.ids, assume_unique=True))
