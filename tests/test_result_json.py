"""The JSON result (pontoon.io.result_json): joint states that say what each joint is, the steps
the user asks for, a writer linear in the joints, and PONTOON's rules writing real rotations
(issue 14 "joint states", issue 12 findings 7 and 8)."""
import json
from pathlib import Path

import numpy as np
import pytest

from pontoon.io.inputs import load_case, read_fortran
from pontoon.io.result_json import to_dict, to_json
from pontoon.model.results import State
from pontoon.model.states import JOINT_STATES, joint_state_labels
from pontoon.solver import solve

ROOT = Path(__file__).resolve().parents[1]
CASES = ROOT / "golden" / "reference" / "cases"
T1 = ROOT / "legacy" / "cases" / "table1"
#: Table 1's locking angle from the T1PARAM geometry: 2 (D1 - D2) / H (legacy/cases/table1)
T1_LOCK = 2 * (0.0061765 - 0.005) / 0.2


def _mixed():
    structure, opts = load_case(CASES / "mixed_rigid_modules.toml")
    return structure, solve(structure, opts["formulation"])


def test_rigid_elastic_and_hinged_joints_are_named_for_what_they_are():
    """The mixed case has a rigid joint 3, an elastic joint 6 (k = 40) and a hinge at joint 8
    (its [[joints]] entries); before, all three said 'pin' while the rigid and elastic ones
    carried a moment."""
    structure, result = _mixed()
    joints = to_dict(result)["joints"]
    by = {j["index"]: j for j in joints}
    assert by[1]["state"] == by[10]["state"] == "free end"
    assert (by[3]["connection"], by[3]["state"]) == ("rigid", "rigid")
    assert (by[6]["connection"], by[6]["state"]) == ("elastic", "elastic")
    assert (by[8]["connection"], by[8]["state"]) == ("hinged", "hinged")
    assert abs(by[3]["moment"]) > 1e-3 and abs(by[6]["moment"]) > 1e-3
    # an elastic joint's moment is k times its relative rotation (docs/results.md)
    assert by[6]["moment"] == pytest.approx(40.0 * by[6]["relative_rotation"], rel=1e-9)
    assert abs(by[8]["moment"]) <= 1e-9 * max(abs(j["moment"]) for j in joints)
    assert {j["state"] for j in joints} <= set(JOINT_STATES)


def test_locked_joints_sit_at_their_stop_with_the_sign_of_their_state():
    structure, result = _mixed()
    for j in to_dict(result)["joints"]:
        if j["state"] in ("locked +", "held +"):
            assert j["relative_rotation"] == pytest.approx(T1_LOCK, rel=1e-12)
        elif j["state"] in ("locked -", "held -"):
            assert j["relative_rotation"] == pytest.approx(-T1_LOCK, rel=1e-12)
        elif j["state"] == "open":
            assert abs(j["relative_rotation"]) < T1_LOCK * (1 + 1e-12)
        if j["state"] == "locked +":
            assert j["moment"] >= 0
        if j["state"] == "locked -":
            assert j["moment"] <= 0


def test_the_last_joint_of_a_symmetric_half_is_the_axis():
    structure, opts = load_case(CASES / "half_hinged_rigid_rigid_modules.toml")
    joints = to_dict(solve(structure, opts["formulation"]))["joints"]
    assert joints[0]["state"] == "free end"
    assert (joints[-1]["connection"], joints[-1]["state"]) == ("axis", "axis")


def test_labels_of_held_joints_and_of_every_connection():
    conn = np.array(["free end", "hinged", "elastic", "rigid", "hinged-rigid", "hinged-rigid",
                     "hinged-rigid", "hinged-rigid", "hinged-rigid", "axis"], dtype=object)
    states = np.array([0, 0, 0, 0, 0, 1, -1, 1, -1, 0])
    held = np.array([0, 0, 0, 0, 0, 0, 0, 1, 1, 0], bool)
    assert joint_state_labels(conn, states, held) == list(JOINT_STATES)


def test_report_keeps_pontoons_cond_words_and_says_so():
    from pontoon.io.report import report
    structure, result = _mixed()
    text = report(structure, result)
    assert "PONTOON'S PONT.OUT FORMAT AND WORDS" in text.splitlines()[3]
    import re
    rows = re.findall(r"^\s*(\d+)\s+-?\d+\.\d{6}\s+-?\d+\.\d{6}    (.+)$",
                      text.split("CYCLE LOADS;")[-1], flags=re.M)
    cond = {int(j): word for j, word in rows}
    assert len(cond) == structure.n + 1
    assert cond[1] == "pin" and cond[3] == "rigid" and cond[6] == "elastic" and cond[8] == "pin"


@pytest.mark.parametrize("steps", ["none", "events", "all"])
def test_the_user_chooses_the_steps(steps):
    _, result = _mixed()
    data = json.loads(to_json(result, steps=steps))
    assert data == to_dict(result, steps=steps)
    assert data["steps_written"] == steps
    if steps == "none":
        assert data["steps"] == []
        return
    assert len(data["steps"]) == len(result.steps)
    assert [s["load_factor"] for s in data["steps"]][-1] == 1.0
    assert data["steps"][-1]["states"] == [j["state"] for j in data["joints"]]
    extra = {"displacement", "relative_rotation", "moment"}
    assert (extra <= set(data["steps"][0])) == (steps == "all")
    if steps == "all":
        assert data["steps"][-1]["displacement"] == [j["displacement"] for j in data["joints"]]


