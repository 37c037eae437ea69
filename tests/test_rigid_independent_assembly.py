"""The rigid-module formulation (chapter 3, docs/method.md section 3) against the same model
assembled here from the module unknowns: every field of its solution, the load path's output
vector among them.

Here the unknowns are each module's heave z and pitch theta (eq 3.2: the energy
1/2 A z^2 + 1/2 B theta^2 with A = rho g L b, B = rho g L b d GM_L, eqs 3.3-3.5); each hinge is an
equality constraint (eq 3.20: z_{j-1} + a_{j-1} theta_{j-1} = z_j - a_j theta_j, the arm
a = (L + gap)/2) whose multiplier is the force the joint exerts on the module to its right; a
locked joint the constraint theta_{j-1} - theta_j = target, its multiplier the moment mu; an
elastic joint the energy k phi^2 / 2, mu = k phi.  The loads do the work (F + q L) z + M theta
per module, P_j on the hinge point w_j (the right end of module j-1; w_0 the left end of module
0), and M_j times the slopes of the two modules at joint j, half each (all of it at an end).
The KKT system is solved densely by numpy: not the hinge-displacement elimination, not the band.

The member end shears then follow without module statics: the force joint j exerts on module j
(downward) is its hinge's multiplier, on module j-1 the joint force less it; at the ends the
joint forces alone.  (``shear`` of a RigidSolution: the downward forces of the left and the
right joint on the module; a State's end_shear: T_L, T_R = minus the right one, eq 4.81.)

Unequal modules (lengths 0.5-1.5, breadths, drafts, heights), a gap, every load kind non-zero
with both signs, joints free, locked at non-zero targets of both signs and springs of two
stiffnesses, load factors other than 1."""
from __future__ import annotations

import numpy as np
import pytest

from pontoon.formulations.rigid import RigidModules
from pontoon.model import Connection, Loads, Module, Structure, Water
from pontoon.model.states import FREE, LOCKED, SPRING
from tests.half_whole import whole_loads

WATER = Water(1025.0, 9.81)
GAP = 0.04
DIMS = [(0.5, 0.3, 0.12, 0.05), (1.5, 0.25, 0.3, 0.1), (0.8, 0.4, 0.2, 0.08),
        (1.2, 0.35, 0.25, 0.12), (0.7, 0.28, 0.15, 0.06)]


def _modules(n):
    return [Module(*DIMS[i]) for i in range(n)]


def _loads(n, half=False):
    rng = np.random.default_rng(8310 + n + 10 * half)
    ld = dict(joint_forces=rng.uniform(-30, 60, n + 1), joint_moments=rng.uniform(-8, 8, n + 1),
              centre_forces=rng.uniform(-40, 80, n), centre_moments=rng.uniform(-9, 9, n),
              uniform=rng.uniform(-20, 50, n))
    if half:
        ld["joint_forces"][n] = ld["joint_moments"][n] = ld["centre_moments"][n - 1] = 0.0
    return Loads(n, **ld)


def _hydrostatics(m):
    """Eqs 3.3-3.5 by hand: (A, B)."""
    k = WATER.density * WATER.g * m.breadth
    gm = m.draft / 2 + m.length**2 / (12 * m.draft) - m.height / 2
    return k * m.length, k * m.length * m.draft * gm


