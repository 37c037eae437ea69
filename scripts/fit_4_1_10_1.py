#!/usr/bin/env python
"""Reconstruct the section 4.1.10.1 case for PONTOON (appendix G) and fit its unknown EI.

    python scripts/fit_4_1_10_1.py                    # scan every encoding, print the tables
    python scripts/fit_4_1_10_1.py --encoding whole-dist --ei 1.5   # one run, its events
    python scripts/fit_4_1_10_1.py --write DIR        # write the PONT.DAT of every encoding

Section 4.1.10.1 (thesis text lines 1425-1462, golden data ``golden/section_4_1_10_1.py``) gives
nine Table 2 pontoons (L 0.6 m, width 0.28 m, height 0.2 m, draft 0.03 m, hinged-rigid angle
0.011765 rad), 15 kg at the centre of pontoon 5, and the load factors R of six events; it does
not give EI, nor how the case was entered into PONTOON. The thesis's units are kgf, kg/m and
kgf/m^2 (section 4.1.10.2: K = 12000 for 12 m wide units, i.e. K = rho*g*b in kgf/m^2 with
rho*g = 1000 kgf/m^3), so here K = 1000 * 0.28 = 280 and the load is 15 (kgf).

The encodings (:data:`ENCODINGS`) are the ways PONTOON can take that case:

* ``whole-dist``: structure type 2 (whole), 10 joints, 9 members of 0.6 m, P(5) = 25 kg/m
  (15 kg spread over pontoon 5);
* ``whole-joint``: type 2, 10 joints, the 15 kg split 7.5 + 7.5 on joints 5 and 6 (the nodal
  equivalent of a centre point load on a pinned-pinned member);
* ``half-joint``: type 1 (symmetric half), 6 joints, 5 members, the axis of symmetry at the
  centre of pontoon 5: the last member is half a pontoon (line 56: LL = L / 2) and the half load
  7.5 kg is a joint load at the axis joint 6;
* ``half-dist``: type 1, 6 joints, P(5) = 25 kg/m on the half member (7.5 kg on 0.3 m), as
  Appendix H enters its full-scale example (9 joints, 8 members, P(8) on the half member 8).

``case_pont_dat(ei, encoding)`` gives the PONT.DAT text (PONTINPUT1's layout, appendix F lines
92-107) with E = ``ei`` and I = 1, so that EI(I) = EE * AI(I) (line 58) is ``ei`` (kgf m^2).
``port_events(pont_dat)`` runs the legacy port and returns its load cycles in the whole
structure's joint numbering (a half structure's joint j stands for joints j and 11 - j),
``score(cycles)`` compares them with the golden steps, ``scan(encoding)`` fits EI.

What is compared, per cycle S = 1..6 against step S of the thesis:
  * R: the cumulative load factor that pont.out prints for cycle S (line 98, R(S) after line 97
    adds R(S-1)), rounded half-up to the 4 decimals of the thesis ("0.0775"; "1" for step 6);
  * the events: the set of (joint, lock|unlock, direction) of the cycle's screen messages
    (lines 187-205); for an unlock, direction is the lock the joint leaves (the thesis does not
    print it: golden ``direction_printed`` False), and the port's stop message is kept aside.
"""
from __future__ import annotations

import argparse
import math
import re
import sys
import time
from dataclasses import dataclass
from decimal import ROUND_HALF_UP, Decimal
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from golden import section_4_1_10_1 as golden  # noqa: E402
from legacy import pontoon as port  # noqa: E402

__all__ = ["ENCODINGS", "Encoding", "Cycle", "Score", "case_pont_dat", "port_events", "score",
           "golden_cycles", "scan", "BEST", "LENGTH", "K_FOUNDATION", "LOCK_ANGLE", "LOAD"]

#: Table 2 (thesis line 1437-1445)
LENGTH = 0.6             # m, pontoon length
WIDTH = 0.28             # m
LOCK_ANGLE = "0.011765"  # rad, Table 2 "Hinged-Rigid angle"
#: foundation modulus rho*g*b = 1000 kgf/m^3 * 0.28 m (kgf/m per m of length)
K_FOUNDATION = 280.0
#: line 1431: 15 kg at the centre of pontoon 5
LOAD = 15.0


