"""pontoon.formulations.schur against numpy's dense linear algebra (an independent computation):
the minimum-norm multipliers, the null-space probes, the independent rows, and the error paths
no mapped test executed (the coverage map of d909b0a): an empty constraint set, a factorization
SuperLU refuses, an iteration that does not stay finite."""
from __future__ import annotations

import numpy as np
import pytest
import scipy.sparse as sp

from pontoon.errors import SingularSystemError
from pontoon.formulations import schur

#: a rank-2 G^T of 4 multipliers (row 3 = row 1 + row 2, row 4 = 2 row 1): a closed loop's
#: dependent rows in miniature
G = sp.csr_matrix(np.array([[1.0, 0.0, 2.0], [0.0, 1.0, -1.0], [1.0, 1.0, 1.0],
                            [2.0, 0.0, 4.0]]))


def test_the_minimum_norm_multipliers_are_the_pseudo_inverse_s_and_the_probes_are_null():
    rng = np.random.default_rng(7301)
    lam0 = rng.standard_normal(4)
    r = G.T @ lam0                                    # in range(G^T): an equilibrium state
    lam, probes = schur.min_norm_multipliers(G, r, probes=2)
    expected = np.linalg.pinv(G.toarray().T) @ r      # the minimum-norm solution of G^T x = r
    assert lam == pytest.approx(expected, abs=1e-12)
    assert probes.shape == (2, 4)
    assert np.abs(G.T @ probes.T).max() < 1e-12      # each probe in null(G^T)
    assert np.linalg.norm(probes, axis=1).min() > 0.1
    lam_only, none = schur.min_norm_multipliers(G, r)
    assert lam_only == pytest.approx(expected, abs=1e-12) and none.shape == (0, 4)


def test_no_constraint_rows_give_no_multipliers_and_no_independent_rows():
    lam, probes = schur.min_norm_multipliers(sp.csr_matrix((0, 3)), np.zeros(3), probes=2)
    assert lam.shape == (0,) and probes.shape == (2, 0)
    rows = schur.independent_rows(sp.csr_matrix((0, 3)))
    assert rows.shape == (0,) and rows.dtype == np.int64


def test_the_independent_rows_span_the_rows_with_none_to_spare():
    A = G.toarray()
    rows = schur.independent_rows(G)
    assert len(rows) == np.linalg.matrix_rank(A) == 2
    assert np.linalg.matrix_rank(A[rows]) == 2 and list(rows) == sorted(rows)
    assert list(schur.independent_rows(sp.identity(3, format="csr"))) == [0, 1, 2]


def test_a_matrix_superlu_cannot_factor_is_a_singular_system_named_with_its_reason():
    """M + delta I exactly singular (M's eigenvalue -delta: not the PSD matrices of the
    solver, whose regularized factor always exists): SuperLU's RuntimeError becomes one
    SingularSystemError naming what was factored."""
    b = 1.0 + schur.REGULARIZATION                      # M = [[1, b], [b, 1]]: eigenvalue 1 - b
    M = sp.csc_matrix(np.array([[1.0, b], [b, 1.0]]))
    with pytest.raises(SingularSystemError) as info:
        schur._factor(M, "the test matrix")
    assert str(info.value).startswith("the test matrix could not be factorized: ")
    assert "singular" in str(info.value)


def test_multipliers_that_do_not_stay_finite_are_a_singular_system():
    s = schur.SchurSolve.factor(G[:2], np.ones(3), np.zeros(2))
    assert s.nullity == 0 and s.undetermined().shape == (0,)
    lam = s.solve(np.array([1.0, 2.0]))
    S = (G[:2] @ G[:2].T).toarray()
    assert lam == pytest.approx(np.linalg.solve(S, [1.0, 2.0]), rel=1e-12)
    with pytest.raises(SingularSystemError) as info:
        s.solve(np.array([1.0, np.nan]))
    assert str(info.value) == "mat constraint system is singular (non-finite multipliers)"


