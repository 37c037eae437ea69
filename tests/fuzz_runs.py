"""The invariant of the input fuzz test (issue 12, "Must show") and the runs it judges.

One run is ``pontoon solve`` of a generated input (tests/fuzz_inputs.py), in this process
(:func:`run_in_process`) or as a real one (:func:`run_process`).  The invariant of one run
(:func:`check_run`):

- exit 0 with a valid, complete output: every asked-for file exists, the JSON parses and holds
  no NaN, the report ends with its last cycle's ``*****``; nothing on stderr; or
- exit 2 with one line on stderr, ``pontoon solve: error: FIELD = VALUE: RULE``, and no output
  file, not even a temporary one;
- never: another exit status, a traceback, a warning, a file left half, or more than
  :data:`TIME_LIMIT` seconds for a structure of up to 10**4 modules.  The time is the CPU time
  of the run (``time.process_time``; for a real process its children's CPU time): the machines
  this runs on are shared, and their wall-clock time measures the other users as much as pontoon.
  In-process, the CPU time numba spends compiling a kernel during the run (a one-off cost of
  the installation: its on-disk cache serves every later process) is measured apart
  (:func:`compile_clock`), kept in ``Run.compile_seconds`` and reported by the callers, and
  not counted against the limit; :func:`warm_up` compiles the kernels first, so that it is
  normally zero.  A real process is charged its whole CPU time, compile included.

Used by tests/test_fuzz_inputs.py (a few hundred examples under CI) and by
scripts/fuzz_inputs.py (10 000, recorded in docs/fuzz.md).
"""
from __future__ import annotations

import contextlib
import io
import json
import re
import tempfile
import time
import warnings
from dataclasses import dataclass, field
from pathlib import Path

TIME_LIMIT = 10.0
ERROR_LINE = re.compile(r"pontoon(?: solve)?: error: (?P<field>\S.*?) = (?P<value>.+?): (?P<rule>\S.*)\n")

@dataclass
class Run:
    """One ``pontoon solve``: its exit status, output, CPU seconds in all, warnings, and the
    CPU seconds of numba compiles within them (``compiled``: the compiled functions' names)."""
    argv: list[str]
    rc: int
    out: str
    err: str
    seconds: float
    warnings: list[str] = field(default_factory=list)
    compile_seconds: float = 0.0
    compiled: list[str] = field(default_factory=list)


@contextlib.contextmanager
def compile_clock():
    """The CPU seconds numba spends compiling inside the block, and what it compiled: yields a
    dict ``{"seconds": float, "functions": [qualified names]}`` filled in as compiles end.

    numba announces a compile (not a load from its on-disk cache) with its "numba:compile"
    event (numba.core.event; a compile nests the compiles of the kernels it calls: only the
    outermost is timed)."""
    from numba.core import event

    class Clock(event.Listener):
        def __init__(self):
            self.depth, self.start = 0, 0.0
            self.found = {"seconds": 0.0, "functions": []}

        def on_start(self, ev):
            if self.depth == 0:
                self.start = time.process_time()
            self.depth += 1
            self.found["functions"].append(getattr(ev.data["dispatcher"].py_func,
                                                   "__qualname__", "?"))

        def on_end(self, ev):
            self.depth -= 1
            if self.depth == 0:
                self.found["seconds"] += time.process_time() - self.start

    clock = Clock()
    with event.install_listener("numba:compile", clock):
        yield clock.found


def warm_up(complex_events: bool = True) -> float:
    """Compile the fast path's numba kernels (or load them from their on-disk cache) through
    each of their entry points, so that a one-off compile (about 80 s of CPU on a fresh clone of
    the shared machine) is not a case's cost; the CPU seconds it took.  Whether it covered what
    the runs reach is measured, not assumed: scripts/fuzz_inputs.py counts the runs during which
    numba still compiled (``compile_clock``).

    Each formulation (rigid modules, beams) runs the fast path (compiled from
    pontoon.path.interpreted.COMPILED_FROM joints up) on a chain whose events are all simple (the compiled loop,
    pontoon.path.fast_kernel.run) and on one that reaches the events the compiled loop leaves
    to loadpath's rules (``Engine.complex_event``: ties and held joints, which call the
    kernels' other entry points from Python); then, with numba
    loaded (which makes the full path use its compiled rules, loadpath._ufuncs), the full path
    of the examples.  Run 2 of docs/fuzz.md charged 47.6 s to a 200-module case because the
    warm-up had only the first kind.  ``complex_events=False`` leaves the second kind out (the
    test's session fixture: on a fresh clone it would add about 30 s of compiling to CI for
    entry points that the CI's few hundred examples seldom reach and tests/test_fast_path.py
    compiles anyway; a compile during a run is not charged to it)."""
    from pontoon.model import Connection, Loads, Module, Structure
    from pontoon.solver import solve
    t0 = time.process_time()
    n = 300
    simple = Structure.uniform(Module(3.0, 1.0, 0.4, 0.2, EI=1e4), n,
                               Connection.hinged_rigid(0.002), Loads(n, centre_forces=[50.0] * n))
    for formulation in ("rigid-modules", "beams"):
        solve(simple, formulation, keep_steps=False, path="fast")
    root = Path(__file__).resolve().parents[1]
    with tempfile.TemporaryDirectory(prefix="fuzz-warm-") as tmp:
        folder = Path(tmp)
        (folder / "case.toml").write_text(COMPLEX_EVENTS)
        runs = [run_in_process(["case.toml", *options, "--progress", "never"], folder)
                for options in ([], ["--formulation", "beams", "--json", "out.json"])
                if complex_events]
        runs += [run_in_process([str(root / "examples" / case), "--progress", "never"], folder)
                 for case in ("chain_hinged_rigid.toml", "beams_hinged_rigid.toml",
                              "chain_rigid.toml")]
    failed = [f"pontoon solve {' '.join(r.argv)}: exit {r.rc}: {r.err[:200]}" for r in runs
              if r.rc != 0]
    if failed:          # a warm-up that did not run warms nothing up
        raise RuntimeError("the warm-up failed: " + "; ".join(failed))
    return time.process_time() - t0


