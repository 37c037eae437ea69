"""ELASTIC (thesis appendix B, dated 24.11.1995): NP rigid pontoons in line, joined by hinges
with a rotational spring KE.

Translated statement by statement from ``legacy/sources/ELASTIC.f``: the hydrostatic matrix AH
(eqs 3.40-3.41), the joint spring matrix AG (KE on the pitch angles of adjacent pontoons), their
sum AT, condensed with the hinge constraints of HINGE (subroutine COND, eq. 3.15) and solved by
GAUSS. REAL is ``numpy.float32``, one rounding per operation in the original's order; 1-based
arrays. Quirks are numbered as in ``legacy/quirks/ELASTIC.md``.

COND, GAUSS and DEF are the same statements as HINGE's (ELASTIC.f lines 99-183 against HINGE.f
78-162, checked by ``tests/test_ports_abc.py``) and are imported from :mod:`legacy.hinge`; WR1
(11 arguments) and WR2 (an extra block of end displacements) are ELASTIC's own.

``python -m legacy.elastic`` runs it as the original runs (stdin: parameter file, NP, load file,
KE; output fort.1 in the current folder); :func:`run` returns the text of fort.1.
"""
from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

from legacy import fortran as ft
from legacy.hinge import (FMT7, check_np, cond, def_, gauss, main_of, read_loads, run_files,
                          zeros1, zeros2)

SOURCE = "ELASTIC.f"


def wr1(p: ft.FortranProgram, ep, aa, bb, alpha, beta, gama, psi, alpha1, beta1, gama1, psi1) -> None:
    """SUBROUTINE WR1 (ELASTIC.f 185-194): the constants, list-directed on unit 1."""
    #       WRITE(1,*)'*****EP,AA,BB*****'
    p.write(1, "*****EP,AA,BB*****")
    #       WRITE(1,*)EP,AA,BB
    p.write(1, ep, aa, bb)
    #       WRITE(1,*)'*****ALPHA,BETA,GAMA,PSI*****'
    p.write(1, "*****ALPHA,BETA,GAMA,PSI*****")
    #       WRITE(1,*)ALPHA,BETA,GAMA,PSI
    p.write(1, alpha, beta, gama, psi)
    #       WRITE(1,*)'*****ALPHA1,BETA1,GAMA1,PSI1*****'
    p.write(1, "*****ALPHA1,BETA1,GAMA1,PSI1*****")
    #       WRITE(1,*)ALPHA1,BETA1,GAMA1,PSI1
    p.write(1, alpha1, beta1, gama1, psi1)


#: 6 FORMAT(1(X,E12.5)) of ELASTIC's WR2 writes as HINGE's 6 FORMAT(X,E12.5).
FMT6_ELASTIC = "(1(X,E12.5))"


