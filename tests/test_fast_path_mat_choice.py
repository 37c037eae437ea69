"""Which load path a mat takes (pontoon.path.mat_fast.mat_load_path's docstring): 'fast' the
kept factorization (KeptRigidMat, mat_fast_load_path), 'full' and 'auto' a factorization per
solve (RigidMat, loadpath.load_path): 'auto' is the full path for mats.  The two give the same
events (tests/test_mat_fast.py), so the model's class is what tells them apart."""
from __future__ import annotations

import numpy as np
import pytest

from pontoon.formulations.rigid_mat import RigidMat
from pontoon.model import Module, Water
from pontoon.model.mat import Mat, MatConnection
from pontoon.model.mat_loads import MatLoads
from pontoon.path.mat_fast import KeptRigidMat, mat_load_path


def _mat() -> Mat:
    c = MatConnection("hinged-rigid", lock_positive=1e-4, lock_negative=1e-4)
    f = np.array([3e4, -1e4, 2e4, 0.0])
    return Mat.grid(2, 2, Module(2.0, 1.5, 0.6, 0.3), c, c, loads=MatLoads(4, force=f),
                    water=Water(1000, 9.81), gap=0.05)


@pytest.mark.parametrize("path, kind", [("fast", KeptRigidMat), ("full", RigidMat),
                                        ("auto", RigidMat)])
def test_a_mat_takes_the_path_it_is_asked_for_and_auto_is_the_full_one(path, kind):
    model, result = mat_load_path(_mat(), path)
    assert type(model) is kind
    assert result.steps and result.steps[-1].load_factor == 1.0


def test_the_fast_path_given_a_plain_model_keeps_a_factorization_of_its_own():
    """mat_fast_load_path on a RigidMat runs a KeptRigidMat of the same mat: the Path's stats
    are that model's counters (a first factorization at least), and the events are the full
    path's."""
    from pontoon.path.loadpath import load_path
    from pontoon.path.mat_fast import mat_fast_load_path
    mat = _mat()
    fast = mat_fast_load_path(RigidMat(mat))
    assert set(fast.stats) == {"factorizations", "bordered", "drift", "loops"}
    assert fast.stats["factorizations"] >= 1
    full = load_path(RigidMat(mat))
    assert [(e.joint, e.change) for e in fast.events] == [(e.joint, e.change) for e in full.events]
    assert len(fast.events) > 0
