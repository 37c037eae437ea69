"""Which cross-check residuals make the conformance generator refuse a clean case
(pontoon.conformance.crosscheck.failures): every residual above LIMIT = 1e-9 of its scale, the
QP's KKT residual above 1e-7 (the tolerance of the QP's own KKT check, QPResult.check, which
every end-state check uses), none for the printed beam coefficients (their imbalance is the
errata's effect).  The generator's own run meets only residuals at round-off, so no test
reached these boundaries (fresh sample seed 4207: crosscheck.py:93 ``1e-7 -> 1.5e-7``)."""
from __future__ import annotations

import inspect

from pontoon.checks.qp import QPResult
from pontoon.conformance.crosscheck import failures


def test_a_kkt_residual_fails_above_the_qp_check_s_own_tolerance():
    assert inspect.signature(QPResult.check).parameters["tol"].default == 1e-7
    assert failures({"qp_kkt_max": 0.9e-7}, "derived", "rigid-modules") == []
    assert failures({"qp_kkt_max": 1.0e-7}, "derived", "rigid-modules") == []
    assert failures({"qp_kkt_max": 1.2e-7}, "derived", "rigid-modules") == ["qp_kkt_max"]


def test_the_other_residuals_fail_above_1e_9_and_the_printed_beams_never():
    checks = {"equilibrium": 2e-9, "half_vs_whole": 5e-10, "qp_kkt_max": 1e-12}
    assert failures(checks, "derived", "rigid-modules") == ["equilibrium"]
    assert failures(checks, "derived", "beams") == ["equilibrium"]
    assert failures({"equilibrium": 1e-3}, "printed", "beams") == []
    assert failures({"equilibrium": float("nan")}, "derived", "beams") == ["equilibrium"]


# --- the residuals themselves (pontoon.conformance.crosscheck.equilibrium, cross_checks): the
# suite's generation meets them only on the committed cases (a rigid chain and a half of beams,
# whose equilibrium is not checked), so the beams' formula and the halves' halving were run by
# the whole-suite tests only
import numpy as np  # noqa: E402
import pytest  # noqa: E402

from pontoon.conformance.crosscheck import cross_checks, equilibrium  # noqa: E402
from pontoon.model import Connection, Loads, Module, Structure, Water  # noqa: E402

WATER = Water(1000.0, 9.7)
MODULES = [Module(0.5, 0.3, 0.2, 0.03, EI=40.0), Module(0.8, 0.25, 0.2, 0.03, EI=55.0),
           Module(1.5, 0.2, 0.3, 0.05, EI=90.0)]


def _chain(half=False, loads=None):
    loads = loads or Loads(3, joint_forces=[0.0, 4.0, 0.0, 0.0], centre_forces=[10.0, 0.0, 6.0],
                           uniform=[0.0, 20.0, 0.0])
    return Structure(MODULES, [Connection.hinged()] * 2, loads, WATER, 0.0, half)


def test_the_rigid_reaction_is_the_sum_of_the_heave_stiffness_times_the_heave():
    """A = rho g L b (eq 3.3): 1455, 1940, 2910 here; loads 10 + 20 x 0.8 + 6 + 4 = 36."""
    A = [1000 * 9.7 * L * b for L, b in ((0.5, 0.3), (0.8, 0.25), (1.5, 0.2))]
    assert A == pytest.approx([1455.0, 1940.0, 2910.0])
    heave = [36 / 3 / a for a in A]                      # each module carries a third
    result = {"joints": [], "members": [{"heave": h} for h in heave]}
    assert equilibrium(_chain(), result, "rigid-modules") == pytest.approx(0.0, abs=1e-15)
    result["members"][1]["heave"] += 0.001
    assert equilibrium(_chain(), result, "rigid-modules") == pytest.approx(1940 * 0.001 / 36)
    # a half: the centre module and its load count half (the other half is the mirror's)
    half = {"joints": [], "members": [{"heave": h} for h in heave]}
    total = 10 + 16 + 3 + 4
    assert equilibrium(_chain(True), half, "rigid-modules") == pytest.approx(
        abs(1455 * heave[0] + 1940 * heave[1] + 1455 * heave[2] - total) / total)


