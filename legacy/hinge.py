"""HINGE (thesis appendix A, dated 6.6.1995): NP rigid pontoons in line, joined by hinges.

Translated statement by statement from ``legacy/sources/HINGE.f`` (thesis section 3.3.4.1,
equations 3.15-3.33). REAL is IEEE single precision: every REAL operation is one ``numpy.float32``
operation, in the original's order; INTEGER arithmetic is Python ``int``. Arrays keep the
original's 1-based indices (one extra slot at index 0, never used). Quirks are numbered as in
``legacy/quirks/HINGE.md``; numbers 3-10 (the shared routines and dialogue) mean the same in
``legacy/quirks/ELASTIC.md`` and ``legacy/quirks/RIGID.md``.

Names are the original's, in lower case:

``L, B, D, T``   pontoon length, width, height, draft
``D1, D2, H``    joint geometry (used only for EP)
``L1``           gap between pontoons
``G, RO``        gravity, water density
``AA, BB``       heave and pitch hydrostatic stiffness of one pontoon (eqs 3.40, 3.41)
``ALPHA, BETA, GAMA, PSI``  coefficients of the hinge constraint z_i = ALPHA + BETA*theta_i
                 + GAMA*z_(i+1) + PSI*theta_(i+1) (eq. 3.15)
``A, F, X``      system matrix, right-hand side, solution (z_1, theta_1, z_2, ...)
``DIS, TE``      displacement and pitch of each pontoon; ``DIS1, DIS2`` at its two joints;
``DTE``          difference of adjacent pitch angles

The subroutines COND, GAUSS, DEF, WR1 and WR2 are also those of RIGID (``legacy/rigid.py``) and,
except WR1 and WR2, of ELASTIC: the three sources hold the same statements
(``tests/test_ports_abc.py::test_shared_subroutines_are_the_same_text``).

Run it as the original runs: ``python -m legacy.hinge`` asks for the parameter file, NP and the
load file on stdin and writes ``fort.1`` in the current folder. :func:`run` does the same without
a terminal and returns the text of fort.1.
"""
from __future__ import annotations

import io
import sys
import tempfile
from pathlib import Path

import numpy as np

from legacy import fortran as ft

R4 = ft.real

#: REAL A(50,50), F(50), ...: the arrays of HINGE.f lines 5-8 (DIS1, DIS2 and DEF's arrays: 25).
NDIM = 50
#: DIS1(25), DIS2(25), and DEF/WR2's DIS(25), TE(25), DTE(25): at most 25 pontoons.
NPMAX = 25


def zeros1() -> np.ndarray:
    """REAL V(50), 1-based."""
    return np.zeros(NDIM + 1, dtype=R4)


def zeros2() -> np.ndarray:
    """REAL A(50,50), 1-based. Index 0 and slots the original never initialises hold 0."""
    return np.zeros((NDIM + 1, NDIM + 1), dtype=R4)


def check_np(np_: int, program: str) -> None:
    """Stop where the original leaves its arrays (QUIRK 3), after the loads have been read.

    NP < 1: GAUSS writes X(N) = X(0) or X(-2)... outside X (the original then prints empty
    blocks). NP > 25: the original reads F(51).. past F(50) (over EP), then ``DO 80 ... A(I,J)=0``
    (ELASTIC: ``DO 82 ... AG(I,J)=0``) writes past the 50x50 matrix and zeroes its own loop
    variable: measured with gfortran 12 -O0 (and gdb), HINGE, ELASTIC and RIGID never terminate
    for NP = 26 (``tests/test_ports_abc.py``).
    """
    if np_ < 1:
        raise ValueError(f"NP: {np_} is not a positive number of pontoons: {program} would write "
                         f"X({2 * np_}) outside X(50) (its arrays are 1..50)")
    if np_ > NPMAX:
        raise ft.NonTermination(
            f"NP: {np_} > {NPMAX}: {program} dimensions A(50,50) and F(50) for at most {NPMAX} "
            f"pontoons; the original would write past its arrays and never terminate (a loop that "
            f"zeroes a matrix, DO 80 or DO 82, writes past it and clears its own loop variable)")


