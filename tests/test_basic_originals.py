"""The transcribed BASIC originals PONTINPUT1 and PONTOON (thesis appendices F, G) under pcbasic 2.0.8.

Input: legacy/cases/appendix_h (see its README): the Appendix H header answered to PONTINP1.BAS
by a scripted dialogue (``PONTINP1.in``: the values as typed; ``PONTINP1-double.in``: 3.2 and .01
typed ``3.2#`` and ``.01#`` so that GW-BASIC's INPUT holds them as exact doubles, as QuickBASIC's
INPUT does), the PONT.DAT files it writes, ``PONT-exact.DAT`` (the same values spelled so that
GW-BASIC's ``VAL``/``INPUT #`` read exact doubles) and ``PCBASIC.INI`` (``double=True``: GW-BASIC's
``/D`` switch, double-precision SQR; Appendix H's R values need it).

Golden: golden/appendix_h (the 300 printed fields of Appendix H, transcribed from the thesis).
The counts asserted below were measured with pcbasic 2.0.8; each mismatch is explained in
legacy/sources/repairs/PONTOON-mismatches.md, and the tests check that explanation field by field.

pont.out of each PONTOON run is kept as a regression file in tests/test_basic_originals/, marked
as produced by the transcribed PONTOON.BAS under pcbasic. Regenerate them, only after a deliberate
change to a transcription, with:

    pytest tests/test_basic_originals.py --force-regen

pcbasic takes about a second per run, so every run happens once per session (fixture
``basic_runs``, three at a time): 2 PONTINP1 runs and 4 PONTOON runs.
"""
from __future__ import annotations

import re
from concurrent.futures import ThreadPoolExecutor
from decimal import Decimal
from pathlib import Path

import pytest

from golden import appendix_h as ah
from legacy import oracle
from tests.conftest import require_tool

ROOT = Path(__file__).resolve().parents[1]
CASE = ROOT / "legacy" / "cases" / "appendix_h"

HEADER = (
    "# Produced by the transcribed legacy/sources/PONTOON.BAS (thesis appendix G) under pcbasic 2.0.8\n"
    "# (pcbasic PONTOON.BAS --interface=none --quit=True), in a folder holding {inputs}\n"
    "# from legacy/cases/appendix_h. pont.out as written, CR LF line ends shown as LF, the final\n"
    "# Ctrl-Z dropped. Regenerate: pytest tests/test_basic_originals.py --force-regen\n"
    "# ---- PONT.OUT ----\n"
)

#: PONTOON runs: name -> (PONT.DAT file of the case, with PCBASIC.INI (/D), Appendix H masks)
PONTOON_RUNS = {
    "PONT.DAT": ("PONT.DAT", True, False),
    "PONT-exact.DAT": ("PONT-exact.DAT", True, False),
    "PONT-exact.DAT masks-H": ("PONT-exact.DAT", True, True),
    "PONT-exact.DAT no-/D": ("PONT-exact.DAT", False, False),
}

#: Fields of Appendix H reproduced to every printed digit, measured with pcbasic 2.0.8
#: (see legacy/sources/repairs/PONTOON-mismatches.md for each mismatch).
MEASURED = {
    "PONT.DAT": 167,
    "PONT-exact.DAT": 200,
    "PONT-exact.DAT masks-H": 294,
    "PONT-exact.DAT no-/D": 121,
}

#: The PONTINP1 dialogues of the case and the PONT.DAT each writes.
DIALOGUES = {"PONTINP1.in": "PONT.DAT", "PONTINP1-double.in": "PONT-double.DAT"}


def _run_pontoon(dat: str, ini: bool, masks_h: bool) -> oracle.OracleRun:
    inputs: dict[str, bytes | str] = {"PONT.DAT": (CASE / dat).read_bytes()}
    if ini:
        inputs["PCBASIC.INI"] = (CASE / "PCBASIC.INI").read_bytes()
    source = oracle.pontoon_source("appendix-h" if masks_h else "printed")
    return oracle.run_basic("PONTOON", inputs, "", source=source)


@pytest.fixture(scope="session")
def basic_runs() -> dict[str, oracle.OracleRun]:
    """Every pcbasic run of this module, once per session."""
    require_tool("pcbasic")
    jobs = {d: (oracle.run_basic, "PONTINP1", {}, (CASE / d).read_bytes().decode("latin-1"))
            for d in DIALOGUES}
    jobs.update({name: (_run_pontoon, *args) for name, args in PONTOON_RUNS.items()})
    # pcbasic spends most of its time yielding the GIL and scrolling its text screen: run the
    # six jobs three at a time (each is a separate process)
    with ThreadPoolExecutor(max_workers=3) as pool:
        futures = {name: pool.submit(fn, *args) for name, (fn, *args) in jobs.items()}
        return {name: f.result() for name, f in futures.items()}