@dataclass(frozen=True)
class Encoding:
    """One way of entering the section 4.1.10.1 case into PONT.DAT.

    ``m0``: structure type (line 7; 1 symmetric half, 2 whole); ``n``: joints; ``load``:
    'dist' (P of the loaded member, kg/m) or 'joint' (AF of the loaded joints, kg).
    """

    name: str
    m0: int
    n: int
    load: str
    text: str

    @property
    def half(self) -> bool:
        return self.m0 == 1


ENCODINGS: dict[str, Encoding] = {e.name: e for e in (
    Encoding("whole-dist", 2, 10, "dist",
             "type 2 whole, 10 joints, 9 members 0.6 m, P(5) = 25 kg/m"),
    Encoding("whole-joint", 2, 10, "joint",
             "type 2 whole, 10 joints, 9 members 0.6 m, F(5) = F(6) = 7.5 kg"),
    Encoding("half-joint", 1, 6, "joint",
             "type 1 half, 6 joints, 5 members (member 5 = 0.3 m half pontoon), F(6) = 7.5 kg "
             "at the axis"),
    Encoding("half-dist", 1, 6, "dist",
             "type 1 half, 6 joints, 5 members (member 5 = 0.3 m half pontoon), P(5) = 25 kg/m"),
)}


def _num(x: float) -> str:
    """A number as a user types it into PONTINPUT1 (shortest repr; QuickBASIC VAL reads it)."""
    s = repr(float(x))
    if s.endswith(".0"):
        s = s[:-2]
    return s


def case_pont_dat(ei: float, encoding: str = "whole-dist", k: float = K_FOUNDATION,
                  load: float = LOAD, lock_angle: str = LOCK_ANGLE) -> str:
    """PONT.DAT text of the section 4.1.10.1 case in ``encoding`` with bending stiffness ``ei``.

    Layout of PONTINPUT1 (appendix F lines 93-107, as legacy/cases/appendix_h/PONT.DAT), CR LF
    line ends. E = ``ei`` and constant I = 1 (EI(I) = EE * AI(I), PONTOON line 58), constant K =
    ``k``, T1 = T2 = ``lock_angle``, L = 0.6; load codes M6 M7 M8 M9 M10 = 1 0 0 0 1 (variable
    distributed loads) or 0 1 0 0 0 (joint forces). ``load`` is the whole structure's total (kg).
    """
    if encoding not in ENCODINGS:
        raise ValueError(f"encoding: {encoding!r} is not one of {sorted(ENCODINGS)}")
    if not (ei > 0 and math.isfinite(ei)):
        raise ValueError(f"ei: {ei!r} must be a positive finite number (kgf m^2)")
    e = ENCODINGS[encoding]
    lines = [f" {e.m0}            ; Structure type",
             f" {e.n}            ; Number of Nodes",
             f" {_num(ei)}  ; Modulus of Elasticity",
             " 1            ; IF=1 Constant I ELSE variable I",
             " 1 ",
             " 1            ; IF=1 Constant K ELSE variable I",
             f" {_num(k)} ",
             f" {lock_angle}      ; Positive Rigid Rotation",
             f" {lock_angle}      ; Negative Rigid Rotation",
             f" {_num(LENGTH)}           ; Member Lengths"]
    if e.load == "dist":
        lines.append(" 1             0             0             0             1 ")
    else:
        lines.append(" 0             1             0             0             0 ")
    lines.append("; Load-Codes: Distributed; joint-Moment-& Forces")
    p = load / LENGTH            # kg/m over pontoon 5 (25 for 15 kg)
    if e.load == "dist":
        for i in range(1, e.n):
            lines.append(f" {_num(p) if i == 5 else '0'} ")
    else:
        for i in range(1, e.n + 1):
            if e.half:
                v = load / 2 if i == e.n else 0.0          # half the load at the axis joint
            else:
                v = load / 2 if i in (5, 6) else 0.0       # nodal equivalent on joints 5 and 6
            lines.append(f" {_num(v)} ")
    return "\r\n".join(lines) + "\r\n"


