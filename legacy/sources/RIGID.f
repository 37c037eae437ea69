C  DATE: 6.6.1995 (RIGID)
C  THIS PROGRAM CALCULATE THE DISPLACEMENT AND ROTATIONS OF N
C  PONTTIONS IN RIGID- CONNECTION.
      INTEGER I,J,N,P,NP,R,II,Q(50)
      REAL A(50,50),F(50),X(50),DIS(50),TE(50),DTE(50),RIG(50,50),
     ! L,B,D,L1,T,D1,D2,H,EP,G,RO,M,ALPHA,BETA,GAMA,PSI,F1(50),
     ! ALPHA1,BETA1,GAMA1,DIS1(25),DIS2(25),DTE1(25)
      CHARACTER*8 FILNAM
      PRINT*, 'INPUT FILE NAME'
      READ(*,8) FILNAM
8     FORMAT(A8)
      OPEN(UNIT=10,FILE=FILNAM,STATUS='OLD')
      READ(10,*) L
      READ(10,*) B
      READ(10,*) D
      READ(10,*) T
      READ(10,*) D1
      READ(10,*) D2
      READ(10,*) L1
      READ(10,*) H
      READ(10,*) G
      READ(10,*) RO
      PRINT*, 'ENTER NO. OF PON. NP='
      READ(*,*) NP
      EP=2*2*(D1-D2)/H
      AA=RO*G*L*B
      BB=RO*G*L*B*T*((T/2)+(L**2)/(12*T)-(D/2))
      ALPHA=0
      BETA=-(L+L1)/2
      GAMA=1
      PSI=-(L+L1)/2
      ALPHA1=0
      BETA1=0
      GAMA1=1
      PSI1=0
      N=2*NP
      PRINT*, 'INPUT FILE NAME FOR F(I)'
      READ(*,8) FILNAM
      OPEN(UNIT=11,FILE=FILNAM,STATUS='OLD')
      DO 70 I=1,N
70    READ(11,*)F(I)
C      DO 75 I=1,N
C      PRINT*, 'ENTER VALUE F(I)'
C 75  READ*,F(I)
      DO 76 I=1,N
76    F(I)=F(I)*G
      DO 80 I=1,N
      DO 80 J=1,N
80    A(I,J)=0
      DO 90 I=1,N-1,2
      A(I,I)=AA
      A(I+1,I+1)=BB
90    CONTINUE
      I=1
25    CALL COND(A,F,ALPHA,BETA,GAMA,PSI,I,N)
      I=I+2
      IF(I.LE.N-3)THEN
      GO TO 25
      ELSE
      END IF
      I=2
26    CALL COND(A,F,ALPHA1,BETA1,GAMA1,PSI1,I,N)
      I=I+2
      IF(I.LE.N-2)THEN
      GO TO 26
      ELSE
      END IF
      CALL GAUSS(A,F,X,N,RIG,F1)
      DO 100 I=1,N
      DO 100 J=1,N
100   A(I,J)=RIG(I,J)
      DO 105 I=1,N
105   F(I)=F1(I)
      CALL WR1(EP,AA,BB,ALPHA,BETA,GAMA,PSI,ALPHA1,BETA1,GAMA1,PSI1,N)
35    CALL DEF(X,L,L1,N,DIS,TE,DIS1,DIS2,DTE)
      CLOSE (UNIT=10)
      CLOSE (UNIT=11)
      CALL WR2(A,F,X,DIS,TE,DIS1,DIS2,DTE,N)
      WRITE(1,*)'*****END*****'
      END
      SUBROUTINE COND(A,F,ALPHA,BETA,GAMA,PSI,I,N)
      DIMENSION A(50,50),F(50)
      A(I+1,I+1)=BETA*A(I,I+1)+BETA*A(I+1,I)+A(I+1,I+1)
      A(I+1,I+2)=BETA*A(I,I+2)+GAMA*A(I+1,I)+A(I+1,I+2)
      A(I+1,I+3)=BETA*A(I,I+3)+PSI*A(I+1,I)+A(I+1,I+3)
      A(I+2,I+1)=GAMA*A(I,I+1)+BETA*A(I+2,I)+A(I+2,I+1)
      A(I+2,I+2)=GAMA*A(I,I+2)+GAMA*A(I+2,I)+A(I+2,I+2)
      A(I+2,I+3)=GAMA*A(I,I+3)+PSI*A(I+2,I)+A(I+2,I+3)
      A(I+3,I+1)=PSI*A(I,I+1)+BETA*A(I+3,I)+A(I+3,I+1)
      A(I+3,I+2)=PSI*A(I,I+2)+GAMA*A(I+3,I)+A(I+3,I+2)
      A(I+3,I+3)=PSI*A(I,I+3)+PSI*A(I+3,I)+A(I+3,I+3)
      DO 40 S=1,I-1,1
      A(I+1,S)=BETA*A(I,S)+A(I+1,S)
      A(I+2,S)=GAMA*A(I,S)+A(I+2,S)
      A(I+3,S)=PSI*A(I,S)+A(I+3,S)
      A(I,S)=0
      A(S,I+1)=A(I+1,S)
      A(S,I+2)=A(I+2,S)
      A(S,I+3)=A(I+3,S)
      A(S,I)=A(I,S)
