"""The input fuzz test of issue 12: generated and mutated TOML case files, PONT.DATs and Fortran
inputs with command-line options through ``pontoon solve``; the invariant is
tests/fuzz_runs.py's :func:`check_run` (exit 0 with complete output, or exit 2 with one
``field = value: rule`` line and nothing written; no traceback, no warning, under 10 s).

The examples run in-process; a few run as real processes too.  The hypothesis profile sets the
number (tests/conftest.py: 25 locally, 200 under CI); ``scripts/fuzz_inputs.py --examples
10000`` runs many more and records the result in docs/fuzz.md.
"""
from __future__ import annotations

import subprocess
import sys
import tempfile
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import fuzz_inputs as F
import fuzz_runs as R


def _prepare(folder: Path, files: dict[str, str], outputs: list[tuple[str, str]]) -> list[str]:
    for name, text in files.items():
        (folder / name).write_bytes(text.encode("utf-8", "surrogatepass"))
    (folder / "sub").mkdir()
    return [x for opt, rel in outputs for x in (opt, rel)]


def _one(files: dict[str, str], argv: list[str], outputs, n: int, process: bool = False) -> None:
    with tempfile.TemporaryDirectory(prefix="fuzz-") as tmp:
        folder = Path(tmp)
        argv = argv + _prepare(folder, files, outputs) + ["--progress", "never"]
        run = R.run_process(argv, folder) if process else R.run_in_process(argv, folder)
        bad = R.check_run(run, folder, set(files), outputs, n)
        assert not bad, f"{bad} for pontoon solve {' '.join(argv)}\n" + "\n".join(
            f"--- {name}\n{text}" for name, text in files.items())


@st.composite
def toml_runs(draw):
    text, n, beams = draw(F.case_files())
    if draw(F.chance(0.6)):
        text = draw(F.mutated(text, F.TOML_TOKENS))
    return {"case.toml": text}, ["case.toml", *draw(F.solve_options(beams))], draw(F.output_options(n)), n


@st.composite
def pont_dat_runs(draw):
    text, n = draw(F.pont_dats())
    if draw(F.chance(0.6)):
        text = draw(F.mutated(text, F.TEXT_TOKENS))
    return {"PONT.DAT": text}, ["--pont-dat", "PONT.DAT", *draw(F.solve_options())], \
        draw(F.output_options(n)), n


@st.composite
def fortran_runs(draw):
    params, loads, options, n = draw(F.fortran_inputs())
    if draw(F.chance(0.3)):
        params = draw(F.mutated(params, F.TEXT_TOKENS))
    if draw(F.chance(0.3)):
        loads = draw(F.mutated(loads, F.TEXT_TOKENS))
    if draw(F.chance(0.2)):     # an option's value replaced by an edge spelling
        k = draw(st.integers(0, len(options) - 1))
        options[k] = draw(st.sampled_from(F.EDGE_NUMBERS + F.EDGE_TOKENS[:6]))
    beams = "--ei" in options
    return {"P": params, "L": loads}, ["--fortran", "P", "L", *options, *draw(
        F.solve_options(beams))], draw(F.output_options(n)), n


RUNS = st.one_of(toml_runs(), pont_dat_runs(), fortran_runs())

# the timing clause must not count the fast path's one-off compile (tests/conftest.py)
pytestmark = pytest.mark.usefixtures("fast_path_kernels")


@given(RUNS)
def test_every_input_is_an_answer_or_one_clear_error(run):
    _one(*run)


@settings(max_examples=6)
@given(RUNS)
def test_the_real_process_keeps_the_invariant(run):
    files, argv, outputs, n = run
    _one(files, argv, outputs, n, process=True)


def test_the_invariant_catches_a_traceback_a_warning_and_a_half_written_file(tmp_path):
    """check_run itself can fail: planted runs that break each clause are caught."""
    (tmp_path / "out.json").write_text("{")
    half = R.Run(["x"], 2, "", "pontoon solve: error: a = 1: must be b\n", 0.1)
    assert any("files were written" in b for b in R.check_run(half, tmp_path, set(), [], 3))
    assert any("not valid JSON" in b for b in R.check_run(
        R.Run(["x"], 0, "ok\n", "", 0.1), tmp_path, set(), [("--json", "out.json")], 3))
    trace = R.Run(["x"], 3, "", "Traceback (most recent call last):\n", 0.1)
    assert "traceback" in R.check_run(trace, tmp_path / "none", set(), [], 3)
    warned = R.Run(["x"], 2, "", "pontoon solve: error: a = 1: must be b\n", 0.1,
                   ["RuntimeWarning: overflow"])
    assert any("warning" in b for b in R.check_run(warned, tmp_path / "none", set(), [], 3))
    two = R.Run(["x"], 2, "", "usage: pontoon\npontoon solve: error: a = 1: must be b\n", 0.1)
    assert any("one 'field = value: rule' line" in b for b in R.check_run(
        two, tmp_path / "none", set(), [], 3))
    slow = R.Run(["x"], 0, "ok\n", "", 11.0)
    assert any("took" in b for b in R.check_run(slow, tmp_path / "none", set(), [], 10_000))
    # a compile's CPU time is measured apart and not charged; the rest of the run is
    compiled = R.Run(["x"], 0, "ok\n", "", 11.0, compile_seconds=5.0)
    assert not R.check_run(compiled, tmp_path / "none", set(), [], 10_000)
    barely = R.Run(["x"], 0, "ok\n", "", 11.0, compile_seconds=0.5)
    assert any("took 10.5 s" in b for b in R.check_run(barely, tmp_path / "none", set(), [], 10_000))


def test_the_compile_clock_sees_a_compile_and_not_a_cached_call():
    """compile_clock measures a real numba compile (a function new to this process) and
    nothing for a second call of it: what the time clause leaves out is the compile only."""
    from numba import njit

    @njit
    def triangle(n):
        total = 0
        for i in range(n + 1):
            total += i
        return total

    with R.compile_clock() as first:
        assert triangle(4) == 10
    with R.compile_clock() as again:
        assert triangle(5) == 15
    assert first["seconds"] > 0 and first["functions"] == [triangle.py_func.__qualname__]
    assert again == {"seconds": 0.0, "functions": []}