# ------------------------------------------------------------------------------------------
# the port's event sequence
# ------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class Cycle:
    """One load cycle of the port: cumulative R (pont.out line 98, as printed), the events
    (joint, 'lock'|'unlock', direction) in the whole numbering, and the screen messages."""

    r_text: str
    events: frozenset
    messages: tuple[str, ...]

    @property
    def r(self) -> Decimal:
        return Decimal(self.r_text.replace("D", "E"))

    def r4(self) -> Decimal:
        """R rounded half-up to 4 decimals (the thesis's printed digits)."""
        return self.r.quantize(Decimal("0.0001"), rounding=ROUND_HALF_UP)


_MSG = re.compile(r"JOINT\s*(\d+)\s*(IS LOCKED IN (NEGATIVE|POSITIVE) ROTATION|"
                  r"IS (NEGATIVE|POSITIVE) OPENED)")
_R_OUT = re.compile(r"R\(\s*(\d+)\s*\)=\s*(\S+)")


def _mirror(j: int, half: bool, n_whole: int = golden.N_JOINTS) -> tuple[int, ...]:
    return (j, n_whole + 1 - j) if half else (j,)


def _run_with_literals(pont_dat: str, arithmetic: str, literals: dict[str, float]):
    """The port with some printed decimal literals replaced (a what-if, not the printed program):
    a subclass overrides ``Pontoon.c`` for those literals only; everything else as ``run``."""
    class Patched(port.Pontoon):
        def c(self, text):
            if text in literals:
                return self.arith.num(float(literals[text]))
            return super().c(text)

    prog = Patched(pont_dat, masks="appendix-h", arithmetic=arithmetic)
    try:
        prog.program()
    except port._End:
        pass
    return prog.out.getvalue(), prog.scr.getvalue()


def port_events(pont_dat: str, arithmetic: str = "ieee",
                literals: dict[str, float] | None = None) -> list[Cycle]:
    """Run the legacy port on ``pont_dat`` and return its cycles (see :class:`Cycle`).

    The screen is cut at each "BEGINNING THE CYCLE(" (line 62); each cycle's joint messages
    (lines 187-205) are its events; the joint states are followed from all-hinged so that an
    unlock records the lock it leaves. pont.out's "R( S )=" lines give the cumulative R. A run
    that ends in a BASIC error or never ends raises the port's exception. ``literals`` (a
    what-if): printed decimal literals to replace, e.g. ``{".01524": 16 / 105}``.
    """
    half = pont_dat.lstrip().startswith("1")
    if literals:
        out, screen = _run_with_literals(pont_dat, arithmetic, literals)
    else:
        out, screen = port.run(pont_dat, masks="appendix-h", arithmetic=arithmetic)
    r_texts = [m.group(2) for m in _R_OUT.finditer(out)]
    chunks = screen.split("BEGINNING THE CYCLE(")[1:]
    state: dict[int, str] = {}
    cycles = []
    for idx, chunk in enumerate(chunks):
        events, msgs = set(), []
        for m in _MSG.finditer(chunk):
            j = int(m.group(1))
            msgs.append(m.group(0))
            for jw in _mirror(j, half):
                if m.group(3):
                    d = m.group(3).lower()
                    events.add((jw, "lock", d))
                    state[jw] = d
                else:
                    events.add((jw, "unlock", state.pop(jw, "none")))
        if idx < len(r_texts):
            cycles.append(Cycle(r_texts[idx], frozenset(events), tuple(msgs)))
    return cycles


def golden_cycles() -> list[tuple[Decimal, frozenset]]:
    """The thesis's steps 1-6 as (R, event set) in the same terms as :class:`Cycle`."""
    res = []
    for s in golden.steps():
        if s.r is None:
            continue
        res.append((s.r, frozenset((e.joint, e.action, e.direction) for e in s.events)))
    return res


