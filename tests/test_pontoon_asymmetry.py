"""PONTOON (appendix G) is not mirror-symmetric: which lines make it so, and how much each does.

The whole 15-unit structure of section 4.1.10.2 (Appendix H's PONT.DAT as structure type 2 with
16 joints, ``pontoon.reproduction.sections.moving_load.whole_structure_pont_dat``) is run by the
legacy port with the load on unit u and on its mirror image 16 - u; each cause of
``legacy/quirks/PONTOON-asymmetry.md`` is removed in a subclass of the port
(``scripts/measure_pontoon_asymmetry.py``), never in ``legacy/pontoon.py``.

Golden values: the R per cycle printed by pcbasic running the transcribed PONTOON.BAS
(Appendix H's masks) on units 1 and 15, recorded with ``python
scripts/measure_pontoon_asymmetry.py --pcbasic`` (``legacy.oracle.run_basic('PONTOON', ...)``,
with and without legacy/cases/appendix_h/PCBASIC.INI). Every other figure is a property the
port must have (mirror symmetry to round-off once a cause is removed) or a lower bound of the
asymmetry measured by that script.
"""
from __future__ import annotations

import functools
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "scripts"))
sys.path.insert(0, str(ROOT))

import measure_pontoon_asymmetry as M  # noqa: E402

#: pcbasic 2.0.8, legacy/sources/PONTOON.BAS with Appendix H's masks, PCBASIC.INI (/D):
#: R(S) as printed in PONT.OUT, units 1 and 15 (the port with arithmetic='mbf-double' must
#: print the same)
PCBASIC_D = {
    1: [".1608290376865474", ".2660167385603784", ".4436644178361279", ".796915781761728", "1"],
    15: [".1608290376865474", ".2660167385603934", ".4354265248766669", ".7903754605397966", "1"],
}
#: the same without PCBASIC.INI (GW-BASIC's single-precision SQR; arithmetic='mbf')
PCBASIC_DEFAULT = {
    1: [".1608290064151988", ".2660365194221375", ".4435972113960576", ".7966932585715985", "1"],
    15: [".1608289880498759", ".2660216563993121", ".4354358174422591", ".7903763491881581", "1"],
}
#: pcbasic /D with causes 1-3 removed in the BASIC text (M.basic_source('-1-2-3'))
PCBASIC_D_MIRRORED = {
    1: [".1608290376865474", ".26484131219512", ".4297583385826057", ".7746973969241483", "1"],
    15: [".1608290376865474", ".2648413121951358", ".4297583385825912", ".774697396924114", "1"],
}

#: pcbasic /D with the three errors and their partners exact in the BASIC text
#: (M.basic_source('exact6')), units 7 and 9
PCBASIC_D_EXACT6 = {
    7: [".1177348023310835", ".1966938679865886", ".2295819989885779", ".4914662430029356",
        ".4914747952010903", ".8562599739295096", "1"],
    9: [".1177348023310835", ".1966938679865925", ".2295819989885881", ".4914662430029994",
        ".4914747952011863", ".8562599739296098", "1"],
}

ROUND_OFF = 1e-12      # m, and in R: what "symmetric" means here (measured: <= 4e-13)
#: the property tests run the port in IEEE double (5 times faster than x87; the same causes and
#: the same symmetry to round-off); the figures of the quirk table are x87's
FAST = "ieee"


@functools.lru_cache(maxsize=None)
def run(unit: int, variant: str = "printed", arithmetic: str = FAST):
    return M.run_port(unit, variant, arithmetic)


def asym(u: int, v: int, variant: str = "printed", arithmetic: str = FAST) -> dict:
    return M.compare(run(u, variant, arithmetic), run(v, variant, arithmetic))


@functools.lru_cache(maxsize=None)
def snapshots(unit: int, variant: str):
    return M.stiffness_snapshots(unit, variant, FAST)


