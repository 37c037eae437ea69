"""One batch of cases solved: the function every backend runs (in-process, pool or Dask worker).

Each case is solved with ``pontoon.solver.solve`` from load factor 0 to 1.  Between two events
the response is linear in the load factor, so the extremes over the load path are at the events
(the states of ``Result.steps``) or at the end: the per-joint maxima below are exact, not sampled.

Row of a case (one per case; per-joint lists hold joints 1..n+1 in order):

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

from pontoon.model import Kind
from pontoon.sweep import cases as _cases
from pontoon.sweep.spec import Spec

SCALARS = ("case", "position", "magnitude", "sample", "events", "unlocks", "solves", "error",
           "max_displacement", "max_displacement_joint", "max_abs_moment", "max_moment_joint",
           "min_freeboard")
PER_JOINT = ("lock_positive", "lock_negative", "displacement", "displacement_max",
             "displacement_min", "moment", "moment_abs_max", "state", "ever_locked")


def joint_freeboard(structure) -> np.ndarray:
    """Freeboard height - draft at each joint 0..n: the lower of its (one or two) modules."""
    fb = np.array([m.height - m.draft for m in structure.modules])
    out = np.empty(structure.n + 1)
    out[0], out[-1] = fb[0], fb[-1]
    out[1:-1] = np.minimum(fb[:-1], fb[1:])
    return out


def _row(spec: Spec, case_id: int, solve) -> dict:
    c = _cases.case(spec, case_id)
    st = _cases.structure(spec, c)
    n1 = st.n + 1
    row = {"case": c.case, "position": c.position, "magnitude": c.magnitude, "sample": c.sample,
           "lock_positive": c.lock_positive.tolist(), "lock_negative": c.lock_negative.tolist()}
    try:
        result = solve(st, spec.formulation, spec.coefficients)
    except Exception as exc:      # recorded per case: one bad case does not stop a sweep
        nan = [float("nan")] * n1
        row.update(events=0, unlocks=0, solves=0, error=f"{type(exc).__name__}: {exc}",
                   displacement=nan, displacement_max=nan, displacement_min=nan, moment=nan,
                   moment_abs_max=nan, state=[0] * n1, ever_locked=[False] * n1,
                   max_displacement=float("nan"), max_displacement_joint=0,
                   max_abs_moment=float("nan"), max_moment_joint=0,
                   min_freeboard=float("nan"))
        return row
    zero = np.zeros((1, n1))                     # load factor 0: nothing moved yet
    w = np.concatenate([zero, [s.displacement for s in result.steps]])
    m = np.concatenate([zero, [s.moment for s in result.steps]])
    states = np.array([s.states for s in result.steps])
    hr = np.zeros(n1, bool)
    hr[1:-1] = [cn.kind == Kind.HINGED_RIGID for cn in st.connections]
    final = result.final
    wmax, mabs = w.max(axis=0), np.abs(m).max(axis=0)
    row.update(events=len(result.events),
               unlocks=sum(1 for e in result.events if e.change.startswith("unlock")),
               solves=int(result.solves), error="",
               displacement=final.displacement.tolist(), displacement_max=wmax.tolist(),
               displacement_min=w.min(axis=0).tolist(), moment=final.moment.tolist(),
               moment_abs_max=mabs.tolist(),
               state=np.where(hr, final.states, 0).astype(int).tolist(),
               ever_locked=(hr & (states != 0).any(axis=0)).tolist(),
               max_displacement=float(wmax.max()), max_displacement_joint=int(wmax.argmax()) + 1,
               max_abs_moment=float(mabs.max()), max_moment_joint=int(mabs.argmax()) + 1,
               min_freeboard=float((joint_freeboard(st) - wmax).min()))
    return row


def run_batch(spec: Spec, case_ids: list[int]) -> list[dict]:
    """Solve the cases ``case_ids`` of ``spec``: one row (a dict, see the module docstring) each."""
    from pontoon.solver import solve

    return [_row(spec, int(i), solve) for i in case_ids]
