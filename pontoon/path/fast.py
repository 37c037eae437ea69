"""The load path at the cost of its events: local updates instead of a full solve per event.

Same path as pontoon.path.loadpath (same events, same rules: that module's functions), but an
event that changes the mode of a slot changes the increment only near it: the correction decays
away from the slot (by about 3.5 per module for hinged rigid modules; over locked runs and in
stiff beams more slowly, over (4 EI / K)^(1/4)).  So each increment is updated exactly, from
the residual of the formulation's own terms (pontoon.formulations.system), as far as the
correction is above round-off: for rigid modules by a twisted block factorization of the
matrix kept up to date (pontoon.path.twisted: outward from the change, no window re-solved),
otherwise (beams, and a rigid-module event whose blocks are singular) on a pivoted window
that grows until the correction at its edges is below round-off
(pontoon.path.kernels.local_update); the accumulated unknowns, phi, mu and the mode-dependent
output rows are kept per entry lazily as base + (lambda - lambda0) rate and rebased only where
the increment changed (pontoon.path.fast_state; the other output rows follow from the
accumulated unknowns); the next event comes from a segment tree of the slots' event load factors
(the largest rates, for the zero-rate thresholds, from two more).  A full solve (``refresh``)
starts the path, replaces a window that would cover the structure, and runs every
``refresh_every`` events so that no drift can build up.

Events with one critical slot, nothing held and the obvious change consistent (the first trial
of loadpath.resolve) run in the compiled loop (pontoon.path.fast_kernel.run); every other event
(ties, held joints, a contradicted change) is taken here by loadpath's own ``arrive``,
``resolve`` (each trial a local update), ``record_events`` and cycling rule.

Cost per event: one change (its extent set by the decay length, not by the structure) plus
O(window log n) for the trees; the start and each refresh O(n).  ``Path.solves`` counts the
increments as the full path does (the first, and one per trial of ``resolve``); ``Path.stats``
the windows and refreshes.

The kernels run compiled (numba) or interpreted, the same source and the same path bit for bit
(pontoon.path.interpreted: ``compiled_pays`` chooses; the tables are built by
pontoon.path.fast_tables).

Not on this path (pontoon.solver keeps the full one): formulations without ``terms`` or with a
band-less (sparse) system, and printed beam coefficients, whose global matrix depends on the
order of past events (PrintedHistory), and PONTOON's rules (pontoon.path.pontoon_rules).
"""
from __future__ import annotations

import time

import numpy as np
import scipy.sparse as sp

from pontoon.errors import CyclingError, SingularSystemError
from pontoon.model.states import Event
from pontoon.path import fast_layout as L
from pontoon.path.fast_tables import (by_index, conditioned, conditions, map_tables, rows_of,
                                      spans)
from pontoon.path.interpreted import compiled_pays, kernels, spent_interpreted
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


