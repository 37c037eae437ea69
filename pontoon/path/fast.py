"""The load path at the cost of its events: local updates instead of a full solve per event.

Same path as pontoon.path.loadpath (same events, same rules: that module's functions), but an
event that changes the mode of a slot changes the increment only near it: the correction decays
away from the slot (by about 3.5 per module for hinged rigid modules; over locked runs and in
stiff beams more slowly, over (4 EI / K)^(1/4)).  So each increment is updated exactly on a
window around the changed slots that grows until the correction at its edges is below
round-off (pontoon.path.kernels.local_update), from the residual of the formulation's own
terms (pontoon.formulations.system) on the window; the accumulated phi, mu and output vector
are kept per entry lazily as base + (lambda - lambda0) rate and rebased only where the
increment changed; the next event comes from a segment tree of the slots' event load factors
(the largest rates, for the zero-rate thresholds, from two more).  A full solve (``refresh``)
starts the path, replaces a window that would cover the structure, and runs every
``refresh_every`` events so that no drift can build up.

Events with one critical slot, nothing held and the obvious change consistent (the first trial
of loadpath.resolve) run in the compiled loop (pontoon.path.fast_kernel.run); every other event
(ties, held joints, a contradicted change) is taken here by loadpath's own ``arrive``,
``resolve`` (each trial a local update), ``record_events`` and cycling rule.

Cost per event: one window (its size set by the decay length, not by the structure) plus
O(window log n) for the trees; the start and each refresh O(n).  ``Path.solves`` counts the
increments as the full path does (the first, and one per trial of ``resolve``); ``Path.stats``
the windows and refreshes.

Not on this path (pontoon.solver keeps the full one): formulations without ``terms`` or with a
band-less (sparse) system, and printed beam coefficients, whose global matrix depends on the
order of past events (PrintedHistory), and PONTOON's rules (pontoon.path.pontoon_rules).
"""
from __future__ import annotations

import numpy as np
from numba import typed, types

from pontoon.errors import CyclingError, SingularSystemError
from pontoon.model.states import Event
from pontoon.path import fast_kernel as K
from pontoon.path.loadpath import (Formulation, Path, Progress, Step, arrive, record_events,
                                   resolve)

CHANGES = ("lock +", "lock -", "unlock +", "unlock -")
#: a window is exact when its edge values are below TOL times its largest one
TOL = 1e-14


def supports(model) -> bool:
    """Whether ``model`` can take the fast path (banded terms, no printed history)."""
    if not hasattr(model, "terms") or getattr(model, "printed", False):
        return False
    return model.terms(model.slots.compliance).band is not None


def _by(index, n, *arrays):
    """Sort entries by ``index`` (stable): (ptr, *arrays sorted)."""
    order = np.argsort(index, kind="stable")
    ptr = np.zeros(n + 1, np.int64)
    np.cumsum(np.bincount(index, minlength=n), out=ptr[1:])
    return (ptr,) + tuple(np.ascontiguousarray(a[order]) for a in arrays)


