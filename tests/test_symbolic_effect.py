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