@dataclass(frozen=True)
class Score:
    """How far a run matches the thesis, step by step (1-6).

    The port runs the whole structure asymmetrically (its printed coefficients differ between
    mirror-image subroutines, e.g. .01524 in line 329 against .1524 in line 359), so a pair of
    mirror joints that the thesis reports as one event can come in two consecutive cycles. Steps
    are therefore matched to *groups* of consecutive port cycles: a group is the shortest run of
    cycles whose events together are the step's event set (all its events, nothing else); its R
    is the cumulative R of its last cycle. Alignment stops at the first step no group matches.

    ``r_match[k]`` / ``event_match[k]``: step k+1's R (4 decimals) / event set is matched;
    ``groups``: the port cycles (1-based) of each matched step; ``strict_r``: step k+1's R
    against cycle k+1's R, one cycle per step (no grouping).
    """

    r_match: tuple[bool, ...]
    event_match: tuple[bool, ...]
    groups: tuple[tuple[int, ...], ...]
    strict_r: tuple[bool, ...]
    n_cycles: int

    @property
    def n_r(self) -> int:
        return sum(self.r_match)

    @property
    def n_events(self) -> int:
        return sum(self.event_match)

    @property
    def n_strict(self) -> int:
        return sum(self.strict_r)

    @property
    def prefix(self) -> int:
        """Steps matched in full (R and events) from step 1 on, before the first miss."""
        k = 0
        for a, b in zip(self.r_match, self.event_match):
            if not (a and b):
                break
            k += 1
        return k

    @property
    def paired(self) -> int:
        """Matched steps whose mirror pair came in one cycle, as the thesis prints them."""
        return sum(1 for g in self.groups if len(g) == 1)

    @property
    def key(self) -> tuple[int, int, int, int]:
        return (self.n_r, self.n_events, self.prefix, self.paired)


def _q4(x: Decimal) -> Decimal:
    return x.quantize(Decimal("0.0001"), rounding=ROUND_HALF_UP)


def score(cycles: list[Cycle]) -> Score:
    """Compare the port's cycles with the golden steps (see :class:`Score`)."""
    g = golden_cycles()
    rm, em, groups = [], [], []
    pos = 0
    aligned = True
    for gr, gev in g:
        got: set = set()
        start = pos
        while aligned and pos < len(cycles) and got < gev:
            got |= cycles[pos].events
            pos += 1
            if not got <= gev:
                break
        if aligned and got == gev:
            groups.append(tuple(range(start + 1, pos + 1)))
            em.append(True)
            rm.append(cycles[pos - 1].r4() == _q4(gr))
        else:
            aligned = False
            em.append(False)
            rm.append(False)
    strict = tuple(k < len(cycles) and cycles[k].r4() == _q4(gr) for k, (gr, _) in enumerate(g))
    return Score(tuple(rm), tuple(em), tuple(groups), strict, len(cycles))


def evaluate(ei: float, encoding: str, arithmetic: str = "ieee") -> tuple[Score, list[Cycle]]:
    """Score of one EI; a run that fails (error, no end) scores nothing."""
    try:
        cyc = port_events(case_pont_dat(ei, encoding), arithmetic=arithmetic)
    except (port.PontoonError, port.NonTermination):
        cyc = []
    return score(cyc), cyc


# ------------------------------------------------------------------------------------------
# the EI fit
# ------------------------------------------------------------------------------------------

def step_r(cycles: list[Cycle], k: int) -> float | None:
    """R at the end of step k+1 (the last cycle of its matched group), None if not aligned."""
    sc = score(cycles)
    if k < len(sc.groups):
        return float(cycles[sc.groups[k][-1] - 1].r)
    return None


