"""PONTOON (thesis appendix G): hinged-rigid in-line array as beams on an elastic foundation.

Translated line by line from the GW-BASIC/QuickBASIC program of appendix G (thesis text lines
4328-4966; the transcription is ``legacy/sources/PONTOON.BAS``). Each statement carries the BASIC
line number it translates; quirks carry ``# QUIRK n:`` (entries in ``legacy/quirks/PONTOON.md``).

Names are the original's, lower case: a scalar ``X`` is ``self.x``, an array ``X()`` is
``self.x_`` (BASIC keeps scalars and arrays apart, and PONTOON has both ``AI`` and ``AI()``, ``R``
and ``R()``...), a string ``D$`` is ``self.d_s``, ``J$()`` is ``self.j_s_``. Assignments follow
``DEFDBL A-Z: DEFINT I-J`` (line 2): a name starting with I or J is an integer (assignment rounds),
every other one a double (assignment rounds the expression to double). Subroutines are methods
named after their first line (``gosub_109``); a GOSUB into the middle of a subroutine calls the
method of the line it enters (``gosub_409``, ``gosub_390``), and ``RETURN 56`` is the exception
:class:`_Return56`.

Variables (section 4.1.9): N joints, N-1 members (elements) of length L (LL for the last member of
a symmetric half structure), EE Young's modulus, AI(I) second moment, KK(I) foundation modulus,
P(I) distributed load, AF(I), M(I) joint force and moment, T1 / T2 the positive / negative
locking rotation, J(I) the joint state (-1 locked negative, 0 hinged, 1 locked positive), K(,) the
banded global stiffness (column 4 the diagonal), F() the load vector, KA(,) / FA() their
factorised / solved copies, KB(,) one element's stiffness, T1(I) M1(I) T2(I) M2(I) one cycle's end
forces, TL ML TR MR / Y RT their sums over the cycles (forces, deflections, rotations), T(I) the
accumulated relative rotation of joint I, TT(I) its rate per unit load factor, R(S) the load
factor of cycle S, R their sum.

Use: ``python -m legacy.pontoon [--masks printed|appendix-h] [--arithmetic x87|ieee|mbf|mbf-double]
[--dim 200|150] [--max-cycles N]`` in a folder holding PONT.DAT writes pont.out and prints the
original's screen messages; or :func:`run` from Python.

Number models (legacy/quirks/PONTOON.md has the measured table): ``x87`` (default) is QuickBASIC
on an x87 and reproduces all 300 printed fields of Appendix H with ``--masks appendix-h``;
``ieee`` gives 294; ``mbf`` and ``mbf-double`` are GW-BASIC as pcbasic runs
legacy/sources/PONTOON.BAS (without / with --double) and write the same bytes as pcbasic.
"""
from __future__ import annotations

import argparse
import linecache
import re
import sys
from pathlib import Path
from typing import Any

from legacy.basic import (COMMA, SEMI, Array, BasicError, DefdblDefintIJ, Device, SeqFile, arith_for, basic_for)

__all__ = ["run", "main", "MASKS", "NonTermination", "PontoonError", "MAX_CYCLES", "ARITHMETICS"]

#: the number models (legacy.basic.arith_for)
ARITHMETICS = ("x87", "ieee", "mbf", "mbf-double")

#: the PRINT USING masks of lines 101, 105, 106: (integer field, joint values, member forces).
#: "printed" is appendix G as printed; "appendix-h" is the repair that gives Appendix H's layout
#: (6 decimals for DEFL.Y/ROTN.Z, 4 for SHEAR.Y/MOMENT.Z, same 11-character field width).
MASKS = {
    "printed": ("#####", "#####.#####", "#####.#####"),
    "appendix-h": ("#####", "####.######", "######.####"),
}

#: load cycles (executions of line 62, all passes together) after which the port gives up
MAX_CYCLES = 1000


class NonTermination(RuntimeError):
    """The original would not finish: the port stopped it after a bounded number of cycles."""


class PontoonError(RuntimeError):
    """A BASIC run-time error of the original, with what it had printed until then."""

    def __init__(self, error: BasicError, pont_out: str, screen: str):
        super().__init__(str(error))
        self.error, self.pont_out, self.screen = error, pont_out, screen


class _Return56(Exception):
    """``RETURN 56`` (line 209): leave subroutine 3 and go on at line 56."""


class _End(Exception):
    """``END`` (lines 95, 147)."""




