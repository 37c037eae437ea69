"""PONTINPUT1 (thesis appendix F): the menu dialogue that writes PONT.DAT for PONTOON.

Translated line by line from the GW-BASIC/QuickBASIC program of appendix F (thesis text lines
4187-4327; transcription ``legacy/sources/PONTINP1.BAS``). The program is GOTO-driven, so the port
is a loop over BASIC line numbers (``line = 17`` is ``GOTO 17``), each branch commented with the
statement it translates. Names as in :mod:`legacy.pontoon`: scalar ``X`` is ``self.x``, array
``X()`` is ``self.x_``, ``M$`` is ``self.m_s``.

The keyboard is a script (standard input): ``INKEY$`` takes the next character (CR, LF or CR LF
is Enter, CHR$(13)); ``INPUT`` takes the next line. pcbasic (``--interface=none``, piped stdin)
needs CR as Enter, so :func:`answers_for` ends each answer with CR and drives both. A script that runs out raises
:class:`DialogueEnded` instead of waiting forever at ``9 IF INKEY$ = "" THEN 9``.

A dialogue for Appendix H's input (symmetric structure, N = 9...), one answer per line::

    <Enter>            line 9   any key
    1                  line 15  structure type M0
    <Enter>            line 28  "PRESS <CR> FOR CONTINUE"
    9                  line 32  N
    21000000000        line 33  E
    1, 3.2             lines 38, 42: constant I, Ix
    1, 12000           lines 48, 52: constant K, K
    .01, .01           lines 59, 60: T1, T2
    12                 line 62  L
    1, 2, 0 x7, 12000, 4   loading: distributed, variable, P(1..8), leave the loading menu
    <Enter>            line 89  no correction

Use: ``python -m legacy.pontinput1 < answers.txt`` writes ./PONT.DAT; or :func:`run`.
"""
from __future__ import annotations

import argparse
import re
import sys
from pathlib import Path
from typing import Any

from legacy.basic import (COMMA, SEMI, Array, BasicError, DefdblDefintIJ, Device, arith_for, basic_for,
                          parse_number_prefix)

__all__ = ["run", "main", "DialogueEnded", "answers_for"]


class DialogueEnded(RuntimeError):
    """The answer script ran out while PONTINPUT1 was still asking."""


class _Keyboard:
    """Standard input as the keyboard: characters for INKEY$, lines for INPUT."""

    def __init__(self, text: str):
        self.text = text.replace("\r\n", "\n").replace("\r", "\n")
        self.pos = 0

    def inkey(self, where: int) -> str:
        if self.pos >= len(self.text):
            raise DialogueEnded(f"line {where}: INKEY$ waits for a key, but the answers ran out")
        c = self.text[self.pos]
        self.pos += 1
        return "\r" if c == "\n" else c

    def line(self, where: int) -> str:
        if self.pos >= len(self.text):
            raise DialogueEnded(f"line {where}: INPUT waits for an answer, but the answers ran out")
        j = self.text.find("\n", self.pos)
        if j < 0:
            j = len(self.text)
        s = self.text[self.pos:j]
        self.pos = j + 1
        return s