def _pairs(keys, values, n):
    """Unique (key, value) pairs as (ptr by key, values)."""
    if len(keys) == 0:
        return np.zeros(n + 1, np.int64), np.zeros(0, np.int64)
    m = int(values.max()) + 1
    u = np.unique(np.asarray(keys, np.int64) * m + values)     # sorted by key, then value
    return _by(u // m, n, u % m)


def _map_tables(M, M0, size):
    rows = M.shape[0]
    main = _by(M.rows, rows, M.cols, M.values, M.slot, M.mask)
    off = _by(M0.rows, rows, M0.values, M0.slot, M0.mask)
    table = main + off
    by_col = _pairs(M.cols, M.rows, size)
    ks, kr = [], []
    for t in (M, M0):
        for k in range(t.slot.shape[1]):
            on = t.slot[:, k] >= 0
            ks.append(t.slot[on, k])
            kr.append(t.rows[on])
    return table, by_col, (np.concatenate(ks), np.concatenate(kr))


class Engine:
    """The fast path's tables (T) and state (S) for ``model``; see the module docstring."""

    def __init__(self, model: Formulation, max_events: int | None = None,
                 refresh_every: int | None = None):
        slots = model.slots
        terms = model.terms(slots.compliance)
        self.model, self.slots = model, slots
        n, size = slots.size, terms.size
        kl, ku = terms.band
        A, b = terms.A, terms.b
        At = _by(A.cols, size, A.rows, A.values, A.slot, A.mask)
        Rt = _by(b.rows, size, b.cols, b.values, b.slot, b.mask)
        maps = [_map_tables(terms.phi, terms.phi0, size), _map_tables(terms.mu, terms.mu0, size),
                _map_tables(terms.out, terms.out0, size)]
        nrows = [n, n, terms.out.shape[0]]
        by_slot = [_pairs(s, r, n) for _, _, (s, r) in maps]
        tlo, thi = np.full(n, size, np.int64), np.full(n, -1, np.int64)
        for t, idx in ((A, (A.rows, A.cols)), (b, (b.rows,))):
            for k in range(t.slot.shape[1]):
                on = t.slot[:, k] >= 0
                for ix in idx:
                    np.minimum.at(tlo, t.slot[on, k], ix[on])
                    np.maximum.at(thi, t.slot[on, k], ix[on])
        base = slots.base.astype(np.int64)
        mode0 = model.forced(base) if hasattr(model, "forced") else base
        zob = np.random.default_rng(20261217).integers(-2**62, 2**62, (n, 3), dtype=np.int64)
        per = max(1, size // max(n, 1))
        self.min_margin = 8 * per
        T = (At, Rt, maps[0][0], maps[1][0], maps[2][0], maps[0][1], maps[1][1], maps[2][1],
             by_slot[0], by_slot[1], by_slot[2], np.zeros(0), slots.hinged_rigid.astype(bool),
             slots.lock_positive.astype(float), slots.lock_negative.astype(float), zob, mode0,
             int(kl), int(ku), int(2 * max(kl, ku)), TOL, tlo, thi, int(self.min_margin))
        p2 = 1 << max(1, int(np.ceil(np.log2(max(n, 2)))))

        def lazy(m):
            return (np.zeros(m), np.zeros(m), np.zeros(m))
        F = np.zeros(5)
        I = np.zeros(12, np.int64)
        I[K.BUDGET] = max_events if max_events is not None else 20 * n + 100
        I[K.MARGIN] = self.min_margin
        I[K.HASH] = np.bitwise_xor.reduce(zob[:, 1])
        S = (np.zeros(size), mode0.copy(), np.zeros(n, np.int64), np.zeros(n, bool),
             lazy(n), lazy(n), lazy(nrows[2]), np.full(n, np.inf), np.full(2 * p2, np.inf),
             np.zeros(2 * p2), np.zeros(2 * p2), np.zeros(n, bool), np.zeros(n, np.int64),
             np.zeros(0), F, I, np.zeros(n, np.int64), np.zeros(n, np.int64),
             np.zeros(nrows[2], np.int64), np.zeros(n, np.int64), np.zeros(n, np.int64),
             np.zeros(nrows[2], np.int64), np.zeros(3 * n + 8, np.int64), np.zeros(n, np.int64))
        self.T, self.S = T, S
        self.size, self.n = size, n
        self.refresh_every = refresh_every or max(1000, n)
        self.seen = typed.Dict.empty(types.int64, types.int64)
        self.held: set[int] = set()
        self.refreshes = 0
        self.solves = 0

    # -- state --------------------------------------------------------------------------------
    @property
    def lam(self) -> float:
        return float(self.S[14][K.LAM])

    def values(self, which: int, lam: float) -> np.ndarray:
        base, lam0, rate = self.S[4 + which]
        return base + (lam - lam0) * rate

    def step(self, lam: float) -> Step:
        states = self.S[2].astype(int)
        return Step(lam, states, self.values(0, lam), self.values(1, lam), self.values(2, lam))

    def refresh(self) -> None:
        if not K.refresh(self.T, self.S):
            raise SingularSystemError(f"{self.model.__class__.__name__}: the system is singular")
        self.refreshes += 1

    # -- one local update of the modes of ``changed`` -----------------------------------------
    def _windows(self, changed: list[int]):
        """Local updates for the current modes around the changed slots: a list of
        (a, b, delta), clusters of nearby slots sharing one window."""
        T, S = self.T, self.S
        tlo, thi = T[21], T[22]
        kl, ku = T[17], T[18]
        groups = [[j] for j in sorted(changed, key=lambda j: tlo[j])]
        while True:
            out = []
            for g in groups:
                t0, t1 = min(tlo[j] for j in g), max(thi[j] for j in g)
                if t1 < t0:   # the slot's mode touches nothing (cannot happen for a hinged rigid)
                    t0 = t1 = 0
                a, b, d, margin, status = K.local_update(t0, t1, S[15][K.MARGIN], T[0], T[1],
                                                         S[1], S[0], kl, ku, T[19], T[20])
                if status < 0:
                    raise SingularSystemError(
                        f"{self.model.__class__.__name__}: the system is singular")
                out.append((a, b, d))
            merged = [groups[0]] if groups else []
            for (a0, b0, _), (a1, b1, _), g in zip(out, out[1:], groups[1:]):
                if a1 < b0 + kl + ku:
                    merged[-1] = merged[-1] + g
                else:
                    merged.append(g)
            if len(merged) == len(groups):
                return out
            groups = merged

    def trial(self, states_new: np.ndarray, crit: list[int]):
        """loadpath.resolve's trial: the rates of the critical slots for ``states_new``, by
        local updates (nothing committed).  Returns (dphi, dmu, payload)."""
        S = self.S
        states = S[2]
        changed = [j for j in crit if states_new[j] != states[j]]
        saved = [(j, int(states[j])) for j in changed]
        hash0 = int(S[15][K.HASH])
        for j in changed:
            K.set_state(self.T, S, j, int(states_new[j]))
        wins = self._windows(changed) if changed else []
        x = S[0]
        keep = [x[a:b].copy() for a, b, _ in wins]
        for a, b, d in wins:
            x[a:b] += d
        M, Mm = self.T[2], self.T[3]
        dphi = np.array([K.row_rate(M, j, x, S[1]) for j in crit])
        dmu = np.array([K.row_rate(Mm, j, x, S[1]) for j in crit])
        for (a, b, _), k in zip(wins, keep):
            x[a:b] = k
        for j, st in saved:
            K.set_state(self.T, S, j, st)
        S[15][K.HASH] = hash0
        self.solves += 1
        return dphi, dmu, (np.array(states_new), changed, wins)

    def commit(self, payload, now_held: set[int]) -> None:
        states_new, changed, wins = payload
        T, S = self.T, self.S
        for j in changed:
            K.set_state(T, S, j, int(states_new[j]))
        held = S[3]
        flips = set(now_held) ^ self.held
        for j in flips:
            held[j] = j in now_held
        self.held = set(now_held)
        S[15][K.NHELD] = len(self.held)
        ch = np.array(sorted(set(changed) | flips), np.int64)
        aff = S[22]
        if wins:
            for i, (a, b, d) in enumerate(wins):
                k = K.apply_window(T, S, a, b, d, ch if i == 0 else ch[:0], aff)
                K.new_candidates(T, S, aff, k)
        elif len(ch):
            aff[:len(ch)] = ch
            K.new_candidates(T, S, aff, len(ch))
        if wins and sum(b - a for a, b, _ in wins) >= self.size:
            self.refreshes += 1

    # -- an event the compiled loop leaves to loadpath's rules ----------------------------------
    def complex_event(self, path: Path) -> float:
        T, S = self.T, self.S
        out = np.zeros(self.n, np.int64)
        k, lam_next, dmin = K.tied_slots(S, out)
        tied = set(int(j) for j in out[:k])
        crit = sorted(tied | self.held)
        tied_c = np.array([j in tied for j in crit])
        lam = lam_next
        S[14][K.LAM] = lam
        pr = S[4][2]
        states = S[2].astype(int)
        held = S[3].copy()
        at, phi_at, mu_zero = arrive(states, crit, tied_c, pr[crit], T[13], T[14])
        pb, pl, _ = S[4]
        mb, ml, mr = S[5]
        for j, v in phi_at.items():
            pb[j], pl[j] = v, lam
        for j in mu_zero:
            mb[j], ml[j] = 0.0, lam
        sp, sm = float(S[14][K.SP]), float(S[14][K.SM])
        new_states, payload, now_held = resolve(states, crit, at, held,
                                                lambda s: self.trial(s, crit), sp, sm)
        before = len(path.events)
        record_events(path.events, lam, crit, states, new_states, at, now_held)
        self.commit(payload, now_held)
        aff = np.array(crit, np.int64)      # snapped slots: their candidates from the new values
        K.new_candidates(T, S, aff, len(aff))
        S[15][K.EVENTS] += len(path.events) - before
        S[15][K.SINCE] += 1
        if K.guard(S, lam, dmin, self.seen):
            raise _cycling(lam, len(path.events))
        return lam


def _cycling(lam: float, events: int) -> CyclingError:
    return CyclingError(f"the load path cycles at load factor {lam:.12g} after {events} events "
                        "(states revisit or no progress)")


def fast_load_path(model: Formulation, keep_steps: bool = True, max_events: int | None = None,
                   progress: Progress | None = None, chunk: int = 2000,
                   refresh_every: int | None = None) -> Path:
    """The load path of ``model`` from 0 to 1 by local updates; the same Path as
    loadpath.load_path (events, steps, solves) plus ``stats``.  ``progress(events,
    load_factor)`` is called every ``chunk`` events and at the end."""
    eng = Engine(model, max_events, refresh_every)
    path = Path()
    eng.refresh()
    path.solves = 1
    T, S = eng.T, eng.S
    limit = 1 if keep_steps else chunk
    ev_lam, ev_joint, ev_code = np.zeros(limit), np.zeros(limit, np.int64), np.zeros(limit, np.int64)
    while True:
        room = max(1, min(limit, eng.refresh_every - int(S[15][K.SINCE])))
        status, taken = K.run(T, S, eng.seen, room, ev_lam, ev_joint, ev_code)
        path.events.extend(Event(float(ev_lam[i]), int(ev_joint[i]), CHANGES[ev_code[i]])
                           for i in range(taken))
        if keep_steps and taken:
            path.steps.append(eng.step(eng.lam))
        if status == K.SINGULAR:
            raise SingularSystemError(f"{model.__class__.__name__}: the system is singular")
        if status == K.CYCLE:
            raise _cycling(eng.lam, len(path.events))
        if status == K.FINISH:
            break
        if status == K.COMPLEX:
            lam = eng.complex_event(path)
            if keep_steps:
                path.steps.append(eng.step(lam))
        if S[15][K.SINCE] >= eng.refresh_every:
            eng.refresh()
        if progress is not None and (status != K.LIMIT or taken):
            progress(len(path.events), eng.lam)
    path.steps.append(eng.step(1.0))
    path.solves += int(S[15][K.SOLVES]) + eng.solves
    path.stats = {"refreshes": eng.refreshes, "local_updates": int(S[15][K.WINDOWS]),
                  "mean_window": float(S[15][K.WIDTH]) / max(1, int(S[15][K.WINDOWS]))}
    if progress is not None:
        progress(len(path.events), 1.0)
    return path
