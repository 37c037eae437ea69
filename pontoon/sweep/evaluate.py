"""One batch of cases solved: the function every backend runs (in-process, pool or Dask worker).

Each case is solved with ``pontoon.solver.solve`` from load factor 0 to 1.  Between two events
the response is linear in the load factor, so the extremes over the load path are at the events
(the states of ``Result.steps``) or at the end: the per-joint maxima below are exact, not sampled.

Row of a case (one per case; "per joint" lists hold a chain's joints 1..n+1 in order; for a mat
(pontoon.sweep.layouts) the displacements are per module (heave) and the lock angles, moments
and states per rotation slot, two per connector):

- ``case``, ``position``, ``magnitude``, ``sample``: what the case is (pontoon.sweep.cases);
- ``events``, ``unlocks``, ``solves``: the load path's size; ``error``: "" or why it failed
  (a case that fails is recorded as such, with NaN results, and the sweep goes on);
- ``lock_positive``, ``lock_negative``: the lock angles used (rad; NaN where not hinged-rigid);
- ``displacement``: final joint displacement (length, + down); ``displacement_max`` and
  ``displacement_min``: its largest and smallest value over the load path (the min is the
  largest uplift, negative); ``moment``: final joint moment (sagging +), ``moment_abs_max``:
  largest |moment| over the path; ``state``: final JointState (-1, 0, +1); ``ever_locked``:
  the joint locked at some point of the path;
- ``max_displacement`` and ``max_displacement_joint``, ``max_abs_moment`` and
  ``max_moment_joint`` (1-based), ``min_freeboard``: the least freeboard (height - draft - w)
  over joints and load path, with each joint taking the lower freeboard of its two modules.
"""
from __future__ import annotations

import numpy as np

from pontoon.sweep import cases as _cases
from pontoon.sweep.layouts import layout_of
from pontoon.sweep.spec import Spec

SCALARS = ("case", "position", "magnitude", "sample", "events", "unlocks", "solves", "error",
           "max_displacement", "max_displacement_joint", "max_abs_moment", "max_moment_joint",
           "min_freeboard")
PER_JOINT = ("lock_positive", "lock_negative", "displacement", "displacement_max",
             "displacement_min", "moment", "moment_abs_max", "state", "ever_locked")


def _row(spec: Spec, case_id: int, solve) -> dict:
    c = _cases.case(spec, case_id)
    st = _cases.structure(spec, c)
    layout = layout_of(st)
    n1, slots = layout.points(), len(c.lock_positive)
    row = {"case": c.case, "position": c.position, "magnitude": c.magnitude, "sample": c.sample,
           "lock_positive": c.lock_positive.tolist(), "lock_negative": c.lock_negative.tolist()}
    try:
        result = solve(st, spec.formulation, spec.coefficients)
    except Exception as exc:      # recorded per case: one bad case does not stop a sweep
        nan, snan = [float("nan")] * n1, [float("nan")] * slots
        row.update(events=0, unlocks=0, solves=0, error=f"{type(exc).__name__}: {exc}",
                   displacement=nan, displacement_max=nan, displacement_min=nan, moment=snan,
                   moment_abs_max=snan, state=[0] * slots, ever_locked=[False] * slots,
                   max_displacement=float("nan"), max_displacement_joint=0,
                   max_abs_moment=float("nan"), max_moment_joint=0,
                   min_freeboard=float("nan"))
        return row
    w, m, states = layout.extract(result)
    w = np.concatenate([np.zeros((1, n1)), w])            # load factor 0: nothing moved yet
    m = np.concatenate([np.zeros((1, slots)), m])
    hr = layout.hinged_rigid_slots()
    wmax, mabs = w.max(axis=0), np.abs(m).max(axis=0)
    row.update(events=len(result.events),
               unlocks=sum(1 for e in result.events if e.change.startswith("unlock")),
               solves=int(result.solves), error="",
               displacement=w[-1].tolist(), displacement_max=wmax.tolist(),
               displacement_min=w.min(axis=0).tolist(), moment=m[-1].tolist(),
               moment_abs_max=mabs.tolist(),
               state=np.where(hr, states[-1], 0).astype(int).tolist(),
               ever_locked=(hr & (states != 0).any(axis=0)).tolist(),
               max_displacement=float(wmax.max()), max_displacement_joint=int(wmax.argmax()) + 1,
               max_abs_moment=float(mabs.max()), max_moment_joint=int(mabs.argmax()) + 1,
               min_freeboard=float((layout.freeboard(st) - wmax).min()))
    return row


def run_batch(spec: Spec, case_ids: list[int]) -> list[dict]:
    """Solve the cases ``case_ids`` of ``spec``: one row (a dict, see the module docstring) each."""
    from pontoon.solver import solve

    return [_row(spec, int(i), solve) for i in case_ids]
