"""Multiplier rates of a mat whose locked loops make them not unique: the admissible choice.

With the active rows G (heave rows and locked slots, pontoon.formulations.rigid_mat) the
increment of the multipliers is any nu with G^T nu = f - K du (du, the displacement rate, is
unique).  Around a closed loop of locked connectors that set is nu0 + null(G^T), a choice.  The
load path keeps a locked set of slots while **some** set of multipliers in equilibrium with
the displacements has the right signs (a stop pushes: mu >= 0 at +e+, mu <= 0 at -e-): an
unlock must be decided by the displacements, not by one choice of multipliers (issue 10).  The
set of admissible totals at load factor lambda0 + t, {lam : G^T lam = r(lambda0 + t), signs},
does not depend on which admissible total the path carries now, so the rates are chosen here,
by a linear programme, to keep the carried total mu admissible as long as possible:

    maximise t   over (w, t),  0 <= t <= 1,
    subject to   G_U^T w = t G_U^T nu0_U               (w: the change of the multipliers U),
                 s_i (mu_i + w_i) >= 0                   (the sign-constrained rows of U),

U the rows whose multiplier statics does not fix (pontoon.formulations.schur: the support of
null(S)); the others are unique and keep nu0.  Then nu_U = w / t_max: the carried moments stay
admissible up to t_max and one of them reaches 0 exactly there, which is the first load factor
at which no admissible set exists with these slots locked (the set of admissible (t, lam) is a
polyhedron, so every t in [0, t_max] is admissible too); of the solutions at t_max, one that
keeps the other multipliers off 0 (``_spread``), so that only the slots that end the locked set
reach 0 there.  At t_max = 0 (the locked set cannot
go on at all: an event), a second programme picks the rates that the fewest sign conditions
contradict (least total violation over the rows at zero moment), so that the load path's
``resolve`` releases a slot only where keeping it is inconsistent with every admissible choice.

Both are solved by HiGHS's dual simplex (scipy.optimize.linprog, 'highs-ds'): a vertex, exact
to round-off, in the scaled units of the multipliers; the size is that of the undetermined rows
(the locked loops), not of the mat.
"""
from __future__ import annotations

import numpy as np
import scipy.sparse as sp
from scipy.optimize import linprog

from pontoon.errors import SingularSystemError
from pontoon.formulations.schur import independent_rows

#: a step shorter than this (in load factor) is no step: the locked set cannot go on.  The rates
#: of LP 1 are its vertex over t_max, and HiGHS meets the constraints only to its primal
#: feasibility tolerance (1e-7 in the scaled units, where the multipliers are ~1): below t_max =
#: 1e-7 that error, divided by t_max, is as large as the rates themselves.  At 1e-12 the 60 x 60
#: benchmark mat took t_max = 1.2e-8, rates 3e6 times the multipliers' scale (``_spread`` moves
#: the other multipliers off 0 by up to their scale, over t_max), a slot that the LP had kept
#: admissible reached 0 after 3.6e-12, was kept, stepped 0 and the path cycled (CyclingError at
#: load factor 0.8583 after 407 events).  With 1e-7 it completes (442 events).  The events of the
#: 5 x 5 to 30 x 30 benchmark mats are unchanged, bit for bit; the 40 x 40 mat has one event
#: fewer (289): slot 3246, in a locked loop, is no longer released at the tie at load factor
#: 0.6021042 on such amplified rates; the end displacements agree to 1.1e-14 and both end states
#: pass the QP check (tests/test_mat_rates_short_steps.py).
T_MIN = 1e-7
#: a carried multiplier within ZERO (relative to the multipliers' scale) of 0 is at zero (the
#: programme balances the multipliers to ~1e-9 of their scale, measured)
ZERO = 1e-9
#: HiGHS's default tolerances (1e-7, in the scaled units); its vertices balance to 1e-9 of
#: the multipliers' scale (measured on the 40 x 40 benchmark mat)
OPTIONS: dict = {}