def scan(encoding: str, lo: float = 1e-3, hi: float = 1e7, per_decade: int = 10,
         arithmetic: str = "ieee", bisect_steps: int = 30, fine_decades: float = 0.5,
         fine_per_decade: int = 200) -> dict:
    """Fit EI for ``encoding``: a log grid, bisection of the rounding edges, a fine grid.

    1. A log grid of ``per_decade`` points per decade over [lo, hi].
    2. For each step S (but the last, R = 1), wherever the step's R (:func:`step_r`) crosses an
       edge of its golden rounding interval [g - 5e-5, g + 5e-5) between two grid points, the
       crossing is bisected in log EI; the midpoints of the pieces between all edges found are
       run too.
    3. A fine log grid (``fine_per_decade``) of +-``fine_decades`` around the best point so far:
       the port's path is erratic in EI (a mirror pair's order flips from one EI to the next,
       see docs/section-4.1.10.1.md), so bisection alone does not find every matching EI.
    The best is the largest :attr:`Score.key` (R matches, event matches, prefix, pairs in one
    cycle), ties broken towards the smaller EI. Returns the best, every run, the grid, edges.
    """
    g = golden_cycles()
    n = int(round(math.log10(hi / lo) * per_decade))
    grid = [lo * (hi / lo) ** (i / n) for i in range(n + 1)]
    runs: dict[float, tuple[Score, list[Cycle]]] = {}

    def ev(x: float):
        if x not in runs:
            runs[x] = evaluate(x, encoding, arithmetic)
        return runs[x]

    for x in grid:
        ev(x)
    edges = []
    for k, (gr, _) in enumerate(g):
        if gr == 1:
            continue
        bounds = (float(gr) - 5e-5, float(gr) + 5e-5)
        for a, b in zip(grid, grid[1:]):
            ra, rb = step_r(ev(a)[1], k), step_r(ev(b)[1], k)
            if ra is None or rb is None:
                continue
            for edge in bounds:
                if (ra - edge) * (rb - edge) < 0:
                    x0, x1, r0 = a, b, ra
                    for _ in range(bisect_steps):
                        xm = math.sqrt(x0 * x1)
                        rm = step_r(ev(xm)[1], k)
                        if rm is None:
                            break
                        if (r0 - edge) * (rm - edge) < 0:
                            x1 = xm
                        else:
                            x0, r0 = xm, rm
                    edges.extend((x0, x1))
    pts = sorted(set(edges))
    for a, b in zip(pts, pts[1:]):
        ev(math.sqrt(a * b))

    def best_of() -> float:
        return max(runs, key=lambda x: (runs[x][0].key, -x))

    centre = best_of()
    m = int(2 * fine_decades * fine_per_decade)
    for i in range(m + 1):
        ev(centre * 10 ** (-fine_decades + i / fine_per_decade))
    best = best_of()
    return {"encoding": encoding, "best_ei": best, "best": runs[best], "runs": runs,
            "grid": grid, "edges": pts}


def match_intervals(res: dict) -> dict[int, list[tuple[float, float]]]:
    """For each R match count, the EI ranges (among the evaluated points) that reach it."""
    runs = res["runs"]
    xs = sorted(runs)
    out: dict[int, list[tuple[float, float]]] = {}
    start = None
    for i, x in enumerate(xs):
        m = runs[x][0].n_r
        if start is None or runs[xs[start]][0].n_r != m:
            start = i
        if i + 1 == len(xs) or runs[xs[i + 1]][0].n_r != m:
            out.setdefault(m, []).append((xs[start], x))
    return out


def describe(cycles: list[Cycle]) -> str:
    """The cycles as text: R (printed), R to 4 d.p., events."""
    rows = []
    for s, c in enumerate(cycles, 1):
        ev = ", ".join(f"{j} {a}{'' if a == 'lock' else ' from'} {d}"
                       for j, a, d in sorted(c.events))
        rows.append(f"  cycle {s}: R = {c.r_text:<24} ({c.r4()})  {ev}")
    return "\n".join(rows)


def first_of_pair(cycles: list[Cycle]) -> int | None:
    """The joint PONTOON picked first in cycle 2 (5 or 6), None if cycle 2 is not that lock.

    Joints 5 and 6 reach the positive stop at the same R up to round-off (mirror images);
    line 178 keeps the first strictly smaller P1, so round-off decides which is SS (its message
    comes first, line 189) and which is locked by the tolerance of lines 197-205. The two orders
    apply different printed subroutines to member 5 (14 then 17, or 16 then 15), which differ
    by their wrong literals, and the paths part from cycle 3 on.
    """
    if len(cycles) < 2 or not cycles[1].messages:
        return None
    m = re.match(r"JOINT\s*(\d+)\s*IS LOCKED IN POSITIVE", cycles[1].messages[0])
    return int(m.group(1)) if m else None


def branches(ei: float, encoding: str = "whole-dist", arithmetic: str = "ieee",
             tries: int = 40) -> dict[int | None, tuple[float, Score, list[Cycle]]]:
    """Both round-off branches near ``ei``: EI * (1 + k 1e-9), k = 0, 1, ..., until a run with
    joint 5 first and one with joint 6 first in cycle 2 are found (:func:`first_of_pair`).
    A relative change of 1e-9 in EI moves every R by far less than the printed 4th decimal, so
    each branch's R values are those of ``ei``; only the tie-break differs."""
    out: dict = {}
    for k in range(tries):
        x = ei * (1 + k * 1e-9)
        sc, cyc = evaluate(x, encoding, arithmetic)
        out.setdefault(first_of_pair(cyc), (x, sc, cyc))
        if 5 in out and 6 in out:
            break
    return out


