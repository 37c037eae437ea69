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
diagonals, solved by scipy.linalg.solve_banded in O(n).

In a symmetric half structure the last module is the axis module: half of its length (heave
stiffness A/2, half of its loads) with theta = 0; mu_n, reported, is the bending moment on the
axis by statics of the half module.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.linalg import LinAlgError, solve_banded

from pontoon.errors import SingularSystemError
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
        self.a = (s.lengths + s.gap) / 2.0
        self.A = np.array([h.heave for h in s.hydro])
        self.B = np.array([h.pitch for h in s.hydro])
        ld = s.loads
        self.Fz = ld.centre_forces + ld.uniform * s.lengths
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
        self._assemble()

    # -- assembly -----------------------------------------------------------------------------
    def _assemble(self) -> None:
        n, a = self.n, self.a
        # T_m maps (w_m, w_{m+1}) -> (z_m, theta_m)
        t = np.empty((n, 2, 2))
        t[:, 0, 0] = t[:, 0, 1] = 0.5
        t[:, 1, 0], t[:, 1, 1] = -0.5 / a, 0.5 / a
        k = (np.einsum("mki,mk,mkj->mij", t, np.stack([self.A, self.B], 1), t))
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

    def solve(self, mode: np.ndarray, compliance: np.ndarray, target: np.ndarray,
              load_factor: float = 1.0) -> RigidSolution:
        """Solve for joint ``mode`` (FREE/SPRING/LOCKED per joint 0..n), ``compliance`` 1/k (used
        for SPRING) and ``target`` phi (used for LOCKED), with the loads times ``load_factor``."""
        n, sc = self.n, self.scale
        mode = np.asarray(mode).copy()
        mode[0] = FREE
        if not self.half:
            mode[n] = FREE
        size = self.system_size()
        ab = np.zeros((7, size))
        def put(i, j, v):  # noqa: E306 - scatter into LAPACK band storage
            np.add.at(ab, (3 + i - j, j), v)
        m = np.arange(n)
        iw0, iw1 = 2 * m, 2 * m + 2
        k = self.kmod
        put(iw0, iw0, k[:, 0, 0]); put(iw0, iw1, k[:, 0, 1])
        put(iw1, iw0, k[:, 1, 0]); put(iw1, iw1, k[:, 1, 1])
        j = np.arange(n + 1)
        imu = 2 * j + 1
        active = mode != FREE
        for off, col in ((-1, 0), (0, 1), (1, 2)):
            jj = j + off
            ok = active & (jj >= 0) & (jj <= n) & (self.c[:, col] != 0)
            v = self.c[ok, col] * sc
            put(imu[ok], 2 * jj[ok], v)
            put(2 * jj[ok], imu[ok], v)
        d = np.where(mode == FREE, 1.0, np.where(mode == SPRING, compliance, 0.0))
        put(imu, imu, np.where(mode == FREE, -1.0, -d * sc * sc))
        rhs = np.zeros(size)
        rhs[2 * j] = self.f * load_factor
        rhs[imu] = np.where(mode == LOCKED, target * sc, 0.0)
        try:
            x = solve_banded((3, 3), ab, rhs, check_finite=False)
        except (LinAlgError, ValueError) as exc:
            raise SingularSystemError(f"rigid-module system is singular: {exc}") from None
        if not np.all(np.isfinite(x)):
            raise SingularSystemError("rigid-module system is singular (non-finite solution)")
        w, mu = x[0::2], x[1::2] * sc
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
    def increment(self, mode: np.ndarray, compliance: np.ndarray):
        """The response to the whole load with locked joints held (target 0)."""

        sol = self.solve(mode, compliance, np.zeros(self.n + 1))
        return Increment(sol.phi, sol.mu, np.concatenate([sol.w, sol.shear.ravel()]))

    def axis_moment(self, vl: float, z: float, load_factor: float, m_left: float) -> float:
        """Sagging moment on the axis of a symmetric half, by statics of the half module from its
        hinge (moment ``m_left``, force ``vl`` at the arm a) to the axis:
        m_left - (vl a + (q - K z) (L/2) (L/4))."""
        L = self.structure.modules[-1].length
        q = self.structure.loads.uniform[-1] * load_factor
        K = 2 * self.A[-1] / L
        return m_left - (vl * self.a[-1] + (q - K * z) * L * L / 8)

    def unpack(self, vector: np.ndarray, mu: np.ndarray) -> RigidSolution:
        """The accumulated solution from an accumulated ``vector`` and ``mu``."""
        n = self.n
        w = vector[: n + 1]
        shear = vector[n + 1:].reshape(n, 2)
        z, theta, phi = self.kinematics(w)
        if self.half:
            mu = mu.copy()
            mu[n] = self.axis_moment(shear[-1, 0], z[-1], 1.0, mu[n - 1])
        return RigidSolution(w, mu, z, theta, phi, shear, np.stack([mu[:-1], mu[1:]], 1))
