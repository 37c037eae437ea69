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
turns inward) by deterministic pivoting (see ``resolve``).  A path that revisits
(lambda, states), takes more zero-length steps than there are joints, or exceeds its event
budget stops with CyclingError.

The rules are functions that both load paths call: this full path (one solve of the whole
structure per increment) and the fast path (pontoon.path.fast: local updates).  The per-slot
rules ``slot_step``, ``is_tied``, ``contradicts`` and ``cycles`` are scalar arithmetic that
numba compiles, once for arrays here (``event_steps``, from COMPILED_FROM slots up; numpy's
vectorize of the same functions below it) and once inside the fast path's kernel
(pontoon.path.fast_kernel): keep them scalar (no numpy calls, no Python objects).  ``arrive``, ``resolve``, ``record_events`` and ``Cycling``
work on the critical slots only, for both paths.
"""
from __future__ import annotations

import math
import sys
from dataclasses import dataclass, field
from functools import lru_cache
from typing import Callable, Hashable, Protocol

import numpy as np

from pontoon.errors import CyclingError
from pontoon.model.states import Event, Increment, JointState, Slots

TIE = 1e-8
#: a rate below REL_RATE times the largest rate of its kind is zero (no event from it)
REL_RATE = 1e-12
#: a critical joint's new state is contradicted by a rate beyond TOL_FACTOR times that threshold
TOL_FACTOR = 1e3

#: progress(events so far, load factor): called by both paths as the load grows
Progress = Callable[[int, float], None]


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


class Events(list):
    """The events of a path (a list of Event), and ``settled``: (load factor, slot, stop) of
    every held joint that ``resolve`` settled (its pulling moment returned to 0 and it stays
    locked), for the result's notes (:func:`rule_notes`)."""

    def __init__(self, *args):
        super().__init__(*args)
        self.settled: list[tuple[float, int, int]] = []


@dataclass
class Path:
    """A load path: its ``events``, the ``steps`` (the state after each event and at the end),
    ``solves`` (increments solved: the first and one per trial of ``resolve``) and ``stats``
    (path-specific counters: the fast path's windows and refreshes)."""

    events: list[Event] = field(default_factory=Events)
    steps: list[Step] = field(default_factory=list)
    solves: int = 0
    stats: dict = field(default_factory=dict)

    @property
    def final(self) -> Step:
        return self.steps[-1]


# -- the per-slot rules (scalar; compiled by numba for both paths) ------------------------------
def slot_step(hinged_rigid: bool, state: int, held: bool, phi: float, mu: float, dphi: float,
              dmu: float, up: float, lo: float, sp: float, sm: float) -> float:
    """Step of the load factor from the current state to this slot's next event (inf: none).

    ``phi``, ``mu``: the slot's accumulated rotation and moment; ``dphi``, ``dmu``: their rates
    (the increment); ``up``, ``lo``: its stops; ``sp``, ``sm``: rates below these are zero.  A
    free joint locks at a stop it turns towards; a locked joint unlocks when its moment, turning
    against the stop, reaches 0; a held joint (whose stop pulls, see ``resolve``) is released
    when its pulling moment returns to 0.  Never negative."""
    if not hinged_rigid:
        return math.inf
    step = math.inf
    if state == 0:
        if dphi > sp:
            step = (up - phi) / dphi
        elif dphi < -sp:
            step = (-lo - phi) / dphi
    else:
        sign = 1.0 if mu > 0 else (-1.0 if mu < 0 else 0.0)
        side = state * sign                      # +1: the stop pushes, -1: it pulls (held)
        if held and side < 0:
            if state * dmu > sm:                 # a held moment returns to 0
                step = -mu / dmu
        elif not held or side > 0:
            if (state == 1 and dmu < -sm) or (state == -1 and dmu > sm):
                step = -mu / dmu
    return max(step, 0.0)


def is_tied(step: float, dmin: float, load_factor: float) -> bool:
    """Whether a slot whose step is ``step`` takes part in the event at the smallest step
    ``dmin`` that ends at ``load_factor`` (ties within TIE relative)."""
    return step <= dmin + TIE * load_factor + 1e-14


def contradicts(new_state: int, side: int, held: bool, dphi: float, dmu: float,
                tol_phi: float, tol_mu: float) -> bool:
    """Whether the rates (``dphi``, ``dmu``) after an event contradict a critical slot's new
    state: a locked joint's moment must grow into its stop (``side``: the stop it reached), a
    free joint at a stop must turn inward; a held lock is never contradicted."""
    if held and new_state != 0:
        return False
    if new_state == 1:
        return dmu < -tol_mu
    if new_state == -1:
        return dmu > tol_mu
    return side * dphi > tol_phi


