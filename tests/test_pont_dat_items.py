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