def test_port_prints_what_pcbasic_printed_for_units_1_and_15():
    """The asymmetry is the original's: the port's R strings are pcbasic's, digit for digit."""
    for unit in (1, 15):
        assert run(unit, "printed", "mbf-double").r_text == PCBASIC_D[unit]
        assert run(unit, "printed", "mbf").r_text == PCBASIC_DEFAULT[unit]
        assert run(unit, "-1-2-3", "mbf-double").r_text == PCBASIC_D_MIRRORED[unit]
    for unit in (7, 9):
        assert run(unit, "exact6", "mbf-double").r_text == PCBASIC_D_EXACT6[unit]
    assert max(abs(float(a) - float(b)) for a, b in zip(*PCBASIC_D_EXACT6.values())) < ROUND_OFF
    # and pcbasic's own figures are asymmetric (R(3) .44366 against .43543) ...
    assert abs(float(PCBASIC_D[1][2]) - float(PCBASIC_D[15][2])) > 8e-3
    # ... and symmetric to round-off once causes 1-3 are removed in the BASIC text
    assert max(abs(float(a) - float(b)) for a, b in zip(*PCBASIC_D_MIRRORED.values())) < ROUND_OFF


def test_printed_program_is_not_mirror_symmetric():
    """The figures of the quirk table (x87, Appendix H's arithmetic)."""
    c = asym(1, 15, "printed", "x87")
    assert c["R"][0][2] == pytest.approx(.4436644178, abs=1e-10)
    assert c["R"][1][2] == pytest.approx(.4354265249, abs=1e-10)
    assert c["ymax"] == pytest.approx((0.931701, 0.934969), abs=1e-6)
    assert c["ymax_joint"] == (1, 16)
    assert c["states_mirrored"]                       # same events, mirrored ...
    assert abs(c["R"][0][1] - c["R"][1][1]) < ROUND_OFF   # R(2) still equal (entry 1)
    assert c["max_dR"] > 8e-3                         # ... at other load factors (R(3))
    assert abs(c["ymax"][0] - c["ymax"][1]) > 3e-3    # 0.931701 against 0.934969
    assert c["mirror_residual"] > 3e-3
    c = asym(7, 9, "printed", "x87")
    assert c["ymax"] == pytest.approx((0.326730, 0.339887), abs=1e-6)
    assert c["cycles"] == (7, 8) and not c["states_mirrored"]
    assert c["mirror_residual"] > 0.03


def test_causes_1_2_3_each_alone_leave_unit_1_against_15_asymmetric():
    for variant in ("-1", "-2", "-3", "only 1", "only 2", "only 3"):
        c = asym(1, 15, variant)
        assert c["mirror_residual"] > 1e-3, variant
        assert c["max_dR"] > 1e-3, variant


def test_removing_causes_1_2_3_restores_symmetry_of_unit_1_against_15():
    """Lines 329/435, 377/416, 382/421 given their mirror partners' literals (359/446 .1524,
    346/399 .0083, 342/395 .0333, with the sign the mirror image needs): symmetric."""
    for variant in ("-1-2-3", "exact6", "exact-all"):
        c = asym(1, 15, variant)
        assert c["states_mirrored"], variant
        assert c["max_dR"] < ROUND_OFF, variant
        assert c["mirror_residual"] < ROUND_OFF, variant
    # the other way round (partners made as wrong as the errors) is symmetric too: it is the
    # mismatch between the pairs, not the values, that depends on the direction
    c = asym(1, 15, "sym-wrong-4")
    assert c["mirror_residual"] < ROUND_OFF


def test_the_audits_exact_fractions_alone_leave_a_small_asymmetry():
    """16/105 in 329 against .1524 in 359 (and so on) are not mirror images either."""
    c = asym(1, 15, "audit3")
    assert 1e-6 < c["mirror_residual"] < 1e-4


def test_cause_4_is_what_is_left_for_unit_7_against_9():
    c = asym(7, 9, "-1-2-3")
    assert not c["states_mirrored"] and c["mirror_residual"] > 1e-3
    for variant in ("-1-2-3-4", "exact6"):
        c = asym(7, 9, variant)
        assert c["states_mirrored"], variant
        assert c["mirror_residual"] < ROUND_OFF and c["max_dR"] < ROUND_OFF, variant
    # cause 4 alone (causes 1-3 kept) is not what makes the printed program asymmetric
    assert asym(7, 9, "-4")["mirror_residual"] > 0.03