class PontInput1(DefdblDefintIJ):
    """The state of one run of PONTINPUT1 (DEFDBL A-Z: DEFINT I-J, as in line 1)."""

    INTERNAL = frozenset({"arith", "scr", "kbd", "out"})

    def __init__(self, answers: str, arithmetic: str = "x87"):
        self.arith = arith_for(arithmetic)
        self.scr = Device(self.arith)
        self.kbd = _Keyboard(answers)
        self.out = None

    # ---- console helpers -------------------------------------------------------------------
    def tab(self, col: int) -> None:
        """PRINT TAB(col): move to column col (1-based) of the screen line."""
        if self.scr.col > col - 1:
            self.scr.print()
        self.scr.write(" " * (col - 1 - self.scr.col))

    def input_number(self, where: int) -> Any:
        """``INPUT X`` for a numeric X: prints "? ", reads a line; a non-number is
        "?Redo from start" and asked again; an empty line is 0."""
        while True:
            self.scr.write("? ")
            s = self.kbd.line(where)
            self.scr.write(s + "\r\n")
            word = s.strip()
            if word == "":
                return self.arith.zero()
            if parse_number_prefix(word) is not None and _whole_number(word):
                return self.arith.read_number(word)
            self.scr.print("?Redo from start")

    def input_string(self, where: int) -> str:
        self.scr.write("? ")
        s = self.kbd.line(where)
        self.scr.write(s + "\r\n")
        return s.strip()

    # ---- the program -------------------------------------------------------------------------
    def program(self) -> str:
        """Run the dialogue; return the PONT.DAT text (lines 92-107)."""
        ar, scr = self.arith, self.scr
        # 1 DEFDBL A-Z: DEFINT I-J: CLS : NM = 0: LOCATE , , 0
        self.nm = 0
        # 2 DIM AI(299), KK(299), P(299), AF(300), M(300), EI(299)
        self.ai_ = Array(ar, (299,), "dbl", "AI")
        self.kk_ = Array(ar, (299,), "dbl", "KK")
        self.p_ = Array(ar, (299,), "dbl", "P")
        self.af_ = Array(ar, (300,), "dbl", "AF")
        self.m_ = Array(ar, (300,), "dbl", "M")
        self.ei_ = Array(ar, (299,), "dbl", "EI")
        line = 3
        while True:
            if line == 3:
                # 3 LOCATE 7, 27: PRINT " IN THE NAME OF GOD"
                scr.print(" IN THE NAME OF GOD")
                # 4 LOCATE 10, 23: PRINT "ANALYSIS OF FLOATING STRUCTURE": PRINT : PRINT
                scr.print("ANALYSIS OF FLOATING STRUCTURE")
                scr.print()
                scr.print()
                # 5-8 PRINT TAB(8); "THIS PROGRAM IS FOR ANALYSIS ..."
                for text in ("THIS PROGRAM IS FOR ANALYSIS OF FLOATING STRUCTURE FOR",
                             "LIVE LOAD AND DEAD LOAD DUE TO WEIGHT OF THE STRUCTURE",
                             "THIS PROGRAM IS FOR  CALCULATION OF MOMENT, SHEAR AND",
                             "DISPLACEMENT"):
                    self.tab(8)
                    scr.print(text)
                # 9 IF INKEY$ = "" THEN 9
                # QUIRK 4 (PONTINP1): waits for a key; the port raises DialogueEnded instead
                self.kbd.inkey(9)
                # 10 CLS : SEL$ = "CHOSE ONE OF THE NUMBERS"
                self.sel_s = "CHOSE ONE OF THE NUMBERS"
                line = 11
            elif line == 11:
                # 11 CLS : LOCATE 8, 20: PRINT "SHAP OF STRUCTURE AND LOAD CASES"
                scr.print("SHAP OF STRUCTURE AND LOAD CASES")
                # 12-14 LOCATE ..: PRINT "1-SYMETRIC STRUCTURE" / "2-ANSYMETRIC STRUCTURE" /
                #       "3-CONTINUE STRUCTURE"
                scr.print("1-SYMETRIC STRUCTURE")
                scr.print("2-ANSYMETRIC STRUCTURE")
                scr.print("3-CONTINUE STRUCTURE")
                # 15 LOCATE 20, 20: PRINT SEL$; : INPUT M0: IF 0 < M0 AND M0 < 4 GOTO 18 ELSE 11
                scr.print(self.sel_s, SEMI)
                self.m0 = self.input_number(15)
                line = 18 if (0 < self.m0 and self.m0 < 4) else 11
            elif line in (16, 17):
                # 16 '
                # 17 CLS : IF NM < 8 THEN NM = NM + 1: M1 = NM: GOTO 30
                # QUIRK 2 (PONTINP1): after the first pass every correction comes back here
                if self.nm < 8:
                    self.nm = self.nm + 1
                    self.m1 = self.nm
                    line = 30
                else:
                    line = 18
            elif line == 18:
                # 18 CLS : IF M0 = 1 THEN PRINT : PRINT : PRINT TAB(8); "IN THIS CASE THE AXES OF
                #    SYMETRY IS IN THE MIDEL OF MID PONTOON": PRINT TAB(19); "THE LAST JOINT IS IN
                #    THIS AXES": GOTO 19
                if self.m0 == 1:
                    scr.print()
                    scr.print()
                    self.tab(8)
                    scr.print("IN THIS CASE THE AXES OF SYMETRY IS IN THE MIDEL OF MID PONTOON")
                    self.tab(19)
                    scr.print("THE LAST JOINT IS IN THIS AXES")
                # 19-25 LOCATE ..: PRINT "1-NUMBER OF JOINT" ... "7-LOAD ACTING ON STRUCTURE"
                for text in ("1-NUMBER OF JOINT", "2-MODUL OF ELASTICITY",
                             "3-MOMENT OF INERTIA OF PONTOON", "4-K FOR ELASTIC FUNDATION",
                             "5-FREE-RIGID ROTAITION", "6-LENGTH OF PONTOONS",
                             "7-LOAD ACTING ON STRUCTURE"):
                    scr.print(text)
                # 26 IF NM > 0 THEN GOTO 29
                if self.nm > 0:
                    line = 29
                    continue
                # 27 PRINT : PRINT TAB(10); "ALL INFORMATION WILL BE ASKED IN NUMERICAL ORTHER":
                #    PRINT TAB(11); "CORECTION OF INPUT IS POSIBLE AFTER LOADING":
                #    PRINT TAB(20); "PRESS <CR> FOR CONTINUE"
                scr.print()
                self.tab(10)
                scr.print("ALL INFORMATION WILL BE ASKED IN NUMERICAL ORTHER")
                self.tab(11)
                scr.print("CORECTION OF INPUT IS POSIBLE AFTER LOADING")
                self.tab(20)
                scr.print("PRESS <CR> FOR CONTINUE")
                # 28 IF INKEY$ = CHR$(13) THEN 17 ELSE 28
                while self.kbd.inkey(28) != "\r":
                    pass
                line = 17
            elif line == 29:
                # 29 LOCATE 22, 20: PRINT SEL$; : INPUT M1
                scr.print(self.sel_s, SEMI)
                self.m1 = self.input_number(29)
                line = 30
            elif line == 30:
                # 30 ON M1 GOTO 32, 33, 35, 45, 55, 62, 65
                # 31 GOTO 87
                line = _on_goto(ar, self.m1, (32, 33, 35, 45, 55, 62, 65), 31)
                if line == 31:
                    line = 87
            elif line == 32:
                # 32 CLS : LOCATE 12, 20: PRINT "NUMBER OF JOINTS": PRINT : PRINT TAB(32); "N=";
                #    : INPUT N: N = ABS(INT(N)): IF N <> 0 GOTO 16 ELSE 32
                scr.print("NUMBER OF JOINTS")
                scr.print()
                self.tab(32)
                scr.print("N=", SEMI)
                self.n = self.input_number(32)
                self.n = abs(ar.int_(self.n))
                # QUIRK 5 (PONTINP1): any N but 0 is accepted (N = 1 too)
                line = 16 if self.n != 0 else 32
            elif line == 33:
                # 33 CLS : LOCATE 12, 20: PRINT "MODULUS OF ELASTICITY": PRINT :
                #    PRINT TAB(32); "E="; : INPUT EE
                scr.print("MODULUS OF ELASTICITY")
                scr.print()
                self.tab(32)
                scr.print("E=", SEMI)
                self.ee = self.input_number(33)
                # 34 GOTO 16
                line = 16
            elif line == 35:
                # 35 CLS : LOCATE 8, 20: PRINT "MOMENT OF INERTIA OF PONTOON"
                # 36, 37 PRINT "1-MOMENT OF INERTIA IS CONSTANT" / "2-... IS NOT CONSTANT"
                scr.print("MOMENT OF INERTIA OF PONTOON")
                scr.print("1-MOMENT OF INERTIA IS CONSTANT")
                scr.print("2-MOMENT OF INERTIA IS NOT CONSTANT")
                # 38 LOCATE 18, 20: PRINT SEL$; : INPUT M2
                scr.print(self.sel_s, SEMI)
                self.m2 = self.input_number(38)
                # 39 IF M2 = 1 THEN 42
                if not self.m2 == 1:
                    # 40 FOR J = 1 TO N - 1: CLS : LOCATE 13, 20: PRINT "I("; J; ")="; :
                    #    INPUT AI(J): NEXT J
                    for _ in basic_for(self, "j", 1, self.n - 1):
                        scr.print("I(", SEMI, self.j, SEMI, ")=", SEMI)
                        self.ai_[self.j] = self.input_number(40)
                    # 41 GOTO 16
                else:
                    # 42 CLS : LOCATE 13, 20: PRINT "Ix="; : INPUT AI
                    scr.print("Ix=", SEMI)
                    self.ai = self.input_number(42)
                    # 43 FOR J = 1 TO N - 1: AI(J) = AI: NEXT J
                    for _ in basic_for(self, "j", 1, self.n - 1):
                        self.ai_[self.j] = self.ai
                    # 44 GOTO 16
                line = 16
            elif line == 45:
                # 45 CLS : LOCATE 8, 21: PRINT "ELASTICITY FOR ELASTIC FOUNDATION"
                # 46, 47 PRINT "1-ELASTICITY IS EQUAL ..." / "2-ELASTICITY IS NOT EQUAL ..."
                scr.print("ELASTICITY FOR ELASTIC FOUNDATION")
                scr.print("1-ELASTICITY IS EQUAL FOR ALL PONTOON")
                scr.print("2-ELASTICITY IS NOT EQUAL FOR ALL PONTOON")
                # 48 LOCATE 18, 20: PRINT SEL$; : INPUT M3
                scr.print(self.sel_s, SEMI)
                self.m3 = self.input_number(48)
                # 49 IF M3 = 1 THEN 52
                if not self.m3 == 1:
                    # 50 FOR J = 1 TO N - 1: CLS : LOCATE 13, 20: PRINT "K("; J; ")="; :
                    #    INPUT KK(J): NEXT J
                    for _ in basic_for(self, "j", 1, self.n - 1):
                        scr.print("K(", SEMI, self.j, SEMI, ")=", SEMI)
                        self.kk_[self.j] = self.input_number(50)
                    # 51 GOTO 16
                else:
                    # 52 CLS : LOCATE 13, 20: PRINT "K="; : INPUT KK
                    scr.print("K=", SEMI)
                    self.kk = self.input_number(52)
                    # 53 FOR J = 1 TO N - 1: KK(J) = KK: NEXT J
                    for _ in basic_for(self, "j", 1, self.n - 1):
                        self.kk_[self.j] = self.kk
                    # 54 GOTO 16
                line = 16
            elif line == 55:
                # 55 CLS : LOCATE 8, 20: PRINT "RIGID ROTATION"
                scr.print("RIGID ROTATION")
                # 56 LOCATE 10, 20: PRINT : PRINT " IN POSETIVE ROTATION THE TOP WILL BE UNTHER
                #    COMPRSION"
                scr.print()
                scr.print(" IN POSETIVE ROTATION THE TOP WILL BE UNTHER COMPRSION")
                # 57 LOCATE 12, 20: PRINT : PRINT " IN NEGATIVE ROTATION THE BOTTON WILL BE
                #    UNTHER COMPRSION"
                scr.print()
                scr.print(" IN NEGATIVE ROTATION THE BOTTON WILL BE UNTHER COMPRSION")
                # 58 LOCATE 14, 20: PRINT "ABSLUT OF ROTATION MUST BE INPUT"
                scr.print("ABSLUT OF ROTATION MUST BE INPUT")
                # 59 LOCATE 16, 20: PRINT "1- MAXIMUM POSETIVE ROTATION"; : LOCATE 20, 20:
                #    INPUT T1: T1 = ABS(T1)
                scr.print("1- MAXIMUM POSETIVE ROTATION", SEMI)
                self.t1 = self.input_number(59)
                self.t1 = abs(self.t1)
                # 60 LOCATE 18, 20: PRINT "1- MAXIMUM NEGATIVE ROTATION"; : LOCATE 22, 20:
                #    INPUT T2: T2 = ABS(T2)
                scr.print("1- MAXIMUM NEGATIVE ROTATION", SEMI)
                self.t2 = self.input_number(60)
                self.t2 = abs(self.t2)
                # 61 GOTO 16
                line = 16
            elif line == 62:
                # 62 CLS : LOCATE 12, 20: PRINT " LENGTH OF EACH PONTOON": PRINT :
                #    PRINT TAB(32); "L="; : INPUT L: GOTO 16
                scr.print(" LENGTH OF EACH PONTOON")
                scr.print()
                self.tab(32)
                scr.print("L=", SEMI)
                self.l = self.input_number(62)
                # (63 LOCATE 15, 20: PRINT "L= "; : INPUT L   64 GOTO 16: never reached)
                line = 16
            elif line == 65:
                # 65 CLS : LOCATE 8, 20: PRINT "LOADING"
                # 66-68 PRINT "1-DISTRIBUTED LOAD ON PONTOON" / "2-POINT LOAD ON JOINTS" /
                #       "3-MOMENT ON JOINTS"
                scr.print("LOADING")
                scr.print("1-DISTRIBUTED LOAD ON PONTOON")
                scr.print("2-POINT LOAD ON JOINTS")
                scr.print("3-MOMENT ON JOINTS")
                # 69 LOCATE 19, 20: PRINT SEL$; : INPUT M4
                scr.print(self.sel_s, SEMI)
                self.m4 = self.input_number(69)
                # 70 ON M4 GOTO 72, 83, 85
                # 71 GOTO 16
                # QUIRK 3 (PONTINP1): only a choice other than 1-3 leaves the loading menu
                line = _on_goto(ar, self.m4, (72, 83, 85), 71)
                if line == 71:
                    line = 16
            elif line == 72:
                # 72 M6 = 1: CLS : LOCATE 8, 20: PRINT "DISTRIBUTED LOAD ON PONTOONS"
                self.m6 = 1
                scr.print("DISTRIBUTED LOAD ON PONTOONS")
                # 73, 74 PRINT "1-DISTRIBUTED LOAD IS CONSTANT ON ALL PONTOONS" /
                #        "2-DISTRIBUTED LOAD IS CONSTANT ON SOME PONTOONS"
                scr.print("1-DISTRIBUTED LOAD IS CONSTANT ON ALL PONTOONS")
                scr.print("2-DISTRIBUTED LOAD IS CONSTANT ON SOME PONTOONS")
                # 75 LOCATE 18, 20: PRINT SEL$; : INPUT M5
                scr.print(self.sel_s, SEMI)
                self.m5 = self.input_number(75)
                # 76 ON M5 GOTO 80, 78
                # 77 GOTO 65
                line = _on_goto(ar, self.m5, (80, 78), 77)
                if line == 77:
                    line = 65
            elif line == 78:
                # 78 M10 = 1: FOR J = 1 TO N - 1: CLS : LOCATE 13, 20: PRINT "P("; J; ")="; :
                #    INPUT P(J): NEXT J
                self.m10 = 1
                for _ in basic_for(self, "j", 1, self.n - 1):
                    scr.print("P(", SEMI, self.j, SEMI, ")=", SEMI)
                    self.p_[self.j] = self.input_number(78)
                # 79 GOTO 65
                line = 65
            elif line == 80:
                # 80 M9 = 1: CLS : LOCATE 13, 20: PRINT "P="; : INPUT P
                self.m9 = 1
                scr.print("P=", SEMI)
                self.p = self.input_number(80)
                # 81 FOR J = 1 TO N - 1: P(J) = P: NEXT J
                for _ in basic_for(self, "j", 1, self.n - 1):
                    self.p_[self.j] = self.p
                # 82 GOTO 65
                line = 65
            elif line == 83:
                # 83 M7 = 1: FOR J = 1 TO N: CLS : LOCATE 13, 20: PRINT "F("; J; ")="; :
                #    INPUT AF(J): NEXT J
                self.m7 = 1
                for _ in basic_for(self, "j", 1, self.n):
                    scr.print("F(", SEMI, self.j, SEMI, ")=", SEMI)
                    self.af_[self.j] = self.input_number(83)
                # 84 GOTO 65
                line = 65
            elif line == 85:
                # 85 M8 = 1: FOR J = 1 TO N: CLS : LOCATE 13, 20: PRINT "M("; J; ")="; :
                #    INPUT M(J): NEXT J
                self.m8 = 1
                for _ in basic_for(self, "j", 1, self.n):
                    scr.print("M(", SEMI, self.j, SEMI, ")=", SEMI)
                    self.m_[self.j] = self.input_number(85)
                # 86 GOTO 65
                line = 65
            elif line == 87:
                # 87 CLS : LOCATE 11, 1
                # 88 PRINT : PRINT TAB(8); "IF CORECTION IS NESESERY PRES <Y>": PRINT :
                #    PRINT TAB(20); "IF NOT PRESS <CR>"
                scr.print()
                self.tab(8)
                scr.print("IF CORECTION IS NESESERY PRES <Y>")
                scr.print()
                self.tab(20)
                scr.print("IF NOT PRESS <CR>")
                # 89 PRINT : PRINT : PRINT TAB(24); "<Y> OR <CR>"; : INPUT M$
                scr.print()
                scr.print()
                self.tab(24)
                scr.print("<Y> OR <CR>", SEMI)
                self.m_s = self.input_string(89)
                # 90 IF M$ = "Y" OR M$ = "y" THEN 16 ELSE IF M$ = "" GOTO 91 ELSE 87
                if self.m_s in ("Y", "y"):
                    line = 16
                elif self.m_s == "":
                    line = 91
                else:
                    line = 87
            elif line == 91:
                # 91 BEEP
                return self.write_pont_dat()
            else:  # pragma: no cover - every GOTO target is handled above
                raise AssertionError(f"no line {line}")

    def write_pont_dat(self) -> str:
        """Lines 92-108: write PONT.DAT."""
        # 92 OPEN "O", 1, "PONT.DAT": PRINT "      <writing data in pont.dat >"
        o = self.out = Device(self.arith)
        self.scr.print("      <writing data in pont.dat >")
        # 93 PRINT #1, M0, "; Structure type"
        o.print(self.m0, COMMA, "; Structure type")
        # 94 PRINT #1, N, "; Number of Nodes"
        o.print(self.n, COMMA, "; Number of Nodes")
        # 95 PRINT #1, EE, "; Modulus of Elasticity"
        # QUIRK 7 (PONTINP1): numbers are written as the dialect's INPUT read them
        o.print(self.ee, COMMA, "; Modulus of Elasticity")
        # 96 PRINT #1, M2, "; IF=1 Constant I ELSE variable I"
        o.print(self.m2, COMMA, "; IF=1 Constant I ELSE variable I")
        # 97 IF M2 = 1 THEN PRINT #1, AI ELSE FOR I = 1 TO N - 1: PRINT #1, AI (I): NEXT I
        if self.m2 == 1:
            o.print(self.ai)
        else:
            for _ in basic_for(self, "i", 1, self.n - 1):
                o.print(self.ai_[self.i])
        # 98 PRINT #1, M3, "; IF=1 Constant K ELSE variable I"
        o.print(self.m3, COMMA, "; IF=1 Constant K ELSE variable I")
        # 99 IF M3 = 1 THEN PRINT #1, KK ELSE FOR I = 1 TO N - 1: PRINT #1, KK (I): NEXT I
        if self.m3 == 1:
            o.print(self.kk)
        else:
            for _ in basic_for(self, "i", 1, self.n - 1):
                o.print(self.kk_[self.i])
        # 100 PRINT #1, T1, "; Positive Rigid Rotation"
        o.print(self.t1, COMMA, "; Positive Rigid Rotation")
        # 101 PRINT #1, T2, "; Negative Rigid Rotation"
        # QUIRK 6 (PONTINP1): T2 is written positive (line 60); PONTOON negates it
        o.print(self.t2, COMMA, "; Negative Rigid Rotation")
        # 102 PRINT #1, L, "; Member Lengths"
        o.print(self.l, COMMA, "; Member Lengths")
        # 103 PRINT #1, M6, M7, M8, M9, M10
        o.print(self.m6, COMMA, self.m7, COMMA, self.m8, COMMA, self.m9, COMMA, self.m10)
        # 104 PRINT #1, "; Load-Codes: Distributed; joint-Moment-& Forces"
        o.print("; Load-Codes: Distributed; joint-Moment-& Forces")
        # 105 IF M6 = 1 THEN IF M5 = 1 THEN PRINT #1, P ELSE FOR I = 1 TO N - 1:
        #     PRINT #1, P(I): NEXT I
        # QUIRK 1 (PONTINP1): M9 and M10 can both be 1 while only one kind of P is written
        if self.m6 == 1:
            if self.m5 == 1:
                o.print(self.p)
            else:
                for _ in basic_for(self, "i", 1, self.n - 1):
                    o.print(self.p_[self.i])
        # 106 IF M7 = 1 THEN FOR I = 1 TO N: PRINT #1, AF (I): NEXT I
        if self.m7 == 1:
            for _ in basic_for(self, "i", 1, self.n):
                o.print(self.af_[self.i])
        # 107 IF M8 = 1 THEN FOR I = 1 TO N: PRINT #1, M (I): NEXT I
        if self.m8 == 1:
            for _ in basic_for(self, "i", 1, self.n):
                o.print(self.m_[self.i])
        # 108 END  (CLOSE: GW-BASIC appends Ctrl-Z, QuickBASIC does not)
        return o.getvalue() + ("\x1a" if self.arith.name.startswith("mbf") else "")


