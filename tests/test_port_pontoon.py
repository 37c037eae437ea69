"""legacy.pontoon: the line-by-line port of PONTOON (appendix G) against Appendix H (issue 4).

Golden: golden/appendix_h (the 300 printed fields of thesis Appendix H). The input is the
PONT.DAT that PONTINPUT1 writes for Appendix H's printed header (golden.appendix_h.header()):
the text below is what lines 92-107 of appendix F print (14-column zones, numbers with a leading
and a trailing blank), as a QuickBASIC run of PONTINPUT1 would write it.
"""
from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

from golden import appendix_h as golden_h
from legacy import pontoon
from legacy.pontinput1 import answers_for, run as run_pontinput1
from legacy.pontoon import NonTermination, PontoonError, run

ROOT = Path(__file__).resolve().parents[1]


def _pont_dat(lines: list[str]) -> str:
    return "\r\n".join(lines) + "\r\n"


#: Appendix H's input as PONTINPUT1 writes it (M10 = 1: P given per member, P(8) = 12000)
APPENDIX_H_DAT = _pont_dat([
    " 1            ; Structure type",
    " 9            ; Number of Nodes",
    " 21000000000  ; Modulus of Elasticity",
    " 1            ; IF=1 Constant I ELSE variable I",
    " 3.2 ",
    " 1            ; IF=1 Constant K ELSE variable I",
    " 12000 ",
    " .01          ; Positive Rigid Rotation",
    " .01          ; Negative Rigid Rotation",
    " 12           ; Member Lengths",
    " 1             0             0             0             1 ",
    "; Load-Codes: Distributed; joint-Moment-& Forces",
    " 0 ", " 0 ", " 0 ", " 0 ", " 0 ", " 0 ", " 0 ", " 12000 ",
])


def _count(report: str):
    return golden_h.compare(golden_h.load(), golden_h.parse_report(report))


def test_input_matches_appendix_h_header():
    h = golden_h.header()
    assert h["M0"] == 1 and h["joints"] == 9 and h["member_loads"] == {8: 12000}
    out, _ = run(APPENDIX_H_DAT, masks="appendix-h")
    head = out.split("CYCLE LOADS;")[0]
    for text in ("SYMMETRIC STRUCTURE", "NUMBER OF JOINTS: 9 ", "CONSTANT E 21000000000 ALL",
                 "CONSTANT I 3.2 ALL", "CONSTANT K 12000 ALL", "CONSTANT MEMBERS LENGTH: 12 ALL",
                 "P( 8 )= 12000 "):
        assert text in head


def test_appendix_h_all_300_fields_x87():
    """The x87 model (64-bit intermediates, doubles stored, single literals) with the masks
    that give Appendix H's layout reproduces every printed digit of all 300 fields."""
    out, _ = run(APPENDIX_H_DAT, masks="appendix-h", arithmetic="x87")
    c = _count(out)
    assert c.total == 300
    assert c.matched == 300, c.report()
    r5 = [f for f in golden_h.parse_report(out) if f.kind == "R" and f.cycle == 5]
    assert [f.text for f in r5] == [".9999999999999999"]
    assert "R( 5 )= .9999999999999999 " in out


CASES = ROOT / "legacy" / "cases" / "appendix_h"


@pytest.mark.parametrize("name, matched", [("PONT-double.DAT", 300), ("PONT-exact.DAT", 300),
                                           ("PONT.DAT", 260)])
def test_appendix_h_from_the_recorded_pont_dat_files(name, matched):
    """legacy/cases/appendix_h: PONT-double.DAT (3.2 and .01 as PONTINPUT1 writes them when it
    reads doubles, as QuickBASIC does) and PONT-exact.DAT (3.2#, .01#) give all 300 fields under
    the x87 model; PONT.DAT, written by pcbasic's PONTINPUT1 with 3.2 and .01 read as singles
    (3.200000047683716, 9.999999776482582D-03), gives 260: its input is not Appendix H's."""
    text = (CASES / name).read_bytes().decode("latin-1")
    assert _count(run(text, masks="appendix-h")[0]).matched == matched


def test_ieee_double_falls_short_of_appendix_h():
    """Measured: IEEE double intermediates (literals still single) reproduce 294 of 300; the
    16-digit R values and one moment differ in their last digits, and R(5) prints as 1."""
    out, _ = run(APPENDIX_H_DAT, masks="appendix-h", arithmetic="ieee")
    c = _count(out)
    assert c.matched == 294, c.report()
    assert "R( 5 )= 1 " in out
    bad = {(e.cycle, e.kind) for e, _ in c.mismatches}
    assert {(s, "R") for s in range(1, 6)} <= bad