def test_writer_labels_each_step_once(monkeypatch):
    """Finding 7: the old writer called ``labels()`` (and ``rotation``) once per joint, so its cost
    grew as joints^2.  Now each state is labelled once: 1 + steps calls, whatever the size."""
    _, result = _mixed()
    calls = []
    original = State.labels
    monkeypatch.setattr(State, "labels", lambda self: calls.append(1) or original(self))
    to_json(result, steps="events")
    assert len(calls) == 1 + len(result.steps)
    calls.clear()
    to_json(result, steps="none")
    assert len(calls) == 1


def _table1_pontoon_rules():
    st = read_fortran(T1 / "T1PARAM", T1 / "T1LOAD", 9, "hinged-rigid", None, 1e4)
    return st, solve(st, "beams", "derived", rules="pontoon")


def test_pontoon_rules_write_the_rotations_of_locked_joints():
    """Finding 8: with ``--rules pontoon`` every slope and relative rotation was written as 0.
    PONTOON's rules act on the chord rotation T(I) (appendix G line 176): written as
    ``chord_rotation``, it is at the stop, +-2 (D1 - D2)/H = +-0.011765 rad, in the step where a
    joint locks (it goes on accumulating while locked: QUIRK 12).  The end-slope difference
    ``relative_rotation`` is nonzero, equals slope_left - slope_right, and stays as it was while
    the joint is locked (a built-in joint does not rotate further)."""
    _, result = _table1_pontoon_rules()
    locks = 0
    for k, step in enumerate(result.steps[:-1]):       # the last step's change is QUIRK 4
        before = result.steps[k - 1].states if k else np.zeros_like(step.states)
        for j in np.flatnonzero((step.states != 0) & (before == 0)):
            assert step.chord_rotation[j] == pytest.approx(step.states[j] * T1_LOCK, rel=1e-9)
            locks += 1
        for j in np.flatnonzero((step.states != 0) & (before != 0)):
            assert step.relative_rotation[j] == result.steps[k - 1].relative_rotation[j]
    assert locks >= 8
    data = to_dict(result)
    for j in data["joints"][1:-1]:
        assert j["relative_rotation"] == pytest.approx(j["slope_left"] - j["slope_right"],
                                                       abs=1e-15)
        assert abs(j["relative_rotation"]) > 1e-4 and abs(j["chord_rotation"]) > 1e-4
    assert any("chord_rotation" in note for note in data["notes"])


def test_pontoon_rules_write_the_slopes_of_the_first_step():
    """Finding 8's cause: with PONTOON's rules (joint moments on locked joints only) the beam
    formulation zeroed the rows it also reads the end slopes from, so every pinned end had slope 0.
    Before the first event all joints are pinned and there are no joint moments, so the first
    step is the physical path's first linear response scaled to its load factor."""
    st, result = _table1_pontoon_rules()
    physical = solve(st, "beams", "derived")
    a, b = result.steps[0], physical.steps[0]
    expected = b.slope * (a.load_factor / b.load_factor)
    np.testing.assert_allclose(a.slope, expected, rtol=0, atol=1e-9 * np.abs(expected).max())
    free = a.states == 0
    assert np.abs(a.slope[1:-1, 0] - a.slope[1:-1, 1])[free[1:-1]].max() > 1e-4


def test_a_steps_choice_that_is_not_one_of_none_events_all_is_refused():
    """The writers' ``steps`` (pontoon solve --steps: none, events, all) for a chain and a mat;
    a mat's result writes no step for 'none' and every step otherwise."""
    from pontoon.io import mat_json
    from pontoon.model import Module
    from pontoon.model.mat import Mat, MatConnection
    from pontoon.model.mat_loads import MatLoads
    _, result = _mixed()
    with pytest.raises(ValueError, match=r"^steps = 'some': must be one of \('none', 'events', 'all'\)$"):
        to_dict(result, steps="some")
    mat = Mat.grid(1, 2, Module(0.6, 0.28, 0.2, 0.03), MatConnection("hinged"),
                   loads=MatLoads(2, force=[9.81, 0.0]))
    mres = solve(mat)
    with pytest.raises(ValueError, match=r"^steps = 'some': must be one of \('none', 'events', 'all'\)$"):
        mat_json.to_dict(mres, steps="some")
    assert mat_json.to_dict(mres, steps="none")["steps"] == []
    assert len(mat_json.to_dict(mres, steps="all")["steps"]) == len(mres.steps) >= 1


def test_report_numbers_are_printed_as_gw_basic_prints_them():
    """pontoon.io.report._num (GW-BASIC PRINT, as Appendix H's tables show numbers): a leading
    space for a value >= 0, a minus sign otherwise, no 0 before the decimal point, no '.0' on
    whole numbers, an exponent where 16 digits do not reach."""
    from pontoon.io.report import _num
    assert [_num(x) for x in (0.25, -0.25, 3.0, -3.5, 0.0, 12.125, -0.0625)] == [
        " .25", "-.25", " 3", "-3.5", " 0", " 12.125", "-.0625"]
    assert _num(1e20) == " 1e+20" and _num(-2.5e-7) == "-2.5e-07"
