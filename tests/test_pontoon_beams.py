"""The beam-on-elastic-foundation formulation (chapter 4): element matrices, limits, Appendix H."""
import numpy as np
import pytest

from pontoon.formulations.beams import BeamModules
from pontoon.formulations.elements import DERIVED, Ends, shape_polys
from pontoon.model.chain import joint_modes
from pontoon.path.loadpath import load_path
from pontoon.model import Connection, Loads, Module, Structure, Water
from pontoon.formulations.rigid import RigidModules

# Appendix H (thesis text lines 4967-5190): cycle 1 of the full-scale example
H_R1 = .1074984088234942
H_DEFL1 = [-0.000015, 0.000030, -0.000104, 0.000385, -0.001436, 0.005359, -0.020000, 0.074641,
           0.074643]
H_SHEAR1 = [(0.0, -1.0659), (-1.0659, 4.2635), (4.2635, -15.9882), (-15.9882, 59.6891),
            (59.6891, -222.7683), (-222.7683, 831.3842), (831.3842, -3102.7683),
            (-3102.7683, -737.1422)]
H_MOMENT_AXIS1 = 11519.6418


def appendix_h_structure():
    """Appendix H input: 9 joints (symmetric half), E = 2.1e10, I = 3.2, K = 12000 (kgf/m per m),
    lock angles +-0.01, L = 12, P(8) = 12000 kgf/m on the axis member."""
    u = np.zeros(8); u[7] = 12000.0
    module = Module(12.0, 12.0, 2.0, 0.5, EI=2.1e10 * 3.2)   # K = 1000 kgf/m^3 * 12 m
    return Structure.uniform(module, 8, Connection.hinged_rigid(0.01), Loads(8, uniform=u),
                             Water(1000.0, 1.0), symmetric_half=True)


def test_appendix_h_cycle_1_with_printed_coefficients():
    model = BeamModules(appendix_h_structure(), "printed")
    path = load_path(model)
    first = path.events[0]
    assert (first.joint + 1, first.change) == (7, "lock -")
    # PONTOON ran in GW-BASIC double precision with single-precision literals (.0976 ...),
    # emulated in pontoon.formulations.printed: the printed 16 digits agree to 1e-12
    assert first.load_factor == pytest.approx(H_R1, rel=1e-12)
    sol = model.unpack(path.steps[0].vector, path.steps[0].mu, path.steps[0].phi)
    np.testing.assert_allclose(sol.y, H_DEFL1, rtol=0, atol=5.01e-7)         # 6 printed decimals
    shears = sol.forces[:, [0, 2]]
    np.testing.assert_allclose(shears, H_SHEAR1, rtol=0, atol=5.01e-5)       # 4 printed decimals
    assert sol.forces[-1, 3] == pytest.approx(H_MOMENT_AXIS1, abs=5.01e-5)


def test_appendix_h_axis_shear_is_the_01524_typo():
    """The printed shear -737.1422 on the axis (where symmetry allows none) is the residual of
    PONTOON's global matrix (line 329: .01524 where 17/35 - 1/3 = .1524; line 327: .0274 for
    39/280 - 1/6) against the member matrix of subroutine 7 (17/35, 39/280): by hand,
    T_R = (global - member) row of y_9 times the displacements
        = K LL [(.01524 - (17/35 - 1/3)) y_9 + (-.0274 - (39/280 - 1/6)) y_8]."""
    K, LL = 12000.0, 6.0
    y8, y9 = H_DEFL1[7], H_DEFL1[8]
    f32 = lambda x: float(np.float32(x))  # noqa: E731 - GW-BASIC single-precision literal
    by_hand = K * LL * ((f32(.01524) - (17 / 35 - 1 / 3)) * y9 + (-f32(.0274) - (39 / 280 - 1 / 6)) * y8)
    assert by_hand == pytest.approx(H_SHEAR1[-1][1], abs=0.01)   # y printed to 6 decimals only
    model = BeamModules(appendix_h_structure(), "derived")
    step = load_path(model).steps[0]
    sol = model.unpack(step.vector, step.mu, step.phi)
    # derived: no residual; the vertical forces on the half balance (the axis carries no shear)
    buoyancy = 12000.0 * (sum(12.0 * (a + b) / 2 for a, b in zip(sol.y[:-2], sol.y[1:-1]))
                          + 6.0 * sol.y[-1])   # rigid pinned-pinned modules in cycle 1
    assert buoyancy == pytest.approx(12000.0 * 6.0 * step.load_factor, rel=1e-9)


def _integral(f, n=20):
    x, w = np.polynomial.legendre.leggauss(n)
    return sum(wi * f(0.5 * (xi + 1)) for xi, wi in zip(x, w)) * 0.5


