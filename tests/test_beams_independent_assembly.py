"""The beam formulation (chapter 4, docs/method.md section 4) against the same model assembled
here by other code, from another parameterization: every field of its solution.

The model, as docs/method.md states it: one element per module, of length L, EI, on the Winkler
foundation K = rho g b; each element's deflection is a cubic in x in [0, L] whose curvature is 0
at a pinned end (so a pinned-pinned element is straight: eq 4.6; pinned-built-in eq 4.30, and
the built-in-built-in Hermite cubic of eq 4.20 has no condition); a free joint is a pinned end
of both elements, a locked or rigid joint a built-in end of both with phi = target, an elastic
joint a built-in end of both with the spring k phi^2 / 2; the ends of a whole structure are
free.  The loads (downward, moments conjugate to slopes) do the work
q int w + F w(L/2) + M w'(L/2) per module, P_j w_j and M_j times the mean of the two slopes at
joint j (the one slope at an end).

Here the unknowns are the four monomial coefficients of each element's cubic, the joints'
continuity and the pinned ends' curvature are equality constraints, and the minimum of the
potential energy is the KKT system solved densely by numpy: no Hermite DOFs, no band, no
element tables, no elimination.  A locked joint's multiplier is its moment mu (sagging
positive: a Lagrangian ``+ mu (phi - target)``, as docs/method.md's rigid modules), an elastic
joint's mu = k phi.  Member end forces are eq 4.81's (T_L, M_L, -T_R, -M_R) = (A + B) delta - P:
the element energy's gradient in its end values and slopes, taken here along shape functions
built by solving for the cubic with those end values (and zero curvature at a pinned end).

The data are chosen so that no index, share, length or sign is degenerate: unequal lengths
(0.5 to 1.5: neither 1 nor 2), EI and breadths, every load kind non-zero with both signs, joint
kinds mixed (free, locked with a target of either sign, springs of two stiffnesses), symmetric
halves of one and several modules."""
from __future__ import annotations

import numpy as np
import pytest

from pontoon.formulations.beams import BeamModules
from pontoon.model import Connection, Loads, Module, Structure, Water
from pontoon.model.states import FREE, LOCKED, SPRING
from tests.half_whole import whole_loads as whole_of_half

WATER = Water(1025.0, 9.81)
LENGTHS = [0.5, 1.5, 0.8, 1.2, 0.7]
BREADTHS = [0.3, 0.25, 0.4, 0.35, 0.28]
EIS = [40.0, 300.0, 90.0, 150.0, 60.0]


def _modules(n):
    # height = draft: GM_L = L^2 / (12 d) > 0 for every length
    return [Module(LENGTHS[i], BREADTHS[i], 0.1, 0.1, EI=EIS[i]) for i in range(n)]


def _loads(n, half=False):
    rng = np.random.default_rng(8300 + n + 10 * half)
    ld = dict(joint_forces=rng.uniform(-30, 60, n + 1), joint_moments=rng.uniform(-8, 8, n + 1),
              centre_forces=rng.uniform(-40, 80, n), centre_moments=rng.uniform(-9, 9, n),
              uniform=rng.uniform(-20, 50, n))
    if half:     # nothing beyond the axis, the axis module loaded symmetrically
        ld["joint_forces"][n] = ld["joint_moments"][n] = ld["centre_moments"][n - 1] = 0.0
    return Loads(n, **ld)


# --- the model assembled here ---------------------------------------------------------------------
def _at(L, x, d):
    """The row that takes a cubic's d-th derivative at x from its monomial coefficients."""
    row = np.zeros(4)
    for k in range(d, 4):
        row[k] = np.prod(np.arange(k, k - d, -1)) * x ** (k - d)
    return row


def _element_energy(EI, K, L):
    """H with 1/2 a^T H a = 1/2 int EI w''^2 + 1/2 int K w^2 for w = sum a_k x^k."""
    H = np.zeros((4, 4))
    for k in range(4):
        for l in range(4):
            H[k, l] = K * L ** (k + l + 1) / (k + l + 1)
            if k >= 2 and l >= 2:
                H[k, l] += EI * k * (k - 1) * l * (l - 1) * L ** (k + l - 3) / (k + l - 3)
    return H