#: a 200-module hinged-rigid chain whose fast path meets ties and held joints (four
#: ``complex_event`` calls with rigid modules, four with beams): the case of docs/fuzz.md run 2
COMPLEX_EVENTS = """[water]
density = 11.33
g = 4.855

[module]
length = 1.0
breadth = 1.0
height = 0.08072
draft = 0.04723
EI = 1e4

[structure]
modules = 200

[connection]
kind = "hinged-rigid"
lock_positive = 0.01554
lock_negative = 0.001485

[loads]
centre_forces = { "199" = 1.0 }
joint_forces = { "29" = 1.0 }
"""


def run_in_process(argv: list[str], cwd: Path) -> Run:
    """``pontoon solve ARGV`` in this process, in folder ``cwd``, with every warning recorded."""
    import os

    from pontoon.cli import main
    out, err = io.StringIO(), io.StringIO()
    old = os.getcwd()
    t0 = time.process_time()
    with warnings.catch_warnings(record=True) as caught, compile_clock() as compiled:
        warnings.simplefilter("always")
        os.chdir(cwd)
        try:
            with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
                try:
                    rc = main(["solve", *argv])
                except SystemExit as exc:         # argparse refusing an option value
                    rc = exc.code if isinstance(exc.code, int) else 1
        finally:
            os.chdir(old)
    return Run(argv, rc, out.getvalue(), err.getvalue(), time.process_time() - t0,
               [f"{w.category.__name__}: {w.message} ({w.filename}:{w.lineno})" for w in caught],
               compiled["seconds"], compiled["functions"])


def run_process(argv: list[str], cwd: Path) -> Run:
    """``python -m pontoon.cli solve ARGV`` as a real process (warnings shown, as a user sees
    them: a warning is then text on stderr, which the invariant refuses)."""
    import os
    import subprocess
    import sys
    import resource
    t0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    env = dict(os.environ, PYTHONWARNINGS="always")
    proc = subprocess.run([sys.executable, "-m", "pontoon.cli", "solve", *argv], cwd=cwd,
                          capture_output=True, text=True, timeout=600, env=env)
    found = [line for line in proc.stderr.splitlines() if "Warning:" in line]
    t1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (t1.ru_utime - t0.ru_utime) + (t1.ru_stime - t0.ru_stime)
    return Run(argv, proc.returncode, proc.stdout, proc.stderr, cpu, found)


def check_run(run: Run, folder: Path, inputs: set[str], outputs: list[tuple[str, str]],
              n: int) -> list[str]:
    """The violations of the invariant by ``run`` (empty when it holds)."""
    bad = []
    if run.warnings:
        bad.append(f"warning: {run.warnings[0]}")
    if "Traceback" in run.err or "Traceback" in run.out:
        bad.append("traceback")
    if n <= 10_000 and run.seconds - run.compile_seconds > TIME_LIMIT:
        bad.append(f"took {run.seconds - run.compile_seconds:.1f} s of CPU for {n} modules"
                   + (f" (and {run.compile_seconds:.1f} s compiling)" if run.compile_seconds else ""))
    present = {str(p.relative_to(folder)) for p in folder.rglob("*") if p.is_file()} - inputs
    if run.rc == 0:
        # stderr may hold only the validity warnings of the model (pontoon.checks.validity:
        # "pontoon solve: module 3 ..."), which are part of a valid answer
        other = [line for line in run.err.splitlines() if not line.startswith("pontoon solve: ")
                 or "error" in line]
        if other:
            bad.append(f"exit 0 with stderr {run.err[:200]!r}")
        if not run.out:
            bad.append("exit 0 and nothing printed")
        for opt, rel in outputs:
            path = folder / rel
            if not path.is_file():
                bad.append(f"exit 0 but {opt} {rel} was not written")
            elif opt == "--json":
                try:
                    data = json.loads(path.read_text(), parse_constant=lambda c: 1 / 0)
                    if not isinstance(data, dict) or not data:
                        bad.append("--json is not a JSON object")
                except (ValueError, ZeroDivisionError):
                    bad.append("--json is not valid JSON (or holds NaN/Infinity)")
            elif not path.read_text().endswith("*****\n"):
                bad.append("--report does not end with its last cycle")
        extra = present - {rel for _, rel in outputs}
        if extra:
            bad.append(f"exit 0 left other files {sorted(extra)}")
    elif run.rc == 2:
        if not ERROR_LINE.fullmatch(run.err):
            bad.append(f"exit 2 without one 'field = value: rule' line: {run.err[:300]!r}")
        if present:
            bad.append(f"exit 2 but files were written: {sorted(present)}")
    else:
        bad.append(f"exit {run.rc}: {run.err[:300]!r}")
    return bad
