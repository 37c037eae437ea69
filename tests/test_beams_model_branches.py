"""pontoon.formulations.beams, printed and system on the branches the beam tests' first stage
did not execute (coverage of tests/test_pontoon_beams.py, test_pontoon_conditioning.py,
test_element_source.py, test_printed_subroutines_vs_listing.py, test_solver_refusals.py,
test_pontoon_rigid.py, test_mat_system.py): a module without EI, the element end codes of a
whole and a half structure, printed coefficients beyond PONTINPUT1's 300 nodes, a solution that
is not finite, and the note a beams solve gives for a gap it does not model
(docs/user-guide.md, [structure] gap)."""
from __future__ import annotations

import numpy as np
import pytest

from pontoon.errors import SingularSystemError, ValidationError
from pontoon.formulations.beams import BeamModules
from pontoon.model import Connection, Loads, Module, Structure
from pontoon.model.states import FREE, LOCKED
from pontoon.solver import solve

BEAM = Module(0.6, 0.28, 0.2, 0.03, EI=50.0)


def test_a_module_without_ei_is_named_by_the_beam_formulation():
    s = Structure([BEAM, Module(0.6, 0.28, 0.2, 0.03)], [Connection.rigid()], Loads(2))
    with pytest.raises(ValidationError) as info:
        BeamModules(s)
    assert str(info.value) == "structure.modules[2].EI = None: is required by the beam formulation"


def test_element_end_codes_are_built_in_where_the_joint_is_not_free():
    """section 4.1.8: element m's code is 2 (left end built in) + 1 (right end built in) by
    the modes of joints m and m + 1; a whole structure's ends are always pinned, a half's last
    joint (the axis) keeps its mode."""
    s = Structure.uniform(BEAM, 3, Connection.hinged_rigid(0.01), Loads(3))
    mode = np.array([LOCKED, LOCKED, FREE, LOCKED])
    assert BeamModules(s).element_ends(mode).tolist() == [0 + 1, 2 + 0, 0 + 0]
    assert BeamModules(s).element_ends(np.array([FREE, LOCKED, LOCKED, FREE])).tolist() \
        == [0 + 1, 2 + 1, 2 + 0]
    half = Structure.uniform(BEAM, 3, Connection.hinged_rigid(0.01), Loads(3),
                             symmetric_half=True)
    assert BeamModules(half).element_ends(mode).tolist() == [0 + 1, 2 + 0, 0 + 1]


def test_printed_coefficients_stop_at_pontinput1_s_300_nodes():
    """printed.PRINTED_MAX_NODES: PONTINPUT1's DIM AF(300) (appendix F line 2); 299 modules
    are 300 nodes, accepted; 300 modules are 301, refused."""
    ok = Structure.uniform(BEAM, 299, Connection.hinged(), Loads(299))
    assert BeamModules(ok, "printed").printed
    big = Structure.uniform(BEAM, 300, Connection.hinged(), Loads(300))
    with pytest.raises(ValidationError) as info:
        BeamModules(big, "printed")
    assert str(info.value) == ("coefficients = 'printed': applies to at most 300 nodes "
                               "(PONTOON's; the largest PONT.DAT PONTINPUT1 writes), this "
                               "structure has 301: use 'derived'")


def test_a_solution_that_is_not_finite_is_a_singular_system():
    s = Structure.uniform(BEAM, 3, Connection.hinged(), Loads(3, uniform=[1.0] * 3))
    model = BeamModules(s)
    system = model.system(np.zeros(4, int), np.zeros(4))
    assert system.size == 16 == len(system.rhs)      # 4 unknowns per joint
    with pytest.raises(SingularSystemError) as info:
        system.solve(np.full(16, np.nan))
    assert str(info.value) == "beam system is singular (non-finite solution)"


def test_a_beams_solve_notes_the_gap_it_does_not_model():
    gap = Structure.uniform(BEAM, 2, Connection.rigid(), Loads(2, uniform=[1.0, 1.0]), gap=0.05)
    assert "beams: the gap 0.05 between modules is not modelled" in solve(gap, "beams").notes
    none = Structure.uniform(BEAM, 2, Connection.rigid(), Loads(2, uniform=[1.0, 1.0]))
    assert not any("gap" in note for note in solve(none, "beams").notes)
    assert not any("gap" in note for note in solve(gap, "rigid-modules").notes)


def test_pontoon_s_rule_applies_a_joint_moment_only_where_the_end_is_built_in():
    """beams.py, PONTOON lines 111-112 (``moments_at_locked_only``, set by its rules): a joint
    moment acts only on an element end that is built in.  Moments 4 at joint 1 and -3 at joint
    2: with every joint pinned both are dropped (no response at all); with joint 1 locked only
    joint 2's is dropped (the physical response to joint 1's moment alone); with both locked
    the two rules agree."""
    def model(moments, rule):
        s = Structure.uniform(BEAM, 3, Connection.hinged_rigid(0.01),
                              Loads(3, joint_moments=moments))
        m = BeamModules(s)
        m.moments_at_locked_only = rule
        return m
    zero = np.zeros(4)
    both, first = [0.0, 4.0, -3.0, 0.0], [0.0, 4.0, 0.0, 0.0]
    pinned = np.array([FREE] * 4)
    assert np.abs(model(both, False).solve(pinned, zero, zero).y).max() > 1e-6
    rule = model(both, True).solve(pinned, zero, zero)
    assert np.abs(rule.y).max() == 0.0 and np.abs(rule.mu).max() == 0.0
    one = np.array([FREE, LOCKED, FREE, FREE])
    assert model(both, True).solve(one, zero, zero).y == pytest.approx(
        model(first, False).solve(one, zero, zero).y, rel=1e-12, abs=1e-18)
    assert np.abs(model(both, False).solve(one, zero, zero).y
                  - model(first, False).solve(one, zero, zero).y).max() > 1e-6
    two = np.array([FREE, LOCKED, LOCKED, FREE])
    assert model(both, True).solve(two, zero, zero).y == pytest.approx(
        model(both, False).solve(two, zero, zero).y, rel=1e-12, abs=1e-18)
