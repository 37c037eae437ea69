"""RIGID (thesis appendix C, dated 6.6.1995): NP rigid pontoons in line, joined rigidly.

Translated statement by statement from ``legacy/sources/RIGID.f`` (thesis section 3.3.4.2,
equations 3.34-3.39): the hinge constraints of HINGE (z_i = BETA*theta_i + GAMA*z_(i+1) +
PSI*theta_(i+1)) plus, at every joint, theta_i = ALPHA1 + BETA1*z_(i+1) + GAMA1*theta_(i+1) +
PSI1*x_(i+3) with ALPHA1 = BETA1 = PSI1 = 0, GAMA1 = 1. REAL is ``numpy.float32``, one rounding per
operation in the original's order; 1-based arrays. Quirks are numbered as in
``legacy/quirks/RIGID.md``.

The main program is RIGID's own; its subroutines COND, GAUSS, DEF, WR1 and WR2 are the same
statements as HINGE's (RIGID.f lines 81-165 and 191-220 against HINGE.f 78-162 and 164-194, checked
by ``tests/test_ports_abc.py``), so they are imported from :mod:`legacy.hinge`. RIGID.f also holds
``SUBROUTINE MAX`` (lines 167-190), which nothing calls (QUIRK 12); it is translated as
:func:`max_` for completeness.

``python -m legacy.rigid`` runs it as the original runs (stdin: parameter file, NP, load file;
output fort.1 in the current folder); :func:`run` returns the text of fort.1.
"""
from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

from legacy import fortran as ft
from legacy.hinge import (NDIM, check_np, cond, def_, gauss, main_of, read_loads, run_files, wr1,
                          wr2, zeros1, zeros2)

#: NP=25 (N=50) makes the last CALL COND(...,I=N-2,...) write A(51,S), A(S,51) and F(51): past
#: the end of A(50,50) and F(50) (QUIRK 11); the compiled original then dies with SIGSEGV.
NPMAX = 24


