"""The end state of an in-line array of rigid modules as a QP, assembled from the input data alone.

Independent of the load path's assembly (pontoon.formulations.rigid eliminates the hinges by
taking the hinge-point displacements as unknowns; pontoon.checks.qp reuses those arrays): here
the unknowns are the modules' own degrees of freedom, heave z_m and pitch theta_m (slope dz/dx,
docs/method.md section 2), and every quantity is computed here from the Structure's fields.

Energy (eqs 3.2-3.5: each module a rigid body on its hydrostatic springs)

    E = sum_m 1/2 A_m z_m^2 + 1/2 B_m theta_m^2 - F_m z_m - M_m theta_m
        - sum_j P_j w_j + sum_elastic 1/2 k_j phi_j^2

with A = rho g L b (3.3), B = rho g L b d GM_L (3.4), GM_L = d/2 + L^2/(12 d) - D/2 (3.5);
F_m = centre force + uniform load times L; M_m = centre moment + the module's share of the joint
moments (half of each at an interior joint, all of it at a free end: pontoon.model.structure.Loads);
P_j the joint forces, acting at the joint's point w_j: the hinge of joint j (mid-gap, at the
arm a_m = (L_m + gap)/2 from the centre of the module on either side: eq 3.20, L1 = gap), and at a
free end the point at the same arm beyond the module (docs/method.md section 3).

Constraints, with phi_j = theta_{j-1} - theta_j the relative rotation of joint j:

* every interior joint is a hinge (eq 3.20 in this sign convention):
  z_{j-1} + a_{j-1} theta_{j-1} - (z_j - a_j theta_j) = 0;
* a rigid joint: phi_j = 0; an elastic joint: the spring energy above; a hinged joint: nothing;
* a hinged-rigid joint: -lock_negative <= phi_j <= lock_positive (infinite stops dropped);
* a symmetric half: the last module is the axis module, half of it (heave stiffness A/2, half
  of its centre force and uniform load; the axis joint carries no load) with theta = 0.

Outputs from the minimiser and its multipliers: the joint moment mu_j is the multiplier of the
rotation constraint (upper stop minus lower stop; k phi for a spring), the force that hinge j
passes to the module on its right is the multiplier of the hinge row, and the moment on the axis
of a half is found by statics of the half module (from its hinge to the axis).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp

from pontoon.checks import convex
from pontoon.model.structure import Kind, Structure


@dataclass
class ChainEndState:
    """The QP end state: module ``heave`` and ``pitch`` (n), joint relative ``rotation`` and
    ``moment`` (n+1, joints 0..n; joint n of a half is the axis), ``hinge_force`` (n+1: the force
    hinge j exerts on the module to its right, downward positive, 0 at the ends) and ``solution``
    (the QP's point, multipliers and KKT residuals)."""

    heave: np.ndarray
    pitch: np.ndarray
    rotation: np.ndarray
    moment: np.ndarray
    hinge_force: np.ndarray
    solution: convex.QPSolution


@dataclass
class ChainQP:
    """The assembled problem and the bookkeeping that reads its answer: ``rot`` (n+1, 2n) maps
    the unknowns to joint rotations phi, ``rows`` names each constraint (kind, joint)."""

    qp: convex.QP
    rot: sp.csr_matrix
    eq_rows: list[tuple[str, int]]
    in_rows: list[tuple[str, int]]
    springs: dict[int, float]


def _module_data(s: Structure):
    """A, B (eqs 3.3-3.5), the arms a and the loads F, M of each module, from the input fields."""
    n = s.n
    rho_g = s.water.density * s.water.g
    L = np.array([m.length for m in s.modules], float)
    b = np.array([m.breadth for m in s.modules], float)
    d = np.array([m.draft for m in s.modules], float)
    D = np.array([m.height for m in s.modules], float)
    gm = d / 2 + L ** 2 / (12 * d) - D / 2
    A = rho_g * L * b
    B = rho_g * L * b * d * gm
    arm = (L + s.gap) / 2
    ld = s.loads
    F = np.asarray(ld.centre_forces, float) + np.asarray(ld.uniform, float) * L
    M = np.asarray(ld.centre_moments, float).copy()
    jm = np.asarray(ld.joint_moments, float)
    for j in range(n + 1):
        left, right = j - 1, j            # the modules at joint j
        if left < 0:
            M[right] += jm[j]
        elif right > n - 1:
            M[left] += jm[j]
        else:
            M[left] += jm[j] / 2
            M[right] += jm[j] / 2
    if s.symmetric_half:
        A[-1] /= 2
        B[-1] /= 2
        F[-1] /= 2
    return A, B, arm, F, M


def assemble(s: Structure) -> ChainQP:
    """The QP of the module docstring for the in-line structure ``s``; unknowns
    x = (z_0, theta_0, z_1, theta_1, ..., z_{n-1}, theta_{n-1})."""
    n = s.n
    A, B, arm, F, M = _module_data(s)
    iz, it = 2 * np.arange(n), 2 * np.arange(n) + 1
    P = sp.lil_matrix((2 * n, 2 * n))
    q = np.zeros(2 * n)
    P[iz, iz] = A
    P[it, it] = B
    q[iz] -= F
    q[it] -= M
    # joint forces at their points: joint j on the left module's right point (j >= 1), joint 0
    # on module 0's left point
    jf = np.asarray(s.loads.joint_forces, float)
    for j in range(n + 1):
        if j == 0:
            q[iz[0]] -= jf[0]
            q[it[0]] += jf[0] * arm[0]
        else:
            q[iz[j - 1]] -= jf[j]
            q[it[j - 1]] -= jf[j] * arm[j - 1]
    rot = sp.lil_matrix((n + 1, 2 * n))
    for j in range(1, n):
        rot[j, it[j - 1]] = 1.0
        rot[j, it[j]] = -1.0
    eq, eq_rows, ineq, din, in_rows = [], [], [], [], []
    springs: dict[int, float] = {}
    for j in range(1, n):
        row = np.zeros(2 * n)
        row[iz[j - 1]], row[it[j - 1]] = 1.0, arm[j - 1]
        row[iz[j]], row[it[j]] = -1.0, arm[j]
        eq.append(row)
        eq_rows.append(("hinge", j))
    for j, c in enumerate(s.connections, start=1):
        r = rot[j].toarray().ravel()
        if c.kind == Kind.RIGID:
            eq.append(r)
            eq_rows.append(("rigid", j))
        elif c.kind == Kind.ELASTIC and c.stiffness > 0:
            springs[j] = float(c.stiffness)
            P[it[j - 1], it[j - 1]] += c.stiffness
            P[it[j], it[j]] += c.stiffness
            P[it[j - 1], it[j]] -= c.stiffness
            P[it[j], it[j - 1]] -= c.stiffness
        elif c.kind == Kind.HINGED_RIGID:
            if np.isfinite(c.lock_positive):
                ineq.append(r); din.append(c.lock_positive); in_rows.append(("upper", j))
            if np.isfinite(c.lock_negative):
                ineq.append(-r); din.append(c.lock_negative); in_rows.append(("lower", j))
    if s.symmetric_half:
        row = np.zeros(2 * n)
        row[it[n - 1]] = 1.0
        eq.append(row)
        eq_rows.append(("axis", n))
    G = sp.csr_matrix(np.array(eq).reshape(-1, 2 * n))
    C = sp.csr_matrix(np.array(ineq).reshape(-1, 2 * n))
    qp = convex.QP(sp.csc_matrix(P), q, G, np.zeros(G.shape[0]), C, np.array(din, float))
    return ChainQP(qp, sp.csr_matrix(rot), eq_rows, in_rows, springs)


def end_state(s: Structure) -> ChainEndState:
    """Solve the QP of ``s`` and read heave, pitch, joint rotations and moments, hinge forces."""
    prob = assemble(s)
    sol = convex.solve(prob.qp)
    n = s.n
    z, theta = sol.x[0::2].copy(), sol.x[1::2].copy()
    phi = prob.rot @ sol.x
    mu = np.zeros(n + 1)
    hinge = np.zeros(n + 1)
    for (kind, j), y in zip(prob.eq_rows, sol.y):
        if kind == "hinge":
            hinge[j] = y
        elif kind == "rigid":
            mu[j] = y
    for (kind, j), zz in zip(prob.in_rows, sol.z):
        mu[j] += zz if kind == "upper" else -zz
    for j, k in prob.springs.items():
        mu[j] = k * phi[j]
    if s.symmetric_half:
        phi[n] = 0.0
        v = hinge[n - 1] if n > 1 else float(s.loads.joint_forces[0])   # n = 1: the free end's load
        mu[n] = _axis_moment(s, v, z[-1], mu[n - 1] if n > 1 else 0.0)
    return ChainEndState(z, theta, phi, mu, hinge, sol)


def _axis_moment(s: Structure, v: float, z: float, m_hinge: float) -> float:
    """Sagging moment at the axis of a symmetric half, by statics of the half axis module
    (length L/2 from the axis): the hinge's moment ``m_hinge`` and force ``v`` (downward, at the
    arm a from the axis), the uniform load q and the buoyancy rho g b z over L/2 at the arm L/4;
    a centre force acts on the axis itself (no arm).  Summing moments of the forces left of the
    axis, each at its (negative) abscissa: m_hinge - v a - (q - rho g b z) L^2 / 8."""
    m = s.modules[-1]
    q = float(s.loads.uniform[-1])
    a = (m.length + s.gap) / 2
    k = s.water.density * s.water.g * m.breadth
    return m_hinge - v * a - (q - k * z) * m.length ** 2 / 8
