"""The event-driven load path for hinged-rigid joints (thesis sections 4.1.8-4.1.10, figure 4.4).

The load grows proportionally, ``lambda * loads`` for lambda from 0 to 1.  Between events the
structure is linear, so each step solves one increment (the response to the whole load with the
current joint states, locked joints held at their stop) and finds the smallest step to the next
event:

* a FREE hinged-rigid joint locks when its relative rotation phi reaches +lock_positive or
  -lock_negative;
* a LOCKED joint unlocks when the moment its stop carries (mu >= 0 at the positive stop,
  mu <= 0 at the negative one) returns to zero: it would otherwise have to pull.

Unlike PONTOON (which tests a chord rotation against the stop) a joint unlocks at zero moment,
so a hinge never keeps a moment.  At an event every joint whose step ends within 1e-8 (relative
to the load factor) of the smallest one is critical (ties: symmetric joints).  The new states of the
critical joints are chosen so that the next rates are consistent (a newly locked joint's moment
grows into its stop, a newly opened joint turns away from it, a joint at a stop that stays free
turns inward) by deterministic pivoting (see ``_resolve``).  A path that revisits
(lambda, states), takes more zero-length steps than there are joints, or exceeds its event
budget stops with CyclingError.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable, Protocol

import numpy as np

from pontoon.errors import CyclingError
from pontoon.model.states import Event, Increment, JointState, Slots

TIE = 1e-8


class Formulation(Protocol):
    """What the load path needs of a formulation: its rotation ``slots`` and the linear response
    ``increment`` for given slot modes (and, optionally, ``commit(mode)`` when a step is taken)."""

    slots: Slots

    def increment(self, mode: np.ndarray, compliance: np.ndarray) -> Increment: ...


@dataclass
class Step:
    """The state at the end of one load step: ``load_factor``, ``states`` (JointState per joint),
    and the accumulated ``phi``, ``mu`` and output ``vector``."""

    load_factor: float
    states: np.ndarray
    phi: np.ndarray
    mu: np.ndarray
    vector: np.ndarray


@dataclass
class Path:
    events: list[Event] = field(default_factory=list)
    steps: list[Step] = field(default_factory=list)
    solves: int = 0

    @property
    def final(self) -> Step:
        return self.steps[-1]


def load_path(model: Formulation, keep_steps: bool = True,
              max_events: int | None = None) -> Path:
    """Follow the load from 0 to 1 through every lock and unlock; see the module docstring."""
    slots = model.slots
    hr, up, lo = slots.hinged_rigid, slots.lock_positive, slots.lock_negative
    size = slots.size
    states = np.zeros(size, dtype=int)
    lam = 0.0
    phi = np.zeros(size)
    mu = np.zeros(size)
    vec = None
    path = Path()
    budget = max_events if max_events is not None else 20 * (size) + 100
    seen: set = set()
    zero_steps = 0
    held = np.zeros(size, bool)

    def solve(s: np.ndarray) -> Increment:
        path.solves += 1
        mode, comp = slots.modes(s)
        return model.increment(mode, comp)

    commit = getattr(model, "commit", None)

    def accept(s: np.ndarray) -> None:
        if commit is not None:
            commit(slots.modes(s)[0])

    accept(states)
    inc = solve(states)
    while True:
        if vec is None:
            vec = np.zeros_like(inc.vector)
        steps = np.full(size, np.inf)
        sp = np.abs(inc.phi[hr]).max(initial=0.0) * 1e-12 + 1e-300
        sm = np.abs(inc.mu[hr]).max(initial=0.0) * 1e-12 + 1e-300
        free = hr & (states == JointState.FREE)
        with np.errstate(divide="ignore", invalid="ignore"):
            grow = free & (inc.phi > sp)
            steps[grow] = (up[grow] - phi[grow]) / inc.phi[grow]
            fall = free & (inc.phi < -sp)
            steps[fall] = (-lo[fall] - phi[fall]) / inc.phi[fall]
            side = states * np.sign(mu)            # +1: the stop pushes, -1: it pulls (held)
            pos = hr & (states == JointState.LOCKED_POSITIVE) & (inc.mu < -sm) & (~held | (side > 0))
            steps[pos] = -mu[pos] / inc.mu[pos]
            neg = hr & (states == JointState.LOCKED_NEGATIVE) & (inc.mu > sm) & (~held | (side > 0))
            steps[neg] = -mu[neg] / inc.mu[neg]
            back = held & (side < 0) & (states * inc.mu > sm)   # a held moment returns to 0
            steps[back] = -mu[back] / inc.mu[back]
        steps = np.maximum(steps, 0.0)
        dmin = steps.min(initial=np.inf)
        if lam + dmin >= 1.0 or not np.isfinite(dmin):
            d = 1.0 - lam
            phi, mu, vec = phi + d * inc.phi, mu + d * inc.mu, vec + d * inc.vector
            path.steps.append(Step(1.0, states.copy(), phi, mu, vec))
            return path
        phi, mu, vec = phi + dmin * inc.phi, mu + dmin * inc.mu, vec + dmin * inc.vector
        lam += dmin
        crit = [int(j) for j in np.flatnonzero((steps <= dmin + TIE * lam + 1e-14) | held)]
        at: dict[int, int] = {}
        for j in crit:
            if states[j] == 0:          # FREE
                target = up[j] if inc.phi[j] > 0 else -lo[j]
                phi[j] = target
                at[j] = 1 if target > 0 else -1
            else:
                if steps[j] <= dmin + TIE * lam + 1e-14:
                    mu[j] = 0.0
                at[j] = int(states[j])
        new_states, inc, now_held = _resolve(states, crit, at, held, solve, sp, sm)
        for j in crit:
            if new_states[j] != states[j]:
                sign = "+" if at[j] > 0 else "-"
                change = "lock" if new_states[j] != 0 else "unlock"
                path.events.append(Event(lam, j, f"{change} {sign}" + (" (held)" if j in now_held
                                                                       else "")))
        held = np.zeros(size, bool)
        held[list(now_held)] = True
        states = new_states
        accept(states)
        zero_steps = zero_steps + 1 if dmin <= 1e-14 else 0
        key = (round(lam, 12), tuple(states))
        if key in seen or zero_steps > size or len(path.events) > budget:
            raise CyclingError(f"the load path cycles at load factor {lam:.12g} after "
                               f"{len(path.events)} events (states revisit or no progress)")
        seen.add(key)
        if keep_steps:
            path.steps.append(Step(lam, states.copy(), phi.copy(), mu.copy(), vec.copy()))


def _violations(new: np.ndarray, crit: list[int], at: dict[int, int], inc: Increment,
                tol_phi: float, tol_mu: float, held: np.ndarray) -> list[int]:
    """Critical joints whose new state the rates of ``inc`` contradict (held locks excepted);
    a newly locked joint's moment must grow into its stop, a free joint at a stop
    must turn inward."""
    c = np.asarray(crit, dtype=int)
    st = new[c]
    side = np.fromiter((at[j] for j in crit), dtype=float, count=len(crit))
    bad = (((st == 1) & (inc.mu[c] < -tol_mu)) | ((st == -1) & (inc.mu[c] > tol_mu))
           | ((st == 0) & (side * inc.phi[c] > tol_phi)))
    bad &= ~(held[c] & (st != 0))
    return [int(j) for j in c[bad]]


def _resolve(states: np.ndarray, crit: list[int], at: dict[int, int], held: np.ndarray,
             solve: Callable, sp: float, sm: float):
    """Choose consistent new states for the critical joints (deterministic).

    The rate problem at an event is a linear complementarity problem over the critical joints,
    each either changing state or keeping it.  Start with every joint changing; while some joint
    contradicts its rates, toggle all contradicting joints (block principal pivoting) and, once a
    choice repeats, only the lowest-numbered one (Murty's least-index rule, finite for the convex
    rigid-module model).  Returns (states, increment, held joints).  If no choice is consistent
    (possible when the element shapes change with the joint states, as in the beam
    formulation), every critical joint is held at its stop; those whose stop would pull are
    'held': they keep their stop, do not unlock on their moment while it pulls, and are offered
    release at every later event.
    """
    tol_phi, tol_mu = 1e3 * sp, 1e3 * sm
    k = len(crit)
    flip = np.ones(k, bool)
    seen: set = set()
    single = False
    where = {j: i for i, j in enumerate(crit)}
    for _ in range(4 * k + 8):
        new = states.copy()
        for j, f in zip(crit, flip):
            if f:
                new[j] = at[j] if states[j] == 0 else 0      # FREE <-> locked at its stop
        key = flip.tobytes()
        if key in seen:
            if single:
                break
            single = True
        seen.add(key)
        if not flip.any() and not held.any():
            bad = crit[:1]
        else:
            inc = solve(new)
            bad = _violations(new, crit, at, inc, tol_phi, tol_mu, held)
            if not bad:
                keep = {j for j in crit if held[j] and new[j] != 0}
                return new, inc, {j for j in keep if new[j] * inc.mu[j] < -tol_mu or held[j]}
        for j in (bad[:1] if single else bad):
            flip[where[j]] ^= True
    new = states.copy()
    for j in crit:
        new[j] = at[j]
    inc = solve(new)
    pulls = {j for j in crit if new[j] * inc.mu[j] < -tol_mu}
    if not pulls:
        raise CyclingError(f"no consistent joint states for joints {[j + 1 for j in crit]} "
                           "(1-based): the path cannot continue")
    return new, inc, pulls | {j for j in crit if held[j]}