def _whole_number(word: str) -> bool:
    """True when the whole answer is one number (console INPUT rejects trailing text)."""
    return re.fullmatch(r"[+-]?(\d+\.?\d*|\.\d+)([EeDd][+-]?\d*)?[!#]?", word.replace(" ", "")) is not None


def _on_goto(arith, v, targets: tuple[int, ...], fall_through: int) -> int:
    """``ON v GOTO targets``: v rounded; 0 or more than the targets falls through; a negative
    value or one above 255 is "Illegal function call"."""
    k = arith.cint(v)
    if k < 0 or k > 255:
        raise BasicError("Illegal function call")
    return targets[k - 1] if 1 <= k <= len(targets) else fall_through


def answers_for(m0: int, n: int, e: str, i: str | list[str], k: str | list[str], t1: str, t2: str,
                length: str, p: str | list[str] | None = None, f: list[str] | None = None,
                m: list[str] | None = None) -> str:
    """A stdin script answering PONTINPUT1 straight through: numbers as text (as typed).

    ``i``, ``k``, ``p``: one value (constant) or a list of N-1 values (per member); ``f``, ``m``:
    N joint values. The loading menu is left with 4; no correction."""
    out = ["", str(m0), ""]          # key for line 9, M0, <CR> for line 28 (empty line = Enter)
    out.append(str(n))
    out.append(e)
    out += ["1", i] if isinstance(i, str) else ["2", *i]
    out += ["1", k] if isinstance(k, str) else ["2", *k]
    out += [t1, t2, length]
    if p is not None:
        out += ["1", "1", p] if isinstance(p, str) else ["1", "2", *p]
    if f is not None:
        out += ["2", *f]
    if m is not None:
        out += ["3", *m]
    out += ["4", ""]                 # leave the loading menu; no correction (<CR>)
    # Enter is CR: pcbasic's keyboard (--interface=none, piped stdin) takes CR, not LF, as Enter;
    # line 9 takes one key (the first CR), line 28 another
    return "\r".join(out) + "\r"


