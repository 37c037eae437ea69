C     PROBE_OUT: output probe for tests/test_fortran_runtime.py.
C     Reads from file VALUES: N, then N float32 bit patterns (as INTEGER),
C     then M, then M integers; writes list-directed and formatted records
C     to unit 1 (fort.1), with the FORMATs of the thesis programs
C     (appendices A-E) and a few others.
      INTEGER N, M, I, K, IX(5000), J(5000)
      REAL X(5000)
      EQUIVALENCE (X, IX)
      OPEN(UNIT=10,FILE='VALUES',STATUS='OLD')
      READ(10,*) N
      DO 10 I=1,N
10    READ(10,*) IX(I)
      READ(10,*) M
      DO 11 I=1,M
11    READ(10,*) J(I)
      DO 20 I=1,N
      WRITE(1,*) X(I)
      WRITE(1,6) X(I)
      WRITE(1,*) 'V', X(I), I, 'A', 'B', -X(I)
      WRITE(1,9) X(I), X(I), X(I), X(I)
20    CONTINUE
      WRITE(1,*) (X(I),I=1,N)
      DO 30 K=0,MIN(N,12)
      WRITE(1,5) (X(I),I=1,K)
      WRITE(1,6) (X(I),I=1,K)
      WRITE(1,7) (X(I),I=1,K)
      WRITE(1,4) (X(I),I=1,K)
30    CONTINUE
      DO 40 I=1,M
      WRITE(1,*) J(I)
      WRITE(1,8) J(I), J(I), J(I)
40    CONTINUE
      WRITE(1,*) (J(I),I=1,M)
      PRINT*, (X(I),I=1,N)
      PRINT*, 'DONE', M
4     FORMAT(1(X,E12.5))
5     FORMAT(5(X,E12.5))
6     FORMAT(X,E12.5)
7     FORMAT(2(X,E12.5))
8     FORMAT(I12,1X,I5,' I=',I3.2)
9     FORMAT(E10.3,'|',E15.7,'|',F12.4,'|',F8.2)
      END
