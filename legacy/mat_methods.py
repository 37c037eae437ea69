"""The thesis's three mat methods (section 3.4.3 a, b, c): a RECONSTRUCTION, not a port.

There was no mat program. Appendices A-E hold the chain programs only; section 3.4.3 states the
mat constraints (eqs 3.47-3.52) and three orders in which to insert them into the system
equation 3.46, then says "The operation for inserting constraint equation in the system equation
is rather long and therefore it is not included here"; section 3.4.5 (and 7.6.1) reports that
(a) loses the symmetry along the rows and keeps it across, (b) the reverse, (c) loses both. This
module rebuilds the operation from what the thesis does print, making the choices below (each
listed with its reason in ``legacy/quirks/MAT-METHODS.md``; the mechanism of each asymmetry is
worked out in ``docs/mat-methods.md``):

1. **System 3.46.** n x m pontoons, i = 1..n along a row, j = 1..m the row (the thesis's z_ij
   is "the i-th pontoon in the j-th row"); unknowns (z_ij, theta_ij, phi_ij) per pontoon, i
   fastest (eq 3.45 lists z_ij, z_i+1j, z_ij+1, z_i+1j+1 in that order). Diagonal hydrostatic
   stiffnesses A = rho g L b (3.40), B = rho g L b d GM (3.41 with 3.43, the L^2 one) and
   C = rho g L b d GM (3.42 with 3.44, the b^2 one): the thesis labels both metacentric heights
   GM_t; we read 3.43 as belonging to the pitch B, as eq 3.5 and the symbol list (GM_l
   longitudinal) say. Names as in the Fortran programs: ``D`` height, ``d`` draft.
2. **Constraints 3.51, 3.52** as the programs write the chain's (HINGE.f: BETA = -(L+L1)/2):
   z_ij = 0 - c_x theta_ij + z_i+1j - c_x theta_i+1j with c_x = (L+L1)/2, and
   z_ij = 0 - c_y phi_ij + z_ij+1 - c_y phi_ij+1 with c_y = (b+L1)/2. The table under 3.52
   prints beta = +(L+L1)/2, beta_1 = +(B+L1)/2; eqs 3.49-3.50 and every program have the minus.
   "B" in 3.48 is the breadth b (the pitch stiffness is also called B). One gap L1 both ways.
3. **Insertion = subroutine COND** (HINGE.f lines 78-123, ``legacy.hinge.cond``), statement for
   statement, generalised from the chain's consecutive unknowns I+1, I+2, I+3 to any three
   positions j, k, l, as eqs 3.15-3.19 are written. Each constraint eliminates the unknown on its
   left-hand side: both 3.51 and 3.52 at pontoon (i, j) are solved for the same z_ij.
4. **Orders.** (a) 3.51 for every row j = 1..m (i = 1..n-1 in each), then 3.52 between the rows
   (j = 1..m-1 outer, i = 1..n inner); (b) 3.52 for every column i = 1..n (j = 1..m-1 in each),
   then 3.51 between the columns (i = 1..n-1 outer, j = 1..m inner); (c) pontoon by pontoon in
   the order of the unknowns (j outer, i inner), 3.51 then 3.52 at each. Every variant of (c)
   (i outer, or 3.52 first) loses both symmetries too (tests).
5. **Solve** by subroutine GAUSS of the programs (elimination without pivoting), in float64: the
   chain programs are REAL (float32), but no mat program exists to say so, and float64 keeps
   round-off far below the asymmetries (measured against a pivoted solve: tests).
6. **Loads** as the programs take them: a force at each pontoon centre and moments about both
   axes, in mass units (kg, kg m) multiplied by G (HINGE.f line 76), positive downward.

Module numbering of figure 5.33 (not visible in the text): row-major, ``number = (j-1)*n + i``
(pontoon 8 is the centre of the 3 x 5 mat, as figure 6.10's "central pontoon" against figures
5.38-39 requires).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

METHODS = ("a", "b", "c")


@dataclass(frozen=True)
class Pontoon:
    """One pontoon: length ``L``, breadth ``b``, height ``D``, draft ``d``, gap ``L1`` between
    neighbours (both directions), water density ``rho`` and gravity ``g`` (thesis units: m, kg)."""

    L: float
    b: float
    D: float
    d: float
    L1: float
    rho: float = 1000.0
    g: float = 9.81

    @property
    def A(self) -> float:
        """Heave stiffness, eq 3.40."""
        return self.rho * self.g * self.L * self.b

    @property
    def B(self) -> float:
        """Pitch stiffness, eq 3.41 with eq 3.43 (GM with L^2)."""
        return self.A * self.d * (self.d / 2 + self.L ** 2 / (12 * self.d) - self.D / 2)

    @property
    def C(self) -> float:
        """Roll stiffness, eq 3.42 with eq 3.44 (GM with b^2)."""
        return self.A * self.d * (self.d / 2 + self.b ** 2 / (12 * self.d) - self.D / 2)

    @property
    def cx(self) -> float:
        """Arm (L+L1)/2 of a row hinge (eq 3.47)."""
        return (self.L + self.L1) / 2

    @property
    def cy(self) -> float:
        """Arm (b+L1)/2 of a hinge between rows (eq 3.48)."""
        return (self.b + self.L1) / 2


@dataclass(frozen=True)
class Constraint:
    """x_p = alpha + beta x_j + gama x_k + psi x_l (eqs 3.8, 3.51, 3.52), 0-based positions;
    ``eq`` is '3.51' or '3.52', ``i``, ``j`` the pontoon (1-based) it is written at."""

    p: int
    q: tuple[int, int, int]
    coef: tuple[float, float, float]
    alpha: float
    eq: str
    i: int
    j: int


@dataclass
class Solution:
    """A method's answer: ``z``, ``theta``, ``phi`` as (m, n) arrays (row j-1, position i-1),
    the condensed matrix and right-hand side as GAUSS received them, the constraints in
    insertion order, and the smallest |pivot| GAUSS met."""

    method: str
    z: np.ndarray
    theta: np.ndarray
    phi: np.ndarray
    matrix: np.ndarray
    rhs: np.ndarray
    order: list[Constraint]
    min_pivot: float

    @property
    def x(self) -> np.ndarray:
        """The unknowns in the order of eq 3.46."""
        return np.stack([self.z, self.theta, self.phi], axis=-1).ravel()


def position(i: int, j: int, k: int, n: int) -> int:
    """0-based position in eq 3.46 of unknown k (0 z, 1 theta, 2 phi) of pontoon (i, j), 1-based."""
    return 3 * ((j - 1) * n + (i - 1)) + k


def system(pt: Pontoon, n: int, m: int, force: ArrayLike, moment_y: ArrayLike | None = None,
           moment_x: ArrayLike | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Eq 3.46: the diagonal matrix diag(A, B, C, ...) and F = G * (F_ij, M1_ij, M2_ij), from
    (m, n) arrays of centre forces (kg), moments about y (M1, kg m) and about x (M2, kg m)."""
    if n < 1 or m < 1:
        raise ValueError(f"n = {n}, m = {m}: a mat has at least one pontoon each way")
    loads = [np.zeros((m, n)) if v is None else np.asarray(v, dtype=float)
             for v in (force, moment_y, moment_x)]
    for name, v in zip(("force", "moment_y", "moment_x"), loads):
        if v.shape != (m, n):
            raise ValueError(f"{name} has shape {v.shape}: must be (m, n) = {(m, n)}")
    a = np.diag(np.tile([pt.A, pt.B, pt.C], n * m))
    f = np.stack(loads, axis=-1).ravel() * pt.g  # HINGE.f line 76: F(I)=F(I)*G
    return a, f


