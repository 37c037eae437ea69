C     PROBE_IN: input probe for tests/test_fortran_runtime.py.
C     Reads N from stdin, then N times READ(10,*) X (one REAL) from file
C     REALS and READ(11,*) K (one INTEGER) from file INTS, each after
C     setting X=-7. and K=-7 (so a null value or slash shows as unchanged);
C     writes the bit pattern of X and K to unit 1.
      INTEGER N, I, IX, K
      REAL X
      EQUIVALENCE (X, IX)
      READ(*,*) N
      OPEN(UNIT=10,FILE='REALS',STATUS='OLD')
      OPEN(UNIT=11,FILE='INTS',STATUS='OLD')
      DO 10 I=1,N
      X=-7.
      K=-7
      READ(10,*) X
      READ(11,*) K
      WRITE(1,*) IX, K
10    CONTINUE
      END
