C     DIALOGUE: the input/output dialogue of HINGE (thesis appendix A,
C     text lines 2298-2330 and 2395-2525) without its arithmetic, for
C     tests/test_fortran_runtime.py.
      INTEGER NP, N, I
      REAL L, B, F(50)
      CHARACTER*8 FILNAM
      PRINT*, 'INPUT FILE NAME'
      READ(*,8) FILNAM
8     FORMAT(A8)
      OPEN(UNIT=10,FILE=FILNAM,STATUS='OLD')
      READ(10,*) L
      READ(10,*) B
      PRINT*, 'ENTER NO. OF PON. NP='
      READ(*,*) NP
      N=2*NP
      WRITE(1,*)'*****EP,AA,BB*****'
      WRITE(1,*) L, B, L*B
      WRITE(1,*) N
      PRINT*, 'INPUT FILE NAME FOR F(I)'
      READ(*,8) FILNAM
      OPEN(UNIT=11,FILE=FILNAM,STATUS='OLD')
      DO 70 I=1,N
70    READ(11,*) F(I)
      CLOSE (UNIT=10)
      CLOSE (UNIT=11)
      WRITE(1,*)'*****F(I)*****'
      WRITE(1,6)(F(I),I=1,N)
      WRITE(1,7)(F(I),F(I),I=1,N/2,1)
      WRITE(1,*)'*****END*****'
6     FORMAT(X,E12.5)
7     FORMAT(2(X,E12.5))
      END
