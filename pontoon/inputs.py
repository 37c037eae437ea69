"""Reading structures: the project's TOML case file, PONTOON's PONT.DAT and the Fortran files.

The case file format is documented, with comments, in ``golden/reference/case-format.toml``;
the PONT.DAT layout is the one PONTINPUT1 writes (appendix F lines 92-107) and PONTOON reads (appendix G
lines 6-22); the Fortran parameter file holds L, B, D, T, D1, D2, L1, H, G, RO one per line and
the load file the 2*NP entries F(I) in kg (odd: force at a module centre, even: moment), which the
programs multiply by G (appendix A).
"""
from __future__ import annotations

import re
import tomllib
from pathlib import Path

import numpy as np

from .errors import ValidationError, finite, positive
from .model import Connection, Kind, Loads, Module, Structure, Water

LOAD_KEYS = {"joint_forces": "joint", "joint_moments": "joint", "centre_forces": "module",
             "centre_moments": "module", "uniform": "module"}


def _check_keys(table: dict, allowed: set, where: str) -> None:
    for key in table:
        if key not in allowed:
            raise ValidationError(f"{where}.{key}", table[key], f"is not a known key; "
                                  f"known: {sorted(allowed)}")


def _make(cls, table, where: str):
    """``cls(**table)`` with unknown keys reported as a ValidationError."""
    import dataclasses
    if not isinstance(table, dict):
        raise ValidationError(where, table, "must be a table")
    _check_keys(table, {f.name for f in dataclasses.fields(cls)}, where)
    return cls(**table)


def _load_array(name: str, spec, n: int) -> np.ndarray:
    count = n + 1 if LOAD_KEYS[name] == "joint" else n
    if isinstance(spec, list):
        if len(spec) != count:
            raise ValidationError(f"loads.{name}", spec, f"must list {count} values")
        return np.array([finite(f"loads.{name}[{i + 1}]", v) for i, v in enumerate(spec)])
    if not isinstance(spec, dict):
        raise ValidationError(f"loads.{name}", spec, "must be a list or a table index = value")
    arr = np.zeros(count)
    for key, value in spec.items():
        try:
            i = int(key)
        except ValueError:
            raise ValidationError(f"loads.{name}", key, "keys must be 1-based indices") from None
        if not 1 <= i <= count:
            raise ValidationError(f"loads.{name}[{i}]", value, f"{LOAD_KEYS[name]} {i} does not "
                                  f"exist (there are {count})")
        arr[i - 1] += finite(f"loads.{name}[{i}]", value)
    return arr


def _connection(table: dict, where: str) -> Connection:
    _check_keys(table, {"kind", "stiffness", "lock_positive", "lock_negative", "index"}, where)
    kind = Kind.parse(table.get("kind", "hinged"), f"{where}.kind")
    return Connection(kind, table.get("stiffness"), table.get("lock_positive"),
                      table.get("lock_negative", table.get("lock_positive")))


def load_case(path: str | Path) -> tuple[Structure, dict]:
    """A Structure and the ``[solve]`` options from a TOML case file."""
    try:
        data = tomllib.loads(Path(path).read_text())
    except tomllib.TOMLDecodeError as exc:
        raise ValidationError("case file", str(path), f"is not valid TOML: {exc}") from None
    _check_keys(data, {"water", "module", "modules", "structure", "connection", "joints",
                       "loads", "solve"}, "case")
    water = _make(Water, data.get("water", {}), "water")
    st = data.get("structure", {})
    _check_keys(st, {"modules", "gap", "symmetric_half"}, "structure")
    if "modules" in data:
        modules = [_make(Module, m, f"modules[{i + 1}]") for i, m in enumerate(data["modules"])]
    elif "module" in data:
        module = _make(Module, data["module"], "module")
        count = st.get("modules")
        if not isinstance(count, int) or count < 1:
            raise ValidationError("structure.modules", count, "must be a positive integer "
                                  "(the number of copies of [module])")
        modules = [module] * count
    else:
        raise ValidationError("case.module", None, "a [module] table or [[modules]] list is required")
    n = len(modules)
    default = _connection(data.get("connection", {}), "connection")
    connections = [default] * (n - 1)
    for k, joint in enumerate(data.get("joints", [])):
        j = joint.get("index")
        if not isinstance(j, int) or not 2 <= j <= n:
            raise ValidationError(f"joints[{k + 1}].index", j, f"must be an interior joint 2..{n}")
        connections[j - 2] = _connection(joint, f"joints[{k + 1}]")
    ld = data.get("loads", {})
    _check_keys(ld, set(LOAD_KEYS), "loads")
    loads = Loads(n, **{name: _load_array(name, spec, n) for name, spec in ld.items()})
    structure = Structure(modules, connections, loads, water, st.get("gap", 0.0),
                          bool(st.get("symmetric_half", False)))
    options = data.get("solve", {})
    _check_keys(options, {"formulation", "coefficients"}, "solve")
    return structure, options


_NUMBER = re.compile(r"^\s*([+-]?(\d+\.?\d*|\.\d+)([eEdD][+-]?\d+)?)")


def _val(line: str, what: str) -> float:
    """GW-BASIC VAL: the leading number of ``line`` (blanks ignored); error if there is none."""
    m = _NUMBER.match(line.replace(" ", "") if line.strip() else line)
    if not m:
        raise ValidationError(f"PONT.DAT {what}", line.rstrip(), "must start with a number")
    return float(m.group(1).replace("D", "E").replace("d", "e"))


