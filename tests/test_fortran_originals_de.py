"""The compiled originals RIGID1 and RIGID2 (thesis appendices D, E) on the Table 1 case.

Each transcribed source (legacy/sources/<X>.f) is compiled with gfortran -std=legacy -O0
-ffixed-form and run on legacy/cases/table1: T1PARAM, NP = 9 and T1LOAD (15 kg down at the centre
of pontoon 5, the Table 1 case), and T1LOADUP (15 kg up, which makes joints lock; see
legacy/cases/table1/RIGID12.md). Its stdout and fort.1 are kept as regression files in
tests/test_fortran_originals_de/, each with a header saying that the compiled original produced it.
Regenerate them, only after a deliberate change to a transcription, with:

    pytest tests/test_fortran_originals_de.py --force-regen

How each original is run is in legacy/sources/repairs/run-RIGID1-RIGID2.md.
"""
from __future__ import annotations

from pathlib import Path

import pytest

CASE = Path(__file__).resolve().parents[1] / "legacy" / "cases" / "table1"
APPENDIX = {"RIGID1": "D", "RIGID2": "E"}
LOADS = ("T1LOAD", "T1LOADUP")

HEADER = (
    "# Produced by the compiled original legacy/sources/{prog}.f (thesis appendix {app}),\n"
    "# gfortran -std=legacy -O0 -ffixed-form, on legacy/cases/table1 (T1PARAM, {load}),\n"
    "# stdin {stdin!r}. Regenerate: pytest tests/test_fortran_originals_de.py --force-regen\n"
)


def _run(run_fortran, prog: str, load: str):
    inputs = {name: (CASE / name).read_bytes() for name in ("T1PARAM", load)}
    stdin = f"T1PARAM\n9\n{load}\n"
    return stdin, run_fortran(prog, inputs, stdin)


@pytest.mark.parametrize("load", LOADS)
@pytest.mark.parametrize("prog", ["RIGID1", "RIGID2"])
def test_original_runs_table1_to_end_and_matches_recording(prog, load, run_fortran, file_regression):
    stdin, run = _run(run_fortran, prog, load)
    assert run.returncode == 0, run.stderr
    fort1 = run.text("fort.1")
    assert fort1.rstrip("\n").splitlines()[-1] == " *****END*****"
    text = (HEADER.format(prog=prog, app=APPENDIX[prog], load=load, stdin=stdin)
            + "# ---- stdout ----\n" + run.stdout + "# ---- fort.1 ----\n" + fort1)
    file_regression.check(text, basename=f"{load.lower()}_{prog}", extension=".txt")


@pytest.mark.parametrize("load", LOADS)
def test_rigid2_as_printed_writes_what_rigid1_writes(load, run_fortran):
    """Appendix E is appendix D again under another heading: same fort.1, byte for byte."""
    one = _run(run_fortran, "RIGID1", load)[1].files["fort.1"]
    two = _run(run_fortran, "RIGID2", load)[1].files["fort.1"]
    assert one == two


def _lock_lists(fort1: str) -> list[list[int]]:
    """The joint lists Q(1..P) that MAXS/MINM write: an integer record P followed by P integers."""
    lines = fort1.splitlines()
    out = []
    for a, b in zip(lines, lines[1:]):
        pa, qb = a.split(), b.split()
        if len(pa) == 1 and pa[0].isdigit() and all(t.isdigit() for t in qb) and len(qb) == int(pa[0]):
            out.append([int(t) for t in qb])
    return out


def test_recorded_downward_load_never_locks_and_upward_load_locks_four_joints():
    """The recordings show the known behaviour (legacy/quirks/RIGID1.md): under 15 kg down the
    final pitch differences at joints 4, 5 exceed the lock angle EP = 0.011765 and nothing is ever
    locked; under 15 kg up the last load step locks joints 4, 5, then 3, 4, 5, 6, and then lists
    1, 3, 4, 5, 6, 8 without locking them (their extreme, at joints 1 and 8, is below EP): the
    final DTE is EP at joints 3-6 and below EP elsewhere (one direction only: joints 2 and 7 end
    at -0.0167, beyond the lock angle the other way)."""
    datadir = Path(__file__).with_suffix("")
    down = (datadir / "t1load_RIGID1.txt").read_text()
    up = (datadir / "t1loadup_RIGID1.txt").read_text()
    ep = 0.011765
    half_digit = 0.5e-7  # half a unit of the last digit E12.5 prints at |x| ~ 0.01
    dte_down = [float(v) for v in down.split(" *****DTE(I)*****\n")[1].split()[:8]]
    assert abs(dte_down[3]) > ep and abs(dte_down[4]) > ep
    assert _lock_lists(up)[-3:] == [[4, 5], [3, 4, 5, 6], [1, 3, 4, 5, 6, 8]]
    dte_up = [float(v) for v in up.split(" *****DTE(I)*****\n")[1].split()[:8]]
    for j in range(1, 9):
        if j in (3, 4, 5, 6):
            assert abs(dte_up[j - 1] - ep) <= half_digit
        else:
            assert dte_up[j - 1] < ep  # joints 2, 7 bend the other way by more than EP
