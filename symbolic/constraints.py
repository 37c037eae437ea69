"""The constraint-insertion algebra of chapter 3 (eqs 3.8-3.19), exactly, and what it builds.

A constraint ``x_i = alpha + beta x_j + gamma x_k + psi x_l`` (eq 3.8, j = i+1, k = i+2, l = i+3)
is inserted into ``K x = p`` (eq 3.9). Three versions are written here as functions of a sympy
matrix, so that they can be compared symbolically:

* :func:`eliminate` -- plain elimination of x_i: ``x = T x_c + alpha e_i``, ``T^T K T x_c =
  T^T (p - alpha K e_i)`` (the transformation of section 3.4.4, eqs 3.55-3.57);
* :func:`thesis_insert` -- the thesis's procedure: substitute (3.10-3.11), add beta, gamma, psi
  times row i to rows j, k, l (3.12-3.14), put the constraint times K_ii in row i (3.15) and
  complete column i (3.16-3.19). The result keeps x_i as an unknown, is symmetric but indefinite
  (-K_ii on the diagonal);
* :func:`fortran_cond` -- subroutine COND of HINGE, ELASTIC, RIGID, RIGID1, RIGID2 (appendices
  A-E, identical in all five), statement by statement.
"""
from __future__ import annotations

import sympy as sp


def _coeffs(i: int, beta, gamma, psi) -> dict[int, sp.Expr]:
    return {i + 1: beta, i + 2: gamma, i + 3: psi}


def eliminate(K: sp.Matrix, p: sp.Matrix, i: int, alpha, beta, gamma, psi
              ) -> tuple[sp.Matrix, sp.Matrix, sp.Matrix, sp.Matrix]:
    """Plain elimination of dof ``i`` (0-based). Returns (Kc, pc, T, t0): x = T x_c + t0."""
    n = K.shape[0]
    c = _coeffs(i, beta, gamma, psi)
    keep = [r for r in range(n) if r != i]
    T = sp.zeros(n, n - 1)
    for col, r in enumerate(keep):
        T[r, col] = 1
        if r in c:
            T[i, col] = c[r]
    t0 = sp.zeros(n, 1)
    t0[i] = alpha
    Kc = (T.T * K * T).applyfunc(sp.expand)
    pc = (T.T * (p - K * t0)).applyfunc(sp.expand)
    return Kc, pc, T, t0


def thesis_insert(K: sp.Matrix, p: sp.Matrix, i: int, alpha, beta, gamma, psi
                  ) -> tuple[sp.Matrix, sp.Matrix]:
    """The thesis's procedure, eqs 3.10-3.19, with q_r = p_r - alpha K_ri (eq 3.11)."""
    n = K.shape[0]
    c = _coeffs(i, beta, gamma, psi)
    idx = [r for r in c if r < n]
    q = sp.Matrix([p[r] - alpha * K[r, i] for r in range(n)])
    A = sp.zeros(n, n)
    b = sp.zeros(n, 1)
    # 3.10-3.11 in every row r != i: x_i replaced; column i vanishes
    for r in range(n):
        for s in range(n):
            if s == i:
                continue
            A[r, s] = K[r, s] + (c[s] * K[r, i] if s in c else 0)
        b[r] = q[r]
    # 3.12-3.14: row i (substituted) times beta/gamma/psi added to rows j, k, l
    for r in idx:
        for s in range(n):
            A[r, s] = A[r, s] + c[r] * A[i, s]
        b[r] = b[r] + c[r] * b[i]
    # 3.16-3.19: column i completed with c_r K_ii x_i, the same subtracted through the constraint
    for r in idx:
        A[r, i] = c[r] * K[i, i]
        for s in idx:
            A[r, s] = A[r, s] - c[r] * c[s] * K[i, i]
        b[r] = b[r] + alpha * c[r] * K[i, i]
    # 3.15: row i is the constraint times K_ii
    for s in range(n):
        A[i, s] = 0
    A[i, i] = -K[i, i]
    for s in idx:
        A[i, s] = c[s] * K[i, i]
    b[i] = -alpha * K[i, i]
    return A.applyfunc(sp.expand), b.applyfunc(sp.expand)