def step_r_texts(sc: Score, cycles: list[Cycle]) -> list[str]:
    """R (4 d.p.) at the end of each matched step, '-' past the alignment."""
    res = [str(cycles[grp[-1] - 1].r4()) for grp in sc.groups]
    return res + ["-"] * (6 - len(res))


def sensitivity(encoding: str, eis, arithmetic: str = "ieee") -> list[dict]:
    """Per EI and per cycle-2 branch: the steps' R (4 d.p.) and the counts matched."""
    rows = []
    for ei in eis:
        for first, (x, sc, cyc) in sorted(branches(ei, encoding, arithmetic).items(),
                                          key=lambda kv: str(kv[0])):
            rows.append({"ei": ei, "first": first, "r": step_r_texts(sc, cyc), "n_r": sc.n_r,
                         "n_events": sc.n_events, "n_cycles": len(cyc)})
    return rows


def branch_windows(encoding: str = "whole-dist", first: int = 6, lo: float = 3e3,
                   hi: float = 5e4, per_decade: int = 100, arithmetic: str = "ieee",
                   bisect_steps: int = 12) -> dict[int, list[tuple[float, float]]]:
    """On the round-off branch ``first`` (joint locked first in cycle 2), the EI intervals in
    [lo, hi] where each step's R rounds to the thesis's: step number -> [(from, to), ...].

    A log grid of ``per_decade`` points per decade, then each change between neighbours is
    bisected (``bisect_steps`` halvings in log EI, about 1e-5 relative for a 100-per-decade grid).
    On one branch each step's R is a smooth function of EI, so the edges are those of the
    printed rounding. Grid points where the branch is not found are skipped.
    """
    n = int(round(math.log10(hi / lo) * per_decade))

    def matches(ei: float):
        br = branches(ei, encoding, arithmetic)
        return br[first][1].r_match if first in br else None

    pts = []
    for i in range(n + 1):
        ei = lo * (hi / lo) ** (i / n)
        m = matches(ei)
        if m is not None:
            pts.append((ei, m))
    out: dict[int, list[tuple[float, float]]] = {}
    for k in range(6):
        ivs: list[tuple[float, float]] = []
        start = None
        for idx, (ei, m) in enumerate(pts):
            if m[k] and start is None:
                start = ei
                if idx > 0:                      # bisect the lower edge
                    x0, x1 = pts[idx - 1][0], ei
                    for _ in range(bisect_steps):
                        xm = math.sqrt(x0 * x1)
                        mm = matches(xm)
                        if mm is None:
                            break
                        x0, x1 = (x0, xm) if mm[k] else (xm, x1)
                    start = x1
            if start is not None and (not m[k] or idx == len(pts) - 1):
                end = ei if m[k] else pts[idx - 1][0]
                if not m[k]:                     # bisect the upper edge
                    x0, x1 = end, ei
                    for _ in range(bisect_steps):
                        xm = math.sqrt(x0 * x1)
                        mm = matches(xm)
                        if mm is None:
                            break
                        x0, x1 = (xm, x1) if mm[k] else (x0, xm)
                    end = x0
                ivs.append((start, end))
                start = None
        out[k + 1] = ivs
    return out


#: EIs of the sensitivity table (kgf m^2)
SENSITIVITY_EI = (1e2, 1e3, 3e3, 1e4, 1.3e4, 1.5e4, 1.7e4, 1.8e4, 2e4, 3e4, 1e5, 1e6)