def wr2(p: ft.FortranProgram, a, f, x, dis, te, dis1, dis2, dte, n: int) -> None:
    """SUBROUTINE WR2 (ELASTIC.f 195-217): HINGE's WR2 plus a block DIS1(1), DIS2(1..N/2)."""
    #       WRITE(1,*)'*****A(I,J)*****'
    p.write(1, "*****A(I,J)*****")
    #       WRITE(1,*)((A(I,J),J=1,N),I=1,N)   (one record: QUIRK 9)
    p.write(1, *[a[i, j] for i in range(1, n + 1) for j in range(1, n + 1)])
    #       WRITE(1,*)'*****F(I)*****'
    p.write(1, "*****F(I)*****")
    #       WRITE(1,6)(F(I),I=1,N)
    p.write_fmt(1, FMT6_ELASTIC, [f[i] for i in range(1, n + 1)])
    #       WRITE(1,*)'*****X(I)*****'
    p.write(1, "*****X(I)*****")
    #       WRITE(1,6)(X(I),I=1,N)
    p.write_fmt(1, FMT6_ELASTIC, [x[i] for i in range(1, n + 1)])
    #       WRITE(1,*)'*****DIS(I),TE(I)*****'
    p.write(1, "*****DIS(I),TE(I)*****")
    #       WRITE(1,7)(DIS(I),TE(I),I=1,N/2,1)
    p.write_fmt(1, FMT7, [v for i in range(1, n // 2 + 1) for v in (dis[i], te[i])])
    #       WRITE(1,*)'*****DIS1(I),DIS2(I)*****'
    p.write(1, "*****DIS1(I),DIS2(I)*****")
    #       WRITE(1,7)(DIS1(I),DIS2(I),I=1,N/2,1)
    p.write_fmt(1, FMT7, [v for i in range(1, n // 2 + 1) for v in (dis1[i], dis2[i])])
    #       WRITE(1,*)'*****DIS(I)*****'
    p.write(1, "*****DIS(I)*****")  # QUIRK 11: headed DIS(I), holds the joint displacements
    #       WRITE(1,6)DIS1(1)
    p.write_fmt(1, FMT6_ELASTIC, [dis1[1]])
    #       WRITE(1,6)(DIS2(I),I=1,N/2,1)
    p.write_fmt(1, FMT6_ELASTIC, [dis2[i] for i in range(1, n // 2 + 1)])
    #       WRITE(1,*)'*****DTE(I)*****'
    p.write(1, "*****DTE(I)*****")
    #       WRITE(1,6)(DTE(I),I=1,N/2-1,1)
    p.write_fmt(1, FMT6_ELASTIC, [dte[i] for i in range(1, n // 2 - 1 + 1)])


def program(p: ft.FortranProgram) -> None:
    """The main program of ELASTIC.f (lines 1-97): the stdin dialogue, units 10 and 11, unit 1."""
    # C   DATE: 24.11.1995
    #       INTEGER I,J,N,P,NP,S,R,Q(25),II,III,D3,D4,H1,Q1(25)
    #       REAL A(50,50),F(50),X(50),DIS(25),TE(25),DTE(25),RIG(50,50), ... F1(50), ...
    #      ! ... AH(50,50),AG(50,50), ... AT(50,50),CE, KE, ...   (most of them never used)
    ah, ag, at, rig = zeros2(), zeros2(), zeros2(), zeros2()
    f, x, dis, te, dte, f1 = zeros1(), zeros1(), zeros1(), zeros1(), zeros1(), zeros1()
    dis1, dis2 = zeros1(), zeros1()
    #       PRINT*, 'INPUT FILE NAME'
    p.print("INPUT FILE NAME")
    #       READ(*,8) FILNAM
    # 8     FORMAT(A8)
    filnam = p.read_a("*", 8, line=15)  # QUIRK 10: the name is cut at 8 characters
    #       OPEN(UNIT=10,FILE=FILNAM,STATUS='OLD')
    p.open(10, filnam, "OLD", line=17)
    #       READ(10,*) L ... READ(10,*) RO
    l = p.read_real(10, line=18)
    b = p.read_real(10, line=19)
    d = p.read_real(10, line=20)
    t = p.read_real(10, line=21)
    d1 = p.read_real(10, line=22)
    d2 = p.read_real(10, line=23)
    l1 = p.read_real(10, line=24)
    h = p.read_real(10, line=25)
    g = p.read_real(10, line=26)
    ro = p.read_real(10, line=27)
    #       PRINT*, 'ENTER NO. OF PON. NP='
    p.print("ENTER NO. OF PON. NP=")
    #       READ(*,*) NP
    np_ = p.read_integer("*", line=29)
    with np.errstate(all="ignore"):  # Inf/NaN propagate silently, as in the original
        #       EP=2*(D1-D2)/H
        ep = 2 * (d1 - d2) / h  # QUIRK 13: printed only (HINGE and RIGID: 2*2*(D1-D2)/H)
        #       AA=RO*G*L*B
        aa = ro * g * l * b
        #       BB=RO*G*L*B*T*((T/2)+(L**2)/(12*T)-(D/2))
        bb = ro * g * l * b * t * ((t / 2) + (l * l) / (12 * t) - (d / 2))
        #       ALPHA=0
        alpha = ft.real(0)
        #       BETA=- (L+L1)/2
        beta = -((l + l1) / 2)
        #       GAMA=1
        gama = ft.real(1)
        #       PSI=- (L+L1)/2
        psi = -((l + l1) / 2)
        # QUIRK 2: ALPHA1, BETA1, GAMA1, PSI1 are never set; gfortran's MAIN__ frame holds 0.
        alpha1 = beta1 = gama1 = psi1 = ft.real(0)
        #       N=2*NP
        n = 2 * np_
        #       PRINT*, 'INPUT FILE NAME FOR F(I)'
        p.print("INPUT FILE NAME FOR F(I)")
        #       READ(*,8) FILNAM
        filnam = p.read_a("*", 8, line=39)
        #       OPEN(UNIT=11,FILE=FILNAM,STATUS='OLD')
        p.open(11, filnam, "OLD", line=40)
        #       DO 70 I=1,N
        # 70    READ(11,*)F(I)
        read_loads(p, f, n, line=42)
        check_np(np_, "ELASTIC")  # QUIRK 3: NP outside 1..25
        #       DO 76 I=1,N
        # 76    F(I)=G*F(I)
        for i in range(1, n + 1):
            f[i] = g * f[i]  # QUIRK 16: loads in mass units, at pontoon centres only
        #       CE=1
        ce = ft.real(1)
        #       PRINT*, 'ENTER K FOR ELASTIC-CONNECTION KE='
        p.print("ENTER K FOR ELASTIC-CONNECTION KE=")
        #       READ(*,*) KE
        ke = p.read_real("*", line=50)  # QUIRK 14: REAL, read after the loads
        #       DO 80 I=1,N / DO 80 J=1,N
        # 80    AH(I,J)=0
        ah[1:n + 1, 1:n + 1] = 0
        #       DO 82 I=1,N / DO 82 J=1,N
        # 82    AG(I,J)=0
        ag[1:n + 1, 1:n + 1] = 0
        #       DO 84 I=1,N-1,2
        for i in range(1, n - 1 + 1, 2):
            #   AH(I,I)=AA
            ah[i, i] = aa
            #   AH(I+1,I+1)=BB
            ah[i + 1, i + 1] = bb
        # 84    CONTINUE
        #       DO 85 I=1,N/2-1
        for i in range(1, n // 2 - 1 + 1):
            # QUIRK 1: '=' where the joint springs should accumulate ('AG(2*I,2*I)+CE*KE'):
            # the pitch of an interior pontoon gets KE instead of 2*KE on the diagonal.
            #   AG(2*I,2*I)=CE*KE
            ag[2 * i, 2 * i] = ce * ke
            #   AG(2*I,2*I+2)=-CE*KE
            ag[2 * i, 2 * i + 2] = -(ce * ke)
            #   AG(2*I+2,2*I)=-CE*KE
            ag[2 * i + 2, 2 * i] = -(ce * ke)
            #   AG(2*I+2,2*I+2)=CE*KE
            ag[2 * i + 2, 2 * i + 2] = ce * ke
        # 85    CONTINUE
        #       DO 87 I=1,N / DO 87 J=1,N
        # 87    AT(I,J)=AH(I,J)+AG(I,J)
        at[1:n + 1, 1:n + 1] = ah[1:n + 1, 1:n + 1] + ag[1:n + 1, 1:n + 1]
        #       II=1
        ii = 1
        # 15    CALL COND (AT,F,ALPHA,BETA,GAMA,PSI,II,N)
        #       II=II+2
        #       IF(II.LE.N-3)THEN / GO TO 15 / ELSE / END IF
        while True:
            cond(at, f, alpha, beta, gama, psi, ii, n)  # QUIRK 4: at least once, even for NP=1
            ii = ii + 2
            if not ii <= n - 3:
                break
        # *****
        #       CALL GAUSS (AT,F,X,N,RIG,F1)
        gauss(at, f, x, n, rig, f1)
        #       DO 102 I=1,N / DO 102 J=1,N
        # 102   AT(I,J)=RIG(I,J)
        at[1:n + 1, 1:n + 1] = rig[1:n + 1, 1:n + 1]
        #       DO 107 I=1,N
        # 107   F(I)=F1(I)
        f[1:n + 1] = f1[1:n + 1]
        # *****
        #       WRITE(1,*)'*****'
        p.write(1, "*****")
        #       WRITE(1,*)((AH(I,J),J=1,N),I=1,N)   (one record: QUIRK 9)
        p.write(1, *[ah[i, j] for i in range(1, n + 1) for j in range(1, n + 1)])
        #       WRITE(1,*)'*****'
        p.write(1, "*****")
        #       WRITE(1,*)((AG(I,J),J=1,N),I=1,N)   (one record: QUIRK 9)
        p.write(1, *[ag[i, j] for i in range(1, n + 1) for j in range(1, n + 1)])
        #       WRITE(1,*)'*****'
        p.write(1, "*****")
        #       WRITE(1,*)((AT(I,J),J=1,N),I=1,N)   (QUIRK 9 and QUIRK 12: one record, the condensed matrix by now)
        p.write(1, *[at[i, j] for i in range(1, n + 1) for j in range(1, n + 1)])
        #       CALL WR1(EP,AA,BB,ALPHA,BETA,GAMA,PSI,ALPHA1,BETA1,GAMA1,PSI1)
        wr1(p, ep, aa, bb, alpha, beta, gama, psi, alpha1, beta1, gama1, psi1)
        #       CALL DEF(X,L,L1,N,DIS,TE,DIS1,DIS2,DTE)
        def_(x, l, l1, n, dis, te, dis1, dis2, dte)
        #       CALL WR2(AT,F,X,DIS,TE,DIS1,DIS2,DTE,N)
        wr2(p, at, f, x, dis, te, dis1, dis2, dte, n)
        #       CLOSE (UNIT=10)
        p.close(10)
        #       CLOSE (UNIT=11)
        p.close(11)
        #       WRITE(1,*)'*****END*****'
        p.write(1, "*****END*****")  # QUIRK 16: unit 1 is never opened, gfortran writes fort.1
    #       END


def run_in(folder: str | Path, stdin: str) -> ft.ProgramResult:
    """Run ELASTIC in ``folder`` (which holds its input files) answering ``stdin``: its stdout,
    the gfortran-style stderr and exit status 2 on a run-time error, and the folder's files."""
    return ft.FortranProgram.run(program, stdin, folder, SOURCE)


def run(param_text: str, load_text: str, np_: int, ke: str = "100", param_name: str = "PARAM",
        load_name: str = "LOAD") -> str:
    """Run ELASTIC on the given file contents with the stdin dialogue ``param_name``, ``np_``,
    ``load_name``, ``ke`` (KE as typed, read list-directed as REAL); return the text of fort.1.

    A run-time error of the original raises :class:`legacy.fortran.FortranError`.
    """
    return run_files(program, {param_name: param_text, load_name: load_text},
                     f"{param_name}\n{np_}\n{load_name}\n{ke}\n", SOURCE)


def main() -> int:
    """``python -m legacy.elastic``: the dialogue on stdin/stdout, files in the current folder."""
    return main_of(program, SOURCE)


if __name__ == "__main__":
    sys.exit(main())