def read_loads(p: ft.FortranProgram, f: np.ndarray, n: int, line: int) -> None:
    """``DO 70 I=1,N / READ(11,*)F(I)``: a short file is gfortran's "End of file" error, as in
    the original; values beyond F(50) (NP > 25) are read and dropped (QUIRK 3)."""
    for i in range(1, n + 1):
        v = p.read_real(11, line=line)
        if i <= NDIM:
            f[i] = v


def cond(a: np.ndarray, f: np.ndarray, alpha, beta, gama, psi, i: int, n: int) -> None:
    """SUBROUTINE COND (HINGE.f 78-123): insert the constraint x_i = ALPHA + BETA*x_(i+1) +
    GAMA*x_(i+2) + PSI*x_(i+3) into rows and columns i..i+3 of A and F (eqs 3.15-3.33).

    S is implicitly REAL in the original (QUIRK 8): a REAL DO variable used as a subscript; its
    values 1.0, 2.0, ... are exact, so an int loop is the same.
    """
    #       A(I+1,I+1)=BETA*A(I,I+1)+BETA*A(I+1,I)+A(I+1,I+1)
    a[i + 1, i + 1] = beta * a[i, i + 1] + beta * a[i + 1, i] + a[i + 1, i + 1]
    #       A(I+1,I+2)=BETA*A(I,I+2)+GAMA*A(I+1,I)+A(I+1,I+2)
    a[i + 1, i + 2] = beta * a[i, i + 2] + gama * a[i + 1, i] + a[i + 1, i + 2]
    #       A(I+1,I+3)=BETA*A(I,I+3)+PSI*A(I+1,I)+A(I+1,I+3)
    a[i + 1, i + 3] = beta * a[i, i + 3] + psi * a[i + 1, i] + a[i + 1, i + 3]
    #       A(I+2,I+1)=GAMA*A(I,I+1)+BETA*A(I+2,I)+A(I+2,I+1)
    a[i + 2, i + 1] = gama * a[i, i + 1] + beta * a[i + 2, i] + a[i + 2, i + 1]
    #       A(I+2,I+2)=GAMA*A(I,I+2)+GAMA*A(I+2,I)+A(I+2,I+2)
    a[i + 2, i + 2] = gama * a[i, i + 2] + gama * a[i + 2, i] + a[i + 2, i + 2]
    #       A(I+2,I+3)=GAMA*A(I,I+3)+PSI*A(I+2,I)+A(I+2,I+3)
    a[i + 2, i + 3] = gama * a[i, i + 3] + psi * a[i + 2, i] + a[i + 2, i + 3]
    #       A(I+3,I+1)=PSI*A(I,I+1)+BETA*A(I+3,I)+A(I+3,I+1)
    a[i + 3, i + 1] = psi * a[i, i + 1] + beta * a[i + 3, i] + a[i + 3, i + 1]
    #       A(I+3,I+2)=PSI*A(I,I+2)+GAMA*A(I+3,I)+A(I+3,I+2)
    a[i + 3, i + 2] = psi * a[i, i + 2] + gama * a[i + 3, i] + a[i + 3, i + 2]
    #       A(I+3,I+3)=PSI*A(I,I+3)+PSI*A(I+3,I)+A(I+3,I+3)
    a[i + 3, i + 3] = psi * a[i, i + 3] + psi * a[i + 3, i] + a[i + 3, i + 3]
    # QUIRK 8: S is an implicit REAL DO variable and subscript (exact values: an int loop)
    #       DO 40 S=1,I-1,1
    for s in range(1, i - 1 + 1):
        #   A(I+1,S)=BETA*A(I,S)+A(I+1,S)
        a[i + 1, s] = beta * a[i, s] + a[i + 1, s]
        #   A(I+2,S)=GAMA*A(I,S)+A(I+2,S)
        a[i + 2, s] = gama * a[i, s] + a[i + 2, s]
        #   A(I+3,S)=PSI*A(I,S)+A(I+3,S)
        a[i + 3, s] = psi * a[i, s] + a[i + 3, s]
        #   A(I,S)=0
        a[i, s] = 0
        #   A(S,I+1)=A(I+1,S)
        a[s, i + 1] = a[i + 1, s]
        #   A(S,I+2)=A(I+2,S)
        a[s, i + 2] = a[i + 2, s]
        #   A(S,I+3)=A(I+3,S)
        a[s, i + 3] = a[i + 3, s]
        #   A(S,I)=A(I,S)
        a[s, i] = a[i, s]
    # 40    CONTINUE
    # QUIRK 8: S is an implicit REAL DO variable and subscript (exact values: an int loop)
    #       DO 41 S=I+4,N,1
    for s in range(i + 4, n + 1):
        #   A(I+1,S)=BETA*A(I,S)+A(I+1,S)
        a[i + 1, s] = beta * a[i, s] + a[i + 1, s]
        #   A(I+2,S)=GAMA*A(I,S)+A(I+2,S)
        a[i + 2, s] = gama * a[i, s] + a[i + 2, s]
        #   A(I+3,S)=PSI*A(I,S)+A(I+3,S)
        a[i + 3, s] = psi * a[i, s] + a[i + 3, s]
        #   A(I,S)=0
        a[i, s] = 0
        #   A(S,I+1)=A(I+1,S)
        a[s, i + 1] = a[i + 1, s]
        #   A(S,I+2)=A(I+2,S)
        a[s, i + 2] = a[i + 2, s]
        #   A(S,I+3)=A(I+3,S)
        a[s, i + 3] = a[i + 3, s]
        #   A(S,I)=A(I,S)
        a[s, i] = a[i, s]
    # 41    CONTINUE
    #       A(I,I+1)=BETA*A(I,I)
    a[i, i + 1] = beta * a[i, i]
    #       A(I,I+2)=GAMA*A(I,I)
    a[i, i + 2] = gama * a[i, i]
    #       A(I,I+3)=PSI*A(I,I)
    a[i, i + 3] = psi * a[i, i]
    #       A(I+1,I)=BETA*A(I,I)
    a[i + 1, i] = beta * a[i, i]
    #       A(I+2,I)=GAMA*A(I,I)
    a[i + 2, i] = gama * a[i, i]
    #       A(I+3,I)=PSI*A(I,I)
    a[i + 3, i] = psi * a[i, i]
    #       DO 42 J=I+1,I+3
    # 42    F(I)=F(I)-ALPHA*A(J,I)
    # QUIRK 7: F(I) is changed here, used below and then overwritten (no effect: ALPHA = 0)
    for j in range(i + 1, i + 3 + 1):
        f[i] = f[i] - alpha * a[j, i]
    #       F(I+1)=BETA*F(I)+F(I+1)+ALPHA*BETA*A(I,I)
    f[i + 1] = beta * f[i] + f[i + 1] + alpha * beta * a[i, i]
    #       F(I+2)=GAMA*F(I)+F(I+2)+ALPHA*GAMA*A(I,I)
    f[i + 2] = gama * f[i] + f[i + 2] + alpha * gama * a[i, i]
    #       F(I+3)=PSI*F(I)+F(I+3)+ALPHA*PSI*A(I,I)
    f[i + 3] = psi * f[i] + f[i + 3] + alpha * psi * a[i, i]
    #       F(I)=-ALPHA*A(I,I)
    f[i] = -(alpha * a[i, i])  # QUIRK 6: -0.0 when ALPHA = 0 and A(I,I) > 0
    #       A(I,I)=-A(I,I)
    a[i, i] = -a[i, i]  # QUIRK 5: the negated diagonal makes A indefinite (GAUSS never pivots)