40    CONTINUE
      DO 41 S=I+4,N,1
      A(I+1,S)=BETA*A(I,S)+A(I+1,S)
      A(I+2,S)=GAMA*A(I,S)+A(I+2,S)
      A(I+3,S)=PSI*A(I,S)+A(I+3,S)
      A(I,S)=0
      A(S,I+1)=A(I+1,S)
      A(S,I+2)=A(I+2,S)
      A(S,I+3)=A(I+3,S)
      A(S,I)=A(I,S)
41    CONTINUE
      A(I,I+1)=BETA*A(I,I)
      A(I,I+2)=GAMA*A(I,I)
      A(I,I+3)=PSI*A(I,I)
      A(I+1,I)=BETA*A(I,I)
      A(I+2,I)=GAMA*A(I,I)
      A(I+3,I)=PSI*A(I,I)
      DO 42 J=I+1,I+3
42    F(I)=F(I)-ALPHA*A(J,I)
      F(I+1)=BETA*F(I)+F(I+1)+ALPHA*BETA*A(I,I)
      F(I+2)=GAMA*F(I)+F(I+2)+ALPHA*GAMA*A(I,I)
      F(I+3)=PSI*F(I)+F(I+3)+ALPHA*PSI*A(I,I)
      F(I)=-ALPHA*A(I,I)
      A(I,I)=-A(I,I)
      RETURN
      END
*****
      SUBROUTINE GAUSS(A,Y,X,N,RIG,F1)
      DIMENSION A(50,50),Y(50),X(50),RIG(50,50),F1(50)
      DO 50 I=1,N
      DO 50 J=1,N
50    RIG(I,J)=A(I,J)
      DO 51 I=1,N
51    F1(I)=Y(I)
      DO 52 K=1,N-1
      DO 53 I=K+1,N
      Z=A(I,K)/A(K,K)
      DO 54 J=K,N
54    A(I,J)=A(I,J)-A(K,J)*Z
53    Y(I)=Y(I)-Y(K)*Z
52    CONTINUE
      X(N)=Y(N)/A(N,N)
      DO 55 K=N-1,1,-1
      SUM=Y(K)
      DO 56 J=K+1,N
56    SUM=SUM-X(J)*A(K,J)
55    X(K)=SUM/A(K,K)
      RETURN
      END
*****
      SUBROUTINE DEF(X,Y,Z,N,DIS,TE,DIS1,DIS2,DTE)
      DIMENSION X(50),DIS(25),TE(25),DIS1(25),DIS2(25),DTE(25)
      DO 140 I=1,N/2
      DIS(I)=X(2*I-1)
      TE(I)=X(2*I)
140   CONTINUE
      DO 150 I=1,N/2
      DIS1(I)=DIS(I)-((Y+Z)/2)*TE(I)
      DIS2(I)=DIS(I)+((Y+Z)/2)*TE(I)
150   CONTINUE
      DO 155 I=1,N/2-1
      DTE(I)=TE(I+1)-TE(I)
155   CONTINUE
      RETURN
      END
*****
      SUBROUTINE MAX(X,N,M,P,Q)
      DIMENSION X(50),DTE1(25),Q(50)
      INTEGER P,Q
      REAL M
      M=-100
      DO 160 I=1,N/2-1
7     DTE1(I)=ABS(X(I))
      IF (DTE1(I).GT.M) THEN
      M=DTE1(I)
      ELSE
      END IF
160   CONTINUE
      II=0
      DO 161 I=1,N/2-1
      IF (INT(100000*ABS(X(I))).EQ.INT(100000*M)) THEN
      II=II+1
      Q(II)=I
      END IF
161   CONTINUE
      P=II
      WRITE(1,*)P
      WRITE(1,*)(Q(I),I=1,P)
      RETURN
      END
      SUBROUTINE WR1(EP,AA,BB,ALPHA,BETA,GAMA,PSI,ALPHA1,BETA1,
     ! GAMA1,PSI1,N)
      WRITE(1,*)'*****EP,AA,BB*****'
      WRITE(1,*)EP,AA,BB
      WRITE(1,*)'*****ALPHA,BETA,GAMA,PSI*****'
      WRITE(1,*)ALPHA,BETA,GAMA,PSI
      WRITE(1,*)'*****ALPHA1,BETA1,GAMA1,PSI1*****'
      WRITE(1,*)ALPHA1,BETA1,GAMA1,PSI1
      RETURN
      END
      SUBROUTINE WR2(A,F,X,DIS,TE,DIS1,DIS2,DTE,N)
      DIMENSION A(50,50),F(50),X(50),DIS(25),TE(25),DIS1(25),
     ! DIS2(25),DTE(25)
      WRITE(1,*)'*****A(I,J)*****'
      WRITE(1,*)((A(I,J),J=1,N),I=1,N)
      WRITE(1,*)'*****F(I)*****'
      WRITE(1,6)(F(I),I=1,N)
      WRITE(1,*)'*****X(I)*****'
      WRITE(1,6)(X(I),I=1,N)
      WRITE(1,*)'*****DIS(I),TE(I)*****'
      WRITE(1,7)(DIS(I),TE(I),I=1,N/2,1)
      WRITE(1,*)'*****DIS1(I),DIS2(I)*****'
      WRITE(1,7)(DIS1(I),DIS2(I),I=1,N/2,1)
      WRITE(1,*)'*****DTE(I)*****'
      WRITE(1,6)(DTE(I),I=1,N/2-1,1)
5     FORMAT(5(X,E12.5))
6     FORMAT(X,E12.5)
7     FORMAT(2(X,E12.5))
      RETURN
      END