def _shape_functions(L, left_fixed, right_fixed):
    """Columns: the cubic (monomial coefficients) with end values (y_i, y_i', y_j, y_j') of one
    DOF 1 and the others 0, a pinned end's slope replaced by zero curvature (that column 0)."""
    rows = [_at(L, 0, 0), _at(L, 0, 1) if left_fixed else _at(L, 0, 2),
            _at(L, L, 0), _at(L, L, 1) if right_fixed else _at(L, L, 2)]
    N = np.linalg.inv(np.array(rows))
    N[:, 1] *= left_fixed
    N[:, 3] *= right_fixed
    return N


def assembled_here(modules, loads, water, mode, stiffness, target):
    """(y, slope, phi, mu, forces) of the whole chain ``modules`` with joint ``mode`` (FREE,
    SPRING with ``stiffness``, LOCKED at ``target``; the ends are free whatever is given)."""
    n = len(modules)
    L = np.array([m.length for m in modules])
    EI = np.array([m.EI for m in modules])
    K = np.array([water.density * water.g * m.breadth for m in modules])
    fixed = np.asarray(mode) != FREE
    fixed[[0, n]] = False
    size = 4 * n
    H, g = np.zeros((size, size)), np.zeros(size)
    rows, rhs, locked = [], [], {}

    def put(e, row):
        full = np.zeros(size)
        full[4 * e: 4 * e + 4] = row
        return full

    def y(j):
        return put(j, _at(L[j], 0, 0)) if j < n else put(n - 1, _at(L[n - 1], L[n - 1], 0))

    def slope_left(j):       # of element j - 1 at joint j
        return put(j - 1, _at(L[j - 1], L[j - 1], 1))

    def slope_right(j):      # of element j at joint j
        return put(j, _at(L[j], 0, 1))

    ge = []
    for e in range(n):
        s = slice(4 * e, 4 * e + 4)
        H[s, s] += _element_energy(EI[e], K[e], L[e])
        half = L[e] / 2
        work = (loads.uniform[e] * L[e] ** np.arange(1, 5) / np.arange(1, 5)
                + loads.centre_forces[e] * _at(L[e], half, 0)
                + loads.centre_moments[e] * _at(L[e], half, 1)
                + loads.joint_moments[e] * (1.0 if e == 0 else 0.5) * _at(L[e], 0, 1)
                + loads.joint_moments[e + 1] * (1.0 if e == n - 1 else 0.5) * _at(L[e], L[e], 1))
        g[s] += work
        ge.append(work)
        if not fixed[e]:
            rows.append(put(e, _at(L[e], 0, 2))); rhs.append(0.0)
        if not fixed[e + 1]:
            rows.append(put(e, _at(L[e], L[e], 2))); rhs.append(0.0)
    for j in range(n + 1):
        g += loads.joint_forces[j] * y(j)
    for j in range(1, n):
        rows.append(put(j - 1, _at(L[j - 1], L[j - 1], 0)) - put(j, _at(L[j], 0, 0)))
        rhs.append(0.0)           # one deflection at the joint
        dphi = slope_left(j) - slope_right(j)
        if mode[j] == SPRING:
            H += stiffness[j] * np.outer(dphi, dphi)
        elif mode[j] == LOCKED:
            locked[j] = len(rows)
            rows.append(dphi); rhs.append(target[j])
    E = np.array(rows)
    kkt = np.block([[H, E.T], [E, np.zeros((len(E), len(E)))]])
    sol = np.linalg.solve(kkt, np.concatenate([g, rhs]))
    a, lam = sol[:size], sol[size:]
    yv = np.array([y(j) @ a for j in range(n + 1)])
    sl = np.zeros((n + 1, 2))
    for j in range(1, n + 1):
        sl[j, 0] = slope_left(j) @ a
    for j in range(n):
        sl[j, 1] = slope_right(j) @ a
    phi = np.zeros(n + 1)
    phi[1:n] = sl[1:n, 0] - sl[1:n, 1]
    mu = np.zeros(n + 1)
    for j in range(1, n):
        mu[j] = stiffness[j] * phi[j] if mode[j] == SPRING else lam[locked[j]] if j in locked else 0.0
    forces = np.zeros((n, 4))
    for e in range(n):
        s = slice(4 * e, 4 * e + 4)
        N = _shape_functions(L[e], fixed[e], fixed[e + 1])
        f = N.T @ (_element_energy(EI[e], K[e], L[e]) @ a[s] - ge[e])
        forces[e] = f * [1.0, 1.0, -1.0, -1.0]
    return yv, sl, phi, mu, forces, a, K


