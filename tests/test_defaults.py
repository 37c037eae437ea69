"""Each public default is the one its documentation states: a call or a file without the
argument gives what the documented value gives (or the documented value itself), so a changed
default fails here.  The documented values are read from docs/sweep.md's tables, the thesis
(Table 2, section 4.1.10.1) or the function's own docstring, never from the code under test."""
from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[1]
TABLE1 = ROOT / "golden" / "reference" / "cases" / "table1_hinged_rigid.toml"


def _default_cells(doc: str, section: str) -> dict[str, str]:
    """The 'default' column (the third) of the table under the heading starting
    ``### `[section]` `` of ``docs/<doc>``: key -> the cell as written."""
    text = (ROOT / "docs" / doc).read_text()
    start = text.index(f"### `[{section}]`")
    out = {}
    for line in text[start:].splitlines()[1:]:
        if line.startswith("### "):
            break
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) >= 4 and cells[0].startswith("`"):
            out[cells[0].strip("`")] = cells[2]
    return out


def _documented_defaults(section: str) -> dict[str, str]:
    """docs/sweep.md's defaults: key -> the first `code` span of its default cell ('' when the
    cell has none)."""
    out = {}
    for key, cell in _default_cells("sweep.md", section).items():
        code = re.findall(r"`([^`]*)`", cell)
        out[key] = code[0] if code else ""
    return out


def _spec(tmp_path, text: str):
    from pontoon.sweep import load_spec
    path = tmp_path / "spec.toml"
    path.write_text(text)
    return load_spec(path)


MINIMAL = f"""[base]
case = "{TABLE1}"
[load]
positions = [1, 5]
magnitudes = [10.0]
[locks]
"""


def test_a_sweep_spec_without_optional_keys_takes_the_defaults_docs_sweep_md_states(tmp_path):
    spec = _spec(tmp_path, MINIMAL)
    load, locks, sweep = (_documented_defaults(s) for s in ("load", "locks", "sweep"))
    assert spec.load.kind == load["kind"] == "uniform"
    assert spec.load.keep_base_loads is (load["keep_base_loads"] == "true")
    assert locks["joints"] == '"all"'
    assert spec.locks.joints == tuple(range(2, 10))        # Table 1's chain: joints 2..9
    assert spec.locks.distribution == locks["distribution"]
    assert spec.locks.tolerance == float(locks["tolerance"])
    assert spec.locks.relative is (locks["relative"] == "true")
    assert spec.locks.truncate == float(locks["truncate"])
    assert spec.locks.sides == locks["sides"]
    assert spec.locks.samples == int(locks["samples"])
    assert spec.mode == sweep["mode"]
    assert spec.seed == int(sweep["seed"]) and spec.batch == int(sweep["batch"])
    assert spec.formulation == "rigid-modules" and spec.coefficients == "derived"


def test_the_sweep_dataclasses_default_as_the_spec_file_does(tmp_path):
    """Built from Python without the optional fields, a LockTolerance, a MovingLoad and a Spec
    are the ones a spec file without those keys gives."""
    from pontoon.sweep.spec import LockTolerance, MovingLoad, Spec
    read = _spec(tmp_path, MINIMAL)
    assert LockTolerance(joints=read.locks.joints) == read.locks
    assert MovingLoad("uniform", (1, 5), (10.0,)) == read.load
    built = Spec(read.base, "rigid-modules", "derived", read.load)
    assert (built.locks, built.mode, built.cases, built.seed, built.batch) == \
        (None, read.mode, 0, read.seed, read.batch)


def test_a_mat_sweep_s_load_kind_defaults_to_a_centre_force():
    """docs/sweep.md: `kind` defaults to `uniform`, for a mat to `centre_force`."""
    from pontoon.model import Module
    from pontoon.model.mat import Mat
    from pontoon.sweep import from_dict
    mat = Mat.grid(2, 2, Module(0.6, 0.28, 0.2, 0.03))
    spec = from_dict({"load": {"positions": [1], "magnitudes": [1.0]}}, mat)
    assert re.search(r"\(a mat: `(\w+)`\)", (ROOT / "docs" / "sweep.md").read_text())[1] == \
        spec.load.kind == "centre_force"