def admissible_rates(G: sp.csr_matrix, nu0: np.ndarray, sign: np.ndarray, lam: np.ndarray,
                     rows: np.ndarray) -> tuple[np.ndarray, float]:
    """The rates nu (one per active row of ``G``) with G^T nu = G^T nu0 that keep the carried
    multipliers ``lam`` admissible longest (see the module docstring), and t_max.

    ``sign``: per active row the sign its total multiplier must keep (+1, -1; 0: any sign, as
    heave rows and rigid slots); ``rows``: the rows whose multiplier is not fixed by statics.
    Rows whose carried multiplier has the wrong sign already (a 'held' stop) are left free."""
    U = np.asarray(rows, dtype=np.int64)
    s = sign[U].astype(float)
    scale = max(float(np.abs(nu0[U]).max(initial=0.0)), float(np.abs(lam[U]).max(initial=0.0)),
                1e-300)
    carried = s * lam[U] / scale
    con = np.flatnonzero((s != 0) & (carried >= -ZERO))
    if con.size == 0:
        return nu0, np.inf
    At = G[U].T.tocsr()
    At = At[np.flatnonzero(np.diff(At.indptr))]
    # the equilibrium of a locked cluster as a whole is implied by its modules' (a rigid-body
    # motion of the cluster that U allows): drop such dependent rows, which HiGHS fails on
    At = At[independent_rows(At)]
    b = At @ (nu0[U] / scale)
    m, nU = At.shape
    # LP 1: maximise t; x = (w / scale, t)
    A_eq = sp.hstack([At, sp.csr_matrix(-b[:, None])], format="csr")
    A_ub = sp.csr_matrix((-s[con], (np.arange(con.size), con)), shape=(con.size, nU + 1))
    c = np.zeros(nU + 1)
    c[-1] = -1.0
    bounds = [(None, None)] * nU + [(0.0, 1.0)]
    res = linprog(c, A_ub=A_ub, b_ub=np.maximum(carried[con], 0.0), A_eq=A_eq, b_eq=np.zeros(m),
                  bounds=bounds, method="highs-ds", options=OPTIONS)
    if res.status != 0:
        raise SingularSystemError(f"mat multiplier rates: linear programme failed ({res.message})")
    t = float(res.x[-1])
    nu = nu0.copy()
    if t > T_MIN:
        x = _spread(At, b, s, carried, con, t) if t < 1.0 else None
        x = res.x if x is None else x
        nu[U] = x[:nU] / t * scale
        return nu, t
    # LP 2: the rates with the least violation at the rows at zero moment; x = (nu / scale, v)
    zero = con[carried[con] <= ZERO]
    k = zero.size
    A_eq = sp.hstack([At, sp.csr_matrix((m, k))], format="csr")
    A_ub = sp.hstack([sp.csr_matrix((-s[zero], (np.arange(k), zero)), shape=(k, nU)),
                      -sp.identity(k, format="csr")], format="csr")
    c = np.concatenate([np.zeros(nU), np.ones(k)])
    bounds = [(None, None)] * nU + [(0.0, None)] * k
    res = linprog(c, A_ub=A_ub, b_ub=np.zeros(k), A_eq=A_eq, b_eq=b, bounds=bounds,
                  method="highs-ds", options=OPTIONS)
    if res.status != 0:
        raise SingularSystemError(f"mat multiplier rates: linear programme failed ({res.message})")
    nu[U] = res.x[:nU] * scale
    return nu, 0.0


def _spread(At, b, s, carried, con, t_max: float) -> np.ndarray:
    """Among the solutions of LP 1 (t = ``t_max``), one whose sign-constrained
    multipliers stay as far from 0 as they can (each up to the multipliers' scale): LP 1's
    vertex may bring many of them to 0 at t_max together, though only those that every
    admissible set brings there (the ones that end the locked set) need to; the others would
    make a crowd of critical slots at the event.  x = (w / scale, t, slack per row); None if
    HiGHS does not solve it (then LP 1's vertex is used)."""
    m, nU = At.shape
    k = con.size
    A_eq = sp.hstack([At, sp.csr_matrix(-b[:, None]), sp.csr_matrix((m, k))], format="csr")
    A_ub = sp.hstack([sp.csr_matrix((-s[con], (np.arange(k), con)), shape=(k, nU)),
                      sp.csr_matrix((k, 1)), sp.identity(k, format="csr")], format="csr")
    c = np.concatenate([np.zeros(nU + 1), -np.ones(k)])
    bounds = [(None, None)] * nU + [(t_max, t_max)] + [(0.0, 1.0)] * k
    res = linprog(c, A_ub=A_ub, b_ub=np.maximum(carried[con], 0.0), A_eq=A_eq,
                  b_eq=np.zeros(m), bounds=bounds, method="highs-ds", options=OPTIONS)
    return res.x[:nU + 1] if res.status == 0 else None
