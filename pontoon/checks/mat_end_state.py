"""The end state of a mat as a convex QP, assembled from the mat's input data by its own code.

Independent of pontoon.formulations.rigid_mat (which the load path uses): the unknowns are the
module motions x = (z, theta, phi) per module (3n), but every term is written here from the
plan geometry, not from the formulation's rows:

* energy: 1/2 sum (rho g L b z^2 + rho g L b d GM_L theta^2 + rho g L b d GM_T phi^2), the
  metacentric heights written out (eqs 3.40-3.44), plus 1/2 k r^2 for each elastic rotation;
* work of the loads: each load at its plan point (X, Y) does P * w(X, Y) with
  w_m(X, Y) = z_m + theta_m (X - x_m) + phi_m (Y - y_m) about the module centre (x_m, y_m);
  moments M_1 theta + M_2 phi;
* every connector: w_a(p) = w_b(p) at the middle p of the shared edge (the point half-way across
  the gap), found from the centres and the module sizes; its two relative rotations are the
  slopes grad w = (theta, phi) of a minus b along the unit normal n from a to b (bending) and
  along the edge line's own axis t = (n_y, n_x), +y for a row connector, +x across (twist); rigid: both = 0 (equalities); hinged-rigid:
  -lock_negative <= r <= lock_positive (inequalities).

Solved by pontoon.checks.convex (Clarabel, active-set polish, own KKT residuals; least squares
where locked loops make the active constraints dependent).  It is the one mat QP:
pontoon.checks.end_state.check_end_state compares it with a MatResult.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp

from pontoon.checks import convex
from pontoon.model.mat import ROW, Mat
from pontoon.model.structure import Kind


@dataclass
class MatEndState:
    """The QP end state: module ``heave``, ``pitch``, ``roll``, the worst KKT residual ``kkt``
    and the solver's ``method``; ``stop_multipliers`` per slot (>= 0: the force the stop exerts,
    a valid choice where the moments are indeterminate)."""

    heave: np.ndarray
    pitch: np.ndarray
    roll: np.ndarray
    kkt: dict
    method: str
    stop_multipliers: np.ndarray


def _edge_geometry(mat: Mat):
    """Per connector: the edge middle p (X, Y), the unit normal n from a to b and the edge's
    direction t, the axis (+x or +y) along the edge line."""
    x, y = mat.centres()
    e = mat.edges
    a, b = e.a, e.b
    row = e.direction == ROW
    half = np.where(row, mat.length[a], mat.breadth[a]) / 2 + mat.gap / 2
    nx, ny = np.where(row, 1.0, 0.0), np.where(row, 0.0, 1.0)
    return x, y, x[a] + half * nx, y[a] + half * ny, (nx, ny), (ny, nx)


def assemble(mat: Mat) -> convex.QP:
    """The QP of ``mat`` (see the module docstring)."""
    n, e = mat.n, mat.edges
    rg = mat.water.weight_density
    L, b, d, D = mat.length, mat.breadth, mat.draft, mat.height
    heave = rg * L * b
    diag = np.stack([heave, heave * d * (d / 2 + L * L / (12 * d) - D / 2),
                     heave * d * (d / 2 + b * b / (12 * d) - D / 2)], 1).ravel()
    x, y, px, py, (nx, ny), (tx, ty) = _edge_geometry(mat)
    ld = mat.loads
    q = np.zeros(3 * n)
    np.add.at(q, 3 * np.arange(n), ld.force + ld.pressure * L * b)
    q[1::3] += ld.pitch_moment
    q[2::3] += ld.roll_moment
    m = ld.point_module
    X, Y = x[m] + ld.point_x, y[m] + ld.point_y
    for k, arm in ((0, np.ones_like(X)), (1, X - x[m]), (2, Y - y[m])):
        np.add.at(q, 3 * m + k, ld.point_force * arm)
    q = -q
    E = e.size
    idx = np.arange(E)
    # point continuity: w_a(p) - w_b(p) = 0
    cols = np.concatenate([3 * e.a, 3 * e.a + 1, 3 * e.a + 2, 3 * e.b, 3 * e.b + 1, 3 * e.b + 2])
    vals = np.concatenate([np.ones(E), px - x[e.a], py - y[e.a],
                           -np.ones(E), -(px - x[e.b]), -(py - y[e.b])])
    cont = sp.csr_matrix((vals, (np.tile(idx, 6), cols)), shape=(E, 3 * n))
    rot = []
    for (ux, uy) in ((nx, ny), (tx, ty)):     # bending (normal), twist (tangent)
        c = np.concatenate([3 * e.a + 1, 3 * e.a + 2, 3 * e.b + 1, 3 * e.b + 2])
        v = np.concatenate([ux, uy, -ux, -uy])
        rot.append(sp.csr_matrix((v, (np.tile(idx, 4), c)), shape=(E, 3 * n)))
    P = sp.diags(diag).tocsc()
    eq = [cont]
    for r, R in enumerate(rot):
        k = e.stiffness[:, r]
        spring = (e.kind == Kind.ELASTIC) & (k > 0)
        if spring.any():
            Rs = R[np.flatnonzero(spring)]
            P = (P + Rs.T @ sp.diags(k[spring]) @ Rs).tocsc()
        rigid = np.flatnonzero(e.kind == Kind.RIGID)
        eq.append(R[rigid])
    stops = _stop_rows(mat)
    G = sp.vstack(eq, format="csr")
    C = sp.vstack([sign * rot[r][on] for r, sign, on, _ in stops], format="csr")   # 4 blocks
    return convex.QP(P, q, G, np.zeros(G.shape[0]), C,
                     np.concatenate([bound for *_, bound in stops]))


def _stop_rows(mat: Mat):
    """The inequality rows, in order: per rotation r (0 bending, 1 twist) the upper (sign +1)
    then the lower (-1) stops of the hinged-rigid connectors, each block (r, sign, connectors,
    bounds) holding only the finite stops (an infinite one is no constraint)."""
    e = mat.edges
    hr = np.flatnonzero(e.kind == Kind.HINGED_RIGID)
    out = []
    for r in range(2):
        for sign, lock in ((1, e.lock_positive), (-1, e.lock_negative)):
            on = hr[np.isfinite(lock[hr, r])]
            out.append((r, sign, on, lock[on, r]))
    return out


def end_state(mat: Mat) -> MatEndState:
    """Solve the QP of ``mat``; stop multipliers mapped back to the slots (bending 2e, twist
    2e+1: the upper stop's multiplier minus the lower one's, i.e. the sagging moment)."""
    qp = assemble(mat)
    sol = convex.solve(qp)
    mult = np.zeros(2 * mat.edges.size)
    start = 0
    for r, sign, on, _ in _stop_rows(mat):
        mult[2 * on + r] += sign * sol.z[start:start + len(on)]
        start += len(on)
    u = sol.x
    return MatEndState(u[0::3], u[1::3], u[2::3], sol.kkt, sol.method, mult)