@pytest.mark.parametrize("ends", list(Ends))
def test_element_matrices_equal_gauss_quadrature_of_the_shapes(ends):
    N = shape_polys(ends)
    A, B, p = DERIVED.matrices(ends)
    Bq = np.array([[_integral(lambda x: a(x) * b(x)) for b in N] for a in N])
    Aq = np.array([[_integral(lambda x: a.deriv(2)(x) * b.deriv(2)(x)) for b in N] for a in N])
    np.testing.assert_allclose(B, Bq, atol=1e-14)
    np.testing.assert_allclose(A, Aq, atol=1e-12)
    # end conditions: pinned ends have zero curvature, the shapes interpolate the end values
    assert [q(0.0) for q in N] == pytest.approx([1, 0, 0, 0], abs=1e-15)
    assert [q(1.0) for q in N] == pytest.approx([0, 0, 1, 0], abs=1e-15)
    if not ends.left_fixed:
        assert [q.deriv(2)(0.0) for q in N] == pytest.approx([0] * 4, abs=1e-14)


def test_built_in_element_matches_eqs_4_50_and_4_51():
    A, B, p = DERIVED.matrices(Ends.FIXED_FIXED)
    np.testing.assert_allclose(A, [[12, 6, -12, 6], [6, 4, -6, 2], [-12, -6, 12, -6], [6, 2, -6, 4]],
                               atol=1e-12)
    np.testing.assert_allclose(420 * B, [[156, 22, 54, -13], [22, 4, 13, -3], [54, 13, 156, -22],
                                         [-13, -3, -22, 4]], atol=1e-11)
    np.testing.assert_allclose(p, [1 / 2, 1 / 12, 1 / 2, -1 / 12], atol=1e-15)       # eq 4.52


def _chain(connection, EI, n=9, height=0.03):
    cf = np.zeros(n); cf[4] = 15 * 9.81; cf[1] = 2.0
    return Structure.uniform(Module(0.6, 0.28, height, 0.03, EI=EI), n, connection,
                             Loads(n, centre_forces=cf, uniform=np.linspace(0, 3, n)),
                             Water(1000, 9.81))


def test_hinged_beams_are_rigid_modules_when_gm_is_l2_over_12d():
    """A pinned-pinned element is rigid (y'' = 0); its foundation pitch stiffness K L^3/12 equals
    B of eq 3.4 exactly when height = draft and the gap is 0."""
    st = _chain(Connection.hinged(), EI=1.0)
    mode, comp = joint_modes(st, np.zeros(10, int))
    r = RigidModules(st).solve(mode, comp, np.zeros(10))
    b = BeamModules(st).solve(mode, comp, np.zeros(10))
    np.testing.assert_allclose(b.y, r.w, rtol=0, atol=1e-13 * np.abs(r.w).max())
    np.testing.assert_allclose(b.forces[:, [0, 2]], np.c_[r.shear[:, 0], -r.shear[:, 1]],
                               rtol=0, atol=1e-12 * np.abs(r.shear).max())


@pytest.mark.parametrize("EI", [1e5, 1e7, 1e9])
def test_stiff_beams_tend_to_rigid_modules(EI):
    """The difference falls as 1/EI (measured ~1e4/EI on this chain) until round-off."""
    rel = 2e4 / EI
    st = _chain(Connection.rigid(), EI)
    mode, comp = joint_modes(st, np.zeros(10, int))
    r = RigidModules(st).solve(mode, comp, np.zeros(10))
    b = BeamModules(st).solve(mode, comp, np.zeros(10))
    err = np.abs(b.y - r.w).max() / np.abs(r.w).max()
    assert err < rel
    assert np.abs(b.mu - r.mu).max() < 10 * rel * np.abs(r.mu).max()


@pytest.mark.parametrize("ends", list(Ends))
def test_symbolic_derivation_equals_the_numeric_shape_integration(ends):
    """pontoon.formulations.elements.DERIVED comes from symbolic/ (sympy); NUMERIC integrates the shape
    polynomials with numpy: two derivations of the same matrices."""
    from pontoon.formulations.elements import NUMERIC, SymbolicCoefficients
    sym = SymbolicCoefficients()
    for a, b in zip(sym.matrices(ends), NUMERIC.matrices(ends)):
        np.testing.assert_allclose(a, b, rtol=0, atol=1e-15)
    for xi in (0.0, 0.3, 0.5, 1.0):
        np.testing.assert_allclose(sym.shape(ends, xi), NUMERIC.shape(ends, xi), atol=1e-15)
        np.testing.assert_allclose(sym.slope(ends, xi), NUMERIC.slope(ends, xi), atol=1e-14)


@pytest.mark.parametrize("connection", [Connection.hinged(), Connection.hinged_rigid(0.002),
                                        Connection.rigid()])
