"""The mats' fast load path (issue 11 for mats): one factorization kept across events.

The full mat path (pontoon.path.loadpath.load_path on pontoon.formulations.rigid_mat.RigidMat)
factors the Schur complement of the whole mat's active rows at every solve.  An event locks or
unlocks one slot, so its rows change by one; ``KeptRigidMat`` keeps the factorization of the
last refactorized set and solves every later set through a border of the rows changed since
(pontoon.formulations.schur_update: Woodbury with a capacitance matrix), refactorizing when the
border grows past ``max_border`` rows, when a slot inside a locked loop of the factorized set
is released (its row would bring the factor's regularization into the border), or when the
bordered solve's residual shows drift.  All else is the full path's code: the same load path
and event rules (``arrive``, ``resolve``, ``record_events``, Cycling), the same multiplier
rates (``increment_for``: the linear programme of pontoon.formulations.mat_rates over the same
undetermined rows), the same increments (the unique displacement rates, the multipliers solving
the same system to round-off).  The events and the end state are therefore the full path's up
to the round-off of the increments (the rates LP starts from the minimum-norm multipliers,
RigidMat._canonical, so that its choice does not follow the factor): tests/test_mat_fast.py
checks it on small mats and the benchmark's ``same`` column on 5 x 5 to 40 x 40 (a tie
decided by round-off could go either way, as it could for the full path itself under a
rescaling; on the 60 x 60 mat the LP's short steps amplify round-off to 6e-7 in the load
factors, 1.2e-7 for the full path against itself); the QP certifies the end state
(pontoon.checks.end_state).

Not the default (``mat_load_path``: 'auto' is the full path for mats).  Cost per solve: one
solve with the kept factor per iteration of the iterated regularization (2-5) and the probes
for the undetermined rows (3 x 3 columns), each plus products with the border
(O(rows x border)), instead of a sparse factorization (about 30 solves' worth); one solve per
newly changed row for its border column; a factorization every ``max_border`` changed rows and
at every release of a slot inside a locked loop.  The cost per event still grows with the mat
(a solve with the factor touches every row: about n log n for a 2-D grid; so do the assembly
of the active rows and the rates LP's scipy overhead), about as n^0.45 from 400 to 3 600
modules; no local window replaces the global solve, since an event's correction of the
increment is above round-off on every module of the mat (measured on 5 x 5 to 40 x 40:
benchmarks/mat_loadpath.py --reach); benchmarks/README.md has the measurements.
"""
from __future__ import annotations

import numpy as np
from threadpoolctl import threadpool_limits

from pontoon.errors import SingularSystemError
from pontoon.formulations.rigid_mat import RigidMat
from pontoon.formulations.schur_update import DRIFT, MAX_BORDER, KeptSchur
from pontoon.model.mat import Mat
from pontoon.path.loadpath import Path, Progress, load_path


class KeptRigidMat(RigidMat):
    """RigidMat whose increments come from a factorization kept across events (see the module
    docstring); ``stats``: factorizations, bordered solves, refactorizations forced by drift
    and by a released row of a locked loop (pontoon.formulations.schur_update.KeptSchur.borders)."""

    def __init__(self, mat: Mat, max_border: int = MAX_BORDER):
        super().__init__(mat)
        self.max_border = max_border
        self.kept: KeptSchur | None = None
        self.stats = {"factorizations": 0, "bordered": 0, "drift": 0, "loops": 0}

    def rates(self, mode: np.ndarray, compliance: np.ndarray):
        """As RigidMat.rates (same outputs, cached for the last modes), solved through the kept
        factorization where the border is narrow enough and the residual shows no drift."""
        mode = np.asarray(mode)
        key = mode.tobytes()
        if self._rates is not None and self._rates[0] == key:
            return self._rates[1]
        G, d, active = self.constraints(mode, compliance)
        ids = np.concatenate([np.arange(self.E), self.E + active])
        kinv = 1.0 / self.kdiag
        b = G @ (kinv * self.f)
        schur = lam = None
        if self.kept is not None:
            width = self.kept.border_width(ids)
            if width == 0:
                schur = self.kept.base
                lam = schur.solve(b)
            elif width <= self.max_border and not self.kept.borders(ids):
                self.stats["loops"] += 1             # a row of a locked loop released
            elif width <= self.max_border:
                self.stats["bordered"] += 1
                try:
                    schur = self.kept.bordered(ids, G, d)
                    lam = schur.solve(b)
                    drift = not schur.residual(lam, b) <= DRIFT      # NaN is drift too
                except SingularSystemError:          # a singular capacitance matrix
                    drift = True
                if drift:
                    self.stats["drift"] += 1
                    schur = None
        if schur is None:
            self.kept = KeptSchur(ids, G, kinv, d, 3 * self.E)
            self.stats["factorizations"] += 1
            schur = self.kept.base
            lam = schur.solve(b)
        u = kinv * (self.f - G.T @ lam)
        out = (u, lam, G, active, schur)
        self._rates = (key, out)
        return out


def mat_fast_load_path(model: RigidMat, keep_steps: bool = True, max_events: int | None = None,
                       progress: Progress | None = None) -> Path:
    """pontoon.path.loadpath.load_path on ``model`` with its increments from a kept
    factorization (a KeptRigidMat of the same mat if ``model`` is not one); ``stats`` of the
    Path: the model's counters.  BLAS runs on one thread here: the border's dense products are
    small (at most max_border columns), and OpenBLAS's threads cost more than they give on a
    shared machine (a 48 x 48 solve with 3 right-hand sides: 3.3 ms with 2 threads at load 7,
    87 us with one, measured)."""
    if not isinstance(model, KeptRigidMat):
        model = KeptRigidMat(model.mat)
    with threadpool_limits(1, user_api="blas"):
        path = load_path(model, keep_steps=keep_steps, max_events=max_events, progress=progress)
    path.stats = dict(model.stats)
    return path


def mat_load_path(mat: Mat, path: str = "auto", keep_steps: bool = True,
                  max_events: int | None = None, progress: Progress | None = None):
    """(model, Path) of ``mat``'s load path: ``path='fast'`` through a kept factorization
    (``mat_fast_load_path``), 'full' or 'auto' with a factorization per solve
    (pontoon.path.loadpath.load_path).  'auto' is the full path for mats: the fast one is
    not faster on every size measured (0.70 to 0.96 times the full path's speed on the 5 x 5
    to 20 x 20 benchmark mats, 1.34 and 1.27 on 40 x 40 and 60 x 60) and not exact by the
    issue's 1e-10 on the 60 x 60 mat (the same events, load factors up to 6e-7 apart, where
    the full path against itself with its regularization doubled differs by 1.2e-7: the
    rates LP's short steps amplify round-off; benchmarks/README.md)."""
    if path == "fast":
        model = KeptRigidMat(mat)
        return model, mat_fast_load_path(model, keep_steps, max_events, progress)
    model = RigidMat(mat)
    return model, load_path(model, keep_steps=keep_steps, max_events=max_events,
                            progress=progress)