class Pontoon(DefdblDefintIJ):
    """The state of one run of PONTOON: every BASIC variable is an attribute (see module doc)."""

    # line 2: DEFDBL A-Z: DEFINT I-J (the variables: legacy.basic.DefdblDefintIJ)
    INTERNAL = frozenset({"arith", "scr", "out", "dat", "masks", "cycles", "max_cycles", "passes",
                          "line", "dim"})

    def __init__(self, pont_dat: str, masks: str = "printed", arithmetic: str = "x87",
                 max_cycles: int = MAX_CYCLES, dim: int = 200):
        if masks not in MASKS:
            raise ValueError(f"masks: {masks!r} is not one of {sorted(MASKS)}")
        self.arith = arith_for(arithmetic)
        self.masks = MASKS[masks]
        self.scr = Device(self.arith)
        self.out = Device(self.arith)
        if hasattr(self.arith, "screen"):
            self.arith.screen = self.scr      # GW-BASIC's soft errors print on the screen
        self.dat = pont_dat
        self.cycles = 0
        self.passes = 0
        self.max_cycles = max_cycles
        self.line = 0
        self.dim = dim

    # -------------------------------------------------------------------------------------
    def c(self, text: str) -> Any:
        """An unsuffixed literal such as ``.0976``: a single-precision constant."""
        return self.arith.lit(text)

    def div(self, a: Any, b: Any) -> Any:
        """``a / b`` with the dialect's division by zero."""
        return self.arith.div(a, b)

    def sqr(self, a: Any) -> Any:
        return self.arith.sqr(a)

    def int_(self, a: Any) -> Any:
        return self.arith.int_(a)

    # -------------------------------------------------------------------------------------
    def program(self) -> None:
        """Lines 1-95, the main program."""
        ar = self.arith
        # 1 CLOSE
        # 2 DEFDBL A-Z: DEFINT I-J                      (see __setattr__)
        # 3 DIM AI(150), K(150, 4), F(150), KK(150), P(150), AF(150), M(150), EI(150), T1(150),
        #   T2(150), M1(150), M2(150), TL(150), TR(150), ML(150), MR(150), T(150), J(150), Y(150),
        #   RT(150), KA(150, 4), KB(4, 4), R(100), FA(150), TT(150)
        # QUIRK 9: the thesis prints 200 (N up to 100), the transcription has 150 for pcbasic's
        # memory; the bound is self.dim: 200 by default, run(..., dim=150) to match PONTOON.BAS
        self.line = 3
        d = self.dim
        for name in ("ai", "f", "kk", "p", "af", "m", "ei", "t1", "t2", "m1", "m2", "tl", "tr",
                     "ml", "mr", "t", "y", "rt", "fa", "tt"):
            setattr(self, name + "_", Array(ar, (d,), "dbl", name.upper()))
        self.k_ = Array(ar, (d, 4), "dbl", "K")
        self.ka_ = Array(ar, (d, 4), "dbl", "KA")
        self.kb_ = Array(ar, (4, 4), "dbl", "KB")
        self.r_ = Array(ar, (100,), "dbl", "R")
        self.j_ = Array(ar, (d,), "int", "J")
        self.j_s_ = Array(ar, (10,), "str", "J$")     # undimensioned: 0 TO 10
        self.s_s_ = Array(ar, (10,), "str", "S$")
        # 4 COLOR 7, 1: CLS : J$(0) = "fixed (-)": J$(1) = "pin": J$(2) = "fixed (+)":
        #   S$(1) = "SYMMETRIC STRUCTURE": S$(2) = "ANTISYMMETRIC STRUCTURE":
        #   S$(3) = "BEAM ON ELASTIC FOUNDATION"
        self.line = 4
        self.j_s_[0] = "fixed (-)"
        self.j_s_[1] = "pin"
        self.j_s_[2] = "fixed (+)"
        self.s_s_[1] = "SYMMETRIC STRUCTURE"
        self.s_s_[2] = "ANTISYMMETRIC STRUCTURE"
        self.s_s_[3] = "BEAM ON ELASTIC FOUNDATION"
        # 5 PRINT " **BEGINNING THE PROGRAM **"
        self.scr.print(" **BEGINNING THE PROGRAM **")
        # 6 OPEN "I", 1, "PONT.DAT": PRINT      (the thesis prints "C:\BASIC\PONT.DAT")
        dat = SeqFile(self.dat, ar)
        self.scr.print()
        self.read_input(dat)
        # 23 CLOSE: OPEN "O", #1, "pont.out"      (the caller writes the text it returns)
        self.write_header()
        self.run_cycles()

    def read_input(self, dat: SeqFile) -> None:
        """Lines 7-22: read PONT.DAT."""
        # QUIRK 14: a non-number reads as 0; a missing line is "Input past end"
        # 7 LINE INPUT #1, D$: M0 = VAL(D$)
        self.line = 7
        self.d_s = dat.line_input()
        self.m0 = self.arith.read_number(self.d_s)
        # 8 LINE INPUT #1, D$: N = VAL(D$)
        self.line = 8
        self.d_s = dat.line_input()
        self.n = self.arith.read_number(self.d_s)
        # 9 LINE INPUT #1, D$: EE = VAL(D$)
        self.line = 9
        self.d_s = dat.line_input()
        self.ee = self.arith.read_number(self.d_s)
        # 10 LINE INPUT #1, D$: M2 = VAL(D$)
        self.line = 10
        self.d_s = dat.line_input()
        self.m2 = self.arith.read_number(self.d_s)
        # 11 IF M2 = 1 THEN INPUT #1, AI: FOR I = 1 TO N - 1: AI(I) = AI: NEXT
        #    ELSE FOR I = 1 TO N - 1: INPUT #1, AI(I): NEXT I
        self.line = 11
        if self.m2 == 1:
            self.ai = dat.input_number()
            for _ in basic_for(self, "i", 1, self.n - 1):
                self.ai_[self.i] = self.ai
        else:
            for _ in basic_for(self, "i", 1, self.n - 1):
                self.ai_[self.i] = dat.input_number()
        # 12 LINE INPUT #1, D$: M3 = VAL(D$)
        self.line = 12
        self.d_s = dat.line_input()
        self.m3 = self.arith.read_number(self.d_s)
        # 13 IF M3 = 1 THEN INPUT #1, KK: FOR I = 1 TO N - 1: KK(I) = KK: NEXT
        #    ELSE FOR I = 1 TO N - 1: INPUT #1, KK(I): NEXT
        self.line = 13
        if self.m3 == 1:
            self.kk = dat.input_number()
            for _ in basic_for(self, "i", 1, self.n - 1):
                self.kk_[self.i] = self.kk
        else:
            for _ in basic_for(self, "i", 1, self.n - 1):
                self.kk_[self.i] = dat.input_number()
        # 14 LINE INPUT #1, D$: T1 = ABS(VAL(D$))
        self.line = 14
        self.d_s = dat.line_input()
        self.t1 = abs(self.arith.read_number(self.d_s))
        # 15 LINE INPUT #1, D$: T2 = -ABS(VAL(D$))
        self.line = 15
        self.d_s = dat.line_input()
        self.t2 = -abs(self.arith.read_number(self.d_s))
        # 16 LINE INPUT #1, D$: L = ABS(VAL(D$))
        self.line = 16
        self.d_s = dat.line_input()
        self.l = abs(self.arith.read_number(self.d_s))
        # 17 INPUT #1, M6, M7, M8, M9, M10
        self.line = 17
        self.m6 = dat.input_number()
        self.m7 = dat.input_number()
        self.m8 = dat.input_number()
        self.m9 = dat.input_number()
        self.m10 = dat.input_number()
        # 18 LINE INPUT #1, D$
        self.line = 18
        self.d_s = dat.line_input()
        # 19 IF M9 = 1 THEN INPUT #1, P: FOR I = 1 TO N - 1: P(I) = P: NEXT
        self.line = 19
        if self.m9 == 1:
            self.p = dat.input_number()
            for _ in basic_for(self, "i", 1, self.n - 1):
                self.p_[self.i] = self.p
        # 20 IF M10 = 1 THEN FOR I = 1 TO N - 1: INPUT #1, P(I): NEXT I
        self.line = 20
        if self.m10 == 1:
            for _ in basic_for(self, "i", 1, self.n - 1):
                self.p_[self.i] = dat.input_number()
        # 21 IF M7 = 1 THEN FOR I = 1 TO N: INPUT #1, AF(I): NEXT I
        self.line = 21
        if self.m7 == 1:
            for _ in basic_for(self, "i", 1, self.n):
                self.af_[self.i] = dat.input_number()
        # 22 IF M8 = 1 THEN FOR I = 1 TO N: INPUT #1, M(I): NEXT I
        self.line = 22
        if self.m8 == 1:
            for _ in basic_for(self, "i", 1, self.n):
                self.m_[self.i] = dat.input_number()

    def write_header(self) -> None:
        """Lines 24-52: the input echo at the top of pont.out."""
        o = self.out
        # 24 PRINT #1, "IN THE NAME OF GOD"
        self.line = 24
        o.print("IN THE NAME OF GOD")
        # 25 PRINT #1, "ANALYSIS OF THE FLOATING STRUCTUR"
        o.print("ANALYSIS OF THE FLOATING STRUCTUR")
        # 26 PRINT #1, S$(M0)
        self.line = 26
        o.print(self.s_s_[self.m0])
        # 27 PRINT #1, "NUMBER OF JOINTS:"; N
        self.line = 27
        o.print("NUMBER OF JOINTS:", SEMI, self.n)
        # 28 PRINT #1, "NUMBER OF MEMBERS:"; N - 1
        o.print("NUMBER OF MEMBERS:", SEMI, self.n - 1)
        # 29 PRINT #1, "CONSTANT E"; EE; "ALL"
        o.print("CONSTANT E", SEMI, self.ee, SEMI, "ALL")
        # 30 PRINT #1, "MEMBER PROPERTIES:"
        o.print("MEMBER PROPERTIES:")
        # 31 IF M2 = 1 THEN 33
        self.line = 31
        if not self.m2 == 1:
            # 32 FOR J = 1 TO N - 1: PRINT #1, "I("; J; ")="; AI(J): NEXT J: GOTO 34
            self.line = 32
            for _ in basic_for(self, "j", 1, self.n - 1):
                o.print("I(", SEMI, self.j, SEMI, ")=", SEMI, self.ai_[self.j])
        else:
            # 33 PRINT #1, "CONSTANT I"; AI(1); "ALL"
            self.line = 33
            o.print("CONSTANT I", SEMI, self.ai_[1], SEMI, "ALL")
        # 34 PRINT #1, "SPRING COEFICENT:"
        o.print("SPRING COEFICENT:")
        # 35 IF M3 = 1 THEN 37
        self.line = 35
        if not self.m3 == 1:
            # 36 FOR J = 1 TO N - 1: PRINT #1, "K("; J; ")="; KK(J): NEXT J: GOTO 38
            self.line = 36
            for _ in basic_for(self, "j", 1, self.n - 1):
                o.print("K(", SEMI, self.j, SEMI, ")=", SEMI, self.kk_[self.j])
        else:
            # 37 PRINT #1, "CONSTANT K"; KK(1); "ALL"
            self.line = 37
            o.print("CONSTANT K", SEMI, self.kk_[1], SEMI, "ALL")
        # 38 PRINT #1, "RIGID ROTATIONS:"
        o.print("RIGID ROTATIONS:")
        # 39 PRINT #1, "POSETIVE ROTATION:"; T1: PRINT #1, "NEGATIVE ROTATION:"; T2
        o.print("POSETIVE ROTATION:", SEMI, self.t1)
        o.print("NEGATIVE ROTATION:", SEMI, self.t2)
        # 40 PRINT #1, "CONSTANT MEMBERS LENGTH:"; L; "ALL"
        o.print("CONSTANT MEMBERS LENGTH:", SEMI, self.l, SEMI, "ALL")
        # 41 PRINT #1, "LOADING CASES:"
        o.print("LOADING CASES:")
        # 42 IF M6 = 1 THEN PRINT #1, "MEMBERS LOADS:"
        if self.m6 == 1:
            o.print("MEMBERS LOADS:")
        # 43 IF M9 = 1 THEN PRINT #1, "CONSTANT DISTRIBUTED P="; P(1); "ALL"
        self.line = 43
        if self.m9 == 1:
            o.print("CONSTANT DISTRIBUTED P=", SEMI, self.p_[1], SEMI, "ALL")
        # 44 IF M10 <> 1 THEN 47
        if self.m10 == 1:
            # 45 FOR J = 1 TO N - 1: IF P(J) <> 0 THEN PRINT #1, "P("; J; ")="; P(J)
            # 46 NEXT J
            self.line = 45
            for _ in basic_for(self, "j", 1, self.n - 1):
                if self.p_[self.j] != 0:
                    o.print("P(", SEMI, self.j, SEMI, ")=", SEMI, self.p_[self.j])
        # 47 IF M7 <> 1 THEN 50
        if self.m7 == 1:
            # 48 PRINT #1, "JOINT LOADS:": FOR J = 1 TO N: IF AF(J) <> 0 THEN
            #    PRINT #1, "F("; J; ")="; AF(J)
            # 49 NEXT J
            self.line = 48
            o.print("JOINT LOADS:")
            for _ in basic_for(self, "j", 1, self.n):
                if self.af_[self.j] != 0:
                    o.print("F(", SEMI, self.j, SEMI, ")=", SEMI, self.af_[self.j])
        # 50 IF M8 <> 1 THEN 53
        if self.m8 == 1:
            # 51 PRINT #1, "JOINT MOMENTS:": FOR J = 1 TO N: IF M(J) <> 0 THEN
            #    PRINT #1, "M("; J; ")="; M(J)
            # 52 NEXT J
            self.line = 51
            o.print("JOINT MOMENTS:")
            for _ in basic_for(self, "j", 1, self.n):
                if self.m_[self.j] != 0:
                    o.print("M(", SEMI, self.j, SEMI, ")=", SEMI, self.m_[self.j])
        # 53 REM
        # 54 REM BEGINNING THE PROGRAM

    def _count_cycle(self) -> None:
        self.cycles += 1
        if self.cycles > self.max_cycles:
            raise NonTermination(
                f"PONTOON did not finish: stopped after {self.max_cycles} load cycles "
                f"(line 62; {self.passes} restart(s) through RETURN 56 at line 209, where the "
                f"load factor sum R reached exactly 1); the original would go on cycling")

    def run_cycles(self) -> None:
        """Lines 55-95: the load cycles (a small state machine for GOTO 86 / RETURN 56)."""
        scr = self.scr
        # 55 IF M0 = 3 THEN GOSUB 453: R = 1: S = 1: R(S) = 1: GOTO 86
        self.line = 55
        goto = 56
        if self.m0 == 3:
            self.gosub_453()
            self.r = 1
            self.s = 1
            self.r_[self.s] = 1
            goto = 86
        while True:
            if goto == 56:
                # 56 LL = L: LP = L: IF M0 = 1 THEN LL = L / 2
                self.line = 56
                self.ll = self.l
                self.lp = self.l
                if self.m0 == 1:
                    self.ll = self.l / 2
                # 57 F(1) = AF(1): F(2) = M(1): O = 0
                self.line = 57
                self.f_[1] = self.af_[1]
                self.f_[2] = self.m_[1]
                self.o = 0
                # 58 FOR I = 1 TO N - 1: J1 = 2 * I - 1: EI(I) = EE * AI(I): J(I) = 0
                # 59 GOSUB 223
                # 60 NEXT I: IF M0 = 1 THEN J(N) = 1: SS = N: L = LL: GOSUB 319: L = LP
                self.line = 58
                for _ in basic_for(self, "i", 1, self.n - 1):
                    self.j1 = 2 * self.i - 1
                    self.ei_[self.i] = self.ee * self.ai_[self.i]
                    self.j_[self.i] = 0
                    self.gosub_223()
                self.line = 60
                if self.m0 == 1:
                    self.j_[self.n] = 1
                    self.ss = self.n
                    self.l = self.ll
                    self.gosub_319()
                    self.l = self.lp
                # 61 S = 0: R = 0
                self.s = 0
                self.r = 0
                goto = 62
            if goto == 62:
                # 62 S = S + 1: PRINT : PRINT : PRINT "BEGINNING THE CYCLE("; S; ")"
                self.line = 62
                self._count_cycle()
                self.s = self.s + 1
                scr.print()
                scr.print()
                scr.print("BEGINNING THE CYCLE(", SEMI, self.s, SEMI, ")")
                # 63 GOSUB 109
                self.line = 63
                self.gosub_109()
                # 64 FOR I = 1 TO N - 1: IF I = N - 1 THEN L = LL
                self.line = 64
                for _ in basic_for(self, "i", 1, self.n - 1):
                    if self.i == self.n - 1:
                        self.l = self.ll
                    # 65 IF J(I) <> 0 THEN 69
                    if self.j_[self.i] == 0:
                        # 66 IF J(I + 1) = 0 THEN GOSUB 234
                        if self.j_[self.i + 1] == 0:
                            self.gosub_234()
                        # 67 IF J(I + 1) <> 0 THEN GOSUB 248
                        if self.j_[self.i + 1] != 0:
                            self.gosub_248()
                        # 68 GOTO 71
                    else:
                        # 69 IF J(I + 1) = 0 THEN GOSUB 265
                        if self.j_[self.i + 1] == 0:
                            self.gosub_265()
                        # 70 IF J(I + 1) <> 0 THEN GOSUB 281
                        if self.j_[self.i + 1] != 0:
                            self.gosub_281()
                    # 71 T1(I) = 0: M1(I) = 0: T2(I) = 0: M2(I) = 0
                    self.line = 71
                    i = self.i
                    self.t1_[i] = 0
                    self.m1_[i] = 0
                    self.t2_[i] = 0
                    self.m2_[i] = 0
                    # 72 FOR J = 1 TO 4: IXJ = 2 * I - 2 + J
                    for j in range(1, 5):
                        self.j = j
                        self.ixj = 2 * self.i - 2 + self.j
                        fa = self.fa_[self.ixj]
                        # 73 T1(I) = T1(I) + KB(1, J) * FA(IXJ)
                        self.t1_[i] = self.t1_[i] + self.kb_[1, j] * fa
                        # 74 M1(I) = M1(I) + KB(2, J) * FA(IXJ)
                        self.m1_[i] = self.m1_[i] + self.kb_[2, j] * fa
                        # 75 T2(I) = T2(I) - KB(3, J) * FA(IXJ)
                        self.t2_[i] = self.t2_[i] - self.kb_[3, j] * fa
                        # 76 M2(I) = M2(I) - KB(4, J) * FA(IXJ)
                        self.m2_[i] = self.m2_[i] - self.kb_[4, j] * fa
                    # 77 NEXT J
                    self.j = 5
                    # 78 IF J(I) <> 0 THEN 82
                    self.line = 78
                    if self.j_[self.i] == 0:
                        # 79 IF J(I + 1) = 0 THEN GOSUB 295
                        if self.j_[self.i + 1] == 0:
                            self.gosub_295()
                        # 80 IF J(I + 1) <> 0 THEN GOSUB 300
                        if self.j_[self.i + 1] != 0:
                            self.gosub_300()
                        # 81 GOTO 84
                    else:
                        # 82 IF J(I + 1) = 0 THEN GOSUB 306
                        if self.j_[self.i + 1] == 0:
                            self.gosub_306()
                        # 83 IF J(I + 1) <> 0 THEN GOSUB 312
                        if self.j_[self.i + 1] != 0:
                            self.gosub_312()
                # 84 NEXT I: L = LP
                self.l = self.lp
                # 85 GOSUB 171: FOR I = 1 TO N: PRINT I, J$(J(I) + 1): NEXT I
                self.line = 85
                try:
                    self.gosub_171()
                except _Return56:
                    self.passes += 1
                    goto = 56
                    continue
                for _ in basic_for(self, "i", 1, self.n):
                    scr.print(self.i, COMMA, self.j_s_[self.j_[self.i] + 1])
                goto = 86
            if goto == 86:
                # 86 PRINT "R="; R: FOR I = 1 TO N - 1: Y(I) = Y(I) + FA(2 * I - 1) * R(S)
                # 87 RT(I) = RT(I) + FA(2 * I) * R(S)
                # 88 TL(I) = TL(I) + T1(I) * R(S)
                # 89 ML(I) = ML(I) + M1(I) * R(S)
                # 90 TR(I) = TR(I) + T2(I) * R(S)
                # 91 MR(I) = MR(I) + M2(I) * R(S)
                # 92 NEXT I
                self.line = 86
                scr.print("R=", SEMI, self.r)
                rs = self.r_[self.s]
                for _ in basic_for(self, "i", 1, self.n - 1):
                    i = self.i
                    self.y_[i] = self.y_[i] + self.fa_[2 * i - 1] * rs
                    self.rt_[i] = self.rt_[i] + self.fa_[2 * i] * rs
                    self.tl_[i] = self.tl_[i] + self.t1_[i] * rs
                    self.ml_[i] = self.ml_[i] + self.m1_[i] * rs
                    self.tr_[i] = self.tr_[i] + self.t2_[i] * rs
                    self.mr_[i] = self.mr_[i] + self.m2_[i] * rs
                # 93 Y(N) = Y(N) + FA(2 * N - 1) * R(S)
                self.line = 93
                self.y_[self.n] = self.y_[self.n] + self.fa_[2 * self.n - 1] * rs
                # 94 RT(N) = RT(N) + FA(2 * N) * R(S)
                self.rt_[self.n] = self.rt_[self.n] + self.fa_[2 * self.n] * rs
                # 95 GOSUB 96: IF R >= 1 THEN : END ELSE GOTO 62
                self.line = 95
                self.gosub_96()
                if self.r >= 1:
                    raise _End()
                goto = 62

    # ---- SUBROUTINE NO.1: print a cycle's results ---------------------------------------
    def gosub_96(self) -> None:
        """Lines 96-108: R(S) made cumulative, then the joint and member-end table."""
        o = self.out
        mi, mj, mf = self.masks
        # 97 PRINT #1, "CYCLE LOADS;": R(S) = R(S) + R(S - 1)
        # QUIRK 13: R(S) becomes the cumulative load factor (printed), after its use
        self.line = 97
        o.print("CYCLE LOADS;")
        self.r_[self.s] = self.r_[self.s] + self.r_[self.s - 1]
        # 98 PRINT #1, "R("; S; ")="; R(S)
        o.print("R(", SEMI, self.s, SEMI, ")=", SEMI, self.r_[self.s])
        # 99 PRINT #1, " ": PRINT #1, "  DISPLACEMENTS OF ALL JOINTS:"
        o.print(" ")
        o.print("  DISPLACEMENTS OF ALL JOINTS:")
        # 100 PRINT #1, "  JNT  DEFL.Y    ROTN.Z    COND."
        o.print("  JNT  DEFL.Y    ROTN.Z    COND.")
        # 101 FOR I = 1 TO N: PRINT #1, USING "#####"; I; : PRINT #1, USING "#####.#####";
        #     Y(I); RT(I); : PRINT #1, "    "; J$(J(I) + 1): NEXT I
        # QUIRK 1: the masks of lines 101, 105, 106 as printed cannot give Appendix H's layout
        self.line = 101
        for _ in basic_for(self, "i", 1, self.n):
            o.print_using(mi, self.i, newline=False)
            o.print_using(mj, self.y_[self.i], self.rt_[self.i], newline=False)
            o.print("    ", SEMI, self.j_s_[self.j_[self.i] + 1])
        # 102 PRINT #1, " ": PRINT #1, " FORCES AT END OF MEMBERS"
        o.print(" ")
        o.print(" FORCES AT END OF MEMBERS")
        # 103 PRINT #1, " MBR JNT  SHEAR.Y    MOMENT.Z"
        o.print(" MBR JNT  SHEAR.Y    MOMENT.Z")
        # 104 FOR I = 1 TO N - 1
        self.line = 104
        for _ in basic_for(self, "i", 1, self.n - 1):
            # 105 PRINT #1, USING "#####"; I; : PRINT #1, USING "#####.#####"; TL(I); :
            #     PRINT #1, USING "#####.#####"; ML(I)
            o.print_using(mi, self.i, newline=False)
            o.print_using(mf, self.tl_[self.i], newline=False)
            o.print_using(mf, self.ml_[self.i])
            # 106 PRINT #1, USING "#####"; I + 1; : PRINT #1, USING "#####.#####"; TR(I); :
            #     PRINT #1, USING "#####.#####"; MR(I)
            o.print_using(mi, self.i + 1, newline=False)
            o.print_using(mf, self.tr_[self.i], newline=False)
            o.print_using(mf, self.mr_[self.i])
        # 107 NEXT: PRINT #1, "*****"
        o.print("*****")
        # 108 RETURN

    # ---- SUBROUTINE NO.2: banded Cholesky solution ---------------------------------------
    def gosub_109(self) -> None:
        """Lines 109-170: copy K, F into KA, FA (rotation rows of hinged joints zeroed), factorise
        KA = L L^T in band storage (column 4 the diagonal, column 4-d the d-th sub-diagonal),
        forward and backward sweeps: FA becomes the deflections and rotations."""
        scr = self.scr
        ka, k, fa, f, jj = self.ka_, self.k_, self.fa_, self.f_, self.j_
        # 110 FOR I = 1 TO 2 * N - 1 STEP 2: FOR J = 1 TO 4: KA(I, J) = K(I, J)
        # 111 IF J(I / 2 + .5) = 0 THEN KA(I + 1, J) = 0 ELSE KA(I + 1, J) = K(I + 1, J)
        # QUIRK 17: only the row of the hinged rotation is zeroed, not its column below
        # 112 NEXT J: FA(I) = F(I): IF J(I / 2 + .5) = 0 THEN FA(I + 1) = 0 ELSE FA(I + 1) = F(I + 1)
        # QUIRK 18: FA(I + 1) = 0 drops a joint moment on a hinged joint
        # 113 NEXT I
        self.line = 110
        for _ in basic_for(self, "i", 1, 2 * self.n - 1, 2):
            i = self.i
            for j in range(1, 5):
                self.j = j
                ka[i, j] = k[i, j]
                if jj[i / 2 + .5] == 0:
                    ka[i + 1, j] = 0
                else:
                    ka[i + 1, j] = k[i + 1, j]
            self.j = 5
            fa[i] = f[i]
            if jj[i / 2 + .5] == 0:
                fa[i + 1] = 0
            else:
                fa[i + 1] = f[i + 1]
        # 114 A = KA(1, 4): PRINT "Reducing joint 1"
        self.line = 114
        self.a = ka[1, 4]
        scr.print("Reducing joint 1")
        # 115 IF A <= 0 THEN 146
        if self.a <= 0:
            return self._not_positive_definite()
        # 116 KA(1, 4) = SQR(A)
        ka[1, 4] = self.sqr(self.a)
        # 117 FOR I = 2 TO 4: Z = 5 - I
        # 118 KA(I, Z) = KA(I, Z) / KA(1, 4)
        # 119 NEXT I
        self.line = 117
        for i in range(2, 5):
            self.i = i
            self.z = 5 - i
            ka[i, self.z] = self.div(ka[i, self.z], ka[1, 4])
        self.i = 5
        # 120 FOR J = 2 TO 2 * N - 1: IF J - INT(J / 2) * 2 = 1 THEN PRINT "Reducing joint";
        #     INT(J / 2 + .5)
        # QUIRK 2: the factorisation stops at row 2N-1: row 2N (the last rotation) is never reduced
        self.line = 120
        n2 = 2 * self.n
        for _ in basic_for(self, "j", 2, n2 - 1):
            j = self.j
            if j - self.int_(j / 2) * 2 == 1:
                scr.print("Reducing joint", SEMI, self.int_(j / 2 + .5))
            # 121 IF KA(J, 4) = 0 THEN 144
            # QUIRK 3: a zero pivot (the rotation row of a hinged joint) is skipped
            self.line = 121
            if ka[j, 4] == 0:
                continue
            # 122 X = 0: IF J > 4 THEN 127
            self.x = 0
            if not j > 4:
                # 123 FOR IXJ = 1 TO J - 1: Z = 4 - J + IXJ
                # 124 X = X + KA(J, Z) * KA(J, Z)
                # 125 NEXT IXJ
                lo = 1
                # 126 GOTO 130
            else:
                # 127 FOR IXJ = J - 3 TO J - 1: Z = 4 - J + IXJ
                # 128 X = X + KA(J, Z) * KA(J, Z)
                # 129 NEXT IXJ
                lo = j - 3
            for ixj in range(lo, j):
                self.z = 4 - j + ixj
                self.x = self.x + ka[j, self.z] * ka[j, self.z]
            self.ixj = max(lo, j)
            # 130 A = KA(J, 4) - X
            self.line = 130
            self.a = ka[j, 4] - self.x
            # 131 IF A <= 0 THEN 146
            if self.a <= 0:
                return self._not_positive_definite()
            # 132 KA(J, 4) = SQR(A)
            ka[j, 4] = self.sqr(self.a)
            # 133 IF J = 2 * N THEN 144
            if j == 2 * self.n:
                continue
            # 134 FOR I1 = J + 1 TO 2 * N: X = 0: IF I1 > 4 THEN 138
            self.line = 134
            top = self.arith.cint(2 * self.n)
            for i1 in range(j + 1, top + 1):
                self.i1 = i1
                self.x = 0
                if not i1 > 4:
                    # 135 FOR IXJ = 1 TO J - 1: X = X + KA(I1, 4 - I1 + IXJ) * KA(J, 4 - J + IXJ)
                    # 136 NEXT IXJ
                    for ixj in range(1, j):
                        self.x = self.x + ka[i1, 4 - i1 + ixj] * ka[j, 4 - j + ixj]
                    self.ixj = max(1, j)
                    # 137 GOTO 141
                else:
                    # 138 IF I1 - 2 - J > 0 THEN 141
                    if not i1 - 2 - j > 0:
                        # 139 FOR IXJ = I1 - 3 TO J - 1: X = X + KA(I1, 4 - I1 + IXJ) *
                        #     KA(J, 4 - J + IXJ)
                        # 140 NEXT IXJ
                        for ixj in range(i1 - 3, j):
                            self.x = self.x + ka[i1, 4 - i1 + ixj] * ka[j, 4 - j + ixj]
                        self.ixj = max(i1 - 3, j)
                # 141 IF J + 4 - I1 <= 0 THEN 143
                if not j + 4 - i1 <= 0:
                    # 142 KA(I1, 4 - I1 + J) = (KA(I1, 4 - I1 + J) - X) / KA(J, 4)
                    ka[i1, 4 - i1 + j] = self.div(ka[i1, 4 - i1 + j] - self.x, ka[j, 4])
                # 143 NEXT I1
            self.i1 = max(j + 1, top + 1)
            # 144 NEXT J
        # 145 GOTO 148
        # 148 N = 2 * N
        self.line = 148
        self.n = 2 * self.n
        n = self.n
        # 149 FA(1) = FA(1) / KA(1, 4): PRINT
        fa[1] = self.div(fa[1], ka[1, 4])
        scr.print()
        # 150 FOR I1 = 2 TO N: X = 0: IF KA(I1, 4) = 0 THEN 158 ELSE : IF I1 - 2 * INT(I1 / 2)
        #     = 1 THEN : PRINT "Forward sweep joint"; INT(I1 / 2 + .5)
        self.line = 150
        top = self.arith.cint(n)
        for i1 in range(2, top + 1):
            self.i1 = i1
            self.x = 0
            if ka[i1, 4] == 0:
                continue
            if i1 - 2 * self.int_(i1 / 2) == 1:
                scr.print("Forward sweep joint", SEMI, self.int_(i1 / 2 + .5))
            # 151 IF I1 > 4 THEN 155
            # 152 FOR IXJ = 1 TO I1 - 1: X = X + KA(I1, 4 - I1 + IXJ) * FA(IXJ)
            # 153 NEXT IXJ
            # 154 GOTO 157
            # 155 FOR IXJ = I1 - 3 TO I1 - 1: X = X + KA(I1, 4 - I1 + IXJ) * FA(IXJ)
            # 156 NEXT IXJ
            lo = 1 if not i1 > 4 else i1 - 3
            for ixj in range(lo, i1):
                self.x = self.x + ka[i1, 4 - i1 + ixj] * fa[ixj]
            self.ixj = max(lo, i1)
            # 157 FA(I1) = (FA(I1) - X) / KA(I1, 4)
            fa[i1] = self.div(fa[i1] - self.x, ka[i1, 4])
        # 158 NEXT I1: PRINT
        self.i1 = max(2, top + 1)
        scr.print()
        # 159 IF KA(N, 4) <> 0 THEN FA(N) = FA(N) / KA(N, 4)
        self.line = 159
        if ka[n, 4] != 0:
            fa[n] = self.div(fa[n], ka[n, 4])
        # 160 FOR I1 = 1 TO N - 1: X = 0: IF KA(N - I1, 4) = 0 THEN 168 ELSE IF I1 - 2 *
        #     INT(I1 / 2)=1 THEN PRINT "Backward sweep joint";INT(I1/2+.5)
        self.line = 160
        top = self.arith.cint(n - 1)
        for i1 in range(1, top + 1):
            self.i1 = i1
            self.x = 0
            if ka[n - i1, 4] == 0:
                continue
            if i1 - 2 * self.int_(i1 / 2) == 1:
                scr.print("Backward sweep joint", SEMI, self.int_(i1 / 2 + .5))
            # 161 IF 3 - I1 <= 0 THEN 165
            if not 3 - i1 <= 0:
                # 162 FOR IXJ= N + 1 - I1 TO N: X = X + KA(IXJ, N - IXJ - I1+4)*FA(IXJ)
                # 163 NEXT IXJ
                lo, hi = n + 1 - i1, n
                # 164 GOTO 167
            else:
                # 165 FOR IXJ=N -I1 + 1 TO N - I1 + 3: X=X + KA(IXJ,N-IXJ-I1+4)*FA(IXJ)
                # 166 NEXT IXJ
                lo, hi = n - i1 + 1, n - i1 + 3
            lo, hi = self.arith.cint(lo), self.arith.cint(hi)
            for ixj in range(lo, hi + 1):
                self.x = self.x + ka[ixj, n - ixj - i1 + 4] * fa[ixj]
            self.ixj = max(lo, hi + 1)
            # 167 FA(N - I1) = (FA(N - I1) - X) / KA(N - I1, 4)
            fa[n - i1] = self.div(fa[n - i1] - self.x, ka[n - i1, 4])
        # 168 NEXT I1
        self.i1 = max(1, top + 1)
        # 169 N = N / 2
        self.n = self.n / 2
        # 170 RETURN

    def _not_positive_definite(self) -> None:
        # 146 PRINT "MATRIX OF COFFICIENTS IS NOT POSITIVE DEFINITE"
        # 147 PRINT "END": END
        self.line = 146
        self.scr.print("MATRIX OF COFFICIENTS IS NOT POSITIVE DEFINITE")
        self.scr.print("END")
        raise _End()

    # ---- SUBROUTINE NO.3: the load factor of the next joint event ------------------------
    def gosub_171(self) -> None:
        """Lines 171-210: for every inner joint the load factor that brings its relative rotation
        to T1 or T2; the smallest positive one is R(S); change that joint (and any other one that
        reached its limit within RR); RETURN 56 when the factors add up to exactly 1."""
        scr = self.scr
        fa, tt, t, jj = self.fa_, self.tt_, self.t_, self.j_
        # 172 REM FINDING THE MINIMUM FORCEFOR CYCLE(S)
        # 173 IF M0 = 1 AND N = 3 THEN L2 = L / 2 ELSE L2 = L
        self.line = 173
        if self.m0 == 1 and self.n == 3:
            self.l2 = self.l / 2
        else:
            self.l2 = self.l
        # 174 XJ = 10 ^ 6: YJ = 10 ^ 6
        self.xj = self.arith.num(10) ** 6
        self.yj = self.arith.num(10) ** 6
        # 175 FOR I = 2 TO N - 1: IF I = N - 1 THEN L2 = LL
        self.line = 175
        for _ in basic_for(self, "i", 2, self.n - 1):
            i = self.i
            if i == self.n - 1:
                self.l2 = self.ll
            # 176 TT(I) = (FA(2 * I - 1) - FA(2 * I + 1)) / L2 - (FA(2 * I - 3) - FA(2 * I - 1)) / L
            # QUIRK 16: printed FA(2*I1); OCR repair as in legacy/sources/PONTOON.BAS
            # QUIRK 12: the chord rotation (deflections only), locked joint or not
            self.line = 176
            tt[i] = (self.div(fa[2 * i - 1] - fa[2 * i + 1], self.l2)
                     - self.div(fa[2 * i - 3] - fa[2 * i - 1], self.l))
            # 177 P1 = (T1 - T(I)) / TT(I)
            # QUIRK 10: TT(I) = 0 divides by zero (QuickBASIC stops, GW-BASIC goes on)
            self.line = 177
            self.p1 = self.div(self.t1 - t[i], tt[i])
            # 178 IF P1 <= .000001 OR P1 > XJ THEN 180
            if not (self.p1 <= self.c(".000001") or self.p1 > self.xj):
                # 179 XJ = P1: S1 = I
                self.xj = self.p1
                self.s1 = i
            # 180 P2 = (T2 - T(I)) / TT(I)
            self.line = 180
            self.p2 = self.div(self.t2 - t[i], tt[i])
            # 181 IF P2 > YJ OR P2 <= .000001 THEN 183
            if not (self.p2 > self.yj or self.p2 <= self.c(".000001")):
                # 182 YJ = P2: S2 = I
                self.yj = self.p2
                self.s2 = i
        # 183 NEXT I: CLS
        self.line = 184
        # 184 IF YJ < XJ THEN 191
        if not self.yj < self.xj:
            # 185 R(S) = XJ: SS = S1
            # QUIRK 10: with no joint found S1 is still 0, and line 213 reads J(-1)
            self.line = 185
            self.r_[self.s] = self.xj
            self.ss = self.s1
            # 186 IF J(SS) = 0 THEN 189
            if not jj[self.ss] == 0:
                # 187 J(SS) = 0: O = 0: PRINT "JOINT"; SS; "IS POSITIVE OPENED"
                jj[self.ss] = 0
                self.o = 0
                scr.print("JOINT", SEMI, self.ss, SEMI, "IS POSITIVE OPENED")
                # 188 GOTO 196
            else:
                # 189 J(SS) = 1: O = 1: PRINT "JOINT"; SS; "IS LOCKED IN POSITIVE ROTATION"
                jj[self.ss] = 1
                self.o = 1
                scr.print("JOINT", SEMI, self.ss, SEMI, "IS LOCKED IN POSITIVE ROTATION")
                # 190 GOTO 196
        else:
            # 191 IF J(S2) = 0 THEN 194
            self.line = 191
            if not jj[self.s2] == 0:
                # 192 J(S2) = 0: O = 0: PRINT "JOINT"; S2; "IS NEGATIVE OPENED"
                jj[self.s2] = 0
                self.o = 0
                scr.print("JOINT", SEMI, self.s2, SEMI, "IS NEGATIVE OPENED")
                # 193 GOTO 195
            else:
                # 194 J(S2) = -1: O = 1: PRINT "JOINT"; S2; "IS LOCKED IN NEGATIVE ROTATION"
                jj[self.s2] = -1
                self.o = 1
                scr.print("JOINT", SEMI, self.s2, SEMI, "IS LOCKED IN NEGATIVE ROTATION")
            # 195 R(S) = YJ: SS = S2
            self.line = 195
            self.r_[self.s] = self.yj
            self.ss = self.s2
        # 196 SSX = SS: GOSUB 211: R= R + R(S): IF R > 1 THEN R(S)= R(S)-(R - 1)
        self.line = 196
        self.ssx = self.ss
        self.gosub_211()
        self.line = 196
        self.r = self.r + self.r_[self.s]
        if self.r > 1:
            # QUIRK 4: the last cycle is cut to R = 1, but the joint it changed stays changed
            self.r_[self.s] = self.r_[self.s] - (self.r - 1)
        # 197 FOR I= 2 TO N - 1: T(I)= T(I) + R(S) * TT(I): IF SSX = I THEN 207
        self.line = 197
        for _ in basic_for(self, "i", 2, self.n - 1):
            self.line = 197
            t[self.i] = t[self.i] + self.r_[self.s] * tt[self.i]
            if self.ssx == self.i:
                continue
            # 198 RR = .000001: IF J(I) = 0 THEN RR = .00001
            # QUIRK 11: other joints within RR of a limit change too (and snap to it)
            self.rr = self.c(".000001")
            if jj[self.i] == 0:
                self.rr = self.c(".00001")
            # 199 IF ABS(T(I) / T2 - 1) >= RR THEN 203
            self.line = 199
            if not abs(self.div(t[self.i], self.t2) - 1) >= self.rr:
                # 200 T(I) = T2
                t[self.i] = self.t2
                # 201 SS = I: IF J(I) = 0 THEN J(I) = -1: O = 1: PRINT "JOINT"; SS; "IS LOCKED
                #     IN NEGATIVE ROTATION" ELSE J(I) = 0: O = 0: PRINT "JOINT"; SS;
                #     " IS NEGATIVE OPENED"
                self.ss = self.i
                if jj[self.i] == 0:
                    jj[self.i] = -1
                    self.o = 1
                    scr.print("JOINT", SEMI, self.ss, SEMI, "IS LOCKED IN NEGATIVE ROTATION")
                else:
                    jj[self.i] = 0
                    self.o = 0
                    scr.print("JOINT", SEMI, self.ss, SEMI, " IS NEGATIVE OPENED")
                # 202 GOSUB 211
                self.gosub_211()
            # 203 IF ABS(T(I) / T1 - 1) >= RR THEN 207
            self.line = 203
            if not abs(self.div(t[self.i], self.t1) - 1) >= self.rr:
                # 204 T(I) = T1
                t[self.i] = self.t1
                # 205 SS = I: IF J(I) = 0 THEN J(I) = 1: O = 1: PRINT "JOINT"; SS; "IS LOCKED
                #     IN POSITIVE ROTATION" ELSE J(I) = 0: O = 0: PRINT "JOINT"; SS;
                #     " IS POSITIVE OPENED"
                self.ss = self.i
                if jj[self.i] == 0:
                    jj[self.i] = 1
                    self.o = 1
                    scr.print("JOINT", SEMI, self.ss, SEMI, "IS LOCKED IN POSITIVE ROTATION")
                else:
                    jj[self.i] = 0
                    self.o = 0
                    scr.print("JOINT", SEMI, self.ss, SEMI, " IS POSITIVE OPENED")
                # 206 GOSUB 211
                self.gosub_211()
            # 207 NEXT I
        # 208 PRINT "R("; S; ")="; R(S)
        self.line = 208
        scr.print("R(", SEMI, self.s, SEMI, ")=", SEMI, self.r_[self.s])
        # 209 IF R = 1 THEN RETURN 56
        # QUIRK 5: RETURN 56 restarts the whole load path on top of the old K, F, T, Y...
        if self.r == 1:
            raise _Return56()
        # 210 RETURN

    # ---- SUBROUTINE NO.4: change the stiffness around joint SS --------------------------
    def gosub_211(self) -> None:
        """Lines 211-222: O = 1 (joint SS locked): add stiffness to members SS-1 and SS;
        O = 0 (opened): subtract it."""
        jj = self.j_
        # 212 IF O = 0 THEN 218
        self.line = 212
        if not self.o == 0:
            # 213 IF J(SS - 1) = 0 THEN GOSUB 319
            self.line = 213
            if jj[self.ss - 1] == 0:
                self.gosub_319()
            # 214 IF J(SS - 1) <> 0 THEN GOSUB 333
            self.line = 214
            if jj[self.ss - 1] != 0:
                self.gosub_333()
            # 215 IF J(SS + 1) = 0 THEN GOSUB 352
            self.line = 215
            if jj[self.ss + 1] == 0:
                self.gosub_352()
            # 216 IF J(SS + 1) <> 0 THEN GOSUB 366
            self.line = 216
            if jj[self.ss + 1] != 0:
                self.gosub_366()
            # 217 RETURN
            return
        # 218 IF J(SS - 1) = 0 THEN GOSUB 425
        self.line = 218
        if jj[self.ss - 1] == 0:
            self.gosub_425()
        # 219 IF J(SS - 1) <> 0 THEN GOSUB 386
        self.line = 219
        if jj[self.ss - 1] != 0:
            self.gosub_386()
        # 220 IF J(SS + 1) = 0 THEN GOSUB 439
        self.line = 220
        if jj[self.ss + 1] == 0:
            self.gosub_439()
        # 221 IF J(SS + 1) <> 0 THEN GOSUB 405
        self.line = 221
        if jj[self.ss + 1] != 0:
            self.gosub_405()
        # 222 RETURN

    # ---- SUBROUTINE NO.5 -------------------------------------------------------------------
    def gosub_223(self) -> None:
        """Lines 223-233: assemble member I as pinned-pinned (eqs 4.48, 4.49) into K and F."""
        k, f, kk, p = self.k_, self.f_, self.kk_, self.p_
        i, j1 = self.i, self.j1
        # 224 REM ASSEMBLY FORCES & STIFFNESS MATRIX FOR TWO PINED SUPPORT BEAM
        # 225 IF I = N - 1 THEN L = LL
        self.line = 225
        if i == self.n - 1:
            self.l = self.ll
        l = self.l
        # 226 F(J1) = F(J1) + P(I) * L / 2
        f[j1] = f[j1] + p[i] * l / 2
        # 227 F(J1 + 2) = F(J1 + 2) + P(I) * L / 2 + AF(I + 1)
        f[j1 + 2] = f[j1 + 2] + p[i] * l / 2 + self.af_[i + 1]
        # 228 F(J1 + 3) = F(J1 + 3) + M(I + 1)
        f[j1 + 3] = f[j1 + 3] + self.m_[i + 1]
        # 229 K(J1, 4) = K(J1, 4) + KK(I) * L / 3
        k[j1, 4] = k[j1, 4] + kk[i] * l / 3
        # 230 K(J1 + 2, 2) = K(J1 + 2, 2) + KK(I) * L / 6
        k[j1 + 2, 2] = k[j1 + 2, 2] + kk[i] * l / 6
        # 231 K(J1 + 2, 4) = K(J1 + 2, 4) + KK(I) * L / 3
        k[j1 + 2, 4] = k[j1 + 2, 4] + kk[i] * l / 3
        # 232 IF I = N - 1 THEN L = LP
        if i == self.n - 1:
            self.l = self.lp
        # 233 RETURN

    # ---- SUBROUTINES NO.6-9: one element's stiffness KB ----------------------------------
    def _kb_symmetric(self) -> None:
        kb = self.kb_
        # KB(2, 1) = KB(1, 2) ... lines 241/255/272/288 and 245/259/276/292, 246/262/279/293
        kb[2, 1] = kb[1, 2]
        kb[3, 1] = kb[1, 3]
        kb[3, 2] = kb[2, 3]
        kb[4, 1] = kb[1, 4]
        kb[4, 2] = kb[2, 4]
        kb[4, 3] = kb[3, 4]

    def gosub_234(self) -> None:
        """Lines 234-247: pinned-pinned element 0-----0 (eq 4.48)."""
        kb, kk, i, l = self.kb_, self.kk_, self.i, self.l
        self.line = 237
        # 237 KB(1, 1) = KK(I) * L / 3
        kb[1, 1] = kk[i] * l / 3
        # 238 KB(1, 2) = 0
        kb[1, 2] = 0
        # 239 KB(1, 3) = KK(I) * L / 6
        kb[1, 3] = kk[i] * l / 6
        # 240 KB(1, 4) = 0
        kb[1, 4] = 0
        # 241 KB(2, 1) = KB(1, 2)
        kb[2, 1] = kb[1, 2]
        # 242 KB(2, 2) = 0
        kb[2, 2] = 0
        # 243 KB(2, 3) = 0
        kb[2, 3] = 0
        # 244 KB(2, 4) = 0
        kb[2, 4] = 0
        # 245 KB(3, 1) = KB(1, 3): KB(3, 2) = KB(2, 3): KB(3, 3) = KB(1, 1): KB(3, 4) = KB(1, 2)
        kb[3, 1] = kb[1, 3]
        kb[3, 2] = kb[2, 3]
        kb[3, 3] = kb[1, 1]
        kb[3, 4] = kb[1, 2]
        # 246 KB(4, 1) = KB(1, 4): KB(4, 2) = KB(2, 4): KB(4, 3) = KB(3, 4): KB(4, 4) = KB(2, 2)
        kb[4, 1] = kb[1, 4]
        kb[4, 2] = kb[2, 4]
        kb[4, 3] = kb[3, 4]
        kb[4, 4] = kb[2, 2]
        # 247 RETURN

    def gosub_248(self) -> None:
        """Lines 248-264: pinned-fixed element 0-----1 (eqs 4.53, 4.54)."""
        kb, kk, ei, i, l = self.kb_, self.kk_, self.ei_, self.i, self.l
        self.line = 251
        # 251 KB(1, 1) = 3 * EI(I) / L ^ 3 + 33 * KK(I) * L / 140
        kb[1, 1] = self.div(3 * ei[i], l ** 3) + 33 * kk[i] * l / 140
        # 252 KB(1, 2) = 0
        kb[1, 2] = 0
        # 253 KB(1, 3) = -3 * EI(I) / L ^ 3 + 39 * KK(I) * L / 280
        kb[1, 3] = self.div(-3 * ei[i], l ** 3) + 39 * kk[i] * l / 280
        # 254 KB(1, 4) = 3 * EI(I) / L ^ 2 - 11 * KK(I) * L ^ 2 / 280
        kb[1, 4] = self.div(3 * ei[i], l ** 2) - 11 * kk[i] * l ** 2 / 280
        # 255 KB(2, 1) = KB(1, 2)
        kb[2, 1] = kb[1, 2]
        # 256 KB(2, 2) = 0
        kb[2, 2] = 0
        # 257 KB(2, 3) = 0
        kb[2, 3] = 0
        # 258 KB(2, 4) = 0
        kb[2, 4] = 0
        # 259 KB(3, 1) = KB(1, 3): KB(3, 2) = KB(2, 3)
        kb[3, 1] = kb[1, 3]
        kb[3, 2] = kb[2, 3]
        # 260 KB(3, 3) = 3 * EI(I) / L ^ 3 + 17 * KK(I) * L / 35
        kb[3, 3] = self.div(3 * ei[i], l ** 3) + 17 * kk[i] * l / 35
        # 261 KB(3, 4) = -3 * EI(I) / L ^ 2 - 3 * KK(I) * L ^ 2 / 35
        kb[3, 4] = self.div(-3 * ei[i], l ** 2) - 3 * kk[i] * l ** 2 / 35
        # 262 KB(4, 1) = KB(1, 4): KB(4, 2) = KB(2, 4): KB(4, 3) = KB(3, 4)
        kb[4, 1] = kb[1, 4]
        kb[4, 2] = kb[2, 4]
        kb[4, 3] = kb[3, 4]
        # 263 KB(4, 4) = 3 * EI(I) / L + 2 * KK(I) * L ^ 3 / 105
        kb[4, 4] = self.div(3 * ei[i], l) + 2 * kk[i] * l ** 3 / 105
        # 264 RETURN

    def gosub_265(self) -> None:
        """Lines 265-280: fixed-pinned element 1-----0 (eqs 4.56, 4.57)."""
        kb, kk, ei, i, l = self.kb_, self.kk_, self.ei_, self.i, self.l
        self.line = 268
        # 268 KB(1, 1) = 3 * EI(I) / L ^ 3 + 17 * KK(I) * L / 35
        kb[1, 1] = self.div(3 * ei[i], l ** 3) + 17 * kk[i] * l / 35
        # 269 KB(1, 2) = 3 * EI(I) / L ^ 2 + 3 * KK(I) * L ^ 2 / 35
        kb[1, 2] = self.div(3 * ei[i], l ** 2) + 3 * kk[i] * l ** 2 / 35
        # 270 KB(1, 3) = -3 * EI(I) / L ^ 3 + 39 * KK(I) * L / 280
        kb[1, 3] = self.div(-3 * ei[i], l ** 3) + 39 * kk[i] * l / 280
        # 271 KB(1, 4) = 0
        kb[1, 4] = 0
        # 272 KB(2, 1) = KB(1, 2)
        kb[2, 1] = kb[1, 2]
        # 273 KB(2, 2) = 3 * EI(I) / L + 2 * KK(I) * L ^ 3 / 105
        kb[2, 2] = self.div(3 * ei[i], l) + 2 * kk[i] * l ** 3 / 105
        # 274 KB(2, 3) = -3 * EI(I) / L ^ 2 + 11 * KK(I) * L ^ 2 / 280
        kb[2, 3] = self.div(-3 * ei[i], l ** 2) + 11 * kk[i] * l ** 2 / 280
        # 275 KB(2, 4) = 0
        kb[2, 4] = 0
        # 276 KB(3, 1) = KB(1, 3): KB(3, 2) = KB(2, 3)
        kb[3, 1] = kb[1, 3]
        kb[3, 2] = kb[2, 3]
        # 277 KB(3, 3) = 3 * EI(I) / L ^ 3 + 33 * KK(I) * L / 140
        kb[3, 3] = self.div(3 * ei[i], l ** 3) + 33 * kk[i] * l / 140
        # 278 KB(3, 4) = 0
        kb[3, 4] = 0
        # 279 KB(4, 1)=KB(1, 4): KB(4, 2)=KB(2, 4): KB(4, 3)=KB(3, 4):KB(4,4)=0
        kb[4, 1] = kb[1, 4]
        kb[4, 2] = kb[2, 4]
        kb[4, 3] = kb[3, 4]
        kb[4, 4] = 0
        # 280 RETURN

    def gosub_281(self) -> None:
        """Lines 281-294: fixed-fixed element 1-----1 (eqs 4.50, 4.51)."""
        kb, kk, ei, i, l = self.kb_, self.kk_, self.ei_, self.i, self.l
        self.line = 284
        # 284 KB(1, 1) = 12 * EI(I) / L ^ 3 + 13 * KK(I) * L / 35
        kb[1, 1] = self.div(12 * ei[i], l ** 3) + 13 * kk[i] * l / 35
        # 285 KB(1, 2) = 6 * EI(I) / L ^ 2 + 11 * KK(I) * L ^ 2 / 210
        kb[1, 2] = self.div(6 * ei[i], l ** 2) + 11 * kk[i] * l ** 2 / 210
        # 286 KB(1, 3) = -12 * EI(I) / L ^ 3 + 9 * KK(I) * L / 70
        kb[1, 3] = self.div(-12 * ei[i], l ** 3) + 9 * kk[i] * l / 70
        # 287 KB(1, 4) = 6 * EI(I) / L ^ 2 - 13 * KK(I) * L ^ 2 / 420
        kb[1, 4] = self.div(6 * ei[i], l ** 2) - 13 * kk[i] * l ** 2 / 420
        # 288 KB(2, 1) = KB(1, 2)
        kb[2, 1] = kb[1, 2]
        # 289 KB(2, 2) = 4 * EI(I) / L + KK(I) * L ^ 3 / 105
        kb[2, 2] = self.div(4 * ei[i], l) + kk[i] * l ** 3 / 105
        # 290 KB(2, 3) = -KB(1, 4)
        kb[2, 3] = -kb[1, 4]
        # 291 KB(2, 4) = 2 * EI(I) / L - KK(I) * L ^ 3 / 140
        kb[2, 4] = self.div(2 * ei[i], l) - kk[i] * l ** 3 / 140
        # 292 KB(3, 1) = KB(1, 3): KB(3, 2) = KB(2, 3): KB(3, 3) = KB(1, 1): KB(3, 4) = -KB(1, 2)
        kb[3, 1] = kb[1, 3]
        kb[3, 2] = kb[2, 3]
        kb[3, 3] = kb[1, 1]
        kb[3, 4] = -kb[1, 2]
        # 293 KB(4, 1) = KB(1, 4): KB(4, 2) = KB(2, 4): KB(4, 3) = KB(3, 4): KB(4, 4) = KB(2, 2)
        kb[4, 1] = kb[1, 4]
        kb[4, 2] = kb[2, 4]
        kb[4, 3] = kb[3, 4]
        kb[4, 4] = kb[2, 2]
        # 294 RETURN

    # ---- SUBROUTINES NO.10-13: fixed-end forces of the member load ----------------------
    def gosub_295(self) -> None:
        """Lines 295-299: shears of a pinned-pinned member under P(I)."""
        i, l, p = self.i, self.l, self.p_
        self.line = 297
        # 297 T1(I) = T1(I) - P(I) * L / 2
        self.t1_[i] = self.t1_[i] - p[i] * l / 2
        # 298 T2(I) = T2(I) + P(I) * L / 2
        self.t2_[i] = self.t2_[i] + p[i] * l / 2
        # 299 RETURN

    def gosub_300(self) -> None:
        """Lines 300-305: pinned-fixed member."""
        i, l, p = self.i, self.l, self.p_
        self.line = 302
        # 302 T1(I) = T1(I) - 3 * P(I) * L / 8
        self.t1_[i] = self.t1_[i] - 3 * p[i] * l / 8
        # 303 T2(I) = T2(I) + 5 * P(I) * L / 8
        self.t2_[i] = self.t2_[i] + 5 * p[i] * l / 8
        # 304 M2(I) = M2(I) - P(I) * L ^ 2 / 8
        self.m2_[i] = self.m2_[i] - p[i] * l ** 2 / 8
        # 305 RETURN

    def gosub_306(self) -> None:
        """Lines 306-311: fixed-pinned member."""
        i, l, p = self.i, self.l, self.p_
        self.line = 308
        # 308 T1(I) = T1(I) - 5 * P(I) * L / 8
        self.t1_[i] = self.t1_[i] - 5 * p[i] * l / 8
        # 309 T2(I) = T2(I) + 3 * P(I) * L / 8
        self.t2_[i] = self.t2_[i] + 3 * p[i] * l / 8
        # 310 M1(I) = M1(I) - P(I) * L ^ 2 / 8
        self.m1_[i] = self.m1_[i] - p[i] * l ** 2 / 8
        # 311 RETURN

    def gosub_312(self) -> None:
        """Lines 312-318: fixed-fixed member."""
        i, l, p = self.i, self.l, self.p_
        self.line = 314
        # 314 T1(I) = T1(I) - P(I) * L / 2
        self.t1_[i] = self.t1_[i] - p[i] * l / 2
        # 315 T2(I) = T2(I) + P(I) * L / 2
        self.t2_[i] = self.t2_[i] + p[i] * l / 2
        # 316 M1(I) = M1(I) - P(I) * L ^ 2 / 12
        self.m1_[i] = self.m1_[i] - p[i] * l ** 2 / 12
        # 317 M2(I) = M2(I) - P(I) * L ^ 2 / 12
        self.m2_[i] = self.m2_[i] - p[i] * l ** 2 / 12
        # 318 RETURN

    # ---- SUBROUTINES NO.14-21: stiffness and load differences when a joint changes -------
    def gosub_319(self) -> None:
        """Lines 319-332: member SS-1 from 0-----0 to 0-----1 (joint SS locked)."""
        # 322 J1 = 2 * SS - 3: I = SS - 1
        self.line = 322
        self.j1 = 2 * self.ss - 3
        self.i = self.ss - 1
        k, f, kk, ei, p, c = self.k_, self.f_, self.kk_, self.ei_, self.p_, self.c
        i, j1, l = self.i, self.j1, self.l
        # QUIRK 6: decimal coefficients (.0976, .0274, .01524...) stand for exact fractions
        # 323 F(J1) = F(J1) - P(I) * L / (8)
        f[j1] = f[j1] - p[i] * l / 8
        # 324 F(J1 + 2) = F(J1 + 2) + P(I) * L / (8)
        f[j1 + 2] = f[j1 + 2] + p[i] * l / 8
        # 325 F(J1 + 3) = F(J1 + 3) - P(I) * L ^ 2 / (8)
        f[j1 + 3] = f[j1 + 3] - p[i] * l ** 2 / 8
        # 326 K(J1, 4) = K(J1, 4) + 3 * EI(I) / L ^ 3 - .0976 * KK(I) * L
        k[j1, 4] = k[j1, 4] + self.div(3 * ei[i], l ** 3) - c(".0976") * kk[i] * l
        # 327 K(J1 + 2, 2) = K(J1 + 2, 2) - 3 * EI(I) / L ^ 3 - .0274 * KK(I) * L
        k[j1 + 2, 2] = k[j1 + 2, 2] - self.div(3 * ei[i], l ** 3) - c(".0274") * kk[i] * l
        # 328 K(J1 + 3, 1) = K(J1 + 3, 1) + 3 * EI(I) / L ^ 2 - 11 * KK(I) * L ^ 2 / 280
        k[j1 + 3, 1] = k[j1 + 3, 1] + self.div(3 * ei[i], l ** 2) - 11 * kk[i] * l ** 2 / 280
        # 329 K(J1 + 2, 4) = K(J1 + 2, 4) + 3 * EI(I) / L ^ 3 + .01524 * KK(I) * L
        # QUIRK 15: .01524 where the derivation gives .15238 (Appendix H depends on it)
        k[j1 + 2, 4] = k[j1 + 2, 4] + self.div(3 * ei[i], l ** 3) + c(".01524") * kk[i] * l
        # 330 K(J1 + 3, 3) = K(J1 + 3, 3) - 3 * EI(I) / L ^ 2 - 3 * KK(I) * L^2/35
        k[j1 + 3, 3] = k[j1 + 3, 3] - self.div(3 * ei[i], l ** 2) - 3 * kk[i] * l ** 2 / 35
        # 331 K(J1 + 3, 4) = K(J1 + 3, 4) + 3 * EI(I) / L + 2 * KK(I) * L^3/105
        k[j1 + 3, 4] = k[j1 + 3, 4] + self.div(3 * ei[i], l) + 2 * kk[i] * l ** 3 / 105
        # 332 RETURN

    def gosub_333(self) -> None:
        """Lines 333-351: member SS-1 from 1-----0 to 1-----1."""
        # 336 J1 = 2 * SS - 3: I = SS - 1
        self.line = 336
        self.j1 = 2 * self.ss - 3
        self.i = self.ss - 1
        k, f, kk, ei, p, c = self.k_, self.f_, self.kk_, self.ei_, self.p_, self.c
        i, j1, l = self.i, self.j1, self.l
        # 337 F(J1) = F(J1) - P(I) * L / 8
        f[j1] = f[j1] - p[i] * l / 8
        # 338 F(J1 + 1) = F(J1 + 1) - P(I) * L ^ 2 / 24
        f[j1 + 1] = f[j1 + 1] - p[i] * l ** 2 / 24
        # 339 F(J1 + 2) = F(J1 + 2) + P(I) * L / 8
        f[j1 + 2] = f[j1 + 2] + p[i] * l / 8
        # 340 F(J1 + 3) = F(J1 + 3) - P(I) * L ^ 2 / 12
        f[j1 + 3] = f[j1 + 3] - p[i] * l ** 2 / 12
        # 341 K(J1, 4) = K(J1, 4) + 9 * EI(I) / L ^ 3 - .1143 * KK(I) * L
        k[j1, 4] = k[j1, 4] + self.div(9 * ei[i], l ** 3) - c(".1143") * kk[i] * l
        # 342 K(J1 + 1, 3) = K(J1 + 1, 3) + 3 * EI(I) / L ^ 2 - .0333 * KK(I) * L^2
        k[j1 + 1, 3] = k[j1 + 1, 3] + self.div(3 * ei[i], l ** 2) - c(".0333") * kk[i] * l ** 2
        # 343 K(J1 + 2, 2) = K(J1 + 2, 2) - 9 * EI(I) / L ^ 3 - .0107 * KK(I) * L
        k[j1 + 2, 2] = k[j1 + 2, 2] - self.div(9 * ei[i], l ** 3) - c(".0107") * kk[i] * l
        # 344 K(J1 + 3, 1) = K(J1 + 3, 1) + 6 * EI(I) / L ^ 2 - 13 * KK(I) * L^2/420
        k[j1 + 3, 1] = k[j1 + 3, 1] + self.div(6 * ei[i], l ** 2) - 13 * kk[i] * l ** 2 / 420
        # 345 K(J1 + 1, 4) = K(J1 + 1, 4) + EI(I) / L - KK(I) * L ^ 3 / 105
        k[j1 + 1, 4] = k[j1 + 1, 4] + self.div(ei[i], l) - kk[i] * l ** 3 / 105
        # 346 K(J1 + 2, 3) = K(J1 + 2, 3) - 3 * EI(I) / L ^ 2 - .0083 * KK(I) * L^2
        k[j1 + 2, 3] = k[j1 + 2, 3] - self.div(3 * ei[i], l ** 2) - c(".0083") * kk[i] * l ** 2
        # 347 K(J1 + 3, 2) = K(J1 + 3, 2) + 2 * EI(I) / L - KK(I) * L ^ 3 / 140
        k[j1 + 3, 2] = k[j1 + 3, 2] + self.div(2 * ei[i], l) - kk[i] * l ** 3 / 140
        # 348 K(J1 + 2, 4) = K(J1 + 2, 4) + 9 * EI(I) / L ^ 3 + .1357 * KK(I) * L
        k[j1 + 2, 4] = k[j1 + 2, 4] + self.div(9 * ei[i], l ** 3) + c(".1357") * kk[i] * l
        # 349 K(J1 + 3, 3) = K(J1 + 3, 3) - 6 * EI(I) / L ^ 2 - 11 * KK(I) * L^2/210
        k[j1 + 3, 3] = k[j1 + 3, 3] - self.div(6 * ei[i], l ** 2) - 11 * kk[i] * l ** 2 / 210
        # 350 K(J1 + 3, 4) = K(J1 + 3, 4) + 4 * EI(I) / L + KK(I) * L ^ 3 / 105
        k[j1 + 3, 4] = k[j1 + 3, 4] + self.div(4 * ei[i], l) + kk[i] * l ** 3 / 105
        # 351 RETURN

    def gosub_352(self) -> None:
        """Lines 352-365: member SS from 0-----0 to 1-----0."""
        # 355 J1 = 2 * SS - 1: I = SS
        self.line = 355
        self.j1 = 2 * self.ss - 1
        self.i = self.ss
        k, f, kk, ei, p, c = self.k_, self.f_, self.kk_, self.ei_, self.p_, self.c
        i, j1, l = self.i, self.j1, self.l
        # QUIRK 7: no "IF I = N - 1 THEN L = LL" here (nor in 439), unlike 369 and 408
        # 356 F(J1) = F(J1) + P(I) * L / 8
        f[j1] = f[j1] + p[i] * l / 8
        # 357 F(J1 + 1) = F(J1 + 1) + P(I) * L ^ 2 / 8
        f[j1 + 1] = f[j1 + 1] + p[i] * l ** 2 / 8
        # 358 F(J1 + 2) = F(J1 + 2) - P(I) * L / 8
        f[j1 + 2] = f[j1 + 2] - p[i] * l / 8
        # 359 K(J1, 4) = K(J1, 4) + 3 * EI(I) / L ^ 3 + .1524 * KK(I) * L
        k[j1, 4] = k[j1, 4] + self.div(3 * ei[i], l ** 3) + c(".1524") * kk[i] * l
        # 360 K(J1 + 1, 3) = K(J1 + 1, 3) + 3 * EI(I) / L ^ 2 + 3 * KK(I) * L ^ 2/35
        k[j1 + 1, 3] = k[j1 + 1, 3] + self.div(3 * ei[i], l ** 2) + 3 * kk[i] * l ** 2 / 35
        # 361 K(J1 + 2, 2) = K(J1 + 2, 2) - 3 * EI(I) / L ^ 3 - .0274 * KK(I) * L
        k[j1 + 2, 2] = k[j1 + 2, 2] - self.div(3 * ei[i], l ** 3) - c(".0274") * kk[i] * l
        # 362 K(J1 + 1, 4) = K(J1 + 1, 4) + 3 * EI(I) / L + 2 * KK(I) * L ^ 3 / 105
        k[j1 + 1, 4] = k[j1 + 1, 4] + self.div(3 * ei[i], l) + 2 * kk[i] * l ** 3 / 105
        # 363 K(J1 + 2, 3) = K(J1 + 2, 3) - 3 * EI(I) / L ^ 2 + 11 * KK(I) * L ^ 2 / 280
        k[j1 + 2, 3] = k[j1 + 2, 3] - self.div(3 * ei[i], l ** 2) + 11 * kk[i] * l ** 2 / 280
        # 364 K(J1 + 2, 4) = K(J1 + 2, 4) + 3 * EI(I) / L ^ 3 - .0976 * KK(I) * L
        k[j1 + 2, 4] = k[j1 + 2, 4] + self.div(3 * ei[i], l ** 3) - c(".0976") * kk[i] * l
        # 365 RETURN

    def gosub_366(self) -> None:
        """Lines 366-385: member SS from 0-----1 to 1-----1."""
        # 369 J1 = 2 * SS - 1: I = SS: IF I = N - 1 THEN L = LL
        self.line = 369
        self.j1 = 2 * self.ss - 1
        self.i = self.ss
        if self.i == self.n - 1:
            self.l = self.ll
        k, f, kk, ei, p, c = self.k_, self.f_, self.kk_, self.ei_, self.p_, self.c
        i, j1, l = self.i, self.j1, self.l
        # 370 F(J1) = F(J1) + P(I) * L / 8
        f[j1] = f[j1] + p[i] * l / 8
        # 371 F(J1 + 1) = F(J1 + 1) + P(I) * L ^ 2 / 12
        f[j1 + 1] = f[j1 + 1] + p[i] * l ** 2 / 12
        # 372 F(J1 + 2) = F(J1 + 2) - P(I) * L / 8
        f[j1 + 2] = f[j1 + 2] - p[i] * l / 8
        # 373 F(J1 + 3) = F(J1 + 3) + P(I) * L ^ 2 / 24
        f[j1 + 3] = f[j1 + 3] + p[i] * l ** 2 / 24
        # 374 K(J1, 4) = K(J1, 4) + 9 * EI(I) / L ^ 3 + .1357 * KK(I) * L
        k[j1, 4] = k[j1, 4] + self.div(9 * ei[i], l ** 3) + c(".1357") * kk[i] * l
        # 375 K(J1 + 1, 3) = K(J1 + 1, 3) + 6 * EI(I) / L ^ 2 + 11 * KK(I) * L ^ 2 / 210
        k[j1 + 1, 3] = k[j1 + 1, 3] + self.div(6 * ei[i], l ** 2) + 11 * kk[i] * l ** 2 / 210
        # 376 K(J1 + 2, 2) = K(J1 + 2, 2) - 9 * EI(I) / L ^ 3 - .0107 * KK(I) * L
        k[j1 + 2, 2] = k[j1 + 2, 2] - self.div(9 * ei[i], l ** 3) - c(".0107") * kk[i] * l
        # 377 K(J1 + 3, 1) = K(J1 + 3, 1) + 3 * EI(I) / L ^ 2 - .081 * KK(I) * L ^ 2
        k[j1 + 3, 1] = k[j1 + 3, 1] + self.div(3 * ei[i], l ** 2) - c(".081") * kk[i] * l ** 2
        # 378 K(J1 + 1, 4) = K(J1 + 1, 4) + 4 * EI(I) / L + KK(I) * L ^ 3 / 105
        k[j1 + 1, 4] = k[j1 + 1, 4] + self.div(4 * ei[i], l) + kk[i] * l ** 3 / 105
        # 379 K(J1 + 2, 3) = K(J1 + 2, 3) - 6 * EI(I) / L ^ 2 + 13 * KK(I) * L ^ 2 / 420
        k[j1 + 2, 3] = k[j1 + 2, 3] - self.div(6 * ei[i], l ** 2) + 13 * kk[i] * l ** 2 / 420
        # 380 K(J1 + 3, 2) = K(J1 + 3, 2) + 2 * EI(I) / L - KK(I) * L ^ 3 / 140
        k[j1 + 3, 2] = k[j1 + 3, 2] + self.div(2 * ei[i], l) - kk[i] * l ** 3 / 140
        # 381 K(J1 + 2, 4) = K(J1 + 2, 4) + 9 * EI(I) / L ^ 3 - .1143 * KK(I) * L
        k[j1 + 2, 4] = k[j1 + 2, 4] + self.div(9 * ei[i], l ** 3) - c(".1143") * kk[i] * l
        # 382 K(J1 + 3, 3) = K(J1 + 3, 3) - 3 * EI(I) / L ^ 2 - .03333 * KK(I) * L ^ 2
        k[j1 + 3, 3] = k[j1 + 3, 3] - self.div(3 * ei[i], l ** 2) - c(".03333") * kk[i] * l ** 2
        # 383 K(J1 + 3, 4) = K(J1 + 3, 4) + EI(I) / L - KK(I) * L ^ 3 / 105
        k[j1 + 3, 4] = k[j1 + 3, 4] + self.div(ei[i], l) - kk[i] * l ** 3 / 105
        # 384 IF I = N - 1 THEN L = LP
        if self.i == self.n - 1:
            self.l = self.lp
        # 385 RETURN

    def gosub_386(self) -> None:
        """Lines 386-404: member SS-1 from 1-----1 to 1-----0 (joint SS opened)."""
        # 389 J1 = 2 * SS - 3: I = SS - 1
        self.line = 389
        self.j1 = 2 * self.ss - 3
        self.i = self.ss - 1
        self.gosub_390()

    def gosub_390(self) -> None:
        """Lines 390-404, also entered directly by ``GOSUB 390`` (line 473) with J1 and I of
        the caller."""
        k, f, kk, ei, p, c = self.k_, self.f_, self.kk_, self.ei_, self.p_, self.c
        i, j1, l = self.i, self.j1, self.l
        self.line = 390
        # 390 F(J1) = F(J1) + P(I) * L / 8
        f[j1] = f[j1] + p[i] * l / 8
        # 391 F(J1 + 1) = F(J1 + 1) + P(I) * L ^ 2 / 24
        f[j1 + 1] = f[j1 + 1] + p[i] * l ** 2 / 24
        # 392 F(J1 + 2) = F(J1 + 2) - P(I) * L / 8
        f[j1 + 2] = f[j1 + 2] - p[i] * l / 8
        # 393 F(J1 + 3) = F(J1 + 3) + P(I) * L ^ 2 / 12
        f[j1 + 3] = f[j1 + 3] + p[i] * l ** 2 / 12
        # 394 K(J1, 4) = K(J1, 4) - 9 * EI(I) / L ^ 3 + .1143 * KK(I) * L
        k[j1, 4] = k[j1, 4] - self.div(9 * ei[i], l ** 3) + c(".1143") * kk[i] * l
        # 395 K(J1 + 1, 3) = K(J1 + 1, 3) - 3 * EI(I) / L ^ 2 + .0333 * KK(I) * L ^ 2
        k[j1 + 1, 3] = k[j1 + 1, 3] - self.div(3 * ei[i], l ** 2) + c(".0333") * kk[i] * l ** 2
        # 396 K(J1 + 2, 2) = K(J1 + 2, 2) + 9 * EI(I) / L ^ 3 + .0107 * KK(I)*L
        k[j1 + 2, 2] = k[j1 + 2, 2] + self.div(9 * ei[i], l ** 3) + c(".0107") * kk[i] * l
        # 397 K(J1 + 3, 1) = K(J1 + 3, 1) - 6 * EI(I) / L ^ 2 + 13*KK(I)*L^2/420
        k[j1 + 3, 1] = k[j1 + 3, 1] - self.div(6 * ei[i], l ** 2) + 13 * kk[i] * l ** 2 / 420
        # 398 K(J1 + 1, 4) = K(J1 + 1, 4) - EI(I) / L + KK(I) * L ^ 3 / 105
        k[j1 + 1, 4] = k[j1 + 1, 4] - self.div(ei[i], l) + kk[i] * l ** 3 / 105
        # 399 K(J1 + 2, 3) = K(J1 + 2, 3) + 3 * EI(I) / L ^ 2 + .0083*KK(I)*L^2
        k[j1 + 2, 3] = k[j1 + 2, 3] + self.div(3 * ei[i], l ** 2) + c(".0083") * kk[i] * l ** 2
        # 400 K(J1 + 3, 2) = K(J1 + 3, 2) - 2 * EI(I) / L + KK(I) * L ^ 3 / 140
        k[j1 + 3, 2] = k[j1 + 3, 2] - self.div(2 * ei[i], l) + kk[i] * l ** 3 / 140
        # 401 K(J1 + 2, 4) = K(J1 + 2, 4) - 9 * EI(I) / L ^ 3 - .1357 * KK(I)*L
        k[j1 + 2, 4] = k[j1 + 2, 4] - self.div(9 * ei[i], l ** 3) - c(".1357") * kk[i] * l
        # 402 K(J1 + 3, 3) = K(J1 + 3, 3) + 6 * EI(I) / L ^ 2 + 11*KK(I)*L^2/210
        k[j1 + 3, 3] = k[j1 + 3, 3] + self.div(6 * ei[i], l ** 2) + 11 * kk[i] * l ** 2 / 210
        # 403 K(J1 + 3, 4) = K(J1 + 3, 4) - 4 * EI(I) / L - KK(I) * L ^ 3 / 105
        k[j1 + 3, 4] = k[j1 + 3, 4] - self.div(4 * ei[i], l) - kk[i] * l ** 3 / 105
        # 404 RETURN

    def gosub_405(self) -> None:
        """Lines 405-424: member SS from 1-----1 to 0-----1 (joint SS opened)."""
        # 408 J1 = 2 * SS - 1: I = SS: IF I = N - 1 THEN L = LL
        self.line = 408
        self.j1 = 2 * self.ss - 1
        self.i = self.ss
        if self.i == self.n - 1:
            self.l = self.ll
        self.gosub_409()

    def gosub_409(self) -> None:
        """Lines 409-424, also entered directly by ``GOSUB 409`` (line 472) with J1, I and L of
        the caller."""
        k, f, kk, ei, p, c = self.k_, self.f_, self.kk_, self.ei_, self.p_, self.c
        i, j1, l = self.i, self.j1, self.l
        self.line = 409
        # 409 F(J1) = F(J1) - P(I) * L / 8
        f[j1] = f[j1] - p[i] * l / 8
        # 410 F(J1 + 1) = F(J1 + 1) - P(I) * L ^ 2 / 12
        f[j1 + 1] = f[j1 + 1] - p[i] * l ** 2 / 12
        # 411 F(J1 + 2) = F(J1 + 2) + P(I) * L / 8
        f[j1 + 2] = f[j1 + 2] + p[i] * l / 8
        # 412 F(J1 + 3) = F(J1 + 3) - P(I) * L ^ 2 / 24
        f[j1 + 3] = f[j1 + 3] - p[i] * l ** 2 / 24
        # 413 K(J1, 4) = K(J1, 4) - 9 * EI(I) / L ^ 3 - .1357 * KK(I) * L
        k[j1, 4] = k[j1, 4] - self.div(9 * ei[i], l ** 3) - c(".1357") * kk[i] * l
        # 414 K(J1 + 1, 3) = K(J1 + 1, 3) - 6 * EI(I) / L ^ 2 - 11*KK(I)*L^2/210
        k[j1 + 1, 3] = k[j1 + 1, 3] - self.div(6 * ei[i], l ** 2) - 11 * kk[i] * l ** 2 / 210
        # 415 K(J1 + 2, 2) = K(J1 + 2, 2) + 9 * EI(I) / L ^ 3 + .0107 * KK(I)*L
        k[j1 + 2, 2] = k[j1 + 2, 2] + self.div(9 * ei[i], l ** 3) + c(".0107") * kk[i] * l
        # 416 K(J1 + 3, 1) = K(J1 + 3, 1) - 3 * EI(I) / L ^ 2 + .081 *KK(I)*L^2
        k[j1 + 3, 1] = k[j1 + 3, 1] - self.div(3 * ei[i], l ** 2) + c(".081") * kk[i] * l ** 2
        # 417 K(J1 + 1, 4) = K(J1 + 1, 4) - 4 * EI(I) / L - KK(I) * L ^ 3 / 105
        k[j1 + 1, 4] = k[j1 + 1, 4] - self.div(4 * ei[i], l) - kk[i] * l ** 3 / 105
        # 418 K(J1 + 2, 3) = K(J1 + 2, 3) + 6 * EI(I) / L ^ 2 - 13*KK(I)*L^2/420
        k[j1 + 2, 3] = k[j1 + 2, 3] + self.div(6 * ei[i], l ** 2) - 13 * kk[i] * l ** 2 / 420
        # 419 K(J1 + 3, 2) = K(J1 + 3, 2) - 2 * EI(I) / L + KK(I) * L ^ 3 / 140
        k[j1 + 3, 2] = k[j1 + 3, 2] - self.div(2 * ei[i], l) + kk[i] * l ** 3 / 140
        # 420 K(J1 + 2, 4) = K(J1 + 2, 4) - 9 * EI(I) / L ^ 3 + .1143 * KK(I)*L
        k[j1 + 2, 4] = k[j1 + 2, 4] - self.div(9 * ei[i], l ** 3) + c(".1143") * kk[i] * l
        # 421 K(J1 + 3, 3) = K(J1 + 3, 3) + 3 * EI(I) / L ^ 2 + .03333*KK(I)*L^2
        k[j1 + 3, 3] = k[j1 + 3, 3] + self.div(3 * ei[i], l ** 2) + c(".03333") * kk[i] * l ** 2
        # 422 K(J1 + 3, 4) = K(J1 + 3, 4) - EI(I) / L + KK(I) * L ^ 3 / 105
        k[j1 + 3, 4] = k[j1 + 3, 4] - self.div(ei[i], l) + kk[i] * l ** 3 / 105
        # 423 IF I = N - 1 THEN L = LP
        if self.i == self.n - 1:
            self.l = self.lp
        # 424 RETURN

    def gosub_425(self) -> None:
        """Lines 425-438: member SS-1 from 0-----1 to 0-----0."""
        # 428 J1 = 2 * SS - 3: I = SS - 1
        self.line = 428
        self.j1 = 2 * self.ss - 3
        self.i = self.ss - 1
        k, f, kk, ei, p, c = self.k_, self.f_, self.kk_, self.ei_, self.p_, self.c
        i, j1, l = self.i, self.j1, self.l
        # 429 F(J1) = F(J1) + P(I) * L / 8
        f[j1] = f[j1] + p[i] * l / 8
        # 430 F(J1 + 2) = F(J1 + 2) - P(I) * L / 8
        f[j1 + 2] = f[j1 + 2] - p[i] * l / 8
        # 431 F(J1 + 3) = F(J1 + 3) + P(I) * L ^ 2 / 8
        f[j1 + 3] = f[j1 + 3] + p[i] * l ** 2 / 8
        # 432 K(J1, 4) = K(J1, 4) - 3 * EI(I) / L ^ 3 + .0976 * KK(I) * L
        k[j1, 4] = k[j1, 4] - self.div(3 * ei[i], l ** 3) + c(".0976") * kk[i] * l
        # 433 K(J1 + 2, 2) = K(J1 + 2, 2) + 3 * EI(I) / L ^ 3 + .0274 * KK(I)*L
        k[j1 + 2, 2] = k[j1 + 2, 2] + self.div(3 * ei[i], l ** 3) + c(".0274") * kk[i] * l
        # 434 K(J1 + 3, 1) = K(J1 + 3, 1) - 3 * EI(I) / L ^ 2 + 11*KK(I)*L^2/280
        k[j1 + 3, 1] = k[j1 + 3, 1] - self.div(3 * ei[i], l ** 2) + 11 * kk[i] * l ** 2 / 280
        # 435 K(J1 + 2, 4) = K(J1 + 2, 4) - 3 * EI(I) / L ^ 3 - .01524 *KK(I)*L
        # QUIRK 15: .01524, as in line 329
        k[j1 + 2, 4] = k[j1 + 2, 4] - self.div(3 * ei[i], l ** 3) - c(".01524") * kk[i] * l
        # 436 K(J1 + 3, 3) = K(J1 + 3, 3) + 3 * EI(I) / L ^ 2 + 3 *KK(I)*L^2/35
        k[j1 + 3, 3] = k[j1 + 3, 3] + self.div(3 * ei[i], l ** 2) + 3 * kk[i] * l ** 2 / 35
        # 437 K(J1 + 3, 4) = K(J1 + 3, 4) - 3 * EI(I) / L - 2 * KK(I) * L^3/105
        k[j1 + 3, 4] = k[j1 + 3, 4] - self.div(3 * ei[i], l) - 2 * kk[i] * l ** 3 / 105
        # 438 RETURN

    def gosub_439(self) -> None:
        """Lines 439-452: member SS from 1-----0 to 0-----0."""
        # 442 J1 = 2 * SS - 1: I = SS
        self.line = 442
        self.j1 = 2 * self.ss - 1
        self.i = self.ss
        k, f, kk, ei, p, c = self.k_, self.f_, self.kk_, self.ei_, self.p_, self.c
        i, j1, l = self.i, self.j1, self.l
        # 443 F(J1) = F(J1) - P(I) * L / 8
        f[j1] = f[j1] - p[i] * l / 8
        # 444 F(J1 + 1) = F(J1 + 1) - P(I) * L ^ 2 / 8
        f[j1 + 1] = f[j1 + 1] - p[i] * l ** 2 / 8
        # 445 F(J1 + 2) = F(J1 + 2) + P(I) * L / 8
        f[j1 + 2] = f[j1 + 2] + p[i] * l / 8
        # 446 K(J1, 4) = K(J1, 4) - 3 * EI(I) / L ^ 3 - .1524 * KK(I) * L
        k[j1, 4] = k[j1, 4] - self.div(3 * ei[i], l ** 3) - c(".1524") * kk[i] * l
        # 447 K(J1 + 1, 3) = K(J1 + 1, 3) - 3 * EI(I) / L ^ 2 - 3 *KK(I)*L^2/35
        k[j1 + 1, 3] = k[j1 + 1, 3] - self.div(3 * ei[i], l ** 2) - 3 * kk[i] * l ** 2 / 35
        # 448 K(J1 + 2, 2) = K(J1 + 2, 2) + 3 * EI(I) / L ^ 3 + .0274 * KK(I)*L
        k[j1 + 2, 2] = k[j1 + 2, 2] + self.div(3 * ei[i], l ** 3) + c(".0274") * kk[i] * l
        # 449 K(J1 + 1, 4) = K(J1 + 1, 4) - 3 * EI(I) / L - 2 * KK(I) * L^3/105
        k[j1 + 1, 4] = k[j1 + 1, 4] - self.div(3 * ei[i], l) - 2 * kk[i] * l ** 3 / 105
        # 450 K(J1 + 2, 3) = K(J1 + 2, 3) + 3 * EI(I) / L ^ 2 - 11*KK(I)*L^2/280
        k[j1 + 2, 3] = k[j1 + 2, 3] + self.div(3 * ei[i], l ** 2) - 11 * kk[i] * l ** 2 / 280
        # 451 K(J1 + 2, 4) = K(J1 + 2, 4) - 3 * EI(I) / L ^ 3 + .0976 * KK(I)*L
        k[j1 + 2, 4] = k[j1 + 2, 4] - self.div(3 * ei[i], l ** 3) + c(".0976") * kk[i] * l
        # 452 RETURN

    # ---- SUBROUTINE NO.22: the continuous beam (M0 = 3) ----------------------------------
    def gosub_453(self) -> None:
        """Lines 453-488: all joints rigid, one solution (structure type 3)."""
        k, f, kk, ei, p = self.k_, self.f_, self.kk_, self.ei_, self.p_
        # 456 F(1) = AF(1): F(2) = M(1)
        self.line = 456
        f[1] = self.af_[1]
        f[2] = self.m_[1]
        # 457 FOR I = 1 TO N - 1: J1 = 2 * I - 1: EI(I) = EE * AI(I): J(I) = 1
        self.line = 457
        for _ in basic_for(self, "i", 1, self.n - 1):
            self.j1 = 2 * self.i - 1
            ei[self.i] = self.ee * self.ai_[self.i]
            self.j_[self.i] = 1
            i, j1, l = self.i, self.j1, self.l
            # 458 F(J1) = F(J1) + P(I) * L / 2
            f[j1] = f[j1] + p[i] * l / 2
            # 459 F(J1 + 1) = F(J1 + 1) + P(I) * L ^ 2 / 12
            f[j1 + 1] = f[j1 + 1] + p[i] * l ** 2 / 12
            # 460 F(J1 + 2) = F(J1 + 2) + P(I) * L / 2 + AF(I + 1)
            f[j1 + 2] = f[j1 + 2] + p[i] * l / 2 + self.af_[i + 1]
            # 461 F(J1 + 3) = F(J1 + 3) - P(I) * L ^ 2 / 12 + M(I + 1)
            f[j1 + 3] = f[j1 + 3] - p[i] * l ** 2 / 12 + self.m_[i + 1]
            # 462 K(J1, 4) = K(J1, 4) + 12 * EI(I) / L ^ 3 + 13 * KK(I) * L / 35
            k[j1, 4] = k[j1, 4] + self.div(12 * ei[i], l ** 3) + 13 * kk[i] * l / 35
            # 463 K(J1 + 1, 3) = K(J1 + 1, 3) + 6 * EI(I) / L ^ 2 + 11 * KK(I) * L ^ 2 / 210
            k[j1 + 1, 3] = k[j1 + 1, 3] + self.div(6 * ei[i], l ** 2) + 11 * kk[i] * l ** 2 / 210
            # 464 K(J1 + 2, 2) = K(J1 + 2, 2) - 12 * EI(I) / L ^ 3 + 9 * KK(I) * L / 70
            k[j1 + 2, 2] = k[j1 + 2, 2] - self.div(12 * ei[i], l ** 3) + 9 * kk[i] * l / 70
            # 465 K(J1 + 3, 1) = K(J1 + 3, 1) + 6 * EI(I) / L ^ 2 - 13 * KK(I) * L ^ 2 / 420
            k[j1 + 3, 1] = k[j1 + 3, 1] + self.div(6 * ei[i], l ** 2) - 13 * kk[i] * l ** 2 / 420
            # 466 K(J1 + 1, 4) = K(J1 + 1, 4) + 4 * EI(I) / L + KK(I) * L ^ 3 / 105
            k[j1 + 1, 4] = k[j1 + 1, 4] + self.div(4 * ei[i], l) + kk[i] * l ** 3 / 105
            # 467 K(J1 + 2, 3) = K(J1 + 2, 3) - 6 * EI(I) / L ^ 2 + 13 * KK(I) * L ^ 2 / 420
            k[j1 + 2, 3] = k[j1 + 2, 3] - self.div(6 * ei[i], l ** 2) + 13 * kk[i] * l ** 2 / 420
            # 468 K(J1 + 3, 2) = K(J1 + 3, 2) + 2 * EI(I) / L - KK(I) * L ^ 3 / 140
            k[j1 + 3, 2] = k[j1 + 3, 2] + self.div(2 * ei[i], l) - kk[i] * l ** 3 / 140
            # 469 K(J1 + 2, 4) = K(J1 + 2, 4) + 12 * EI(I) / L ^ 3 + 13 * KK(I) * L / 35
            k[j1 + 2, 4] = k[j1 + 2, 4] + self.div(12 * ei[i], l ** 3) + 13 * kk[i] * l / 35
            # 470 K(J1 + 3, 3) = K(J1 + 3, 3) - 6 * EI(I) / L ^ 2 - 11 * KK(I) * L ^ 2 / 210
            k[j1 + 3, 3] = k[j1 + 3, 3] - self.div(6 * ei[i], l ** 2) - 11 * kk[i] * l ** 2 / 210
            # 471 K(J1 + 3, 4) = K(J1 + 3, 4) + 4 * EI(I) / L + KK(I) * L ^ 3 / 105
            k[j1 + 3, 4] = k[j1 + 3, 4] + self.div(4 * ei[i], l) + kk[i] * l ** 3 / 105
            # 472 IF I = 1 THEN GOSUB 409
            # QUIRK 8: GOSUB 409 / 390 enter subroutines 19 / 18 past their J1, I assignments
            self.line = 472
            if self.i == 1:
                self.gosub_409()
            # 473 IF I = N - 1 THEN GOSUB 390
            self.line = 473
            if self.i == self.n - 1:
                self.gosub_390()
        # 474 NEXT I: J$(2) = "fix": J(1) = 0: J(N) = 0
        self.line = 474
        self.j_s_[2] = "fix"
        self.j_[1] = 0
        self.j_[self.n] = 0
        # 475 GOSUB 109
        self.gosub_109()
        # 476 FOR I = 1 TO N - 1: GOSUB 281
        self.line = 476
        for _ in basic_for(self, "i", 1, self.n - 1):
            self.gosub_281()
            # 477 IF I = 1 THEN GOSUB 248
            if self.i == 1:
                self.gosub_248()
            # 478 IF I = N - 1 THEN GOSUB 265
            if self.i == self.n - 1:
                self.gosub_265()
            # 479 T1(I) = 0: M1(I) = 0: T2(I) = 0: M2(I) = 0
            i = self.i
            self.t1_[i] = 0
            self.m1_[i] = 0
            self.t2_[i] = 0
            self.m2_[i] = 0
            # 480 FOR J = 1 TO 4: IXJ = 2 * I - 2 + J
            for j in range(1, 5):
                self.j = j
                self.ixj = 2 * i - 2 + j
                fa = self.fa_[self.ixj]
                # 481 T1(I) = T1(I) + KB(1, J) * FA(IXJ)
                self.t1_[i] = self.t1_[i] + self.kb_[1, j] * fa
                # 482 M1(I) = M1(I) + KB(2, J) * FA(IXJ)
                self.m1_[i] = self.m1_[i] + self.kb_[2, j] * fa
                # 483 T2(I) = T2(I) - KB(3, J) * FA(IXJ)
                self.t2_[i] = self.t2_[i] - self.kb_[3, j] * fa
                # 484 M2(I) = M2(I) - KB(4, J) * FA(IXJ)
                self.m2_[i] = self.m2_[i] - self.kb_[4, j] * fa
            # 485 NEXT J
            self.j = 5
            # 486 GOSUB 312
            self.gosub_312()
            # 487 NEXT I
        # 488 RETURN