def test_mbf_as_pcbasic_falls_short_of_appendix_h():
    """Measured: GW-BASIC semantics as pcbasic runs them (3.2 and .01 read as singles, single SQR)
    reproduce 199 fields; with --double semantics (mbf-double) 260; same for a PONT.DAT that spells
    3.2# and .01# so that they are read as doubles: 198 and 294."""
    counts = {}
    dbl = APPENDIX_H_DAT.replace(" 3.2 ", " 3.2# ").replace(" .01 ", " .01# ")
    for name, dat in (("plain", APPENDIX_H_DAT), ("double-spelled", dbl)):
        for a in ("mbf", "mbf-double"):
            counts[name, a] = _count(run(dat, masks="appendix-h", arithmetic=a)[0]).matched
    assert counts == {("plain", "mbf"): 199, ("plain", "mbf-double"): 260,
                      ("double-spelled", "mbf"): 198, ("double-spelled", "mbf-double"): 294}


def test_printed_masks_give_five_decimals_and_overflow_marks():
    """As printed, lines 101/105/106 use "#####.#####" (11 characters): 5 decimals everywhere,
    and '%' before a number too wide for it (cycle 4, member 7 at joint 8: Appendix H's
    -21463.7929 and 124071.9784 need 12 characters with 5 decimals)."""
    out, _ = run(APPENDIX_H_DAT)
    lines = out.split("\r\n")
    assert "    7   -0.02000    0.00000    fixed (-)" in lines
    assert "    9 -737.1422011519.64184" in lines
    assert any(ln.startswith("    8%-21463.7929") and "%124071.9784" in ln for ln in lines)
    c = _count(out)
    assert c.matched < 300      # 5 decimals cannot print Appendix H's 6-decimal joints


def test_screen_messages_of_the_original():
    _, screen = run(APPENDIX_H_DAT)
    lines = screen.split("\r\n")
    assert lines[0] == " **BEGINNING THE PROGRAM **"
    assert "BEGINNING THE CYCLE( 1 )" in lines and "BEGINNING THE CYCLE( 5 )" in lines
    assert "BEGINNING THE CYCLE( 6 )" not in lines
    assert "Reducing joint 1" in lines and "Reducing joint 9 " in lines
    assert "Forward sweep joint 2 " in lines and "Backward sweep joint 1 " in lines
    events = [ln for ln in lines if ln.startswith("JOINT")]
    assert events[:3] == ["JOINT 7 IS LOCKED IN NEGATIVE ROTATION",
                          "JOINT 8 IS LOCKED IN POSITIVE ROTATION",
                          "JOINT 7 IS NEGATIVE OPENED"]
    assert lines[-2].startswith("R= 1.0")          # R passed 1: line 95 ENDs


def test_cli_writes_pont_out(tmp_path):
    (tmp_path / "PONT.DAT").write_bytes(APPENDIX_H_DAT.encode("latin-1"))
    done = subprocess.run([sys.executable, "-m", "legacy.pontoon", "--masks", "appendix-h"],
                          cwd=tmp_path, capture_output=True, text=True,
                          env=dict(os.environ, PYTHONPATH=str(ROOT)))
    assert done.returncode == 0, done.stderr
    assert "BEGINNING THE CYCLE( 1 )" in done.stdout
    out = (tmp_path / "pont.out").read_bytes().decode("latin-1")
    assert _count(out).matched == 300


def test_pontinput1_writes_the_appendix_h_pont_dat():
    answers = answers_for(1, 9, "21000000000", "3.2", "12000", ".01", ".01", "12",
                          p=["0"] * 7 + ["12000"])
    dat, screen = run_pontinput1(answers)
    assert dat == APPENDIX_H_DAT
    assert "      <writing data in pont.dat >" in screen


# ---- wrong input: the original's behaviour, or a clear error, never a hang --------------------

def _dat(m0=2, n=5, k="12000", length="12", t=".01", p=("1000",), e="21000000000"):
    answers = answers_for(m0, n, e, "3.2", k, t, t, length,
                          p=list(p) if len(p) > 1 else p[0])
    return run_pontinput1(answers)[0]


def test_missing_lines_are_input_past_end():
    with pytest.raises(PontoonError, match="Input past end in 7"):
        run("")
    cut = "\r\n".join(APPENDIX_H_DAT.split("\r\n")[:12])
    with pytest.raises(PontoonError, match="Input past end in 20"):
        run(cut)


def test_non_numbers_read_as_zero_then_not_positive_definite():
    """VAL and INPUT # read a non-number as 0 (as GW-BASIC/pcbasic do); K = 0 leaves a singular
    matrix, which the original reports on the screen before END."""
    bad = APPENDIX_H_DAT.replace(" 12000 \r\n 1 ", " abc \r\n 1 ", 1).replace(
        " 1            ; IF=1 Constant K ELSE variable I\r\n 12000 ",
        " 1            ; IF=1 Constant K ELSE variable I\r\n abc ")
    out, screen = run(bad)
    assert "CONSTANT K 0 ALL" in out
    assert screen.split("\r\n")[-3:] == ["MATRIX OF COFFICIENTS IS NOT POSITIVE DEFINITE", "END", ""]
    assert "CYCLE LOADS;" not in out        # ended in cycle 1, before any table