def row_hinge(pt: Pontoon, n: int, i: int, j: int) -> Constraint:
    """Eq 3.51 between pontoons (i, j) and (i+1, j)."""
    return Constraint(position(i, j, 0, n),
                      (position(i, j, 1, n), position(i + 1, j, 0, n), position(i + 1, j, 1, n)),
                      (-pt.cx, 1.0, -pt.cx), 0.0, "3.51", i, j)


def column_hinge(pt: Pontoon, n: int, i: int, j: int) -> Constraint:
    """Eq 3.52 between pontoons (i, j) and (i, j+1)."""
    return Constraint(position(i, j, 0, n),
                      (position(i, j, 2, n), position(i, j + 1, 0, n), position(i, j + 1, 2, n)),
                      (-pt.cy, 1.0, -pt.cy), 0.0, "3.52", i, j)


def order(method: str, pt: Pontoon, n: int, m: int, inner: str = "i",
          first: str = "3.51") -> list[Constraint]:
    """The constraints in the order ``method`` inserts them (module docstring, choice 4).

    ``inner`` and ``first`` choose the variant of method (c): the pontoon loop's inner index
    ('i' or 'j') and which equation goes first at each pontoon ('3.51' or '3.52')."""
    if method == "a":
        return ([row_hinge(pt, n, i, j) for j in range(1, m + 1) for i in range(1, n)]
                + [column_hinge(pt, n, i, j) for j in range(1, m) for i in range(1, n + 1)])
    if method == "b":
        return ([column_hinge(pt, n, i, j) for i in range(1, n + 1) for j in range(1, m)]
                + [row_hinge(pt, n, i, j) for i in range(1, n) for j in range(1, m + 1)])
    if method != "c":
        raise ValueError(f"method = {method!r}: must be one of {METHODS}")
    if inner not in ("i", "j") or first not in ("3.51", "3.52"):
        raise ValueError(f"inner = {inner!r}, first = {first!r}: 'i'/'j' and '3.51'/'3.52'")
    pontoons = ([(i, j) for j in range(1, m + 1) for i in range(1, n + 1)] if inner == "i"
                else [(i, j) for i in range(1, n + 1) for j in range(1, m + 1)])
    out = []
    for i, j in pontoons:
        here = ([row_hinge(pt, n, i, j)] if i < n else []) + \
               ([column_hinge(pt, n, i, j)] if j < m else [])
        out += here if first == "3.51" else here[::-1]
    return out


