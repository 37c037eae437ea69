"""pontoon.io.summary.summary's every stated number and word (docs/results.md), with stand-in
structure and result objects carrying non-degenerate values: units for g other than 9.81,
events sharing a load factor, an upward largest displacement, a hogging largest moment, ties
over more and fewer than five joints, notes and one or several warnings, the half and the
PONTOON rules flags.

The degenerate data this replaces: every summary test ran the thesis's table 1 (g = 9.81, a
downward largest displacement, one joint named, no notes), so a direction, a unit or a plural
could be flipped unseen.  Each expected line is written out by hand from the values below."""
from __future__ import annotations

from types import SimpleNamespace as NS

import numpy as np

from pontoon.io.summary import summary, units


def _final(w, mu, labels):
    return NS(displacement=np.array(w), moment=np.array(mu), labels=lambda: list(labels))


def _result(final, events=(), notes=(), coefficients="derived", solves=7):
    return NS(final=final, formulation="beams", coefficients=coefficients, solves=solves,
              events=[NS(load_factor=lf, joint=j, change=ch) for lf, j, ch in events],
              notes=list(notes))


def _structure(n, g=9.81, half=False):
    return NS(n=n, water=NS(g=g), symmetric_half=half)


def test_units_follow_g():
    assert units(_structure(3, 9.80665)) == ("m", "N")      # standard gravity is SI
    assert units(_structure(3, 1.0)) == ("m", "kgf")         # the thesis's kgf units
    assert units(_structure(3, 9.7)) == ("length units", "force units")
    assert units(_structure(3, 2.0)) == ("length units", "force units")


def test_every_line_of_a_summary_with_an_upward_hogging_answer():
    labels = ["free end", "locked +", "open", "locked -", "free end"]
    final = _final([0.001, -0.004, 0.002, -0.0035, 0.0], [0.0, -12.5, 3.0, 12.0, 0.0], labels)
    events = [(0.25, 1, "lock +"), (0.25, 3, "lock -"), (0.5, 2, "unlock")]
    notes = ["warning: deck submerged at joint 2", "the path took 3 steps", "warning: x"]
    text = summary(_structure(4, g=1.0, half=True), _result(final, events, notes), "pontoon")
    assert text.splitlines() == [
        "beams, coefficients derived, PONTOON's event rules: 4 modules, 5 joints (a symmetric half)",
        "load path: 3 events at 2 load factors, 7 linear solves",
        "  load factor 0.250000  joint 2  lock +",
        "  load factor 0.250000  joint 4  lock -",
        "  load factor 0.500000  joint 3  unlock",
        "end state (load factor 1): 2 free end, 1 open, 1 locked +, 1 locked -",
        "largest displacement: 0.004 m up, at joint 2 (locked +)",
        "largest joint moment: 12.5 kgf m hogging, at joint 2 (locked +)",
        "note: the path took 3 steps",
        "2 validity warnings (on stderr and in the JSON notes): the answer lies outside the "
        "model's validity (docs/method.md section 10)"]


def test_ties_name_the_first_joint_and_list_up_to_five_others():
    labels = ["open"] * 8
    w = [0.0] + [0.003] * 7                  # joints 2..8 tied: joint 2 named, 5 others then ...
    mu = [0.0, 0.0, 0.0, 4.0, 0.0, 4.0, 0.0, 0.0]  # joints 4 and 6 tied, sagging
    text = summary(_structure(7, g=5.0), _result(_final(w, mu, labels), notes=["warning: y"]))
    lines = text.splitlines()
    assert lines[1] == "load path: 0 events at 0 load factors, 7 linear solves"
    assert lines[3] == ("largest displacement: 0.003 length units down, at joint 2 (open); the "
                        "same at joints 3, 4, 5, 6, 7 ...")
    assert lines[4] == ("largest joint moment: 4 force units length units sagging, at joint 4 "
                        "(open); the same at joint 6")
    assert lines[5].startswith("1 validity warning (on stderr")


def test_a_path_with_every_joint_free_has_no_largest_moment():
    final = _final([0.0, 0.002, 0.0], [0.0, 0.0, 0.0], ["free end", "hinged", "free end"])
    lines = summary(_structure(2), _result(final, coefficients="n/a")).splitlines()
    assert lines[0] == ("beams, coefficients n/a (rigid modules have no element coefficients): "
                        "2 modules, 3 joints")
    assert lines[-1] == "largest joint moment: 0 (every joint is free)"
    assert lines[-3] == "end state (load factor 1): 2 free end, 1 hinged"


def test_a_residual_is_stated_to_12_decimals_of_a_metre():
    """summary.residual_m / residual_text (RESIDUAL_PLACES = 12, their docstrings): round-off
    below half of 1e-12 m reads as 0 and "within 1e-12 m"; anything larger keeps 2 digits."""
    from pontoon.io.summary import RESIDUAL_PLACES, residual_m, residual_text
    assert RESIDUAL_PLACES == 12
    assert residual_m(4.9e-13) == 0.0 and residual_m(-4.9e-13) == 0.0
    assert residual_m(1.6e-12) == 2e-12 and residual_m(3.21e-5) == 3.21e-05
    assert residual_text(4.9e-13) == "within 1e-12 m"
    assert residual_text(0.0) == "within 1e-12 m"
    assert residual_text(3.2e-05) == "within 3.2e-05 m"
    assert residual_text(1.6e-12) == "within 2.0e-12 m"
