"""RIGID1 (thesis appendix D, dated 17.8.1995): an in-line array of NP rigid pontoons on
hydrostatic springs, joined by hinged-rigid connections that lock "in one direction"
(thesis section 3.3.4.3, text lines ~640-650; results in Fig 3.4, lines ~679-681).

Translated statement by statement from ``legacy/sources/RIGID1.f``; the comments give the line
number (``L123``) or label of the statement each block translates.  REAL is ``numpy.float32``,
one rounding per operation in the original's order; INTEGER division truncates; arrays keep the
original's 1-based indices (one extra slot at index 0 that is never used).  The Fortran runtime
(list-directed and formatted WRITE, list-directed READ, units, fort.1) is ``legacy.fortran``.
The program's bugs and oddities are kept and listed in ``legacy/quirks/RIGID1.md`` (``QUIRK n``);
QUIRK 14: single precision is essential, float64 changes the output and the joints locked.

Names (as in the original):
  L, B, D, T      pontoon length, width, height, draft;  D1, D2, H joint geometry, L1 gap
  G, RO           gravity (read, never used) and water density
  EP              locking angle 2*(D1-D2)/H;  AA = RO*L*B, BB = RO*L*B*T*GM  (eqs 3.3-3.5, no G)
  ALPHA..PSI      hinge constraint z_i = ALPHA + BETA*theta_i + GAMA*z_{i+1} + PSI*theta_{i+1}
                  (eq 3.21); ALPHA1..PSI1 the lock constraint theta_i = ALPHA1 + theta_{i+1}
  A, K, K1, E     stiffness: the uncondensed one, condensed with hinges, with locks, unit load
  V, F, FT, U1    the load file, the right-hand sides;  III = 9 the loaded entry (pontoon 5)
  X               the solution: z_1, theta_1, z_2, ...;  DIS, TE its displacements and pitches
  DIS1, DIS2      displacements of the left and right end of each pontoon
  DTE             pitch differences of adjacent pontoons (joint rotations)
  C1, C2, C       EP over the joint rotations beside pontoon 5 under a unit load: the sign of C
                  chooses MAXS (C > 0) or MINM (C <= 0)
  M, P, Q         the extreme joint rotation, and the P joints Q(1..P) to lock

Entry points:
  ``run(stdin, inputs) -> str``  run in a fresh temporary folder holding ``inputs`` (file name ->
      text or bytes), answering ``stdin`` (e.g. ``"T1PARAM\\n9\\nT1LOAD\\n"``); returns the text of
      fort.1.  A gfortran run-time error (missing file, end of file) raises
      ``legacy.fortran.FortranError``; an input on which the original never ends raises
      ``legacy.fortran.NonTermination``; an input on which the original indexes outside its
      arrays raises :class:`OutsideArrays`.
  ``python -m legacy.rigid1``     the original's console dialogue in the current folder,
      writing ./fort.1; exits with status 2 and gfortran's message on a run-time error.
"""
from __future__ import annotations

import sys
import tempfile
from pathlib import Path

import numpy as np

from legacy.fortran import FortranProgram, NonTermination, f32, idiv, ifix, imod, real

SOURCE = "RIGID1.f"
#: The arrays' extent: A(50,50), F(50), ...; DIS(25), TE(25), DTE(25), Q(25).
NMAX = 50
#: |F3(9)| = |1 + REAL(S)| cannot exceed this before the INTEGER S wraps (QUIRK 9).
LOAD_REACHABLE = f32("2147483648.")

ZERO = real(0)
ONE = real(1)
TWO = real(2)
E6 = f32("1E6")


class OutsideArrays(RuntimeError):
    """The original would index outside one of its arrays here: in gfortran (no bounds checking)
    that reads or overwrites unrelated memory, so the port refuses to guess what it would do."""


def _check(name: str, index: int, extent: int = NMAX) -> None:
    if not 1 <= index <= extent:
        raise OutsideArrays(f"{name} index {index} is outside {name}(1:{extent}): the original "
                            "would read or write memory outside the array")


# ------------------------------------------------------------------------------------------
# SUBROUTINE COND(A,F,ALPHA,BETA,GAMA,PSI,I,N)   L186-223

