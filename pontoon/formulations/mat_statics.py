"""Connector forces of a mat from its displacements: the minimum-norm choice, what statics fixes,
and the resultants across a cut (which statics always fixes).

The displacements u of a rigid-module mat are unique; the moments of locked slots and the
connector shears are the multipliers of K u + G^T lam = f.  Around a closed loop of locked
connectors G has dependent rows and lam is not unique.  ``connector_forces`` returns the
minimum-norm lam (of shears and moments / scale, pontoon.formulations.rigid_mat) with
G^T lam = f - K u, and per slot whether its moment is determined: lam_i is determined iff the
unit vector e_i is orthogonal to the null space of G^T, tested on two random null-space vectors
(pontoon.formulations.schur.SchurSolve.null_probe).  ``cut_resultants`` gives the force and the
two moments that all connectors crossing a straight cut pass, which are unique.
"""
from __future__ import annotations

import numpy as np

from pontoon.formulations.rigid_mat import RigidMat
from pontoon.model.mat import BENDING, COLUMN, ROW, TWIST
from pontoon.model.states import FREE, SPRING

DETERMINED = 1e-8


def connector_forces(model: RigidMat, u: np.ndarray, mode: np.ndarray, compliance: np.ndarray,
                     load_factor: float = 1.0):
    """(moment per slot, shear per connector, determined per slot, residual) for the
    displacements ``u`` (3n) with the slots in ``mode``: the minimum-norm forces
    (RigidMat.forces); residual is the largest out-of-balance generalized force
    |f - K u - G^T lam| relative to max|f| (round-off when u is an equilibrium state)."""
    mode = np.asarray(mode)
    moment, shear, null = model.forces(u, mode, compliance, load_factor, probes=2)
    out = model.f * load_factor - model.kdiag * u - model.slot_rows.T @ moment \
        - model.heave_rows.T @ shear
    residual = float(np.abs(out).max()) / max(float(np.abs(model.f).max()) * abs(load_factor),
                                              1e-300)
    determined = np.ones(2 * model.E, bool)
    locked = np.flatnonzero((mode != FREE) & (mode != SPRING))
    if null.size:
        determined[locked] = np.abs(null[:, model.E:]).max(axis=0) <= DETERMINED
    return moment, shear, determined, residual


def cut_resultants(model: RigidMat, moment: np.ndarray, shear: np.ndarray, direction: int,
                   after: int) -> tuple[float, float, float]:
    """What the connectors across a straight cut pass from one side to the other: the cut after
    column ``after`` (``direction`` ROW: the row connectors between columns after and after+1)
    or after row ``after`` (COLUMN).  Returns (force, moment about the cut line, moment about
    the line across it through the origin): the sum of the shears, the sum of the bending
    moments, and the sum of the twist moments plus each shear times its position along the cut.
    Statics of either side fixes all three, whatever the individual moments."""
    mat = model.mat
    e = mat.edges
    pos = mat.column if direction == ROW else mat.row
    on = np.flatnonzero((e.direction == direction) & (pos[e.a] == after))
    x, y = mat.centres()
    along = y if direction == ROW else x
    return (float(shear[on].sum()), float(moment[2 * on + BENDING].sum()),
            float((moment[2 * on + TWIST] + shear[on] * along[e.a[on]]).sum()))


def side_resultants(model: RigidMat, u: np.ndarray, direction: int, after: int,
                    load_factor: float = 1.0) -> tuple[float, float, float]:
    """The same three resultants from statics of the side before the cut alone (its loads minus
    its buoyancy), independent of any multiplier: force, moment about the cut line, moment
    about the line across it."""
    mat = model.mat
    x, y = mat.centres()
    pos = mat.column if direction == ROW else mat.row
    side = pos <= after
    net = (model.f * load_factor - model.kdiag * u).reshape(-1, 3)[side]
    F, M1, M2 = net[:, 0], net[:, 1], net[:, 2]
    if direction == ROW:
        e = mat.edges
        cut = np.flatnonzero((e.direction == ROW) & (mat.column[e.a] == after))
        xc = (x[e.a[cut]] + model.arms[cut, 0]).mean() if cut.size else 0.0
        return float(F.sum()), float((M1 + F * (x[side] - xc)).sum()), \
            float((M2 + F * y[side]).sum())
    e = mat.edges
    cut = np.flatnonzero((e.direction == COLUMN) & (mat.row[e.a] == after))
    yc = (y[e.a[cut]] + model.arms[cut, 0]).mean() if cut.size else 0.0
    return float(F.sum()), float((M2 + F * (y[side] - yc)).sum()), float((M1 + F * x[side]).sum())


