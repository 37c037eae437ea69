"""PONT.DAT's constant items and structure types (appendix G lines 6-22; PONTOON lines 14-15:
T1 = ABS(VAL), T2 = -ABS(VAL); PONTINPUT1 line 80: M9 = 1 writes one P for every member):
M2 = 1 / M3 = 1 (one I, one K for all members), M9 = 1 (one P), T1 != T2 (the positive and the
negative lock), M0 = 3 (continuous: rigid joints) and M0 = 1 (a symmetric half: the axis
joint's force becomes half a centre load).

The degenerate data this replaces: test_pont_dat_items.py reads per-member lists with
T1 = T2 = .01 and M0 = 2, so the two locks could be swapped, the constants' branches and the
half's axis rule shifted, without a test noticing.  Expected values are the file's numbers,
placed by hand."""
from __future__ import annotations

import numpy as np
import pytest

from pontoon.io.pont_dat import read_pont_dat
from pontoon.model import Kind

N = 5                                        # joints; 4 members
F = [-1.0, -2.0, -3.0, -4.0, -5.0]           # F(1..5)
M = [0.5, 0.75, 1.0, 1.25, 1.5]              # M(1..5)


def _dat(m0: str = " 2", t1: str = " .02", t2: str = " -.03", codes: str = " 1 1 1 1 0") -> str:
    lines = [m0, f" {N}", " 2000", " 1", " 3.5", " 1", " 250", t1, t2, " 1.5", codes,
             "; Load-Codes: Distributed; joint-Moment-& Forces", " 40",
             *[f" {x}" for x in F], *[f" {x}" for x in M]]
    return "\n".join(lines) + "\n"


def test_constant_i_k_and_p_apply_to_every_member():
    st = read_pont_dat(_dat())
    assert [m.EI for m in st.modules] == [2000 * 3.5] * 4          # E x I, one I for all
    assert [m.breadth for m in st.modules] == [250.0] * 4          # K, one for all
    assert [m.length for m in st.modules] == [1.5] * 4
    np.testing.assert_array_equal(st.loads.uniform, [40.0] * 4)    # M9 = 1: one P
    np.testing.assert_array_equal(st.loads.joint_forces, F)
    np.testing.assert_array_equal(st.loads.joint_moments, M)


def test_t1_is_the_positive_lock_and_t2_the_negative_whatever_their_signs():
    c = read_pont_dat(_dat()).connections
    assert len(c) == 3 and all(x.kind == Kind.HINGED_RIGID for x in c)
    assert {(x.lock_positive, x.lock_negative) for x in c} == {(0.02, 0.03)}
    c = read_pont_dat(_dat(t1=" -.04", t2=" .01")).connections[1]
    assert (c.lock_positive, c.lock_negative) == (0.04, 0.01)


def test_a_continuous_structure_has_rigid_joints_and_needs_no_lock():
    st = read_pont_dat(_dat(m0=" 3", t1=" 0", t2=" 0"))
    assert [x.kind for x in st.connections] == [Kind.RIGID] * 3 and not st.symmetric_half


def test_a_symmetric_half_turns_the_axis_joint_force_into_half_a_centre_load():
    st = read_pont_dat(_dat(m0=" 1"))
    assert st.symmetric_half
    # the axis joint N = 5: F(5) = -5 is half the centre load of the whole (centre -10 on the
    # last member), its force and moment leave the joint lists; the other joints keep theirs
    np.testing.assert_array_equal(st.loads.centre_forces, [0.0, 0.0, 0.0, -10.0])
    np.testing.assert_array_equal(st.loads.joint_forces, F[:-1] + [0.0])
    np.testing.assert_array_equal(st.loads.joint_moments, M[:-1] + [0.0])


@pytest.mark.parametrize("which", ["t1", "t2"])
def test_a_zero_lock_is_refused_naming_t1_or_t2(which):
    from pontoon.errors import ValidationError
    with pytest.raises(ValidationError) as err:
        read_pont_dat(_dat(**{which: " 0"}))
    line = 8 if which == "t1" else 9
    assert str(err.value) == (f"PONT.DAT line {line} ({which.upper()}) = 0.0: lock angle must be "
                              "positive")
