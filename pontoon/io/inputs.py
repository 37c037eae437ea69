"""Reading structures: the project's TOML case file, PONTOON's PONT.DAT and the Fortran files.

The case file format is documented, with comments, in ``golden/reference/case-format.toml``;
the PONT.DAT layout is the one PONTINPUT1 writes (appendix F lines 92-107) and PONTOON reads (appendix G
lines 6-22); the Fortran parameter file holds L, B, D, T, D1, D2, L1, H, G, RO one per line and
the load file the 2*NP entries F(I) in kg (odd: force at a module centre, even: moment), which the
programs multiply by G (appendix A).
"""
from __future__ import annotations

import tomllib
from pathlib import Path

import numpy as np

from pontoon.errors import MISSING, ValidationError, finite, non_negative, number, positive
from pontoon.model import Connection, Kind, Loads, Module, Structure, Water
from pontoon.model.limits import check_modules

LOAD_KEYS = {"joint_forces": "joint", "joint_moments": "joint", "centre_forces": "module",
             "centre_moments": "module", "uniform": "module"}


def read_text(field: str, path: str | Path, encoding: str = "utf-8") -> str:
    """The text of the input file ``path``; ValidationError naming ``field`` when it cannot be read
    (missing, a directory, unreadable, not in ``encoding``)."""
    target = Path(path)
    if not target.exists():
        raise ValidationError(field, str(path), "does not exist")
    if target.is_dir():
        raise ValidationError(field, str(path), "is a directory, not a file")
    try:
        return target.read_text(encoding=encoding)
    except UnicodeDecodeError as exc:
        raise ValidationError(field, str(path), f"is not {encoding} text (byte {exc.start}: "
                              f"{exc.reason})") from None
    except OSError as exc:
        raise ValidationError(field, str(path), f"cannot be read: {exc.strerror or exc}") from None


def _table(data: dict, key: str, where: str) -> dict:
    value = data.get(key, {})
    if not isinstance(value, dict):
        raise ValidationError(where, value, "must be a table")
    return value


def _check_keys(table: dict, allowed: set, where: str) -> None:
    for key in table:
        if key not in allowed:
            raise ValidationError(f"{where}.{key}", table[key], f"is not a known key; "
                                  f"known: {sorted(allowed)}")


def _make(cls, table, where: str):
    """``cls(**table)`` with unknown and missing keys reported as a ValidationError."""
    import dataclasses
    if not isinstance(table, dict):
        raise ValidationError(where, table, "must be a table")
    fields = dataclasses.fields(cls)
    _check_keys(table, {f.name for f in fields}, where)
    required = [f.name for f in fields if f.default is dataclasses.MISSING
                and f.default_factory is dataclasses.MISSING]
    for name in required:
        if name not in table:
            raise ValidationError(f"{where}.{name}", MISSING, f"is required (a {where.split('[')[0]}"
                                  f" table gives {', '.join(required)})")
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
        if not (key.isascii() and key.isdigit()):     # int() would take "1_0" and "\u0663"
            raise ValidationError(f"loads.{name}", key, f"keys must be 1-based {LOAD_KEYS[name]} "
                                  "numbers written in the digits 0-9")
        i = int(key)
        if not 1 <= i <= count:
            raise ValidationError(f"loads.{name}[{i}]", value, f"{LOAD_KEYS[name]} {i} does not "
                                  f"exist (there are {count})")
        arr[i - 1] += finite(f"loads.{name}[{i}]", value)
    return arr


def _connection(table: dict, where: str) -> Connection:
    """The Connection a ``[connection]`` or ``[[joints]]`` table gives; errors name ``where``
    (``connection``, or ``joint 9`` for the ``[[joints]]`` entry whose index is 9)."""
    if not isinstance(table, dict):
        raise ValidationError(where, table, "must be a table")
    _check_keys(table, {"kind", "stiffness", "lock_positive", "lock_negative", "index"}, where)
    kind = Kind.parse(table.get("kind", "hinged"), f"{where}.kind")
    applies = {"stiffness": Kind.ELASTIC, "lock_positive": Kind.HINGED_RIGID,
               "lock_negative": Kind.HINGED_RIGID}
    for key, owner in applies.items():
        if key in table and kind != owner:
            raise ValidationError(f"{where}.{key}", table[key], f"applies only to kind = "
                                  f"'{owner.name.lower().replace('_', '-')}' (this joint is "
                                  f"'{kind.name.lower().replace('_', '-')}')")
    required = {Kind.ELASTIC: ["stiffness"], Kind.HINGED_RIGID: ["lock_positive"]}.get(kind, [])
    for key in required:
        if key not in table:
            raise ValidationError(f"{where}.{key}", MISSING, f"is required for kind = "
                                  f"'{kind.name.lower().replace('_', '-')}'" + (
                                      " (lock_negative defaults to it)" if key == "lock_positive"
                                      else ""))
    return _renamed(lambda: Connection(kind, table.get("stiffness"), table.get("lock_positive"),
                                       table.get("lock_negative", table.get("lock_positive"))),
                    {f"connection.{k}": f"{where}.{k}" for k in applies})


