"""Rigid modules on any layout (thesis chapter 3, section 3.4 done right): mats and chains.

Unknowns: per module m the heave z, pitch theta = dz/dx and roll phi = dz/dy (index 3m+k), with
the diagonal stiffness K = diag(A, B, C) of eqs 3.40-3.46 and the loads (F, M_1, M_2) at the
centres.  Every connector e between a and b holds its two edge points together (eqs 3.47,
3.48 with the signs of this model): along a row (a left of b)

    (z_a + alpha_a theta_a) - (z_b - alpha_b theta_b) = 0,    alpha = (L + L1)/2,

across the rows (a in front of b) the same with phi and alpha = (b + L1)/2.  Its two rotation
slots are the relative rotations (docs/method.md):

    bending 2e:  theta_a - theta_b  (row)   or  phi_a - phi_b    (column),
    twist 2e+1:  phi_a - phi_b      (row)   or  theta_a - theta_b (column),

positive when the mat sags across the edge (bending) as for a chain joint.  A slot is FREE
(moment 0), a SPRING (moment k * rotation) or LOCKED (rotation held; its moment is the
multiplier).  The equilibrium K u + G^T lam = f with the active rows G u - D lam = 0 is solved
by its Schur complement (pontoon.formulations.schur): no nonsingular KKT matrix is needed, and
where locked loops make the moments indeterminate the minimum-norm multipliers are returned.

Rotation rows are scaled by the mean arm ``scale`` so that all rows are lengths; the minimum
norm is that of (shear forces, moments / scale).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp

from pontoon.formulations.mat_rates import admissible_rates
from pontoon.formulations.schur import SchurSolve, min_norm_multipliers
from pontoon.formulations.system import (BUILT_IN, IF_FREE, IF_SPRING, LinearSystem, SystemTerms,
                                         Terms)
from pontoon.model.mat import BENDING, ROW, TWIST, Mat
from pontoon.model.states import FREE, LOCKED, SPRING, Increment, Slots
from pontoon.model.structure import Kind

#: a slot rotation rate below this times the increment's rate scale is round-off (0)
ROUND_OFF = 1e-12
#: a free slot on its stop turning outward by at most this times the largest rate is not
#: turning (pontoon.path.loadpath.TOL_FACTOR * REL_RATE; formulations do not import the path)
SETTLE = 1e-9


@dataclass
class MatSolution:
    """One linear response: module ``heave``, ``pitch``, ``roll`` (n); per slot (2E: bending of
    connector e at 2e, twist at 2e+1) the relative ``rotation`` and ``moment``; per connector
    the ``shear`` (the downward force that module a's side passes to module b)."""

    heave: np.ndarray
    pitch: np.ndarray
    roll: np.ndarray
    rotation: np.ndarray
    moment: np.ndarray
    shear: np.ndarray


def mat_slots(mat: Mat) -> Slots:
    """Two slots per connector (bending, twist), each governed by the connector's kind."""
    e = mat.edges
    kind = np.repeat(e.kind, 2)
    stiff = e.stiffness.ravel()
    mode = np.full(2 * e.size, FREE)
    compliance = np.zeros(2 * e.size)
    mode[kind == Kind.RIGID] = LOCKED
    spring = (kind == Kind.ELASTIC) & (stiff > 0)
    mode[spring] = SPRING
    compliance[spring] = 1.0 / stiff[spring]
    hr = kind == Kind.HINGED_RIGID
    up = np.where(hr, e.lock_positive.ravel(), np.inf)
    lo = np.where(hr, e.lock_negative.ravel(), np.inf)
    return Slots(mode, compliance, hr, up, lo)


class RigidMat:
    """The chapter 3 model of ``mat``, assembled once; ``solve`` for any slot modes."""

    def __init__(self, mat: Mat):
        self.mat = self.structure = mat
        self.n, self.E = mat.n, mat.edges.size
        self.slots = mat_slots(mat)
        A, B, C = mat.hydrostatics()
        self.kdiag = np.stack([A, B, C], 1).ravel()
        F, M1, M2 = mat.loads.generalized(mat.length, mat.breadth)
        self.f = np.stack([F, M1, M2], 1).ravel()
        self.arms = mat.arms()
        self.scale = float(self.arms.mean()) if self.E else 1.0
        self.heave_rows, self.slot_rows = self._rows()
        self._rates = None

    def _rows(self) -> tuple[sp.csr_matrix, sp.csr_matrix]:
        """G for the heave constraints (E x 3n) and the slot rotations (2E x 3n, unscaled)."""
        e, E, n3 = self.mat.edges, self.E, 3 * self.n
        along = np.where(e.direction == ROW, 1, 2)      # theta for a row, phi across
        across = 3 - along
        r = np.arange(E)
        aa, ab = self.arms[:, 0], self.arms[:, 1]
        heave = sp.coo_matrix((np.concatenate([np.ones(E), aa, -np.ones(E), ab]),
                               (np.tile(r, 4), np.concatenate([3 * e.a, 3 * e.a + along,
                                                               3 * e.b, 3 * e.b + along]))),
                              shape=(E, n3)).tocsr()
        rows = np.concatenate([2 * r + BENDING] * 2 + [2 * r + TWIST] * 2)
        cols = np.concatenate([3 * e.a + along, 3 * e.b + along, 3 * e.a + across, 3 * e.b + across])
        vals = np.concatenate([np.ones(E), -np.ones(E), np.ones(E), -np.ones(E)])
        slots = sp.coo_matrix((vals, (rows, cols)), shape=(2 * E, n3)).tocsr()
        return heave, slots

    def constraints(self, mode: np.ndarray, compliance: np.ndarray):
        """(G, D, active slots) of the active rows: every heave row, then the slots not FREE
        (scaled by ``scale``); D = compliance * scale^2 for SPRING slots, 0 otherwise."""
        mode = np.asarray(mode)
        active = np.flatnonzero(mode != FREE)
        sc = self.scale
        G = sp.vstack([self.heave_rows, self.slot_rows[active] * sc], format="csr")
        d = np.zeros(self.E + len(active))
        d[self.E:] = np.where(mode[active] == SPRING, np.asarray(compliance)[active] * sc * sc, 0.0)
        return G, d, active

    def factor(self, mode: np.ndarray, compliance: np.ndarray):
        G, d, active = self.constraints(mode, compliance)
        return G, active, SchurSolve.factor(G, 1.0 / self.kdiag, d)

    def solve(self, mode: np.ndarray, compliance: np.ndarray, load_factor: float = 1.0) -> MatSolution:
        """The response to ``load_factor`` times the loads with the slots in ``mode``
        (locked slots held at zero rotation)."""
        G, active, schur = self.factor(mode, compliance)
        f = self.f * load_factor
        kinv = 1.0 / self.kdiag
        lam = schur.solve(G @ (kinv * f))
        u = kinv * (f - G.T @ lam)
        if schur.nullity:            # dependent rows: the minimum-norm multipliers for this u
            moment, shear, _ = self.forces(u, mode, compliance, load_factor)
            lam = np.concatenate([shear, moment[active] / self.scale])
        return self.fields(u, lam, active)

    def forces(self, u: np.ndarray, mode: np.ndarray, compliance: np.ndarray,
               load_factor: float = 1.0, probes: int = 0):
        """(moment per slot, shear per connector, null-space probes) in equilibrium with the
        displacements ``u``: springs carry k * rotation, the heave and locked rows the
        minimum-norm multipliers with G^T lam = f - K u - (spring moments); ``probes`` rows of
        null-space vectors over (shears, locked slots in order).

        A solution from the Schur complement fixes every multiplier that statics fixes; the
        others (the rows U of the locked loops, SchurSolve.undetermined) are replaced by the
        minimum-norm solution of their own rows, G_U^T lam_U = G_U^T lam0_U
        (pontoon.formulations.schur.min_norm_multipliers on G_U): null(G^T) lies in U, so this
        is the minimum-norm lam of the whole mat at the cost of the loops only."""
        mode = np.asarray(mode)
        moment = np.zeros(2 * self.E)
        spring = mode == SPRING
        moment[spring] = (self.slot_rows @ u)[spring] / np.asarray(compliance)[spring]
        r = self.f * load_factor - self.kdiag * u - self.slot_rows.T @ moment
        G, d, active = self.constraints(np.where(spring, FREE, mode), compliance)
        kinv = 1.0 / self.kdiag
        schur = SchurSolve.factor(G, kinv, d)
        lam = schur.solve(G @ (kinv * r))
        null = np.zeros((probes if schur.nullity else 0, G.shape[0]))
        if schur.nullity:
            U = schur.undetermined()
            GU = G[U]
            cols = np.flatnonzero(np.diff(GU.tocsc().indptr))
            GU = GU[:, cols].tocsr()
            lam[U], null[:, U] = min_norm_multipliers(GU, GU.T @ lam[U], probes)
        moment[active] = lam[self.E:] * self.scale
        return moment, lam[:self.E].copy(), null

    def fields(self, u: np.ndarray, lam: np.ndarray, active: np.ndarray) -> MatSolution:
        """Module motions, slot rotations and moments, connector shears from ``u`` and ``lam``."""
        moment = np.zeros(2 * self.E)
        moment[active] = lam[self.E:] * self.scale
        rotation = self.slot_rows @ u
        return MatSolution(u[0::3], u[1::3], u[2::3], rotation, moment, lam[:self.E].copy())

    # -- the load-path interface (pontoon.path.loadpath.Formulation) ----------------------------
    def rates(self, mode: np.ndarray, compliance: np.ndarray):
        """The increment's unique displacement rate ``u`` (3n), one solution ``lam`` of its
        multipliers, the active rows ``G``, the ``active`` slots and the factorized Schur
        complement (its ``nullity`` says whether ``lam`` is unique); cached for the last slot
        modes (the load path asks again for the same modes at an event)."""
        mode = np.asarray(mode)
        key = mode.tobytes()
        if self._rates is not None and self._rates[0] == key:
            return self._rates[1]
        G, active, schur = self.factor(mode, compliance)
        kinv = 1.0 / self.kdiag
        lam = schur.solve(G @ (kinv * self.f))
        u = kinv * (self.f - G.T @ lam)
        out = (u, lam, G, active, schur)
        self._rates = (key, out)
        return out

    def increment(self, mode: np.ndarray, compliance: np.ndarray) -> Increment:
        """The response to the whole load with locked slots held: phi, mu per slot; the vector
        is (u, shear).  The multipliers are one solution (unique unless locked loops make the
        rows dependent); the load path asks for ``increment_for`` instead."""
        u, lam, _, active, _ = self.rates(mode, compliance)
        return self._increment(u, lam, active)

    def increment_for(self, states: np.ndarray, phi: np.ndarray, mu: np.ndarray) -> Increment:
        """The increment for the load-path ``states`` whose multiplier rates keep the carried
        slot moments ``mu`` admissible (a stop pushes) as long as any admissible set exists
        (pontoon.formulations.mat_rates): where locked loops leave the moments free, an unlock
        is decided by the displacements, not by one choice of multipliers.

        A free slot that sits on its stop (``phi``, the carried rotations) turning outward by
        no more than the load path's contradiction tolerance (1e-9 of the largest rate,
        loadpath.TOL_FACTOR * REL_RATE) is not turning: its rate is set to 0.  ``resolve``
        accepts such a slot as free, but ``slot_step`` (zero below 1e-12) would find its stop
        reached again at once; the 100 x 100 benchmark mat then took a zero-length step that
        changed nothing and stopped as cycling.

        The same for a locked slot at zero moment (``mu``, the carried moments, is exactly 0
        where ``arrive`` found it returned) whose moment rate pulls by no more than that
        tolerance: ``resolve`` keeps it locked (the rate does not contradict the stop), so it is
        not pulling, and its rate is set to 0 (``_settle_locked``)."""
        mode, comp = self.slots.modes(states)
        u, lam, G, active, schur = self.rates(mode, comp)
        if schur.nullity:
            rows = schur.undetermined()
            sign = np.zeros(len(lam))
            st = np.asarray(states)[active]
            sign[self.E:] = np.where(self.slots.hinged_rigid[active], np.sign(st), 0.0)
            carried = np.zeros(len(lam))
            carried[self.E:] = np.asarray(mu)[active] / self.scale
            lam = self._canonical(G, lam, rows)
            lam, _ = admissible_rates(G, lam, sign, carried, rows)
        inc = self._increment(u, lam, active)
        self._settle(inc.phi, np.asarray(states), np.asarray(phi))
        self._settle_locked(inc.mu, np.asarray(states), np.asarray(mu))
        return inc

    def _settle_locked(self, dmu: np.ndarray, states: np.ndarray, mu: np.ndarray) -> None:
        """Zero the pulling moment rates at most SETTLE x the largest hinged-rigid moment rate
        of the locked slots at zero moment (see ``increment_for``).  Without it the 100 x 100
        benchmark mat kept a slot at its - stop whose rate pulled by +0.0160 (tolerance
        0.0263), whose step was then 0 again, and the path cycled at load factor 0.2408 after
        233 events."""
        hr = self.slots.hinged_rigid
        tol = SETTLE * float(np.abs(dmu[hr]).max(initial=0.0))
        pulls = hr & (states != 0) & (mu == 0.0) & (states * dmu < 0) & (np.abs(dmu) <= tol)
        dmu[pulls] = 0.0

    @staticmethod
    def _canonical(G: sp.csr_matrix, lam: np.ndarray, rows: np.ndarray) -> np.ndarray:
        """``lam`` with its undetermined ``rows`` replaced by the minimum-norm multipliers of
        the same equilibrium, G_U^T lam_U = G_U^T lam0_U (null(G^T) lies in U, as in
        ``forces``): the particular solution that the rates LP starts from, and so its scale,
        are then a function of the active set alone.  The Schur solve's own lam0 carries an
        arbitrary component along null(S) (round-off amplified by 1/delta, about 1e-5 of lam
        relative, different for every factorization, pontoon.formulations.schur); the LP's
        choice among the admissible rates (a vertex of a face) followed it, and the fast mat
        path, whose factor differs, chose other rates (2e-6 of the moment rates at 20 x 20,
        load factors 1.1e-5 apart at 100 x 100; issue 11)."""
        GU = G[rows]
        cols = np.flatnonzero(np.diff(GU.tocsc().indptr))
        GU = GU[:, cols].tocsr()
        out = lam.copy()
        out[rows], _ = min_norm_multipliers(GU, GU.T @ lam[rows])
        return out

    def _settle(self, dphi: np.ndarray, states: np.ndarray, phi: np.ndarray) -> None:
        """Zero the outward rates at most SETTLE x the largest hinged-rigid rate of the free
        slots on a stop (see ``increment_for``)."""
        sl = self.slots
        hr = sl.hinged_rigid
        tol = SETTLE * float(np.abs(dphi[hr]).max(initial=0.0))
        free = hr & (states == 0) & (np.abs(dphi) <= tol)
        on_up = free & (dphi > 0) & (phi >= sl.lock_positive * (1 - 1e-12))
        on_lo = free & (dphi < 0) & (phi <= -sl.lock_negative * (1 - 1e-12))
        dphi[on_up | on_lo] = 0.0

    def keep_first(self, states: np.ndarray, crit: list[int]) -> np.ndarray:
        """Per critical slot: whether the load path should first try keeping its state, i.e.
        whether it is locked with a moment that statics does not fix (for the ``states`` the
        last increment was solved for)."""
        mode, comp = self.slots.modes(states)
        _, lam, _, active, schur = self.rates(mode, comp)
        rows = schur.undetermined()
        undetermined = np.zeros(2 * self.E, bool)
        undetermined[active[rows[rows >= self.E] - self.E]] = True
        c = np.asarray(crit, dtype=np.int64)
        return (np.asarray(states)[c] != 0) & undetermined[c]

    def _increment(self, u: np.ndarray, lam: np.ndarray, active: np.ndarray) -> Increment:
        """The Increment of (u, lam); rotation rates below ROUND_OFF times the rate scale
        max(|theta|, |phi|, |z| / largest arm) are round-off (a mat that locked rigid turns by
        1e-16, which must not count as a rotation away from a stop) and are set to 0 (1e-9
        there cost 2e-8 of the heave against the QP: too coarse)."""
        s = self.fields(u, lam, active)
        scale = max(float(np.abs(u[1::3]).max(initial=0.0)), float(np.abs(u[2::3]).max(initial=0.0)),
                    float(np.abs(u[0::3]).max(initial=0.0)) / max(float(self.arms.max(initial=0.0)), 1e-300))
        s.rotation[np.abs(s.rotation) <= ROUND_OFF * scale] = 0.0
        return Increment(s.rotation, s.moment, np.concatenate([u, s.shear]))

    def terms(self, compliance: np.ndarray) -> SystemTerms:
        """The increment's saddle-point system for every slot mode (pontoon.formulations.system):
        unknowns (u (3n), shears (E), moments / scale (2E)); rows: K u + G^T lam = f, the heave
        rows G_h u = 0, per slot sc h.u - c sc^2 m = 0 (SPRING), sc h.u = 0 (LOCKED) or
        m = 0 (FREE).  No band (a general layout).  Its matrix is singular where locked loops
        make the rows dependent, which ``increment`` (the Schur solve) does not mind; a
        LinearSystem of such modes raises SingularSystemError when solved directly."""
        n3, E, sc = 3 * self.n, self.E, self.scale
        size = n3 + 3 * E
        shape = (size, size)
        h = self.heave_rows.tocoo()
        r = self.slot_rows.tocoo()
        slot_row = n3 + E + r.row
        cond = [(r.row, BUILT_IN)]
        comp = np.asarray(compliance, float)
        s = np.arange(2 * E)
        parts = [Terms.of(np.arange(n3), np.arange(n3), self.kdiag, shape),
                 Terms.of(n3 + h.row, h.col, h.data, shape), Terms.of(h.col, n3 + h.row, h.data, shape),
                 Terms.of(slot_row, r.col, sc * r.data, shape, cond),
                 Terms.of(r.col, slot_row, sc * r.data, shape, cond),
                 Terms.of(n3 + E + s, n3 + E + s, -1.0, shape, [(s, IF_FREE)]),
                 Terms.of(n3 + E + s, n3 + E + s, -comp * sc * sc, shape, [(s, IF_SPRING)])]
        A = Terms.concat(parts, shape)
        b = Terms.vector(np.arange(n3), self.f, size)
        zero = lambda rows: Terms.vector(np.zeros(0, int), np.zeros(0), rows)  # noqa: E731
        phi = Terms.of(r.row, r.col, r.data, (2 * E, size))
        mu = Terms.of(s, n3 + E + s, sc, (2 * E, size))
        out = Terms.of(np.arange(n3 + E), np.arange(n3 + E), 1.0, (n3 + E, size))
        return SystemTerms(A, b, phi, zero(2 * E), mu, zero(2 * E), out, zero(n3 + E), None,
                           "mat of rigid modules")

    def system(self, mode: np.ndarray, compliance: np.ndarray) -> LinearSystem:
        """The LinearSystem of the increment with slot ``mode`` (see ``terms``)."""
        mode = np.asarray(mode)
        if mode.size == 0:          # no connector: Terms needs one (unused) slot mode to index
            mode = np.array([FREE])
        return self.terms(compliance).evaluate(mode)

    def unpack(self, vector: np.ndarray, mu: np.ndarray) -> MatSolution:
        """The accumulated solution from an accumulated ``vector`` (u, shear) and ``mu``."""
        u = vector[:3 * self.n]
        return MatSolution(u[0::3], u[1::3], u[2::3], self.slot_rows @ u, np.asarray(mu).copy(),
                           vector[3 * self.n:].copy())