_HELPERS = frozenset({"c", "div", "sqr", "int_", "__setattr__", "__getattr__"})
_LINE_COMMENT = re.compile(r"^\s*#\s+(\d+)\s")


def _basic_line(tb, default: int) -> int:
    """The BASIC line of the statement that raised: the ``# NNN`` comment above the innermost
    line of this module in the traceback (every translated statement carries one)."""
    lineno = None
    while tb is not None:
        code = tb.tb_frame.f_code
        if code.co_filename == __file__ and code.co_name not in _HELPERS:
            lineno = tb.tb_lineno
        tb = tb.tb_next
    if lineno is None:
        return default
    for k in range(lineno, 0, -1):
        m = _LINE_COMMENT.match(linecache.getline(__file__, k))
        if m:
            return int(m.group(1))
    return default


def _eof_mark(arith_name: str) -> str:
    """GW-BASIC (pcbasic) ends a sequential output file with Ctrl-Z at CLOSE; QuickBASIC not."""
    return "\x1a" if arith_name.startswith("mbf") else ""


def run(pont_dat_text: str, masks: str = "printed", arithmetic: str = "x87",
        max_cycles: int = MAX_CYCLES, dim: int = 200) -> tuple[str, str]:
    """Run PONTOON on the text of a PONT.DAT; return (pont.out text, screen text).

    ``masks``: "printed" (appendix G as printed) or "appendix-h" (the repair giving Appendix H's
    layout). ``arithmetic``: "x87" (QuickBASIC on an x87, what produced Appendix H), "ieee"
    (same with IEEE double intermediates), "mbf" (GW-BASIC as pcbasic runs it).
    ``dim``: the bound of line 3's arrays (200 as printed; 150 in legacy/sources/PONTOON.BAS).
    Raises :class:`PontoonError` for a BASIC run-time error of the original (Subscript out of
    range, Division by zero, Input past end...), with what it had printed, and
    :class:`NonTermination` after ``max_cycles`` load cycles.
    """
    if not isinstance(pont_dat_text, str):
        raise TypeError("pont_dat_text: must be the text of PONT.DAT (str)")
    prog = Pontoon(pont_dat_text, masks=masks, arithmetic=arithmetic, max_cycles=max_cycles,
                   dim=dim)
    try:
        try:
            prog.program()
        except OverflowError as exc:            # an x87 intermediate beyond its exponent range
            raise BasicError("Overflow") from exc
        except ZeroDivisionError as exc:
            raise BasicError("Division by zero") from exc
    except _End:
        pass
    except BasicError as exc:
        if exc.line is None:
            tb = (exc.__cause__ or exc).__traceback__
            exc = BasicError(exc.message, _basic_line(tb, prog.line))
        # the interpreter's message (pcbasic ends it with a byte 0xFF)
        prog.scr.print(str(exc) + ("\xff" if arithmetic.startswith("mbf") else ""))
        # the interpreter closes the files when it stops (pcbasic adds its Ctrl-Z then too)
        raise PontoonError(exc, prog.out.getvalue() + _eof_mark(arithmetic),
                           prog.scr.getvalue()) from None
    except _Return56:   # pragma: no cover - only raised inside gosub_171's caller
        raise
    return prog.out.getvalue() + _eof_mark(arithmetic), prog.scr.getvalue()