def load_case(path: str | Path) -> tuple[Structure, dict]:
    """A Structure and the ``[solve]`` options from a TOML case file (a Mat, when the file has a
    ``[mat]`` table: pontoon.io.mat_case)."""
    text = read_text("case file", path).removeprefix("\ufeff")   # a byte-order mark is no error
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise ValidationError("case file", str(path), f"is not valid TOML: {exc}") from None
    if "mat" in data:                       # rows x columns of modules: pontoon.io.mat_case
        from pontoon.io.mat_case import mat_from_case
        return mat_from_case(data)
    _check_keys(data, {"water", "module", "modules", "structure", "connection", "joints",
                       "loads", "solve"}, "case")
    water = _make(Water, data.get("water", {}), "water")
    st = _table(data, "structure", "structure")
    _check_keys(st, {"modules", "gap", "symmetric_half"}, "structure")
    if "modules" in data and "module" in data:
        raise ValidationError("case.module", data["module"], "give either a [module] table or a "
                              "[[modules]] list, not both")
    if "modules" in data:
        listed = data["modules"]
        if not isinstance(listed, list) or not listed:
            raise ValidationError("modules", listed, "must be a non-empty list of tables "
                                  "([[modules]], one per module)")
        check_modules("modules", len(listed))
        modules = [_make(Module, m, f"modules[{i + 1}]") for i, m in enumerate(listed)]
        if "modules" in st and st["modules"] != len(modules):
            raise ValidationError("structure.modules", st["modules"], f"must equal the number "
                                  f"of [[modules]] tables {len(modules)} (or be left out)")
    elif "module" in data:
        module = _make(Module, data["module"], "module")
        count = st.get("modules")
        if isinstance(count, bool) or not isinstance(count, int) or count < 1:
            raise ValidationError("structure.modules", MISSING if count is None else count,
                                  "must be a positive integer (the number of copies of [module])")
        modules = [module] * check_modules("structure.modules", count)
    else:
        raise ValidationError("case.module", None, "a [module] table or [[modules]] list is required")
    n = len(modules)
    default = _connection(data.get("connection", {}), "connection")
    connections = [default] * (n - 1)
    joints = data.get("joints", [])
    if not isinstance(joints, list):
        raise ValidationError("joints", joints, "must be a list of tables ([[joints]])")
    seen: dict[int, int] = {}
    for k, joint in enumerate(joints):
        if not isinstance(joint, dict):
            raise ValidationError(f"joints[{k + 1}]", joint, "must be a table")
        j = joint.get("index")
        if isinstance(j, bool) or not isinstance(j, int) or not 2 <= j <= n:
            raise ValidationError(f"joints[{k + 1}].index", j, f"must be an interior joint 2..{n}")
        if j in seen:
            raise ValidationError(f"joints[{k + 1}].index", j, f"is given twice (also "
                                  f"joints[{seen[j]}])")
        seen[j] = k + 1
        connections[j - 2] = _connection(joint, f"joint {j}")
    ld = _table(data, "loads", "loads")
    _check_keys(ld, set(LOAD_KEYS), "loads")
    loads = Loads(n, **{name: _load_array(name, spec, n) for name, spec in ld.items()})
    half = st.get("symmetric_half", False)
    if not isinstance(half, bool):
        raise ValidationError("structure.symmetric_half", half, "must be true or false")
    structure = Structure(modules, connections, loads, water, st.get("gap", 0.0), half)
    options = _table(data, "solve", "solve")
    _check_keys(options, {"formulation", "coefficients"}, "solve")
    from pontoon.solver import COEFFICIENTS, FORMULATIONS
    for key, allowed in (("formulation", FORMULATIONS), ("coefficients", COEFFICIENTS)):
        if key in options and options[key] not in allowed:
            raise ValidationError(f"solve.{key}", options[key], f"must be one of {list(allowed)}")
    return structure, options


def read_pont_dat(path: str | Path) -> Structure:
    """PONTOON's input file (appendix G lines 6-22) as a Structure: :mod:`pontoon.io.pont_dat`."""
    from pontoon.io.pont_dat import read_pont_dat as from_text
    return from_text(read_text("PONT.DAT", path, "latin-1"))


