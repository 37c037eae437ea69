"""The rigid-module formulation (chapter 3) against an independent dense solve, and its load path
against the QP end state and the thesis's section 4.1.10.1 event order."""
import numpy as np
import pytest

from pontoon.path.loadpath import load_path
from pontoon.model import Connection, Loads, Module, Structure, Water
from pontoon.checks.qp import solve_qp
from pontoon.formulations.rigid import FREE, LOCKED, SPRING, RigidModules

TABLE1 = Module(0.6, 0.28, 0.2, 0.03, 5.04)
G = 9.81


def table1(n=9, connection=Connection.hinged(), gap=0.01, **loads):
    return Structure.uniform(TABLE1, n, connection, Loads(n, **loads), Water(1000, G), gap)


def dense_reference(st, kinds):
    """Eq 3.7 with the hinge constraints 3.20 and rigid/elastic joints as Lagrange rows (z, theta
    unknowns), solved densely: an independent assembly of the same physics."""
    n, A, B = st.n, st.hydro[0].heave, st.hydro[0].pitch
    a = (st.modules[0].length + st.gap) / 2
    K = np.diag([A, B] * n).astype(float)
    f = np.zeros(2 * n)
    f[0::2] = st.loads.centre_forces + st.loads.uniform * st.modules[0].length
    f[1::2] = st.loads.centre_moments
    rows = []
    for j in range(n - 1):
        g = np.zeros(2 * n); g[2 * j], g[2 * j + 1], g[2 * j + 2], g[2 * j + 3] = 1, a, -1, a
        rows.append(g)
    for j, kind in enumerate(kinds):
        r = np.zeros(2 * n); r[2 * j + 1], r[2 * j + 3] = 1, -1   # phi = theta_j - theta_{j+1}
        if kind == "rigid":
            rows.append(r)
        elif isinstance(kind, float):
            K += kind * np.outer(r, r)
    G_ = np.array(rows)
    M = np.block([[K, G_.T], [G_, np.zeros((len(rows), len(rows)))]])
    x = np.linalg.solve(M, np.concatenate([f, np.zeros(len(rows))]))
    return x[0:2 * n:2], x[1:2 * n:2]


@pytest.mark.parametrize("kind", ["hinged", "rigid", 3.0])
def test_banded_solve_equals_dense_constraint_solve(kind):
    cf = np.zeros(9); cf[4] = 15 * G; cf[1] = 3 * G
    st = table1(centre_forces=cf, centre_moments=np.linspace(-1, 1, 9))
    mode = {"hinged": FREE, "rigid": LOCKED}.get(kind, SPRING)
    comp = np.full(10, 1 / kind if isinstance(kind, float) else 0.0)
    sol = RigidModules(st).solve(np.full(10, mode), comp, np.zeros(10))
    z, th = dense_reference(st, [kind] * 8)
    scale = np.abs(z).max()
    np.testing.assert_allclose(sol.z, z, rtol=0, atol=1e-12 * scale)
    np.testing.assert_allclose(sol.theta, th, rtol=0, atol=1e-12 * np.abs(th).max())


def test_rigid_chain_heaves_uniformly_under_any_load():
    cf = np.zeros(9); cf[4] = 15 * G
    sol = RigidModules(table1(centre_forces=cf)).solve(np.full(10, LOCKED), np.zeros(10), np.zeros(10))
    expected = 15 * G / (9 * 1000 * G * 0.6 * 0.28)          # total load / total heave stiffness
    np.testing.assert_allclose(sol.z, expected, rtol=1e-12)
    np.testing.assert_allclose(sol.theta, 0, atol=1e-12 * expected)


