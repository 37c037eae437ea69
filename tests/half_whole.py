"""The whole structure a symmetric half stands for, built in the tests (not by pontoon): its
loads mirrored about the axis joint n, moments conjugate to slopes changing sign."""
from __future__ import annotations

import numpy as np

from pontoon.model import Loads


def whole_loads(ld: Loads, n: int) -> Loads:
    """The 2n - 1 modules' loads of the whole whose half of n modules carries ``ld``."""
    return Loads(2 * n - 1, np.r_[ld.joint_forces[:-1], ld.joint_forces[-2::-1]],
                 np.r_[ld.joint_moments[:-1], -ld.joint_moments[-2::-1]],
                 np.r_[ld.centre_forces, ld.centre_forces[-2::-1]],
                 np.r_[ld.centre_moments, -ld.centre_moments[-2::-1]],
                 np.r_[ld.uniform, ld.uniform[-2::-1]])
