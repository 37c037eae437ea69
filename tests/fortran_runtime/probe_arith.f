C     PROBE_ARITH: arithmetic probe for tests/test_fortran_runtime.py.
C     Reads from file VALUES: N, then N float32 bit patterns (as INTEGER),
C     then M, then M pairs of integers; writes, as bit patterns, X**2, X**3,
C     X**5, X**(-2), X**(-1), then INT(X), INT(1E6*X), and for the pairs
C     I/J, MOD(I,J) and I*I*J (INTEGER(4) overflow wraps).
      INTEGER N, M, I, IX(5000), IY(7), K1, K2, IA, IB
      REAL X(5000), Y(7)
      EQUIVALENCE (X, IX), (Y, IY)
      OPEN(UNIT=10,FILE='VALUES',STATUS='OLD')
      READ(10,*) N
      DO 10 I=1,N
10    READ(10,*) IX(I)
      READ(10,*) M
      DO 20 I=1,N
      Y(1)=X(I)**2
      Y(2)=X(I)**3
      Y(3)=X(I)**5
      Y(4)=X(I)**(-2)
      Y(5)=X(I)**(-1)
      Y(6)=X(I)**4
      Y(7)=X(I)**7
      K1=INT(X(I))
      K2=1E6*X(I)
      WRITE(1,*) IY(1),IY(2),IY(3),IY(4),IY(5),IY(6),IY(7),K1,K2
20    CONTINUE
      DO 30 I=1,M
      READ(10,*) IA, IB
      WRITE(1,*) IA/IB, MOD(IA,IB), IA*IA*IB
30    CONTINUE
      END
