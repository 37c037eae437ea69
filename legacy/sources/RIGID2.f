C   DATE: 17.8.1995
C
C   THIS PROGRAM IS FOR HINGE-RIGID CONNECTION IN TWO DIRECTION.
C
      INTEGER I,J,N,P,NP,S,R,Q(25),III,II,D3,D4,H1,Q1(25)
      REAL A(50,50),F(50),X(50),DIS(25),TE(25),DTE(25),RIG(50,50),
     ! L,B,D,L1,T,D1,D2,H,EP,G,RO,M,ALPHA,BETA,GAMA,PSI,F1(50),
     ! U2(50),ALPHA1,BETA1,GAMA1,DIS1(25),DIS2(25),V(50),C,U(50),
     ! W(50),F2(50),C1,C2,C3,C4,W1(50),A1(50,50),U1(50),E(50,50),
     ! E1(50,50),C5,C6,U3(50),F3(50),A2(50,50),E2(50,50),A3(50,50),
     ! W2(50),O(50),O1(50),K(50,50),K1(50,50),DTE1(25),DTEF(25),
     ! DF(50),FT(50)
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
      EP=2*(D1-D2)/H
      AA=RO*L*B
      BB=RO*L*B*T*((T/2)+(L**2)/(12*T)-(D/2))
      ALPHA=0
      BETA=-((L+L1)/2)
      GAMA=1
      PSI=-((L+L1)/2)
      ALPHA1=EP
      BETA1=0
      GAMA1=1
      PSI1=0
      N=2*NP
      PRINT*, 'INPUT FILE NAME FOR V(I)'
      READ(*,8) FILNAM
      OPEN(UNIT=11,FILE=FILNAM,STATUS='OLD')
      DO 70 I=1,N
70    READ(11,*)V(I)
C DO 75 I=1,N
C PRINT*, 'ENTER VALUE V(I)'
C 75 READ*,V(I)
C DO 76 I=1,N
C 76 V(I)=V(I)*G
      DO 80 I=1,N
      DO 80 J=1,N
80    A(I,J)=0
      DO 90 I=1,N-1,2
      A(I,I)=AA
      A(I+1,I+1)=BB
90    CONTINUE
*****
      DO 192 I=1,N
      DO 192 J=1,N
192   E(I,J)=A(I,J)
      DO 193 I=1,N
      DO 193 J=1,N
193   K(I,J)=A(I,J)
C DO 91 III=1,N
      III=9
      IF (V(III).NE.0)THEN
      U(III)=(V(III)/ABS(V(III)))*1
      F(III)=U(III)
      END IF
      U1(III)=U(III)
      DF(III)=F(III)*1
      F2(III)=F(III)
      F3(III)=F(III)
      WRITE(1,*)U1(III)
*****
      II=1
15    CALL COND(E,U1,ALPHA,BETA,GAMA,PSI,II,N)
      II=II+2
      IF(II.LE.N-3)THEN
      GO TO 15
      ELSE
      END IF
      CALL GAUSS(E,U1,X,N,RIG,U2)
      DO 102 I=1,N
      DO 102 J=1,N
102   E1(I,J)=RIG(I,J)
      DO 107 I=1,N
107   U1(I)=U2(I)
      CALL DEF(X,L,L1,N,DIS,TE,DIS1,DIS2,DTE)
C   CALL WR2(E,U1,X,DIS,TE,DIS1,DIS2,DTE,N)
*****
      C3=MOD(III,2)
      WRITE(1,*)C3
      WRITE(1,*)EP
      IF (C3.EQ.1)THEN
      D3=(III-1)/2
      D4=(III+1)/2
      ELSE
      D3=(III-2)/2
      D4=(III)/2
      END IF
      C1=EP/DTE(D3)
      C2=EP/DTE(D4)
      IF (ABS(C1).GT.ABS(C2))THEN
      C=C1
      ELSE
      C=C2
      END IF
      WRITE(1,*)C1,C2,C
*****
      S=0
44    II=1
25    CALL COND(K,F,ALPHA,BETA,GAMA,PSI,II,N)
      II=II+2
      IF(II.LE.N-3)THEN
      GO TO 25
      ELSE
      END IF
      CALL GAUSS(K,F,X,N,RIG,F1)
      DO 101 I=1,N
      DO 101 J=1,N
101   K(I,J)=RIG(I,J)
      DO 106 I=1,N
106   F(I)=F1(I)
      CALL DEF(X,L,L1,N,DIS,TE,DIS1,DIS2,DTE)
C    CALL WR2(K,F,X,DIS,TE,DIS1,DIS2,DTE,N)
*****
88    IF (C.GT.0)THEN
      ALPHA1=-EP
      CALL MAXS(DTE,N,M,P,Q,EP)
      ELSE
      ALPHA1=EP
      CALL MINM(DTE,N,M,P,Q,EP)
      END IF
      IF (M.GE.EP)THEN
      WRITE(1,*)F3(III)
      GO TO 77
      ELSE
      GO TO 67
      END IF
77    DO 693 I=1,N
      DO 693 J=1,N
693   K1(I,J)=K(I,J)
      DO 113 I=1,N
113   FT(I)=F(I)
      DO 97 I=1,P
      R=2*Q(I)
      CALL COND(K1,FT,ALPHA1,BETA1,GAMA1,PSI1,R,N)
97    CONTINUE
      CALL GAUSS(K1,FT,X,N,RIG,F1)
      DO 401 I=1,N
      DO 401 J=1,N