def test_axis_moment_of_a_half_by_both_formulations(connection):
    """The sagging moment on the axis of a symmetric half: by rigid-module statics of the half
    module, and by beam statics of the centre element (stiff beams, height = draft, no gap)."""
    u = np.zeros(5); u[-1] = 100.0
    st = Structure.uniform(Module(2.0, 1.0, 0.5, 0.5, EI=1e12), 5, connection,
                           Loads(5, uniform=u, centre_forces=[0, 10, 0, 0, 40.0]), Water(1000, 1),
                           symmetric_half=True)
    from pontoon.solver import solve
    a, b = solve(st, "rigid-modules").final, solve(st, "beams").final
    assert b.moment[-1] == pytest.approx(a.moment[-1], rel=1e-6)
    assert b.end_moment[-1, 1] == pytest.approx(a.moment[-1], rel=1e-6)
    if connection.kind.name == "HINGED":   # by hand: free body from the hinge to the axis
        V = a.end_shear[-1, 0]
        by_hand = -(V * 1.0 + (100.0 - 1000 * a.displacement[-1]) * 1.0 * 0.5)
        assert a.moment[-1] == pytest.approx(by_hand, rel=1e-12)


# --- hand-known answers for the load kinds and connections the tests above leave out
K_T1 = 1000 * 9.81 * 0.28          # the foundation K = rho g b of a Table 1 module (eq 4.1)


@pytest.mark.parametrize("connection", [Connection.hinged(), Connection.elastic(3.0),
                                        Connection.rigid(), Connection.hinged_rigid(0.01)])
@pytest.mark.parametrize("half", [False, True])
def test_a_uniform_load_sinks_every_beam_chain_level_without_bending(connection, half):
    """A uniform load q on identical beams on the foundation K: the chain sinks level by
    y = q / K (the particular solution of EI y'''' + K y = q), no slope, no moment, no shear,
    whatever joins the beams and for the half of a symmetric chain too."""
    m = Module(0.6, 0.28, 0.2, 0.03, EI=50.0)
    s = Structure.uniform(m, 4, connection, Loads(4, uniform=[10.0] * 4), symmetric_half=half)
    f = _final(s)
    assert f.displacement == pytest.approx(np.full(5, 10.0 / K_T1), rel=1e-9)
    for name in ("slope", "moment", "end_moment", "end_shear", "relative_rotation"):
        assert np.abs(getattr(f, name)).max() < 1e-8, name


def _final(structure):
    from pontoon.solver import solve
    return solve(structure, "beams").final


def test_a_joint_moment_and_a_joint_force_tilt_a_stiff_chain_as_one_rigid_body():
    """Three rigidly joined beams, EI / (K L^4) = 1e6 (rigid to ~1e-7, as the test above), total
    length Lt = 1.8, centre at x = 0.  A rigid body on the foundation K: K Lt z0 = sum F,
    K Lt^3 / 12 theta = sum M + sum F x (moments conjugate to the slope, forces downward).
    A moment M = 5 at joint 1 (x = -0.3): z = 12 M x / (K Lt^3); the bending moment at joint 2
    by statics from the right end, K theta int_0.3^0.9 x (x - 0.3) dx = K theta 0.126, and at
    joint 1 the mean of its two sides, which differ by M: M / 2 - K theta 0.126 (a centre
    moment of module 2 alike, without the jump at joint 1).  A force
    P = 30 at the right free end (x = 0.9): z = P / (K Lt) + 12 P 0.9 x / (K Lt^3)."""
    L, Lt = 0.6, 1.8
    m = Module(L, 0.28, 0.2, 0.03, EI=1e6 * K_T1 * L**4)
    x = np.array([-0.9, -0.3, 0.3, 0.9])
    s = Structure([m] * 3, [Connection.rigid()] * 2, Loads(3, joint_moments=[0.0, 5.0, 0.0, 0.0]))
    f = _final(s)
    theta = 12 * 5.0 / (K_T1 * Lt**3)
    assert f.displacement == pytest.approx(theta * x, rel=1e-5)
    assert f.rotation == pytest.approx(np.full(4, theta), rel=1e-5)
    assert f.moment[2] == pytest.approx(K_T1 * theta * 0.126, rel=1e-5)
    assert f.moment[1] == pytest.approx(2.5 - K_T1 * theta * 0.126, rel=1e-5)
    assert f.moment[[0, 3]] == pytest.approx([0.0, 0.0], abs=1e-9)
    # the same moment at the centre of module 2 (x = 0): the same tilt; no jump at joint 1, so
    # its moment is the left side's, -K theta 0.126 (antisymmetric to joint 2's)
    f = _final(Structure([m] * 3, [Connection.rigid()] * 2,
                         Loads(3, centre_moments=[0.0, 5.0, 0.0])))
    assert f.displacement == pytest.approx(theta * x, rel=1e-5)
    assert f.moment[1:3] == pytest.approx([-K_T1 * theta * 0.126, K_T1 * theta * 0.126], rel=1e-5)
    s = Structure([m] * 3, [Connection.rigid()] * 2, Loads(3, joint_forces=[0.0, 0.0, 0.0, 30.0]))
    f = _final(s)
    z = 30.0 / (K_T1 * Lt) + 12 * 30.0 * 0.9 * x / (K_T1 * Lt**3)
    assert f.displacement == pytest.approx(z, rel=0, abs=1e-5 * np.abs(z).max())   # z(-0.3) = 0