def cond(a: np.ndarray, f: np.ndarray, alpha, beta, gama, psi, i: int, n: int) -> None:
    """Insert the constraint x_i = ALPHA + BETA x_{i+1} + GAMA x_{i+2} + PSI x_{i+3} into the
    system A x = F in place (thesis eqs 3.15, 3.17-3.19; programme listing L186-223).

    Touches rows and columns i..i+3 whatever N is (QUIRK 6: at i = N-2, row/column N+1)."""
    _check("COND: A", i)
    _check("COND: A", i + 3)   # QUIRK 6: i+3 = N+1 = 51 when NP = 25 and joint 24 locks
    # L188-196
    a[i + 1, i + 1] = beta * a[i, i + 1] + beta * a[i + 1, i] + a[i + 1, i + 1]
    a[i + 1, i + 2] = beta * a[i, i + 2] + gama * a[i + 1, i] + a[i + 1, i + 2]
    a[i + 1, i + 3] = beta * a[i, i + 3] + psi * a[i + 1, i] + a[i + 1, i + 3]
    a[i + 2, i + 1] = gama * a[i, i + 1] + beta * a[i + 2, i] + a[i + 2, i + 1]
    a[i + 2, i + 2] = gama * a[i, i + 2] + gama * a[i + 2, i] + a[i + 2, i + 2]
    a[i + 2, i + 3] = gama * a[i, i + 3] + psi * a[i + 2, i] + a[i + 2, i + 3]
    a[i + 3, i + 1] = psi * a[i, i + 1] + beta * a[i + 3, i] + a[i + 3, i + 1]
    a[i + 3, i + 2] = psi * a[i, i + 2] + gama * a[i + 3, i] + a[i + 3, i + 2]
    a[i + 3, i + 3] = psi * a[i, i + 3] + psi * a[i + 3, i] + a[i + 3, i + 3]
    # DO 40 S=1,I-1,1  (QUIRK 11: S is an implicit REAL; it counts 1, 2, ... exactly)
    #   A(I+1,S)=BETA*A(I,S)+A(I+1,S); A(I+2,S)=GAMA*A(I,S)+A(I+2,S)
    #   A(I+3,S)=PSI*A(I,S)+A(I+3,S);   A(I,S)=0
    # (each S is independent of the others, so the loop is done for all S at once)
    s = slice(1, i)
    a[i + 1, s] = beta * a[i, s] + a[i + 1, s]
    a[i + 2, s] = gama * a[i, s] + a[i + 2, s]
    a[i + 3, s] = psi * a[i, s] + a[i + 3, s]
    a[i, s] = ZERO
    # DO 41 S=I+4,N,1  (the same for the columns right of the block)
    #   A(I+1,S)=BETA*A(I,S)+A(I+1,S); A(I+2,S)=GAMA*A(I,S)+A(I+2,S)
    #   A(I+3,S)=PSI*A(I,S)+A(I+3,S);   A(I,S)=0
    if n >= i + 4:
        s = slice(i + 4, n + 1)
        a[i + 1, s] = beta * a[i, s] + a[i + 1, s]
        a[i + 2, s] = gama * a[i, s] + a[i + 2, s]
        a[i + 3, s] = psi * a[i, s] + a[i + 3, s]
        a[i, s] = ZERO
    # L209-214
    a[i, i + 1] = beta * a[i, i]
    a[i, i + 2] = gama * a[i, i]
    a[i, i + 3] = psi * a[i, i]
    a[i + 1, i] = beta * a[i, i]
    a[i + 2, i] = gama * a[i, i]
    a[i + 3, i] = psi * a[i, i]
    # DO 42 J=I+1,I+3
    # 42    F(I)=F(I)-ALPHA*A(J,I)
    for j in range(i + 1, i + 4):
        f[i] = f[i] - alpha * a[j, i]
    # L217-221
    f[i + 1] = beta * f[i] + f[i + 1] + alpha * beta * a[i, i]
    f[i + 2] = gama * f[i] + f[i + 2] + alpha * gama * a[i, i]
    f[i + 3] = psi * f[i] + f[i + 3] + alpha * psi * a[i, i]
    f[i] = -(alpha * a[i, i])
    a[i, i] = -a[i, i]


# ------------------------------------------------------------------------------------------
# SUBROUTINE GAUSS(A,Y,X,N,RIG,F1)   L225-246