def gauss(a: np.ndarray, y: np.ndarray, x: np.ndarray, n: int, rig: np.ndarray, f1: np.ndarray) -> None:
    """SUBROUTINE GAUSS (HINGE.f 125-146): Gauss elimination without pivoting (QUIRK 5).

    Copies A to RIG and Y to F1 first, then destroys A and Y; X is the solution.
    """
    with np.errstate(all="ignore"):  # a zero pivot gives Inf/NaN in the original, as here
        #       DO 50 I=1,N / DO 50 J=1,N / 50 RIG(I,J)=A(I,J)
        rig[1:n + 1, 1:n + 1] = a[1:n + 1, 1:n + 1]
        #       DO 51 I=1,N / 51 F1(I)=Y(I)
        f1[1:n + 1] = y[1:n + 1]
        #       DO 52 K=1,N-1
        for k in range(1, n - 1 + 1):
            #       DO 53 I=K+1,N
            for i in range(k + 1, n + 1):
                #       Z=A(I,K)/A(K,K)
                z = a[i, k] / a[k, k]  # QUIRK 5: no pivoting, a zero pivot gives Inf or NaN
                #       DO 54 J=K,N
                # 54    A(I,J)=A(I,J)-A(K,J)*Z   (elementwise: one float32 rounding per operation)
                a[i, k:n + 1] = a[i, k:n + 1] - a[k, k:n + 1] * z
                # 53    Y(I)=Y(I)-Y(K)*Z
                y[i] = y[i] - y[k] * z
        # 52    CONTINUE
        #       X(N)=Y(N)/A(N,N)
        x[n] = y[n] / a[n, n]
        #       DO 55 K=N-1,1,-1
        for k in range(n - 1, 0, -1):
            #       SUM=Y(K)
            sum_ = y[k]
            #       DO 56 J=K+1,N
            # 56    SUM=SUM-X(J)*A(K,J)
            for j in range(k + 1, n + 1):
                sum_ = sum_ - x[j] * a[k, j]
            # 55    X(K)=SUM/A(K,K)
            x[k] = sum_ / a[k, k]


