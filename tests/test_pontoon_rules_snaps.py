"""PONTOON's rules (pontoon.path.pontoon_rules) snap the joints that reach a limit together with
the governing one (lines 197-206, QUIRK entry 11): on section 4.1.10.1 (the thesis's example of
nine pontoons, 15 kg on the centre of pontoon 5, golden/section_4_1_10_1.py) the first two
steps each change a mirrored pair, one joint governing and its mirror image snapped: joints 4
and 7 lock negative, then joints 5 and 6 lock positive (thesis text, steps 1 and 2).  The
snapped joint takes the state of the limit it snapped to (+1 positive, -1 negative), as the
governing one does."""
from __future__ import annotations

from golden import section_4_1_10_1 as g41
from pontoon.reproduction.examples import event_steps, section_4_1_10_1
from pontoon.solver import solve
import pytest

SIGN = {"negative": -1, "positive": 1}


def test_the_first_two_steps_snap_the_mirror_joint_to_the_same_limit_and_state():
    res = solve(section_4_1_10_1(), "beams", "printed", rules="pontoon")
    want_states = [0] * (g41.N_JOINTS)
    groups = event_steps(res)
    for k, step in enumerate(g41.STEPS[:2]):
        want = sorted((e.joint, f"{e.action} {'+' if SIGN[e.direction] > 0 else '-'}")
                      for e in step.events)
        assert sorted(groups[k][1]) == want, (k, groups[k])
        for e in step.events:
            want_states[e.joint - 1] = SIGN[e.direction]
        assert [int(s) for s in res.steps[k].states] == want_states, k
    # every state a joint ever has is one of the three of DESIGN.md (-1 locked negative, 0 pinned,
    # +1 locked positive)
    assert {int(s) for step in res.steps for s in step.states} <= {-1, 0, 1}


def test_the_chord_rotation_divides_each_side_by_its_own_element_and_locks_at_each_own_stop():
    """Line 176 with elements of unequal length (the thesis's cases have equal ones, where the
    two lengths can be swapped unseen; session-7 degenerate-data sweep): at every step the
    accumulated chord rotation T(I) is (y_I - y_(I+1)) / L_(I+1) - (y_(I-1) - y_I) / L_I of the
    accumulated deflections (linear in them, so the sum over the cycles is the formula of the
    sums), and the joint that governs a cycle lands exactly on its own limit: +0.02 when it
    locks positive, -0.03 negative (stops of different sizes)."""
    import numpy as np

    from pontoon.formulations.beams import BeamModules
    from pontoon.model import Connection, Loads, Module, Structure
    from pontoon.path.pontoon_rules import pontoon_path

    L = np.array([0.6, 0.4, 0.9, 0.5, 0.7])
    s = Structure([Module(x, 0.28, 0.2, 0.03, EI=50.0) for x in L],
                  [Connection.hinged_rigid(0.02, 0.03)] * 4,
                  Loads(5, centre_forces=[0, 80.0, 0, -30.0, 40.0]))
    path = pontoon_path(BeamModules(s, "printed"))
    assert [(e.joint, e.change) for e in path.events[:3]] == [(1, "lock +"), (3, "lock -"),
                                                              (2, "lock +")]
    for k, step in enumerate(path.steps):
        y = step.vector[:6]
        chord = np.zeros(6)
        chord[1:5] = (y[1:5] - y[2:]) / L[1:] - (y[:4] - y[1:5]) / L[:-1]
        np.testing.assert_allclose(step.chord, chord, rtol=1e-9, atol=1e-15, err_msg=str(k))
    for k, limit in ((0, 0.02), (1, -0.03), (2, 0.02)):
        joint = path.events[k].joint
        assert path.steps[k].chord[joint] == pytest.approx(limit, rel=1e-12), k


@pytest.mark.parametrize("delta, snapped", [(0.9e-5, True), (1.1e-5, False)])
def test_a_free_joint_within_1e_5_of_its_limit_snaps_and_one_beyond_does_not(delta, snapped):
    """Lines 197-206: at the end of a cycle every other free joint whose T(I) is within RR =
    1E-5 (single) of a limit, relative, snaps to it and locks.  The unequal chain of the test
    above: its first cycle ends at lambda 0.1555 with joint 1 locked at +0.02 and joint 3 at
    T = -0.01723...; with joint 3's negative stop set to |T| (1 + delta) its T lies delta / (1 +
    delta) from the limit: 0.9e-5 snaps it with joint 1 (locked -, T set to the limit), 1.1e-5
    does not (it locks later, on its own)."""
    import numpy as np

    from pontoon.formulations.beams import BeamModules
    from pontoon.model import Connection, Loads, Module, Structure
    from pontoon.path.pontoon_rules import pontoon_path

    L = np.array([0.6, 0.4, 0.9, 0.5, 0.7])

    def path(lo3):
        stops = [(0.02, 0.03), (0.02, 0.03), (0.02, lo3), (0.02, 0.03)]
        s = Structure([Module(x, 0.28, 0.2, 0.03, EI=50.0) for x in L],
                      [Connection.hinged_rigid(*st) for st in stops],
                      Loads(5, centre_forces=[0, 80.0, 0, -30.0, 40.0]))
        return pontoon_path(BeamModules(s, "printed"))
    first = path(0.03)
    assert (first.events[0].joint, first.events[0].change) == (1, "lock +")
    lam, t3 = first.events[0].load_factor, first.steps[0].chord[3]
    assert t3 < 0 and first.steps[0].states[3] == 0
    got = path(-t3 * (1 + delta))
    step0 = [(e.joint, e.change) for e in got.events if e.load_factor == lam]
    if snapped:
        assert step0 == [(1, "lock +"), (3, "lock -")]
        assert got.steps[0].chord[3] == t3 * (1 + delta) and got.steps[0].states[3] == -1
    else:
        assert step0 == [(1, "lock +")]
        assert got.steps[0].chord[3] == t3 and got.steps[0].states[3] == 0
        assert (got.events[1].joint, got.events[1].change) == (3, "lock -")
