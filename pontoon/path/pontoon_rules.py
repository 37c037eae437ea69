"""PONTOON's own event rules (appendix G, subroutine 3, lines 171-210), on the clean assembly.

For comparison only: with printed coefficients, the beam formulation plus these rules is the
legacy port of PONTOON (``tests/test_pontoon_vs_legacy_pontoon.py``), which shows that every other
difference between the clean solver and PONTOON comes from the rules.  The rules, each a quirk
of legacy/QUIRKS.md (PONTOON entries):

* the relative rotation of joint I is the chord rotation (line 176, entry 12)
  ``TT(I) = (y_I - y_(I+1))/L2 - (y_(I-1) - y_I)/L``, accumulated in ``T(I)`` for every interior
  joint, locked or not (each step keeps it as ``chord``; its ``phi`` is the end-slope
  difference, as on the physical path);
* the cycle's load factor is the smallest ``(T1 - T(I))/TT(I)`` or ``(T2 - T(I))/TT(I)`` above
  .000001 (single precision; lines 177-182); the joint that defines it toggles: a free joint
  locks, a locked one opens (lines 184-195), whichever limit it reached;
* every other joint whose ``T(I)`` is within RR of a limit (1E-5 free, 1E-6 locked, single) snaps
  to it and toggles too (lines 197-206, entry 11);
* when the load factors pass 1 the cycle is cut to 1 but its joint change is kept (line 196,
  entry 4);
* a joint moment acts only on a locked joint (the rotation row of a pinned joint is zeroed,
  lines 111-112, entry 3).
"""
from __future__ import annotations

import numpy as np

from pontoon.errors import CyclingError
from pontoon.model.chain import chain_slots, joint_modes
from dataclasses import dataclass

from pontoon.path.loadpath import Event, Path, Step



@dataclass
class ChordStep(Step):
    """A step of PONTOON's rules with ``chord``: the accumulated chord rotation T(I) per joint."""

    chord: np.ndarray | None = None


SINGLE_1E6 = float(np.float32(0.000001))
SINGLE_1E5 = float(np.float32(0.00001))


def pontoon_path(model, max_cycles: int = 1000) -> Path:
    """The load path of ``model`` (a BeamModules) by PONTOON's rules; see the module docstring."""
    st = model.structure
    n = st.n
    base = chain_slots(st)
    hr = base.hinged_rigid
    up = np.array([np.inf] + [c.lock_positive if c.lock_positive else np.inf
                              for c in st.connections] + [np.inf])
    lo = np.array([np.inf] + [c.lock_negative if c.lock_negative else np.inf
                              for c in st.connections] + [np.inf])
    t1, t2 = up, -lo
    states = np.zeros(n + 1, dtype=int)
    T = np.zeros(n + 1)
    phi, mu, vec = np.zeros(n + 1), np.zeros(n + 1), None
    path = Path()
    lam = 0.0
    Lr = model.L                 # element lengths (the half member of a symmetric half is L/2)
    model.moments_at_locked_only = True
    model.commit(joint_modes(st, states, base)[0])
    s1 = s2 = None
    for _ in range(max_cycles):
        mode, comp = joint_modes(st, states, base)
        inc = model.increment(mode, comp)
        path.solves += 1
        y = inc.vector[: n + 1]
        if vec is None:
            vec = np.zeros_like(inc.vector)
        TT = np.zeros(n + 1)
        TT[1:n] = (y[1:n] - y[2:]) / Lr[1:] - (y[:n - 1] - y[1:n]) / Lr[:-1]
        interior = np.arange(n + 1)
        interior = (interior >= 1) & (interior <= n - 1) & hr
        with np.errstate(divide="ignore", invalid="ignore"):
            p1 = np.where(interior, (t1 - T) / TT, np.nan)
            p2 = np.where(interior, (t2 - T) / TT, np.nan)
        # lines 177-182: a candidate lies in (.000001, XJ], XJ starting at 10^6; of equal ones
        # the last wins; S1, S2 keep the previous cycle's joint when there is none (QUIRK 10)
        ok1 = np.isfinite(p1) & (p1 > SINGLE_1E6) & (p1 <= 1e6)
        ok2 = np.isfinite(p2) & (p2 > SINGLE_1E6) & (p2 <= 1e6)
        xj = p1[ok1].min(initial=1e6)
        yj = p2[ok2].min(initial=1e6)
        if ok1.any():
            s1 = int(np.flatnonzero(ok1 & (p1 == xj))[-1])
        if ok2.any():
            s2 = int(np.flatnonzero(ok2 & (p2 == yj))[-1])
        if yj < xj:
            r, ss, limit = yj, s2, -1
        else:
            r, ss, limit = xj, s1, 1
        if ss is None:
            raise CyclingError("PONTOON's rules: no joint reaches a limit and none did before "
                               "(QUIRK 10: the program stops at line 213)")
        new = states.copy()
        changed = [(ss, limit)]
        new[ss] = 0 if states[ss] != 0 else limit
        cut = lam + r > 1.0
        if cut:
            r = 1.0 - lam
        T = T + r * TT
        for i in range(1, n):
            if i == ss or not hr[i]:
                continue
            rr = SINGLE_1E5 if new[i] == 0 else SINGLE_1E6
            for lim, sign in ((t2[i], -1), (t1[i], 1)):
                if abs(T[i] / lim - 1) < rr:
                    T[i] = lim
                    new[i] = sign if new[i] == 0 else 0
                    changed.append((i, sign))
        phi, mu, vec = phi + r * inc.phi, mu + r * inc.mu, vec + r * inc.vector
        lam += r
        for j, sign in changed:
            if new[j] != states[j]:
                text = "lock" if new[j] != 0 else "unlock"
                path.events.append(Event(lam, j, f"{text} {'+' if sign > 0 else '-'}"))
        states = new
        model.commit(joint_modes(st, states, base)[0])
        path.steps.append(ChordStep(lam, states.copy(), phi.copy(), mu.copy(), vec.copy(),
                                    T.copy()))
        if lam >= 1.0:
            return path
    raise CyclingError(f"PONTOON's rules: more than {max_cycles} cycles")