def _guide_defaults(section: str) -> dict[str, str]:
    """docs/user-guide.md's defaults: key -> the cell as written."""
    return _default_cells("user-guide.md", section)


def test_a_case_file_with_only_the_required_keys_takes_the_user_guide_s_defaults(tmp_path):
    """docs/user-guide.md: [water] density 1000.0 and g 9.81, [structure] gap 0.0 and
    symmetric_half false, [connection] kind "hinged" and lock_negative = lock_positive, [loads]
    all zero, [solve] formulation rigid-modules and coefficients derived."""
    from pontoon.io.inputs import load_case
    from pontoon.model import Water
    water, st, con = (_guide_defaults(s) for s in ("water", "structure", "connection"))
    case = tmp_path / "case.toml"
    case.write_text("[module]\nlength = 0.6\nbreadth = 0.28\nheight = 0.2\ndraft = 0.03\n"
                    "[structure]\nmodules = 3\n")
    structure, options = load_case(case)
    assert structure.water == Water(float(water["density"]), float(water["g"]))
    assert structure.gap == float(st["gap"])
    assert structure.symmetric_half is (st["symmetric_half"] == "true")
    assert [c.kind.name.lower() for c in structure.connections] == [con["kind"].strip('`"')] * 2
    loads = structure.loads
    for name in ("joint_forces", "joint_moments", "centre_forces", "centre_moments", "uniform"):
        assert not np.any(getattr(loads, name) if getattr(loads, name) is not None else 0), name
    assert options == {}
    case.write_text(case.read_text() + '[connection]\nkind = "hinged-rigid"\nlock_positive = 0.02\n')
    assert con["lock_negative"] == "`lock_positive`"
    structure, _ = load_case(case)
    assert {(c.lock_positive, c.lock_negative) for c in structure.connections} == {(0.02, 0.02)}


def test_a_uniform_structure_is_whole_and_without_gaps_by_default():
    """Structure.uniform defaults as the case file does (docs/user-guide.md [structure])."""
    from pontoon.model import Connection, Loads, Module
    from pontoon.model.structure import Structure
    st = _guide_defaults("structure")
    m = Module(0.6, 0.28, 0.2, 0.03)
    s = Structure.uniform(m, 3, Connection("hinged"), Loads(3))
    assert (s.gap, s.symmetric_half) == (float(st["gap"]), st["symmetric_half"] == "true")


def test_a_mat_grid_has_no_gaps_by_default():
    from pontoon.model import Module
    from pontoon.model.mat import Mat
    m = Module(0.6, 0.28, 0.2, 0.03)
    assert Mat.grid(2, 3, m).gap == 0.0 == Mat.grid(2, 3, m, gap=0.0).gap


def test_largest_compares_magnitudes_by_default():
    """pontoon.io.summary.largest: ``absolute`` defaults to True (the summary names the largest
    |moment|, the sign aside)."""
    from pontoon.io.summary import largest
    v = np.array([1.0, -5.0, 4.0])
    assert largest(v) == [1] == largest(v, absolute=True)
    assert largest(v, absolute=False) == [2]


def test_the_section_4_1_10_1_pont_dat_has_the_thesis_foundation_stiffness_by_default():
    """K = 1000 kg/m^3 x b (Table 2: b = 0.28 m) = 280 kgf/m per m; EI the docstring's 17000."""
    from golden import tables
    from symbolic.effect import section_4_1_10_1_dat
    breadth = float(next(r.value for r in tables.rows() if (r.table, r.key) == (2, "width")))
    fields = section_4_1_10_1_dat().split("\r\n")
    assert float(fields[6]) == pytest.approx(1000 * breadth) == 280.0
    assert float(fields[2]) == 17000.0
    assert section_4_1_10_1_dat() == section_4_1_10_1_dat(ei=17000.0, k=280.0)


