"""Progress of a long solve on stderr (``pontoon solve --progress``).

``Progress`` is the load path's ``progress`` callback (events so far, load factor): it prints a
line at most every ``interval`` seconds with the events, the load factor reached and the rate
(events per second), and a last line when the solve ends.  Mode ``auto`` (the default) stays
silent for a solve that ends within ``interval`` seconds, ``always`` prints the start line at
once, ``never`` prints nothing.
"""
from __future__ import annotations

import sys
import time
from typing import TextIO

MODES = ("auto", "always", "never")


class Progress:
    """Progress lines on ``stream``; see the module docstring."""

    def __init__(self, mode: str = "auto", interval: float = 2.0, stream: TextIO | None = None,
                 clock=time.monotonic) -> None:
        if mode not in MODES:
            raise ValueError(f"progress mode {mode!r}: must be one of {MODES}")
        self.mode, self.interval = mode, interval
        self.stream = stream or sys.stderr
        self.clock = clock
        self.started = self.last = clock()
        self.printed = False
        self.what = ""

    def _print(self, text: str) -> None:
        print(f"pontoon solve: {text}", file=self.stream, flush=True)
        self.printed = True

    def start(self, what: str) -> None:
        """A solve of ``what`` begins."""
        self.what = what
        self.started = self.last = self.clock()
        if self.mode == "always":
            self._print(f"solving {what} ...")

    def __call__(self, events: int, load_factor: float, *_ignored) -> None:
        """The load path reached ``load_factor`` after ``events`` events."""
        if self.mode == "never":
            return
        now = self.clock()
        if now - self.last < self.interval:
            return
        if not self.printed:
            self._print(f"solving {self.what} ...")
        elapsed = now - self.started
        self._print(f"{events} events, load factor {float(load_factor):.4f}, "
                    f"{events / max(elapsed, 1e-9):.0f} events/s, {elapsed:.0f} s")
        self.last = now

    def done(self, events: int, solves: int) -> None:
        """The solve ended; one line if anything was printed, or in mode 'always'."""
        elapsed = self.clock() - self.started
        if self.mode == "always" or (self.mode == "auto" and (self.printed
                                                              or elapsed >= self.interval)):
            self._print(f"solved in {elapsed:.1f} s: {events} events "
                        f"({events / max(elapsed, 1e-9):.0f} events/s), {solves} linear solves")
