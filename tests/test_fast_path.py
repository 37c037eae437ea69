"""The fast load path (pontoon.path.fast: local updates) equals the full-solve path
(pontoon.path.loadpath) event for event and in its end state, and its end state is the QP's.

Tolerances: the issue's, 1e-10 relative (load factors to 1e-10 of their value, end states to
1e-10 of each field's largest magnitude).  Both paths solve the same increments with different
arithmetic (a banded LU of the whole structure against local windows whose truncation is below
round-off and lazily accumulated values), so they agree to round-off, ~1e-13 measured: 1e-10
leaves room for ill-conditioned draws and still catches any window that misses a part of the
correction (a window one module short is off by ~1e-2; see the planted errors in the report).

Chains long enough that the windows do not cover them are drawn (the window of a hinged rigid
chain spans ~60 modules, of stiff beams more): locality is then really exercised.  The worst
cases for locality are drawn on purpose: every joint locked, long locked runs (rigid
connections between hinged-rigid ones), EI near STIFFNESS_RATIO_MAX, loads of both signs that
lock and unlock joints repeatedly, ties (mirror-symmetric loads on a whole chain) and symmetric
halves.
"""
from __future__ import annotations

import json
import os
import subprocess
import sys
import warnings
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from pontoon.checks.end_state import check_end_state
from pontoon.checks.qp import solve_qp
from pontoon.formulations.beams import STIFFNESS_RATIO_MAX, BeamModules
from pontoon.model import Connection, Kind, Loads, Module, Structure, Water
from pontoon.path.fast import fast_load_path, supports
from pontoon.path.loadpath import load_path
from pontoon.solver import build, solve

EXAMPLES = 30 if os.environ.get("CI") else 8
TABLE1 = dict(length=0.6, breadth=0.28, height=0.2, draft=0.03)
WATER = Water(1000.0, 9.81)
RTOL = 1e-10


def both_paths(structure: Structure, formulation: str):
    full = load_path(build(structure, formulation), keep_steps=False)
    model = build(structure, formulation)
    assert supports(model)
    fast = fast_load_path(model, keep_steps=False, compiled=True)
    return full, fast, structure


def assert_same_path(full, fast, structure, rtol=RTOL):
    """Events: same joint and change, load factor to ``rtol`` relative; end state to ``rtol`` of
    each field's physical scale (phi: at least the smallest stop and the modules' rotations,
    of which it is a difference; mu: at least the loads times the longest module, so that
    round-off zeros compare as zeros)."""
    got = [(e.joint, e.change) for e in fast.events]
    want = [(e.joint, e.change) for e in full.events]
    assert got == want
    lf = np.array([e.load_factor for e in full.events])
    np.testing.assert_allclose([e.load_factor for e in fast.events], lf, rtol=rtol, atol=0)
    assert fast.solves == full.solves
    ld = structure.loads
    force = max(np.abs(ld.centre_forces).max(), np.abs(ld.joint_forces).max(),
                np.abs(ld.uniform * structure.lengths).max())
    moment = force * structure.lengths.max() + np.abs(ld.joint_moments).max()
    stops = np.r_[[c.lock_positive for c in structure.connections if c.lock_positive],
                  [c.lock_negative for c in structure.connections if c.lock_negative], 1.0]
    w = full.final.vector[:structure.n + 1]        # both formulations: joint displacements first
    turn = np.abs(np.diff(w)).max(initial=0.0) / structure.lengths.min()   # module rotations
    floors = {"phi": max(stops.min(), turn), "mu": moment, "vector": 0.0}
    for name in ("phi", "mu", "vector"):
        a, b = getattr(fast.final, name), getattr(full.final, name)
        scale = max(np.abs(b).max(initial=0.0), floors[name], 1e-300)
        err = np.abs(a - b).max(initial=0.0) / scale
        assert err <= rtol, f"end state {name} differs by {err:.3g} of its scale"
    np.testing.assert_array_equal(fast.final.states, full.final.states)


