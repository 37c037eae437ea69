"""legacy.basic: the BASIC semantics PONTOON and PONTINPUT1 rely on.

Expected texts come from running small programs under pcbasic 2.0.8 (GW-BASIC; recorded in
legacy/basic.py's docstring and re-run live in ``test_formats_match_pcbasic_live``), from the
QuickBASIC 4.5 help ("PRINT Statement Details": fixed point for a double whenever 16 digits
suffice, 1.1D-15 prints .0000000000000011, 1.1D-16 prints 1.1D-16) and from Microsoft KB
Q28855 (QuickBASIC 4.x rounds x.5 to even on integer assignment; MBF BASICs round it up).
"""
from __future__ import annotations

from fractions import Fraction

import pytest

from legacy.basic import (COMMA, SEMI, Array, BasicError, Device, SeqFile, arith_for, basic_for,
                          format_number, format_using, parse_number_prefix)
from legacy.xfloat import X


@pytest.mark.parametrize("value, text", [
    (1 / 3, " .3333333333333333"), (1e-17, " 1D-17"), (1e16, " 1D+16"),
    (1e15, " 1000000000000000"), (21000000000.0, " 21000000000"), (1e-16, " .0000000000000001"),
    (0.01, " .01"), (12.0, " 12"), (1 - 2 ** -53, " .9999999999999999"), (-0.5, "-.5"),
    (0.0, " 0"), (1.1e-15, " .0000000000000011"), (1.1e-16, " 1.1D-16"), (3.2, " 3.2"),
])
def test_print_of_a_double(value, text):
    assert format_number(value) == text


@pytest.mark.parametrize("mask, value, text", [
    ("#####.#####", -.000015, "   -0.00002"), ("#####.#####", .0000149, "    0.00001"),
    ("#####.#####", -1e-8, "   -0.00000"), ("#####.#####", 478846.40625, "%478846.40625"),
    ("#####.#####", 1.5, "    1.50000"), ("#####.#####", 0.0, "    0.00000"),
    ("#.##", -.5, "-.50"), ("#.##", .5, "0.50"), ("#.##", -1.005, "%-1.01"),
    ("#####", 3, "    3"), ("####.######", -0.0201, "  -0.020100"),
])
def test_print_using(mask, value, text):
    assert format_using(mask, value) == text


def test_print_lists_zones_and_separators():
    d = Device(arith_for("x87"))
    d.print(1, COMMA, "A", SEMI, 2)
    d.print("R(", SEMI, 5, SEMI, ")=", SEMI, X.of(1.0) - X.of(2.0 ** -53))
    d.print("X", SEMI)
    d.print(-3)
    assert d.getvalue() == " 1            A 2 \r\nR( 5 )= .9999999999999999 \r\nX-3 \r\n"


def test_integer_assignment_rounding_by_dialect():
    qb, gw = arith_for("x87"), arith_for("mbf")
    assert [qb.cint(X.of(v)) for v in (0.5, 1.5, 2.5, 3.5, -2.5)] == [0, 2, 2, 4, -2]
    assert [gw.cint(gw.num(v)) for v in (0.5, 1.5, 2.5, 3.5, -2.5)] == [1, 2, 3, 4, -3]
    with pytest.raises(BasicError, match="Overflow"):
        qb.cint(X.of(32767.5))


def test_arrays_round_subscripts_and_check_bounds():
    a = Array(arith_for("x87"), (4, 4))
    a[X.of(1.5), 1] = X.of(0.1) + X.of(0.2)        # 1.5 -> 2 (half even)
    assert a[2, 1].to_double() == 0.1 + 0.2 and a[2, 1].to_double() != 0.3
    with pytest.raises(BasicError, match="Subscript out of range"):
        a[5, 1]
    with pytest.raises(BasicError, match="Subscript out of range"):
        a[-1, 1]
    g = Array(arith_for("mbf"), (4,))
    with pytest.raises(BasicError, match="Illegal function call"):
        g[-1]
    j = Array(arith_for("x87"), (3,), "int")
    j[1] = X.of(2.5)
    assert j[1] == 2