def cond(a: np.ndarray, f: np.ndarray, c: Constraint) -> None:
    """SUBROUTINE COND (HINGE.f 78-123) for the constraint ``c``, in place, statement for
    statement, with I -> p and I+1, I+2, I+3 -> the three positions of ``c.q`` (choice 3).

    Exactly as in the chain programs: rows/columns q get beta, gama, psi times row/column p
    (without the beta*beta*K_pp terms of eq 3.12: eqs 3.16-3.17 move them into column p), row p
    becomes the constraint times -K_pp (eq 3.15), column p gets beta*K_pp ... (eq 3.16)."""
    i = c.p
    q = c.q
    w = c.coef
    for r in range(3):           # A(I+1,I+1)=BETA*A(I,I+1)+BETA*A(I+1,I)+A(I+1,I+1) ...
        for s in range(3):       # ... A(I+3,I+3)=PSI*A(I,I+3)+PSI*A(I+3,I)+A(I+3,I+3)
            a[q[r], q[s]] = w[r] * a[i, q[s]] + w[s] * a[q[r], i] + a[q[r], q[s]]
    rest = [s for s in range(a.shape[0]) if s != i and s not in q]
    for s in rest:               # DO 40 S=1,I-1 and DO 41 S=I+4,N (every other position)
        for r in range(3):       # A(I+1,S)=BETA*A(I,S)+A(I+1,S) ...
            a[q[r], s] = w[r] * a[i, s] + a[q[r], s]
        a[i, s] = 0              # A(I,S)=0
        for r in range(3):       # A(S,I+1)=A(I+1,S) ...
            a[s, q[r]] = a[q[r], s]
        a[s, i] = a[i, s]        # A(S,I)=A(I,S)
    for r in range(3):           # A(I,I+1)=BETA*A(I,I) ...
        a[i, q[r]] = w[r] * a[i, i]
    for r in range(3):           # A(I+1,I)=BETA*A(I,I) ...
        a[q[r], i] = w[r] * a[i, i]
    for r in range(3):           # DO 42 J=I+1,I+3 / 42 F(I)=F(I)-ALPHA*A(J,I)  (alpha = 0)
        f[i] = f[i] - c.alpha * a[q[r], i]
    for r in range(3):           # F(I+1)=BETA*F(I)+F(I+1)+ALPHA*BETA*A(I,I) ...
        f[q[r]] = w[r] * f[i] + f[q[r]] + c.alpha * w[r] * a[i, i]
    f[i] = -(c.alpha * a[i, i])  # F(I)=-ALPHA*A(I,I)
    a[i, i] = -a[i, i]           # A(I,I)=-A(I,I)


def gauss(a: np.ndarray, y: np.ndarray) -> tuple[np.ndarray, float]:
    """SUBROUTINE GAUSS (HINGE.f 125-146): elimination without pivoting, on copies; returns the
    solution and the smallest |pivot| (a zero pivot gives inf/nan, as in the original)."""
    a = np.array(a, dtype=float)
    y = np.array(y, dtype=float)
    n = len(y)
    pivot = np.inf
    with np.errstate(all="ignore"):
        for k in range(n - 1):
            pivot = min(pivot, abs(a[k, k]))
            z = a[k + 1:, k] / a[k, k]
            a[k + 1:, k:] -= np.outer(z, a[k, k:])
            y[k + 1:] -= y[k] * z
        pivot = min(pivot, abs(a[n - 1, n - 1]))
        x = np.zeros(n)
        for k in range(n - 1, -1, -1):
            x[k] = (y[k] - a[k, k + 1:] @ x[k + 1:]) / a[k, k]
    return x, float(pivot)