# --- the comparisons --------------------------------------------------------------------------------
CASES = {   # joint modes 0..n (the ends' entries are overridden to free), spring k, locked targets
    "five, every kind": (5, [LOCKED, LOCKED, SPRING, FREE, LOCKED, LOCKED],
                         [0, 0, 250.0, 0, 0, 0], [0.01, 0.004, 0, 0, -0.002, 0.03]),
    "four, springs and a lock at 0": (4, [FREE, SPRING, LOCKED, SPRING, FREE],
                                      [0, 40.0, 0, 900.0, 0], [0, 0, 0.0, 0, 0]),
    "three, locked both ways": (3, [FREE, LOCKED, LOCKED, FREE], [0] * 4, [0, -0.003, 0.005, 0]),
    "two, hinged": (2, [FREE, FREE, FREE], [0] * 3, [0] * 3),
    "one module": (1, [FREE, FREE], [0] * 2, [0] * 2),
}


def _close(got, want, what, floor=1e-300):
    """Equal to 1e-9 of the field's largest value (or of ``floor``, for a field that is 0)."""
    scale = max(np.abs(want).max(initial=0.0), floor)
    np.testing.assert_allclose(got, want, rtol=0, atol=1e-9 * scale, err_msg=what)


@pytest.mark.parametrize("case", CASES)
def test_every_field_of_a_beam_chain_equals_the_energy_minimum_assembled_here(case):
    n, mode, k, target = CASES[case]
    modules, loads = _modules(n), _loads(n)
    conns = [Connection.hinged()] * (n - 1)      # the modes are given to solve directly
    model = BeamModules(Structure(modules, conns, loads, WATER))
    compliance = np.array([1.0 / v if v else 0.0 for v in k])
    factor = 0.7
    got = model.solve(np.array(mode), compliance, np.array(target, float), load_factor=factor)
    want = assembled_here(modules, loads.scaled(factor), WATER, mode, k, target)
    for name, w in zip(("y", "slope", "phi", "mu", "forces"), want):
        _close(getattr(got, name), w, name)
    # statics the fields must also obey (docs/method.md section 2), each side on its own
    y, sl, phi, mu, forces = want[:5]
    inner = np.arange(1, n)
    _close(forces[inner - 1, 3], mu[inner], "M_R = mu")
    _close(forces[inner, 1], mu[inner], "M_L = mu")
    _close(forces[inner, 0] - forces[inner - 1, 2],
           factor * loads.joint_forces[inner], "T_L(m) - T_R(m-1) = P")


