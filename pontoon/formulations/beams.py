"""Beam-on-elastic-foundation formulation (thesis chapter 4, program PONTOON).

Each module is one element of length L (the gap is not modelled), EI from the module, on the
foundation K = rho g b.  The joint states pick each element's end conditions (section 4.1.8): a
free (hinged) joint is a pinned end of both elements, a locked or rigid joint a built-in end with
one shared rotation, an elastic joint a built-in end on each side with its own rotation and a
spring k between them.  Free ends are pinned (no moment).

Unknowns per joint j, in this order (banded, 7 sub- and super-diagonals):

    y_j,  r_j^L (slope of element j-1 at j),  r_j^R (slope of element j at j),  mu_j

with the joint row  (r^L - r^R) - mu/k = phi_target  as in pontoon.formulations.rigid (k = 0 for a locked
joint: mu is then the moment its stop carries, sagging positive).  A rotation that is not a DOF
(pinned end) has the row r = 0 and mu_j = 0.  The relative rotation of a free joint is
phi_j = slope of element j-1 at its right end - slope of element j at its left end, both from the
element shapes (PONTOON used the chords, appendix G line 176).

Member end forces follow eq 4.81: (T_L, M_L, -T_R, -M_R) = (A + B) delta - P; M_L and M_R are
then the sagging-positive bending moments at the element ends, as in Appendix H.

A symmetric half: with the printed coefficients as PONTOON does it (appendix G lines 56-60): the
last member is half the centre module, length L/2, pinned-built-in with zero slope on the axis
(joint n is the axis), half of the module's centre force acting there.  With the derived
coefficients the centre module is the same element as in the whole structure (both ends in the
state of joint n-1: pinned-pinned or built-in) reduced by symmetry, y_n = y_{n-1} and
y_n' = -y_{n-1}', with half its energy, so that the half structure gives exactly the whole
structure's answer; joint n is reported on the axis (the centre of the centre module: its
deflection from the shape, zero slope and shear, the moment by statics).  (PONTOON's L/2 element is a finer
mesh than its own whole-structure element, so its half and whole disagree slightly.)
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.linalg import LinAlgError, solve_banded

from pontoon.formulations.elements import DERIVED, X, Coefficients, Ends, element_load, element_stiffness, shape_polys
from pontoon.errors import SingularSystemError, ValidationError
from pontoon.model import Structure
from pontoon.model.chain import chain_slots
from pontoon.formulations.printed import PrintedHistory
from pontoon.model.states import FREE, LOCKED, SPRING, Increment

BW = 7


#: Largest EI / (K L^4) of a module that the beam formulation solves. Beyond it the foundation
#: terms (K L) are lost to round-off beside the bending terms (EI / L^3) of the element matrices
#: and the solve returns wrong numbers without any warning: measured on three rigidly joined
#: Table 1 modules against the rigid limit, the mean displacement is off by 1e-7 at 1e6, 4e-6 at
#: 1e9, 1.2e-4 at 1e11 and 3e-2 at 2.8e13 (the reciprocal condition number of the equilibrated
#: system falls as 4e-3 / ratio). Such a module is rigid for all purposes: use rigid modules.
STIFFNESS_RATIO_MAX = 1e9


def _check_stiffness_ratio(EI: np.ndarray, K: np.ndarray, L: np.ndarray) -> None:
    ratio = EI / (K * L ** 4)
    worst = int(np.argmax(ratio))
    if not ratio[worst] <= STIFFNESS_RATIO_MAX:
        raise SingularSystemError(
            f"beam system is numerically singular: module {worst + 1} has EI / (K L^4) = "
            f"{ratio[worst]:.3g} > {STIFFNESS_RATIO_MAX:g}, so its foundation is lost to "
            "round-off beside its bending stiffness; it is rigid: use the rigid-modules formulation")


@dataclass
class BeamSolution:
    """Joint deflections ``y`` (n+1), slopes left/right of each joint ``slope`` (n+1, 2), joint
    relative rotations ``phi`` and moments ``mu`` (n+1), member end forces ``forces`` (n, 4) as
    (T_L, M_L, T_R, M_R) of eq 4.81."""

    y: np.ndarray
    slope: np.ndarray
    phi: np.ndarray
    mu: np.ndarray
    forces: np.ndarray


class BeamModules:
    """The chapter 4 model of ``structure`` with element ``coefficients``."""

    def __init__(self, structure: Structure, coefficients: str | Coefficients = "derived"):
        s = structure
        self.structure, self.n, self.half = s, s.n, s.symmetric_half
        self.slots = chain_slots(s)
        if coefficients not in ("derived", "printed") and not isinstance(coefficients, Coefficients):
            raise ValidationError("coefficients", coefficients, "must be 'printed' or 'derived'")
        self.printed = coefficients == "printed"
        self.coef = coefficients if isinstance(coefficients, Coefficients) else DERIVED
        for i, m in enumerate(s.modules):
            if m.EI is None:
                raise ValidationError(f"structure.modules[{i + 1}].EI", None,
                                      "is required by the beam formulation")
        self.EI = np.array([m.EI for m in s.modules], float)
        self.K = np.array([h.foundation for h in s.hydro])
        self.L = s.lengths.astype(float).copy()
        _check_stiffness_ratio(self.EI, self.K, self.L)
        ld = s.loads
        self.q = ld.uniform.astype(float).copy()
        self.Fc = ld.centre_forces.astype(float).copy()
        self.Mc = ld.centre_moments.astype(float).copy()
        self.P = ld.joint_forces.astype(float).copy()
        self.Mj = ld.joint_moments.astype(float).copy()
        self.sym = self.half and not self.printed
        if self.half and self.printed:   # PONTOON: a half-length member ending on the axis
            self.L[-1] /= 2
            self.P[-1] += self.Fc[-1] / 2   # half of the axis module's centre force, at the axis
            self.Fc[-1] = 0.0
        #: PONTOON's rule (lines 111-112): a joint moment acts only where the end is built in
        self.moments_at_locked_only = False
        self.history = PrintedHistory(self.EI, self.K, self.L, self.q) if self.printed else None

    def element_ends(self, mode: np.ndarray) -> np.ndarray:
        fixed = mode != FREE
        fixed[0] = False
        if not self.half:
            fixed[-1] = False
        return 2 * fixed[:-1].astype(int) + fixed[1:].astype(int)

    def element_arrays(self, ends: np.ndarray):
        """Stiffness (n,4,4) and load vectors (n,4) of every element for its ``ends`` code."""
        n = self.n
        k = np.zeros((n, 4, 4))
        p = np.zeros((n, 4))
        for code in np.unique(ends):
            sel = ends == code
            e = Ends(int(code))
            L = self.L[sel]
            k[sel] = element_stiffness(self.coef, e, self.EI[sel], self.K[sel], L)
            p[sel] = element_load(self.coef, e, self.q[sel], L)
            N = self.coef.shape(e, 0.5)
            dN = self.coef.slope(e, 0.5)
            D = np.stack([np.ones_like(L), L, np.ones_like(L), L], 1)
            p[sel] += (self.Fc[sel][:, None] * N + (self.Mc[sel] / L)[:, None] * dN) * D
        return k, p

    def end_slope_rows(self, ends: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Rows s.t. slope at the left end = rowL . delta and at the right end = rowR . delta."""
        n = self.n
        rl, rr = np.zeros((n, 4)), np.zeros((n, 4))
        D = np.stack([np.ones(n), self.L, np.ones(n), self.L], 1) / self.L[:, None]
        for code in np.unique(ends):
            sel = ends == code
            rl[sel] = self.coef.slope(Ends(int(code)), 0.0) * D[sel]
            rr[sel] = self.coef.slope(Ends(int(code)), 1.0) * D[sel]
        return rl, rr

    def solve(self, mode: np.ndarray, compliance: np.ndarray, target: np.ndarray,
              load_factor: float = 1.0) -> BeamSolution:
        n = self.n
        mode = np.asarray(mode).copy()
        mode[0] = FREE
        if not self.half:
            mode[n] = FREE
        ends = self.element_ends(mode)
        printed_ends = ends.copy()
        if self.sym:   # the centre module, both ends in the state of joint n-1 (symmetry)
            ends[-1] = Ends.PINNED_PINNED if mode[n - 1] == FREE else Ends.FIXED_FIXED
        k, p = self.element_arrays(ends)
        jm = self.Mj * load_factor
        rl, rr = self.end_slope_rows(ends)
        # joint moments: half to each element end at the joint (all of it at an end joint)
        p = p * load_factor
        ml, mr = rl, rr        # the rows that take joint moments (rl, rr stay the slope rows)
        if self.moments_at_locked_only:
            ml = rl * (ends >= 2)[:, None]
            mr = rr * (ends % 2 == 1)[:, None]
        p += (jm[:-1] * np.where(np.arange(n) == 0, 1.0, 0.5))[:, None] * ml
        p += (jm[1:] * np.where(np.arange(1, n + 1) == n, 1.0, 0.5))[:, None] * mr
        size = 4 * (n + 1)
        m = np.arange(n)
        dof = np.stack([4 * m, 4 * m + 2, 4 * m + 4, 4 * m + 5], 1)   # y_m, r^R_m, y_m+1, r^L_m+1
        ab = np.zeros((2 * BW + 1, size))
        ii = np.repeat(dof, 4, axis=1).ravel()
        jj = np.tile(dof, (1, 4)).ravel()
        kg = k
        if self.printed:  # PONTOON's global matrix: pinned-pinned plus its differences
            kg = element_stiffness(self.coef, Ends.PINNED_PINNED, self.EI, self.K, self.L)
            kg = kg + self.history.changes(printed_ends)[0]
        rhs = np.zeros(size)
        last = n - 1 if self.sym else n          # elements assembled as they are
        sel = slice(0, 16 * last)
        np.add.at(ab, (BW + ii[sel] - jj[sel], jj[sel]), kg[:last].reshape(-1))
        np.add.at(rhs, dof[:last].ravel(), p[:last].ravel())
        if self.sym:   # half of the centre module with y_j = y_i and y_j' = -y_i' (symmetry)
            T = np.array([[1.0, 0.0], [0.0, 1.0], [1.0, 0.0], [0.0, -1.0]])
            kr, pr = 0.5 * T.T @ kg[-1] @ T, 0.5 * T.T @ p[-1]
            d2 = dof[-1, :2]
            for a in range(2):
                rhs[d2[a]] += pr[a]
                for b in range(2):
                    ab[BW + d2[a] - d2[b], d2[b]] += kr[a, b]
        rhs[4 * np.arange(n + 1)] += self.P * load_factor
        scale = float(np.max(np.abs(k[:, [0, 2], [0, 2]])))
        lscale = float(np.mean(self.L))
        # a rotation that is not a DOF: r = 0
        lfix = np.concatenate([[False], ends % 2 == 1])           # r^L_j exists
        rfix = np.concatenate([ends >= 2, [False]])                # r^R_j exists
        if self.sym:   # joint n: y_n and r^L_n follow by symmetry (dummy rows)
            lfix[n] = False
            ab[BW, 4 * n] += scale
        for exists, off in ((lfix, 1), (rfix, 2)):
            idx = 4 * np.flatnonzero(~exists) + off
            ab[BW, idx] += scale * lscale**2
        # joint rows: (r^L - r^R) - mu / k = target, with mu = c * unknown (scaling)
        j = np.arange(n + 1)
        imu = 4 * j + 3
        c = scale * lscale
        active = mode != FREE
        if self.sym:
            active[n] = False
        for exists, off, sign in ((lfix, 1, 1.0), (rfix, 2, -1.0)):
            sel = active & exists
            ab[BW + imu[sel] - (4 * j[sel] + off), 4 * j[sel] + off] += sign * c
            ab[BW + (4 * j[sel] + off) - imu[sel], imu[sel]] += sign * c
        d = np.where(mode == SPRING, compliance, 0.0)
        ab[BW, imu] = np.where(active, -d * c * c, -1.0)
        rhs[imu] = np.where(mode == LOCKED, target * c, 0.0)
        try:
            x = solve_banded((BW, BW), ab, rhs, check_finite=False)
        except (LinAlgError, ValueError) as exc:
            raise SingularSystemError(f"beam system is singular: {exc}") from None
        if not np.all(np.isfinite(x)):
            raise SingularSystemError("beam system is singular (non-finite solution)")
        if self.sym:
            x[4 * n], x[4 * n + 1] = x[4 * n - 4], -x[4 * n - 2]
        delta = x[dof]
        mu = x[imu] * c
        if self.sym:
            mu[n] = mu[n - 1]
        y = x[4 * j]
        sl = np.zeros((n + 1, 2))
        sl[1:, 0] = np.einsum("mi,mi->m", rr, delta)
        sl[:-1, 1] = np.einsum("mi,mi->m", rl, delta)
        phi = np.zeros(n + 1)
        phi[1:n] = sl[1:n, 0] - sl[1:n, 1]
        f = np.einsum("mij,mj->mi", k, delta) - p
        forces = np.stack([f[:, 0], f[:, 1], -f[:, 2], -f[:, 3]], 1)
        if self.sym:   # joint n reported on the axis: the centre of the centre module
            y[n], sl[n, 0], mu[n] = self._axis(ends[-1], delta[-1], f[-1], load_factor)
            forces[-1, 2:] = 0.0, mu[n]
        return BeamSolution(y, sl, phi, mu, forces)

    def _axis(self, ends: Ends, delta: np.ndarray, f: np.ndarray, load_factor: float):
        """Deflection, slope (0) and sagging moment at the centre of the centre module, the
        moment by statics of its left half: M_L - T_L L/2 - q L^2/8 + K int_0^{L/2} y (L/2 - x)."""
        L = self.L[-1]
        dd = delta * np.array([1.0, L, 1.0, L])
        yc = float(self.coef.shape(ends, 0.5) @ dd)
        arm = np.array([(q * (0.5 - X)).integ()(0.5) - (q * (0.5 - X)).integ()(0.0)
                        for q in shape_polys(ends)])
        moment = (f[1] - f[0] * L / 2 - self.q[-1] * load_factor * L**2 / 8
                  + self.K[-1] * L**2 * float(arm @ dd))
        return yc, 0.0, moment

    # -- the load-path interface (pontoon.path.loadpath.Formulation) ---------------------------------
    def commit(self, mode: np.ndarray) -> None:
        """The load path accepted the joint modes ``mode`` (printed coefficients keep a history)."""
        if self.printed:
            mode = np.asarray(mode).copy()
            mode[0] = FREE
            if not self.half:
                mode[self.n] = FREE
            self.history.commit(self.element_ends(mode))

    def increment(self, mode: np.ndarray, compliance: np.ndarray):

        sol = self.solve(mode, compliance, np.zeros(self.n + 1))
        return Increment(sol.phi, sol.mu,
                         np.concatenate([sol.y, sol.slope.ravel(), sol.forces.ravel()]))

    def unpack(self, vector: np.ndarray, mu: np.ndarray, phi: np.ndarray) -> BeamSolution:
        n = self.n
        y = vector[: n + 1]
        slope = vector[n + 1: 3 * (n + 1)].reshape(n + 1, 2)
        forces = vector[3 * (n + 1):].reshape(n, 4)
        return BeamSolution(y, slope, phi, mu, forces)
