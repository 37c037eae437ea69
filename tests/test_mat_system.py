"""RigidMat.system (the saddle-point LinearSystem of pontoon.formulations.system, for the fast
path) equals the Schur-complement increment the full path uses, and says 'singular' where a
locked loop makes the saddle-point matrix singular (the Schur solve still answers)."""
import numpy as np
import pytest
from hypothesis import given, settings

from pontoon.errors import SingularSystemError
from pontoon.formulations.rigid_mat import RigidMat
from pontoon.model import Module, Water
from pontoon.model.mat import Mat, MatConnection
from pontoon.model.mat_loads import MatLoads
from pontoon.model.states import LOCKED
from mat_cases import mats


@settings(max_examples=10)
@given(mat=mats(kinds=("hinged", "elastic", "hinged-rigid"), rows=(1, 4), columns=(1, 4)))
def test_system_increment_equals_schur_increment(mat):
    model = RigidMat(mat)
    mode, comp = model.slots.modes(np.zeros(model.slots.size, int))
    mode = mode.copy()
    mode[::3] = LOCKED           # bendings and twists locked here and there, no closed loop
    mode[mat.edges.direction.repeat(2) == 1] = np.minimum(mode[mat.edges.direction.repeat(2) == 1], 1)
    a = model.increment(mode, comp)
    b = model.system(mode, comp).increment()
    w = np.abs(a.vector[:3 * mat.n]).max()          # heave and rotation scale
    force = np.abs(model.f).max() * max(mat.length.max(), mat.breadth.max())
    for x, y, floor in ((a.phi, b.phi, w), (a.mu, b.mu, force), (a.vector, b.vector, w)):
        scale = max(np.abs(x).max(initial=0), floor)
        assert np.abs(x - y).max(initial=0) <= 1e-10 * scale


def test_system_of_a_locked_loop_is_singular_but_the_increment_answers():
    m = Mat.grid(2, 2, Module(2.0, 1.0, 0.5, 0.2), MatConnection("rigid"), MatConnection("rigid"),
                 loads=MatLoads(4, force=[10.0, 0, 0, 0]), water=Water(1000, 1))
    model = RigidMat(m)
    mode, comp = model.slots.modes(np.zeros(model.slots.size, int))
    with pytest.raises(SingularSystemError):
        model.system(mode, comp).increment()
    inc = model.increment(mode, comp)
    assert np.all(np.isfinite(inc.vector)) and np.abs(inc.phi).max() < 1e-15