#: the reconstruction committed as legacy/cases/section_4_1_10_1/PONT.DAT (see its README):
#: whole structure, P(5) = 25 kg/m, EI = 17000 kgf m^2 (5 of the 6 printed R, every event set,
#: in both the x87 and the IEEE model; the round-off branch with joint 6 first in cycle 2)
BEST = {"encoding": "whole-dist", "ei": 17000.0}
#: what the committed case matches (measured with x87 and ieee): R per step, events per step
BEST_R_MATCH = (True, True, False, True, True, True)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--encoding", choices=sorted(ENCODINGS), action="append")
    ap.add_argument("--ei", type=float, help="one run at this EI (kgf m^2) instead of a scan")
    ap.add_argument("--arithmetic", default="ieee", choices=port.ARITHMETICS)
    ap.add_argument("--lo", type=float, default=1e-3)
    ap.add_argument("--hi", type=float, default=1e7)
    ap.add_argument("--per-decade", type=int, default=10)
    ap.add_argument("--sensitivity", action="store_true",
                    help="print the EI sensitivity table (both cycle-2 branches) instead")
    ap.add_argument("--windows", action="store_true",
                    help="print, on the branch with joint 6 first in cycle 2, the EI range "
                         "where each step's R matches")
    ap.add_argument("--write", metavar="DIR", help="write PONT-<encoding>.DAT files (at --ei)")
    args = ap.parse_args(argv)
    encs = args.encoding or list(ENCODINGS)
    if args.write:
        d = Path(args.write)
        d.mkdir(parents=True, exist_ok=True)
        for e in encs:
            (d / f"PONT-{e}.DAT").write_bytes(case_pont_dat(args.ei or 1.0, e).encode("latin-1"))
        return 0
    print("thesis steps: " + " | ".join(
        f"{r} " + ",".join(f"{j}{a[0].upper()}{d[0]}" for j, a, d in sorted(ev))
        for r, ev in golden_cycles()))
    if args.windows:
        for e in encs:
            if not ENCODINGS[e].half:
                w = branch_windows(e, arithmetic=args.arithmetic)
                print(f"\n{e} ({args.arithmetic}), joint 6 first in cycle 2, EI 3e3..5e4 "
                      f"(grid 100 per decade, edges bisected):")
                for k, ivs in w.items():
                    span = ", ".join(f"[{a:.5g}, {b:.5g}]" for a, b in ivs) or "none"
                    print(f"  step {k}: R matches at EI in {span}")
        return 0
    if args.sensitivity:
        for e in encs:
            print(f"\n{e} ({args.arithmetic}): EI | first in cycle 2 | R of steps 1-6 | "
                  f"R matched | event sets matched | cycles")
            for row in sensitivity(e, SENSITIVITY_EI, args.arithmetic):
                print(f"  {row['ei']:>9g} | {row['first']} | {' '.join(row['r'])} | "
                      f"{row['n_r']} | {row['n_events']} | {row['n_cycles']}")
        return 0
    summary = []
    for e in encs:
        if args.ei:
            sc, cyc = evaluate(args.ei, e, args.arithmetic)
            print(f"{e} EI={args.ei:g} ({args.arithmetic}): R matches {sc.n_r}/6 "
                  f"{sc.r_match}, event sets {sc.n_events}/6, groups {sc.groups}, "
                  f"one-cycle-per-step R {sc.n_strict}/6")
            print(describe(cyc))
            continue
        t0 = time.time()
        res = scan(e, args.lo, args.hi, args.per_decade, args.arithmetic)
        sc, cyc = res["best"]
        x87 = evaluate(res["best_ei"], e, "x87")[0]
        n_runs = len(res["runs"])
        dt = time.time() - t0
        all6 = any(r[0].n_r == 6 for r in res["runs"].values())
        print(f"\n{e}: {ENCODINGS[e].text}")
        print(f"  {n_runs} runs in {dt:.1f} s; best EI = {res['best_ei']:.6g}: R matches "
              f"{sc.n_r}/6 {sc.r_match}, event sets {sc.n_events}/6, groups {sc.groups}; "
              f"x87 at that EI: R {x87.n_r}/6, events {x87.n_events}/6; "
              f"any EI with 6/6 R: {all6}")
        print(describe(cyc))
        for m, iv in sorted(match_intervals(res).items(), reverse=True)[:2]:
            print(f"  R matches {m} at EI in: " + ", ".join(f"[{a:.6g}, {b:.6g}]"
                                                           for a, b in iv[:8]))
        summary.append((e, res["best_ei"], sc.n_r, sc.n_events, x87.n_r, x87.n_events, all6))
    if summary:
        print("\nencoding | best EI | R matched (ieee) | event sets (ieee) | R (x87) | "
              "events (x87) | some EI matches all 6 R")
        for row in summary:
            print(" | ".join(str(v) if not isinstance(v, float) else f"{v:.6g}" for v in row))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
