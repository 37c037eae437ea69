"""pontoon/io/progress.py against its docstring: a line at most every ``interval`` seconds with
the events, the load factor and the rate; ``auto`` silent for a solve that ends within the
interval, ``always`` the start line at once, ``never`` nothing.  A hand-driven clock."""
from __future__ import annotations

import io

from pontoon.io.progress import Progress


class Clock:
    def __init__(self):
        self.t = 100.0

    def __call__(self):
        return self.t


def _run(mode: str, steps: list[tuple[float, int, float]], end: float) -> list[str]:
    out, clock = io.StringIO(), Clock()
    p = Progress(mode, interval=2.0, stream=out, clock=clock)
    p.start("9 modules")
    for t, events, lf in steps:
        clock.t = 100.0 + t
        p(events, lf)
    clock.t = 100.0 + end
    p.done(steps[-1][1] if steps else 0, 7)
    return out.getvalue().splitlines()


def test_never_prints_nothing_however_long_the_solve():
    assert _run("never", [(5.0, 10, 0.5), (10.0, 20, 0.9)], 12.0) == []


def test_auto_is_silent_for_a_solve_within_the_interval():
    assert _run("auto", [(0.5, 3, 0.2), (1.9, 6, 0.8)], 1.95) == []


def test_auto_prints_at_most_every_interval_then_the_end():
    lines = _run("auto", [(1.0, 2, 0.1), (2.5, 10, 0.25), (3.0, 12, 0.3), (5.0, 40, 0.8)], 6.0)
    assert lines == ["pontoon solve: solving 9 modules ...",
                     "pontoon solve: 10 events, load factor 0.2500, 4 events/s, 2 s",
                     "pontoon solve: 40 events, load factor 0.8000, 8 events/s, 5 s",
                     "pontoon solve: solved in 6.0 s: 40 events (7 events/s), 7 linear solves"]


def test_always_prints_the_start_at_once_and_the_end_of_a_short_solve():
    assert _run("always", [(0.5, 3, 0.2)], 1.0) == [
        "pontoon solve: solving 9 modules ...",
        "pontoon solve: solved in 1.0 s: 3 events (3 events/s), 7 linear solves"]


def test_a_callback_whose_solve_was_not_started_still_reports_from_its_construction():
    """Progress is the load path's callback: called before (or without) ``start`` it reports
    all the same, its clock running from construction and the solve unnamed (sample C's
    survivor progress.py:30, the name's default deleted: an AttributeError instead)."""
    out, clock = io.StringIO(), Clock()
    p = Progress("auto", interval=2.0, stream=out, clock=clock)
    clock.t = 102.5
    p(10, 0.25)
    lines = out.getvalue().splitlines()
    assert len(lines) == 2 and lines[0].startswith("pontoon solve: solving ")
    assert lines[1] == "pontoon solve: 10 events, load factor 0.2500, 4 events/s, 2 s"