def test_a_singular_capacitance_matrix_is_a_singular_system():
    """schur_update.BorderedSchur: a border whose capacitance matrix Z = -B^T W is singular
    (here B^T W = 0: two removed rows whose border columns the base factor maps to nothing)
    makes LAPACK warn of an exactly singular matrix; that is one SingularSystemError, so the
    caller refactorizes, not a factor with a zero pivot used later."""
    import types

    from pontoon.formulations import schur_update
    kept = types.SimpleNamespace(base=types.SimpleNamespace(delta=1e-10), kinv=np.ones(3))
    S = schur_update._Operator(G, np.ones(3), np.zeros(4))
    keep = (np.arange(2), np.arange(2))
    with pytest.raises(SingularSystemError) as info:
        schur_update.BorderedSchur(kept, S, keep, np.zeros(0, int), np.zeros((4, 2)),
                                   np.zeros((2, 2)), sp.csr_matrix((0, 3)))
    assert str(info.value).startswith("mat capacitance matrix: ")
    assert "singular" in str(info.value).lower()
    ok = schur_update.BorderedSchur(kept, S, keep, np.zeros(0, int), np.zeros((4, 2)),
                                    -np.eye(2), sp.csr_matrix((0, 3)))
    assert ok.Z is not None and ok.size == 4


def test_a_free_slot_on_its_stop_with_a_round_off_rate_outward_is_settled():
    """rigid_mat.RigidMat._settle: a free hinged-rigid slot at its stop (to 1e-12 of it, either
    side) whose outward rate is at most SETTLE = 1e-9 of the largest hinged-rigid rate is not
    turning: its rate is zeroed.  A slot off its stop, turning inward, locked, not hinged-rigid,
    or turning faster keeps its rate."""
    import types

    from pontoon.formulations.rigid_mat import SETTLE, RigidMat
    from pontoon.model.states import Slots
    assert SETTLE == 1e-9
    lock = 0.01
    n = 11
    slots = Slots(base=np.zeros(n, int), compliance=np.zeros(n),
                  hinged_rigid=np.array([True] * 10 + [False]),
                  lock_positive=np.full(n, lock), lock_negative=np.full(n, lock))
    tiny = 0.5e-9       # the largest hinged-rigid rate is 2.0: the cut is 2e-9 (included)
    dphi = np.array([tiny, tiny, -tiny, -tiny, 2e-9, tiny, -tiny, 2.0, 3e-9, -tiny, 5.0])
    phi = np.array([lock, lock * (1 - 0.5e-12), -lock, -lock * (1 - 0.5e-12), lock,
                    lock * 0.99, lock, lock, lock, 0.0, lock])
    states = np.zeros(n, int)
    out = dphi.copy()
    RigidMat._settle(types.SimpleNamespace(slots=slots), out, states, phi)
    expected = dphi.copy()
    expected[:5] = 0.0             # on the stop (exactly, or within 1e-12) turning outward
    assert out.tolist() == expected.tolist()
    locked = dphi.copy()
    RigidMat._settle(types.SimpleNamespace(slots=slots), locked, np.ones(n, int), phi)
    assert locked.tolist() == dphi.tolist()


def test_the_iterated_regularization_counts_its_steps():
    """schur's module docstring: the residual reaches round-off in 2 to 5 steps; a zero
    right-hand side takes none (its solution is 0 at once).  Each step shrinks the error by
    delta / (s + delta) (delta = 1e-10 |S|): on this well-conditioned 2 x 2 S, 1e-10 after the
    first step, round-off after the second, so exactly 2."""
    s = schur.SchurSolve.factor(G[:2], np.ones(3), np.zeros(2))
    assert s.solve(np.zeros(2)).tolist() == [0.0, 0.0] and s.steps == 0
    s.solve(np.array([1.0, 2.0]))
    assert s.steps == 2