def test_the_checks_use_their_documented_tolerances_by_default():
    """pontoon.checks.solution: vertical equilibrium to 1e-9 of the load, the joint conditions
    to 1e-7 (their signatures' documented values); pontoon.checks.end_state to 1e-7."""
    from pontoon.checks.end_state import check_end_state
    from pontoon.checks.solution import joint_conditions, vertical_equilibrium
    from pontoon.io.inputs import load_case
    from pontoon.solver import solve
    structure, _ = load_case(TABLE1)
    result = solve(structure)
    assert vertical_equilibrium(structure, result).tol == 1e-9
    assert joint_conditions(structure, result).tol == 1e-7
    assert check_end_state(structure, result).tol == 1e-7


def test_solve_keeps_every_step_by_default():
    from pontoon.io.inputs import load_case
    from pontoon.solver import solve
    structure, _ = load_case(TABLE1)
    kept, dropped = solve(structure), solve(structure, keep_steps=False)
    assert len(kept.events) > 1 and len(dropped.steps) == 1 < len(kept.steps)


def _same(a, b) -> bool:
    """Two solution dataclasses with equal arrays."""
    from dataclasses import fields
    return all(np.array_equal(getattr(a, f.name), getattr(b, f.name)) for f in fields(a))


def test_a_formulation_solves_for_the_whole_load_by_default():
    """RigidModules.solve / .fields: ``load_factor`` 1.0 (the loads as given), so a call without
    it is the call with 1.0 and not the one with 0.5.  (BeamModules.solve alike is left out: its
    first solve costs 9 s of set-up.)"""
    from pontoon.formulations.rigid import RigidModules
    from pontoon.model.states import FREE
    from pontoon.model import Connection, Loads, Module
    from pontoon.model.structure import Structure
    structure = Structure.uniform(Module(0.6, 0.28, 0.2, 0.03), 4,
                                  Connection("elastic", stiffness=30.0),
                                  Loads(4, centre_forces=[0.0, 2.0, 0.0, 1.0]))
    n = structure.n
    free, zero = np.full(n + 1, FREE), np.zeros(n + 1)
    rigid = RigidModules(structure)
    whole = rigid.solve(free, zero, zero)
    assert _same(whole, rigid.solve(free, zero, zero, load_factor=1.0))
    assert not _same(whole, rigid.solve(free, zero, zero, load_factor=0.5))
    s = rigid.solve(free, zero, zero)
    assert _same(rigid.fields(s.w, s.mu), rigid.fields(s.w, s.mu, 1.0))
    assert not _same(rigid.fields(s.w, s.mu), rigid.fields(s.w, s.mu, 0.5))


def test_a_mat_model_solves_for_the_whole_load_by_default():
    """RigidMat.solve / .forces and mat_statics.connector_forces / side_resultants:
    ``load_factor`` 1.0; RigidMat.forces draws no null-space probes by default."""
    from pontoon.formulations import mat_statics
    from pontoon.formulations.rigid_mat import RigidMat
    from pontoon.model import Module
    from pontoon.model.mat import Mat, MatConnection
    from pontoon.model.mat_loads import MatLoads
    from pontoon.model.states import FREE
    m = Module(0.6, 0.28, 0.2, 0.03)
    loads = MatLoads(4, force=[9.81, 0.0, 0.0, 0.0])
    mat = Mat.grid(2, 2, m, MatConnection("elastic", stiffness=50.0),
                   MatConnection("hinged"), loads=loads)
    model = RigidMat(mat)
    slots = 2 * len(mat.edges.a)
    free, comp = np.full(slots, FREE), np.full(slots, 1 / 50.0)
    whole = model.solve(free, comp)
    assert _same(whole, model.solve(free, comp, 1.0))
    assert not _same(whole, model.solve(free, comp, 0.5))
    u = np.concatenate([whole.heave, whole.pitch, whole.roll])
    f1, f2 = model.forces(u, free, comp), model.forces(u, free, comp, 1.0, 0)
    assert all(np.array_equal(a, b) for a, b in zip(f1, f2)) and f1[2].shape[0] == 0
    c1 = mat_statics.connector_forces(model, u, free, comp)
    assert all(np.array_equal(a, b) for a, b in
               zip(c1, mat_statics.connector_forces(model, u, free, comp, 1.0)))
    assert mat_statics.side_resultants(model, u, 0, 0) == \
        mat_statics.side_resultants(model, u, 0, 0, 1.0) != \
        mat_statics.side_resultants(model, u, 0, 0, 0.5)


