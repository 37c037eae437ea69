"""The summary that ``pontoon solve`` prints on stdout: a few lines a person reads, whatever the
size of the structure (the JSON holds everything; docs/results.md).

Units: pontoon keeps the input's units.  The summary names them when the water says which
system they are in (g = 9.81: SI, lengths in m and forces in N; g = 1: the thesis's kgf units,
lengths in m and forces in kgf), and says "length units of the input" otherwise.
"""
from __future__ import annotations

from collections import Counter

import numpy as np

from pontoon.model.results import Result
from pontoon.model.states import JOINT_STATES
from pontoon.model.structure import Structure

#: the events are listed one per line up to this many; beyond it only the first and last few
EVENT_LINES = 12


def units(structure: Structure) -> tuple[str, str]:
    """(length unit, force unit) as far as the water tells them."""
    g = structure.water.g
    if abs(g - 9.81) < 0.01:
        return "m", "N"
    if g == 1:
        return "m", "kgf"
    return "length units", "force units"


def _event(e) -> str:
    return f"  load factor {e.load_factor:.6f}  joint {e.joint + 1:d}  {e.change}"


#: decimals (of a metre) to which a report states a residual length: 1e-12 m, above the solver's
#: round-off on the thesis's metre-scale structures (its values are good to ~1e-13 of their
#: scale; the digits below differ between the fast and the full path)
RESIDUAL_PLACES = 12


def residual_m(x: float) -> float:
    """A residual length (m: a mirror asymmetry, a difference of two solutions) as a report
    states it, rounded to RESIDUAL_PLACES decimals: a round-off residual is 0 on either path."""
    return round(float(x), RESIDUAL_PLACES)


def residual_text(x: float) -> str:
    """``within 1e-12 m`` for a residual that rounds to 0 (round-off), else ``within 3.2e-05 m``."""
    r = residual_m(x)
    return f"within 1e-{RESIDUAL_PLACES} m" if r == 0 else f"within {r:.1e} m"


#: values within this fraction of the largest are tied (printed to 6 digits: a round-off
#: difference between mirror-image joints must not decide which one is named)
TIE = 1e-9


def largest(values: np.ndarray, absolute: bool = True) -> list[int]:
    """Indices of the largest value (of |value| if ``absolute``), the first one first, with every
    other one tied to it within ``TIE`` of its size: which of two mirror-image joints is named
    does not depend on round-off."""
    a = np.abs(values) if absolute else np.asarray(values, dtype=float)
    top = a.max(initial=-np.inf if not absolute else 0.0)
    return [int(i) for i in np.flatnonzero(a >= top - abs(top) * TIE)]


def _place(kind: str, tied: list[int], labels) -> str:
    j = tied[0]
    text = f"at {kind} {j + 1} ({labels[j]})"
    others = tied[1:]
    if others:
        text += f"; the same at {kind}{'s' if len(others) > 1 else ''} " + ", ".join(
            str(i + 1) for i in others[:5]) + (" ..." if len(others) > 5 else "")
    return text


def summary(structure: Structure, result: Result, rules: str = "physical") -> str:
    """The summary text (lines end with newlines)."""
    f = result.final
    length, force = units(structure)
    coef = result.coefficients
    lines = [f"{result.formulation}, coefficients {coef}"
             + (" (rigid modules have no element coefficients)" if coef == "n/a" else "")
             + (", PONTOON's event rules" if rules == "pontoon" else "")
             + f": {structure.n} modules, {structure.n + 1} joints"
             + (" (a symmetric half)" if structure.symmetric_half else "")]
    factors = len({round(float(e.load_factor), 12) for e in result.events})
    lines.append(f"load path: {len(result.events)} events at {factors} load factors, "
                 f"{result.solves} linear solves")
    events = result.events
    if len(events) <= EVENT_LINES:
        lines += [_event(e) for e in events]
    else:
        k = EVENT_LINES // 2
        lines += [_event(e) for e in events[:k]]
        lines.append(f"  ... {len(events) - 2 * k} more events (all of them: --json) ...")
        lines += [_event(e) for e in events[-k:]]
    labels = f.labels()
    counts = Counter(labels)
    order = [s for s in JOINT_STATES if s in counts] + sorted(set(counts) - set(JOINT_STATES))
    lines.append("end state (load factor 1): "
                 + ", ".join(f"{counts[s]} {s}" for s in order))
    w = np.asarray(f.displacement, float)
    tied = largest(w)
    j = tied[0]
    direction = "down" if w[j] >= 0 else "up"
    lines.append(f"largest displacement: {abs(w[j]):.6g} {length} {direction}, "
                 + _place("joint", tied, labels))
    mu = np.asarray(f.moment, float)
    tied = largest(mu)
    k = tied[0]
    if mu[k] == 0:
        lines.append("largest joint moment: 0 (every joint is free)")
    else:
        lines.append(f"largest joint moment: {abs(mu[k]):.6g} {force} {length} "
                     f"{'sagging' if mu[k] > 0 else 'hogging'}, " + _place("joint", tied, labels))
    warnings = [n for n in result.notes if n.startswith("warning:")]
    lines += [f"note: {n}" for n in result.notes if not n.startswith("warning:")]
    if warnings:
        lines.append(f"{len(warnings)} validity warning{'s' if len(warnings) > 1 else ''} (on "
                     "stderr and in the JSON notes): the answer lies outside the model's "
                     "validity (docs/method.md section 10)")
    return "\n".join(lines) + "\n"