# ---------------------------------------------------------------------------------------------
# PONTINPUT1


@pytest.mark.parametrize("dialogue", sorted(DIALOGUES))
def test_pontinp1_dialogue_writes_the_recorded_pont_dat(dialogue, basic_runs):
    run = basic_runs[dialogue]
    assert run.returncode == 0, run.stderr
    assert "<writing data in pont.dat >" in run.stdout
    assert run.files["PONT.DAT"] == (CASE / DIALOGUES[dialogue]).read_bytes()


def test_pontinp1_spells_typed_3_2_and_01_as_single_precision_doubles(basic_runs):
    """GW-BASIC's INPUT reads '3.2' and '.01' into a DEFDBL variable as singles; PRINT # then
    writes the widened single with 16 digits. Typed '3.2#', '.01#' it writes ' 3.2 ', ' .01 '."""
    typed = basic_runs["PONTINP1.in"].files["PONT.DAT"].decode("latin-1").split("\r\n")
    double = basic_runs["PONTINP1-double.in"].files["PONT.DAT"].decode("latin-1").split("\r\n")
    assert typed[4] == " 3.200000047683716 " and double[4] == " 3.2 "
    assert typed[7] == " 9.999999776482582D-03      ; Positive Rigid Rotation"
    assert double[7] == " .01          ; Positive Rigid Rotation"
    assert typed[2] == double[2] == " 21000000000  ; Modulus of Elasticity"


def test_pont_exact_differs_from_pontinp1_output_only_by_the_double_suffixes():
    double = (CASE / "PONT-double.DAT").read_bytes()
    exact = (CASE / "PONT-exact.DAT").read_bytes()
    assert exact == double.replace(b" 3.2 \r\n", b" 3.2# \r\n").replace(
        b" .01          ;", b" .01#         ;")
    assert exact != double


# ---------------------------------------------------------------------------------------------
# PONTOON


@pytest.mark.parametrize("name", ["PONT.DAT", "PONT-exact.DAT"])
def test_pontoon_runs_appendix_h_to_end_and_matches_recording(name, basic_runs, file_regression):
    run = basic_runs[name]
    assert run.returncode == 0, run.stderr
    raw = run.files["PONT.OUT"]
    assert raw.endswith(b"\r\n\x1a") and b"\n" not in raw.replace(b"\r\n", b"")
    text = raw[:-1].decode("latin-1").replace("\r\n", "\n")
    dat = PONTOON_RUNS[name][0]
    inputs = (dat if dat == "PONT.DAT" else f"{dat} (copied as PONT.DAT)") + " and PCBASIC.INI"
    file_regression.check(HEADER.format(inputs=inputs) + text,
                          basename=f"appendix_h_{name.replace('.', '_').replace('-', '_')}",
                          extension=".out")


def test_pontoon_screen_messages_follow_appendix_h_joint_events(basic_runs):
    """Screen: 5 cycles, and the lock/open events that Appendix H's COND. columns show."""
    out = basic_runs["PONT-exact.DAT"].stdout
    assert out.startswith(" **BEGINNING THE PROGRAM **")
    cycles = re.findall(r"BEGINNING THE CYCLE\( (\d+) \)", out)
    assert cycles == ["1", "2", "3", "4", "5"]
    events = [(j, e.strip()) for j, e in re.findall(r"JOINT (\d+) +(IS [A-Z ]+)", out)]
    assert events == [("7", "IS LOCKED IN NEGATIVE ROTATION"), ("8", "IS LOCKED IN POSITIVE ROTATION"),
                      ("7", "IS NEGATIVE OPENED"), ("6", "IS LOCKED IN NEGATIVE ROTATION"),
                      ("5", "IS LOCKED IN NEGATIVE ROTATION")]
    assert "Reducing joint 1" in out and "Forward sweep joint" in out
    assert "NOT POSITIVE DEFINITE" not in out


def _comparison(run: oracle.OracleRun) -> ah.Comparison:
    return ah.compare(ah.load(), ah.parse_report(run.text("PONT.OUT")))


@pytest.mark.parametrize("name", list(PONTOON_RUNS))
def test_appendix_h_fields_reproduced_by_pcbasic(name, basic_runs):
    run = basic_runs[name]
    assert run.returncode == 0, run.stderr
    c = _comparison(run)
    print(f"\n{name}:\n{c.report()}")
    assert c.total == ah.N_FIELDS
    assert not c.extra
    assert c.matched == MEASURED[name]


def _ulp_of_text(text: str) -> Decimal:
    return Decimal(1).scaleb(Decimal(text.lstrip("%")).as_tuple().exponent)


