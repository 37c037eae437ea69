"""The sweep spec: a base case, a moving load, lock-angle tolerances, grid or seeded random sample.

A sweep (issue 13) runs many independent load paths over one base structure: a load moved over a
list of positions (section 4.1.10.2 moves the tank over the 15 units by hand), at several
magnitudes, with the lock angles of the hinged-rigid joints drawn from their manufacturing
tolerance (sections 5 and 7.5).  Every key, its unit, default and rule: docs/sweep.md.

Everything is checked here, before any case runs: an unknown key or distribution, a position off
the structure, a negative tolerance, a tolerance that could draw a lock angle <= 0, ... each a
ValidationError naming the field, the value and the rule.
"""
from __future__ import annotations

import hashlib
import json
import math
import tomllib
from dataclasses import asdict, dataclass, field
from pathlib import Path

from pontoon.errors import ValidationError, finite, non_negative, positive
from pontoon.model import Structure
from pontoon.sweep.layouts import layout_of

DISTRIBUTIONS = ("normal", "uniform")
MODES = ("grid", "random")
SIDES = ("independent", "same")


@dataclass(frozen=True)
class MovingLoad:
    """The load moved over the structure (``[load]``): ``kind`` (uniform: force per length over a
    whole module, as Appendix H's 12000 kgf/m; centre_force: a force at a module centre;
    joint_force: a force at a joint; pressure: force per area over a mat's module), ``positions`` (1-based module or joint numbers, in the order
    the load visits them), ``magnitudes`` (force per length or force, positive down) or, for a
    random sweep only, ``magnitude_range`` (low, high: drawn uniformly), and ``keep_base_loads``
    (add the base case's own loads, scaled with it on the load path, or drop them)."""

    kind: str
    positions: tuple[int, ...]
    magnitudes: tuple[float, ...]
    magnitude_range: tuple[float, float] | None = None
    keep_base_loads: bool = False


@dataclass(frozen=True)
class LockTolerance:
    """Lock-angle samples (``[locks]``): the hinged-rigid ``joints`` varied (1-based joint
    numbers of a chain; connector numbers of a mat, both of its rotations), each lock angle drawn as nominal + e, e from ``distribution`` with ``tolerance``
    (radians, or a fraction of the nominal angle when ``relative``): normal with standard
    deviation ``tolerance``, truncated at ``truncate`` standard deviations; uniform on
    [-tolerance, +tolerance].  ``sides``: lock_positive and lock_negative drawn independently or
    one draw for both.  ``samples``: lock-angle samples per load case in a grid sweep."""

    joints: tuple[int, ...]
    distribution: str = "normal"
    tolerance: float = 0.0
    relative: bool = False
    truncate: float = 3.0
    sides: str = "independent"
    samples: int = 1


@dataclass(frozen=True)
class Spec:
    """A whole sweep: the ``base`` structure (its own loads dropped or kept), how each case is
    solved (``formulation``, ``coefficients``), the moving ``load``, the lock ``locks`` (None: the
    nominal angles), ``mode`` (grid: every position x magnitude x lock sample; random: ``cases``
    cases, each drawing its position, magnitude and lock angles), ``seed`` and ``batch`` (cases
    per task; 0 chooses).  ``source`` records where the base case came from, for the manifest."""

    base: Structure   # or a pontoon.model.mat.Mat
    formulation: str
    coefficients: str
    load: MovingLoad
    locks: LockTolerance | None = None
    mode: str = "grid"
    cases: int = 0
    seed: int = 0
    batch: int = 0
    source: dict = field(default_factory=dict)

    @property
    def total(self) -> int:
        """The number of cases of the sweep."""
        if self.mode == "random":
            return self.cases
        samples = self.locks.samples if self.locks else 1
        return len(self.load.positions) * len(self.load.magnitudes) * samples

    def fingerprint(self) -> str:
        """SHA-256 of everything that decides the cases' results (a resumed sweep must match)."""
        doc = {"base": self.source.get("sha256") or _structure_digest(self.base),
               "formulation": self.formulation, "coefficients": self.coefficients,
               "load": asdict(self.load), "locks": asdict(self.locks) if self.locks else None,
               "mode": self.mode, "cases": self.cases, "seed": self.seed}
        return hashlib.sha256(json.dumps(doc, sort_keys=True).encode()).hexdigest()

    def describe(self) -> dict:
        """The spec as plain JSON data (written into the manifest)."""
        return {"source": self.source, "formulation": self.formulation,
                "coefficients": self.coefficients, "load": asdict(self.load),
                "locks": asdict(self.locks) if self.locks else None, "mode": self.mode,
                "cases": self.total, "seed": self.seed, "batch": self.batch,
                "modules": self.base.n}


