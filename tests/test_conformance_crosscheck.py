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