def fortran_cond(K: sp.Matrix, p: sp.Matrix, i: int, alpha, beta, gamma, psi,
                 symmetrize: bool = True) -> tuple[sp.Matrix, sp.Matrix]:
    """SUBROUTINE COND(A,F,ALPHA,BETA,GAMA,PSI,I,N) of appendices A-E, statement by statement.

    ``i`` is 0-based here (Fortran I = i + 1); the matrix must have at least i + 4 rows.
    ``symmetrize=True`` is COND of HINGE, ELASTIC and RIGID (loops 40/41 copy rows j, k, l into
    columns j, k, l and zero column i); RIGID1 and RIGID2 print COND without those four
    statements (``symmetrize=False``): their rows s keep x_i, which stays an unknown.
    """
    A = sp.Matrix(K)
    F = sp.Matrix(p)
    n = A.shape[0]
    I = i
    if I + 3 >= n:       # COND reads rows up to I+3: past N they are the zeros of A(50,50)
        A = A.row_join(sp.zeros(n, I + 4 - n)).col_join(sp.zeros(I + 4 - n, I + 4))
        F = F.col_join(sp.zeros(I + 4 - n, 1))
    # A(I+1,I+1)=BETA*A(I,I+1)+BETA*A(I+1,I)+A(I+1,I+1) ... (nine statements)
    A[I+1, I+1] = beta*A[I, I+1] + beta*A[I+1, I] + A[I+1, I+1]
    A[I+1, I+2] = beta*A[I, I+2] + gamma*A[I+1, I] + A[I+1, I+2]
    A[I+1, I+3] = beta*A[I, I+3] + psi*A[I+1, I] + A[I+1, I+3]
    A[I+2, I+1] = gamma*A[I, I+1] + beta*A[I+2, I] + A[I+2, I+1]
    A[I+2, I+2] = gamma*A[I, I+2] + gamma*A[I+2, I] + A[I+2, I+2]
    A[I+2, I+3] = gamma*A[I, I+3] + psi*A[I+2, I] + A[I+2, I+3]
    A[I+3, I+1] = psi*A[I, I+1] + beta*A[I+3, I] + A[I+3, I+1]
    A[I+3, I+2] = psi*A[I, I+2] + gamma*A[I+3, I] + A[I+3, I+2]
    A[I+3, I+3] = psi*A[I, I+3] + psi*A[I+3, I] + A[I+3, I+3]
    # DO 40 S=1,I-1 / DO 41 S=I+4,N
    for S in list(range(0, I)) + list(range(I + 4, n)):
        A[I+1, S] = beta*A[I, S] + A[I+1, S]
        A[I+2, S] = gamma*A[I, S] + A[I+2, S]
        A[I+3, S] = psi*A[I, S] + A[I+3, S]
        A[I, S] = 0
        if symmetrize:
            A[S, I+1] = A[I+1, S]
            A[S, I+2] = A[I+2, S]
            A[S, I+3] = A[I+3, S]
            A[S, I] = A[I, S]
    A[I, I+1] = beta*A[I, I]
    A[I, I+2] = gamma*A[I, I]
    A[I, I+3] = psi*A[I, I]
    A[I+1, I] = beta*A[I, I]
    A[I+2, I] = gamma*A[I, I]
    A[I+3, I] = psi*A[I, I]
    # DO 42 J=I+1,I+3 / 42 F(I)=F(I)-ALPHA*A(J,I)
    for J in range(I + 1, I + 4):
        F[I] = F[I] - alpha*A[J, I]
    F[I+1] = beta*F[I] + F[I+1] + alpha*beta*A[I, I]
    F[I+2] = gamma*F[I] + F[I+2] + alpha*gamma*A[I, I]
    F[I+3] = psi*F[I] + F[I+3] + alpha*psi*A[I, I]
    F[I] = -alpha*A[I, I]
    A[I, I] = -A[I, I]
    return A[:n, :n].applyfunc(sp.expand), F[:n, :].applyfunc(sp.expand)


def pontoon_matrix(npont: int, A=sp.Symbol("A"), B=sp.Symbol("B")) -> sp.Matrix:
    """Eq 3.6/3.7: diag(A, B, A, B, ...) for ``npont`` unconnected pontoons, dofs z_1, theta_1, ..."""
    return sp.diag(*([A, B] * npont))