def _structure_digest(structure) -> str:
    import pickle
    return hashlib.sha256(pickle.dumps(structure)).hexdigest()


def _keys(table: dict, allowed: set, where: str) -> None:
    for key in table:
        if key not in allowed:
            raise ValidationError(f"{where}.{key}", table[key],
                                  f"is not a known key; known: {sorted(allowed)}")


def _whole(name: str, value, low: int) -> int:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value) \
            or value != int(value) or value < low:
        raise ValidationError(name, value, f"must be a whole number >= {low}")
    return int(value)


def _flag(name: str, value) -> bool:
    if not isinstance(value, bool):
        raise ValidationError(name, value, "must be true or false")
    return value


def _choice(name: str, value, allowed) -> str:
    if value not in allowed:
        raise ValidationError(name, value, f"must be one of {list(allowed)}")
    return value


def _indices(name: str, value, count: int, what: str, low: int = 1) -> tuple[int, ...]:
    """A list of 1-based numbers in low..count, "all", or {from, to}; each checked."""
    if value == "all":
        return tuple(range(low, count + 1))
    if isinstance(value, dict):
        _keys(value, {"from", "to"}, name)
        a = _whole(f"{name}.from", value.get("from", low), low)
        b = _whole(f"{name}.to", value.get("to", count), low)
        if a > b:
            raise ValidationError(name, value, "'from' must not exceed 'to'")
        value = list(range(a, b + 1))
    if not isinstance(value, list) or not value:
        raise ValidationError(name, value, f'must be a non-empty list of {what} numbers, "all" '
                              "or a table {from = ..., to = ...}")
    out = []
    for i, v in enumerate(value):
        if isinstance(v, bool) or not isinstance(v, int):
            raise ValidationError(f"{name}[{i + 1}]", v, f"must be a whole {what} number")
        k = v
        if not low <= k <= count:
            raise ValidationError(f"{name}[{i + 1}]", v, f"{what} {k} is off the structure "
                                  f"({what}s {low}..{count})")
        out.append(k)
    return tuple(out)


def _load(table: dict, base, mode: str) -> MovingLoad:
    _keys(table, {"kind", "positions", "magnitudes", "magnitude_range", "keep_base_loads"}, "load")
    layout = layout_of(base)
    kinds = layout.load_kinds
    kind = _choice("load.kind", table.get("kind", next(iter(kinds))), kinds)
    if "positions" not in table:
        raise ValidationError("load.positions", None, "is required: the modules or joints the "
                              'load visits (a list, "all" or {from = ..., to = ...})')
    positions = _indices("load.positions", table["positions"], layout.count(kinds[kind]),
                         kinds[kind])
    rng = None
    if "magnitude_range" in table:
        if mode != "random":
            raise ValidationError("load.magnitude_range", table["magnitude_range"],
                                  'applies only to sweep.mode = "random" (a grid takes magnitudes)')
        r = table["magnitude_range"]
        if not isinstance(r, list) or len(r) != 2:
            raise ValidationError("load.magnitude_range", r, "must be [low, high]")
        lo, hi = (finite(f"load.magnitude_range[{i + 1}]", v) for i, v in enumerate(r))
        if lo > hi:
            raise ValidationError("load.magnitude_range", r, "low must not exceed high")
        rng = (lo, hi)
        if "magnitudes" in table:
            raise ValidationError("load.magnitudes", table["magnitudes"],
                                  "give magnitudes or magnitude_range, not both")
    mags = table.get("magnitudes", [] if rng else None)
    if mags is None:
        raise ValidationError("load.magnitudes", None, "is required (a list of forces per "
                              "length or forces, positive down)")
    if not isinstance(mags, list) or (not mags and rng is None):
        raise ValidationError("load.magnitudes", mags, "must be a non-empty list of numbers")
    magnitudes = tuple(finite(f"load.magnitudes[{i + 1}]", v) for i, v in enumerate(mags))
    keep = _flag("load.keep_base_loads", table.get("keep_base_loads", False))
    return MovingLoad(kind, positions, magnitudes, rng, keep)


