"""Rigid-module formulation (thesis chapter 3): rigid pontoons on hydrostatic springs.

Each module m has heave z_m and pitch theta_m (slope dz/dx) with the hydrostatic stiffnesses
A = rho g L b and B = rho g L b d GM_L (eqs 3.2-3.5).  A hinge lies mid-gap, at the arm
a_m = (L_m + gap)/2 from the centres on both sides (eq 3.20).

Instead of inserting the hinge constraints row by row (eqs 3.8-3.19, subroutine COND), the hinge
constraints are eliminated exactly by a change of unknowns: the displacements w_j of the hinge
points (joints 0..n; joints 0 and n are the virtual hinge points at the free ends) give

    z_m = (w_m + w_{m+1}) / 2,        theta_m = (w_{m+1} - w_m) / (2 a_m),

so every hinge constraint (3.20) holds identically.  Each joint j then carries one more unknown,
its connection moment mu_j (sagging positive), with one row

    phi_j(w) - mu_j / k_j = phi_target_j,     phi_j = theta_{j-1} - theta_j,

where 1/k_j is the joint's compliance: infinite for a free hinge (the row reads mu_j = 0), 1/k for
an elastic joint (eq 3.35 with a spring; program ELASTIC), 0 for a rigid or locked joint
(eq 3.34, phi fixed; mu_j is then the Lagrange multiplier, the moment the stop carries).  In the
order (w_0, mu_0, w_1, mu_1, ..., w_n, mu_n) the system is banded with 3 sub- and 3 super-
diagonals, solved by scipy.linalg.solve_banded in O(n).  The system for every joint mode is
``terms`` (pontoon.formulations.system); ``system``, ``solve`` and ``increment`` evaluate it.

In a symmetric half structure the last module is the axis module: half of its length (heave
stiffness A/2, half of its loads) with theta = 0; mu_n, reported, is the bending moment on the
axis by statics of the half module.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from pontoon.formulations.system import (ALWAYS, BUILT_IN, IF_FREE, IF_SPRING, LinearSystem,
                                         SystemTerms, Terms)
from pontoon.model import Structure
from pontoon.model.chain import chain_slots
from pontoon.model.states import FREE, LOCKED, SPRING, Increment



@dataclass
class RigidSolution:
    """One linear solve: hinge displacements ``w`` (n+1), joint moments ``mu`` (n+1), module heave
    ``z`` and pitch ``theta`` (n), joint relative rotations ``phi`` (n+1; 0 at free ends),
    member end shears ``shear`` (n, 2) and end moments ``moment`` (n, 2)."""

    w: np.ndarray
    mu: np.ndarray
    z: np.ndarray
    theta: np.ndarray
    phi: np.ndarray
    shear: np.ndarray
    moment: np.ndarray


class RigidModules:
    """The chapter 3 model of ``structure``, assembled once; ``solve`` for any joint modes."""

    def __init__(self, structure: Structure):
        s = structure
        self.structure, self.n, self.half = s, s.n, s.symmetric_half
        self.slots = chain_slots(s)
        n = self.n
        lengths = s.lengths
        self.a = (lengths + s.gap) / 2.0
        self.A = np.array([h.heave for h in s.hydro])
        self.B = np.array([h.pitch for h in s.hydro])
        ld = s.loads
        self.Fz = ld.centre_forces + ld.uniform * lengths
        jm = ld.joint_moments
        share_left = np.where(np.arange(n + 1) == n, 1.0, 0.5)  # share of M_j to module j-1
        share_left[0] = 0.0
        self.Mt = ld.centre_moments + jm[1:] * share_left[1:] + jm[:-1] * (1 - share_left[:-1])
        self.P = ld.joint_forces.astype(float).copy()
        if self.half:  # the axis module: half of it, theta = 0
            self.A[-1] /= 2
            self.B[-1] /= 2
            self.Fz[-1] /= 2
        self.scale = float(np.mean(self.a))
        self._terms = None
        self._assemble()

    # -- assembly -----------------------------------------------------------------------------
    def _assemble(self) -> None:
        n, a = self.n, self.a
        # T_m maps (w_m, w_{m+1}) -> (z_m, theta_m)
        t = np.empty((n, 2, 2))
        t[:, 0, 0] = t[:, 0, 1] = 0.5
        t[:, 1, 0], t[:, 1, 1] = -0.5 / a, 0.5 / a
        s = np.stack([self.A, self.B], 1)
        k = np.zeros((n, 2, 2))   # T^T diag(A, B) T, summed as einsum("mki,mk,mkj->mij") did
        for q in range(2):
            k += (t[:, q, :, None] * s[:, q, None, None]) * t[:, q, None, :]
        self.kmod = k
        f = np.zeros(n + 1)
        np.add.at(f, np.arange(n), t[:, 0, 0] * self.Fz + t[:, 1, 0] * self.Mt)
        np.add.at(f, np.arange(1, n + 1), t[:, 0, 1] * self.Fz + t[:, 1, 1] * self.Mt)
        self.f = f + self.P
        # phi rows: c[j] = coefficients of (w_{j-1}, w_j, w_{j+1})
        c = np.zeros((n + 1, 3))
        inv = 0.5 / a
        c[1:n, 0] = -inv[:-1]
        c[1:n, 1] = inv[:-1] + inv[1:]
        c[1:n, 2] = -inv[1:]
        if self.half:  # axis row: theta_{n-1} = 0
            c[n] = (-inv[-1], inv[-1], 0.0)
        self.c = c

    def system_size(self) -> int:
        return 2 * (self.n + 1)

    def forced(self, mode: np.ndarray) -> np.ndarray:
        """``mode`` with the free ends FREE (joint n stays as given in a symmetric half: the axis)."""
        mode = np.asarray(mode).copy()
        mode[0] = FREE
        if not self.half:
            mode[self.n] = FREE
        return mode

    def terms(self, compliance: np.ndarray) -> SystemTerms:
        """The increment's system for every joint mode (pontoon.formulations.system), unknowns
        ``(w_0, mu_0/sc, ..., w_n, mu_n/sc)`` with sc the mean arm: band (3, 3)."""
        key = np.asarray(compliance, float).tobytes()
        if self._terms is not None and self._terms[0] == key:
            return self._terms[1]
        n, sc, size = self.n, self.scale, self.system_size()
        shape = (size, size)
        m = np.arange(n)
        iw = np.stack([2 * m, 2 * m + 2], 1)
        # (rows, cols, values, slot, mask): the modules' blocks, unconditional, then the joint
        # rows and columns under their joint's mode
        parts = [(np.repeat(iw, 2, axis=1).ravel(), np.tile(iw, (1, 2)).ravel(),
                  self.kmod.ravel(), -1, ALWAYS)]
        j = np.arange(n + 1)
        imu = 2 * j + 1
        for off, col in ((-1, 0), (0, 1), (1, 2)):
            jj = j + off
            ok = (jj >= 0) & (jj <= n) & (self.c[:, col] != 0)
            v = self.c[ok, col] * sc
            for r, c in ((imu[ok], 2 * jj[ok]), (2 * jj[ok], imu[ok])):
                parts.append((r, c, v, j[ok], BUILT_IN))
        parts.append((imu, imu, np.full(n + 1, -1.0), j, IF_FREE))
        parts.append((imu, imu, -np.asarray(compliance, float) * sc * sc, j, IF_SPRING))
        A = _conditional(parts, shape)
        b = Terms.vector(2 * j, self.f, size)
        phi, mu, mu0, out, out0 = self._maps(sc)
        terms = SystemTerms(A, b, phi, _dense(np.zeros(n + 1)), mu, _dense(mu0), out, _dense(out0),
                            band=(3, 3), name="rigid-module system")
        self._terms = (key, terms)
        return terms

    def _maps(self, sc: float):
        """The maps of ``terms``: phi (theta_{j-1} - theta_j, 0 at the free ends), mu (mu_j, and
        on the axis of a symmetric half ``axis_moment`` as a map) and the output vector (w, then
        the member end shears of ``fields``) as unconditional Terms, with mu0 and out0 as dense
        vectors.  Built row by row with numpy, each entry the value (and rounding) of the
        expression in ``fields``; entries that come out 0 are left out.  O(n)."""
        n, size, a = self.n, self.system_size(), self.a
        m = np.arange(n)
        inv, ia = 0.5 / a, 1 / a
        th = np.ones(n, bool)                     # theta_m = inv_m (w_m+1 - w_m), 0 on the axis
        if self.half:
            th[-1] = False
        # phi_j = theta_{j-1} - theta_j at w_{j-1}, w_j, w_{j+1} (j = 1..n-1)
        j = np.arange(1, n)
        p = np.stack([np.where(th[j - 1], -inv[j - 1], 0.0),
                      np.where(th[j - 1], inv[j - 1], 0.0) + np.where(th[j], inv[j], 0.0),
                      np.where(th[j], -inv[j], 0.0)], 1)
        phi = _rows(j, 2 * j[:, None] + np.array([-2, 0, 2]), p, (n + 1, size))
        # member ends: R = Fz - A z, E = Mt - B theta + mu_m - mu_m+1 (per unknown w_m, mu_m/sc,
        # w_m+1, mu_m+1/sc), vl = -(R - E/a)/2, vr = -(R + E/a)/2
        R = np.stack([-self.A * 0.5, np.zeros(n), -self.A * 0.5, np.zeros(n)], 1)
        E = np.stack([np.where(th, -self.B * -inv, 0.0), np.full(n, sc),
                      np.where(th, -self.B * inv, 0.0), np.full(n, -sc)], 1)
        iaE = ia[:, None] * E
        vl, vr = -0.5 * (R - iaE), -0.5 * (R + iaE)
        if self.half:   # the axis module: vl = -R, vr = 0
            vl[-1], vr[-1] = -R[-1], 0.0
        cols = 2 * m[:, None] + np.arange(4)
        shear = _rows(n + 1 + np.arange(2 * n), np.repeat(cols, 2, axis=0),
                      np.stack([vl, vr], 1).reshape(2 * n, 4), (3 * n + 1, size))
        w = np.arange(n + 1)
        out = Terms.concat([Terms.of(w, 2 * w, 1.0, (3 * n + 1, size)), shear])
        vl0, vr0 = -0.5 * (self.Fz - self.Mt / a), -0.5 * (self.Fz + self.Mt / a)
        mrow = np.full((n + 1, 3), 0.0)
        mrow[:, 1] = sc
        mu0 = np.zeros(n + 1)
        if self.half:   # mu_n by statics (axis_moment)
            vl0[-1], vr0[-1] = -self.Fz[-1], 0.0
            L = self.structure.modules[-1].length
            K = 2 * self.A[-1] / L
            c = (K * L * L / 8 - self.A[-1] * self.a[-1]) * 0.5
            mrow[n, 0], mrow[n, 2] = c, c          # its middle entry: sc, as every row's
            mu0[n] = self.Fz[-1] * self.a[-1] - self.structure.loads.uniform[-1] * L * L / 8
        mcol = 2 * w[:, None] + np.array([-1, 1, 3])
        if self.half:
            mcol[n] = (2 * n - 2, 2 * n - 1, 2 * n)
        mu = _rows(w, mcol, mrow, (n + 1, size))
        return phi, mu, mu0, out, np.r_[np.zeros(n + 1), np.ravel(np.stack([vl0, vr0], 1))]

    def system(self, mode: np.ndarray, compliance: np.ndarray) -> LinearSystem:
        """The LinearSystem of the increment with joint ``mode`` (pontoon.formulations.system)."""
        return self.terms(compliance).evaluate(self.forced(mode))

    def solve(self, mode: np.ndarray, compliance: np.ndarray, target: np.ndarray,
              load_factor: float = 1.0) -> RigidSolution:
        """Solve for joint ``mode`` (FREE/SPRING/LOCKED per joint 0..n), ``compliance`` 1/k (used
        for SPRING) and ``target`` phi (used for LOCKED), with the loads times ``load_factor``."""
        mode = self.forced(mode)
        system = self.system(mode, compliance)
        rhs = system.rhs * load_factor
        rhs[1::2] += np.where(mode == LOCKED, np.asarray(target) * self.scale, 0.0)
        x = system.solve(rhs)
        w, mu = x[0::2], x[1::2] * self.scale
        return self.fields(w, mu, load_factor)

    def kinematics(self, w: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Module heave z and pitch theta, and joint relative rotations phi, from the hinge
        displacements ``w`` (theta = 0 for the axis module of a symmetric half)."""
        n = self.n
        z = 0.5 * (w[:-1] + w[1:])
        theta = (w[1:] - w[:-1]) / (2 * self.a)
        if self.half:
            theta[-1] = 0.0
        phi = np.zeros(n + 1)
        phi[1:n] = theta[:-1] - theta[1:]
        return z, theta, phi

    def fields(self, w: np.ndarray, mu: np.ndarray, load_factor: float = 1.0) -> RigidSolution:
        """Module motions, joint rotations and member end forces from ``w`` and ``mu``."""
        n, a = self.n, self.a
        z, theta, phi = self.kinematics(w)
        R = self.Fz * load_factor - self.A * z
        mext = self.Mt * load_factor - self.B * theta + mu[:-1] - mu[1:]
        vr = -(R + mext / a) / 2
        vl = -(R - mext / a) / 2
        if self.half:
            vl[-1], vr[-1] = -R[-1], 0.0
            mu = mu.copy()
            mu[n] = self.axis_moment(vl[-1], z[-1], load_factor, mu[n - 1])
        return RigidSolution(w, mu, z, theta, phi, np.stack([vl, vr], 1),
                             np.stack([mu[:-1], mu[1:]], 1))

    # -- the load-path interface (pontoon.path.loadpath.Formulation) ---------------------------------
    def increment(self, mode: np.ndarray, compliance: np.ndarray) -> Increment:
        """The response to the whole load with locked joints held (target 0): phi, mu and the
        output vector (w, shear.ravel()) of ``system(mode, compliance)``."""
        return self.system(mode, compliance).increment()

    def axis_moment(self, vl: float, z: float, load_factor: float, m_left: float) -> float:
        """Sagging moment on the axis of a symmetric half, by statics of the half module from its
        hinge (moment ``m_left``, force ``vl`` at the arm a) to the axis:
        m_left - (vl a + (q - K z) (L/2) (L/4))."""
        L = self.structure.modules[-1].length
        q = self.structure.loads.uniform[-1] * load_factor
        K = 2 * self.A[-1] / L
        return m_left - (vl * self.a[-1] + (q - K * z) * L * L / 8)

    def unpack(self, vector: np.ndarray, mu: np.ndarray) -> RigidSolution:
        """The accumulated solution from an accumulated ``vector`` and ``mu``.  On the axis of a
        symmetric half ``mu[n]`` is already the axis moment at the step's load (the mu map of
        ``terms`` is ``axis_moment`` as a map, its constant scaled by each increment's load):
        kept as it is.  (Recomputed here with the whole uniform load, it was the end state's
        value at every step: the axis module's end moment wrong before load factor 1.)"""
        n = self.n
        w = vector[: n + 1]
        shear = vector[n + 1:].reshape(n, 2)
        z, theta, phi = self.kinematics(w)
        return RigidSolution(w, mu, z, theta, phi, shear, np.stack([mu[:-1], mu[1:]], 1))


