"""The linear system of one increment: the interface between a formulation and the load paths.

Every formulation (rigid modules, beams, rigid mats) describes its equilibrium system **once, for
every combination of slot modes**, as *conditional terms* (:class:`SystemTerms`, returned by
``formulation.terms(compliance)``); ``formulation.system(mode, compliance)`` evaluates them for
one mode vector and returns the :class:`LinearSystem` of that increment (the response to the whole
load, load factor 1, locked slots held at their stop: target rotation 0)::

    A(mode) x = b(mode)
    phi = Phi(mode) x + phi0(mode)     relative rotation of every slot (Slots, the load path's phi)
    mu  = Mu(mode)  x + mu0(mode)      moment every slot carries (sagging positive)
    out = Out(mode) x + out0(mode)     the formulation's output vector (Increment.vector)

Conditional terms
-----------------
A :class:`Terms` is a list of sparse triplets ``(row, col, value)`` (COO; duplicates add up), each
valid only while the slots it depends on are in given modes.  Entry ``e`` depends on up to ``k``
slots ``slot[e, 0..k-1]`` (``-1``: no condition) and is present iff for every condition ``i``
``mask[e, i] & MODE_BIT[mode[slot[e, i]]]``; ``MODE_BIT`` is ``1 << mode`` (FREE 1, SPRING 2,
LOCKED 4), so ``BUILT_IN = SPRING | LOCKED`` selects "the slot is not free".  Examples:

* rigid modules (pontoon.formulations.rigid): the hydrostatic stiffness of a module is
  unconditional; the row of joint j, ``c . w - mu_j / k_j = 0``, has its ``c`` entries under
  ``(slot j, BUILT_IN)``, its diagonal ``-1`` under ``(slot j, FREE)`` (the row then reads
  mu_j = 0) and ``-compliance sc^2`` under ``(slot j, SPRING)``;
* beams (pontoon.formulations.beams): the stiffness of element m (between joints m and m+1) is
  listed four times, once per end condition, under ``(slot m, FREE or BUILT_IN)`` and
  ``(slot m+1, FREE or BUILT_IN)``; its load vector and its rows of the output maps likewise.

A vector (right-hand side, offsets) is a Terms with one column (``cols`` all 0).

What the load paths use
-----------------------
* the full path (pontoon.path.loadpath) calls ``formulation.increment(mode, compliance)``, which is
  ``system(mode, compliance).increment()``: one evaluation and one banded (chain) or sparse LU
  (general layout) solve per increment;
* the fast path (pontoon.path.fast) evaluates the terms itself, only on the unknowns near a slot
  that changes mode: which matrix rows and columns, right-hand-side entries and map entries a
  slot's mode touches is the set of terms conditioned on it (pontoon.path.fast_tables).  For
  that to be exact the terms must be *local*: a slot's terms touch only unknowns near it (the
  unknowns of the modules it joins), and the system must be symmetric (the engine takes the
  changed columns from the changed rows).

Implementing it (checklist for a new formulation)
-------------------------------------------------
1. ``slots``: the formulation's pontoon.model.states.Slots (one per governed relative rotation).
2. ``terms(compliance) -> SystemTerms``: every entry of A, b, Phi, phi0, Mu, mu0, Out, out0 for
   every mode a slot can take, each under its conditions; ``band=(lower, upper)`` when the unknowns
   are ordered so that A is banded whatever the modes (a chain), else ``None`` (sparse CSC solve).
   Scale the unknowns so that the matrix is well equilibrated; the scaling must not depend on the
   modes (the fast path keeps one scaling for the whole path).
3. ``system(mode, compliance) -> LinearSystem``: ``self.terms(compliance).evaluate(mode)`` after
   forcing the modes the formulation fixes (a free end is always FREE).
4. ``increment(mode, compliance) -> Increment``: ``self.system(mode, compliance).increment()``.
A singular system raises pontoon.errors.SingularSystemError (never returns numbers).
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import scipy.sparse as sp
from scipy.linalg import LinAlgError, solve_banded
from scipy.sparse.linalg import splu

from pontoon.errors import SingularSystemError
from pontoon.model.states import FREE, LOCKED, SPRING, Increment

#: condition masks: a term applies while its slot's mode is in the mask
MODE_BIT = np.array([1 << FREE, 1 << SPRING, 1 << LOCKED])
IF_FREE, IF_SPRING, IF_LOCKED = 1 << FREE, 1 << SPRING, 1 << LOCKED
BUILT_IN = IF_SPRING | IF_LOCKED
ALWAYS = IF_FREE | IF_SPRING | IF_LOCKED


@dataclass
class Terms:
    """Conditional sparse triplets of a ``shape`` matrix (see the module docstring): entry e is
    ``(rows[e], cols[e], values[e])`` while ``mask[e, i] & MODE_BIT[mode[slot[e, i]]]`` for
    every i with ``slot[e, i] >= 0``.  ``slot`` and ``mask`` are (nnz, k) integer arrays."""

    rows: np.ndarray
    cols: np.ndarray
    values: np.ndarray
    slot: np.ndarray
    mask: np.ndarray
    shape: tuple[int, int]

    @classmethod
    def of(cls, rows, cols, values, shape: tuple[int, int], conditions=()) -> "Terms":
        """Terms from array-likes (broadcast together); ``conditions`` a sequence of
        ``(slot, mask)`` pairs of scalars or arrays, all of them required; a condition array
        broadcasts along the leading axes (one slot per element of a (m, 4, 4) block array)."""
        r, c, v = np.broadcast_arrays(np.asarray(rows, int), np.asarray(cols, int),
                                      np.asarray(values, float))
        cond = []
        for x in (x for pair in conditions for x in pair):   # broadcast along the leading axes
            x = np.asarray(x, int)
            x = x.reshape(x.shape + (1,) * (r.ndim - x.ndim))
            cond.append(np.broadcast_to(x, r.shape).ravel())
        r, c, v = r.ravel(), c.ravel(), v.ravel()
        arrays = [None, None, None] + cond
        k = len(conditions)
        slot = np.stack([a.ravel() for a in arrays[3::2]], 1) if k else np.full((len(r), 1), -1)
        mask = np.stack([a.ravel() for a in arrays[4::2]], 1) if k else np.full((len(r), 1), ALWAYS)
        return cls(r, c, v, slot, mask, shape)

    @classmethod
    def vector(cls, index, values, size: int, conditions=()) -> "Terms":
        """Conditional entries of a vector of length ``size``."""
        return cls.of(index, 0, values, (size, 1), conditions)

    @classmethod
    def concat(cls, parts: list["Terms"], shape: tuple[int, int] | None = None) -> "Terms":
        """All entries of ``parts`` (their condition widths padded with 'no condition')."""
        k = max(p.slot.shape[1] for p in parts)

        def pad(a, fill):
            if a.shape[1] == k:
                return a
            return np.pad(a, ((0, 0), (0, k - a.shape[1])), constant_values=fill)
        return cls(np.concatenate([p.rows for p in parts]), np.concatenate([p.cols for p in parts]),
                   np.concatenate([p.values for p in parts]),
                   np.concatenate([pad(p.slot, -1) for p in parts]),
                   np.concatenate([pad(p.mask, ALWAYS) for p in parts]),
                   shape or parts[0].shape)

    def active(self, mode: np.ndarray) -> np.ndarray:
        """Mask of the entries present for the slot modes ``mode``."""
        bits = MODE_BIT[np.asarray(mode)]
        ok = np.ones(len(self.rows), bool)
        for i in range(self.slot.shape[1]):
            s = self.slot[:, i]
            ok &= (s < 0) | ((self.mask[:, i] & bits[np.maximum(s, 0)]) != 0)
        return ok

    def matrix(self, mode: np.ndarray) -> sp.csr_matrix:
        """The matrix for ``mode`` (CSR, duplicates summed)."""
        on = self.active(mode)
        return sp.csr_matrix((self.values[on], (self.rows[on], self.cols[on])), shape=self.shape)

    def dense_vector(self, mode: np.ndarray) -> np.ndarray:
        """A one-column Terms as a dense vector for ``mode``."""
        on = self.active(mode)
        return np.bincount(self.rows[on], self.values[on], minlength=self.shape[0])


@dataclass
class SystemTerms:
    """Everything of a formulation's increment, for every mode (see the module docstring):
    the matrix ``A`` (size x size), the right-hand side ``b`` (load factor 1), the maps ``phi``,
    ``mu`` (slots x size) and ``out`` (outputs x size) with their offsets ``phi0``, ``mu0``,
    ``out0``; ``band = (lower, upper)`` if A is banded for every mode (chains), else None."""

    A: Terms
    b: Terms
    phi: Terms
    phi0: Terms
    mu: Terms
    mu0: Terms
    out: Terms
    out0: Terms
    band: tuple[int, int] | None = None
    name: str = "system"

    @property
    def size(self) -> int:
        return self.A.shape[0]

    def evaluate(self, mode: np.ndarray) -> "LinearSystem":
        """The LinearSystem of the increment with slot modes ``mode``."""
        mode = np.asarray(mode)
        A = self.A.matrix(mode)
        banded = None
        if self.band is not None:
            lo, up = self.band
            c = A.tocoo()
            banded = np.zeros((lo + up + 1, self.size))
            banded[up + c.row - c.col, c.col] = c.data
        return LinearSystem(A.tocsc(), self.b.dense_vector(mode), self.phi.matrix(mode),
                            self.phi0.dense_vector(mode), self.mu.matrix(mode),
                            self.mu0.dense_vector(mode), self.out.matrix(mode),
                            self.out0.dense_vector(mode), banded, self.band, self.name)


@dataclass
class LinearSystem:
    """The linear system of one increment, ``matrix x = rhs``, and the maps from its unknowns
    ``x`` to the slots' relative rotations ``phi``, their moments ``mu`` and the formulation's
    output vector: ``phi = phi_map x + phi0`` etc.  ``matrix`` is CSC; a chain also has LAPACK
    band storage ``banded`` (``banded[upper + i - j, j] = A[i, j]``) with ``band = (lower, upper)``,
    solved by ``scipy.linalg.solve_banded`` in O(size)."""

    matrix: sp.csc_matrix
    rhs: np.ndarray
    phi_map: sp.csr_matrix
    phi0: np.ndarray
    mu_map: sp.csr_matrix
    mu0: np.ndarray
    out_map: sp.csr_matrix
    out0: np.ndarray
    banded: np.ndarray | None = None
    band: tuple[int, int] | None = None
    name: str = "system"
    solves: int = field(default=0, repr=False)

    @property
    def size(self) -> int:
        return len(self.rhs)

    def solve(self, rhs: np.ndarray | None = None) -> np.ndarray:
        """The unknowns for ``rhs`` (default: the whole load); SingularSystemError if singular."""
        b = self.rhs if rhs is None else rhs
        self.solves += 1
        try:
            if self.banded is not None:
                x = solve_banded(self.band, self.banded, b, check_finite=False)
            else:
                x = splu(self.matrix).solve(b)
        except (LinAlgError, ValueError, RuntimeError) as exc:
            raise SingularSystemError(f"{self.name} is singular: {exc}") from None
        if not np.all(np.isfinite(x)):
            raise SingularSystemError(f"{self.name} is singular (non-finite solution)")
        return x

    def increment(self, x: np.ndarray | None = None) -> Increment:
        """The load path's Increment (phi, mu, output vector) of the unknowns ``x``
        (default: solved for the whole load)."""
        if x is None:
            x = self.solve()
        return Increment(self.phi_map @ x + self.phi0, self.mu_map @ x + self.mu0,
                         self.out_map @ x + self.out0)
