"""A chain is a mat of one row: the 1 x N mat equals the chain solver (rigid modules) for every
connection kind and loads of both signs, load path included; the 4 x 15 mat of section 4.1.10.2
(rigid across the rows, hinged-rigid along them) equals the 15-unit chain."""
import os

import numpy as np
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from pontoon.model import Connection, Loads, Module, Structure, Water
from pontoon.model.mat import Mat, MatConnection
from pontoon.model.mat_chain import mat_from_chain
from pontoon.model.mat_loads import MatLoads
from pontoon.solver import solve
from test_pontoon_properties import chains

EXAMPLES = 25 if os.environ.get("CI") else 10


def _close(a, b, what, ref=0.0):
    """|a - b| <= 1e-12 * the larger of max|b| and ``ref`` (the field's physical scale)."""
    scale = max(np.abs(b).max(initial=0.0), ref, 1e-300)
    assert np.abs(np.asarray(a) - np.asarray(b)).max(initial=0.0) <= 1e-12 * scale, what


def _same(chain_result, mat_result, n, arm=1.0, force_scale=0.0):
    """Every event, every step and the end state of the chain in the mat's slots (joint j is
    the bending slot 2(j-1))."""
    ce = [(e.load_factor, 2 * (e.joint - 1), e.change) for e in chain_result.events]
    me = [(e.load_factor, e.joint, e.change) for e in mat_result.events]
    assert [x[1:] for x in ce] == [x[1:] for x in me]
    assert np.allclose([x[0] for x in ce], [x[0] for x in me], rtol=1e-12, atol=0)
    assert len(chain_result.steps) == len(mat_result.steps)
    w = max(np.abs(s.displacement).max() for s in chain_result.steps)
    # the moment scale: the largest moment, or the loads' own moment scale (total |force| times
    # the arm) when every moment is round-off (a chain whose joints carry no moment)
    mu = max(max(np.abs(s.moment).max() for s in chain_result.steps), force_scale * arm)
    for cs, ms in zip(chain_result.steps, mat_result.steps):
        assert np.array_equal(ms.states[0::2], cs.states[1:n])
        assert not ms.states[1::2].any(), "the twist of a chain never locks"
        _close(ms.rotation[0::2], cs.relative_rotation[1:n], "relative rotations", w / arm)
        _close(ms.moment[0::2], cs.moment[1:n], "moments", mu)
        _close(ms.heave, 0.5 * (cs.displacement[:-1] + cs.displacement[1:]), "heave", w)
        _close(np.abs(ms.roll), 0 * ms.roll, "roll")
    _close(mat_result.final.heave, chain_result.heave, "final heave", w)
    _close(mat_result.final.pitch, chain_result.pitch, "final pitch", w / arm)


@settings(max_examples=EXAMPLES)
@given(s=chains(), sign=st.sampled_from([1.0, -1.0]))
def test_one_row_mat_equals_chain_every_kind_and_load_sign_load_path_included(s, sign):
    assume(all(m.draft / 2 + m.breadth ** 2 / (12 * m.draft) - m.height / 2 > 0
               for m in s.modules))      # stable in roll, which the chain never sees
    s = Structure(s.modules, s.connections, s.loads.scaled(sign), s.water, s.gap)
    chain = solve(s, "rigid-modules")
    mat = solve(mat_from_chain(s))
    L = s.loads
    force = (np.abs(L.joint_forces).sum() + np.abs(L.centre_forces).sum()
             + np.abs(L.uniform * np.array([m.length for m in s.modules])).sum())
    _same(chain, mat, s.n, max(m.length for m in s.modules), force)


def test_symmetric_half_chain_is_mirrored_into_the_whole_row():
    mod = Module(2.0, 1.0, 0.5, 0.2)
    half = Structure.uniform(mod, 4, Connection.hinged_rigid(0.004), Loads(4, centre_forces=[0, 0, 0, 80.0]),
                             Water(1000, 1), symmetric_half=True)
    whole = half.mirrored()
    _same(solve(whole), solve(mat_from_chain(half)), whole.n)
    assert mat_from_chain(half).notes == ["mirrored from a symmetric half"]


def section_4_1_10_2(lock=0.011765, loads=(0.0,) * 15):
    """The 4 x 15 mat of section 4.1.10.2 (12 m x 3 m modules; rigid across the rows,
    hinged-rigid along them) and its 15-unit chain of 12 m x 12 m modules; ``loads`` per
    column of the mat, shared equally by its four modules, on the chain's module centres."""
    module = Module(12.0, 3.0, 2.0, 1.0)
    f = np.repeat(np.asarray(loads, float)[None, :] / 4, 4, axis=0).ravel()
    mat = Mat.grid(4, 15, module, MatConnection("hinged-rigid", lock_positive=lock),
                   MatConnection("rigid"), loads=MatLoads(60, force=f), water=Water(1025, 9.81))
    chain = Structure.uniform(Module(12.0, 12.0, 2.0, 1.0), 15, Connection.hinged_rigid(lock),
                              Loads(15, centre_forces=loads), Water(1025, 9.81))
    return mat, chain


def test_4_by_15_mat_rigid_across_equals_15_unit_chain_on_the_load_path():
    loads = np.zeros(15)
    loads[7], loads[2], loads[12] = 4e6, -1e6, 5e5
    mat, chain = section_4_1_10_2(loads=loads)
    m, c = solve(mat), solve(chain)
    assert len(c.events) >= 4
    ce = [(round(e.load_factor, 10), e.joint, e.change) for e in c.events]
    # each chain event is a tie of the four row connectors of its column of joints
    e = mat.edges
    seen = []
    for ev in m.events:
        k = ev.joint // 2
        assert ev.joint % 2 == 0 and e.direction[k] == 0, "only row bendings lock"
        seen.append((round(ev.load_factor, 10), int(mat.column[e.a[k]]) + 1, ev.change))
    assert sorted(seen) == sorted(x for x in ce for _ in range(4))
    z = m.final.heave.reshape(4, 15)
    for r in range(4):
        _close(z[r], c.heave, f"heave of row {r + 1}")
    rows = np.flatnonzero(e.direction == 0)
    col = mat.column[e.a[rows]]
    cut = np.bincount(col, m.final.moment[2 * rows], minlength=14)
    _close(cut, c.final.moment[1:15], "bending moment summed across each cut")