def gauss(a: np.ndarray, y: np.ndarray, x: np.ndarray, n: int, rig: np.ndarray,
          f1: np.ndarray) -> None:
    """Solve A x = Y by Gaussian elimination without pivoting (A and Y are overwritten; RIG and
    F1 receive the copies of A and Y made before the elimination)."""
    # DO 50: RIG(I,J)=A(I,J);  DO 51: F1(I)=Y(I)
    if n >= 1:
        rig[1:n + 1, 1:n + 1] = a[1:n + 1, 1:n + 1]
        f1[1:n + 1] = y[1:n + 1]
    # DO 52 K=1,N-1
    #   DO 53 I=K+1,N
    #     Z=A(I,K)/A(K,K)
    #     DO 54 J=K,N
    # 54    A(I,J)=A(I,J)-A(K,J)*Z
    # 53  Y(I)=Y(I)-Y(K)*Z
    # (the rows I are independent within one K, so they are done together; each element still
    #  gets one float32 product and one float32 difference)
    for k in range(1, n):
        z = a[k + 1:n + 1, k] / a[k, k]
        a[k + 1:n + 1, k:n + 1] = a[k + 1:n + 1, k:n + 1] - a[k, k:n + 1][None, :] * z[:, None]
        y[k + 1:n + 1] = y[k + 1:n + 1] - y[k] * z
    # X(N)=Y(N)/A(N,N)
    _check("GAUSS: X", n)   # QUIRK 7: NP <= 0 gives X(0), A(0,0)
    x[n] = y[n] / a[n, n]
    # DO 55 K=N-1,1,-1
    #   SUM=Y(K)
    #   DO 56 J=K+1,N
    # 56  SUM=SUM-X(J)*A(K,J)
    # 55 X(K)=SUM/A(K,K)
    for k in range(n - 1, 0, -1):
        sm = y[k]
        row = a[k]
        for j in range(k + 1, n + 1):
            sm = sm - x[j] * row[j]
        x[k] = sm / a[k, k]


# ------------------------------------------------------------------------------------------
# SUBROUTINE DEF(X,Y,Z,N,DIS,TE,DIS1,DIS2,DTE)   L248-262

def def_(x: np.ndarray, y, z, n: int, dis: np.ndarray, te: np.ndarray, dis1: np.ndarray,
         dis2: np.ndarray, dte: np.ndarray) -> None:
    """From the solution X: displacement DIS and pitch TE of each pontoon, the displacements
    DIS1, DIS2 of its ends (Y = L, Z = L1) and the joint rotations DTE(I) = TE(I+1)-TE(I)."""
    h = idiv(n, 2)
    if h >= 1:
        # DO 140 I=1,N/2: DIS(I)=X(2*I-1); TE(I)=X(2*I)
        dis[1:h + 1] = x[1:2 * h:2]
        te[1:h + 1] = x[2:2 * h + 1:2]
        # DO 150 I=1,N/2
        #   DIS1(I)=DIS(I)-((Y+Z)/2)*TE(I);  DIS2(I)=DIS(I)+((Y+Z)/2)*TE(I)
        half = (y + z) / TWO
        dis1[1:h + 1] = dis[1:h + 1] - half * te[1:h + 1]
        dis2[1:h + 1] = dis[1:h + 1] + half * te[1:h + 1]
    if h - 1 >= 1:
        # DO 155 I=1,N/2-1: DTE(I)=TE(I+1)-TE(I)
        dte[1:h] = te[2:h + 1] - te[1:h]


# ------------------------------------------------------------------------------------------
# SUBROUTINE MAXS(X,N,M,P,Q,EP)  L264-287   and   SUBROUTINE MINM(X,N,M,P,Q,EP)  L289-313

def _int6(v) -> int:
    """``INT(1E6*V)``: a float32 product, truncated to INTEGER(4) (out of range: -2**31)."""
    return ifix(E6 * v)


def _iabs(n: int) -> int:
    """``ABS`` of an INTEGER(4): ABS(-2**31) stays -2**31 (two's complement)."""
    return n if n == -2**31 else abs(n)


