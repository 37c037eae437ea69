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