#: from this many slots up ``event_steps`` runs the rules compiled by numba; below it numpy's
#: vectorize of the same Python functions costs less than loading numba (about 2 CPU s in a new
#: process, more on a fresh install while it compiles)
COMPILED_FROM = 200


@lru_cache(maxsize=None)
def _ufuncs(compiled: bool):
    """``slot_step`` and ``contradicts`` as numpy ufuncs: compiled by numba (on first use;
    cached on disk) or numpy's vectorize of the same functions."""
    if not compiled:
        return (np.vectorize(slot_step, otypes=[np.float64]),
                np.vectorize(contradicts, otypes=[np.bool_]))
    import numba
    steps = numba.vectorize(["f8(b1, i8, b1, f8, f8, f8, f8, f8, f8, f8, f8)"], cache=True)
    bad = numba.vectorize(["b1(i8, i8, b1, f8, f8, f8, f8)"], cache=True)
    return steps(slot_step), bad(contradicts)


def _compiled(size: int) -> bool:
    """Compiled rules for large arrays, or where numba is loaded anyway (the fast path)."""
    return size >= COMPILED_FROM or "numba" in sys.modules


def rate_thresholds(dphi: np.ndarray, dmu: np.ndarray) -> tuple[float, float]:
    """(sp, sm): a rotation or moment rate below REL_RATE times the largest one of the hinged-rigid
    slots is treated as zero."""
    sp = np.abs(dphi).max(initial=0.0) * REL_RATE + 1e-300
    sm = np.abs(dmu).max(initial=0.0) * REL_RATE + 1e-300
    return float(sp), float(sm)


def event_steps(slots: Slots, states: np.ndarray, held: np.ndarray, phi: np.ndarray,
                mu: np.ndarray, inc: Increment, sp: float, sm: float) -> np.ndarray:
    """``slot_step`` of every slot."""
    return _ufuncs(_compiled(len(phi)))[0](slots.hinged_rigid, states.astype(np.int64), held, phi, mu, inc.phi,
                        inc.mu, slots.lock_positive, slots.lock_negative, sp, sm)


# -- the event: critical slots, their new states, the record ------------------------------------
class Stops(dict):
    """The stop each critical slot is at (+1 or -1), by slot, as ``arrive`` finds them;
    ``returned``: the locked slots whose moment has returned to 0 at this event (for ``resolve``:
    a held joint among them is settled, see there)."""

    returned: frozenset = frozenset()
    #: set by ``resolve``: the held slots it settled at this event
    settled: frozenset = frozenset()


def arrive(states: np.ndarray, crit: list[int], step_tied: np.ndarray, dphi: np.ndarray,
           up: np.ndarray, lo: np.ndarray) -> tuple[Stops, dict[int, float], list[int]]:
    """The critical slots at their stops: ``at`` (Stops: the stop each is at, +1 or -1), ``phi_at``
    (the exact stop rotation of a free slot that reached it) and the locked slots whose moment
    reached 0 (``mu_zero``).  ``step_tied``, ``dphi``: per critical slot (in ``crit`` order),
    whether its own step is tied with the event, and its rotation rate."""
    at = Stops()
    phi_at: dict[int, float] = {}
    mu_zero: list[int] = []
    for i, j in enumerate(crit):
        if states[j] == 0:          # FREE
            target = up[j] if dphi[i] > 0 else -lo[j]
            phi_at[j] = target
            at[j] = 1 if target > 0 else -1
        else:
            if step_tied[i]:
                mu_zero.append(j)
            at[j] = int(states[j])
    at.returned = frozenset(mu_zero)
    return at, phi_at, mu_zero


#: trial(new states) -> (dphi, dmu) of the critical slots (crit order) and a payload (the
#: increment: a full one, or the fast path's local update), for ``resolve``
Trial = Callable[[np.ndarray], tuple[np.ndarray, np.ndarray, object]]


def violations(new: np.ndarray, crit: list[int], at: dict[int, int], dphi: np.ndarray,
               dmu: np.ndarray, tol_phi: float, tol_mu: float, held: np.ndarray) -> list[int]:
    """Critical joints whose new state the rates (``dphi``, ``dmu`` per critical joint)
    contradict (``contradicts``)."""
    c = np.asarray(crit, dtype=np.int64)
    side = np.fromiter((at[j] for j in crit), dtype=np.int64, count=len(crit))
    bad = _ufuncs(_compiled(len(c)))[1](new[c].astype(np.int64), side, held[c], dphi, dmu, tol_phi, tol_mu)
    return [int(j) for j in c[bad]]


