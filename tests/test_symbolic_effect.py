"""The measured effect of PONTOON's code errata (symbolic/effect.py), run on the legacy port.

Golden values: Appendix H as printed (golden/appendix_h) and physics (a symmetry axis carries no
shear; a joint without a load balances; a free beam under a uniform load p settles p/K).
"""
from __future__ import annotations

import numpy as np
import pytest

pytest.importorskip("legacy.pontoon")

from golden import appendix_h as gh  # noqa: E402
from symbolic import audit, effect as E  # noqa: E402


def _golden(kind, joint, member, cycle=5):
    return next(float(f.text) for f in gh.load()
                if (f.cycle, f.kind, f.joint, f.member) == (cycle, kind, joint, member))


@pytest.fixture(scope="module")
def printed():
    return E.run(E.APPENDIX_H_DAT)


@pytest.fixture(scope="module")
def corrected():
    return E.run(E.APPENDIX_H_DAT, audit.correction_for("all"))


def test_appendix_h_prints_a_shear_at_the_symmetry_axis_that_01524_causes(printed):
    axis = _golden("SHEAR.Y", 9, 8)                       # -3272.5105, thesis line 5191
    assert abs(printed.tr[-1] - axis) < 1e-4
    fixed = E.run(E.APPENDIX_H_DAT, audit.correction_for(".01524"))
    assert abs(fixed.tr[-1]) < 1e-3 * abs(axis)


def test_appendix_h_moment_jump_at_joint_8_is_the_081_and_03333_errors(printed, corrected):
    jump = _golden("MOMENT.Z", 8, 7) - _golden("MOMENT.Z", 8, 8)   # 57207.3372, lines 5189-5190
    assert abs((printed.mr[6] - printed.ml[7]) - jump) < 1e-3
    scale = np.max(np.abs(corrected.mr))
    res = E.equilibrium_residuals(corrected)
    assert res["max_moment_jump"] < 1e-9 * scale
    assert res["max_shear_jump"] < 1e-9 * np.max(np.abs(corrected.tr))
    assert abs(res["shear_at_last_joint"]) < 1e-9 * np.max(np.abs(corrected.tr))


def test_corrected_coefficients_keep_appendix_h_event_order_but_move_every_load_factor(printed, corrected):
    assert printed.states == corrected.states
    golden_r = [float(f.text) for f in gh.load() if f.kind == "R"]   # R(1..5), Appendix H
    assert len(printed.r) == len(corrected.r) == len(golden_r) == 5
    # IEEE double against the x87 run that printed Appendix H: equal to ~1e-10 (legacy port tests)
    np.testing.assert_allclose(printed.r, golden_r, rtol=1e-9)
    assert abs(corrected.r[0] / golden_r[0] - 1) > 0.05        # 0.1075 -> 0.1177


def test_continuous_beam_settles_p_over_k_only_with_exact_coefficients():
    """A free beam on a Winkler foundation under a uniform p settles uniformly by p/K = 1."""
    before = E.run(E.beam_dat())
    after = E.run(E.beam_dat(), audit.correction_for("all"))
    assert np.max(np.abs(before.y - 1.0)) > 1e-3              # printed: 1.017 ... 0.986
    np.testing.assert_allclose(after.y, 1.0, rtol=0, atol=1e-9)
    np.testing.assert_allclose(after.ml, 0.0, atol=1e-9 * 12000 * 12**2)


def test_printed_factorisation_is_an_exact_solve_with_zero_axis_slope_once_coefficients_are_exact():
    """PONTOON:60 / legacy QUIRK 2: the never-reduced row 2N acts as y'_N = 0 (the symmetry
    condition) when the coefficients are exact; with the printed ones it does not."""
    lits = audit.correction_for("all").literals
    a = E.run(E.APPENDIX_H_DAT, E.Correction(dict(lits)))
    b = E.run(E.APPENDIX_H_DAT, E.Correction(dict(lits), exact_solve=True))
    np.testing.assert_allclose(a.y, b.y, rtol=0, atol=1e-9 * np.max(np.abs(a.y)))
    np.testing.assert_allclose(a.r, b.r, rtol=1e-9)
    p = E.run(E.APPENDIX_H_DAT)
    q = E.run(E.APPENDIX_H_DAT, E.Correction(exact_solve=True))
    assert abs(p.r[3] - q.r[3]) > 1e-3                    # 0.46070 against 0.46409