def maxs(prog: FortranProgram, x: np.ndarray, n: int, q: np.ndarray, ep) -> tuple:
    """The largest joint rotation M that is not (to 1e-6) at the lock angle EP, and the P joints
    Q(1..P) at M or at EP; writes P and the list to unit 1.  Returns (M, P)."""
    m = real(-100)                                            # M=-100
    iep = _int6(ep)
    for i in range(1, idiv(n, 2) - 1 + 1):                    # DO 160 I=1,N/2-1
        # L270-273  IF (X(I).GT.M.AND.INT(1E6*X(I)).NE.INT(1E6*EP))THEN / M=X(I) / ELSE / END IF
        if x[i] > m and _int6(x[i]) != iep:
            m = x[i]
    ii = 0                                                    # II=0
    im = _int6(m)
    for i in range(1, idiv(n, 2) - 1 + 1):                    # DO 161 I=1,N/2-1
        xi = _int6(x[i])
        # L277-278  IF (INT(1E6*X(I)).EQ.INT(1E6*M).OR.INT(1E6*X(I)).EQ.ABS(INT(1E6*EP)))THEN
        if xi == im or xi == _iabs(iep):
            ii = ii + 1                                       # L279 II=II+1
            q[ii] = i                                         # L280-281 Q(II)=I / END IF
    p = ii                                                    # P=II
    prog.write(1, p)                                          # WRITE(1,*)P
    prog.write(1, *[int(q[i]) for i in range(1, p + 1)])      # WRITE(1,*)(Q(I),I=1,P)
    return m, p


def minm(prog: FortranProgram, x: np.ndarray, n: int, q: np.ndarray, ep) -> tuple:
    """The smallest joint rotation M not (to 1e-6) at EP, and the P joints Q(1..P) at M, at EP
    or at -EP; writes P and the list to unit 1.  Returns (M, P)."""
    m = real(100)                                             # M=100
    iep = _int6(ep)
    for i in range(1, idiv(n, 2) - 1 + 1):                    # DO 160 I=1,N/2-1
        # L295-298  IF (X(I).LT.M.AND.INT(1E6*X(I)).NE.INT(1E6*EP))THEN / M=X(I) / ELSE / END IF
        if x[i] < m and _int6(x[i]) != iep:
            m = x[i]
    ii = 0                                                    # II=0
    im = _int6(m)
    imep = ifix(-(E6 * ep))                                   # INT(-1E6*EP)
    for i in range(1, idiv(n, 2) - 1 + 1):                    # DO 161 I=1,N/2-1
        xi = _int6(x[i])
        # L302-304  IF (INT(1E6*X(I)).EQ.INT(1E6*M).OR.INT(1E6*X(I)).EQ.INT(1E6*EP)
        #           .OR.INT(1E6*X(I)).EQ.INT(-1E6*EP))THEN   (QUIRK 16: +EP and -EP)
        if xi == im or xi == iep or xi == imep:
            ii = ii + 1                                       # L305 II=II+1
            q[ii] = i                                         # L306-307 Q(II)=I / END IF
    p = ii                                                    # P=II
    prog.write(1, p)                                          # WRITE(1,*)P
    prog.write(1, *[int(q[i]) for i in range(1, p + 1)])      # WRITE(1,*)(Q(I),I=1,P)
    return m, p


# ------------------------------------------------------------------------------------------
# SUBROUTINE WR1(...)  L315-324   and   SUBROUTINE WR2(A,F,X,DIS,TE,DIS1,DIS2,DTE,N)  L326-348

def wr1(prog: FortranProgram, ep, aa, bb, alpha, beta, gama, psi, alpha1, beta1, gama1,
        psi1) -> None:
    """Write the parameters to unit 1 (list-directed)."""
    # L317 WRITE(1,*)'*****EP,AA,BB*****'
    prog.write(1, "*****EP,AA,BB*****")
    # L318 WRITE(1,*)EP,AA,BB
    prog.write(1, ep, aa, bb)
    # L319 WRITE(1,*)'*****ALPHA,BETA,GAMA,PSI*****'
    prog.write(1, "*****ALPHA,BETA,GAMA,PSI*****")
    # L320 WRITE(1,*)ALPHA,BETA,GAMA,PSI
    prog.write(1, alpha, beta, gama, psi)
    # L321 WRITE(1,*)'*****ALPHA1,BETA1,GAMA1,PSI1*****'
    prog.write(1, "*****ALPHA1,BETA1,GAMA1,PSI1*****")
    # L322 WRITE(1,*)ALPHA1,BETA1,GAMA1,PSI1
    prog.write(1, alpha1, beta1, gama1, psi1)


