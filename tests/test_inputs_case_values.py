"""Values the readers carry from an input file into the Structure, with data that tells the
lines apart (docs: golden/reference/case-format.toml; the Fortran files of appendix A).

The degenerate data this replaces: every [[joints]] test used one joint or refused it, every
hinged-rigid case had lock_negative == lock_positive, and the Fortran LOADS files of
legacy/cases/ have zero moments and one force, so the force/moment interleave and the joint
placement could be shifted without a test noticing.  Each expected value is the file's own
number (times G for the Fortran loads), placed by hand."""
from __future__ import annotations

from pathlib import Path

import numpy as np

from pontoon.io.inputs import load_case, read_fortran
from pontoon.model import Kind

CASE = """[module]
length = 0.6
breadth = 0.28
height = 0.2
draft = 0.03
mass = 5.04
[structure]
modules = 5
[connection]
kind = "hinged"
{joints}
[loads]
joint_forces = [1.0, 2.0, 3.0, 4.0, 5.0, 6.0]
centre_forces = {{ 2 = 3.5, 5 = -1.25 }}
centre_moments = {{ 4 = 0.5 }}
"""

JOINTS = """[[joints]]
index = 5
kind = "hinged-rigid"
lock_positive = 0.02
lock_negative = 0.03
[[joints]]
index = 3
kind = "rigid"
[[joints]]
index = 4
kind = "elastic"
stiffness = 7.0
"""


def read(tmp_path: Path, joints: str = JOINTS):
    p = tmp_path / "case.toml"
    p.write_text(CASE.format(joints=joints))
    return load_case(p)[0]


def test_each_joints_entry_sets_the_joint_its_index_names_and_the_rest_keep_connection(tmp_path):
    st = read(tmp_path)
    # connections[k] is joint k + 2 (joints 2..n are interior)
    assert [c.kind for c in st.connections] == [Kind.HINGED, Kind.RIGID, Kind.ELASTIC,
                                                Kind.HINGED_RIGID]
    assert st.connections[2].stiffness == 7.0
    assert (st.connections[3].lock_positive, st.connections[3].lock_negative) == (0.02, 0.03)


def test_lock_negative_defaults_to_lock_positive_only_when_left_out(tmp_path):
    st = read(tmp_path, '[[joints]]\nindex = 2\nkind = "hinged-rigid"\nlock_positive = 0.015\n')
    assert (st.connections[0].lock_positive, st.connections[0].lock_negative) == (0.015, 0.015)
    assert [c.kind for c in st.connections[1:]] == [Kind.HINGED] * 3


def test_loads_lists_cover_the_joints_and_tables_place_values_by_number(tmp_path):
    loads = read(tmp_path).loads
    np.testing.assert_array_equal(loads.joint_forces, [1.0, 2.0, 3.0, 4.0, 5.0, 6.0])  # n + 1
    np.testing.assert_array_equal(loads.centre_forces, [0.0, 3.5, 0.0, 0.0, -1.25])
    np.testing.assert_array_equal(loads.centre_moments, [0.0, 0.0, 0.0, 0.5, 0.0])


def test_fortran_loads_alternate_force_and_moment_per_pontoon_times_g(tmp_path):
    # appendix A: F(2i-1) the force at pontoon i's centre, F(2i) its moment, in kg, times G
    params = tmp_path / "PARAMS"
    params.write_text("0.6\n0.28\n0.2\n0.03\n0.05\n0.02\n0.01\n0.5\n9.5\n1000.\n")
    loads = tmp_path / "LOADS"
    loads.write_text("10.\n1.\n20.\n2.\n30.\n3.\n")
    st = read_fortran(params, loads, 3, "hinged-rigid")
    np.testing.assert_allclose(st.loads.centre_forces, [95.0, 190.0, 285.0], rtol=1e-15)
    np.testing.assert_allclose(st.loads.centre_moments, [9.5, 19.0, 28.5], rtol=1e-15)
    # EP = 2 (D1 - D2) / H = 2 x 0.03 / 0.5 = 0.12, both ways
    c = st.connections[0]
    assert abs(c.lock_positive - 0.12) < 1e-15 and c.lock_negative == c.lock_positive
    assert (st.water.g, st.gap) == (9.5, 0.01)
