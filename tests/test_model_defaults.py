"""The model's constructors called without their optional arguments take the defaults that
docs/user-guide.md's tables state ([water], [module], [structure], [[connection]]), read from
the guide by tests/test_defaults.py's ``_guide_defaults``; Loads' omitted vectors are zero."""
from __future__ import annotations

import numpy as np

from pontoon.model import Connection, Kind, Loads, Module, Structure, Water
from test_defaults import _guide_defaults


def test_water_defaults_to_the_guide_s_density_and_gravity():
    w = _guide_defaults("water")
    assert (Water().density, Water().g) == (float(w["density"]), float(w["g"])) == (1000.0, 9.81)
    assert Water().weight_density == 1000.0 * 9.81
    assert Water(1025.0).g == 9.81 and Water(g=1.0).density == 1000.0


def test_a_module_has_no_mass_and_no_ei_unless_given():
    m = _guide_defaults("module")
    assert (m["mass"], m["EI"]) == ("none", "none")
    module = Module(0.6, 0.28, 0.2, 0.03)
    assert (module.mass, module.EI) == (None, None)


def test_a_connection_is_a_hinge_without_stiffness_or_stops_unless_given():
    assert _guide_defaults("connection")["kind"] == '`"hinged"`'
    c = Connection()
    assert (c.kind, c.stiffness, c.lock_positive, c.lock_negative) == (Kind.HINGED, None, None,
                                                                      None)
    assert Connection.hinged_rigid(0.02).lock_negative == 0.02     # lock_negative: lock_positive


def test_a_structure_is_whole_in_the_default_water_without_gaps_by_default():
    st = _guide_defaults("structure")
    m = Module(0.6, 0.28, 0.2, 0.03)
    s = Structure([m, m], [Connection("hinged")], Loads(2))
    assert s.water == Water(1000.0, 9.81)
    assert (s.gap, s.symmetric_half) == (float(st["gap"]), st["symmetric_half"] == "true") \
        == (0.0, False)


def test_loads_left_out_are_zero_of_the_right_length():
    ld = Loads(3, centre_forces=[1.0, 2.0, 3.0])
    for name, size in (("joint_forces", 4), ("joint_moments", 4), ("centre_moments", 3),
                       ("uniform", 3)):
        v = getattr(ld, name)
        assert v.shape == (size,) and not v.any() and v.dtype == float
    assert ld.total_force(np.full(3, 0.6)) == 6.0