# 5     FORMAT(5(X,E12.5))   (never used: QUIRK 17)
FMT6 = "(1(X,E12.5))"   # 6     FORMAT(1(X,E12.5))
FMT7 = "(2(X,E12.5))"   # 7     FORMAT(2(X,E12.5))


def wr2(prog: FortranProgram, a, f, x, dis, te, dis1, dis2, dte, n: int) -> None:
    """Write the results to unit 1 (the matrix write is a comment in the listing: QUIRK 2)."""
    h = idiv(n, 2)
    # L329 WRITE(1,*)'*****A(I,J)*****'
    prog.write(1, "*****A(I,J)*****")
    # C WRITE(1,*)((A(I,J),J=1,N),I=1,N)   (a comment in the listing: QUIRK 2)
    # L331 WRITE(1,*)'*****F(I)*****'
    prog.write(1, "*****F(I)*****")
    # L332 WRITE(1,6)(F(I),I=1,N)
    prog.write_fmt(1, FMT6, [f[i] for i in range(1, n + 1)])
    # L333 WRITE(1,*)'*****X(I)*****'
    prog.write(1, "*****X(I)*****")
    # L334 WRITE(1,6)(X(I),I=1,N)
    prog.write_fmt(1, FMT6, [x[i] for i in range(1, n + 1)])
    # L335 WRITE(1,*)'*****DIS(I),TE(I)*****'
    prog.write(1, "*****DIS(I),TE(I)*****")
    # L336 WRITE(1,7)(DIS(I),TE(I),I=1,N/2,1)
    prog.write_fmt(1, FMT7, [v for i in range(1, h + 1) for v in (dis[i], te[i])])
    # L337 WRITE(1,*)'*****DIS1(I),DIS2(I)*****'
    prog.write(1, "*****DIS1(I),DIS2(I)*****")
    # L338 WRITE(1,7)(DIS1(I),DIS2(I),I=1,N/2,1)
    prog.write_fmt(1, FMT7, [v for i in range(1, h + 1) for v in (dis1[i], dis2[i])])
    # L339 WRITE(1,*)'*****DIS(I)*****'
    prog.write(1, "*****DIS(I)*****")
    # L340 WRITE(1,6)DIS1(1)
    prog.write_fmt(1, FMT6, [dis1[1]])
    # L341 WRITE(1,6)(DIS2(I),I=1,N/2,1)
    prog.write_fmt(1, FMT6, [dis2[i] for i in range(1, h + 1)])
    # L342 WRITE(1,*)'*****DTE(I)*****'
    prog.write(1, "*****DTE(I)*****")
    # L343 WRITE(1,6)(DTE(I),I=1,N/2-1,1)
    prog.write_fmt(1, FMT6, [dte[i] for i in range(1, h - 1 + 1)])


# ------------------------------------------------------------------------------------------
# the main program   L5-184

def program(prog: FortranProgram, name: str = "RIGID1", locks: list | None = None) -> None:
    """The main program of RIGID1 (L5-184), run on the units of ``prog``; ``name`` only names
    the program in the NonTermination message (RIGID2 runs the same statements).  If ``locks``
    is a list, each lock cycle (label 77) appends ``(F3(9), (Q(1), ..., Q(P)))`` to it: the load
    and the joints it locks; this changes nothing in the run (tests count lock cases with it)."""
    with np.errstate(all="ignore"):       # gfortran does not trap: Inf and NaN flow on
        _program(prog, name, locks)


def _vec() -> np.ndarray:
    return np.zeros(NMAX + 1, dtype=np.float32)


def _mat() -> np.ndarray:
    return np.zeros((NMAX + 1, NMAX + 1), dtype=np.float32)