def test_rigid_mat_forces_draw_no_null_space_probes_by_default():
    """RigidMat.forces: ``probes`` 0.  A 2 x 2 mat rigid all round is a locked loop (its
    multipliers are not all fixed by statics), where probes would be drawn if asked for."""
    from pontoon.formulations.rigid_mat import RigidMat
    from pontoon.model import Module
    from pontoon.model.mat import Mat, MatConnection
    from pontoon.model.mat_loads import MatLoads
    from pontoon.model.states import LOCKED
    mat = Mat.grid(2, 2, Module(0.6, 0.28, 0.2, 0.03), MatConnection("rigid"),
                   MatConnection("rigid"), loads=MatLoads(4, force=[9.81, 0.0, 0.0, 0.0]))
    model = RigidMat(mat)
    mode, comp = np.full(2 * len(mat.edges.a), LOCKED), np.zeros(2 * len(mat.edges.a))
    s = model.solve(mode, comp)
    u = np.concatenate([s.heave, s.pitch, s.roll])
    assert model.forces(u, mode, comp)[2].shape[0] == 0
    assert model.forces(u, mode, comp, 1.0, 2)[2].shape[0] == 2


def test_files_and_folders_get_the_usual_mode_by_default():
    """pontoon.io.atomic.usual_mode: a file's 0666 less the umask unless ``folder``."""
    import os

    from pontoon.io.atomic import usual_mode
    mask = os.umask(0o022)
    try:
        assert usual_mode() == 0o644 == usual_mode(folder=False)
        assert usual_mode(folder=True) == 0o755
    finally:
        os.umask(mask)


def test_fortran_cond_symmetrises_by_default():
    """symbolic.constraints.fortran_cond: ``symmetrize=True`` is COND of HINGE, ELASTIC and RIGID
    (its docstring); without the copies (RIGID1/2) the result differs on a generic matrix."""
    import sympy as sp

    from symbolic.constraints import fortran_cond
    K = sp.Matrix(6, 6, lambda r, c: sp.Integer(1 + r + c) if r != c else sp.Integer(20 + r))
    p = sp.Matrix(6, 1, lambda r, c: sp.Integer(r + 1))
    args = (K, p, 1, sp.Rational(1, 3), sp.Rational(-1, 2), 1, sp.Rational(1, 5))
    default = fortran_cond(*args)
    assert default == fortran_cond(*args, symmetrize=True) != fortran_cond(*args, symmetrize=False)


def test_unconditional_terms_by_default():
    """pontoon.formulations.system.Terms.of / .vector: without ``conditions`` every entry
    applies whatever the joint states (slot -1, mask ALWAYS)."""
    from pontoon.formulations.system import ALWAYS, Terms
    t = Terms.of([0, 1], [1, 0], [2.0, 3.0], (2, 2))
    assert (t.slot == -1).all() and (t.mask == ALWAYS).all()
    v = Terms.vector([0, 1], [2.0, 3.0], 2)
    assert (v.slot == -1).all() and (v.mask == ALWAYS).all() and v.shape == (2, 1)