def assembled_here(modules, loads, mode, stiffness, target, gap=GAP):
    """(w, mu, z, theta, phi, shear) of the whole chain (shear: the downward force of the left
    and of the right joint on each module)."""
    n = len(modules)
    a = np.array([(m.length + gap) / 2 for m in modules])
    AB = np.array([_hydrostatics(m) for m in modules])
    size = 2 * n                                     # z_0, theta_0, z_1, ...
    H = np.diag(AB.ravel())
    g = np.zeros(size)
    g[0::2] = loads.centre_forces + loads.uniform * np.array([m.length for m in modules])
    g[1::2] = loads.centre_moments
    for j in range(n + 1):
        if j > 0:
            g[2 * j - 1] += loads.joint_moments[j] * (1.0 if j == n else 0.5)
        if j < n:
            g[2 * j + 1] += loads.joint_moments[j] * (1.0 if j == 0 else 0.5)

    def w(j):                                        # the hinge point of joint j
        row = np.zeros(size)
        if j == 0:
            row[0], row[1] = 1.0, -a[0]
        else:
            row[2 * j - 2], row[2 * j - 1] = 1.0, a[j - 1]
        return row

    def right_end_of(j):                             # the hinge point on module j's left end
        row = np.zeros(size)
        row[2 * j], row[2 * j + 1] = 1.0, -a[j]
        return row

    for j in range(n + 1):
        g += loads.joint_forces[j] * w(j)
    rows, rhs, hinge, locked = [], [], {}, {}
    for j in range(1, n):
        hinge[j] = len(rows)
        rows.append(w(j) - right_end_of(j)); rhs.append(0.0)
        dphi = np.zeros(size)
        dphi[2 * j - 1], dphi[2 * j + 1] = 1.0, -1.0
        if mode[j] == SPRING:
            H += stiffness[j] * np.outer(dphi, dphi)
        elif mode[j] == LOCKED:
            locked[j] = len(rows)
            rows.append(dphi); rhs.append(target[j])
    E = np.array(rows).reshape(len(rows), size)
    kkt = np.block([[H, E.T], [E, np.zeros((len(E), len(E)))]])
    x = np.linalg.solve(kkt, np.concatenate([g, rhs]))
    u, lam = x[:size], x[size:]
    z, theta = u[0::2], u[1::2]
    phi = np.zeros(n + 1)
    phi[1:n] = theta[:-1] - theta[1:]
    mu = np.zeros(n + 1)
    for j in range(1, n):
        mu[j] = stiffness[j] * phi[j] if mode[j] == SPRING else lam[locked[j]] if j in locked else 0.0
    # the joints' downward forces on the modules: with the Lagrangian + lam (w_left - w_right),
    # module j's heave row reads A z_j = F_j + lam_j - lam_{j+1} (+ P_{j+1} on its right end),
    # so joint j pushes module j down by lam_j and module j-1 by P_j - lam_j
    on_left = np.array([loads.joint_forces[0]] + [lam[hinge[j]] for j in range(1, n)])
    on_right = np.array([loads.joint_forces[j] - lam[hinge[j]] for j in range(1, n)]
                        + [loads.joint_forces[n]])
    wv = np.array([w(j) @ u for j in range(n + 1)])
    return wv, mu, z, theta, phi, np.stack([on_left, on_right], 1), AB


def _close(got, want, what, floor=1e-300):
    scale = max(np.abs(want).max(initial=0.0), floor)
    np.testing.assert_allclose(got, want, rtol=0, atol=1e-9 * scale, err_msg=what)


CASES = {
    "five, every kind": (5, [FREE, LOCKED, SPRING, FREE, LOCKED, FREE],
                         [0, 0, 250.0, 0, 0, 0], [0.01, 0.004, 0, 0, -0.002, 0.03]),
    "four, springs and a lock at 0": (4, [FREE, SPRING, LOCKED, SPRING, FREE],
                                      [0, 40.0, 0, 900.0, 0], [0] * 5),
    "three, locked both ways": (3, [FREE, LOCKED, LOCKED, FREE], [0] * 4, [0, -0.003, 0.005, 0]),
    "one module": (1, [FREE, FREE], [0] * 2, [0] * 2),
}


@pytest.mark.parametrize("case", CASES)
def test_every_field_of_a_rigid_chain_equals_the_constrained_minimum_assembled_here(case):
    n, mode, k, target = CASES[case]
    modules, loads = _modules(n), _loads(n)
    model = RigidModules(Structure(modules, [Connection.hinged()] * (n - 1), loads, WATER, GAP))
    compliance = np.array([1.0 / v if v else 0.0 for v in k])
    factor = 0.7
    got = model.solve(np.array(mode), compliance, np.array(target, float), load_factor=factor)
    w, mu, z, theta, phi, shear, _ = assembled_here(modules, loads.scaled(factor), mode, k, target)
    for name, want in (("w", w), ("mu", mu), ("z", z), ("theta", theta), ("phi", phi),
                       ("shear", shear)):
        _close(getattr(got, name), want, name, np.abs(w).max())
    _close(got.moment, np.stack([mu[:-1], mu[1:]], 1), "moment")
    # the load path's output vector (w, then the shears by the maps of ``terms``), at target 0
    inc = model.increment(np.array(mode), compliance)
    w0, mu0, _, _, _, shear0, _ = assembled_here(modules, loads, mode, k, np.zeros(n + 1))
    _close(inc.vector, np.r_[w0, shear0.ravel()], "increment.vector")
    _close(inc.mu, mu0, "increment.mu", np.abs(shear0).max())
    _close(model.unpack(inc.vector, inc.mu).shear, shear0, "unpack.shear")