def read_pont_dat(path: str | Path) -> Structure:
    """PONTOON's input (appendix G lines 6-22) as a Structure; K enters as Water(1, 1) and a
    breadth equal to K, so that rho g b = K."""
    lines = [ln for ln in Path(path).read_text(encoding="latin-1").splitlines()]
    pos = 0

    def nxt(what: str) -> float:
        nonlocal pos
        while pos < len(lines) and not lines[pos].strip():
            pos += 1
        if pos >= len(lines):
            raise ValidationError(f"PONT.DAT {what}", "end of file", "is missing")
        pos += 1
        return _val(lines[pos - 1], what)

    m0 = int(nxt("M0 (structure type)"))
    if m0 not in (1, 2, 3):
        raise ValidationError("PONT.DAT M0", m0, "must be 1 (symmetric), 2 (any) or 3 (continuous)")
    N = int(nxt("N (number of joints)"))
    if N < 2:
        raise ValidationError("PONT.DAT N", N, "must be at least 2 joints")
    ee = nxt("E")
    ai = [nxt("I")] * (N - 1) if int(nxt("M2")) == 1 else [nxt(f"I({i + 1})") for i in range(N - 1)]
    kk = [nxt("K")] * (N - 1) if int(nxt("M3")) == 1 else [nxt(f"K({i + 1})") for i in range(N - 1)]
    t1, t2, L = abs(nxt("T1")), abs(nxt("T2")), abs(nxt("L"))
    while pos < len(lines) and not lines[pos].strip():
        pos += 1
    codes = [int(float(x)) for x in lines[pos].replace(",", " ").split()[:5]]
    if len(codes) != 5:
        raise ValidationError("PONT.DAT load codes", lines[pos], "must hold M6 M7 M8 M9 M10")
    pos += 2  # the codes line and the '; Load-Codes' comment line
    m6, m7, m8, m9, m10 = codes
    P = np.zeros(N - 1)
    if m9 == 1:
        P[:] = nxt("P")
    if m10 == 1:
        P = np.array([nxt(f"P({i + 1})") for i in range(N - 1)])
    AF = np.array([nxt(f"F({i + 1})") for i in range(N)]) if m7 == 1 else np.zeros(N)
    M = np.array([nxt(f"M({i + 1})") for i in range(N)]) if m8 == 1 else np.zeros(N)
    n = N - 1
    modules = [Module(L, positive(f"PONT.DAT K({i + 1})", kk[i]), 1.0, 1.0,
                      EI=positive(f"PONT.DAT E*I({i + 1})", ee * ai[i])) for i in range(n)]
    half = m0 == 1
    jf, jm, cf = AF.copy(), M.copy(), np.zeros(n)
    if half:
        # a moment on the axis acts on a rotation held at 0 (PONTOON: the unreduced last row,
        # QUIRK 2): it has no effect, and it is dropped
        cf[-1], jf[-1], jm[-1] = 2 * AF[-1], 0.0, 0.0   # the axis joint: half the centre load
    if m0 == 3:
        conn = Connection.rigid()
    else:
        for name, t in (("T1", t1), ("T2", t2)):
            if not t > 0:
                raise ValidationError(f"PONT.DAT {name}", t, "lock angle must be positive")
        conn = Connection.hinged_rigid(t1, t2)
    return Structure(modules, [conn] * (n - 1), Loads(n, jf, jm, cf, None, P), Water(1.0, 1.0),
                     0.0, half)


def read_fortran(params: str | Path, loads: str | Path, pontoons: int, connection: str,
                 ke: float | None = None, EI: float | None = None) -> Structure:
    """The Fortran programs' parameter and load files (appendices A-E), same units: loads in kg
    times G.  hinged-rigid locks at EP = 2 (D1 - D2) / H both ways (ELASTIC, RIGID1, RIGID2)."""
    names = ["L", "B", "D", "T", "D1", "D2", "L1", "H", "G", "RO"]
    values = Path(params).read_text().replace(",", " ").split()
    if len(values) < 10:
        raise ValidationError("PARAMS", len(values), f"must hold the 10 values {names}")
    p = {k: finite(f"PARAMS {k}", v.replace("D", "E")) for k, v in zip(names, values)}
    if int(pontoons) != pontoons or pontoons < 1:
        raise ValidationError("--pontoons", pontoons, "must be a positive integer")
    f = np.array([finite(f"LOADS F({i + 1})", v) for i, v in
                  enumerate(Path(loads).read_text().replace(",", " ").split())])
    if len(f) < 2 * pontoons:
        raise ValidationError("LOADS", len(f), f"must hold 2*NP = {2 * pontoons} values")
    f = f[: 2 * pontoons] * p["G"]
    kind = Kind.parse(connection, "--connection")
    ep = 2 * (p["D1"] - p["D2"]) / p["H"]
    conn = {Kind.HINGED: Connection.hinged(), Kind.RIGID: Connection.rigid()}.get(kind)
    if kind == Kind.ELASTIC:
        if ke is None:
            raise ValidationError("--ke", None, "is required with --connection elastic")
        conn = Connection.elastic(ke)
    if kind == Kind.HINGED_RIGID:
        if not ep > 0:
            raise ValidationError("PARAMS D1, D2, H", (p["D1"], p["D2"], p["H"]),
                                  "must give a positive lock angle 2*(D1-D2)/H")
        conn = Connection.hinged_rigid(ep)
    module = Module(p["L"], p["B"], p["D"], p["T"], EI=EI)
    n = int(pontoons)
    return Structure([module] * n, [conn] * (n - 1),
                     Loads(n, centre_forces=f[0::2], centre_moments=f[1::2]),
                     Water(positive("PARAMS RO", p["RO"]), positive("PARAMS G", p["G"])), p["L1"])
