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
