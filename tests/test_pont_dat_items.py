"""PONT.DAT's per-joint and per-member items (appendix G lines 6-22; PONTINPUT1, appendix F lines
92-107, writes them): I(i), K(i) when M2 or M3 is not 1, P(i) when M10 = 1, F(i) when M7 = 1 and
M(i) when M8 = 1.  Each value is read into its place, and an error names the item as the
program calls it, with its line.  The expected lines are counted by hand from the layout below
(the fresh mutation sample of seed 8117 found ``M({i + 1})`` -> ``M({i - 1})`` unnoticed).
"""
from __future__ import annotations

import numpy as np
import pytest

from pontoon.io.pont_dat import read_pont_dat
from pontoon.errors import ValidationError

N = 9                                          # joints; 8 members
I = [1.0 + i for i in range(N - 1)]            # I(1..8)
K = [1000.0 * (i + 1) for i in range(N - 1)]   # K(1..8)
P = [10.0 * (i + 1) for i in range(N - 1)]     # P(1..8)
F = [-(i + 1) * 0.5 for i in range(N)]         # F(1..9)
M = [0.25 * (i + 1) for i in range(N)]         # M(1..9)

# item -> its line (1-based), counted by hand
LINE = {"M0": 1, "N": 2, "E": 3, "M2": 4, **{f"I({i + 1})": 5 + i for i in range(8)},
        "M3": 13, **{f"K({i + 1})": 14 + i for i in range(8)}, "T1": 22, "T2": 23, "L": 24,
        "codes": 25, "comment": 26, **{f"P({i + 1})": 27 + i for i in range(8)},
        **{f"F({i + 1})": 35 + i for i in range(9)}, **{f"M({i + 1})": 44 + i for i in range(9)}}


def _dat(**replace: str) -> str:
    """The file with every per-item value given; ``replace`` maps an item to its line's text."""
    lines = [" 2", f" {N}", " 21000000000", " 0", *[f" {x}" for x in I], " 0",
             *[f" {x}" for x in K], " .01", " .01", " 12", " 1 1 1 0 1",
             "; Load-Codes: Distributed; joint-Moment-& Forces",
             *[f" {x}" for x in P], *[f" {x}" for x in F], *[f" {x}" for x in M]]
    assert len(lines) == 52
    for item, text in replace.items():
        lines[LINE[item] - 1] = text
    return "\n".join(lines) + "\n"


def test_each_per_joint_and_per_member_value_is_read_into_its_place():
    st = read_pont_dat(_dat())
    assert [m.EI for m in st.modules] == pytest.approx([21e9 * x for x in I], rel=1e-15)
    assert [m.length for m in st.modules] == [12.0] * 8
    # K enters as rho g b with rho g = 1 (read_pont_dat's docstring): the breadth is K(i)
    assert [m.breadth for m in st.modules] == K
    assert np.array_equal(st.loads.joint_forces, F)
    assert np.array_equal(st.loads.joint_moments, M)
    assert np.array_equal(st.loads.uniform, P)
    assert not st.symmetric_half


@pytest.mark.parametrize("item", ["I(2)", "I(8)", "K(1)", "K(5)", "P(3)", "P(8)", "F(1)",
                                  "F(4)", "F(9)", "M(1)", "M(2)", "M(9)"])
def test_a_value_that_is_no_number_is_named_by_its_item_and_line(item):
    with pytest.raises(ValidationError) as err:
        read_pont_dat(_dat(**{item: " abc"}))
    assert str(err.value) == f"PONT.DAT line {LINE[item]} ({item}) = ' abc': must start with a number"


@pytest.mark.parametrize("i", [1, 6])
def test_a_zero_foundation_modulus_names_its_member(i):
    with pytest.raises(ValidationError) as err:
        read_pont_dat(_dat(**{f"K({i})": " 0"}))
    assert str(err.value) == (f"PONT.DAT line {LINE[f'K({i})']} (K({i})) = 0.0: foundation "
                              "modulus must be positive")


