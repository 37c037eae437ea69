"""KeptRigidMat.rates (pontoon.path.mat_fast) asked again for the modes its kept factorization
was made for, after other modes: the border is empty (width 0) and the kept base factorization
is solved as it is (no new factorization, no bordered solve), with the rates of RigidMat (the
full mats' formulation: a factorization per solve) for the same modes.  The load paths of the
tests never return to the base's modes with another cached in between."""
from __future__ import annotations

import numpy as np

from pontoon.formulations.rigid_mat import RigidMat
from pontoon.model import Module, Water
from pontoon.model.mat import Mat, MatConnection
from pontoon.model.mat_loads import MatLoads
from pontoon.model.states import LOCKED
from pontoon.path.mat_fast import KeptRigidMat


def _mat() -> Mat:
    n = 6
    rng = np.random.default_rng(3)
    c = MatConnection("hinged-rigid", lock_positive=2e-3, lock_negative=3e-3)
    return Mat.grid(2, 3, Module(2.0, 1.5, 0.6, 0.3), c, c,
                    loads=MatLoads(n, force=rng.uniform(-1, 1, n) * 4e4,
                                   pitch_moment=rng.uniform(-1, 1, n) * 4e3),
                    water=Water(1000, 9.81), gap=0.05)


def test_the_kept_base_is_reused_for_its_own_modes_after_other_modes():
    mat = _mat()
    kept, full = KeptRigidMat(mat, max_border=4), RigidMat(mat)
    comp = kept.slots.compliance
    base = kept.slots.base.copy()
    other = base.copy()
    other[np.flatnonzero(kept.slots.hinged_rigid)[:2]] = LOCKED
    for mode, factorizations, bordered in ((base, 1, 0), (other, 1, 1), (base, 1, 1)):
        u, lam, G, active, _ = kept.rates(mode, comp)
        assert (kept.stats["factorizations"], kept.stats["bordered"]) == (factorizations, bordered)
        u_full, lam_full, G_full, active_full, _ = full.rates(mode, comp)
        np.testing.assert_array_equal(active, active_full)
        np.testing.assert_allclose(u, u_full, rtol=0, atol=1e-12 * np.abs(u_full).max())
    assert kept.stats["drift"] == kept.stats["loops"] == 0