def chain(n, cf, connection=None, EI=50.0, connections=None, half=False, **loads):
    mod = Module(**TABLE1, EI=EI)
    cons = connections or [connection or Connection.hinged_rigid(0.011765)] * (n - 1)
    return Structure([mod] * n, cons, Loads(n, centre_forces=cf, **loads), WATER,
                     symmetric_half=half)


# -- examples: the headline case, and each worst case once -----------------------------------
@pytest.mark.parametrize("formulation", ["rigid-modules", "beams"])
def test_distinct_loads_long_chain_event_for_event(formulation):
    """The issue's case (15 kg x a seeded factor in [0.5, 1.5] at every 9th module) on a chain
    long enough that every window is local."""
    n = 300
    cf = np.zeros(n)
    cf[n // 2 % 9::9] = 15 * 9.81
    cf *= np.random.default_rng(1).uniform(0.5, 1.5, n)
    full, fast, s = both_paths(chain(n, cf), formulation)
    assert len(full.events) > n // 2
    assert fast.stats["mean_window"] < 0.5 * (2 if formulation == "rigid-modules" else 4) * n
    assert_same_path(full, fast, s)


def test_every_joint_locked():
    """Tiny stops: (nearly) every joint locks (long locked runs: the slowest decay there is)."""
    n = 120
    cf = 100.0 + 50 * np.sin(np.arange(n))
    s = chain(n, cf, Connection.hinged_rigid(1e-5))
    full, fast, _ = both_paths(s, "rigid-modules")
    assert (full.final.states[1:n] != 0).mean() > 0.9
    assert_same_path(full, fast, s)


def test_long_locked_runs_of_rigid_connections():
    """Runs of 15 rigid connections between hinged-rigid ones: windows must cross the runs."""
    n = 160
    cons = [Connection(Kind.RIGID) if (j // 15) % 2 else Connection.hinged_rigid(0.004)
            for j in range(n - 1)]
    cf = np.random.default_rng(3).uniform(-80, 160, n)
    s = chain(n, cf, connections=cons)
    full, fast, _ = both_paths(s, "rigid-modules")
    assert_same_path(full, fast, s)


class Rescaled(BeamModules):
    """The same beams with the rows r = 0 and the moments scaled 3x: the same system,
    different round-off (how far the full path itself is from exact)."""

    def system(self, mode, compliance):
        k = self.code_tables()[0]
        scale = 3.0 * float(np.max(np.abs(k[:, :, [0, 2], [0, 2]])))
        return self.terms(compliance, scale).evaluate(self.forced(mode))


@pytest.mark.parametrize("ratio", [1e3, 0.9 * STIFFNESS_RATIO_MAX])
def test_beams_near_the_stiffness_limit(ratio):
    """EI / (K L^4) up to 0.9 STIFFNESS_RATIO_MAX: the correction decays over hundreds of
    modules, and round-off grows with the condition number (~ the ratio) in both paths: the
    fast path must be within 100x of how far the full path is from itself under a rescaling
    (measured at 0.9e9: 2.5e-6 against 5e-7) and within RTOL where that is below it."""
    K = 1000 * 9.81 * TABLE1["breadth"]
    EI = ratio * K * TABLE1["length"] ** 4
    n = 40
    cf = np.random.default_rng(4).uniform(-50, 150, n)
    s = chain(n, cf, Connection.hinged_rigid(1e-4), EI=EI)
    full, fast, _ = both_paths(s, "beams")
    again = load_path(Rescaled(s), keep_steps=False)
    own = max(abs(a.load_factor - b.load_factor) / b.load_factor
              for a, b in zip(again.events, full.events))
    assert_same_path(full, fast, s, rtol=max(RTOL, 100 * own))


@pytest.mark.parametrize("formulation", ["rigid-modules", "beams"])
def test_loads_of_both_signs_lock_and_unlock(formulation):
    """Alternating loads and joint moments: joints lock, unlock and lock again."""
    n = 150
    rng = np.random.default_rng(5)
    cf = rng.choice([-1.0, 1.0], n) * rng.uniform(20, 200, n)
    s = chain(n, cf, Connection.hinged_rigid(0.003, 0.006),
              joint_moments=rng.uniform(-20, 20, n + 1))
    full, fast, _ = both_paths(s, formulation)
    assert any(e.change.startswith("unlock") for e in full.events)
    assert_same_path(full, fast, s)


@pytest.mark.parametrize("formulation", ["rigid-modules", "beams"])
def test_mirror_symmetric_loads_tie_and_half_equals(formulation):
    """Symmetric loads on a whole chain: events come in tied mirror pairs (loadpath.resolve on
    local trials); and the symmetric half."""
    n = 120
    cf = np.abs(np.sin(0.37 * np.arange(n))) * 150
    cf = 0.5 * (cf + cf[::-1])
    s = chain(n, cf, Connection.hinged_rigid(0.004))
    full, fast, _ = both_paths(s, formulation)
    lfs = [e.load_factor for e in full.events]
    assert len(set(np.round(lfs, 9))) < len(lfs)          # ties happened
    assert_same_path(full, fast, s)
    h = n // 2 + 1
    half = chain(h, cf[:h].copy(), Connection.hinged_rigid(0.004), half=True)
    assert_same_path(*both_paths(half, formulation))


# -- generated chains ---------------------------------------------------------------------------
@st.composite
def chains(draw, n_min=2, n_max=90):
    n = draw(st.integers(n_min, n_max))
    L = draw(st.floats(0.4, 2.0))
    mod = Module(L, draw(st.floats(0.2, 1.2)), 0.25 * L, 0.05 * L,
                 EI=draw(st.sampled_from([50.0, 1e3, 1e4])))
    kinds = draw(st.sampled_from(["hr", "mixed", "runs"]))
    up = draw(st.floats(5e-4, 1.5e-2))
    lo = draw(st.sampled_from([up, draw(st.floats(5e-4, 1.5e-2))]))
    cons = []
    for j in range(n - 1):
        kind = "hr" if kinds == "hr" else draw(st.sampled_from(
            ["hr", "hr", "elastic", "rigid", "hinged"]))
        if kinds == "runs":
            kind = "rigid" if (j // 6) % 2 else "hr"
        cons.append({"hr": Connection.hinged_rigid(up, lo),
                     "elastic": Connection.elastic(draw(st.floats(10.0, 1e5))),
                     "rigid": Connection(Kind.RIGID), "hinged": Connection(Kind.HINGED)}[kind])
    signs = draw(st.sampled_from(["down", "both"]))
    rng = np.random.default_rng(draw(st.integers(0, 2**31)))
    cf = rng.uniform(0 if signs == "down" else -150, 150, n)
    cf[rng.random(n) < 0.5] = 0.0
    if not cf.any():
        cf[n // 2] = 100.0
    jm = rng.uniform(-10, 10, n + 1) if draw(st.booleans()) else np.zeros(n + 1)
    half = draw(st.booleans()) and n >= 3
    if half:
        jm[-1] = 0.0
    return Structure([mod] * n, cons, Loads(n, centre_forces=cf, joint_moments=jm), WATER,
                     symmetric_half=half)


@settings(max_examples=EXAMPLES)
@given(s=chains(), formulation=st.sampled_from(["rigid-modules", "beams"]))
def test_fast_path_equals_full_path(s, formulation):
    assert_same_path(*both_paths(s, formulation))


@settings(max_examples=EXAMPLES)
@given(s=chains(n_max=40))
def test_fast_end_state_is_kkt_certified(s):
    """The fast path's end state (solve's default) against the QP of the same model (KKT
    residuals checked) and the independently assembled one (pontoon.checks.end_state)."""
    pytest.importorskip("clarabel")
    res = solve(s, "rigid-modules", keep_steps=False)
    assert res.solves == load_path(build(s, "rigid-modules"), keep_steps=False).solves
    qp = solve_qp(build(s, "rigid-modules")).check(1e-8)
    check_end_state(s, res, tol=1e-8).raise_if_failed()
    f = res.final
    scale = max(np.abs(f.displacement).max(), 1e-300)
    np.testing.assert_allclose(qp.w, f.displacement, rtol=0, atol=1e-7 * scale)


def test_keep_steps_and_progress_match_the_full_path():
    n = 90
    cf = np.random.default_rng(7).uniform(-50, 150, n)
    s = chain(n, cf, Connection.hinged_rigid(0.003))
    calls = []
    full = load_path(build(s, "rigid-modules"))
    fast = fast_load_path(build(s, "rigid-modules"), progress=lambda e, lam: calls.append((e, lam)),
                          compiled=True)
    assert len(fast.steps) == len(full.steps) == len(full.events) + 1
    for a, b in zip(fast.steps, full.steps):
        assert a.load_factor == pytest.approx(b.load_factor, rel=RTOL)
        np.testing.assert_array_equal(a.states, b.states)
        np.testing.assert_allclose(a.vector, b.vector, rtol=0,
                                   atol=RTOL * np.abs(b.vector).max())
    assert calls[-1] == (len(full.events), 1.0)
    assert all(b[1] >= a[1] for a, b in zip(calls, calls[1:]))


def test_printed_coefficients_take_the_full_path():
    s = chain(5, np.full(5, 100.0))
    assert not supports(build(s, "beams", "printed"))
    assert supports(build(s, "beams", "derived")) and supports(build(s, "rigid-modules"))


# -- the kernels interpreted (pontoon.path.interpreted): the same path bit for bit ---------------
def _bits(path):
    """Everything of a Path, exactly: events, solves, and each step's arrays as bytes."""
    return ([(e.load_factor, e.joint, e.change) for e in path.events], path.solves,
            [(s.load_factor, s.states.tobytes(), s.phi.tobytes(), s.mu.tobytes(),
              s.vector.tobytes()) for s in path.steps])


@pytest.mark.parametrize("formulation, n", [("rigid-modules", 40), ("beams", 20)])
def test_interpreted_kernels_equal_compiled_bit_for_bit(formulation, n):
    """Loads of both signs (locks, unlocks, a tie-free path and complex events) with every
    step kept: the interpreted kernels give the compiled path's every bit, without a warning
    (the hashes' integer overflow wraps in both)."""
    rng = np.random.default_rng(11)
    cf = rng.choice([-1.0, 1.0], n) * rng.uniform(20, 200, n)
    s = chain(n, cf, Connection.hinged_rigid(0.003, 0.006),
              joint_moments=rng.uniform(-20, 20, n + 1))
    compiled = fast_load_path(build(s, formulation), compiled=True)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        interpreted = fast_load_path(build(s, formulation), compiled=False)
    assert any(e.change.startswith("unlock") for e in compiled.events)
    assert compiled.stats["compiled"] and not interpreted.stats["compiled"]
    assert _bits(interpreted) == _bits(compiled)


def test_small_chains_take_the_fast_path_without_loading_numba():
    """solve's default on a small chain with hinged-rigid joints is the fast path, interpreted:
    numba is not imported (a new process: its import and cache cost ~1.5 CPU s)."""
    code = ("import sys; import numpy as np; from pontoon.model import Connection, Loads, Module, "
            "Structure; from pontoon.solver import solve; import pontoon.path.fast as fast\n"
            "taken = []; follow = fast._follow\n"
            "fast._follow = lambda *a: taken.append(a[-1]) or follow(*a)\n"
            "n = 30; cf = np.zeros(n); cf[::4] = 150.0\n"
            "s = Structure.uniform(Module(0.6, 0.28, 0.2, 0.03), n, "
            "Connection.hinged_rigid(0.003), Loads(n, centre_forces=cf))\n"
            "r = solve(s)\nassert r.events, 'no events'\n"
            "assert taken == [False], taken\n"
            "assert 'numba' not in sys.modules, 'numba was imported'\n")
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert run.returncode == 0, run.stderr


def test_compiled_kernels_where_they_pay(monkeypatch):
    """compiled_pays: interpreted on a small chain in a process that has not loaded numba's
    kernels, compiled from COMPILED_FROM joints, and compiled once the process has spent
    LOAD_COST CPU seconds interpreting (a sweep of small cases)."""
    from pontoon.path import interpreted
    monkeypatch.delitem(sys.modules, "pontoon.path.fast_kernel", raising=False)
    monkeypatch.setitem(interpreted._interpreted, "seconds", 0.0)
    small = build(chain(10, np.full(10, 100.0)), "rigid-modules")
    n = interpreted.COMPILED_FROM - 1
    assert not interpreted.compiled_pays(small)
    assert interpreted.compiled_pays(build(chain(n, np.full(n, 100.0)), "rigid-modules"))
    interpreted.spent_interpreted(0.5 * interpreted.LOAD_COST)
    assert not interpreted.compiled_pays(small)
    interpreted.spent_interpreted(0.5 * interpreted.LOAD_COST)
    assert interpreted.compiled_pays(small)


REFERENCE_CASES = sorted((Path(__file__).parent.parent / "golden" / "reference" / "cases")
                         .glob("*.toml"))


@pytest.mark.parametrize("case", REFERENCE_CASES, ids=[c.stem for c in REFERENCE_CASES])
def test_outputs_are_the_same_bytes_on_both_paths(case):
    """``pontoon solve``'s human-readable outputs (the stdout summary, the Appendix H report) are
    the same bytes on the fast and the full path, on every reference case: they print only
    digits that mean something (pontoon.io.report: unsigned rounded zeros, load factors to 10
    digits, docs/user-guide.md); the JSON keeps every digit and agrees field by field to 1e-12
    of each unit's scale (benchmarks/compare_paths.py's ``field_differences``; measured <= 7e-13)."""
    from benchmarks.compare_paths import field_differences
    from pontoon.io.inputs import load_case
    from pontoon.io.report import report
    from pontoon.io.result_json import to_json
    from pontoon.io.summary import summary
    structure, opts = load_case(case)
    form = opts.get("formulation", "rigid-modules")
    coef = opts.get("coefficients", "derived")
    fast = solve(structure, form, coef, path="fast")
    full = solve(structure, form, coef, path="full")
    assert summary(structure, fast) == summary(structure, full)
    assert report(structure, fast) == report(structure, full)
    rel = field_differences(json.loads(to_json(fast)), json.loads(to_json(full)),
                            float(np.min(structure.lengths)))
    assert max(rel.values()) <= 1e-12, {k: v for k, v in rel.items() if v > 1e-12}


def test_auto_takes_the_full_path_for_beams_that_would_run_interpreted(monkeypatch):
    """path='auto': rigid modules take the fast path interpreted on a small chain; beams whose
    kernels would run interpreted take the full path (slower interpreted on every reference case:
    benchmarks/README.md), and the fast path from COMPILED_FROM slots, whatever the process ran
    before (a choice by history changed the conformance suite's last digits)."""
    import pontoon.path.fast as fast
    from pontoon.path import interpreted
    taken = []
    follow = fast._follow
    monkeypatch.setattr(fast, "_follow", lambda *a: taken.append(a[-1]) or follow(*a))
    for where in (interpreted, fast):
        monkeypatch.setattr(where, "compiled_pays", lambda model: False)
    s = chain(12, np.where(np.arange(12) % 4 == 1, 150.0, 0.0))
    solve(s, "rigid-modules")
    assert taken == [False]
    solve(s, "beams")
    assert taken == [False]
    for where in (interpreted, fast):
        monkeypatch.setattr(where, "compiled_pays", lambda model: True)
    solve(s, "beams")                 # the choice is the structure's, not the process's history
    assert taken == [False]
    from pontoon.formulations.beams import BeamModules
    from pontoon.path.fast import fast_load_path
    from pontoon.solver import _fast_or
    n = interpreted.COMPILED_FROM + 1
    big = BeamModules(chain(n, np.where(np.arange(n) % 9 == 4, 150.0, 0.0)))
    assert _fast_or(None, big, auto=True) is fast_load_path
    assert _fast_or(None, BeamModules(s), auto=True) is None