def test_a_zero_moment_of_inertia_names_e_and_its_member():
    with pytest.raises(ValidationError) as err:
        read_pont_dat(_dat(**{"I(3)": " 0"}))
    assert str(err.value).startswith(f"PONT.DAT lines 3, {LINE['I(3)']} (E, I(3)) = 0.0: E*I must "
                                     "be positive, between 1e-30 and 1e+30")


@pytest.mark.parametrize("item,text", [("M0", " 2.5"), ("M2", " 0.5"), ("M3", " 1.5")])
def test_a_code_that_is_not_whole_is_refused_not_truncated(item, text):
    """M0 (the structure type), M2 and M3 (constant I, constant K) are whole numbers: 2.5 is
    refused, not read as 2 (seed 8117's survivor pont_dat.py:71, the raise deleted)."""
    with pytest.raises(ValidationError) as err:
        read_pont_dat(_dat(**{item: text}))
    assert str(err.value) == (f"PONT.DAT line {LINE[item]} ({item}) = {float(text)}: must be a "
                              "whole number")


def test_blank_lines_between_items_are_skipped_and_the_lines_still_counted():
    """GW-BASIC's INPUT# skips empty lines: two blank lines before T1 change nothing read, and an
    error on L (line 24 of the file without them) names line 26."""
    plain = read_pont_dat(_dat())
    lines = _dat().split("\n")
    spaced = "\n".join(lines[:21] + ["", "   "] + lines[21:])
    st = read_pont_dat(spaced)
    assert st.modules == plain.modules and st.connections == plain.connections
    assert np.array_equal(st.loads.joint_forces, F) and np.array_equal(st.loads.uniform, P)
    bad = "\n".join(lines[:21] + ["", "   "] + lines[21:23] + [" x"] + lines[24:])
    with pytest.raises(ValidationError) as err:
        read_pont_dat(bad)
    assert str(err.value) == "PONT.DAT line 26 (L) = ' x': must start with a number"


def test_a_member_length_whose_stand_in_gm_vanishes_is_refused_naming_l():
    """The beam formulation's stand-in module (draft = height = 1) has GM_L = 1/2 + L^2/12 - 1/2;
    by hand, L^2/12 is lost beside 1/2 (half an ulp of 1/2 is 2**-54 = 5.6e-17) for L below
    sqrt(12 * 2**-54) = 2.6e-8.  The refusal names L on its line, never the model's
    ``module.height``, which PONT.DAT does not have."""
    with pytest.raises(ValidationError) as err:
        read_pont_dat(_dat(L=" 1e-8"))
    assert str(err.value) == ("PONT.DAT line 24 (L) = 1e-08: member length is too small: L^2/12 "
                              "vanishes beside 1/2 (the stand-in module's metacentric height GM_L)")
    assert [m.length for m in read_pont_dat(_dat(L=" 1e-7")).modules] == [1e-7] * 8


def test_an_axis_load_whose_double_exceeds_the_limit_is_refused_on_a_half_structure():
    """M0 = 1 (a symmetric half): the axis joint carries half the centre load, so the whole centre
    load is 2 F(N), held to the input limit 1e30 (pontoon/model/limits.py): F(9) = 5e29 gives
    exactly 1e30 and is accepted, 6e29 is refused naming F(9) on line 43."""
    st = read_pont_dat(_dat(M0=" 1", **{"F(9)": " 5e29"}))
    assert st.symmetric_half and st.loads.centre_forces[-1] == 1e30
    with pytest.raises(ValidationError) as err:
        read_pont_dat(_dat(M0=" 1", **{"F(9)": " 6e29"}))
    assert str(err.value) == ("PONT.DAT line 43 (F(9)) = 6e+29: twice this axis load (the whole "
                              "centre load) must not exceed 1e+30")