def main(argv: list[str] | None = None) -> int:
    """``python -m legacy.pontoon``: read ./PONT.DAT, write ./pont.out, screen to stdout."""
    ap = argparse.ArgumentParser(prog="python -m legacy.pontoon", description=__doc__.split("\n")[0])
    ap.add_argument("--masks", choices=sorted(MASKS), default="printed",
                    help="PRINT USING masks of lines 101, 105, 106 (default: as printed)")
    ap.add_argument("--arithmetic", choices=ARITHMETICS, default="x87",
                    help="number model (default x87: QuickBASIC on an x87, as for Appendix H; "
                         "mbf / mbf-double: GW-BASIC as pcbasic runs it, without / with --double)")
    ap.add_argument("--dim", type=int, default=200,
                    help="array bound of line 3 (200 as printed; 150 in PONTOON.BAS)")
    ap.add_argument("--dir", default=".", help="folder holding PONT.DAT (default: current)")
    ap.add_argument("--max-cycles", type=int, default=MAX_CYCLES,
                    help=f"stop after this many load cycles (default {MAX_CYCLES})")
    args = ap.parse_args(argv)
    folder = Path(args.dir)
    src = next((p for p in (folder / "PONT.DAT", folder / "pont.dat") if p.exists()), None)
    if src is None:
        print(f"PONT.DAT: no such file in {folder.resolve()} (PONTOON reads PONT.DAT, line 6)",
              file=sys.stderr)
        return 2
    text = src.read_bytes().decode("latin-1")
    try:
        out, screen = run(text, masks=args.masks, arithmetic=args.arithmetic,
                          max_cycles=args.max_cycles, dim=args.dim)
    except PontoonError as exc:
        sys.stdout.write(exc.screen.replace("\r\n", "\n"))
        print(f"PONTOON stopped with a BASIC error: {exc}; pont.out not written", file=sys.stderr)
        return 1
    except NonTermination as exc:
        print(str(exc) + "; pont.out not written", file=sys.stderr)
        return 1
    (folder / "pont.out").write_bytes(out.encode("latin-1"))
    sys.stdout.write(screen.replace("\r\n", "\n"))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
