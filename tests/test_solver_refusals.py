"""pontoon.solver's own refusals in the Python API (the command line refuses the same options
before it calls them, so no mapped test reached these raises): each is a ValidationError naming
the field, the value and the rule, with the documented choices written out here (
solve's docstring: formulations 'rigid-modules' and 'beams', coefficients 'printed' and
'derived', paths 'auto', 'fast' and 'full'; PONTOON's rules for beams only; a mat solved with
rigid modules, the physical rules)."""
from __future__ import annotations

import numpy as np
import pytest

from pontoon.errors import ValidationError
from pontoon.model import Connection, Loads, Module, Structure
from pontoon.model.mat import Mat, MatConnection, MatLoads
from pontoon.solver import build, solve, solve_mat

CHAIN = Structure.uniform(Module(0.6, 0.28, 0.2, 0.03, EI=50.0), 4, Connection.hinged_rigid(0.01),
                          Loads(4, centre_forces=[50.0, 0, 0, 20.0]))
MAT = Mat.grid(2, 2, Module(2.0, 1.5, 0.6, 0.3), MatConnection("hinged"), MatConnection("hinged"),
               loads=MatLoads(4, force=np.full(4, 100.0)))


def _refused(call, field, value, text):
    with pytest.raises(ValidationError) as err:
        call()
    assert (err.value.field, err.value.value) == (field, value)
    assert str(err.value) == text


def test_build_refuses_an_unknown_formulation_and_coefficients():
    _refused(lambda: build(CHAIN, "plates"), "formulation", "plates",
             "formulation = 'plates': must be one of ('rigid-modules', 'beams')")
    _refused(lambda: build(CHAIN, "beams", "exact"), "coefficients", "exact",
             "coefficients = 'exact': must be one of ('printed', 'derived')")


def test_solve_refuses_an_unknown_path_and_rules():
    _refused(lambda: solve(CHAIN, path="quick"), "path", "quick",
             "path = 'quick': must be one of ('auto', 'fast', 'full')")
    _refused(lambda: solve(CHAIN, "rigid-modules", rules="pontoon"), "rules", "pontoon",
             "rules = 'pontoon': 'pontoon' applies to the beam formulation only")
    _refused(lambda: solve(CHAIN, "beams", rules="thesis"), "rules", "thesis",
             "rules = 'thesis': must be 'physical' or 'pontoon'")


def test_solve_mat_refuses_beams_pontoon_rules_and_an_unknown_path():
    _refused(lambda: solve_mat(MAT, "beams"), "formulation", "beams",
             "formulation = 'beams': a mat is solved with 'rigid-modules' (the beam formulation is for chains)")
    _refused(lambda: solve_mat(MAT, rules="pontoon"), "rules", "pontoon",
             "rules = 'pontoon': a mat follows the 'physical' rules only")
    _refused(lambda: solve_mat(MAT, path="quick"), "path", "quick",
             "path = 'quick': must be one of ('auto', 'fast', 'full')")
    # through solve as well: a Mat goes to solve_mat after the path is checked
    _refused(lambda: solve(MAT, "beams"), "formulation", "beams",
             "formulation = 'beams': a mat is solved with 'rigid-modules' (the beam formulation is for chains)")


def test_the_beam_formulation_refuses_unknown_coefficients_itself():
    from pontoon.formulations.beams import BeamModules
    _refused(lambda: BeamModules(CHAIN, "exact"), "coefficients", "exact",
             "coefficients = 'exact': must be 'printed' or 'derived'")