def _program(prog: FortranProgram, name: str, locks: list | None) -> None:
    # L5-12: the declarations.  QUIRK 5: the arrays start as zeros (fresh stack pages in the original); the program
    # reads F, U, U1, DF, F2, F3 at indices it never set and relies on that.
    # QUIRK 14: every REAL is REAL(4), so every array and scalar here is float32 (float64 would
    # change fort.1 and, near EP, which joints lock).
    a, rig, e, e1, k, k1 = _mat(), _mat(), _mat(), _mat(), _mat(), _mat()
    f, x, f1, u2, v, u, f2, u1, f3, df, ft = (_vec() for _ in range(11))
    dis = np.zeros(26, dtype=np.float32)
    te, dte, dis1, dis2 = (np.zeros(26, dtype=np.float32) for _ in range(4))
    q = np.zeros(NMAX + 1, dtype=np.int64)   # Q(25) in the main program, Q(50) in MAXS/MINM
    m = ZERO
    p = 0

    prog.print("INPUT FILE NAME")                                 # L14
    # L15-16 READ(*,8) FILNAM / 8 FORMAT(A8)  (QUIRK 10)
    filnam = prog.read_a("*", 8, line=15)
    prog.open(10, filnam, line=17)                                # L17 OPEN(UNIT=10,...)
    l = prog.read_real(10, old=ZERO, line=18)                     # L18-27 READ(10,*) ...
    b = prog.read_real(10, old=ZERO, line=19)
    d = prog.read_real(10, old=ZERO, line=20)
    t = prog.read_real(10, old=ZERO, line=21)
    d1 = prog.read_real(10, old=ZERO, line=22)
    d2 = prog.read_real(10, old=ZERO, line=23)
    l1 = prog.read_real(10, old=ZERO, line=24)
    h = prog.read_real(10, old=ZERO, line=25)
    g = prog.read_real(10, old=ZERO, line=26)                     # QUIRK 12: G is never used
    ro = prog.read_real(10, old=ZERO, line=27)
    del g
    prog.print("ENTER NO. OF PON. NP=")                           # L28
    np_ = prog.read_integer("*", old=0, line=29)                  # L29 READ(*,*) NP
    ep = TWO * (d1 - d2) / h                                      # L30 EP=2*(D1-D2)/H
    aa = ro * l * b                                               # L31 AA=RO*L*B
    bb = ro * l * b * t * ((t / TWO) + (l * l) / (real(12) * t) - (d / TWO))   # L32
    alpha = ZERO                                                  # L33-40
    beta = -((l + l1) / TWO)
    gama = ONE
    psi = -((l + l1) / TWO)
    alpha1 = ep
    beta1 = ZERO
    gama1 = ONE
    psi1 = ZERO
    n = 2 * np_                                                   # L41 N=2*NP
    prog.print("INPUT FILE NAME FOR V(I)")                        # L42
    filnam = prog.read_a("*", 8, line=43)                         # L43
    prog.open(11, filnam, line=44)                                # L44
    for i in range(1, n + 1):                                     # DO 70 I=1,N
        value = prog.read_real(11, old=ZERO, line=46)             # 70 READ(11,*)V(I)
        _check("V", i)                                            # QUIRK 8: NP > 25
        v[i] = value
    # C 76  V(I)=V(I)*G   (a comment: the loads are not multiplied by G, nor AA, BB; QUIRK 12)
    if n >= 1:
        a[1:n + 1, 1:n + 1] = ZERO                                # DO 80 ... 80 A(I,J)=0
    for i in range(1, n - 1 + 1, 2):                              # DO 90 I=1,N-1,2
        a[i, i] = aa                                              #   A(I,I)=AA
        a[i + 1, i + 1] = bb                                      #   A(I+1,I+1)=BB
    if n >= 1:
        e[1:n + 1, 1:n + 1] = a[1:n + 1, 1:n + 1]                 # DO 192 ... E(I,J)=A(I,J)
        k[1:n + 1, 1:n + 1] = a[1:n + 1, 1:n + 1]                 # DO 193 ... K(I,J)=A(I,J)
    # C     DO 91 III=1,N
    iii = 9                                                       # L67 III=9  (QUIRK 3)
    if v[iii] != 0:                                               # IF (V(III).NE.0)THEN
        u[iii] = (v[iii] / abs(v[iii])) * ONE                     #   U(III)=(V(III)/ABS(V(III)))*1
        f[iii] = u[iii]                                           #   F(III)=U(III) / END IF
    u1[iii] = u[iii]                                              # L72-75
    df[iii] = f[iii] * ONE
    f2[iii] = f[iii]
    f3[iii] = f[iii]
    prog.write(1, u1[iii])                                        # L76 WRITE(1,*)U1(III)

    # L78-84:  II=1 / 15 CALL COND(E,U1,ALPHA,BETA,GAMA,PSI,II,N) / II=II+2 / IF(II.LE.N-3) GO TO 15
    ii = 1
    while True:
        cond(e, u1, alpha, beta, gama, psi, ii, n)
        ii = ii + 2
        if not ii <= n - 3:
            break
    gauss(e, u1, x, n, rig, u2)                                   # L85
    if n >= 1:
        e1[1:n + 1, 1:n + 1] = rig[1:n + 1, 1:n + 1]              # DO 102 E1(I,J)=RIG(I,J)
        u1[1:n + 1] = u2[1:n + 1]                                 # DO 107 U1(I)=U2(I)
    def_(x, l, l1, n, dis, te, dis1, dis2, dte)                   # L91

    c3 = real(imod(iii, 2))                                       # L94 C3=MOD(III,2)
    prog.write(1, c3)                                             # L95
    prog.write(1, ep)                                             # L96
    if c3 == ONE:                                                 # L97-103
        d3 = idiv(iii - 1, 2)
        d4 = idiv(iii + 1, 2)
    else:
        d3 = idiv(iii - 2, 2)
        d4 = idiv(iii, 2)
    c1 = ep / dte[d3]                                             # L104 C1=EP/DTE(D3)
    c2 = ep / dte[d4]                                             # L105 C2=EP/DTE(D4)  (QUIRK 4)
    if abs(c1) > abs(c2):                                         # L106-110
        c = c1
    else:
        c = c2
    prog.write(1, c1, c2, c)                                      # L111

    s = 0                                                         # L113 S=0
    seen: set[tuple[int, ...]] = set()
    while True:
        # L114-120  44 II=1 / 25 CALL COND(K,F,ALPHA,BETA,GAMA,PSI,II,N) / II=II+2 /
        #           IF(II.LE.N-3)THEN / GO TO 25 / ELSE / END IF
        ii = 1
        while True:
            cond(k, f, alpha, beta, gama, psi, ii, n)
            ii = ii + 2
            if not ii <= n - 3:
                break
        gauss(k, f, x, n, rig, f1)                                # L121
        if n >= 1:
            k[1:n + 1, 1:n + 1] = rig[1:n + 1, 1:n + 1]           # DO 101 K(I,J)=RIG(I,J)
            f[1:n + 1] = f1[1:n + 1]                              # DO 106 F(I)=F1(I)
        def_(x, l, l1, n, dis, te, dis1, dis2, dte)               # L127
        seen.clear()
        while True:
            # 88    IF (C.GT.0)THEN
            if c > 0:
                alpha1 = -ep                                      #   ALPHA1=-EP
                m, p = maxs(prog, dte, n, q, ep)                  #   CALL MAXS(DTE,N,M,P,Q,EP)
            else:                                                 # ELSE
                alpha1 = ep                                       #   ALPHA1=EP
                m, p = minm(prog, dte, n, q, ep)                  #   CALL MINM(DTE,N,M,P,Q,EP)
                # END IF
            if not m >= ep:                                       # IF (M.GE.EP)THEN ... (QUIRK 1)
                break                                             #   ELSE GO TO 67 / END IF
            prog.write(1, f3[iii])                                # L138 WRITE(1,*)F3(III)
            # L139 GO TO 77  (label 77 follows)
            lock = tuple(int(q[i]) for i in range(1, p + 1))
            if lock in seen:
                # QUIRK 13: the same joints are locked again on the same system: the same
                # solution follows, so labels 88-77 would repeat forever.
                raise NonTermination(
                    f"{name} would not terminate: at load F(9) = {float(f3[iii]):g} the joints "
                    f"{list(lock)} are locked a second time on the same system, so the lock loop "
                    "(labels 88 and 77) repeats the same cycle forever")
            seen.add(lock)
            if locks is not None:
                locks.append((float(f3[iii]), lock))
            # 77    DO 693 ... K1(I,J)=K(I,J) / DO 113 ... FT(I)=F(I)
            if n >= 1:
                k1[1:n + 1, 1:n + 1] = k[1:n + 1, 1:n + 1]
                ft[1:n + 1] = f[1:n + 1]
            for i in range(1, p + 1):                             # DO 97 I=1,P
                r = 2 * int(q[i])                                 #   R=2*Q(I)
                cond(k1, ft, alpha1, beta1, gama1, psi1, r, n)    #   CALL COND(K1,FT,...,R,N)
            gauss(k1, ft, x, n, rig, f1)                          # L152
            if n >= 1:
                k1[1:n + 1, 1:n + 1] = rig[1:n + 1, 1:n + 1]      # DO 401 K1(I,J)=RIG(I,J)
                ft[1:n + 1] = f1[1:n + 1]                         # DO 406 FT(I)=F1(I)
            def_(x, l, l1, n, dis, te, dis1, dis2, dte)           # L158
            # GO TO 88
        # 67    IF (ABS(F3(III)).GE.ABS(V(III)))THEN WRITE(1,*)F3(III) / GO TO 66
        if abs(f3[iii]) >= abs(v[iii]):
            prog.write(1, f3[iii])
            break
        # ELSE / END IF / GO TO 87   (label 87 follows, after the port's own check)
        if np.isnan(f3[iii]) or np.isnan(v[iii]) or abs(v[iii]) > LOAD_REACHABLE:
            # QUIRK 9: the test above can never become true
            raise NonTermination(
                f"{name} would not terminate: the load step |F3(9)| = {float(abs(f3[iii])):g} can "
                f"never reach |V(9)| = {float(abs(v[iii])):g} (NaN, or beyond what 1+REAL(S) "
                "reaches before the INTEGER S wraps), so the load loop (labels 87, 44) never ends")
        # 87    DO 593 ... K(I,J)=A(I,J) / DO 13 I=1,N / 13 F(I)=0   (QUIRK 15: locks start afresh)
        if n >= 1:
            k[1:n + 1, 1:n + 1] = a[1:n + 1, 1:n + 1]
            f[1:n + 1] = ZERO
        f[iii] = f2[iii] + real(s) * df[iii]                      # F(III)=F2(III)+S*DF(III)
        f3[iii] = f[iii]                                          # F3(III)=F(III)
        s = s + 1                                                 # S=S+1
        prog.write(1, f[iii])                                     # WRITE(1,*)F(III)
        # GO TO 44

    # 66    CLOSE (UNIT=10) / CLOSE (UNIT=11)
    prog.close(10)
    prog.close(11)
    wr1(prog, ep, aa, bb, alpha, beta, gama, psi, alpha1, beta1, gama1, psi1)   # L181
    # QUIRK 2: K and F are the hinged system of the last load step; X ... DTE its last solve
    wr2(prog, k, f, x, dis, te, dis1, dis2, dte, n)               # L182
    prog.write(1, "*****END*****")                                # L183


