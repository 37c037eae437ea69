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


def test_the_ratio_rule_names_the_worst_module_and_its_ratio_and_admits_the_bound_itself():
    """_check_stiffness_ratio with modules of different L, K and EI (the tests above use three
    identical Table 1 modules: always module 1, a ratio nobody read).  Ratios by hand, with
    lengths that are exact in binary (L^4 exact): 4e8 / (4 * 0.5^4) = 1.6e9 for module 2;
    module 3 sits exactly on the bound, which is admitted (<=)."""
    from pontoon.formulations.beams import _check_stiffness_ratio
    L = np.array([0.75, 0.5, 0.5])
    K = np.array([3.0, 4.0, 4.0])
    on_bound = STIFFNESS_RATIO_MAX * 4.0 * 0.0625           # EI / (K L^4) = 1e9 exactly
    _check_stiffness_ratio(np.array([1e3, on_bound, on_bound]), K, L)      # no error
    with pytest.raises(SingularSystemError) as err:
        _check_stiffness_ratio(np.array([1e3, 4e8, on_bound]), K, L)
    assert "module 2 has EI / (K L^4) = 1.6e+09 > 1e+09" in str(err.value)


def test_a_beam_structure_is_refused_at_its_stiffest_module():
    """BeamModules checks each module with its own K = rho g b and L: the middle module, shorter
    and narrower, is the one beyond the bound (by hand: EI / (1000 * 9.81 * 0.2 * 0.4^4))."""
    from pontoon.formulations.beams import BeamModules
    ok = Module(0.6, 0.28, 0.2, 0.03, EI=1e3)
    k2 = 1000 * 9.81 * 0.2
    stiff = Module(0.4, 0.2, 0.2, 0.03, EI=2 * STIFFNESS_RATIO_MAX * k2 * 0.4 ** 4)
    s = Structure([ok, stiff, ok], [Connection.hinged()] * 2, Loads(3), Water(1000, 9.81))
    with pytest.raises(SingularSystemError, match=r"module 2 has EI / \(K L\^4\) = 2e\+09 > 1e\+09"):
        BeamModules(s)