def test_pin_equilibrium_and_module_equilibrium():
    rng = np.random.default_rng(1)
    n = 7
    loads = dict(centre_forces=rng.normal(size=n), joint_forces=rng.normal(size=n + 1),
                 uniform=rng.normal(size=n), centre_moments=rng.normal(size=n),
                 joint_moments=rng.normal(size=n + 1))
    st = table1(n, **loads)
    model = RigidModules(st)
    sol = model.solve(np.array([0, 1, 2, 0, 1, 2, 0, 0]), np.full(n + 1, 0.01), np.zeros(n + 1))
    vl, vr = sol.shear[:, 0], sol.shear[:, 1]
    # pins: the two module-end forces balance the joint force; free ends carry nothing
    pin = np.concatenate([[vl[0]], vr[:-1] + vl[1:], [vr[-1]]])
    np.testing.assert_allclose(pin, st.loads.joint_forces, atol=1e-12 * np.abs(pin).max())
    total = st.loads.total_force(st.lengths)
    buoyancy = sum(h.heave * z for h, z in zip(st.hydro, sol.z))
    assert buoyancy == pytest.approx(total, rel=1e-12)


def test_table1_event_order_matches_section_4_1_10_1_first_five_steps():
    """Thesis 4.1.10.1 (beam program, unknown EI, no gap): joints 4,7 lock -, 5,6 lock +, 4,7
    unlock, 3,8 lock -, 2,9 lock -.  The rigid-module model (gap 0.01 m, chosen) gives the same
    joints in the same order; the load factors differ (0.0738/0.1298/0.1608/0.3291/0.6669 against
    the printed 0.0775/0.1298/0.1512/0.3296/0.6915)."""
    cf = np.zeros(9); cf[4] = 15 * G
    path = load_path(RigidModules(table1(connection=Connection.hinged_rigid(0.011765), centre_forces=cf)))
    got = [(e.joint + 1, e.change) for e in path.events]
    assert got == [(4, "lock -"), (7, "lock -"), (5, "lock +"), (6, "lock +"), (4, "unlock -"),
                   (7, "unlock -"), (3, "lock -"), (8, "lock -"), (2, "lock -"), (9, "lock -")]
    lf = [e.load_factor for e in path.events]
    assert lf == sorted(lf) and lf[0] == lf[1] and lf[-1] < 1


@pytest.mark.parametrize("solver", ["clarabel", "slsqp"])
def test_load_path_end_state_is_the_qp_minimiser(solver):
    if solver == "clarabel":
        pytest.importorskip("clarabel")
    cf = np.zeros(9); cf[4] = 15 * G; cf[2] = 4 * G
    st = table1(connection=Connection.hinged_rigid(0.011765, 0.008), centre_forces=cf)
    model = RigidModules(st)
    end = load_path(model).final
    qp = solve_qp(model, solver).check(1e-6 if solver == "slsqp" else 1e-9)
    w = end.vector[:10]
    tol = 1e-9 if solver == "clarabel" else 1e-5
    np.testing.assert_allclose(qp.w, w, rtol=0, atol=tol * np.abs(w).max())
    np.testing.assert_allclose(qp.mu, end.mu, rtol=0, atol=tol * np.abs(end.mu).max())


def test_event_budget_stops_with_a_clear_error():
    from pontoon.errors import CyclingError
    from pontoon.solver import solve
    cf = np.zeros(9); cf[4] = 15 * G
    st = table1(connection=Connection.hinged_rigid(0.011765), centre_forces=cf)
    with pytest.raises(CyclingError, match="cycles at load factor"):
        solve(st, "rigid-modules", max_events=3)


def test_soft_beams_hold_joints_deterministically():
    """Soft beams (EI << K L^4): at some stops neither state is consistent in the thesis's beam
    model; those joints are held (marked '(held)') and the path is the same on every run."""
    from pontoon.solver import solve
    cf = np.zeros(9); cf[4] = 15 * G
    st = Structure.uniform(Module(3.0, 0.2, 0.4, 0.375, EI=1000.0), 5,
                           Connection.hinged_rigid(0.0078125, 0.015625),
                           Loads(5, joint_forces=[0, 0, 0, 0, 15.0, -1.0], centre_forces=[50.0] * 5,
                                 uniform=[0, 0, -18.0, 0, 0]), Water(1000, 9.81))
    a, b = solve(st, "beams"), solve(st, "beams")
    assert [(e.load_factor, e.joint, e.change) for e in a.events] == \
        [(e.load_factor, e.joint, e.change) for e in b.events]
    assert any("held" in e.change for e in a.events)
    assert a.final.load_factor == 1.0