class Engine:
    """The fast path's tables (T) and state (S) for ``model``; see the module docstring and
    pontoon.path.fast_kernel for their fields."""

    def __init__(self, model: Formulation, max_events: int | None = None,
                 refresh_every: int | None = None, compiled: bool = True):
        self.K, self.rules = kernels(compiled)
        slots = model.slots
        terms = model.terms(slots.compliance)
        self.model, self.slots = model, slots
        n, size = slots.size, terms.size
        kl, ku = terms.band
        A, b = terms.A, terms.b
        At = by_index(A.cols, size, A.rows, A.values, conditions(A))
        Rt = by_index(b.rows, size, b.cols, b.values, conditions(b))
        nout = terms.out.shape[0]
        # output rows that depend on the modes are kept per row; the others come from X
        kept = np.zeros(nout, bool)
        kept[terms.out.rows[conditioned(terms.out)]] = True
        kept[terms.out0.rows[conditioned(terms.out0)]] = True
        self.out_rows = np.flatnonzero(kept).astype(np.int64)
        fixed = ~kept
        on = fixed[terms.out.rows]
        self._out_fixed = (terms.out.values[on], terms.out.rows[on], terms.out.cols[on],
                           terms.out.shape)
        on0 = fixed[terms.out0.rows]
        self.out0_fixed = np.bincount(terms.out0.rows[on0], terms.out0.values[on0],
                                      minlength=nout)
        self.fixed = fixed
        maps = [map_tables(terms.phi, terms.phi0, size, n),
                map_tables(terms.mu, terms.mu0, size, n),
                map_tables(rows_of(terms.out, kept), rows_of(terms.out0, kept), size, n)]
        tlo, thi = spans(terms, n)
        base = slots.base.astype(np.int64)
        mode0 = model.forced(base) if hasattr(model, "forced") else base
        zob = np.random.default_rng(20261217).integers(-2**62, 2**62, (n, 3), dtype=np.int64)
        per = max(1, size // max(n, 1))
        self.min_margin = 8 * per       # the smallest window margin: 8 slots' unknowns
        # the twisted block factorization (pontoon.path.twisted) needs p unknowns per slot
        # and a block-tridiagonal matrix
        bp = per if size == per * n and max(kl, ku) < 2 * per and per == 2 else 0
        q = max(bp, 1)
        span = int(max(1, (thi // q - tlo // q).max(initial=0) + 1))
        par = np.array([kl, ku, 2 * max(kl, ku), self.min_margin, bp], np.int64)
        T = (At, Rt, maps[0][0], maps[1][0], maps[2][0], maps[0][1], maps[1][1], maps[2][1],
             maps[0][2], maps[1][2], maps[2][2], slots.hinged_rigid.astype(bool),
             np.stack([slots.lock_positive, slots.lock_negative]).astype(float), zob, mode0,
             tlo, thi, par, TOL, np.arange(n, dtype=np.int64))
        p2 = 1 << max(1, int(np.ceil(np.log2(max(n, 2)))))
        F = np.zeros(5)
        I = np.zeros(17, np.int64)
        I[L.BUDGET] = max_events if max_events is not None else 20 * n + 100
        I[L.MARGIN] = self.min_margin
        I[L.HASH] = np.bitwise_xor.reduce(zob[:, 1])
        I[L.NMLIST] = n
        SF = np.zeros((7, n))
        SF[L.CAND] = np.inf
        SI = np.zeros((7, n), np.int64)
        SI[L.MODE] = mode0
        trees = np.zeros((3, 2 * p2))
        trees[L.TC] = np.inf
        nb = size // q if bp else 1
        S = (np.zeros((6, size)), SF, SI, np.zeros((3, nout)), np.zeros(nout, np.int64),
             np.zeros((6, max(2 * n + 8, nout)), np.int64), trees, F, I,
             np.zeros((size, kl + ku + 1)), np.zeros((size, 2 * kl + ku + 1)),
             np.zeros((nb, q, q)), np.zeros((nb, q, q)), np.zeros((6, q, q)),
             np.zeros((span, q, q)))
        self.T, self.S = T, S
        self.size, self.n = size, n
        self.refresh_every = refresh_every or max(1000, n)
        self.seen = np.zeros(1 << 12, np.int64)      # the cycling guard's visited states
        self.held: set[int] = set()
        self.refreshes = 0
        self.solves = 0
        self.K.setup(T, S)

    # -- state --------------------------------------------------------------------------------
    @property
    def lam(self) -> float:
        return float(self.S[L.S_F][L.LAM])

    def values(self, which: int, lam: float) -> np.ndarray:
        """phi (0), mu (1) or the output vector (2) accumulated to load factor ``lam``."""
        if which < 2:
            base, lam0, rate = self.S[L.S_SF][3 * which:3 * which + 3]
            return base + (lam - lam0) * rate
        base, lam0, rate = self.S[L.S_OUTL]
        v = base + (lam - lam0) * rate
        XU = self.S[L.S_XU]
        X = XU[L.XB] + (lam - XU[L.XL]) * XU[L.X]
        v[self.fixed] = (self.out_fixed @ X + lam * self.out0_fixed)[self.fixed]
        return v

    @property
    def out_fixed(self) -> sp.csr_matrix:
        """The output rows that do not depend on the modes, as a matrix (made when a step is
        first reported)."""
        if not sp.issparse(self._out_fixed):
            values, rows, cols, shape = self._out_fixed
            self._out_fixed = sp.csr_matrix((values, (rows, cols)), shape=shape)
        return self._out_fixed

    def step(self, lam: float) -> Step:
        states = self.S[L.S_SI][L.STATES].astype(int)
        return Step(lam, states, self.values(0, lam), self.values(1, lam), self.values(2, lam))

    def room(self, events: int) -> None:
        """Keep the cycling guard's set at most half full after ``events`` more events."""
        need = 2 * (int(self.S[L.S_I][L.NSEEN]) + events + 1)
        if need > len(self.seen):
            new = np.zeros(1 << int(np.ceil(np.log2(2 * need))), np.int64)
            self.rules.seen_rehash(self.seen, new)
            self.seen = new

    def refresh(self) -> None:
        if not self.K.refresh(self.T, self.S, self.out_rows):
            raise SingularSystemError(f"{self.model.__class__.__name__}: the system is singular")
        self.refreshes += 1

    # -- one local update of the modes of ``changed`` -----------------------------------------
    def _windows(self, changed: list[int]):
        """Local updates for the current modes around the changed slots: a list of
        (a, b, delta), clusters of nearby slots sharing one window."""
        T, S = self.T, self.S
        tlo, thi = T[L.T_TLO], T[L.T_THI]
        kl, ku = T[L.T_PAR][L.KL], T[L.T_PAR][L.KU]
        groups = [[j] for j in sorted(changed, key=lambda j: tlo[j])]
        while True:
            out = []
            for g in groups:
                t0, t1 = min(tlo[j] for j in g), max(thi[j] for j in g)
                if t1 < t0:   # the slot's mode touches nothing (cannot happen for a hinged rigid)
                    t0 = t1 = 0
                a, b, status = self.K.window(T, S, t0, t1)
                if status < 0:
                    raise SingularSystemError(
                        f"{self.model.__class__.__name__}: the system is singular")
                out.append((a, b, S[L.S_XU][L.D][:b - a].copy()))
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
        T, S = self.T, self.S
        states = S[L.S_SI][L.STATES]
        changed = [j for j in crit if states_new[j] != states[j]]
        saved = [(j, int(states[j])) for j in changed]
        hash0 = int(S[L.S_I][L.HASH])
        for j in changed:
            self.K.set_state(T, S, j, int(states_new[j]))
        wins = self._windows(changed) if changed else []
        x = S[L.S_XU][L.X]
        keep = [x[a:b].copy() for a, b, _ in wins]
        for a, b, d in wins:
            x[a:b] += d
        mode = S[L.S_SI][L.MODE]
        dphi = np.array([self.K.map_row(T, 0, j, x, mode) for j in crit])
        dmu = np.array([self.K.map_row(T, 1, j, x, mode) for j in crit])
        for (a, b, _), k in zip(wins, keep):
            x[a:b] = k
        for j, st in saved:
            self.K.set_state(T, S, j, st)
        S[L.S_I][L.HASH] = hash0
        self.solves += 1
        return dphi, dmu, (np.array(states_new), changed, wins)

    def commit(self, payload, now_held: set[int]) -> None:
        states_new, changed, wins = payload
        T, S = self.T, self.S
        for j in changed:
            self.K.set_state(T, S, j, int(states_new[j]))
        held = S[L.S_SI][L.HELD]
        flips = set(now_held) ^ self.held
        for j in flips:
            held[j] = j in now_held
        self.held = set(now_held)
        S[L.S_I][L.NHELD] = len(self.held)
        ch = np.array(sorted(set(changed) | flips), np.int64)
        if wins:
            for i, (a, b, d) in enumerate(wins):
                self.K.apply_window(T, S, a, b, d, ch, len(ch) if i == 0 else 0)
            for j in changed:
                self.K.refactor(T, S, T[L.T_TLO][j], T[L.T_THI][j])
        elif len(ch):
            self.K.new_candidates_py(T, S, ch, len(ch))
        if wins and sum(b - a for a, b, _ in wins) >= self.size:
            self.refreshes += 1

    # -- an event the compiled loop leaves to loadpath's rules ----------------------------------
    def complex_event(self, path: Path) -> float:
        T, S = self.T, self.S
        out = np.zeros(self.n, np.int64)
        k, lam_next, dmin = self.K.tied_slots(S, out)
        tied = set(int(j) for j in out[:k])
        crit = sorted(tied | self.held)
        tied_c = np.array([j in tied for j in crit])
        lam = lam_next
        S[L.S_F][L.LAM] = lam
        SF = S[L.S_SF]
        pr = SF[L.PR]
        states = S[L.S_SI][L.STATES].astype(int)
        held = S[L.S_SI][L.HELD].astype(bool)
        stops = T[L.T_STOPS]
        at, phi_at, mu_zero = arrive(states, crit, tied_c, pr[crit], stops[0], stops[1])
        pb, pl, mb, ml = SF[L.PB], SF[L.PL], SF[L.MB], SF[L.ML]
        for j, v in phi_at.items():
            pb[j], pl[j] = v, lam
        for j in mu_zero:
            mb[j], ml[j] = 0.0, lam
        sp, sm = float(S[L.S_F][L.SP]), float(S[L.S_F][L.SM])
        new_states, payload, now_held = resolve(states, crit, at, held,
                                                lambda s: self.trial(s, crit), sp, sm)
        before = len(path.events)
        record_events(path.events, lam, crit, states, new_states, at, now_held)
        self.commit(payload, now_held)
        aff = np.array(crit, np.int64)      # snapped slots: their candidates from the new values
        self.K.new_candidates_py(T, S, aff, len(aff))
        S[L.S_I][L.EVENTS] += len(path.events) - before
        S[L.S_I][L.SINCE] += 1
        self.room(1)
        if self.K.guard(S, lam, dmin, self.seen):
            raise _cycling(lam, len(path.events))
        return lam


def _cycling(lam: float, events: int) -> CyclingError:
    return CyclingError(f"the load path cycles at load factor {lam:.12g} after {events} events "
                        "(states revisit or no progress)")


def fast_load_path(model: Formulation, keep_steps: bool = True, max_events: int | None = None,
                   progress: Progress | None = None, chunk: int = 2000,
                   refresh_every: int | None = None, compiled: bool | None = None) -> Path:
    """The load path of ``model`` from 0 to 1 by local updates; the same Path as
    loadpath.load_path (events, steps, solves) plus ``stats``.  ``progress(events,
    load_factor)`` is called every ``chunk`` events and at the end.  ``refresh_every``: a
    full solve after that many steps (default max(1000, slots)); ``max_events``: the event
    budget (default loadpath.Cycling's, 20 per slot + 100).  ``compiled``: run the
    kernels compiled (numba) or interpreted (pontoon.path.interpreted: the same source, the
    same path bit for bit); None: ``compiled_pays(model)``."""
    if compiled is None:
        compiled = compiled_pays(model)
    if compiled:
        return _follow(model, keep_steps, max_events, progress, chunk, refresh_every, True)
    start = time.process_time()
    try:
        with np.errstate(over="ignore"):
            return _follow(model, keep_steps, max_events, progress, chunk, refresh_every, False)
    finally:
        spent_interpreted(time.process_time() - start)


def _follow(model, keep_steps, max_events, progress, chunk, refresh_every, compiled) -> Path:
    eng = Engine(model, max_events, refresh_every, compiled)
    K = eng.K
    path = Path()
    eng.refresh()
    path.solves = 1
    T, S = eng.T, eng.S
    I = S[L.S_I]
    limit = 1 if keep_steps else chunk
    ev_lam = np.zeros(limit)
    ev_joint, ev_code = np.zeros(limit, np.int64), np.zeros(limit, np.int64)
    while True:
        room = max(1, min(limit, eng.refresh_every - int(I[L.SINCE])))
        eng.room(room)
        status, taken = K.run(T, S, eng.seen, room, ev_lam, ev_joint, ev_code)
        path.events.extend(Event(float(ev_lam[i]), int(ev_joint[i]), CHANGES[ev_code[i]])
                           for i in range(taken))
        if keep_steps and taken:
            path.steps.append(eng.step(eng.lam))
        if status == L.SINGULAR:
            raise SingularSystemError(f"{model.__class__.__name__}: the system is singular")
        if status == L.CYCLE:
            raise _cycling(eng.lam, len(path.events))
        if status == L.FINISH:
            break
        if status == L.COMPLEX:
            lam = eng.complex_event(path)
            if keep_steps:
                path.steps.append(eng.step(lam))
        if I[L.SINCE] >= eng.refresh_every:
            eng.refresh()
        if progress is not None and (status != L.LIMIT or taken):
            progress(len(path.events), eng.lam)
    path.steps.append(eng.step(1.0))
    path.solves += int(I[L.SOLVES]) + eng.solves
    path.stats = {"refreshes": eng.refreshes, "local_updates": int(I[L.WINDOWS]),
                  "mean_window": float(I[L.WIDTH]) / max(1, int(I[L.WINDOWS])),
                  "windows_solved": int(I[L.TRIES]), "twisted": int(I[L.TWISTED]),
                  "compiled": bool(compiled)}
    if progress is not None:
        progress(len(path.events), 1.0)
    return path