def _one_a_line(field: str, path: str | Path) -> list[str]:
    """The values of a Fortran parameter or load file, one a line as the programs read them: each
    value has its own list-directed ``READ(10,*) L`` / ``READ(11,*) F(I)`` (appendix A), which
    takes the first item of a line and skips the rest, so a second value on a line would be lost
    by the original and is an error here.  Blank lines are skipped, as list-directed READ does."""
    values = []
    for k, line in enumerate(read_text(field, path).splitlines(), start=1):
        items = line.replace(",", " ").split()
        if len(items) > 1:
            raise ValidationError(f"{field} line {k}", line.strip(), "must hold one value (the "
                                  "Fortran programs READ one value a line and skip the rest)")
        values += items
    return values


def read_fortran(params: str | Path, loads: str | Path, pontoons: int, connection: str,
                 ke: float | None = None, EI: float | None = None) -> Structure:
    """The Fortran programs' parameter and load files (appendices A-E), same units: loads in kg
    times G.  hinged-rigid locks at EP = 2 (D1 - D2) / H both ways (ELASTIC, RIGID1, RIGID2)."""
    names = ["L", "B", "D", "T", "D1", "D2", "L1", "H", "G", "RO"]
    values = _one_a_line("PARAMS", params)
    if len(values) != 10:
        raise ValidationError("PARAMS", len(values), f"must hold exactly the 10 values {names}, "
                              "one a line")
    # every value within the input range before any arithmetic (pontoon/model/limits.py): a
    # load of 1e308 times G overflowed in numpy with a RuntimeWarning (found by the fuzz)
    p = {k: finite(f"PARAMS {k}", number(f"PARAMS {k}", v)) for k, v in zip(names, values)}
    if isinstance(pontoons, bool) or not isinstance(pontoons, (int, np.integer)) or pontoons < 1:
        raise ValidationError("--pontoons", pontoons, "must be a positive integer")
    check_modules("--pontoons", pontoons, "pontoons")
    f = np.array([finite(f"LOADS F({i + 1})", number(f"LOADS F({i + 1})", v)) for i, v in
                  enumerate(_one_a_line("LOADS", loads))])
    if len(f) != 2 * pontoons:
        raise ValidationError("LOADS", len(f), f"must hold 2*NP = {2 * pontoons} values for "
                              f"--pontoons {pontoons} (force and moment per pontoon)")
    f = f * p["G"]
    for i, v in enumerate(f):           # the programs multiply each load by G (appendix A)
        finite(f"LOADS F({i + 1}) * PARAMS G", v)
    kind = Kind.parse(connection, "--connection")
    if ke is not None and kind != Kind.ELASTIC:
        raise ValidationError("--ke", ke, "applies only to --connection elastic")
    conn = {Kind.HINGED: Connection.hinged(), Kind.RIGID: Connection.rigid()}.get(kind)
    if kind == Kind.ELASTIC:
        if ke is None:
            raise ValidationError("--ke", None, "is required with --connection elastic")
        conn = _renamed(lambda: Connection.elastic(ke), {"connection.stiffness": "--ke"})
    if kind == Kind.HINGED_RIGID:
        positive("PARAMS H", p["H"])
        ep = 2 * (p["D1"] - p["D2"]) / p["H"]
        if not ep > 0:
            raise ValidationError("PARAMS D1, D2, H", (p["D1"], p["D2"], p["H"]),
                                  "must give a positive lock angle 2*(D1-D2)/H")
        conn = Connection.hinged_rigid(ep)
    water = _renamed(lambda: Water(positive("PARAMS RO", p["RO"]), positive("PARAMS G", p["G"])),
                     FORTRAN_FIELDS)
    non_negative("PARAMS L1", p["L1"])
    n = int(pontoons)

    def build() -> Structure:
        module = Module(p["L"], p["B"], p["D"], p["T"], EI=EI)
        return Structure([module] * n, [conn] * (n - 1),
                         Loads(n, centre_forces=f[0::2], centre_moments=f[1::2]), water, p["L1"])
    return _renamed(build, FORTRAN_FIELDS)


FORTRAN_FIELDS = {"module.length": "PARAMS L", "module.breadth": "PARAMS B",
                  "module.height": "PARAMS D", "module.draft": "PARAMS T", "module.EI": "--ei",
                  "structure.gap": "PARAMS L1", "water.density*water.g": "PARAMS RO*G"}


def _renamed(make, names: dict[str, str]):
    """``make()``, with the model's field names in a ValidationError replaced by the names the
    input file uses (``module.length`` -> ``PARAMS L``), so that the message points into the file."""
    try:
        return make()
    except ValidationError as exc:
        if exc.field in names:
            raise ValidationError(names[exc.field], exc.value, exc.rule) from None
        raise