def _hermite_mean(yi, yj, ri, rj, L):
    """The mean of the cubic with end values yi, yj and end slopes ri, rj over [0, L], by
    Gauss-Legendre quadrature of its Hermite form (exact for a cubic)."""
    t, w = np.polynomial.legendre.leggauss(3)
    s = (t + 1) / 2
    h00, h10, h01, h11 = 2 * s**3 - 3 * s**2 + 1, s**3 - 2 * s**2 + s, -2 * s**3 + 3 * s**2, s**3 - s**2
    y = h00 * yi + h10 * L * ri + h01 * yj + h11 * L * rj
    return float(np.sum(w * y) / 2)


def test_the_beam_reaction_is_the_foundation_times_the_mean_of_each_element_s_cubic():
    y = [0.002, 0.004, -0.001, 0.003]
    left, right = [0.0, 0.01, -0.02, 0.005], [0.003, -0.004, 0.006, 0.0]   # slope_left, slope_right
    joints = [{"displacement": y[j], "slope_left": left[j], "slope_right": right[j]} for j in range(4)]
    K = [1000 * 9.7 * b for b in (0.3, 0.25, 0.2)]
    reaction = sum(K[m] * L * _hermite_mean(y[m], y[m + 1], right[m], left[m + 1], L)
                   for m, L in enumerate((0.5, 0.8, 1.5)))
    assert equilibrium(_chain(), {"joints": joints, "members": []}, "beams") == pytest.approx(
        abs(reaction - 36) / 36, rel=1e-12)


def test_cross_checks_apply_equilibrium_the_qp_and_the_whole_as_the_case_allows():
    """Each check on the solver's own answer: at round-off; which checks apply: equilibrium but
    for a half of beams (its axis slope is held, not free), the QP for rigid modules only, the
    whole structure for a half only."""
    from pontoon.io.result_json import to_dict
    from pontoon.solver import solve
    # a half has no load at its axis joint
    loads = Loads(3, joint_forces=[0.0, 4.0, 0.0, 0.0], centre_forces=[10.0, 0.0, 6.0])
    for half, formulation, keys in ((False, "rigid-modules", {"equilibrium", "qp_kkt_max", "qp_displacement"}),
                                    (False, "beams", {"equilibrium"}),
                                    (True, "rigid-modules", {"equilibrium", "qp_kkt_max", "qp_displacement",
                                                             "half_equals_whole"}),
                                    (True, "beams", {"half_equals_whole"})):
        st = _chain(half, loads)
        result = to_dict(solve(st, formulation))
        checks = cross_checks(st, result, formulation, "derived")
        assert set(checks) == keys, (half, formulation)
        assert failures(checks, "derived", formulation) == [], (half, formulation, checks)
        if "half_equals_whole" in checks:
            bad = dict(result, joints=[dict(j, displacement=j["displacement"] * 1.001)
                                       for j in result["joints"]])
            assert cross_checks(st, bad, formulation, "derived")["half_equals_whole"] == \
                pytest.approx(0.001, rel=1e-6)
        if "qp_displacement" in checks:
            w = np.array([j["displacement"] for j in result["joints"]])
            k = int(np.argmax(np.abs(w)))            # the largest displacement, 1 % larger:
            shift = 0.01 * np.abs(w[k])              # the scale is the result's, not the QP's
            moved = w + np.where(np.arange(len(w)) == k, np.sign(w[k]) * shift, 0.0)
            bad = dict(result, joints=[dict(j, displacement=float(v))
                                       for j, v in zip(result["joints"], moved)])
            assert cross_checks(st, bad, formulation, "derived")["qp_displacement"] == \
                pytest.approx(0.01 / 1.01, rel=1e-6)