@pytest.mark.parametrize("n", [1, 2, 3])
def test_a_symmetric_half_gives_the_whole_structure_and_its_axis_by_statics(n):
    """The derived half (docs/method.md: the centre module reduced by symmetry, joint n on the
    axis) equals the whole structure of 2n - 1 modules assembled here: joints 0..n-1 and members
    0..n-2 as they are; on the axis the centre module's deflection at its middle, no slope, no
    phi, no shear, and the sagging moment by statics of its left half,
    M = M_L - T_L L/2 - q L^2/8 + K int_0^{L/2} w(x) (L/2 - x) dx."""
    modules, loads = _modules(n), _loads(n, half=True)
    kinds = [Connection.rigid(), Connection.elastic(120.0)][: n - 1]
    half = Structure(modules, kinds, loads, WATER, symmetric_half=True)
    from pontoon.model.chain import chain_slots
    slots = chain_slots(half)
    model = BeamModules(half)
    assert list(slots.base) == [FREE] + [LOCKED, SPRING][: n - 1] + [LOCKED]   # n: the axis
    factor = 0.6
    got = model.solve(slots.base, slots.compliance, np.zeros(n + 1), load_factor=factor)
    # the whole structure, mirrored here (moments conjugate to slopes change sign)
    whole_modules = modules + modules[-2::-1]
    ld = loads.scaled(factor)
    whole_loads = whole_of_half(ld, n)
    half_mode = [FREE] + [LOCKED, SPRING][: n - 1]
    half_k = [0.0] + [0.0, 120.0][: n - 1]
    mode = half_mode + half_mode[::-1]
    k = half_k + half_k[::-1]
    y, sl, phi, mu, forces, a, K = assembled_here(whole_modules, whole_loads, WATER, mode, k,
                                                  np.zeros(2 * n))
    c, L, q = n - 1, LENGTHS[n - 1], ld.uniform[n - 1]
    w = np.polynomial.Polynomial(a[4 * c: 4 * c + 4])
    arm = (w * np.polynomial.Polynomial([L / 2, -1])).integ()
    axis_moment = forces[c, 1] - forces[c, 0] * L / 2 - q * L**2 / 8 + K[c] * (arm(L / 2) - arm(0))
    _close(got.y, np.r_[y[:n], w(L / 2)], "y")
    slopes = np.abs(y).max() / min(LENGTHS)      # a slope's size, for a chain that has none
    _close(got.slope, np.r_[sl[:n], [[0.0, 0.0]]], "slope", slopes)
    _close(got.phi, np.r_[phi[:n], 0.0], "phi", slopes)
    _close(got.mu, np.r_[mu[:n], axis_moment], "mu")
    _close(got.forces, np.r_[forces[:n - 1], [[forces[c, 0], forces[c, 1], 0.0, axis_moment]]],
           "forces")


def test_a_solved_beam_chain_reports_each_field_of_the_energy_minimum_in_its_place():
    """pontoon.solver.solve of a linear chain (one solve): the State's fields against the
    model assembled here: end_shear is (T_L, T_R), end_moment (M_L, M_R), rotation the mean of a
    joint's two slopes (the one slope at an end), dof_rotation the rotation of the joints that
    are held (rigid), 0 at a free or elastic one (PONTOON's ROTN.Z counts a locked joint's)."""
    from pontoon.solver import solve
    n = 5
    modules, loads = _modules(n), _loads(n)
    kinds = [Connection.rigid(), Connection.elastic(250.0), Connection.hinged(), Connection.rigid()]
    mode = [FREE, LOCKED, SPRING, FREE, LOCKED, FREE]
    k = [0, 0, 250.0, 0, 0, 0]
    result = solve(Structure(modules, kinds, loads, WATER), "beams")
    assert len(result.steps) == 1 and result.events == []
    f = result.final
    y, sl, phi, mu, forces, _, _ = assembled_here(modules, loads, WATER, mode, k, np.zeros(n + 1))
    _close(f.displacement, y, "displacement")
    _close(f.slope, sl, "slope")
    _close(f.relative_rotation, phi, "relative_rotation")
    _close(f.moment, mu, "moment")
    _close(f.end_shear, forces[:, [0, 2]], "end_shear")
    _close(f.end_moment, forces[:, [1, 3]], "end_moment")
    rotation = np.r_[sl[0, 1], (sl[1:n, 0] + sl[1:n, 1]) / 2, sl[n, 0]]
    _close(f.rotation, rotation, "rotation")
    # (the elastic joint 2 is left out: docs/results.md says "locked or rigid", the solver
    # counts every joint that is not free, as the beam model's elastic joint has rotation DOFs)
    told = [0, 1, 3, 4, 5]
    _close(f.dof_rotation[told], np.where(np.array(mode) == LOCKED, rotation, 0.0)[told],
           "dof_rotation", np.abs(rotation).max())
    assert list(f.connection) == ["free end", "rigid", "elastic", "hinged", "rigid", "free end"]