def max_(x: np.ndarray, n: int, p_: ft.FortranProgram) -> tuple[np.float32, int, list[int]]:
    """SUBROUTINE MAX(X,N,M,P,Q) (RIGID.f 167-190), never called by RIGID (QUIRK 12).

    M: the largest |X(I)|, I=1..N/2-1; Q(1..P): the I whose |X(I)| agrees with M to 5 decimals
    (INT(100000*|X(I)|) = INT(100000*M)); P and Q are written on unit 1. Returns (M, P, Q).
    """
    dte1 = zeros1()
    q = [0] * 51
    #       M=-100
    m = ft.real(-100)
    #       DO 160 I=1,N/2-1
    for i in range(1, n // 2 - 1 + 1):
        # 7     DTE1(I)=ABS(X(I))
        dte1[i] = abs(x[i])
        #       IF (DTE1(I).GT.M) THEN / M=DTE1(I) / ELSE / END IF
        if dte1[i] > m:
            m = dte1[i]
    # 160   CONTINUE
    #       II=0
    ii = 0
    #       DO 161 I=1,N/2-1
    for i in range(1, n // 2 - 1 + 1):
        #       IF (INT(100000*ABS(X(I))).EQ.INT(100000*M)) THEN
        if ft.ifix(100000 * abs(x[i])) == ft.ifix(100000 * m):
            #   II=II+1 / Q(II)=I / END IF
            ii = ii + 1
            q[ii] = i
    # 161   CONTINUE
    #       P=II
    p = ii
    #       WRITE(1,*)P
    p_.write(1, p)
    #       WRITE(1,*)(Q(I),I=1,P)
    p_.write(1, *q[1:p + 1])
    return m, p, q[1:p + 1]


SOURCE = "RIGID.f"


def program(p: ft.FortranProgram) -> None:
    """The main program of RIGID.f (lines 1-80): the stdin dialogue, units 10 and 11, unit 1."""
    # C  DATE: 6.6.1995 (RIGID)
    #       INTEGER I,J,N,P,NP,R,II,Q(50)
    #       REAL A(50,50),F(50),X(50),DIS(50),TE(50),DTE(50),RIG(50,50), ... F1(50), ...
    #      ! ALPHA1,BETA1,GAMA1,DIS1(25),DIS2(25),DTE1(25)    (PSI1 is implicitly REAL)
    a, rig = zeros2(), zeros2()
    f, x, dis, te, dte, f1 = zeros1(), zeros1(), zeros1(), zeros1(), zeros1(), zeros1()
    dis1, dis2 = zeros1(), zeros1()
    #       PRINT*, 'INPUT FILE NAME'
    p.print("INPUT FILE NAME")
    #       READ(*,8) FILNAM
    # 8     FORMAT(A8)
    filnam = p.read_a("*", 8, line=10)  # QUIRK 10: the name is cut at 8 characters
    #       OPEN(UNIT=10,FILE=FILNAM,STATUS='OLD')
    p.open(10, filnam, "OLD", line=12)
    #       READ(10,*) L ... READ(10,*) RO
    l = p.read_real(10, line=13)
    b = p.read_real(10, line=14)
    d = p.read_real(10, line=15)
    t = p.read_real(10, line=16)
    d1 = p.read_real(10, line=17)
    d2 = p.read_real(10, line=18)
    l1 = p.read_real(10, line=19)
    h = p.read_real(10, line=20)
    g = p.read_real(10, line=21)
    ro = p.read_real(10, line=22)
    #       PRINT*, 'ENTER NO. OF PON. NP='
    p.print("ENTER NO. OF PON. NP=")
    #       READ(*,*) NP
    np_ = p.read_integer("*", line=24)
    with np.errstate(all="ignore"):  # Inf/NaN propagate silently, as in the original
        #       EP=2*2*(D1-D2)/H
        ep = 2 * 2 * (d1 - d2) / h  # QUIRK 1: twice the locking angle 2*(D1-D2)/H
        #       AA=RO*G*L*B
        aa = ro * g * l * b
        #       BB=RO*G*L*B*T*((T/2)+(L**2)/(12*T)-(D/2))
        bb = ro * g * l * b * t * ((t / 2) + (l * l) / (12 * t) - (d / 2))
        #       ALPHA=0
        alpha = ft.real(0)
        #       BETA=-(L+L1)/2
        beta = -((l + l1) / 2)
        #       GAMA=1
        gama = ft.real(1)
        #       PSI=-(L+L1)/2
        psi = -((l + l1) / 2)
        #       ALPHA1=0 / BETA1=0 / GAMA1=1 / PSI1=0    (theta_i = theta_(i+1), eq. 3.34-3.35)
        alpha1 = ft.real(0)
        beta1 = ft.real(0)
        gama1 = ft.real(1)
        psi1 = ft.real(0)
        #       N=2*NP
        n = 2 * np_
        #       PRINT*,'INPUT FILE NAME FOR F(I)'
        p.print("INPUT FILE NAME FOR F(I)")
        #       READ(*,8) FILNAM
        filnam = p.read_a("*", 8, line=38)
        #       OPEN(UNIT=11,FILE=FILNAM,STATUS='OLD')
        p.open(11, filnam, "OLD", line=39)
        #       DO 70 I=1,N
        # 70    READ(11,*)F(I)
        read_loads(p, f, n, line=41)
        check_np(np_, "RIGID")  # QUIRK 3: NP outside 1..25
        #       DO 76 I=1,N
        # 76    F(I)=F(I)*G
        for i in range(1, n + 1):
            f[i] = f[i] * g  # QUIRK 14: loads in mass units, at pontoon centres only
        #       DO 80 I=1,N / DO 80 J=1,N
        # 80    A(I,J)=0
        a[1:n + 1, 1:n + 1] = 0
        #       DO 90 I=1,N-1,2
        for i in range(1, n - 1 + 1, 2):
            #   A(I,I)=AA
            a[i, i] = aa
            #   A(I+1,I+1)=BB
            a[i + 1, i + 1] = bb
        # 90    CONTINUE
        #       I=1
        i = 1
        # 25    CALL COND(A,F,ALPHA,BETA,GAMA,PSI,I,N)
        #       I=I+2
        #       IF(I.LE.N-3)THEN / GO TO 25 / ELSE / END IF
        while True:
            cond(a, f, alpha, beta, gama, psi, i, n)  # QUIRK 4: at least once, even for NP=1
            i = i + 2
            if not i <= n - 3:
                break
        # QUIRK 2: the rigid constraints, a second COND pass over the condensed matrix
        #       I=2
        i = 2
        # 26    CALL COND(A,F,ALPHA1,BETA1,GAMA1,PSI1,I,N)
        #       I=I+2
        #       IF(I.LE.N-2)THEN / GO TO 26 / ELSE / END IF
        while True:
            if i + 3 > NDIM:  # QUIRK 11: the last call reaches row and column N+1
                raise ValueError(
                    f"NP: {np_} > {NPMAX}: RIGID's CALL COND(A,F,ALPHA1,...,I={i},N) writes A({i + 3},S), "
                    f"A(S,{i + 3}) and F({i + 3}) past the ends of A(50,50) and F(50); the compiled "
                    f"original dies with a segmentation fault at its end")
            cond(a, f, alpha1, beta1, gama1, psi1, i, n)
            i = i + 2
            if not i <= n - 2:
                break
        #       CALL GAUSS(A,F,X,N,RIG,F1)
        gauss(a, f, x, n, rig, f1)
        #       DO 100 I=1,N / DO 100 J=1,N
        # 100   A(I,J)=RIG(I,J)
        a[1:n + 1, 1:n + 1] = rig[1:n + 1, 1:n + 1]
        #       DO 105 I=1,N
        # 105   F(I)=F1(I)
        f[1:n + 1] = f1[1:n + 1]
        #       CALL WR1(EP,AA,BB,ALPHA,BETA,GAMA,PSI,ALPHA1,BETA1,GAMA1,PSI1,N)
        wr1(p, ep, aa, bb, alpha, beta, gama, psi, alpha1, beta1, gama1, psi1, n)
        # 35    CALL DEF(X,L,L1,N,DIS,TE,DIS1,DIS2,DTE)
        def_(x, l, l1, n, dis, te, dis1, dis2, dte)
        #       CLOSE (UNIT=10)
        p.close(10)
        #       CLOSE (UNIT=11)
        p.close(11)
        #       CALL WR2(A,F,X,DIS,TE,DIS1,DIS2,DTE,N)
        wr2(p, a, f, x, dis, te, dis1, dis2, dte, n)
        #       WRITE(1,*)'*****END*****'
        p.write(1, "*****END*****")
    #       END


def run_in(folder: str | Path, stdin: str) -> ft.ProgramResult:
    """Run RIGID in ``folder`` (which holds its input files) answering ``stdin``: its stdout,
    the gfortran-style stderr and exit status 2 on a run-time error, and the folder's files."""
    return ft.FortranProgram.run(program, stdin, folder, SOURCE)


def run(param_text: str, load_text: str, np_: int, param_name: str = "PARAM",
        load_name: str = "LOAD") -> str:
    """Run RIGID on the given file contents with the stdin dialogue ``param_name``, ``np_``,
    ``load_name``; return the text it writes to unit 1 (fort.1).

    ``param_text`` is the parameter file (L, B, D, T, D1, D2, L1, H, G, RO, one per record),
    ``load_text`` the 2*NP loads F(I) in mass units, one per record. A run-time error of the
    original (missing file, end of file, bad number) raises :class:`legacy.fortran.FortranError`.
    """
    return run_files(program, {param_name: param_text, load_name: load_text},
                     f"{param_name}\n{np_}\n{load_name}\n", SOURCE)


def main() -> int:
    """``python -m legacy.rigid``: the dialogue on stdin/stdout, files in the current folder."""
    return main_of(program, SOURCE)


if __name__ == "__main__":
    sys.exit(main())
