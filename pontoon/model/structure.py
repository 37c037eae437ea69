"""The model: modules, water, connections, loads and the structure (thesis chapters 3 and 4).

Units are consistent, not fixed.  The thesis works in kgf, m and kgf/m^2 (Appendix H: water of
weight density 1000 kgf/m^3 is ``Water(density=1000, g=1)``); SI works as well
(``Water(density=1000, g=9.81)`` with loads in N).

Numbering: modules ``m = 0 .. n-1`` from left to right; joints ``j = 0 .. n``, joint ``j`` lies
between module ``j-1`` and module ``j``; joints 0 and ``n`` are the free ends, joints ``1 .. n-1``
carry the connections.  Reports and JSON number both from 1, as the thesis does.

Signs (docs/method.md): displacements and forces are positive downward; x runs to the right;
rotations are slopes ``dz/dx``; a joint's relative rotation is ``phi = slope on its left - slope on
its right`` (positive when the array sags, "top in compression", PONTOON line 56 of appendix F).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from enum import IntEnum

import numpy as np

from pontoon.errors import LARGEST, SMALLEST, ValidationError, finite, non_negative, positive
from pontoon.model.limits import check_modules


@dataclass(frozen=True)
class Water:
    """Water of mass density ``density`` under gravity ``g`` (weight density ``density*g``)."""

    density: float = 1000.0
    g: float = 9.81

    def __post_init__(self) -> None:
        # stored as the floats they were checked as (an int of 2**64 would make numpy arrays of
        # Python objects)
        object.__setattr__(self, "density", positive("water.density", self.density))
        object.__setattr__(self, "g", positive("water.g", self.g))
        w = float(self.density) * float(self.g)
        if not SMALLEST <= w <= LARGEST:
            raise ValidationError("water.density*water.g", w, f"must lie between {SMALLEST:g} and "
                                  f"{LARGEST:g}, as every input does (the weight density; "
                                  "pontoon/model/limits.py)")

    @property
    def weight_density(self) -> float:
        """rho*g: force per unit volume of displaced water."""
        return self.density * self.g


@dataclass(frozen=True)
class Hydrostatics:
    """Hydrostatic properties of one module (eqs 3.3-3.5).

    ``foundation`` K = rho g b (force per length per displacement, the Winkler modulus of chapter 4),
    ``heave`` A = rho g L b (eq 3.3), ``gm`` the longitudinal metacentric height (eq 3.5) and
    ``pitch`` B = rho g L b d GM_L (eq 3.4).
    """

    foundation: float
    heave: float
    gm: float
    pitch: float


@dataclass(frozen=True)
class Module:
    """One pontoon: ``length`` L, ``breadth`` b, ``height`` D, ``draft`` d (all in length units),
    ``mass`` (optional; when given it must float at ``draft``: mass = rho L b d within 0.1 %),
    ``EI`` bending stiffness (force*length^2; only the beam formulation needs it)."""

    length: float
    breadth: float
    height: float
    draft: float
    mass: float | None = None
    EI: float | None = None

    def __post_init__(self) -> None:
        for name in ("length", "breadth", "height", "draft"):     # stored as checked: floats
            object.__setattr__(self, name, positive(f"module.{name}", getattr(self, name)))
        if self.draft > self.height:
            raise ValidationError("module.draft", self.draft,
                                  f"must not exceed module.height = {self.height}")
        for name in ("mass", "EI"):
            if getattr(self, name) is not None:
                object.__setattr__(self, name, positive(f"module.{name}", getattr(self, name)))

    def hydrostatics(self, water: Water) -> Hydrostatics:
        """Eqs 3.3-3.5 for this module in ``water``; checks the mass and the metacentric height."""
        L, b, d, D = self.length, self.breadth, self.draft, self.height
        if self.mass is not None:
            floating = water.density * L * b * d
            if abs(self.mass - floating) > 1e-3 * floating:
                raise ValidationError("module.mass", self.mass,
                                      f"must equal density*length*breadth*draft = {floating:.6g} "
                                      "(the module floats at its draft)")
        # every input lies in [1e-30, 1e30] (pontoon/model/limits.py), so GM_L is finite
        # (< 9e88) and, when positive, at least ~9e-47 (a difference of floats >= 5e-31); then
        # k = rho g b lies in [1e-60, 1e60] and the pitch stiffness in [8e-167, 9e208]: neither
        # can over- or underflow, and no refusal of them is needed
        gm = d / 2 + L ** 2 / (12 * d) - D / 2
        if gm <= 0:
            raise ValidationError("module.height", D, f"gives a metacentric height GM_L = {gm:.6g}"
                                  " that is not positive (the module is unstable in pitch)")
        k = water.weight_density * b
        return Hydrostatics(foundation=k, heave=k * L, gm=gm, pitch=k * L * d * gm)


class Kind(IntEnum):
    """Connection kinds (section 3.3.4)."""

    HINGED = 0
    ELASTIC = 1
    RIGID = 2
    HINGED_RIGID = 3

    @classmethod
    def parse(cls, text: str, field_name: str = "connection.kind") -> "Kind":
        key = str(text).strip().lower().replace("_", "-")
        names = {"hinged": cls.HINGED, "hinge": cls.HINGED, "elastic": cls.ELASTIC,
                 "rigid": cls.RIGID, "hinged-rigid": cls.HINGED_RIGID}
        if key not in names:
            raise ValidationError(field_name, text, f"must be one of {sorted(set(names) - {'hinge'})}")
        return names[key]


@dataclass(frozen=True)
class Connection:
    """The connection at one interior joint.

    ``stiffness`` (moment per radian) for ELASTIC; ``lock_positive`` and ``lock_negative`` (radians,
    both given as positive magnitudes) for HINGED_RIGID: the relative rotation phi stays within
    ``[-lock_negative, +lock_positive]``.
    """

    kind: Kind = Kind.HINGED
    stiffness: float | None = None
    lock_positive: float | None = None
    lock_negative: float | None = None

    def __post_init__(self) -> None:
        if not isinstance(self.kind, Kind):
            object.__setattr__(self, "kind", Kind.parse(self.kind))
        if self.kind == Kind.ELASTIC:
            if self.stiffness is None:
                raise ValidationError("connection.stiffness", None, "is required for an elastic joint")
            object.__setattr__(self, "stiffness", non_negative("connection.stiffness",
                                                               self.stiffness))
        if self.kind == Kind.HINGED_RIGID:
            for name in ("lock_positive", "lock_negative"):
                value = getattr(self, name)
                if value is None:
                    raise ValidationError(f"connection.{name}", None,
                                          "is required for a hinged-rigid joint")
                x = finite(f"connection.{name}", value) if not (isinstance(value, float)
                                                               and math.isinf(value)) else value
                if not x > 0:
                    raise ValidationError(f"connection.{name}", value,
                                          "must be a positive magnitude (the lock angle)")
                object.__setattr__(self, name, float(x))

    @classmethod
    def hinged(cls) -> "Connection":
        return cls(Kind.HINGED)

    @classmethod
    def rigid(cls) -> "Connection":
        return cls(Kind.RIGID)

    @classmethod
    def elastic(cls, stiffness: float) -> "Connection":
        return cls(Kind.ELASTIC, stiffness=stiffness)

    @classmethod
    def hinged_rigid(cls, lock_positive: float, lock_negative: float | None = None) -> "Connection":
        return cls(Kind.HINGED_RIGID, lock_positive=lock_positive,
                   lock_negative=lock_positive if lock_negative is None else lock_negative)


def _vector(name: str, value, length: int) -> np.ndarray:
    if value is None:
        return np.zeros(length)
    numeric = isinstance(value, np.ndarray) and value.dtype.kind in "iuf"
    raw = value if numeric else np.asarray(value, dtype=object)
    if raw.shape != (length,):
        raise ValidationError(name, value, f"must hold {length} values, one per "
                              f"{'joint' if 'joint' in name else 'module'}")
    arr = (raw.astype(float) if numeric else
           np.array([finite(f"{name}[{i + 1}]", v) for i, v in enumerate(raw)], dtype=float))
    bad = np.flatnonzero(~np.isfinite(arr))
    if bad.size:
        raise ValidationError(f"{name}[{bad[0] + 1}]", float(arr[bad[0]]), "must be finite")
    size = np.abs(arr)
    bad = np.flatnonzero((size != 0) & ((size < SMALLEST) | (size > LARGEST)))
    if bad.size:       # the rule of pontoon.errors.finite, for a numeric array at once
        finite(f"{name}[{bad[0] + 1}]", float(arr[bad[0]]))
    return arr


@dataclass
class Loads:
    """Loads on an array of ``n`` modules (force positive downward).

    ``joint_forces`` and ``joint_moments`` (n+1 values, joints 0..n), ``centre_forces`` and
    ``centre_moments`` (n values, applied at module centres), ``uniform`` (n values, force per
    length along each module).  Moments are conjugate to the slope dz/dx.  A joint moment is
    shared equally by the two modules at the joint (all of it goes to the module at a free end).
    """

    n: int
    joint_forces: np.ndarray | None = None
    joint_moments: np.ndarray | None = None
    centre_forces: np.ndarray | None = None
    centre_moments: np.ndarray | None = None
    uniform: np.ndarray | None = None

    def __post_init__(self) -> None:
        self.n = check_modules("loads.n", self.n)
        self.joint_forces = _vector("loads.joint_forces", self.joint_forces, self.n + 1)
        self.joint_moments = _vector("loads.joint_moments", self.joint_moments, self.n + 1)
        self.centre_forces = _vector("loads.centre_forces", self.centre_forces, self.n)
        self.centre_moments = _vector("loads.centre_moments", self.centre_moments, self.n)
        self.uniform = _vector("loads.uniform", self.uniform, self.n)

    def scaled(self, factor: float) -> "Loads":
        return Loads(self.n, self.joint_forces * factor, self.joint_moments * factor,
                     self.centre_forces * factor, self.centre_moments * factor,
                     self.uniform * factor)

    def total_force(self, lengths: np.ndarray) -> float:
        return float(self.joint_forces.sum() + self.centre_forces.sum()
                     + (self.uniform * lengths).sum())


def _as_connection(value, where: str) -> Connection:
    """``value`` if it is a Connection; a Connection from a dict of its fields; else an error."""
    if isinstance(value, Connection):
        return value
    if isinstance(value, dict):
        names = {"kind", "stiffness", "lock_positive", "lock_negative"}
        for key in value:
            if key not in names:
                raise ValidationError(f"{where}.{key}", value[key],
                                      f"is not a known key; known: {sorted(names)}")
        return Connection(**value)
    raise ValidationError(where, value, "must be a Connection (or a dict of its fields)")


@dataclass
class Structure:
    """An in-line array: ``modules`` (n), ``connections`` (n-1, joints 1..n-1), ``loads``,
    ``water``, the ``gap`` between modules (chapter 3: the hinge sits mid-gap, eq 3.20; the beam
    formulation has no gap) and ``symmetric_half``: when true the modules are the left half of a
    structure symmetric about the centre of its last module, which is given with its full length;
    loads on that module are its whole loads (the solver takes half of them)."""

    modules: list[Module]
    connections: list[Connection]
    loads: Loads
    water: Water = field(default_factory=Water)
    gap: float = 0.0
    symmetric_half: bool = False

    def __post_init__(self) -> None:
        if not self.modules:
            raise ValidationError("structure.modules", self.modules, "must hold at least one module")
        n = check_modules("structure.modules", len(self.modules))
        for i, m in enumerate(self.modules):
            if not isinstance(m, Module):
                raise ValidationError(f"structure.modules[{i + 1}]", m, "must be a Module")
        if not isinstance(self.loads, Loads):
            raise ValidationError("structure.loads", self.loads, "must be a Loads")
        if not isinstance(self.water, Water):
            raise ValidationError("structure.water", self.water, "must be a Water")
        if len(self.connections) != n - 1:
            raise ValidationError("structure.connections", len(self.connections),
                                  f"must hold n-1 = {n - 1} connections for {n} modules")
        self.connections = [_as_connection(c, f"structure.connections[{j + 2}]")
                            for j, c in enumerate(self.connections)]
        if self.loads.n != n:
            raise ValidationError("loads.n", self.loads.n, f"must equal the number of modules {n}")
        self.gap = non_negative("structure.gap", self.gap)
        shortest = min(m.length for m in self.modules)
        if self.gap > shortest:
            # chapter 3 joins neighbours by a hinge at mid-gap (eq 3.20): a clearance between
            # pontoons, not a bridge; a gap of 1e30 made the deflected shape inf - inf (fuzz)
            raise ValidationError("structure.gap", self.gap, f"must not exceed the shortest "
                                  f"module length {shortest:g} (the gap is the clearance "
                                  "between neighbouring pontoons, eq 3.20)")
        if not isinstance(self.symmetric_half, (bool, np.bool_)):
            raise ValidationError("structure.symmetric_half", self.symmetric_half,
                                  "must be true or false")
        if self.symmetric_half:
            for name, arr in (("joint_forces", self.loads.joint_forces),
                              ("joint_moments", self.loads.joint_moments)):
                if arr[n] != 0:
                    raise ValidationError(f"loads.{name}[{n + 1}]", arr[n], "must be 0 in a "
                                          "symmetric half: that joint lies beyond the axis")
            if self.loads.centre_moments[n - 1] != 0:
                raise ValidationError(f"loads.centre_moments[{n}]", self.loads.centre_moments[n - 1],
                                      "must be 0 in a symmetric half: the axis module is loaded symmetrically")
        self.hydro = [m.hydrostatics(self.water) for m in self.modules]

    @property
    def n(self) -> int:
        return len(self.modules)

    @property
    def lengths(self) -> np.ndarray:
        return np.array([m.length for m in self.modules])

    @classmethod
    def uniform(cls, module: Module, n: int, connection: Connection, loads: Loads,
                water: Water | None = None, gap: float = 0.0,
                symmetric_half: bool = False) -> "Structure":
        """n identical modules joined by identical connections."""
        n = check_modules("structure.n", n)
        return cls([module] * n, [connection] * (n - 1), loads,
                   water or Water(), gap, symmetric_half)

    def mirrored(self) -> "Structure":
        """The whole structure that this symmetric half stands for (2n-1 modules)."""
        if not self.symmetric_half:
            raise ValidationError("structure.symmetric_half", False, "must be true to mirror")
        ld = self.loads
        loads = Loads(2 * self.n - 1,
                      np.concatenate([ld.joint_forces[:-1], ld.joint_forces[-2::-1]]),
                      np.concatenate([ld.joint_moments[:-1], -ld.joint_moments[-2::-1]]),
                      np.concatenate([ld.centre_forces, ld.centre_forces[-2::-1]]),
                      np.concatenate([ld.centre_moments, -ld.centre_moments[-2::-1]]),
                      np.concatenate([ld.uniform, ld.uniform[-2::-1]]))
        return Structure(self.modules + self.modules[-2::-1],
                         self.connections + self.connections[::-1], loads, self.water, self.gap)