def test_exact_input_mismatches_are_last_digits_of_mbf_arithmetic(basic_runs):
    """With the Appendix H masks and exact doubles, every COND., DEFL.Y, ROTN.Z and SHEAR.Y field
    matches; the 6 mismatches are the five 16-digit R values, wrong from their 11th-13th digit (MBF double
    arithmetic on an ill-conditioned system; R(5) prints 1 where QuickBASIC's x87 left
    .9999999999999999), and one moment, one unit off in its last printed digit."""
    c = _comparison(basic_runs["PONT-exact.DAT masks-H"])
    keys = sorted((e.cycle, e.kind, e.joint, e.member) for e, _ in c.mismatches)
    assert keys == [(1, "R", None, None), (2, "R", None, None), (3, "R", None, None),
                    (4, "R", None, None), (5, "MOMENT.Z", 8, 7), (5, "R", None, None)]
    for e, a in c.mismatches:
        err = abs(a.value - e.value)
        if e.kind == "R":
            assert err <= Decimal("1e-10") * e.value  # agree to 10 significant digits
        else:
            assert err <= _ulp_of_text(e.text)


def test_printed_masks_hide_the_sixth_decimal_of_every_joint_field(basic_runs):
    """Masks as printed ("#####.#####"): 5 decimals cannot give Appendix H's 6 for the 90 DEFL.Y
    and ROTN.Z fields; each is consistent with it, except where pcbasic's PRINT USING prints a
    number below 1E-5 in magnitude as 0.00000 instead of rounding it (-0.000008 -> '-0.00000').
    Forces print 5 decimals, which decide the 4 of Appendix H except at a 5 in the fifth place
    (a tie: 4 fields), and the one moment of the exact run's mismatches."""
    c = _comparison(basic_runs["PONT-exact.DAT"])
    joint = [(e, a) for e, a in c.mismatches if e.kind in ("DEFL.Y", "ROTN.Z")]
    assert len(joint) == 90
    for e, a in joint:
        assert a.places == 5 and e.places == 6
        tiny = abs(e.value) < Decimal("0.00001") and a.value == 0
        assert ah.field_consistent(e, a) or tiny, (e.key, e.text, a.text)
    forces = [(e, a) for e, a in c.mismatches if e.kind in ("SHEAR.Y", "MOMENT.Z")]
    ties = [(e, a) for e, a in forces if a.text.endswith("5") and abs(a.value - e.value)
            == Decimal("0.00005")]
    assert len(forces) == 5 and len(ties) == 4
    assert [(e.cycle, e.kind, e.joint, e.member) for e, a in forces if (e, a) not in ties] == \
        [(5, "MOMENT.Z", 8, 7)]


def _values(run: oracle.OracleRun) -> dict:
    return {f.key: f for f in ah.parse_report(run.text("PONT.OUT")) if f.kind in ah.NUMERIC_KINDS}


#: .01 read as a single by VAL: 9.999999776482582D-03, 2.235e-8 relative below .01
SINGLE_01_REL = (Decimal("0.01") - Decimal("0.009999999776482582")) / Decimal("0.01")


def test_single_precision_rotation_limit_shifts_every_result_by_its_rounding_error(basic_runs):
    """PONT.DAT as PONTINP1 writes it under pcbasic holds .01 as a single (9.999999776482582D-03)
    and 3.2 as a single. The rotation limits fix the scale of every cycle, so R(1)-R(4) and every
    printed force and deflection shrink by the relative rounding error of .01 (2.2e-8: the 8th
    digit of R); R(5) is cut at 1 in both. The single 3.2 moves R only in its 13th digit."""
    plain, exact = _values(basic_runs["PONT.DAT"]), _values(basic_runs["PONT-exact.DAT"])
    assert plain.keys() == exact.keys()
    for key, a in plain.items():
        b = exact[key]
        if key[1] == "R" and key[0] < 5:
            assert abs(a.value / b.value - 1 + SINGLE_01_REL) <= Decimal("1e-10"), (a.text, b.text)
        else:
            unit = _ulp_of_text(b.text)
            assert abs(a.value - b.value) <= 2 * SINGLE_01_REL * abs(b.value) + unit, \
                (key, a.text, b.text)
    assert plain[(5, "R", None, None)].text == exact[(5, "R", None, None)].text == "1"


def test_without_double_sqr_r_is_wrong_in_the_fourth_digit(basic_runs):
    """Without /D (PCBASIC.INI double=True) GW-BASIC computes SQR (and ^) in single precision:
    the Cholesky pivots of this ill-conditioned system lose digits, R(1) is .10738 not .10750,
    though the joint events are the same."""
    run = basic_runs["PONT-exact.DAT no-/D"]
    r = {k: f.text for k, f in _values(run).items() if k[1] == "R"}
    assert r[(1, "R", None, None)].startswith(".10738")
    assert re.findall(r"JOINT (\d+) +IS", run.stdout) == ["7", "8", "7", "6", "5"]
