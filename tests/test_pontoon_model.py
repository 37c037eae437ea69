"""Validation of the clean solver's model: every error names the field, the value and the rule."""
import math

import numpy as np
import pytest

from pontoon.errors import ValidationError
from pontoon.model import Connection, Kind, Loads, Module, Structure, Water

TABLE1 = dict(length=0.6, breadth=0.28, height=0.2, draft=0.03, mass=5.04)


def test_table1_hydrostatics_eqs_3_3_to_3_5():
    h = Module(**TABLE1).hydrostatics(Water(1000.0, 9.81))
    assert h.foundation == pytest.approx(1000 * 9.81 * 0.28, rel=1e-15)
    assert h.heave == pytest.approx(1000 * 9.81 * 0.6 * 0.28, rel=1e-15)
    gm = 0.03 / 2 + 0.36 / (12 * 0.03) - 0.2 / 2          # eq 3.5
    assert h.gm == pytest.approx(gm, rel=1e-15)
    assert h.pitch == pytest.approx(1000 * 9.81 * 0.6 * 0.28 * 0.03 * gm, rel=1e-15)


@pytest.mark.parametrize("field,value,rule", [
    ("length", -1.0, "positive"), ("breadth", 0.0, "positive"), ("height", math.nan, "finite"),
    ("draft", 0.3, "must not exceed module.height"), ("EI", -5.0, "positive"),
    ("mass", "heavy", "real number"),
])
def test_module_errors_name_field_value_and_rule(field, value, rule):
    with pytest.raises(ValidationError) as err:
        Module(**{**TABLE1, field: value})
    assert err.value.field == f"module.{field}"
    assert repr(value) in str(err.value) and rule in str(err.value)


def test_mass_must_float_at_the_draft():
    with pytest.raises(ValidationError, match="module.mass = 6.0: must equal density"):
        Module(**{**TABLE1, "mass": 6.0}).hydrostatics(Water(1000, 9.81))


def test_negative_metacentric_height_is_rejected():
    # a short, tall module: GM_L = d/2 + L^2/(12 d) - D/2 < 0
    with pytest.raises(ValidationError, match="metacentric height"):
        Module(0.3, 1.0, 2.0, 1.0).hydrostatics(Water())


@pytest.mark.parametrize("kwargs,field", [
    (dict(kind="hinged-rigid", lock_positive=0.0, lock_negative=0.01), "connection.lock_positive"),
    (dict(kind="hinged-rigid", lock_positive=0.01, lock_negative=-0.01), "connection.lock_negative"),
    (dict(kind="hinged-rigid", lock_positive=0.01), "connection.lock_negative"),
    (dict(kind="elastic"), "connection.stiffness"),
    (dict(kind="elastic", stiffness=-1.0), "connection.stiffness"),
    (dict(kind="welded"), "connection.kind"),
])
def test_connection_errors(kwargs, field):
    with pytest.raises(ValidationError) as err:
        Connection(**kwargs)
    assert err.value.field == field


def test_loads_on_a_module_that_does_not_exist():
    with pytest.raises(ValidationError, match="loads.centre_forces"):
        Loads(3, centre_forces=[0, 0, 0, 1.0])
    with pytest.raises(ValidationError, match=r"loads.uniform\[2\] = nan"):
        Loads(3, uniform=[0, math.nan, 0])


def test_structure_counts_connections():
    m = Module(**TABLE1)
    with pytest.raises(ValidationError, match="structure.connections"):
        Structure([m] * 3, [Connection.hinged()], Loads(3))
    with pytest.raises(ValidationError, match="structure.gap"):
        Structure([m] * 2, [Connection.hinged()], Loads(2), gap=-0.1)


def test_mirrored_half_has_the_loads_of_the_whole():
    m = Module(**TABLE1)
    half = Structure.uniform(m, 3, Connection.hinged_rigid(0.01), Loads(3, centre_forces=[1, 0, 4],
                             uniform=[0, 2, 0]), symmetric_half=True)
    whole = half.mirrored()
    assert whole.n == 5 and whole.connections[0].kind == Kind.HINGED_RIGID
    np.testing.assert_array_equal(whole.loads.centre_forces, [1, 0, 4, 0, 1])
    np.testing.assert_array_equal(whole.loads.uniform, [0, 2, 0, 2, 0])


def test_the_mass_is_checked_within_a_tenth_of_a_percent_in_the_given_water():
    """Module.hydrostatics' mass rule (its docstring: mass = rho L b d within 0.1 %) in sea water
    of 1025 kg/m^3, not the default 1000: rho L b d = 1025 * 0.6 * 0.28 * 0.03 = 5.166 by hand;
    0.09 % off is accepted, 0.11 % off (either side) refused with the floating mass named.  (The
    test above is 19 % off, which any tolerance below that refuses.)"""
    sea = Water(1025.0, 9.81)
    floating = 1025 * 0.6 * 0.28 * 0.03
    for off in (1.0009, 0.9991):
        Module(**{**TABLE1, "mass": floating * off}).hydrostatics(sea)
    for off in (1.0011, 0.9989):
        with pytest.raises(ValidationError, match=r"must equal density\*length\*breadth\*draft = "
                                                  r"5\.166 \(the module floats"):
            Module(**{**TABLE1, "mass": floating * off}).hydrostatics(sea)


def test_the_unstable_module_is_told_its_metacentric_height():
    """GM_L = d/2 + L^2/(12 d) - D/2 = 0.5 + 0.09/12 - 1 = -0.4925 for L 0.3, d 1, D 2 (eq 3.5,
    by hand; L = 0.3, where L**2 and L*2 differ)."""
    with pytest.raises(ValidationError, match=r"^module.height = 2.0: gives a metacentric height "
                                              r"GM_L = -0.4925 that is not positive"):
        Module(0.3, 1.0, 2.0, 1.0).hydrostatics(Water())


def test_a_kind_is_parsed_whatever_its_case_spaces_and_underscores_and_refused_by_its_field():
    """Kind.parse: case, surrounding spaces and '_' for '-' do not matter; 'hinge' is 'hinged';
    a refusal names the field it was given (default connection.kind) and the four names."""
    assert Kind.parse(" Hinged_Rigid ") is Kind.HINGED_RIGID
    assert Kind.parse("HINGE") is Kind.HINGED and Kind.parse("Elastic") is Kind.ELASTIC
    assert Kind.parse("rigid") is Kind.RIGID
    four = r"\['elastic', 'hinged', 'hinged-rigid', 'rigid'\]$"
    with pytest.raises(ValidationError, match=r"^connection.kind = 'pinned': must be one of " + four):
        Kind.parse("pinned")
    with pytest.raises(ValidationError, match=r"^mat.row_connection.kind = 'rigid-hinged': must be "
                                              r"one of " + four):
        Kind.parse("rigid-hinged", "mat.row_connection.kind")