def run(answers: str, arithmetic: str = "x87") -> tuple[str, str]:
    """Answer PONTINPUT1's dialogue with ``answers`` (stdin text); return (PONT.DAT, screen)."""
    prog = PontInput1(answers, arithmetic)
    dat = prog.program()
    return dat, prog.scr.getvalue()


def main(argv: list[str] | None = None) -> int:
    """``python -m legacy.pontinput1 < answers``: write ./PONT.DAT."""
    ap = argparse.ArgumentParser(prog="python -m legacy.pontinput1",
                                 description="PONTINPUT1 (appendix F): write PONT.DAT from a dialogue")
    ap.add_argument("--arithmetic", choices=("x87", "ieee", "mbf", "mbf-double"), default="x87",
                    help="x87: QuickBASIC (default); mbf / mbf-double: GW-BASIC as pcbasic runs it")
    ap.add_argument("--dir", default=".", help="folder to write PONT.DAT in")
    args = ap.parse_args(argv)
    try:
        dat, screen = run(sys.stdin.read(), args.arithmetic)
    except (DialogueEnded, BasicError) as exc:
        print(f"PONTINPUT1 stopped: {exc}; PONT.DAT not written", file=sys.stderr)
        return 1
    sys.stdout.write(screen.replace("\r\n", "\n"))
    (Path(args.dir) / "PONT.DAT").write_bytes(dat.encode("latin-1"))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