def _rows(rows, cols, values, shape) -> Terms:
    """Unconditional Terms of rows ``rows`` (m) with the entries ``cols``, ``values`` (m, k)
    each, row by row in column order, zeros left out."""
    rows = np.broadcast_to(np.asarray(rows)[:, None], values.shape)
    on = values != 0
    return Terms.of(rows[on], cols[on], values[on], shape)


def _dense(v: np.ndarray) -> Terms:
    """A dense vector as an unconditional one-column Terms of its non-zero entries."""
    i = np.flatnonzero(v)
    return Terms.vector(i, v[i], len(v))


def _conditional(parts, shape) -> Terms:
    """Terms of ``parts`` (rows, cols, values, slot, mask), each with one condition (slot -1:
    none), in their order: what Terms.concat of Terms.of would give, without its broadcasting."""
    size = [len(p[0]) for p in parts]
    rows, cols, values = (np.concatenate([np.asarray(p[i]) for p in parts]) for i in range(3))
    slot, mask = (np.concatenate([np.broadcast_to(np.asarray(p[i], np.int64), k)
                                  for p, k in zip(parts, size)]) for i in (3, 4))
    return Terms(rows.astype(np.int64), cols.astype(np.int64), values.astype(float),
                 slot[:, None], mask[:, None], shape)