def loads(npont: int) -> sp.Matrix:
    """The right-hand side (F_1, M_1, F_2, M_2, ...) of eq 3.7."""
    out = []
    for n in range(1, npont + 1):
        out += [sp.Symbol(f"F{n}"), sp.Symbol(f"M{n}")]
    return sp.Matrix(out)


ALPHA, BETA, GAMMA, PSI = sp.symbols("alpha beta gamma psi")
ALPHA1, BETA1, GAMMA1 = sp.symbols("alpha1 beta1 gamma1")


def modified_matrix(eq: str) -> tuple[sp.Matrix, sp.Matrix]:
    """The system the thesis procedure gives for eq '3.27', '3.28', '3.33' or '3.39' (rigid).

    3.27: two pontoons, hinge (z_1 eliminated); 3.28: 3.27 with a third, unconnected pontoon;
    3.33: 3.28 with the second hinge (z_2); 3.39: 3.27 with the rigid constraint
    theta_1 = alpha1 + beta1 z_2 + gamma1 theta_2 (psi = 0, eq 3.35); '3.39-3' (not printed):
    3.33 with both joints rigid, in the order RIGID inserts them (theta_1, then theta_2).
    """
    if eq == "3.27":
        return thesis_insert(pontoon_matrix(2), loads(2), 0, ALPHA, BETA, GAMMA, PSI)
    if eq == "3.28":
        A, b = modified_matrix("3.27")
        A = sp.diag(A, pontoon_matrix(1))
        b = b.col_join(sp.Matrix([sp.Symbol("F3"), sp.Symbol("M3")]))
        return A, b
    if eq == "3.33":
        A, b = modified_matrix("3.28")
        return thesis_insert(A, b, 2, ALPHA, BETA, GAMMA, PSI)
    if eq == "3.39":
        A, b = modified_matrix("3.27")
        return thesis_insert(A, b, 1, ALPHA1, BETA1, GAMMA1, 0)
    if eq == "3.39-3":      # not printed: three pontoons, both joints rigid (RIGID's order)
        A, b = modified_matrix("3.33")
        A, b = thesis_insert(A, b, 1, ALPHA1, BETA1, GAMMA1, 0)
        return thesis_insert(A, b, 3, ALPHA1, BETA1, GAMMA1, 0)
    raise ValueError(f"eq must be one of 3.27, 3.28, 3.33, 3.39, 3.39-3, got {eq!r}")


def equivalence_identity(n: int = 6, i: int = 1) -> bool:
    """Symbolic proof that the thesis procedure is plain elimination, for a generic symmetric K
    (n x n symbols), generic p, alpha, beta, gamma, psi.

    With x = T x_c + alpha e_i (every x that satisfies the constraint), the thesis system gives
    A x - b = S (K_c x_c - p_c), where S keeps the reduced rows in place and has a zero row i:
    on the constraint the thesis rows are the reduced rows, and row i (K_ii times the constraint)
    enforces the constraint itself. So both have the same solutions whenever K_ii != 0.
    """
    Kx = sp.Matrix(n, n, lambda r, c: sp.Symbol(f"k{min(r, c)}_{max(r, c)}"))
    pv = sp.Matrix(n, 1, lambda r, c: sp.Symbol(f"p{r}"))
    a, be, ga, ps = sp.symbols("alpha beta gamma psi")
    A, b = thesis_insert(Kx, pv, i, a, be, ga, ps)
    Kc, pc, T, t0 = eliminate(Kx, pv, i, a, be, ga, ps)
    S = sp.zeros(n, n - 1)
    keep = [r for r in range(n) if r != i]
    for col, r in enumerate(keep):
        S[r, col] = 1
    lhs_matrix = (A * T - S * Kc).applyfunc(sp.expand)
    lhs_const = (A * t0 - b + S * pc).applyfunc(sp.expand)
    row_i = (A[i, :] * T).applyfunc(sp.expand) == sp.zeros(1, n - 1) and \
        sp.expand((A[i, :] * t0)[0] - b[i]) == 0
    return lhs_matrix == sp.zeros(n, n - 1) and lhs_const == sp.zeros(n, 1) and row_i \
        and A == A.T
