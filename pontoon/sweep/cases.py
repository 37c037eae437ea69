"""The cases of a sweep: case id -> (position, magnitude, lock angles) -> the structure to solve.

A case is fixed by its id alone (0 .. spec.total-1), whichever process builds it and in whatever
batch: a grid enumerates position (slowest), magnitude, lock sample (fastest); a random sweep
seeds one generator per case from (seed, case id).  Lock sample ``s`` of a grid draws from its
own generator (seed, s), so every load case of a grid meets the same lock-angle samples.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from pontoon.sweep.layouts import layout_of
from pontoon.sweep.spec import Spec

_GRID, _RANDOM = 0, 1     # generator streams: grid lock samples, random cases


@dataclass(frozen=True)
class Case:
    """One case: ``case`` id, ``position`` (1-based module or joint), ``magnitude``, lock
    ``sample`` (the grid's sample number; the case id in a random sweep) and the lock angles
    (radians) per rotation slot (a chain's joints 0..n; a mat's 2 slots per connector), NaN
    where a slot is not hinged-rigid."""

    case: int
    position: int
    magnitude: float
    sample: int
    lock_positive: np.ndarray
    lock_negative: np.ndarray


def _rng(seed: int, stream: int, index: int) -> np.random.Generator:
    return np.random.default_rng(np.random.SeedSequence([seed, stream, index]))


def draw_locks(spec: Spec, rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    """Lock angles per slot: nominal + e at the slots of ``spec.locks`` (see LockTolerance)."""
    layout = layout_of(spec.base)
    pos, neg = layout.nominal_locks()
    t = spec.locks
    if t is None or t.tolerance == 0:
        return pos, neg
    joints = layout.unit_slots(t.joints)
    shape = (len(joints), 1 if t.sides == "same" else 2)
    if t.distribution == "uniform":
        e = rng.uniform(-1.0, 1.0, shape)
    else:
        e = rng.standard_normal(shape)
        out = np.abs(e) > t.truncate
        while out.any():                      # truncated normal: redraw beyond the cut
            e[out] = rng.standard_normal(int(out.sum()))
            out = np.abs(e) > t.truncate
    e = e * t.tolerance
    ep, en = e[:, 0], e[:, -1]
    if t.relative:
        ep, en = ep * pos[joints], en * neg[joints]
    pos[joints] += ep
    neg[joints] += en
    return pos, neg


def case(spec: Spec, case_id: int) -> Case:
    """The case ``case_id`` of ``spec``."""
    if not 0 <= case_id < spec.total:
        raise IndexError(f"case {case_id} is not in 0..{spec.total - 1}")
    ld = spec.load
    if spec.mode == "random":
        rng = _rng(spec.seed, _RANDOM, case_id)
        position = ld.positions[int(rng.integers(len(ld.positions)))]
        if ld.magnitude_range is not None:
            magnitude = float(rng.uniform(*ld.magnitude_range))
        else:
            magnitude = ld.magnitudes[int(rng.integers(len(ld.magnitudes)))]
        pos, neg = draw_locks(spec, rng)
        return Case(case_id, position, magnitude, case_id, pos, neg)
    samples = spec.locks.samples if spec.locks else 1
    s = case_id % samples
    m = (case_id // samples) % len(ld.magnitudes)
    p = case_id // (samples * len(ld.magnitudes))
    pos, neg = draw_locks(spec, _rng(spec.seed, _GRID, s))
    return Case(case_id, ld.positions[p], float(ld.magnitudes[m]), s, pos, neg)


def structure(spec: Spec, c: Case):
    """The base structure with the moving load of case ``c`` and its lock angles."""
    units = spec.locks.joints if spec.locks is not None else ()
    return layout_of(spec.base).with_case(spec.load.kind, c.position, c.magnitude,
                                          spec.load.keep_base_loads, units, c.lock_positive,
                                          c.lock_negative)