@pytest.mark.parametrize("load_factor", [1.0, 0.4])
def test_a_symmetric_half_s_solve_is_the_independent_qp_with_the_axis_moment_by_statics(load_factor):
    """RigidModules.solve (and its fields) on a symmetric half: the axis (joint n, LOCKED at
    phi = 0) passes no shear (vr of the last module 0, by symmetry), the last module's left
    shear is its hinge force, and mu_n, which fields computes by statics (axis_moment), equals
    the independently assembled QP's (pontoon.checks.qp_chain: its own unknowns and its own
    axis moment), all at the loads times ``load_factor`` (the QP scales with them: no stop)."""
    from pontoon.checks import qp_chain
    n = 5
    cons = [Connection.rigid(), Connection.elastic(500.0), Connection.hinged(), Connection.elastic(80.0)]
    loads = dict(centre_forces=[120.0, -30.0, 40.0, 10.0, 60.0], joint_forces=[5.0, 0, -8.0, 3.0, 0, 0],
                 uniform=[20.0, 0, 10.0, 0, 5.0], centre_moments=[0, 2.0, 0, -1.0, 0],
                 joint_moments=[0, 1.5, 0, -2.0, 0, 0])
    st = Structure([Module(0.6, 0.28, 0.2, 0.03)] * n, cons, Loads(n, **loads), Water(1000.0, G),
                   gap=0.01, symmetric_half=True)
    mode = np.array([FREE, LOCKED, SPRING, FREE, SPRING, LOCKED])
    compliance = np.array([0, 0, 1 / 500.0, 0, 1 / 80.0, 0])
    sol = RigidModules(st).solve(mode, compliance, np.zeros(n + 1), load_factor)
    qp = qp_chain.end_state(st)
    scale = np.abs(qp.moment).max()
    np.testing.assert_allclose(sol.mu, load_factor * qp.moment, rtol=0, atol=1e-9 * scale)
    assert abs(sol.mu[n]) > 1e-3 * scale                        # the axis carries a moment
    np.testing.assert_allclose(sol.z, load_factor * qp.heave, rtol=0, atol=1e-9 * np.abs(qp.heave).max())
    forces = np.abs(qp.hinge_force).max()
    assert sol.shear[-1, 1] == 0.0
    np.testing.assert_allclose(sol.shear[1:, 0], load_factor * qp.hinge_force[1:n], rtol=0,
                               atol=1e-9 * forces)
    # fields leaves the caller's moments alone (it sets mu_n on a copy)
    given = sol.mu.copy()
    given[n] = 0.0
    again = RigidModules(st).fields(sol.w, given, load_factor)
    assert given[n] == 0.0 and again.mu[n] == sol.mu[n]


def test_a_locked_joint_takes_its_target_angle_and_a_free_one_ignores_its_target():
    """RigidModules.solve's ``target`` is the relative rotation of a LOCKED joint and is not read
    for any other mode (its docstring).  Unloaded table 1 chain, joint 4 locked at 0.01 rad and
    the rest hinged: phi_4 = 0.01 exactly, and the chain stays in vertical equilibrium (no load:
    sum of heaves 0); the same targets on a chain with every joint free (or springs) change
    nothing: unloaded, it does not move."""
    st = table1(centre_forces=np.zeros(9))
    model = RigidModules(st)
    target = np.zeros(10); target[4] = 0.01
    mode = np.full(10, FREE); mode[4] = LOCKED
    sol = model.solve(mode, np.zeros(10), target)
    assert sol.phi[4] == pytest.approx(0.01, rel=1e-12)
    assert abs(sol.z.sum()) < 1e-12 * np.abs(sol.z).max()
    for other in (FREE, SPRING):
        mode = np.full(10, other)
        still = model.solve(mode, np.full(10, 0.01), np.full(10, 0.02))
        assert np.abs(still.w).max() == 0.0 and np.abs(still.phi).max() == 0.0