# -- what a run reports, read back against Appendix H and hand-made results ------------------------

def _x87_report() -> str:
    """The port's report with QuickBASIC's x87 arithmetic: Appendix H, all 300 fields."""
    from legacy import pontoon as lp
    prog = lp.Pontoon(E.APPENDIX_H_DAT, masks="appendix-h", arithmetic="x87")
    try:
        prog.program()
    except lp._End:
        pass
    return prog.out.getvalue()


def _result(report="", r=(), y=(), tl=(), ml=(), tr=(), mr=()):
    a = np.asarray
    return E.RunResult(report, list(r), [], a(y, float), a(y, float), a(tl, float), a(ml, float),
                       a(tr, float), a(mr, float))


def test_a_run_s_load_factors_and_joint_states_are_appendix_h_s(printed):
    fields = gh.load()
    r = [float(f.text) for f in fields if f.kind == "R"]
    # the IEEE-double model against the x87 print: R(4) differs in its 10th digit (1.2e-10)
    assert printed.r == pytest.approx(r, rel=1e-9) and printed.error is None
    for cycle, states in enumerate(printed.states, start=1):
        cond = [f.text.split()[-1] for f in sorted(
            (f for f in fields if f.kind == "COND." and f.cycle == cycle), key=lambda f: f.joint)]
        assert list(states) == cond, cycle
    assert len(printed.states) == 5 and len(printed.y) == 9 and len(printed.tl) == 8


def test_a_run_the_port_stops_records_its_error_beside_the_cycles_it_printed(printed):
    short = E.run(E.APPENDIX_H_DAT, max_cycles=2)
    assert short.error.startswith("NonTermination: PONTOON did not finish: stopped after 2 load")
    assert short.r == pytest.approx(printed.r[:2], rel=1e-15)
    c = E.compare(printed, short)
    assert c["errors"] == {"printed": None, "corrected": short.error}
    assert c["cycles"] == [5, 2] and c["same_event_sequence"] is False
    same = E.compare(printed, printed)
    assert "errors" not in same and same["same_event_sequence"] is True
    assert same["max_rel_change"] == {k: 0.0 for k in ("y", "rt", "tl", "ml", "tr", "mr")}


def test_the_golden_fields_a_report_reproduces_are_counted_and_a_missing_cycle_is_changed():
    rep = _x87_report()
    assert E.golden_fields_changed(_result(rep)) == {"matched": 300, "total": 300}
    assert E.printed_numbers_changed(_result(rep)) == {"changed": {}, "largest": {}}
    four = rep.split("CYCLE LOADS;\r\nR( 5 )")[0]
    assert four != rep
    assert E.golden_fields_changed(_result(four)) == {"matched": 240, "total": 300}
    # cycle 5 lost: its R, 9 deflections and rotations, 16 shears and moments (COND. is no number)
    assert E.printed_numbers_changed(_result(four)) == {
        "changed": {"R": 1, "DEFL.Y": 9, "ROTN.Z": 9, "SHEAR.Y": 16, "MOMENT.Z": 16}, "largest": {}}