def insert(method: str, pt: Pontoon, n: int, m: int, force: ArrayLike,
           moment_y: ArrayLike | None = None, moment_x: ArrayLike | None = None,
           **variant: str) -> tuple[np.ndarray, np.ndarray, list[Constraint]]:
    """The condensed system of ``method``: eq 3.46 with every constraint inserted by COND."""
    a, f = system(pt, n, m, force, moment_y, moment_x)
    seq = order(method, pt, n, m, **variant)
    for c in seq:
        cond(a, f, c)
    return a, f, seq


def solve(method: str, pt: Pontoon, n: int, m: int, force: ArrayLike,
          moment_y: ArrayLike | None = None, moment_x: ArrayLike | None = None,
          **variant: str) -> Solution:
    """Method ``method`` ('a', 'b' or 'c') on n x m pontoons ``pt`` under the given loads."""
    a, f, seq = insert(method, pt, n, m, force, moment_y, moment_x, **variant)
    x, pivot = gauss(a, f)
    z, theta, phi = (x.reshape(m, n, 3)[..., k] for k in range(3))
    return Solution(method, z, theta, phi, a, f, seq, pivot)


def mirrors(z: np.ndarray, theta: np.ndarray, phi: np.ndarray) -> dict[str, float]:
    """How far (z, theta, phi) is from each mirror image, as the largest difference over the
    largest |value|: 'along' (x -> -x: i -> n+1-i, theta changes sign), 'across' (y -> -y:
    j -> m+1-j, phi changes sign) and 'turn' (the 180-degree turn: both)."""
    scale = max(float(np.max(np.abs(v))) for v in (z, theta, phi)) or 1.0

    def off(fz, ft, fp, st, sp):
        return max(float(np.max(np.abs(z - fz(z)))), float(np.max(np.abs(theta - st * ft(theta)))),
                   float(np.max(np.abs(phi - sp * fp(phi))))) / scale

    along = off(lambda v: v[:, ::-1], lambda v: v[:, ::-1], lambda v: v[:, ::-1], -1, 1)
    across = off(lambda v: v[::-1], lambda v: v[::-1], lambda v: v[::-1], 1, -1)
    turn = off(lambda v: v[::-1, ::-1], lambda v: v[::-1, ::-1], lambda v: v[::-1, ::-1], -1, -1)
    return {"along": along, "across": across, "turn": turn}


def pontoon_number(i: int, j: int, n: int) -> int:
    """Figure 5.33's number of pontoon (i, j), as assumed: row-major, (j-1)*n + i."""
    return (j - 1) * n + i


def pontoon_position(number: int, n: int) -> tuple[int, int]:
    """(i, j) of pontoon ``number`` (1-based), the inverse of :func:`pontoon_number`."""
    if number < 1:
        raise ValueError(f"pontoon {number}: numbers start at 1")
    return (number - 1) % n + 1, (number - 1) // n + 1


def main(argv: list[str] | None = None) -> int:
    """``python -m legacy.mat_methods N M PONTOON KG``: each method's heaves (mm) and mirror
    residuals for KG kg at the centre of pontoon PONTOON (figure 5.33 numbering) of an N x M mat
    of Table 4 pontoons (L1 = 0.01 m, as legacy/cases/table1)."""
    import sys

    args = sys.argv[1:] if argv is None else argv
    try:
        n, m, number = (int(v) for v in args[:3])
        kg = float(args[3])
        if not np.isfinite(kg):
            raise ValueError(f"KG = {args[3]}: must be a finite load")
        if n < 1 or m < 1:
            raise ValueError(f"N = {n}, M = {m}: must be at least 1")
        i, j = pontoon_position(number, n)
        if j > m:
            raise ValueError(f"pontoon {number} is not on a {n} x {m} mat")
    except (ValueError, IndexError) as e:
        print(f"usage: python -m legacy.mat_methods N M PONTOON KG ({e})", file=sys.stderr)
        return 2
    pt = Pontoon(0.6, 0.28, 0.2, 0.03, 0.01)
    force = np.zeros((m, n))
    force[j - 1, i - 1] = kg
    for method in METHODS:
        s = solve(method, pt, n, m, force)
        sym = mirrors(s.z, s.theta, s.phi)
        print(f"method ({method}): mirror residuals along {sym['along']:.3g}, across "
              f"{sym['across']:.3g}, turn {sym['turn']:.3g}; heave z (mm), row j = 1..{m}:")
        for row in s.z:
            print("   " + " ".join(f"{1000 * v:9.3f}" for v in row))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
