"""A beam system too stiff for double precision is reported as singular, never returned as numbers."""
from __future__ import annotations

import numpy as np
import pytest

from pontoon import Connection, Loads, Module, SingularSystemError, Structure, Water, solve
from pontoon.formulations.beams import STIFFNESS_RATIO_MAX

K = 1000 * 9.81 * 0.28   # Table 1: rho g b
L = 0.6


def _three_rigid(ratio: float) -> Structure:
    m = Module(L, 0.28, 0.2, 0.03, EI=ratio * K * L ** 4)
    return Structure([m] * 3, [Connection.rigid()] * 2, Loads(3, centre_forces=[0, 10.0, 0]),
                     Water(1000, 9.81))


@pytest.mark.parametrize("ratio", [1e6, 0.99 * STIFFNESS_RATIO_MAX])
def test_stiff_but_solvable_beams_settle_as_a_rigid_raft(ratio):
    # three rigidly joined, nearly rigid modules: the raft settles by F / (K * 3L) on average
    y = solve(_three_rigid(ratio), "beams", "derived").final.displacement
    assert abs(y.mean() / (10.0 / (3 * K * L)) - 1) < 1e-5


@pytest.mark.parametrize("ratio", [1e11, 2.8e13])
def test_beams_beyond_the_ratio_are_reported_singular(ratio):
    with pytest.raises(SingularSystemError, match=r"module 1 has EI / \(K L\^4\).*rigid-modules"):
        solve(_three_rigid(ratio), "beams", "derived")


def test_the_rigid_modules_formulation_takes_the_same_structure():
    r = solve(_three_rigid(2.8e13), "rigid-modules")
    assert np.isclose(r.heave.mean(), 10.0 / (3 * K * L), rtol=1e-12)