def test_the_largest_change_per_kind_names_its_field_and_thesis_line():
    rep = _x87_report()
    axis = "    9 -3272.5105478846.4062"              # cycle 5, member 8 at joint 9
    assert rep.count(axis) == 1
    moved = rep.replace(axis, "    9 -3272.6105478846.4062").replace(
        "    7 -2424.8934 -1945.9689", "    7 -2424.8935 -1945.9689")   # cycle 4, member 7, joint 8
    gold = next(f for f in gh.load() if (f.cycle, f.kind, f.joint, f.member) == (5, "SHEAR.Y", 9, 8))
    got = E.printed_numbers_changed(_result(moved))
    assert got["changed"] == {"SHEAR.Y": 2}
    big = got["largest"]["SHEAR.Y"]
    assert {k: big[k] for k in ("cycle", "joint", "member", "printed", "corrected", "thesis_line")} \
        == {"cycle": 5, "joint": 9, "member": 8, "printed": "-3272.5105", "corrected": "-3272.6105",
            "thesis_line": gold.line}
    assert big["abs_change"] == pytest.approx(0.1, abs=1e-9)


def test_a_load_factor_is_reproduced_when_it_rounds_half_up_to_the_printed_four_decimals():
    got = E.thesis_load_factors_reproduced(_result(r=[0.07749, 0.12985, 0.32955, 0.69149, 1.0]))
    # 0.07749 -> 0.0775 yes; 0.12985 -> 0.1299 (not 0.1298); 0.32955 -> 0.3296 (half up) yes;
    # 0.69149 -> 0.6915 yes; 1.0 -> 1.0000 = the printed 1
    assert got == {"matched": 4, "of": 6, "which": ["0.0775", "0.3296", "0.6915", "1"]}


def test_joint_equilibrium_takes_the_joint_loads_and_the_last_joint_s_shear():
    res = _result(y=[0, 0, 0, 0], tl=[1, 2, 4], tr=[5, 3, 7], ml=[0, 1, 2], mr=[1, 1, 1])
    # joints 2, 3: shear TR(i-1) - TL(i) - AF(i), moment MR(i-1) - ML(i)
    assert E.equilibrium_residuals(res) == {"max_shear_jump": 3.0, "max_moment_jump": 1.0,
                                            "shear_at_last_joint": 7.0}
    assert E.equilibrium_residuals(res, {2: 3.0})["max_shear_jump"] == 1.0
    one = E.equilibrium_residuals(_result(y=[0.0]))
    assert one == {"max_shear_jump": 0.0, "max_moment_jump": 0.0, "shear_at_last_joint": 0.0}


@pytest.mark.parametrize("joints", [3, 4])
def test_the_shortest_continuous_beams_settle_p_over_k_once_corrected(joints):
    """Two and three members (beam_dat's module and load, fewer joints): every member is an end
    member or next to one, and with every coefficient exact and subroutines 11/12 for the end
    members the free beam under p settles by p/K = 12000/12000 = 1 everywhere, bending nowhere
    (every member-end shear and moment 0, to 1e-9 of p L^2 = 1.728e6); as printed not."""
    dat = E.beam_dat().replace(" 9 ", f" {joints} ", 1)
    after = E.run(dat, audit.correction_for("all"))
    assert after.error is None and len(after.y) == joints
    assert np.max(np.abs(after.y - 1.0)) < 1e-9
    ends = np.concatenate([after.tl, after.ml, after.tr, after.mr])
    assert len(ends) == 4 * (joints - 1) and np.max(np.abs(ends)) < 1e-9 * 12000 * 12**2
    assert np.max(np.abs(E.run(dat).y - 1.0)) > 0.05


def test_a_change_is_relative_to_the_largest_printed_value_and_none_when_not_comparable():
    base = _result(y=[2.0, -4.0], tl=[0.0], ml=[], tr=[1.0, 1.0], mr=[0.0, 0.0])
    new = _result(y=[2.0, -3.0], tl=[0.0], ml=[], tr=[1.0], mr=[0.0, 0.0])
    got = E.compare(base, new)["max_rel_change"]
    assert got["y"] == 0.25                   # |(-4) - (-3)| / max(2, 4)
    assert got["tl"] == 0.0 and got["mr"] == 0.0     # all zero: no change, no division by zero
    assert got["ml"] is None and got["tr"] is None   # nothing printed / different lengths