def _locks(table: dict, base, mode: str) -> LockTolerance:
    layout = layout_of(base)
    unit = layout.unit                       # "joint" (chain) or "connector" (mat)
    key = f"{unit}s"
    _keys(table, {key, "distribution", "tolerance", "relative", "truncate", "sides",
                  "samples"}, "locks")
    hinged_rigid = layout.lock_units()
    if not hinged_rigid:
        raise ValidationError("locks", table, f"the base case has no hinged-rigid {unit} whose "
                              "lock angles could vary")
    if table.get(key, "all") == "all":
        joints = tuple(hinged_rigid)
    elif unit == "joint":
        joints = _indices("locks.joints", table[key], base.n, "joint", low=2)
    else:
        joints = _indices("locks.connectors", table[key], base.edges.size, "connector")
    for i, j in enumerate(joints):
        if j not in hinged_rigid:
            raise ValidationError(f"locks.{key}[{i + 1}]", j, f"is not a hinged-rigid {unit} "
                                  f"of the base case (those are {hinged_rigid})")
    dist = _choice("locks.distribution", table.get("distribution", "normal"), DISTRIBUTIONS)
    tol = non_negative("locks.tolerance", table.get("tolerance", 0.0))
    relative = _flag("locks.relative", table.get("relative", False))
    truncate = positive("locks.truncate", table.get("truncate", 3.0))
    if "truncate" in table and dist != "normal":
        raise ValidationError("locks.truncate", table["truncate"],
                              'applies only to distribution = "normal"')
    sides = _choice("locks.sides", table.get("sides", "independent"), SIDES)
    samples = _whole("locks.samples", table.get("samples", 1), 1)
    if "samples" in table and mode == "random":
        raise ValidationError("locks.samples", table["samples"], 'applies only to sweep.mode = '
                              '"grid" (a random sweep draws new angles for every case)')
    reach = tol * (truncate if dist == "normal" else 1.0)
    nominal_pos, nominal_neg = layout.nominal_locks()
    for j in joints:
        for side, nominals in (("lock_positive", nominal_pos), ("lock_negative", nominal_neg)):
            nominal = float(nominals[layout.unit_slots([j])].min())
            low = nominal - reach * (nominal if relative else 1.0)
            if not low > 0:
                raise ValidationError("locks.tolerance", tol, f"could draw a {side} angle of "
                                      f"{low:.6g} <= 0 at {unit} {j} (nominal {nominal:g}, "
                                      f"{dist}{' truncated at %g sd' % truncate if dist == 'normal' else ''}"
                                      "): a lock angle must stay positive")
    return LockTolerance(joints, dist, tol, relative, truncate, sides, samples)