def test_negative_foundation_is_not_positive_definite():
    out, screen = run(_dat(k="-12000"))
    assert "MATRIX OF COFFICIENTS IS NOT POSITIVE DEFINITE" in screen


@pytest.mark.parametrize("n", ["0", "1"])
def test_too_few_joints_stop_with_subscript_error(n):
    dat = _dat(m0=1, n=2).replace(" 2            ; Number", f" {n}            ; Number")
    with pytest.raises(PontoonError, match="Subscript out of range"):
        run(dat)


def test_zero_length_is_division_by_zero():
    """QuickBASIC stops at the division (GW-BASIC goes on: see the pcbasic test below)."""
    with pytest.raises(PontoonError, match="Division by zero"):
        run(_dat(m0=1, length="0"))


def test_free_chain_under_uniform_load_divides_by_zero():
    """A uniform load on a free chain (M0 = 2) only translates it: every TT(I) is 0 and line 177
    divides by zero, a run-time error in QuickBASIC."""
    with pytest.raises(PontoonError, match="Division by zero in 177"):
        run(_dat(m0=2))


def test_gw_basic_finds_no_joint_on_the_free_chain():
    """Under GW-BASIC (pcbasic 2.0.8, checked by hand) the MBF round-off leaves TT(I) tiny but not
    zero, every load factor exceeds 10^6, no joint is found, S1 stays 0, and J(SS - 1) = J(-1)
    stops the program: "JOINT 0 IS LOCKED IN POSITIVE ROTATION", "Illegal function call in 213"."""
    with pytest.raises(PontoonError, match="Illegal function call in 213") as info:
        run(_dat(m0=2), arithmetic="mbf")
    assert "JOINT 0 IS LOCKED IN POSITIVE ROTATION" in info.value.screen


def test_endless_cycling_is_stopped_with_a_clear_error():
    with pytest.raises(NonTermination, match="stopped after 3 load cycles"):
        run(APPENDIX_H_DAT, max_cycles=3)


def test_options_are_validated():
    with pytest.raises(ValueError, match="masks"):
        run(APPENDIX_H_DAT, masks="nope")
    with pytest.raises(ValueError, match="arithmetic"):
        run(APPENDIX_H_DAT, arithmetic="nope")
    assert set(pontoon.MASKS) == {"printed", "appendix-h"}


def test_single_precision_literals_are_needed_for_appendix_h():
    """Measured: with the unsuffixed literals (.0976, .000001, ...) taken as doubles instead of
    singles, the x87 model reproduces 273 fields, IEEE 274: both ingredients of the x87 model
    (64-bit intermediates with double rounding, single literals) are needed for 300."""
    from legacy.xfloat import X

    def count(arithmetic, lit):
        prog = pontoon.Pontoon(APPENDIX_H_DAT, masks="appendix-h", arithmetic=arithmetic)
        prog.arith.lit = lit
        try:
            prog.program()
        except pontoon._End:
            pass
        return _count(prog.out.getvalue()).matched

    assert count("x87", lambda t: X.of(float(t))) == 273
    assert count("ieee", lambda t: float(t)) == 274


WRONG_INPUTS = {
    "zero length (soft division by zero, then not positive definite)": _dat(m0=1, n=3, length="0"),
    "N = 0": _dat(m0=1, n=2).replace(" 2            ; Number", " 0            ; Number"),
    "free chain under a uniform load": _dat(m0=2, n=3),
}


@pytest.mark.parametrize("name", sorted(WRONG_INPUTS))
def test_wrong_input_behaves_as_the_original_under_pcbasic(run_basic, name):
    """The transcribed PONTOON.BAS under pcbasic and the port's "mbf" model on wrong input: the
    same screen (error message included) and the same pont.out."""
    dat = WRONG_INPUTS[name]
    r = run_basic("PONTOON", {"PONT.DAT": dat}, stdin="\n")
    try:
        out, screen = run(dat, arithmetic="mbf", dim=150)
    except PontoonError as exc:
        out, screen = exc.pont_out, exc.screen
    assert r.stdout == screen
    assert r.text("PONT.OUT") == out


def test_error_line_is_the_statement_that_failed():
    with pytest.raises(PontoonError, match="Division by zero in 326"):
        run(_dat(m0=1, length="0"))               # subroutine 14, the first 3 * EI(I) / L ^ 3
    with pytest.raises(PontoonError, match="Division by zero in 462"):
        run(_dat(m0=3, length="0"))