@pytest.mark.parametrize("n", [1, 2, 3])
def test_a_symmetric_half_gives_the_whole_structure_and_its_axis_by_statics(n):
    """The half (docs/method.md: the axis module halved, theta = 0) equals the whole of 2n - 1
    modules assembled here at joints 0..n-1 and modules 0..n-2; the axis module's heave is the
    centre module's, its pitch 0, its left joint's force the same and its right one 0; the axis
    moment by statics of the half module, mu_{n-1} - (V_l a + (q - K z) L^2/8)."""
    modules, loads = _modules(n), _loads(n, half=True)
    kinds = [Connection.rigid(), Connection.elastic(120.0)][: n - 1]
    half = Structure(modules, kinds, loads, WATER, GAP, symmetric_half=True)
    model = RigidModules(half)
    factor = 0.6
    base = model.slots.base
    got = model.solve(base, model.slots.compliance, np.zeros(n + 1), load_factor=factor)
    ld = loads.scaled(factor)
    whole = whole_loads(ld, n)
    half_mode, half_k = [FREE] + [LOCKED, SPRING][: n - 1], [0.0] + [0.0, 120.0][: n - 1]
    w, mu, z, theta, phi, shear, AB = assembled_here(modules + modules[-2::-1], whole,
                                                     half_mode + half_mode[::-1],
                                                     half_k + half_k[::-1], np.zeros(2 * n))
    c = n - 1
    L, q = modules[c].length, ld.uniform[c]
    K = WATER.density * WATER.g * modules[c].breadth
    axis = mu[c] - (shear[c, 0] * (L + GAP) / 2 + (q - K * z[c]) * L**2 / 8)
    scale = np.abs(w).max()
    _close(got.w[:n], w[:n], "w", scale)
    _close(got.z, z[:n], "z", scale)
    _close(got.theta, np.r_[theta[:c], 0.0], "theta", scale)
    _close(got.phi, np.r_[phi[:n], 0.0], "phi", scale)
    _close(got.mu, np.r_[mu[:n], axis], "mu")
    _close(got.shear, np.r_[shear[:c], [[shear[c, 0], 0.0]]], "shear")
    # the same through the load path's maps (at load factor 1: its vector, then unpack)
    inc = model.increment(base, model.slots.compliance)
    sol = model.unpack(factor * inc.vector, factor * inc.mu)
    _close(sol.mu, got.mu, "unpack.mu")
    _close(sol.shear, got.shear, "unpack.shear")
    _close(factor * inc.vector[:n + 1], got.w, "increment.w")


def test_a_solved_rigid_chain_reports_each_field_in_its_place():
    """pontoon.solver.solve of a linear chain: State.slope is each module's pitch on both sides
    of its joints (0 beyond the ends), end_shear (T_L, T_R) = (left force, minus the right one),
    end_moment the joint moments at the module's ends, heave and pitch the modules'."""
    from pontoon.solver import solve
    n = 5
    modules, loads = _modules(n), _loads(n)
    kinds = [Connection.rigid(), Connection.elastic(250.0), Connection.hinged(), Connection.rigid()]
    mode = [FREE, LOCKED, SPRING, FREE, LOCKED, FREE]
    k = [0, 0, 250.0, 0, 0, 0]
    res = solve(Structure(modules, kinds, loads, WATER, GAP), "rigid-modules")
    f = res.final
    w, mu, z, theta, phi, shear, _ = assembled_here(modules, loads, mode, k, np.zeros(n + 1))
    _close(f.displacement, w, "displacement")
    _close(f.slope, np.c_[np.r_[0.0, theta], np.r_[theta, 0.0]], "slope")
    _close(f.relative_rotation, phi, "relative_rotation")
    _close(f.moment, mu, "moment")
    _close(f.end_shear, np.c_[shear[:, 0], -shear[:, 1]], "end_shear")
    _close(f.end_moment, np.c_[mu[:-1], mu[1:]], "end_moment")
    _close(res.heave, z, "heave")
    _close(res.pitch, theta, "pitch")


@pytest.mark.parametrize("path", ["full", "fast"])
def test_every_step_of_a_half_s_load_path_reports_the_axis_moment_of_its_own_load(path):
    """At each event of a symmetric half (hinged-rigid joints, a uniform load on the axis
    module), the axis moment, as the joint moment of the axis and as the axis module's end
    moment, is the statics of the half module at that step's load factor lam:
    mu_{n-1} - (V_l a + (lam q - K z) L^2/8), z the axis module's heave (its pitch is 0, so
    the hinge point's deflection).  Bug (fixed with this test): the end moment was computed
    with the whole uniform load at every step (-16.6 against 0.599 at the first event here)."""
    from pontoon.solver import solve
    modules = _modules(4)
    q = 100.0
    s = Structure(modules, [Connection.hinged_rigid(0.002)] * 3,
                  Loads(4, uniform=[0, 0, 0, q], centre_forces=[0, 30, 0, 40.0]), WATER, GAP,
                  symmetric_half=True)
    res = solve(s, "rigid-modules", path=path)
    assert len(res.steps) >= 4 and res.steps[0].load_factor < 0.1
    L, a = modules[-1].length, (modules[-1].length + GAP) / 2
    K = WATER.density * WATER.g * modules[-1].breadth
    for st in res.steps:
        z = st.displacement[3]
        axis = st.moment[3] - (st.end_shear[-1, 0] * a + (st.load_factor * q - K * z) * L**2 / 8)
        scale = np.abs(st.moment).max()
        assert st.moment[4] == pytest.approx(axis, rel=0, abs=1e-9 * scale)
        assert st.end_moment[-1, 1] == pytest.approx(axis, rel=0, abs=1e-9 * scale)