def resolve(states: np.ndarray, crit: list[int], at: dict[int, int], held: np.ndarray,
            trial: Trial, sp: float, sm: float, keep_first: np.ndarray | None = None):
    """Choose consistent new states for the critical joints (deterministic).

    The rate problem at an event is a linear complementarity problem over the critical joints,
    each either changing state or keeping it.  Start with every joint changing; while some joint
    contradicts its rates, toggle all contradicting joints (block principal pivoting) and, once a
    choice repeats, only the lowest-numbered one (Murty's least-index rule, finite for the convex
    rigid-module model).  Returns (states, payload of the accepted trial, held joints).  If no
    choice is consistent (possible when the element shapes change with the joint states, as in
    the beam formulation), every critical joint is held at its stop; those whose stop would pull
    are 'held': they keep their stop, do not unlock on their moment while it pulls, and are
    offered release at every later event.

    ``keep_first`` (per critical joint; a mat's locked slots whose moment statics does not
    fix, pontoon.formulations.rigid_mat.RigidMat.keep_first): start those unchanged, so that
    a slot is released only when the rates contradict keeping it (the formulation then
    chooses multiplier rates that are admissible if any are).

    A held joint whose pulling moment has returned to 0 (``at.returned``) is *settled*: it is an
    ordinary locked joint again, and the first trial keeps it locked, so it unlocks only if its
    moment would now pull (a closed stop opens only when it must, as at every other unlock).
    Releasing it at zero moment although staying locked is consistent (the beam model can
    admit both) made soft-beam paths chatter without end: two joints locking and unlocking in
    turn with geometrically shrinking steps towards a point where both are at their stops with
    zero moment and only both locked is consistent (issue 12, finding 6; docs/method.md
    section 5).
    """
    tol_phi, tol_mu = TOL_FACTOR * sp, TOL_FACTOR * sm
    k = len(crit)
    returned = getattr(at, "returned", frozenset())
    settled = {j for j in crit if held[j] and states[j] != 0 and j in returned}
    hold = held.copy()
    hold[list(settled)] = False
    flip = np.ones(k, bool) if keep_first is None else ~np.asarray(keep_first, bool)
    flip &= np.array([j not in settled for j in crit], bool)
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
        if not flip.any() and not held.any() and keep_first is None:
            bad = crit[:1]
        else:
            dphi, dmu, payload = trial(new)
            bad = violations(new, crit, at, dphi, dmu, tol_phi, tol_mu, hold)
            if not bad:
                if isinstance(at, Stops):
                    at.settled = frozenset(j for j in settled if new[j] != 0)
                return new, payload, {j for j in crit if hold[j] and new[j] != 0}
        for j in (bad[:1] if single else bad):
            flip[where[j]] ^= True
    new = states.copy()
    for j in crit:
        new[j] = at[j]
    dphi, dmu, payload = trial(new)
    pulls = {j for j in crit if new[j] * dmu[where[j]] < -tol_mu}
    if not pulls:
        raise CyclingError(f"no consistent joint states for joints {[j + 1 for j in crit]} "
                           "(1-based): the path cannot continue")
    return new, payload, pulls | {j for j in crit if hold[j]}


def record_events(events: list[Event], load_factor: float, crit: list[int], states: np.ndarray,
                  new_states: np.ndarray, at: dict[int, int], now_held: set[int]) -> None:
    """Append an Event for every critical joint whose state changed (in ``crit`` order), and
    note the held joints that ``resolve`` settled (``Events.settled``)."""
    if getattr(at, "settled", None) and hasattr(events, "settled"):
        events.settled += [(load_factor, j, at[j]) for j in sorted(at.settled)]
    for j in crit:
        if new_states[j] != states[j]:
            sign = "+" if at[j] > 0 else "-"
            change = "lock" if new_states[j] != 0 else "unlock"
            events.append(Event(load_factor, j, f"{change} {sign}"
                                + (" (held)" if j in now_held else "")))


def rule_notes(path: Path, shown: int = 3) -> list[str]:
    """The result's note on the settling rule of ``resolve``, when the path used it (joints
    1-based as in the chain view; at most ``shown`` named, the rest counted)."""
    settled = getattr(path.events, "settled", [])
    if not settled:
        return []
    items = [f"joint {j + 1} at its {'+' if stop > 0 else '-'} stop at load factor {lam:.6g}"
             for lam, j, stop in settled[:shown]]
    more = f" and {len(settled) - shown} more" if len(settled) > shown else ""
    return [f"load path: held joints settled ({', '.join(items)}{more}): the pulling moment "
            "of a joint held at its stop returned to 0 and the joint stays locked, since its "
            "moment then grows into the stop; it is released only where staying locked "
            "contradicts its rates (docs/method.md section 5)"]