def test_double_variables_round_each_assignment():
    """The x87 model keeps 64 bits inside an expression and rounds once on the store."""
    qb = arith_for("x87")
    x = X.of(1.0) + X.of(2.0 ** -60)               # exact in 64 bits
    assert x != 1.0 and qb.store(x) == 1.0


class _NS:
    def __init__(self):
        self.arith = arith_for("x87")


def test_for_loops_like_basic():
    ns = _NS()
    seen = []
    for _ in basic_for(ns, "i", 1, X.of(3.0)):
        seen.append(ns.i)
    assert seen == [1, 2, 3] and ns.i == 4
    seen = []
    for _ in basic_for(ns, "i", 5, 4):
        seen.append(ns.i)
    assert seen == [] and ns.i == 5               # skipped, variable left at the start value
    seen = []
    for _ in basic_for(ns, "i", 1, 9, 2):
        seen.append(ns.i)
        if ns.i == 3:
            ns.i = 6                              # the body may move the variable
    assert seen == [1, 3, 8] and ns.i == 10


def test_line_input_and_input_number_read_pont_dat_as_basic_does():
    text = "1 2\r\nLINE2\r\n3\r\nLINE4\r\n5, 6  \r\nLINE6\r\nabc\r\n 7 \r\n\x1a junk"
    f = SeqFile(text, arith_for("x87"))
    assert (f.input_number(), f.input_number(), f.line_input()) == (1, 2, "LINE2")
    assert (f.input_number(), f.line_input()) == (3, "LINE4")
    assert (f.input_number(), f.input_number(), f.line_input()) == (5, 6, "LINE6")
    assert f.input_number() == 0                  # a non-number reads as 0
    assert f.input_number() == 7
    with pytest.raises(BasicError, match="Input past end"):
        f.input_number()                          # Ctrl-Z ends the file


def test_val_and_input_precision_by_dialect():
    qb, gw = arith_for("x87"), arith_for("mbf")
    assert qb.read_number("  3.2   ; comment").to_double() == 3.2
    assert gw.exact(gw.read_number(" 3.2 ")) == Fraction(3.2000000476837158203125)
    assert gw.exact(gw.read_number(" 3.2# ")) != Fraction(3.2000000476837158203125)
    assert float(gw.exact(gw.read_number("21000000000"))) == 21000000000.0
    assert qb.read_number("; no number") == 0
    assert parse_number_prefix(" 1 2 .5D1x") == (Fraction(125), 3, True)


def test_formats_match_pcbasic_live(tmp_path, run_basic):
    """The formatting rules above, checked against pcbasic itself (one short run)."""
    import subprocess
    from legacy import oracle
    prog = ('10 DEFDBL A-Z: DEFINT I-J: OPEN "O", #1, "T.TXT"\r\n'
            '20 PRINT #1, USING "#####.#####"; -.000015#; -.00000001#; 478846.40625#\r\n'
            '30 PRINT #1, 1#/3; 1D-17; 1D+15; 21000000000#; .01#; 1 - 1#/2^53\r\n'
            '40 I = 2.5: J = -2.5: PRINT #1, I; J: CLOSE\r\n')
    (tmp_path / "T.BAS").write_text(prog, newline="")
    subprocess.run([oracle.tool_path("pcbasic"), "T.BAS", "--interface=none", "--quit=True"],
                   cwd=tmp_path, input=b"\n", capture_output=True, timeout=120)
    got = next(p for p in tmp_path.iterdir() if p.name.upper() == "T.TXT").read_bytes()
    lines = got.decode("latin-1").rstrip("\x1a").split("\r\n")
    gw = arith_for("mbf")
    assert lines[0] == "".join(gw.using("#####.#####", gw.read_number(v))
                               for v in ("-.000015#", "-.00000001#", "478846.40625#"))
    assert lines[0] == "   -0.00002   -0.00000%478846.40625"
    assert lines[1] == " .3333333333333333  1D-17  1000000000000000  21000000000  .01  .9999999999999999 "
    assert lines[2] == " 3 -3 "
