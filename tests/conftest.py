"""Shared fixtures: the oracle harness (compiled Fortran originals, pcbasic) and hypothesis profiles.

Locally a missing gfortran or pcbasic skips the oracle tests with a message that says how to
install it; when the ``CI`` environment variable is set the same situation fails the test instead.
"""
from __future__ import annotations

import os
from contextlib import contextmanager
from pathlib import Path

import pytest
from hypothesis import HealthCheck, settings

from legacy import oracle

# CI draws the same examples every run (derandomize), so that a red CI is reproducible and a
# green one is not luck; local runs draw fresh examples each time and find new cases.
settings.register_profile("ci", max_examples=200, deadline=None, derandomize=True,
                          print_blob=True, suppress_health_check=[HealthCheck.too_slow])
settings.register_profile("dev", max_examples=25, deadline=None,
                          suppress_health_check=[HealthCheck.too_slow])
# scripts/mutation_test.py: few examples, the same every run (a mutant's verdict is reproducible)
settings.register_profile("mutation", max_examples=15, deadline=None, derandomize=True,
                          suppress_health_check=[HealthCheck.too_slow])
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "ci" if os.environ.get("CI") else "dev"))

ROOT = Path(__file__).resolve().parents[1]
GOLDEN = ROOT / "golden"


def require_tool(tool: str) -> str:
    """Return the tool's path; skip (locally) or fail (under CI) when it is missing."""
    try:
        return oracle.tool_path(tool)
    except oracle.OracleUnavailable as exc:
        if os.environ.get("CI"):
            pytest.fail(f"{exc} (CI is set, so oracle tests may not be skipped)")
        pytest.skip(str(exc))


@pytest.fixture(scope="session")
def fortran_exes(tmp_path_factory) -> dict[str, Path]:
    """Each Fortran original of legacy/sources compiled once per session with gfortran -std=legacy."""
    require_tool("gfortran")
    outdir = tmp_path_factory.mktemp("fortran")
    return {name: oracle.compile_fortran(name, outdir) for name in oracle.FORTRAN_PROGRAMS
            if (oracle.SOURCES / f"{name}.f").exists()}


@pytest.fixture(scope="session")
def run_fortran(fortran_exes):
    """run_fortran(program, inputs, stdin) -> OracleRun for a compiled original."""
    def run(program: str, inputs: dict, stdin: str, timeout: float = 20.0) -> oracle.OracleRun:
        if program not in fortran_exes:
            pytest.fail(f"legacy/sources/{program}.f is missing")
        return oracle.run_fortran(fortran_exes[program], inputs, stdin, timeout)
    return run


@pytest.fixture(scope="session")
def run_basic():
    """run_basic(program, inputs, stdin) -> OracleRun under pcbasic."""
    require_tool("pcbasic")

    def run(program: str, inputs: dict, stdin: str = "", timeout: float = 120.0) -> oracle.OracleRun:
        return oracle.run_basic(program, inputs, stdin, timeout)
    return run


def _run_folder(tmp_path_factory) -> Path:
    """The temporary folder of the whole test run: under pytest-xdist the one every worker's
    own basetemp is in."""
    base = tmp_path_factory.getbasetemp()
    return base.parent if os.environ.get("PYTEST_XDIST_WORKER") else base


@contextmanager
def _one_worker_at_a_time(folder: Path, name: str):
    """An exclusive lock (fcntl) on ``folder/name.lock``, shared by the xdist workers."""
    import fcntl

    with open(folder / f"{name}.lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        try:
            yield
        finally:
            fcntl.flock(lock, fcntl.LOCK_UN)


@pytest.fixture(scope="session")
def reproduced_report(tmp_path_factory) -> Path:
    """The folder ``pontoon reproduce --out`` wrote, once per test run (about a minute).

    Under pytest-xdist each worker has its own session: the first worker to get here writes
    the report into the run's shared temporary folder under a lock, the others wait and reuse
    it (the recipe of pytest-xdist's documentation, with fcntl for the lock)."""
    from pontoon.cli import main

    shared = _run_folder(tmp_path_factory)
    out = shared / "repro" / "report"
    out.parent.mkdir(parents=True, exist_ok=True)
    with _one_worker_at_a_time(shared, "repro"):
        if not (out / "summary.json").exists():
            assert main(["reproduce", "--out", str(out)]) == 0
    return out


@pytest.fixture(scope="session")
def fast_path_kernels(tmp_path_factory) -> None:
    """The fast path's numba kernels compiled (or loaded from their on-disk cache) before a
    test that times a solve: the one-off compile of a fresh checkout (about a minute of CPU) is
    an installation cost, not a case's (docs/fuzz.md; tests/fuzz_runs.py's ``warm_up``, here
    without its complex-event cases).  One worker compiles under a lock, the others then load
    the cache."""
    import fuzz_runs

    with _one_worker_at_a_time(_run_folder(tmp_path_factory), "numba"):
        fuzz_runs.warm_up(complex_events=False)
