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

from dataclasses import dataclass, replace

import numpy as np

from pontoon.formulations.elements import DERIVED, X, Coefficients, Ends, element_load, element_stiffness, shape_polys
from pontoon.errors import SingularSystemError, ValidationError
from pontoon.model import Structure
from pontoon.model.chain import chain_slots
from pontoon.formulations.printed import PrintedHistory, check_printed_size
from pontoon.formulations.system import BUILT_IN, IF_FREE, IF_SPRING, LinearSystem, SystemTerms, Terms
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
        if self.printed:
            check_printed_size(s.n + 1)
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
        self._version = 0          # printed history commits (kg and A depend on them)
        self._tables = self._terms = self._kg = self._pinned = None
        self._history_terms = None   # printed: (base terms, version) -> terms with kg spliced in
        self.cs = None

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

    def forced(self, mode: np.ndarray) -> np.ndarray:
        """``mode`` with the free ends FREE (joint n stays as given in a symmetric half: the axis)."""
        mode = np.asarray(mode).copy()
        mode[0] = FREE
        if not self.half:
            mode[self.n] = FREE
        return mode

    def code_tables(self):
        """Per end code c (Ends 0..3): element stiffness k[c] (n,4,4), global-matrix stiffness
        kg[c] (the printed history's for printed coefficients), load vector p[c] (n,4, load
        factor 1, joint moments included) and end-slope rows rl[c], rr[c] (n,4).  Only kg
        depends on the printed history: it alone is recomputed after a commit."""
        k, _, p, rl, rr = self._fixed_tables()
        return k, self._global_stiffness(k), p, rl, rr

    def _global_stiffness(self, k: np.ndarray) -> np.ndarray:
        """kg of ``code_tables``: ``k`` itself, or PONTOON's pinned-pinned matrix plus the
        differences of the committed history (printed.PrintedHistory), per end code."""
        if not self.printed:
            return k
        if self._kg is not None and self._kg[0] == self._version:
            return self._kg[1]
        if self._pinned is None:
            self._pinned = element_stiffness(self.coef, Ends.PINNED_PINNED, self.EI, self.K,
                                             self.L)
        kg = self._pinned[None] + self.history.by_code()
        self._kg = (self._version, kg)
        return kg

    def _fixed_tables(self):
        """``code_tables`` without the printed history (kg is k): what no commit changes."""
        n = self.n
        key = self.moments_at_locked_only
        if self._tables is not None and self._tables[0] == key:
            return self._tables[1]
        k, p, rl, rr = (np.zeros((4, n, 4, 4)), np.zeros((4, n, 4)), np.zeros((4, n, 4)),
                        np.zeros((4, n, 4)))
        share0 = np.where(np.arange(n) == 0, 1.0, 0.5)
        share1 = np.where(np.arange(1, n + 1) == n, 1.0, 0.5)
        for c in range(4):
            ends = np.full(n, c)
            k[c], p[c] = self.element_arrays(ends)
            rl[c], rr[c] = self.end_slope_rows(ends)
            ml, mr = rl[c], rr[c]       # the rows that take joint moments (rl, rr: slope rows)
            if self.moments_at_locked_only:   # PONTOON lines 111-112
                ml, mr = ml * (c >= 2), mr * (c % 2 == 1)
            p[c] += (self.Mj[:-1] * share0)[:, None] * ml
            p[c] += (self.Mj[1:] * share1)[:, None] * mr
        tables = (k, k, p, rl, rr)
        self._tables = (key, tables)
        return tables

    def terms(self, compliance: np.ndarray, scale: float | None = None) -> SystemTerms:
        """The increment's system for every joint mode (pontoon.formulations.system); unknowns
        per joint (y, r^L, r^R, mu/c), band (7, 7).  ``scale`` (of the rows r = 0 of a rotation
        that is not a DOF, and of mu): by default the largest heave stiffness of any element end
        code, one scaling for every mode.  With printed coefficients the element matrices are
        those of the committed history: the terms are assembled once per (compliance, scale)
        with k in their place, and each commit's kg is written over those entries of A
        (``_with_history``), instead of assembling everything again after every event."""
        k, kg, p, rl, rr = self._fixed_tables()
        if scale is None:
            scale = float(np.max(np.abs(k[:, :, [0, 2], [0, 2]])))
        key = (np.asarray(compliance, float).tobytes(), self.moments_at_locked_only, scale)
        if self._terms is not None and self._terms[0] == key:
            return self._with_history(self._terms[1])
        n, size = self.n, 4 * (self.n + 1)
        shape = (size, size)
        lscale = float(np.mean(self.L))
        cs = scale * lscale
        m = np.arange(n)
        dof = np.stack([4 * m, 4 * m + 2, 4 * m + 4, 4 * m + 5], 1)   # y_m, r^R_m, y_m+1, r^L_m+1
        last = n - 1 if self.sym else n          # elements assembled as they are
        A, b, phi, out, out0, mu, mu0 = [], [], [], [], [], [], []
        kg_entries = []            # (first entry in A, end code, elements) of each kg block
        nout = 3 * (n + 1) + 4 * n
        def yrow(j):
            return j

        def slrow(j, side):
            return n + 1 + 2 * j + side

        def frow(e, i):
            return 3 * (n + 1) + 4 * e + i
        fsign = np.array([1.0, 1.0, -1.0, -1.0])
        # the sym centre element: its DOFs y_n, r^L_n follow from y_{n-1}, r^R_{n-1}
        sub = {4 * n: (4 * n - 4, 1.0), 4 * n + 1: (4 * n - 2, -1.0)} if self.sym else {}

        def subst(cols, vals):
            cols, vals = np.array(cols), np.array(vals, float)
            for c, (c2, f) in sub.items():
                hit = cols == c
                cols[hit], vals[hit] = c2, vals[hit] * f
            return cols, vals
        for code in range(4):
            e = m[:last]
            cond = [(e, BUILT_IN if code >= 2 else IF_FREE),
                    (e + 1, BUILT_IN if code % 2 else IF_FREE)]
            dd = dof[e]
            kg_entries.append((sum(len(t.values) for t in A), code, e))
            A.append(Terms.of(dd[:, :, None], dd[:, None, :], kg[code, e], shape, cond))
            b.append(Terms.of(dd, 0, p[code, e], (size, 1), cond))
            lj, rj = e[e + 1 <= n - 1], e[e >= 1]      # phi_j = r^L_j - r^R_j, j = 1..n-1
            phi.append(Terms.of(lj[:, None] + 1, dof[lj], rr[code, lj], (n + 1, size),
                                [(lj, cond[0][1]), (lj + 1, cond[1][1])]))
            phi.append(Terms.of(rj[:, None], dof[rj], -rl[code, rj], (n + 1, size),
                                [(rj, cond[0][1]), (rj + 1, cond[1][1])]))
            out.append(Terms.of(slrow(e + 1, 0)[:, None], dd, rr[code, e], (nout, size), cond))
            out.append(Terms.of(slrow(e, 1)[:, None], dd, rl[code, e], (nout, size), cond))
            fr = frow(e[:, None], np.arange(4)[None, :])
            out.append(Terms.of(fr[:, :, None], dd[:, None, :], fsign[:, None] * k[code, e],
                                (nout, size), cond))
            out0.append(Terms.of(fr, 0, -fsign * p[code, e], (nout, 1), cond))
            if self.sym and code in (0, 3):   # half of the centre element, reduced by symmetry
                e1 = n - 1
                cond1 = [(e1, BUILT_IN if code == 3 else IF_FREE)]
                d1 = dof[e1]
                rr_, cc_ = np.repeat(d1, 4), np.tile(d1, 4)
                rr2, v = subst(rr_, 0.5 * kg[code, e1].ravel())
                cc2, v = subst(cc_, v)
                A.append(Terms.of(rr2, cc2, v, shape, cond1))
                # the whole structure's joint n, the mirror image of joint n-1, carries -M_{n-1}
                # on the centre element's right end (its share as _fixed_tables gives it)
                share = 1.0 if n == 1 else 0.5
                takes = not self.moments_at_locked_only or code % 2 == 1
                pc = p[code, e1] - share * self.Mj[n - 1] * takes * rr[code, e1]
                r2, v = subst(d1, 0.5 * pc)
                b.append(Terms.of(r2, 0, v, (size, 1), cond1))
                c2, v = subst(d1, -rl[code, e1])
                phi.append(Terms.of(e1, c2, v, (n + 1, size), cond1))
                c2, v = subst(d1, rl[code, e1])
                out.append(Terms.of(slrow(e1, 1), c2, v, (nout, size), cond1))
                for i in range(2):
                    c2, v = subst(d1, fsign[i] * k[code, e1, i])
                    out.append(Terms.of(frow(e1, i), c2, v, (nout, size), cond1))
                    out0.append(Terms.of(frow(e1, i), 0, -fsign[i] * pc[i], (nout, 1), cond1))
                # the axis (joint n): deflection from the shape, slope 0, moment by statics
                L = self.L[-1]
                D = np.array([1.0, L, 1.0, L])
                c2, v = subst(d1, self.coef.shape(Ends(code), 0.5) * D)
                out.append(Terms.of(yrow(n), c2, v, (nout, size), cond1))
                arm = np.array([(q * (0.5 - X)).integ()(0.5) - (q * (0.5 - X)).integ()(0.0)
                                for q in shape_polys(Ends(code))])
                row = k[code, e1, 1] - k[code, e1, 0] * L / 2 + self.K[-1] * L**2 * arm * D
                const = -pc[1] + pc[0] * L / 2 - self.q[-1] * L**2 / 8
                c2, v = subst(d1, row)
                for target, t0 in ((mu, mu0), (out, out0)):
                    r = n if target is mu else frow(e1, 3)
                    shp = (n + 1, size) if target is mu else (nout, size)
                    target.append(Terms.of(r, c2, v, shp, cond1))
                    t0.append(Terms.of(r, 0, const, (shp[0], 1), cond1))
        j = np.arange(n + 1)
        b.append(Terms.vector(4 * j, self.P, size))
        # a rotation that is not a DOF: r = 0 (r^L_0 and r^R_n never are)
        lslot = np.arange(1, n + 1)[: n - 1 if self.sym else n]
        rslot = np.arange(0, n)
        dummy = scale * lscale**2
        A.append(Terms.of([1, 4 * n + 2], [1, 4 * n + 2], dummy, shape))
        A.append(Terms.of(4 * lslot + 1, 4 * lslot + 1, dummy, shape, [(lslot, IF_FREE)]))
        A.append(Terms.of(4 * rslot + 2, 4 * rslot + 2, dummy, shape, [(rslot, IF_FREE)]))
        if self.sym:   # joint n: y_n and r^L_n follow by symmetry (dummy rows)
            A.append(Terms.of([4 * n, 4 * n + 1], [4 * n, 4 * n + 1], [scale, dummy], shape))
        # joint rows: (r^L - r^R) - mu / k = target, with mu = cs * unknown (scaling)
        imu = 4 * j + 3
        for sl_, off, sign in ((lslot, 1, 1.0), (rslot, 2, -1.0)):
            for r, c in ((imu[sl_], 4 * sl_ + off), (4 * sl_ + off, imu[sl_])):
                A.append(Terms.of(r, c, sign * cs, shape, [(sl_, BUILT_IN)]))
        act = j[:n] if self.sym else j
        A.append(Terms.of(imu[act], imu[act], -np.asarray(compliance, float)[act] * cs * cs, shape,
                          [(act, IF_SPRING)]))
        A.append(Terms.of(imu[act], imu[act], -1.0, shape, [(act, IF_FREE)]))
        if self.sym:
            A.append(Terms.of(imu[n], imu[n], -1.0, shape))
        mu.append(Terms.of(act, imu[act], cs, (n + 1, size)))
        out.append(Terms.of(yrow(j[:n] if self.sym else j), 4 * (j[:n] if self.sym else j), 1.0,
                            (nout, size)))
        empty = [Terms.of([], [], [], (n + 1, 1))]
        terms = SystemTerms(Terms.concat(A), Terms.concat(b), Terms.concat(phi),
                            Terms.concat(empty), Terms.concat(mu), Terms.concat(mu0 + empty),
                            Terms.concat(out), Terms.concat(out0), band=(BW, BW),
                            name="beam system")
        terms.kg_entries = kg_entries
        self.cs = cs
        self._terms = (key, terms)
        return self._with_history(terms)

    def _with_history(self, terms: SystemTerms) -> SystemTerms:
        """``terms`` with the committed printed history's kg in A's element-stiffness entries
        (the same values, in the same places, as assembling with that kg); ``terms`` itself
        for derived coefficients.  Costs one copy of A's values per commit."""
        if not self.printed:
            return terms
        cached = self._history_terms
        if cached is not None and cached[0] is terms and cached[1] == self._version:
            return cached[2]
        kg = self._global_stiffness(self._fixed_tables()[0])
        values = terms.A.values.copy()
        for start, code, e in terms.kg_entries:
            block = kg[code, e].ravel()
            values[start:start + len(block)] = block
        out = replace(terms, A=replace(terms.A, values=values))
        self._history_terms = (terms, self._version, out)
        return out

    def system(self, mode: np.ndarray, compliance: np.ndarray) -> LinearSystem:
        """The LinearSystem of the increment with joint ``mode`` (pontoon.formulations.system).

        With printed coefficients the history's element matrices keep small terms on a rotation
        that is not a DOF (PONTOON's decimals: unlocking does not exactly undo locking), so the
        scale of its row r = 0 matters: it is the largest heave stiffness of the elements as
        they are now (mode-dependent), as this formulation always scaled it."""
        mode = self.forced(mode)
        scale = None
        if self.printed:
            ends = self.element_ends(mode)
            k = self.code_tables()[0][ends, np.arange(self.n)]
            scale = float(np.max(np.abs(k[:, [0, 2], [0, 2]])))
        return self.terms(compliance, scale).evaluate(mode)

    def solve(self, mode: np.ndarray, compliance: np.ndarray, target: np.ndarray,
              load_factor: float = 1.0) -> BeamSolution:
        """Solve for joint ``mode``, ``compliance`` (SPRING) and ``target`` phi (LOCKED), with the
        loads times ``load_factor``."""
        n = self.n
        mode = self.forced(mode)
        system = self.system(mode, compliance)
        rhs = system.rhs * load_factor
        rhs[3::4] += np.where(mode == LOCKED, np.asarray(target) * self.cs, 0.0)
        x = system.solve(rhs)
        inc = Increment(system.phi_map @ x + load_factor * system.phi0,
                        system.mu_map @ x + load_factor * system.mu0,
                        system.out_map @ x + load_factor * system.out0)
        return self.unpack(inc.vector, inc.mu, inc.phi)

    # -- the load-path interface (pontoon.path.loadpath.Formulation) ---------------------------------
    def commit(self, mode: np.ndarray) -> None:
        """The load path accepted the joint modes ``mode`` (printed coefficients keep a history)."""
        if self.printed:   # element_ends pins the free ends itself (joints 0 and, whole, n)
            self.history.commit(self.element_ends(np.asarray(mode)))
            self._version += 1

    def increment(self, mode: np.ndarray, compliance: np.ndarray) -> Increment:
        """The response to the whole load with locked joints held (target 0): phi, mu and the
        output vector (y, slope.ravel(), forces.ravel()) of ``system(mode, compliance)``."""
        return self.system(mode, compliance).increment()

    def unpack(self, vector: np.ndarray, mu: np.ndarray, phi: np.ndarray) -> BeamSolution:
        n = self.n
        y = vector[: n + 1]
        slope = vector[n + 1: 3 * (n + 1)].reshape(n + 1, 2)
        forces = vector[3 * (n + 1):].reshape(n, 4)
        return BeamSolution(y, slope, phi, mu, forces)