401   K1(I,J)=RIG(I,J)
      DO 406 I=1,N
406   FT(I)=F1(I)
      CALL DEF(X,L,L1,N,DIS,TE,DIS1,DIS2,DTE)
C    CALL WR2(K1,FT,X,DIS,TE,DIS1,DIS2,DTE,N)
      GO TO 88
67    IF (ABS(F3(III)).GE.ABS(V(III)))THEN
      WRITE(1,*)F3(III)
      GO TO 66
      ELSE
      END IF
      GO TO 87
*****
87    DO 593 I=1,N
      DO 593 J=1,N
593   K(I,J)=A(I,J)
      DO 13 I=1,N
13    F(I)=0
      F(III)=F2(III)+S*DF(III)
      F3(III)=F(III)
      S=S+1
      WRITE(1,*)F(III)
      GO TO 44
*****
66    CLOSE (UNIT=10)
      CLOSE (UNIT=11)
      CALL WR1(EP,AA,BB,ALPHA,BETA,GAMA,PSI,ALPHA1,BETA1,GAMA1,PSI1)
      CALL WR2(K,F,X,DIS,TE,DIS1,DIS2,DTE,N)
      WRITE(1,*)'*****END*****'
      END
*****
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
40    CONTINUE
      DO 41 S=I+4,N,1
      A(I+1,S)=BETA*A(I,S)+A(I+1,S)
      A(I+2,S)=GAMA*A(I,S)+A(I+2,S)
      A(I+3,S)=PSI*A(I,S)+A(I+3,S)
      A(I,S)=0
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
      SUBROUTINE MAXS(X,N,M,P,Q,EP)
      DIMENSION X(50),Q(50)
      INTEGER P,Q
      REAL M,EP
      M=-100
      DO 160 I=1,N/2-1
      IF (X(I).GT.M.AND.INT(1E6*X(I)).NE.INT(1E6*EP))THEN
      M=X(I)
      ELSE
      END IF
160   CONTINUE
      II=0
      DO 161 I=1,N/2-1
      IF (INT(1E6*X(I)).EQ.INT(1E6*M)
     ! .OR.INT(1E6*X(I)).EQ.ABS(INT(1E6*EP)))THEN
      II=II+1
      Q(II)=I
      END IF
161   CONTINUE
      P=II
      WRITE(1,*)P
      WRITE(1,*)(Q(I),I=1,P)
      RETURN
      END
*****
      SUBROUTINE MINM(X,N,M,P,Q,EP)
      DIMENSION X(50),Q(50)
      INTEGER P,Q
      REAL M,EP
      M=100
      DO 160 I=1,N/2-1
      IF (X(I).LT.M.AND.INT(1E6*X(I)).NE.INT(1E6*EP))THEN
      M=X(I)
      ELSE
      END IF
160   CONTINUE
      II=0
      DO 161 I=1,N/2-1
      IF (INT(1E6*X(I)).EQ.INT(1E6*M)
     ! .OR.INT(1E6*X(I)).EQ.INT(1E6*EP)
     ! .OR.INT(1E6*X(I)).EQ.INT(-1E6*EP))THEN
      II=II+1
      Q(II)=I
      END IF
161   CONTINUE
      P=II
      WRITE(1,*)P
      WRITE(1,*)(Q(I),I=1,P)
      RETURN
      END
*****
      SUBROUTINE
     !WR1(EP,AA,BB,ALPHA,BETA,GAMA,PSI,ALPHA1,BETA1,GAMA1,PSI1)
      WRITE(1,*)'*****EP,AA,BB*****'
      WRITE(1,*)EP,AA,BB
      WRITE(1,*)'*****ALPHA,BETA,GAMA,PSI*****'
      WRITE(1,*)ALPHA,BETA,GAMA,PSI
      WRITE(1,*)'*****ALPHA1,BETA1,GAMA1,PSI1*****'
      WRITE(1,*)ALPHA1,BETA1,GAMA1,PSI1
      RETURN
      END
*****
      SUBROUTINE WR2(A,F,X,DIS,TE,DIS1,DIS2,DTE,N)
      DIMENSION A(50,50),F(50),X(50),DIS(25),TE(25),DIS1(25),
     ! DIS2(25),DTE(25)
      WRITE(1,*)'*****A(I,J)*****'
C  WRITE(1,*)((A(I,J),J=1,N),I=1,N)
      WRITE(1,*)'*****F(I)*****'
      WRITE(1,6)(F(I),I=1,N)
      WRITE(1,*)'*****X(I)*****'
      WRITE(1,6)(X(I),I=1,N)
      WRITE(1,*)'*****DIS(I),TE(I)*****'
      WRITE(1,7)(DIS(I),TE(I),I=1,N/2,1)
      WRITE(1,*)'*****DIS1(I),DIS2(I)*****'
      WRITE(1,7)(DIS1(I),DIS2(I),I=1,N/2,1)
      WRITE(1,*)'*****DIS(I)*****'
      WRITE(1,6)DIS1(1)
      WRITE(1,6)(DIS2(I),I=1,N/2,1)
      WRITE(1,*)'*****DTE(I)*****'
      WRITE(1,6)(DTE(I),I=1,N/2-1,1)
5     FORMAT(5(X,E12.5))
6     FORMAT(1(X,E12.5))
7     FORMAT(2(X,E12.5))
      RETURN
      END
