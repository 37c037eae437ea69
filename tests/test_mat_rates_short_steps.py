"""The mats' multiplier rates when the locked set can go on only for a step shorter than the
rates LP can resolve (pontoon.formulations.mat_rates.T_MIN).

The rates of LP 1 are its vertex over t_max.  Where t_max is tiny, a vertex that moves the other
carried multipliers off 0 by an amount of their own scale (``_spread``) becomes rates of that
scale over t_max: on the 60 x 60 benchmark mat t_max = 1.2e-8 gave rates 3e6 times the
multipliers' scale, a slot the LP had kept admissible reached 0 after 3.6e-12 (HiGHS meets its
constraints to 1e-7 of the scale), and the path cycled (CyclingError at load factor 0.8583
after 407 events).  Such a step is no step: the locked set cannot go on, and the rates are
LP 2's (bounded by the data)."""
import numpy as np
import scipy.sparse as sp

from pontoon.formulations import mat_rates
from pontoon.formulations.mat_rates import admissible_rates


def _locked_loop(carried_ab: float):
    """Four sign-constrained undetermined rows: rows a and b share the equation
    w_a + w_b = t (G^T nu0) and carry ``carried_ab`` each, so the set can go on for
    t_max = 2 carried_ab; rows c and d are a free self-equilibrated pair (w_c = w_d) that carry
    0.5, which a vertex may move by any amount."""
    Gt = sp.csr_matrix(np.array([[1.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, -1.0]]))
    G = Gt.T.tocsr()
    nu0 = np.array([-1.0, 0.0, 0.0, 0.0])
    sign = np.ones(4)
    carried = np.array([carried_ab, carried_ab, 0.5, 0.5])
    return G, nu0, sign, carried, np.arange(4)


def test_a_long_step_keeps_lp1s_rates_and_its_t_max():
    nu, t = admissible_rates(*_locked_loop(0.25))
    assert abs(t - 0.5) <= 1e-9
    # the rates keep the pair a, b admissible exactly up to t_max, and their sum is G^T nu0's
    assert abs(nu[0] + nu[1] - (-1.0)) <= 1e-9
    assert 0.25 + t * min(nu[0], nu[1]) >= -1e-9


def test_a_step_shorter_than_the_lp_resolves_is_no_step_and_its_rates_stay_bounded():
    G, nu0, sign, carried, rows = _locked_loop(1e-8)     # t_max would be 2e-8
    nu, t = admissible_rates(G, nu0, sign, carried, rows)
    assert t == 0.0
    assert np.abs(nu).max() <= 10.0                      # the multipliers' scale is 1
    assert abs(nu[0] + nu[1] - (-1.0)) <= 1e-9           # still in equilibrium: G^T nu = G^T nu0
    assert abs(nu[2] - nu[3]) <= 1e-9


def test_the_threshold_is_the_lps_feasibility_tolerance_not_round_off():
    """The planted error: T_MIN back at 1e-12 amplifies the free pair's rates by 1 / t_max."""
    old = mat_rates.T_MIN
    try:
        mat_rates.T_MIN = 1e-12
        nu, t = admissible_rates(*_locked_loop(1e-8))
        assert 0.0 < t < 1e-7
        assert np.abs(nu).max() > 1e6
    finally:
        mat_rates.T_MIN = old
