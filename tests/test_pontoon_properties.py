"""Property tests on generated chains (hypothesis): equilibrium, mirror symmetry, linearity, limits,
half structure = whole structure, load-path end state = QP minimiser."""
import os

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from pontoon.model import Connection, Kind, Loads, Module, Structure, Water
from pontoon.checks.end_state import check_end_state
from pontoon.checks.qp import solve_qp
from pontoon.formulations.rigid import RigidModules
from pontoon.solver import solve

FORMS = ["rigid-modules", "beams"]
#: examples per property: the suite's budget is ~2 minutes on the shared 2-core machine
EXAMPLES = 40 if os.environ.get("CI") else 15


@st.composite
def modules(draw):
    L = draw(st.floats(0.5, 3.0))
    d = draw(st.floats(0.05, 0.2)) * L
    D = d * draw(st.floats(1.0, 2.5))
    EI = draw(st.floats(1e3, 1e6))
    return Module(L, draw(st.floats(0.2, 1.5)), D, d, EI=EI)


def connections(kinds=("hinged", "elastic", "rigid", "hinged-rigid")):
    @st.composite
    def one(draw):
        kind = draw(st.sampled_from(kinds))
        if kind == "elastic":
            return Connection.elastic(draw(st.floats(10.0, 1e5)))
        if kind == "hinged-rigid":
            return Connection.hinged_rigid(draw(st.floats(1e-4, 2e-2)), draw(st.floats(1e-4, 2e-2)))
        return Connection(Kind.parse(kind))
    return one()


@st.composite
def chains(draw, kinds=("hinged", "elastic", "rigid", "hinged-rigid"), n_min=2, n_max=9):
    n = draw(st.integers(n_min, n_max))
    mods = [draw(modules())] * n if draw(st.booleans()) else [draw(modules()) for _ in range(n)]
    cons = [draw(connections(kinds)) for _ in range(n - 1)]
    # a real input is 0 or within 1e-30..1e30 in magnitude (pontoon/model/limits.py); values below
    # 1e-20 are drawn as 0, so that a test that scales the loads stays inside that range
    value = lambda scale: st.floats(-scale, scale).map(lambda x: 0.0 if abs(x) < 1e-20 else x)  # noqa: E731
    vec = lambda k, scale: np.array(draw(st.lists(value(scale), min_size=k, max_size=k)))  # noqa: E731
    cf = vec(n, 100.0) + 50.0
    loads = Loads(n, joint_forces=vec(n + 1, 20.0), joint_moments=vec(n + 1, 5.0),
                  centre_forces=cf, centre_moments=vec(n, 5.0), uniform=vec(n, 20.0))
    gap = draw(st.sampled_from([0.0, 0.05]))
    return Structure(mods, cons, loads, Water(1000.0, 9.81), gap)


def _solve(s, form):
    return solve(s, form)


def _scale(a):
    return max(np.abs(a).max(), 1e-300)


@pytest.mark.parametrize("form", FORMS)
@settings(max_examples=EXAMPLES)
@given(s=chains())
def test_equilibrium_pins_balance_joint_loads_and_locked_joints_moments(s, form):
    res = _solve(s, form)
    f = res.final
    tl, tr = f.end_shear[:, 0], f.end_shear[:, 1]
    pin = np.concatenate([[tl[0]], tl[1:] - tr[:-1], [-tr[-1]]])
    ld = s.loads
    load = max(_scale(ld.centre_forces), _scale(ld.joint_forces), _scale(ld.uniform * s.lengths),
               _scale(ld.centre_moments) / s.lengths.min(), _scale(ld.joint_moments) / s.lengths.min())
    tol = 1e-9 * max(_scale(f.end_shear), load)
    np.testing.assert_allclose(pin, s.loads.joint_forces, rtol=0, atol=tol)
    if form == "rigid-modules":   # buoyancy balances the total load
        buoy = sum(h.heave * z for h, z in zip(s.hydro, res.heave))
        total = s.loads.total_force(s.lengths)
        assert buoy == pytest.approx(total, rel=0, abs=1e-9 * np.abs(s.loads.centre_forces).sum())
    # end moments are continuous through every joint and equal its joint moment
    ml, mr = f.end_moment[:, 0], f.end_moment[:, 1]
    atol = 1e-9 * max(_scale(f.end_moment), load * s.lengths.max())
    np.testing.assert_allclose(ml[1:], mr[:-1], rtol=0, atol=atol)
    np.testing.assert_allclose(ml[1:], f.moment[1:-1], rtol=0, atol=atol)
    assert abs(ml[0]) <= atol and abs(mr[-1]) <= atol     # free ends carry no moment