# ------------------------------------------------------------------------------------------
# entry points

def run(stdin: str, inputs: dict[str, str | bytes], body=program, locks: list | None = None) -> str:
    """Run the port in a fresh temporary folder holding ``inputs`` (name -> text or bytes),
    answering ``stdin`` as the console dialogue; return the text of the fort.1 it wrote.

    Raises ``FortranError`` where the original stops with a gfortran run-time error,
    ``NonTermination`` where it would loop forever, :class:`OutsideArrays` where it would index
    outside its arrays.  ``locks``: see :func:`program`."""
    import io
    with tempfile.TemporaryDirectory(prefix="port-rigid-") as tmp:
        folder = Path(tmp)
        for name, content in inputs.items():
            data = content.encode("latin-1") if isinstance(content, str) else content
            (folder / name).write_bytes(data)
        prog = FortranProgram(stdin=stdin, stdout=io.StringIO(), folder=folder, source=SOURCE)
        with prog:
            if locks is None:
                body(prog)
            else:
                body(prog, locks=locks)
        return (folder / "fort.1").read_bytes().decode("latin-1")


def main(body=program, source: str = SOURCE) -> int:
    """``python -m legacy.rigid1``: the console dialogue, input files and ./fort.1 as the
    original's.  Exit status 2 with gfortran's message on a run-time error, 3 when the original
    would loop forever or index outside its arrays."""
    try:
        return FortranProgram.main(body, source=source)
    except (NonTermination, OutsideArrays) as err:
        sys.stderr.write(f"{type(err).__name__}: {err}\n")
        return 3


if __name__ == "__main__":
    sys.exit(main())
