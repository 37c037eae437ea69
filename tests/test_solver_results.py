"""What pontoon.solver.solve's docstring and docs/user-guide.md say a Result holds beside the
numbers: a chain without a hinged-rigid joint is a single banded solve (no event, one step at
load factor 1); rigid modules have no element coefficients ('n/a', and a note saying so); beams
report the coefficients used; the three paths give the same events and end state."""
from __future__ import annotations

import numpy as np
import pytest

from pontoon.model import Connection, Loads, Module, Structure
from pontoon.solver import solve

M = Module(0.6, 0.28, 0.2, 0.03, EI=50.0)
LOADS = Loads(6, centre_forces=[0, 0, 30.0, 0, 0, 10.0])


@pytest.mark.parametrize("formulation", ["rigid-modules", "beams"])
def test_a_chain_without_a_hinged_rigid_joint_is_one_solve(formulation):
    s = Structure.uniform(M, 6, Connection.elastic(5.0), LOADS)
    for path in ("auto", "fast", "full"):
        r = solve(s, formulation, path=path)
        assert (r.solves, r.events, len(r.steps), r.final.load_factor) == (1, [], 1, 1.0)


def test_rigid_modules_have_no_element_coefficients_and_beams_say_which():
    s = Structure.uniform(M, 6, Connection.hinged_rigid(0.002), LOADS)
    rigid = solve(s, "rigid-modules")
    assert rigid.coefficients == "n/a" and rigid.formulation == "rigid-modules"
    assert "rigid modules: the element coefficients do not apply" in rigid.notes
    assert rigid.heave.shape == rigid.pitch.shape == (6,)
    beams = solve(s, "beams")
    assert (beams.coefficients, beams.formulation) == ("derived", "beams")
    assert beams.heave is None and beams.pitch is None
    assert not any("coefficients" in n for n in beams.notes)
    assert solve(s, "beams", coefficients="printed").coefficients == "printed"


@pytest.mark.parametrize("formulation", ["rigid-modules", "beams"])
def test_the_three_paths_give_the_same_events_and_end_state(formulation):
    s = Structure.uniform(M, 6, Connection.hinged_rigid(0.002), LOADS)
    full = solve(s, formulation, path="full")
    assert len(full.events) >= 4
    for path in ("auto", "fast"):
        r = solve(s, formulation, path=path)
        assert [(e.joint, e.change) for e in r.events] == [(e.joint, e.change) for e in full.events]
        assert np.allclose([e.load_factor for e in r.events],
                           [e.load_factor for e in full.events], rtol=1e-12, atol=0)
        assert np.allclose(r.final.displacement, full.final.displacement, rtol=1e-10, atol=1e-16)
        assert r.final.states.tolist() == full.final.states.tolist()