def _mirror(s):
    ld = s.loads
    loads = Loads(s.n, ld.joint_forces[::-1], -ld.joint_moments[::-1], ld.centre_forces[::-1],
                  -ld.centre_moments[::-1], ld.uniform[::-1])
    return Structure(s.modules[::-1], s.connections[::-1], loads, s.water, s.gap)


@pytest.mark.parametrize("form", FORMS)
@settings(max_examples=EXAMPLES)
@given(s=chains())
def test_mirror_symmetry(s, form):
    a, b = _solve(s, form), _solve(_mirror(s), form)
    fa, fb = a.final, b.final
    np.testing.assert_allclose(fb.displacement[::-1], fa.displacement, rtol=0,
                               atol=1e-8 * _scale(fa.displacement))
    np.testing.assert_allclose(fb.relative_rotation[::-1], fa.relative_rotation, rtol=0,
                               atol=1e-8 * _scale(fa.relative_rotation) + 1e-15)
    np.testing.assert_allclose(fb.moment[::-1], fa.moment, rtol=0, atol=1e-8 * _scale(fa.moment))
    ea = sorted((round(e.load_factor, 7), e.joint, e.change) for e in a.events)
    eb = sorted((round(e.load_factor, 7), s.n - e.joint, e.change) for e in b.events)
    assert ea == eb


@pytest.mark.parametrize("form", FORMS)
@settings(max_examples=EXAMPLES)
@given(s=chains(kinds=("hinged", "elastic", "rigid")),
       # |k| below 1e-3 is drawn as 0: k times a load near 1e-27 would fall below the smallest
       # magnitude the input rule accepts (pontoon/model/limits.py), which is not linearity's business
       k=st.floats(-3.0, 3.0).map(lambda x: 0.0 if abs(x) < 1e-3 else x))
def test_linearity_for_linear_connections(s, form, k):
    base = _solve(s, form).final
    scaled = Structure(s.modules, s.connections, s.loads.scaled(k), s.water, s.gap)
    got = _solve(scaled, form).final
    for name in ("displacement", "moment", "end_shear"):
        x, y = getattr(base, name), getattr(got, name)
        np.testing.assert_allclose(y, k * x, rtol=0, atol=1e-9 * _scale(x) * max(abs(k), 1))


def _with(s, con):
    return Structure(s.modules, [con] * (s.n - 1), s.loads, s.water, s.gap)


def stiffened(s, factor=1e4):
    """The chain with EI = factor * K L^4 (beams nearly rigid)."""
    mods = [Module(m.length, m.breadth, m.height, m.draft, EI=factor * h.foundation * m.length**4)
            for m, h in zip(s.modules, s.hydro)]
    return Structure(mods, s.connections, s.loads, s.water, s.gap)


@pytest.mark.parametrize("form", FORMS)
@settings(max_examples=EXAMPLES)
@given(s=chains(n_max=7))
def test_lock_angle_limits(s, form):
    """Lock angle to infinity gives the hinged result, to 0 the rigid one.  In the beam
    formulation the element shapes change with the joint state (a pinned-pinned element is rigid,
    a locked one bends), so the 0 limit holds only for stiff beams: with soft ones the free and
    the locked state can both be inconsistent at a stop (CyclingError), and a joint whose hinged
    rotation is exactly 0 never reaches its stop.  The beam case uses EI = 1e4 K L^4."""
    if form == "beams":
        s = stiffened(s)
    rigid = _solve(_with(s, Connection.rigid()), form).final
    hinged = _solve(_with(s, Connection.hinged()), form).final
    huge = _solve(_with(s, Connection.hinged_rigid(1e6)), form)
    assert huge.events == []
    np.testing.assert_allclose(huge.final.displacement, hinged.displacement, rtol=0,
                               atol=1e-12 * _scale(hinged.displacement))
    eps = 1e-9
    tiny = _solve(_with(s, Connection.hinged_rigid(eps)), form).final
    L = s.lengths.max() + s.gap
    # beams: a free joint's elements are rigid, a locked joint's bend by O(K L^4 / EI) = 1e-4
    model = 1e-4 if form == "beams" else 1e-9
    np.testing.assert_allclose(tiny.displacement, rigid.displacement, rtol=0,
                               atol=2 * s.n ** 2 * eps * L + model * _scale(rigid.displacement))


