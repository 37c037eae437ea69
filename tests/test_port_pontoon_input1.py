"""legacy.pontinput1: the dialogue of PONTINPUT1 (appendix F) and the PONT.DAT it writes.

The expected PONT.DAT layout is lines 92-107 of appendix F: each PRINT #1 item list in 14-column
zones, numbers with a leading blank (or '-') and a trailing blank. Under QuickBASIC "3.2" is read
and written as 3.2; under GW-BASIC (pcbasic) console INPUT reads it as a single, so the file gets
3.200000047683716 (checked by hand with pcbasic 2.0.8 on a transcription of appendix F: the port's
"mbf" model wrote the same bytes and the same screen).
"""
from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from legacy.pontinput1 import DialogueEnded, answers_for, run
from legacy.pontoon import run as run_pontoon

ROOT = Path(__file__).resolve().parents[1]


def test_variable_properties_and_joint_loads_are_written_in_order():
    ans = answers_for(2, 4, "2.1D10", ["1", "2", "3"], ["100", "200", "300"], ".02", ".03", "6",
                      p="500", f=["0", "-1000", "0", "0"], m=["0", "0", "250", "0"])
    dat, _ = run(ans)
    assert dat.split("\r\n") == [
        " 2            ; Structure type",
        " 4            ; Number of Nodes",
        " 21000000000  ; Modulus of Elasticity",
        " 2            ; IF=1 Constant I ELSE variable I",
        " 1 ", " 2 ", " 3 ",
        " 2            ; IF=1 Constant K ELSE variable I",
        " 100 ", " 200 ", " 300 ",
        " .02          ; Positive Rigid Rotation",
        " .03          ; Negative Rigid Rotation",
        " 6            ; Member Lengths",
        " 1             1             1             1             0 ",
        "; Load-Codes: Distributed; joint-Moment-& Forces",
        " 500 ",
        " 0 ", "-1000 ", " 0 ", " 0 ",
        " 0 ", " 0 ", " 250 ", " 0 ",
        "",
    ]
    out, _ = run_pontoon(dat)                     # PONTOON reads it back
    assert "CONSTANT DISTRIBUTED P= 500 ALL" in out and "F( 2 )=-1000 " in out
    assert "I( 3 )= 3 " in out and "M( 3 )= 250 " in out


def test_gw_basic_writes_single_precision_inputs():
    ans = answers_for(1, 9, "21000000000", "3.2", "12000", ".01", ".01", "12",
                      p=["0"] * 7 + ["12000"])
    dat, _ = run(ans, arithmetic="mbf")
    lines = dat.split("\r\n")
    assert lines[4] == " 3.200000047683716 "
    assert lines[7] == " 9.999999776482582D-03      ; Positive Rigid Rotation"
    assert dat.endswith("\r\n\x1a")


def test_correction_and_menus_follow_the_gotos():
    """Answer 'Y' to the correction question, change item 6 (L), then leave with 8."""
    base = answers_for(2, 3, "1000", "1", "10", ".1", ".1", "5", p="1").split("\r")[:-2]
    # base ends with the loading-menu exit "4" and the final "" (no correction): replace it
    ans = "\r".join(base + ["Y", "6", "7.5", "8", ""]) + "\r"
    dat, screen = run(ans)
    assert " 7.5          ; Member Lengths" in dat
    assert screen.count("IF CORECTION IS NESESERY PRES <Y>") == 2


def test_non_numbers_are_asked_again():
    ans = answers_for(2, 3, "1000", "1", "10", ".1", ".1", "5", p="1")
    ans = ans.replace("\r3\r", "\rthree\r3\r", 1)     # N: a word, then a number
    dat, screen = run(ans)
    assert "?Redo from start" in screen
    assert " 3            ; Number of Nodes" in dat


def test_running_out_of_answers_is_a_clear_error_not_a_hang():
    with pytest.raises(DialogueEnded, match="line 9"):
        run("")
    with pytest.raises(DialogueEnded, match="line 28"):
        run("\r1\r")                                   # no Enter for "PRESS <CR> FOR CONTINUE"


def test_cli_writes_pont_dat(tmp_path):
    ans = answers_for(2, 3, "1000", "1", "10", ".1", ".1", "5", p="1")
    done = subprocess.run([sys.executable, "-m", "legacy.pontinput1", "--dir", str(tmp_path)],
                          input=ans, capture_output=True, text=True, cwd=ROOT)
    assert done.returncode == 0, done.stderr
    assert (tmp_path / "PONT.DAT").read_text().startswith(" 2            ; Structure type")


CASES = ROOT / "legacy" / "cases" / "appendix_h"


def _case(name: str) -> str:
    return (CASES / name).read_bytes().decode("latin-1")


def test_appendix_h_dialogue_gives_the_recorded_pont_dat_files():
    """legacy/cases/appendix_h: PONT.DAT and PONT-double.DAT were written by the transcribed
    PONTINP1.BAS under pcbasic (default, and --double) answering PONTINP1.in / PONTINP1-double.in."""
    assert run(_case("PONTINP1.in"), arithmetic="mbf")[0] == _case("PONT.DAT")
    assert run(_case("PONTINP1-double.in"), arithmetic="mbf-double")[0] == _case("PONT-double.DAT")
    # QuickBASIC reads "3.2" as the double 3.2: the same text as pcbasic --double, without Ctrl-Z
    assert run(_case("PONTINP1.in"))[0] + "\x1a" == _case("PONT-double.DAT")


DIALOGUES = [
    answers_for(1, 9, "21000000000", "3.2", "12000", ".01", ".01", "12", p=["0"] * 7 + ["12000"]),
    answers_for(2, 4, "2.1D10", ["1", "2.5", "3"], ["100", "200", "300"], ".02", ".03", "6",
                p="500", f=["0", "-1000", "0", "0"], m=["0", "0", "250", "0"]),
    "\r".join(answers_for(3, 3, "1000", "1", "10", ".1", ".1", "5", p="1").split("\r")[:-2]
              + ["Y", "6", "7.5", "9", ""]) + "\r",
    answers_for(2, 3, "1000", "1", "10", ".1", ".1", "5", p="1").replace("\r3\r", "\rthree\r3\r", 1),
]


@pytest.mark.parametrize("k", range(len(DIALOGUES)))
def test_mbf_port_matches_pcbasic_live(run_basic, k):
    """The transcribed PONTINP1.BAS under pcbasic and the port's "mbf" model: the same PONT.DAT
    bytes and the same screen."""
    r = run_basic("PONTINP1", {}, stdin=DIALOGUES[k])
    dat, screen = run(DIALOGUES[k], arithmetic="mbf")
    assert r.text("PONT.DAT") == dat
    assert r.stdout == screen
