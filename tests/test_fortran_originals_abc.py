"""The compiled originals HINGE, ELASTIC and RIGID (thesis appendices A-C) on the Table 1 case.

Each transcribed source (legacy/sources/<X>.f) is compiled with gfortran -std=legacy -O0
-ffixed-form and run on legacy/cases/table1 (T1PARAM, T1LOAD; NP = 9; ELASTIC with KE = 100).
Its stdout and fort.1 are kept as regression files in tests/test_fortran_originals_abc/, each with
a header naming the compiled original that produced it. Regenerate them, only after a deliberate
change to a transcription, with:

    pytest tests/test_fortran_originals_abc.py --force-regen

How each original is run is in legacy/sources/repairs/run-HINGE-ELASTIC-RIGID.md.
"""
from __future__ import annotations

from pathlib import Path

import pytest

CASE = Path(__file__).resolve().parents[1] / "legacy" / "cases" / "table1"

#: The stdin dialogue of each program on the Table 1 case: parameter file, NP, load file (, KE).
DIALOGUE = {
    "HINGE": "T1PARAM\n9\nT1LOAD\n",
    "ELASTIC": "T1PARAM\n9\nT1LOAD\n100\n",
    "RIGID": "T1PARAM\n9\nT1LOAD\n",
}

HEADER = (
    "# Produced by the compiled original legacy/sources/{prog}.f (thesis appendix {app}),\n"
    "# gfortran -std=legacy -O0 -ffixed-form, on legacy/cases/table1 (T1PARAM, T1LOAD),\n"
    "# stdin {stdin!r}. Regenerate: pytest tests/test_fortran_originals_abc.py --force-regen\n"
)


def table1_inputs() -> dict[str, bytes]:
    return {name: (CASE / name).read_bytes() for name in ("T1PARAM", "T1LOAD")}


@pytest.mark.parametrize("prog", ["HINGE", "ELASTIC", "RIGID"])
def test_original_runs_table1_to_end_and_matches_recording(prog, run_fortran, file_regression):
    run = run_fortran(prog, table1_inputs(), DIALOGUE[prog])
    assert run.returncode == 0, run.stderr
    fort1 = run.text("fort.1")
    assert fort1.rstrip("\n").splitlines()[-1] == " *****END*****"
    text = (HEADER.format(prog=prog, app={"HINGE": "A", "ELASTIC": "B", "RIGID": "C"}[prog],
                          stdin=DIALOGUE[prog])
            + "# ---- stdout ----\n" + run.stdout + "# ---- fort.1 ----\n" + fort1)
    file_regression.check(text, basename=f"table1_{prog}", extension=".txt")


def _recorded_dis(prog: str) -> list[float]:
    """DIS(I) of the recording: the first column of the '*****DIS(I),TE(I)*****' block."""
    rec = (Path(__file__).with_suffix("") / f"table1_{prog}.txt").read_text()
    block = rec.split(" *****DIS(I),TE(I)*****\n")[1].split(" *****")[0].split()
    return [float(v) for v in block[0::2]]


#: Half a unit of the last printed digit of E12.5 at |z| < 0.1, the recordings' precision.
HALF_DIGIT = 0.5e-6


@pytest.mark.parametrize("prog", ["HINGE", "ELASTIC", "RIGID"])
def test_recorded_table1_buoyancy_balances_the_load(prog):
    """Independent of the code: vertical equilibrium, sum of RO*G*L*B*DIS(I) = 15 kg * G, so
    sum DIS(I) = 15/(RO*L*B) = 15/(1000*0.6*0.28) m. Tolerance: nine printed values, each to half
    a unit of its 5th digit."""
    dis = _recorded_dis(prog)
    assert len(dis) == 9
    assert abs(sum(dis) - 15 / (1000 * 0.6 * 0.28)) <= 9 * HALF_DIGIT


def test_recorded_rigid_table1_is_a_uniform_sinkage():
    """Nine rigidly joined pontoons under a central load sink uniformly by 15/(9*L*B*RO) m."""
    for z in _recorded_dis("RIGID"):
        assert abs(z - 15 / (9 * 0.6 * 0.28 * 1000)) <= 0.5e-7 + 1e-9  # half of 0.00001E-02