# ---- fuzzed PONT.DAT: always an answer or a clear BASIC error, never a hang or a Python error --

from hypothesis import given, settings, strategies as st  # noqa: E402

_NUMBERS = st.sampled_from(["0", "1", "2", "3", "-1", "12", ".01", "-.01", "1E300", "1D-300",
                            "abc", "", "3.2#", "21000000000", "99999", "1E+38", "-12000", "7"])


@settings(max_examples=40, deadline=None, derandomize=True)
@given(edits=st.lists(st.tuples(st.integers(0, 19), _NUMBERS), max_size=4),
       drop=st.integers(0, 25), arithmetic=st.sampled_from(["x87", "ieee"]))
def test_fuzzed_pont_dat_ends_with_output_or_a_basic_error(edits, drop, arithmetic):
    lines = _dat(m0=2, n=4, p=("0", "900", "0")).split("\r\n")
    for k, text in edits:                  # replace the number at the start of a line
        if k < len(lines):
            rest = lines[k][14:] if lines[k].startswith(" ") and len(lines[k]) > 14 else ""
            lines[k] = f" {text} " + rest
    if drop < len(lines):
        del lines[drop]
    try:
        out, screen = run("\r\n".join(lines), arithmetic=arithmetic, max_cycles=200)
        assert out.startswith("IN THE NAME OF GOD") and screen
    except PontoonError as exc:
        assert exc.error.line is not None and str(exc).split(" in ")[0] in (
            "Input past end", "Subscript out of range", "Division by zero", "Overflow",
            "Illegal function call")
    except NonTermination:
        pass


def test_return_56_restarts_the_load_path_when_r_is_exactly_1():
    """Line 209 ``IF R = 1 THEN RETURN 56``: make the first load factor exactly 1 by giving T1
    the (double) relative rotation TT(I) of the joint that governs it, so that P1 = T1 / TT = 1.
    The program goes back to line 56, assembles the stiffness again on top of the old one and
    starts over at cycle 1 (here the doubled matrix then fails at the Cholesky step)."""
    dat, _ = run_pontinput1(answers_for(2, 5, "21000000000", "3.2", "12000", ".01", ".5", "12",
                                        p=["0", "9000", "0", "0"]))
    prog = pontoon.Pontoon(dat, max_cycles=1)
    with pytest.raises(NonTermination):
        prog.program()                             # stop after cycle 1: TT(I) are computed
    tt = max(prog.tt_[i].to_double() for i in range(2, 5))
    exact = dat.replace(" .01          ; Positive", f" {tt!r}#  ; Positive")
    assert exact != dat
    _, screen = run(exact)
    lines = screen.split("\r\n")
    assert "R( 1 )= 1 " in lines
    assert lines.count("BEGINNING THE CYCLE( 1 )") == 2 and "BEGINNING THE CYCLE( 2 )" not in lines
    assert lines[-3:] == ["MATRIX OF COFFICIENTS IS NOT POSITIVE DEFINITE", "END", ""]


@pytest.mark.parametrize("case, recording", [("PONT.DAT", "appendix_h_PONT_DAT.out"),
                                             ("PONT-exact.DAT", "appendix_h_PONT_exact_DAT.out")])
def test_mbf_double_port_equals_recorded_pcbasic_on_appendix_h(case, recording):
    """tests/test_basic_originals/*.out: pont.out of the transcribed PONTOON.BAS under pcbasic
    with PCBASIC.INI double=True (recorded by tests/test_basic_originals.py). The port's
    "mbf-double" model writes the same text."""
    text = (CASES / case).read_bytes().decode("latin-1")
    rec = (ROOT / "tests" / "test_basic_originals" / recording).read_text(encoding="latin-1")
    want = rec.split("# ---- PONT.OUT ----\n", 1)[1].split("\n# ---- ", 1)[0]
    out, _ = run(text, arithmetic="mbf-double", dim=150)
    assert out.replace("\r\n", "\n").rstrip("\x1a") == want


def test_array_bound_limits_the_joints():
    """QUIRK 9: DIM 200 (as printed) takes N = 100 joints and no more; the transcription's 150
    stops at N = 76 (F(2N) at line 227, in subroutine 5)."""
    def dat(n):
        loads = ["0"] * (n // 2) + ["50000"] + ["0"] * (n - n // 2 - 1)
        return run_pontinput1(answers_for(2, n, "21000000000", "3.2", "12000", ".01", ".01", "12",
                                          f=loads))[0]
    assert "CYCLE LOADS;" in run(dat(100))[0]
    for n, dim in ((101, 200), (76, 150)):
        with pytest.raises(PontoonError, match="Subscript out of range in 227"):
            run(dat(n), dim=dim)
    assert "CYCLE LOADS;" in run(dat(75), dim=150)[0]