@pytest.mark.parametrize("form", FORMS)
@settings(max_examples=EXAMPLES)
@given(s=chains(n_max=7))
def test_elastic_stiffness_limits(s, form):
    """k to 0 gives hinged, k to infinity rigid; beams stiff as in test_lock_angle_limits (an
    elastic joint has built-in, bending element ends, a hinged one rigid pinned-pinned elements)."""
    if form == "beams":
        s = stiffened(s)
    rigid = _solve(_with(s, Connection.rigid()), form).final
    hinged = _solve(_with(s, Connection.hinged()), form).final
    A = min(h.heave for h in s.hydro)
    L = s.lengths.min()
    soft = _solve(_with(s, Connection.elastic(1e-12 * A * L * L)), form).final
    stiff = _solve(_with(s, Connection.elastic(1e12 * A * L * L)), form).final
    model = 1e-4 if form == "beams" else 1e-6
    np.testing.assert_allclose(soft.displacement, hinged.displacement, rtol=0,
                               atol=model * _scale(hinged.displacement))
    np.testing.assert_allclose(stiff.displacement, rigid.displacement, rtol=0,
                               atol=1e-6 * _scale(rigid.displacement))


@st.composite
def halves(draw):
    s = draw(chains(kinds=("hinged", "elastic", "rigid", "hinged-rigid"), n_max=6))
    ld = s.loads
    jf = ld.joint_forces.copy(); jf[-1] = 0.0
    jm = ld.joint_moments.copy(); jm[-1] = jm[-2] = 0.0
    cm = ld.centre_moments.copy(); cm[-1] = 0.0
    loads = Loads(s.n, jf, jm, ld.centre_forces, cm, ld.uniform)
    return Structure(s.modules, s.connections, loads, s.water, s.gap, symmetric_half=True)


@pytest.mark.parametrize("form", FORMS)
@settings(max_examples=EXAMPLES)
@given(h=halves())
def test_half_structure_equals_whole_under_symmetric_load(h, form):
    half, whole = _solve(h, form), _solve(h.mirrored(), form)
    n = h.n
    fh, fw = half.final, whole.final
    # joint n of a half is the axis (the centre of the centre module), not a joint of the whole
    np.testing.assert_allclose(fh.displacement[:n], fw.displacement[:n], rtol=0,
                               atol=1e-8 * _scale(fw.displacement))
    np.testing.assert_allclose(fh.moment[:n], fw.moment[:n], rtol=0,
                               atol=1e-8 * _scale(fw.moment) + 1e-12)
    np.testing.assert_allclose(fh.end_shear[:n - 1], fw.end_shear[:n - 1], rtol=0,
                               atol=1e-8 * _scale(fw.end_shear) + 1e-12)
    eh = [(round(e.load_factor, 7), e.joint, e.change) for e in half.events]
    ew = sorted({(round(e.load_factor, 7), min(e.joint, 2 * n - 1 - e.joint), e.change)
                 for e in whole.events})
    assert sorted(eh) == ew


@settings(max_examples=EXAMPLES)
@given(s=chains(kinds=("hinged", "elastic", "rigid", "hinged-rigid"), n_max=12))
def test_load_path_end_equals_qp_minimiser(s):
    pytest.importorskip("clarabel")
    model = RigidModules(s)
    res = solve(s, "rigid-modules")
    qp = solve_qp(model).check(1e-8)
    check_end_state(s, res, tol=1e-8).raise_if_failed()   # the independently assembled QP
    f = res.final
    np.testing.assert_allclose(qp.w, f.displacement, rtol=0, atol=1e-7 * _scale(f.displacement))
    np.testing.assert_allclose(qp.mu, f.moment, rtol=0, atol=1e-6 * _scale(f.moment) + 1e-9)
