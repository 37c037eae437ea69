"""An in-line chain as a mat of one row (DESIGN.md: "an in-line chain is a mat of one row").

Chain joint j (1..n-1, between modules j-1 and j) becomes connector j-1 along the row; its
bending slot is mat slot 2(j-1), its relative rotation and moment are the chain's phi_j, mu_j.
The chain's connection applies to both rotations of the connector (the roll of a chain under
loads in its own plane stays zero whatever the twist does).
"""
from __future__ import annotations

import numpy as np

from pontoon.errors import ValidationError
from pontoon.model.mat import ROW, Edges, Mat, MatConnection
from pontoon.model.mat_loads import MatLoads
from pontoon.model.structure import Structure


def mat_from_chain(structure: Structure) -> Mat:
    """The 1 x n mat of the chain ``structure`` (a symmetric half is mirrored to the whole first).

    Loads: centre forces and moments stay at the centres; a uniform load q (per length) becomes
    the pressure q/b; a joint force is a point load at the connector (x = -(L+gap)/2 on the
    module to the right of the joint, +(L+gap)/2 at the right free end); a joint moment is shared
    equally by the two modules at the joint, all of it to the module at a free end (as
    pontoon.model.structure.Loads states)."""
    if not isinstance(structure, Structure):
        raise ValidationError("structure", structure, "must be a chain Structure")
    s = structure.mirrored() if structure.symmetric_half else structure
    n, ld = s.n, s.loads
    L = np.array([m.length for m in s.modules])
    b = np.array([m.breadth for m in s.modules])
    edges = Edges.from_list([(j, j + 1, ROW, MatConnection.of(c, f"connections[{j + 2}]"))
                             for j, c in enumerate(s.connections)])
    moment = ld.centre_moments.copy()
    share = np.full(n + 1, 0.5)
    share[0], share[n] = 0.0, 1.0          # share of joint moment j that goes to module j-1
    moment += ld.joint_moments[1:] * share[1:] + ld.joint_moments[:-1] * (1 - share[:-1])
    j = np.flatnonzero(ld.joint_forces != 0)
    module = np.minimum(j, n - 1)
    x = np.where(j < n, -(L[module] + s.gap) / 2, (L[module] + s.gap) / 2)
    loads = MatLoads(n, force=ld.centre_forces.copy(), pitch_moment=moment,
                     pressure=ld.uniform / b, point_module=module, point_x=x,
                     point_y=np.zeros(len(j)), point_force=ld.joint_forces[j])
    return Mat(np.zeros(n, int), np.arange(n), L, b, np.array([m.height for m in s.modules]),
               np.array([m.draft for m in s.modules]), edges, loads, s.water, s.gap,
               notes=["mirrored from a symmetric half"] if structure.symmetric_half else [])