def def_(x: np.ndarray, y, z, n: int, dis, te, dis1, dis2, dte) -> None:
    """SUBROUTINE DEF(X,Y,Z,N,DIS,TE,DIS1,DIS2,DTE) (HINGE.f 148-162); called with Y=L, Z=L1.

    DIS1, DIS2: displacement at the two ends, half of L+L1 from the centre, i.e. at the hinge in
    mid-gap rather than at the physical ends (QUIRK 12 of HINGE.md).
    """
    #       DO 140 I=1,N/2
    for i in range(1, n // 2 + 1):
        #   DIS(I)=X(2*I-1)
        dis[i] = x[2 * i - 1]
        #   TE(I)=X(2*I)
        te[i] = x[2 * i]
    #       DO 150 I=1,N/2
    for i in range(1, n // 2 + 1):
        # QUIRK 12: (Y+Z)/2 = (L+L1)/2, at the hinge in mid-gap, not at the ends L/2
        #   DIS1(I)=DIS(I)-((Y+Z)/2)*TE(I)
        dis1[i] = dis[i] - ((y + z) / 2) * te[i]
        #   DIS2(I)=DIS(I)+((Y+Z)/2)*TE(I)
        dis2[i] = dis[i] + ((y + z) / 2) * te[i]
    #       DO 155 I=1,N/2-1
    for i in range(1, n // 2 - 1 + 1):
        #   DTE(I)=TE(I+1)-TE(I)
        dte[i] = te[i + 1] - te[i]


def wr1(p: ft.FortranProgram, ep, aa, bb, alpha, beta, gama, psi, alpha1, beta1, gama1, psi1, n: int) -> None:
    """SUBROUTINE WR1 (HINGE.f 164-173): the constants, list-directed on unit 1."""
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


#: 6 FORMAT(X,E12.5) and 7 FORMAT(2(X,E12.5)) of WR2 (5 FORMAT(5(X,E12.5)) is never used).
FMT6 = "(X,E12.5)"
FMT7 = "(2(X,E12.5))"


def wr2(p: ft.FortranProgram, a, f, x, dis, te, dis1, dis2, dte, n: int) -> None:
    """SUBROUTINE WR2 (HINGE.f 175-194): the condensed system, its solution and the deflections."""
    #       WRITE(1,*)'*****A(I,J)*****'
    p.write(1, "*****A(I,J)*****")
    #       WRITE(1,*)((A(I,J),J=1,N),I=1,N)   (one record: QUIRK 9)
    p.write(1, *[a[i, j] for i in range(1, n + 1) for j in range(1, n + 1)])
    #       WRITE(1,*)'*****F(I)*****'
    p.write(1, "*****F(I)*****")
    #       WRITE(1,6)(F(I),I=1,N)
    p.write_fmt(1, FMT6, [f[i] for i in range(1, n + 1)])
    #       WRITE(1,*)'*****X(I)*****'
    p.write(1, "*****X(I)*****")
    #       WRITE(1,6)(X(I),I=1,N)
    p.write_fmt(1, FMT6, [x[i] for i in range(1, n + 1)])
    #       WRITE(1,*)'*****DIS(I),TE(I)*****'
    p.write(1, "*****DIS(I),TE(I)*****")
    #       WRITE(1,7)(DIS(I),TE(I),I=1,N/2,1)
    p.write_fmt(1, FMT7, [v for i in range(1, n // 2 + 1) for v in (dis[i], te[i])])
    #       WRITE(1,*)'*****DIS1(I),DIS2(I)*****'
    p.write(1, "*****DIS1(I),DIS2(I)*****")
    #       WRITE(1,7)(DIS1(I),DIS2(I),I=1,N/2,1)
    p.write_fmt(1, FMT7, [v for i in range(1, n // 2 + 1) for v in (dis1[i], dis2[i])])
    #       WRITE(1,*)'*****DTE(I)*****'
    p.write(1, "*****DTE(I)*****")
    #       WRITE(1,6)(DTE(I),I=1,N/2-1,1)
    p.write_fmt(1, FMT6, [dte[i] for i in range(1, n // 2 - 1 + 1)])


SOURCE = "HINGE.f"


def program(p: ft.FortranProgram) -> None:
    """The main program of HINGE.f (lines 1-76): the stdin dialogue, units 10 and 11, unit 1."""
    # C  DATE: 6.6.1995 (HINGE)
    #       INTEGER I,J,N,P,NP,R,II,Q(50)
    #       REAL A(50,50),F(50),X(50),DIS(50),TE(50),DTE(50),RIG(50,50), ... F1(50), ...
    #      & ALPHA1,BETA1,GAMA1,PSI1,DIS1(25),DIS2(25),DTE1(25)
    a, rig = zeros2(), zeros2()
    f, x, dis, te, dte, f1 = zeros1(), zeros1(), zeros1(), zeros1(), zeros1(), zeros1()
    dis1, dis2 = zeros1(), zeros1()
    #       PRINT*, 'INPUT FILE NAME'
    p.print("INPUT FILE NAME")
    #       READ(*,8) FILNAM
    # 8     FORMAT(A8)
    filnam = p.read_a("*", 8, line=11)  # QUIRK 10: the name is cut at 8 characters
    #       OPEN(UNIT=10,FILE=FILNAM,STATUS='OLD')
    p.open(10, filnam, "OLD", line=13)
    #       READ(10,*) L ... READ(10,*) RO
    l = p.read_real(10, line=14)
    b = p.read_real(10, line=15)
    d = p.read_real(10, line=16)
    t = p.read_real(10, line=17)
    d1 = p.read_real(10, line=18)
    d2 = p.read_real(10, line=19)
    l1 = p.read_real(10, line=20)
    h = p.read_real(10, line=21)
    g = p.read_real(10, line=22)
    ro = p.read_real(10, line=23)
    #       PRINT*, 'ENTER NO. OF PON. NP='
    p.print("ENTER NO. OF PON. NP=")
    #       READ(*,*) NP
    np_ = p.read_integer("*", line=25)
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
        beta = -((l + l1) / 2)  # QUIRK 12: the hinge at (L+L1)/2 from the centre, in mid-gap
        #       GAMA=1
        gama = ft.real(1)
        #       PSI=-(L+L1)/2
        psi = -((l + l1) / 2)
        #       ALPHA1=EP / BETA1=0 / GAMA1=1 / PSI1=0
        alpha1 = ep  # QUIRK 2: the second set of coefficients is only printed
        beta1 = ft.real(0)
        gama1 = ft.real(1)
        psi1 = ft.real(0)
        #       N=2*NP
        n = 2 * np_
        #       PRINT*,'INPUT FILE NAME FOR F(I)'
        p.print("INPUT FILE NAME FOR F(I)")
        #       READ(*,8) FILNAM
        filnam = p.read_a("*", 8, line=39)
        #       OPEN(UNIT=11,FILE=FILNAM,STATUS='OLD')
        p.open(11, filnam, "OLD", line=40)
        #       DO 70 I=1,N
        #       READ(11,*)F(I)
        # 70    CONTINUE
        read_loads(p, f, n, line=42)
        check_np(np_, "HINGE")  # QUIRK 3: NP outside 1..25
        #       DO 76 I=1,N
        # 76    F(I)=F(I)*G
        for i in range(1, n + 1):
            f[i] = f[i] * g  # QUIRK 11: loads in mass units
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
        #       CALL GAUSS(A,F,X,N,RIG,F1)
        gauss(a, f, x, n, rig, f1)
        #       DO 100 I=1,N / DO 100 J=1,N
        # 100   A(I,J)=RIG(I,J)
        a[1:n + 1, 1:n + 1] = rig[1:n + 1, 1:n + 1]
        #       DO 105 I=1,N
        # 105   F(I)=F1(I)
        f[1:n + 1] = f1[1:n + 1]
        #       CALLWR1(EP,AA,BB,ALPHA,BETA,GAMA,PSI,ALPHA1,BETA1,GAMA1,PSI1,
        #      &N)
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
    """Run HINGE in ``folder`` (which holds its input files) answering ``stdin``: its stdout,
    the gfortran-style stderr and exit status 2 on a run-time error, and the folder's files."""
    return ft.FortranProgram.run(program, stdin, folder, SOURCE)


def run(param_text: str, load_text: str, np_: int, param_name: str = "PARAM",
        load_name: str = "LOAD") -> str:
    """Run HINGE on the given file contents with the stdin dialogue ``param_name``, ``np_``,
    ``load_name``; return the text it writes to unit 1 (fort.1).

    ``param_text`` is the parameter file (L, B, D, T, D1, D2, L1, H, G, RO, one per record),
    ``load_text`` the 2*NP loads F(I) in mass units, one per record. A run-time error of the
    original (missing file, end of file, bad number) raises :class:`legacy.fortran.FortranError`.
    """
    return run_files(program, {param_name: param_text, load_name: load_text},
                     f"{param_name}\n{np_}\n{load_name}\n", SOURCE)


def run_files(body, inputs: dict[str, str], stdin: str, source: str) -> str:
    """Run the port ``body`` in a fresh temporary folder holding ``inputs`` (name -> text),
    answering ``stdin``; return the text of fort.1 (shared by the HINGE, RIGID, ELASTIC ports)."""
    with tempfile.TemporaryDirectory(prefix="legacy-") as tmp:
        for name, text in inputs.items():
            (Path(tmp) / name).write_text(text, encoding="latin-1")
        with ft.FortranProgram(stdin=stdin, stdout=io.StringIO(), folder=tmp, source=source) as prog:
            body(prog)
        return (Path(tmp) / "fort.1").read_text(encoding="latin-1")


def main_of(body, source: str) -> int:
    """``python -m legacy.<program>``: the dialogue on stdin/stdout, files in the current folder;
    a gfortran run-time error as gfortran reports it (status 2); an input on which the original
    would leave its arrays or never end: the reason on stderr, status 1."""
    try:
        return ft.FortranProgram.main(body, source)
    except (ValueError, ft.NonTermination) as exc:
        sys.stdout.flush()
        sys.stderr.write(f"{source[:-2]}: {exc}\n")
        return 1


def main() -> int:
    """``python -m legacy.hinge``: see :func:`main_of`."""
    return main_of(program, SOURCE)


if __name__ == "__main__":
    sys.exit(main())