def from_dict(data: dict, base, base_options: dict | None = None,
              source: dict | None = None) -> Spec:
    """A Spec from the spec file's tables (``base`` already read: a chain Structure or a
    pontoon.model.mat.Mat); every rule checked."""
    from pontoon.solver import COEFFICIENTS, FORMULATIONS

    _keys(data, {"base", "load", "locks", "sweep"}, "spec")
    b = data.get("base", {})
    if not isinstance(b, dict):
        raise ValidationError("base", b, "must be a table")
    _keys(b, {"case", "pont_dat", "formulation", "coefficients"}, "base")
    layout = layout_of(base)
    if layout.kind == "chain" and base.symmetric_half:
        raise ValidationError("base.case", (source or {}).get("path", "structure"),
                              "is a symmetric half: a sweep moves one load and draws each "
                              "joint's lock angle, which a half would mirror; give the whole "
                              "structure")
    options = base_options or {}
    formulation = _choice("base.formulation", b.get("formulation", options.get(
        "formulation", "rigid-modules")), FORMULATIONS)
    coefficients = _choice("base.coefficients", b.get("coefficients", options.get(
        "coefficients", "derived")), COEFFICIENTS)
    if layout.kind == "chain" and formulation == "beams" and any(m.EI is None for m in base.modules):
        raise ValidationError("base.formulation", formulation, "needs module.EI in the base case")
    if layout.kind == "mat" and formulation != "rigid-modules":
        raise ValidationError("base.formulation", formulation, "a mat is solved with "
                              "'rigid-modules' (the beam formulation is for chains)")
    sw = data.get("sweep", {})
    if not isinstance(sw, dict):
        raise ValidationError("sweep", sw, "must be a table")
    _keys(sw, {"mode", "cases", "seed", "batch"}, "sweep")
    mode = _choice("sweep.mode", sw.get("mode", "grid"), MODES)
    if mode == "random":
        if "cases" not in sw:
            raise ValidationError("sweep.cases", None, 'is required with mode = "random"')
        cases = _whole("sweep.cases", sw["cases"], 1)
    elif "cases" in sw:
        raise ValidationError("sweep.cases", sw["cases"], 'applies only to mode = "random" (a '
                              "grid has positions x magnitudes x lock samples cases)")
    else:
        cases = 0
    seed = _whole("sweep.seed", sw.get("seed", 0), 0)
    batch = _whole("sweep.batch", sw.get("batch", 0), 0)
    if "load" not in data or not isinstance(data["load"], dict):
        raise ValidationError("load", data.get("load"), "a [load] table is required")
    load = _load(data["load"], base, mode)
    locks = None
    if "locks" in data:
        if not isinstance(data["locks"], dict):
            raise ValidationError("locks", data["locks"], "must be a table")
        locks = _locks(data["locks"], base, mode)
    return Spec(base, formulation, coefficients, load, locks, mode, cases, seed, batch,
                dict(source or {}))


def load_spec(path: str | Path) -> Spec:
    """Read and check a sweep spec file (TOML; docs/sweep.md).  The base case path is relative
    to the spec file's folder."""
    from pontoon.io.inputs import load_case, read_pont_dat, read_text

    path = Path(path)
    text = read_text("sweep spec", path).removeprefix("\ufeff")
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise ValidationError("sweep spec", str(path), f"is not valid TOML: {exc}") from None
    b = data.get("base")
    if not isinstance(b, dict):
        raise ValidationError("base", b, "a [base] table with case = FILE (or pont_dat = FILE) "
                              "is required")
    if ("case" in b) == ("pont_dat" in b):
        raise ValidationError("base", b, "must name exactly one of case (a TOML case file) and "
                              "pont_dat (a PONTOON PONT.DAT)")
    key = "case" if "case" in b else "pont_dat"
    if not isinstance(b[key], str) or not b[key]:
        raise ValidationError(f"base.{key}", b[key], "must be a file name")
    file = (path.parent / b[key]) if not Path(b[key]).is_absolute() else Path(b[key])
    if key == "case":
        base, options = load_case(file)
    else:
        base, options = read_pont_dat(file), {"formulation": "beams"}
    digest = hashlib.sha256(file.read_bytes()).hexdigest()
    return from_dict(data, base, options, {"path": str(file), "kind": key, "sha256": digest})