def cycles(revisit: bool, zero_steps: int, size: int, events: int, budget: int) -> bool:
    """Whether the path must stop: it revisits (load factor, states), has taken more zero-length
    steps in a row than there are slots, or has more events than its budget."""
    return revisit or zero_steps > size or events > budget


class Cycling:
    """The path's guard: it revisits (load factor to 12 digits, states), takes more zero-length
    steps than there are slots, or exceeds its event budget (default 20 per slot + 100)."""

    def __init__(self, size: int, max_events: int | None):
        self.size = size
        self.budget = max_events if max_events is not None else 20 * size + 100
        self.seen: set = set()
        self.zero_steps = 0

    def check(self, load_factor: float, dmin: float, states_key: Hashable, events: int) -> None:
        """After an event at ``load_factor`` reached by the step ``dmin``, with the new states
        identified by ``states_key``; raises CyclingError."""
        self.zero_steps = self.zero_steps + 1 if dmin <= 1e-14 else 0
        key = (round(load_factor, 12), states_key)
        if cycles(key in self.seen, self.zero_steps, self.size, events, self.budget):
            raise CyclingError(f"the load path cycles at load factor {load_factor:.12g} after "
                               f"{events} events (states revisit or no progress)")
        self.seen.add(key)


# -- the full path ------------------------------------------------------------------------------
def load_path(model: Formulation, keep_steps: bool = True, max_events: int | None = None,
              progress: Progress | None = None) -> Path:
    """Follow the load from 0 to 1 through every lock and unlock, one solve of the whole
    structure per increment; see the module docstring.  ``progress(events, load_factor)`` is
    called after every event and at the end."""
    slots = model.slots
    hr, up, lo = slots.hinged_rigid, slots.lock_positive, slots.lock_negative
    size = slots.size
    states = np.zeros(size, dtype=int)
    lam = 0.0
    phi = np.zeros(size)
    mu = np.zeros(size)
    vec = None
    path = Path()
    guard = Cycling(size, max_events)
    held = np.zeros(size, bool)

    # a formulation whose multipliers may not be unique (mats: locked loops) chooses their
    # rates from the carried moments, and says which critical slots to try keeping first
    increment_for = getattr(model, "increment_for", None)
    keep_first = getattr(model, "keep_first", None)

    def solve(s: np.ndarray) -> Increment:
        path.solves += 1
        if increment_for is not None:
            return increment_for(s, phi, mu)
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
        sp, sm = rate_thresholds(inc.phi[hr], inc.mu[hr])
        steps = event_steps(slots, states, held, phi, mu, inc, sp, sm)
        dmin = steps.min(initial=np.inf)
        if lam + dmin >= 1.0 or not np.isfinite(dmin):
            d = 1.0 - lam
            phi, mu, vec = phi + d * inc.phi, mu + d * inc.mu, vec + d * inc.vector
            path.steps.append(Step(1.0, states.copy(), phi, mu, vec))
            if progress is not None:
                progress(len(path.events), 1.0)
            return path
        phi, mu, vec = phi + dmin * inc.phi, mu + dmin * inc.mu, vec + dmin * inc.vector
        lam += dmin
        tied = is_tied(steps, dmin, lam)
        crit = [int(j) for j in np.flatnonzero(tied | held)]
        at, phi_at, mu_zero = arrive(states, crit, tied[crit], inc.phi[crit], up, lo)
        for j, v in phi_at.items():
            phi[j] = v
        mu[mu_zero] = 0.0

        def trial(s: np.ndarray):
            i = solve(s)
            return i.phi[crit], i.mu[crit], i
        first = None if keep_first is None else keep_first(states, crit)
        new_states, inc, now_held = resolve(states, crit, at, held, trial, sp, sm, first)
        record_events(path.events, lam, crit, states, new_states, at, now_held)
        held = np.zeros(size, bool)
        held[list(now_held)] = True
        states = new_states
        accept(states)
        guard.check(lam, dmin, tuple(states), len(path.events))
        if keep_steps:
            path.steps.append(Step(lam, states.copy(), phi.copy(), mu.copy(), vec.copy()))
        if progress is not None:
            progress(len(path.events), lam)


# the names before the refactor (other modules and tests may still use them)
_resolve = resolve
_violations = violations
