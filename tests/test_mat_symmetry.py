"""Mirror symmetry and numbering independence of the mat solver (issue 10, "Must show"):
under loads symmetric about the x-mirror (columns reversed), the y-mirror (rows reversed) or the
180-degree turn, the answer is symmetric to 1e-12; renumbering the modules and reordering the
connectors changes nothing but the numbering.  Grids 1..6 x 1..6, every kind, drawn loads."""
import os

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from pontoon.model.mat import COLUMN, ROW, Edges, Mat
from pontoon.model.mat_loads import MatLoads
from pontoon.solver import solve
from mat_cases import mats

EXAMPLES = 25 if os.environ.get("CI") else 10
MIRRORS = {"x-mirror": (True, False), "y-mirror": (False, True), "180-degree turn": (True, True)}


def image(mat: Mat, fx: bool, fy: bool) -> np.ndarray:
    """Module number of each module's mirror image."""
    grid = mat.index()
    r = mat.rows - 1 - mat.row if fy else mat.row
    c = mat.columns - 1 - mat.column if fx else mat.column
    return grid[r, c]


def mirrored_loads(mat: Mat, fx: bool, fy: bool) -> MatLoads:
    """The loads of ``mat`` reflected (pitch moments change sign under x, roll moments under y)."""
    ld, im = mat.loads, image(mat, fx, fy)
    sx, sy = (-1.0 if fx else 1.0), (-1.0 if fy else 1.0)
    put = lambda v: np.array([v[np.flatnonzero(im == k)[0]] for k in range(mat.n)])  # noqa: E731
    return MatLoads(mat.n, put(ld.force), sx * put(ld.pitch_moment), sy * put(ld.roll_moment),
                    put(ld.pressure), im[ld.point_module], sx * ld.point_x, sy * ld.point_y,
                    ld.point_force)


def symmetrized(mat: Mat, fx: bool, fy: bool) -> Mat:
    ld, mi = mat.loads, mirrored_loads(mat, fx, fy)
    both = MatLoads(mat.n, ld.force + mi.force, ld.pitch_moment + mi.pitch_moment,
                    ld.roll_moment + mi.roll_moment, ld.pressure + mi.pressure,
                    np.concatenate([ld.point_module, mi.point_module]),
                    np.concatenate([ld.point_x, mi.point_x]), np.concatenate([ld.point_y, mi.point_y]),
                    np.concatenate([ld.point_force, mi.point_force]))
    return Mat(mat.row, mat.column, mat.length, mat.breadth, mat.height, mat.draft, mat.edges,
               both, mat.water, mat.gap)


def edge_image(mat: Mat, fx: bool, fy: bool):
    """(image edge, shear sign) of each connector: a row connector's ends swap under the
    x-mirror (its shear changes sign), a column connector's under the y-mirror."""
    e, im = mat.edges, image(mat, fx, fy)
    where = {(int(a), int(b)): k for k, (a, b) in enumerate(zip(e.a, e.b))}
    out, sign = [], []
    for a, b, d in zip(e.a, e.b, e.direction):
        swap = fx if d == ROW else fy
        out.append(where[(im[b], im[a]) if swap else (im[a], im[b])])
        sign.append(-1.0 if swap else 1.0)
    return np.array(out, int), np.array(sign)


def scales(mat: Mat, state) -> dict:
    """Physical scale of each field (a field that is zero by symmetry is compared with it):
    heave, rotations = heave / arm, forces = the total load, moments = forces * arm."""
    arm = max(mat.length.max(), mat.breadth.max())
    F, M1, M2 = mat.loads.generalized(mat.length, mat.breadth)
    force = np.abs(F).sum() + (np.abs(M1).sum() + np.abs(M2).sum()) / arm
    w = max(np.abs(state.heave).max(), 1e-300)
    return {"heave": w, "rotation": w / arm, "shear": force, "moment": force * arm}


def _close(a, b, what, ref=0.0):
    """|a - b| <= 1e-12 * the larger of their magnitudes and ``ref`` (the field's scale)."""
    scale = max(np.abs(a).max(initial=0.0), np.abs(b).max(initial=0.0), ref, 1e-300)
    assert np.abs(a - b).max(initial=0.0) <= 1e-12 * scale, what


@settings(max_examples=EXAMPLES)
@given(mat=mats(symmetric_twist=True), which=st.sampled_from(sorted(MIRRORS)))
def test_mat_is_symmetric_under_symmetric_loads(mat, which):
    fx, fy = MIRRORS[which]
    mat = symmetrized(mat, fx, fy)
    f = solve(mat).final
    sc = scales(mat, f)
    im = image(mat, fx, fy)
    ei, shear_sign = edge_image(mat, fx, fy)
    twist = -1.0 if fx != fy else 1.0       # a twist changes sign under one mirror
    _close(f.heave[im], f.heave, f"heave, {which}", sc["heave"])
    _close(f.pitch[im], (-1.0 if fx else 1.0) * f.pitch, f"pitch, {which}", sc["rotation"])
    _close(f.roll[im], (-1.0 if fy else 1.0) * f.roll, f"roll, {which}", sc["rotation"])
    for name in ("rotation", "moment"):
        v = getattr(f, name)
        _close(v[2 * ei], v[0::2], f"bending {name}, {which}", sc[name])
        _close(v[2 * ei + 1], twist * v[1::2], f"twist {name}, {which}", sc[name])
    _close(f.shear[ei], shear_sign * f.shear, f"shear, {which}", sc["shear"])
    assert np.array_equal(f.states[2 * ei], f.states[0::2])
    assert np.array_equal(f.states[2 * ei + 1], int(twist) * f.states[1::2])


@settings(max_examples=EXAMPLES)
@given(mat=mats(), seed=st.integers(0, 2 ** 32 - 1))
def test_mat_answer_does_not_depend_on_the_numbering(mat, seed):
    rng = np.random.default_rng(seed)
    order, edge_order = rng.permutation(mat.n), rng.permutation(mat.edges.size)
    a, b = solve(mat).final, solve(mat.renumbered(order, edge_order)).final
    sc = scales(mat, a)
    _close(b.heave, a.heave[order], "heave", sc["heave"])
    _close(b.pitch, a.pitch[order], "pitch", sc["rotation"])
    _close(b.roll, a.roll[order], "roll", sc["rotation"])
    slots = np.stack([2 * edge_order, 2 * edge_order + 1], 1).ravel()
    for name in ("rotation", "moment"):
        _close(getattr(b, name), getattr(a, name)[slots], name, sc[name])
    _close(b.shear, a.shear[edge_order], "shear", sc["shear"])
    assert np.array_equal(b.states, a.states[slots])
    assert np.array_equal(b.determined, a.determined[slots])