def test_cause_4_residual_sits_below_the_diagonal_in_one_direction_only():
    """Joints 6 and 9 (unit 7; 11 and 8 for unit 9) lock, their neighbours 7 and 8 lock, and 6
    and 9 open again: K keeps (11/280 - 13/420 - .0083) K L^2 = 57.6 between the rotation of an
    opened joint and the deflection of the neighbour it locked to. Unit 7 has it at (y7, theta6)
    = row 13, column 12, below the diagonal, which line 111 does not zero, and at (theta9, y8) =
    row 18, column 15, in the zeroed row; unit 9 has the mirror images, (y9, theta8) = row 17,
    column 16 below the diagonal and (theta11, y10) in the zeroed row: each run uses the residual
    of one opened joint and drops that of the other, and which one depends on the direction."""
    expected = (11 / 280 - 13 / 420 - float(np.float32(.0083))) * 12000 * 144
    a7, s7 = snapshots(7, "-1-2-3")[3]          # cycle 4: joints 6 and 9 open again
    a9, s9 = snapshots(9, "-1-2-3")[3]
    assert s7 == s9[::-1] and s7[5] == s7[8] == 0
    assert np.max(np.abs(a7 - M.mirror_matrix(a9))) < 1e-5     # the same K, mirrored
    assert a7[12, 11] == pytest.approx(expected, rel=1e-6)      # (y7, theta6): used
    assert a7[17, 14] == pytest.approx(-expected, rel=1e-6)     # (theta9, y8): zeroed
    big = lambda a, s: [(r, c) for r, c, v in M.residual_in_hinged_columns(a, s) if abs(v) > 1e-3]
    assert big(a7, s7) == [(13, 12)]
    assert big(a9, s9) == [(17, 16)]    # (y9, theta8): the mirror of unit 7's (theta9, y8)


def test_symmetric_structure_depends_on_the_index_order_of_simultaneous_joints():
    """Unit 8 (a symmetric load): joints 8 and 9 lock in one cycle, 8 is processed first, and
    member 8 goes 0-0 -> 1-0 -> 1-1 (lines 352, 333) where the mirror image goes 0-0 -> 0-1 ->
    1-1 (319, 366); with decimals that are not exact the two paths give different K."""
    c = asym(8, 8, "-1-2-3")
    assert c["mirror_residual"] > 1e-3
    a, s = snapshots(8, "-1-2-3")[2]
    assert s == s[::-1]
    assert np.max(np.abs(a - M.mirror_matrix(a))) == pytest.approx(57.6, rel=1e-4)
    c = asym(8, 8, "exact-all")
    assert c["mirror_residual"] < ROUND_OFF
    for a, s in snapshots(8, "exact-all"):
        assert np.max(np.abs(a - M.mirror_matrix(a))) < 1e-5


def test_single_precision_sqr_of_gw_basic_is_a_further_cause():
    """pcbasic without /D: SQR (lines 116, 132) in single precision; the top-down factorisation
    rounds differently for the mirror image, so even R(1) differs (the printed figures above)."""
    c = asym(1, 15, "-1-2-3-4", "mbf")
    assert c["R"][0][0] != c["R"][1][0]
    assert c["mirror_residual"] > 1e-4
    c = asym(1, 15, "-1-2-3-4", "mbf-double")
    assert c["mirror_residual"] < ROUND_OFF


def test_gw_basic_reopens_a_joint_at_the_limit_it_has_just_locked_at():
    """Entry 7: under pcbasic's default arithmetic joint 8 (unit 7) locks, joint 7 locks at a
    load increment of 4e-5 and lines 203-205 open joint 8 again at +0.01; unit 9 does the mirror
    image (10 locks, 9 locks, 10 opens), so the final states are not mirror images."""
    a, b = run(7, "-1-2-3-4", "mbf"), run(9, "-1-2-3-4", "mbf")
    assert "JOINT 8  IS POSITIVE OPENED" in a.screen
    assert "JOINT 10  IS POSITIVE OPENED" in b.screen
    assert (a.states[-1][6], a.states[-1][7]) == ("fixed (+)", "pin")      # joints 7, 8
    assert (b.states[-1][8], b.states[-1][9]) == ("fixed (+)", "pin")      # joints 9, 10
    assert M.compare(a, b)["mirror_residual"] > 0.1
