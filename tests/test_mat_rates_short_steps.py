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


# -- a locked slot at zero moment whose rate pulls by less than the tolerance ------------------
def _small_locked_mat():
    from pontoon.formulations.rigid_mat import RigidMat
    from pontoon.model.mat import Mat, MatConnection
    from pontoon.model.mat_loads import MatLoads
    from pontoon.model.structure import Module, Water
    hr = MatConnection("hinged-rigid", lock_positive=0.002)
    mat = Mat.grid(2, 2, Module(2.0, 1.0, 0.5, 0.2), hr, hr,
                   loads=MatLoads(4, force=np.full(4, 10.0)), water=Water(1000.0, 1.0), gap=0.05)
    return RigidMat(mat)


def test_a_locked_slot_at_zero_moment_is_not_pulling_on_a_rate_below_the_tolerance():
    """RigidMat._settle_locked: ``resolve`` keeps such a slot locked (the rate does not
    contradict its stop, loadpath.TOL_FACTOR * REL_RATE = 1e-9 of the largest rate), so
    ``slot_step`` must not see it pull: on the 100 x 100 benchmark mat a kept slot's step was 0
    again and the path cycled (load factor 0.2408 after 233 events)."""
    model = _small_locked_mat()
    size = model.slots.size
    states = np.zeros(size, dtype=int)
    states[:4] = [1, -1, 1, -1]
    mu = np.zeros(size)
    mu[2] = 5.0                                   # slot 2 carries a moment: not at zero
    dmu = np.zeros(size)
    dmu[4] = 1e6                                  # the largest rate (a free slot's)
    dmu[:4] = [-1e-4, 1e-4, -1e-4, -1e-2]         # 0 and 1 pull by 1e-10 of it; 3 pushes
    expect = dmu.copy()
    expect[[0, 1]] = 0.0
    model._settle_locked(dmu, states, mu)
    np.testing.assert_array_equal(dmu, expect)
    dmu[0] = -1e-2                                # 1e-8 of the largest: a real pull, kept
    model._settle_locked(dmu, states, mu)
    assert dmu[0] == -1e-2


def test_increment_for_settles_the_locked_slots(monkeypatch):
    """The planted error: increment_for without its call to _settle_locked."""
    from pontoon.formulations.rigid_mat import RigidMat
    model = _small_locked_mat()
    seen = []
    real = RigidMat._settle_locked
    monkeypatch.setattr(RigidMat, "_settle_locked",
                        lambda self, dmu, states, mu: seen.append(dmu) or real(self, dmu, states, mu))
    states = np.zeros(model.slots.size, dtype=int)
    inc = model.increment_for(states, np.zeros(model.slots.size), np.zeros(model.slots.size))
    assert len(seen) == 1 and seen[0] is inc.mu
