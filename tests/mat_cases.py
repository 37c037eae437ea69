"""Hypothesis strategies for mats (tests/test_mat_*.py): grids 1..6 x 1..6, a module, a kind per
direction, loads of every type at drawn positions."""
from __future__ import annotations

import numpy as np
from hypothesis import strategies as st

from pontoon.model import Module, Water
from pontoon.model.mat import Mat, MatConnection
from pontoon.model.mat_loads import MatLoads

KINDS = ("hinged", "elastic", "rigid", "hinged-rigid")


@st.composite
def mat_modules(draw):
    L = draw(st.floats(0.5, 3.0))
    b = draw(st.floats(0.3, 2.0))
    d = draw(st.floats(0.05, 0.2)) * min(L, b)
    D = d * draw(st.floats(1.0, 2.0))
    return Module(L, b, D, d)


def mat_connections(kinds=KINDS, symmetric_twist=False):
    """A connection of one of ``kinds``; ``symmetric_twist``: the twist's two lock angles equal
    (a mirror turns a twist to the other side)."""
    @st.composite
    def one(draw):
        kind = draw(st.sampled_from(kinds))
        if kind == "elastic":
            return MatConnection(kind, stiffness=draw(st.floats(10.0, 1e5)),
                                 twist_stiffness=draw(st.floats(10.0, 1e5)))
        if kind == "hinged-rigid":
            angle = st.floats(1e-3, 2e-2)
            twist = draw(angle)
            return MatConnection(kind, lock_positive=draw(angle), lock_negative=draw(angle),
                                 twist_lock_positive=twist,
                                 twist_lock_negative=twist if symmetric_twist else draw(angle))
        return MatConnection(kind)
    return one()


def _value(lo: float, hi: float):
    """A float in [lo, hi] rounded to 9 decimals (no subnormal magnitudes: input values must be
    0 or at least 1e-30 in magnitude, pontoon/model/limits.py)."""
    return st.floats(lo, hi).map(lambda v: min(max(round(v, 9), lo), hi))


@st.composite
def mat_loads(draw, n: int, module: Module, points: int = 3):
    vec = lambda scale: np.array(draw(st.lists(_value(-scale, scale), min_size=n, max_size=n)))  # noqa: E731
    k = draw(st.integers(0, points))
    pm = draw(st.lists(st.integers(0, n - 1), min_size=k, max_size=k))
    px = draw(st.lists(_value(-module.length / 2, module.length / 2), min_size=k, max_size=k))
    py = draw(st.lists(_value(-module.breadth / 2, module.breadth / 2), min_size=k, max_size=k))
    pf = draw(st.lists(_value(-200.0, 400.0), min_size=k, max_size=k))
    return MatLoads(n, force=vec(100.0) + 50.0, pitch_moment=vec(10.0), roll_moment=vec(10.0),
                    pressure=vec(20.0), point_module=pm, point_x=px, point_y=py, point_force=pf)


@st.composite
def mats(draw, kinds=KINDS, rows=(1, 6), columns=(1, 6), symmetric_twist=False):
    R, C = draw(st.integers(*rows)), draw(st.integers(*columns))
    module = draw(mat_modules())
    loads = draw(mat_loads(R * C, module))
    return Mat.grid(R, C, module, draw(mat_connections(kinds, symmetric_twist)),
                    draw(mat_connections(kinds, symmetric_twist)),
                    loads=loads, water=Water(1000.0, 9.81), gap=draw(st.sampled_from([0.0, 0.05])))
