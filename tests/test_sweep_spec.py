"""`pontoon sweep` specs: a bad spec is refused with one line (field, value, rule) and exit 2
before any case runs (the --out folder is not even created); the cases a spec stands for
(grid enumeration, seeded lock-angle draws within their tolerance)."""
from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pytest

from pontoon.cli import main
from pontoon.sweep import cases, load_spec

ROOT = Path(__file__).resolve().parents[1]
TABLE1 = ROOT / "golden" / "reference" / "cases" / "table1_hinged_rigid.toml"
HALF = ROOT / "golden" / "reference" / "cases" / "appendix_h_beams_derived.toml"
MIXED = ROOT / "golden" / "reference" / "cases" / "mixed_rigid_modules.toml"

GOOD = f"""[base]
case = "{TABLE1}"
[load]
kind = "centre_force"
positions = [1, 5, 9]
magnitudes = [147.15]
[locks]
distribution = "normal"
tolerance = 0.001
samples = 4
"""


def write(tmp_path: Path, text: str) -> Path:
    p = tmp_path / "spec.toml"
    p.write_text(text)
    return p


def refused(tmp_path, capsys, text: str) -> str:
    out = tmp_path / "out"
    assert main(["sweep", str(write(tmp_path, text)), "--out", str(out), "--in-process"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith("pontoon sweep: error: "), err
    assert "Traceback" not in err
    assert not out.exists(), "a refused spec must not create its output folder"
    return err


BAD = [   # each refusal's whole line after "pontoon sweep: error: " (docs/sweep.md states the rules)
    (GOOD.replace('"normal"', '"lognormal"'),
     "locks.distribution = 'lognormal': must be one of ['normal', 'uniform']"),
    (GOOD.replace("[1, 5, 9]", "[1, 5, 10]"),
     "load.positions[3] = 10: module 10 is off the structure (modules 1..9)"),
    (GOOD.replace("[1, 5, 9]", "[0, 5]"), "load.positions[1] = 0: module 0 is off the structure (modules 1..9)"),
    (GOOD.replace('kind = "centre_force"', 'kind = "joint_force"').replace("[1, 5, 9]", "[11]"),
     "load.positions[1] = 11: joint 11 is off the structure (joints 1..10)"),
    (GOOD.replace("tolerance = 0.001", "tolerance = -0.001"), "locks.tolerance = -0.001: must not be negative"),
    # 0.011765 - 3 x 0.005 = -0.003235; uniform: 0.011765 - 0.012 = -0.000235 (by hand)
    (GOOD.replace("tolerance = 0.001", "tolerance = 0.005"),
     "locks.tolerance = 0.005: could draw a lock_positive angle of -0.003235 <= 0 at joint 2 (nominal "
     "0.011765, normal truncated at 3 sd): a lock angle must stay positive"),
    (GOOD.replace('"normal"', '"uniform"').replace("tolerance = 0.001", "tolerance = 0.012"),
     "locks.tolerance = 0.012: could draw a lock_positive angle of -0.000235 <= 0 at joint 2 (nominal "
     "0.011765, uniform): a lock angle must stay positive"),
    (GOOD.replace("samples = 4", "samples = 0"), "locks.samples = 0: must be a whole number >= 1"),
    (GOOD.replace("samples = 4", "sample = 4"),
     "locks.sample = 4: is not a known key; known: ['distribution', 'joints', 'relative', 'samples', "
     "'sides', 'tolerance', 'truncate']"),
    (GOOD.replace('kind = "centre_force"', 'kind = "tank"'),
     "load.kind = 'tank': must be one of ['uniform', 'centre_force', 'joint_force']"),
    (GOOD.replace("magnitudes = [147.15]", "magnitudes = []"), "load.magnitudes = []: must be a non-empty list of numbers"),
    (GOOD.replace("magnitudes = [147.15]", 'magnitudes = ["heavy"]'), "load.magnitudes[1] = 'heavy': must be a real number"),
    (GOOD + "[sweep]\nmode = \"random\"\n", 'sweep.cases = None: is required with mode = "random"'),
    (GOOD + "[sweep]\nmode = \"sobol\"\n", "sweep.mode = 'sobol': must be one of ['grid', 'random']"),
    (GOOD + "[sweep]\ncases = 10\n", 'sweep.cases = 10: applies only to mode = "random" (a grid has '
     "positions x magnitudes x lock samples cases)"),
    (GOOD.replace("samples = 4", "joints = [1]"), "locks.joints[1] = 1: joint 1 is off the structure (joints 2..9)"),
    (GOOD.replace(str(TABLE1), str(HALF)),
     f"base.case = '{HALF}': is a symmetric half: a sweep moves one load and draws each joint's lock "
     "angle, which a half would mirror; give the whole structure"),
    (GOOD.replace(str(TABLE1), str(TABLE1) + ".missing"), f"case file = '{TABLE1}.missing': does not exist"),
    (GOOD.replace("[base]", "[bas]"), "base = None: a [base] table with case = FILE (or pont_dat = FILE) is required"),
    (GOOD.replace("magnitudes = [147.15]", "magnitude_range = [0, 100]"),
     'load.magnitude_range = [0, 100]: applies only to sweep.mode = "random" (a grid takes magnitudes)'),
    ("[base\n", "sweep spec = '{TMP}/spec.toml': is not valid TOML: Expected ']' at the end of a table "
     "declaration (at line 1, column 6)"),
]


@pytest.mark.parametrize("text, message", BAD, ids=[m[:40] for _, m in BAD])
def test_bad_spec_is_refused_before_any_case_runs(tmp_path, capsys, text, message):
    line = f"pontoon sweep: error: {message}\n".replace("{TMP}", str(tmp_path))
    assert refused(tmp_path, capsys, text) == line


def test_a_joint_that_is_not_hinged_rigid_cannot_have_a_lock_tolerance(tmp_path, capsys):
    text = GOOD.replace(str(TABLE1), str(MIXED)).replace("samples = 4", "samples = 4\njoints = \"all\"")
    # mixed_rigid_modules.toml: 9 modules, hinged-rigid by default, joint 3 rigid, 6 elastic, 8 hinged
    assert load_spec(write(tmp_path, text)).locks.joints == (2, 4, 5, 7, 9)
    for other in (3, 6, 8):
        err = refused(tmp_path, capsys, text.replace('joints = "all"', f"joints = [2, {other}]"))
        assert err == (f"pontoon sweep: error: locks.joints[2] = {other}: is not a hinged-rigid joint "
                       "of the base case (those are [2, 4, 5, 7, 9])\n")


def test_a_folder_that_is_not_a_sweeps_is_refused_and_left_alone(tmp_path, capsys):
    out = tmp_path / "mine"
    out.mkdir()
    (out / "notes.txt").write_text("keep me")
    assert main(["sweep", str(write(tmp_path, GOOD)), "--out", str(out), "--in-process"]) == 2
    assert "is a non-empty folder that is not a sweep's" in capsys.readouterr().err
    assert sorted(p.name for p in out.iterdir()) == ["notes.txt"]
    assert (out / "notes.txt").read_text() == "keep me"


def test_grid_enumerates_positions_magnitudes_and_lock_samples(tmp_path):
    spec = load_spec(write(tmp_path, GOOD.replace("[147.15]", "[100.0, 200.0]")))
    assert spec.total == 3 * 2 * 4
    got = [(c.position, c.magnitude, c.sample) for c in (cases.case(spec, i) for i in range(24))]
    want = [(p, m, s) for p in (1, 5, 9) for m in (100.0, 200.0) for s in range(4)]
    assert got == want
    # every load case meets the same lock samples
    a, b = cases.case(spec, 1), cases.case(spec, 1 + 4 * 3)
    assert np.array_equal(a.lock_positive, b.lock_positive, equal_nan=True)


def test_lock_draws_are_seeded_and_stay_within_their_truncation(tmp_path):
    text = GOOD.replace("samples = 4", "samples = 1") + "[sweep]\nseed = 7\n"
    text = text.replace("[locks]", "[locks]\ntruncate = 2").replace("samples = 1", "")
    spec = load_spec(write(tmp_path, text.replace("[sweep]\nseed = 7", "[sweep]\nmode = \"random\"\ncases = 400\nseed = 7")))
    nominal = 0.011765
    draws = np.array([cases.case(spec, i).lock_positive[1:-1] for i in range(400)])
    e = draws - nominal
    assert np.abs(e).max() <= 2 * 0.001 + 1e-15
    # a normal of sd 0.001 truncated at 2 sd has sd 0.000880 (mean 0); 3200 draws: +-3% at 3 sigma
    assert abs(e.std() / 0.000880 - 1) < 0.05
    assert abs(e.mean()) < 4 * 0.000880 / np.sqrt(e.size)
    again = load_spec(write(tmp_path, text.replace("[sweep]\nseed = 7", "[sweep]\nmode = \"random\"\ncases = 400\nseed = 7")))
    assert np.array_equal(cases.case(again, 17).lock_negative, cases.case(spec, 17).lock_negative,
                          equal_nan=True)


def test_uniform_relative_tolerance_spans_its_interval(tmp_path):
    text = GOOD.replace('"normal"', '"uniform"').replace("tolerance = 0.001",
                                                         "tolerance = 0.1\nrelative = true")
    text = text.replace("samples = 4", "samples = 300\nsides = \"same\"")
    spec = load_spec(write(tmp_path, text))
    draws = np.array([cases.case(spec, s).lock_positive[1:-1] for s in range(300)])
    neg = np.array([cases.case(spec, s).lock_negative[1:-1] for s in range(300)])
    assert np.array_equal(draws, neg)          # sides = "same": one draw for both stops
    r = draws / 0.011765 - 1
    assert r.min() >= -0.1 and r.max() <= 0.1
    assert r.min() < -0.09 and r.max() > 0.09  # 2400 uniform draws reach both ends


EXAMPLES = ROOT / "examples" / "sweep"


def test_example_specs_load_with_their_documented_sizes():
    ml = load_spec(EXAMPLES / "moving_load_15_units.toml")
    assert (ml.total, ml.formulation, ml.coefficients, ml.base.n) == (15, "beams", "derived", 15)
    tol = load_spec(EXAMPLES / "table1_tolerance.toml")
    assert (tol.total, tol.mode, tol.base.n, tol.locks.joints) == (1000, "random", 9,
                                                                   tuple(range(2, 10)))


def test_example_15_unit_case_is_the_reproduce_sections_structure():
    from pontoon.reproduction.sections.moving_load import clean_sweep_spec

    ours, example = clean_sweep_spec(), load_spec(EXAMPLES / "moving_load_15_units.toml")
    for k in (0, 7, 14):
        a = cases.structure(ours, cases.case(ours, k))
        b = cases.structure(example, cases.case(example, k))
        assert a.modules == b.modules and a.connections == b.connections and a.water == b.water
        assert np.array_equal(a.loads.uniform, b.loads.uniform)


def test_an_unreachable_scheduler_is_one_line_and_exit_2(tmp_path, capsys):
    out = tmp_path / "out"
    rc = main(["sweep", str(write(tmp_path, GOOD)), "--out", str(out), "--quiet",
               "--scheduler", "tcp://127.0.0.1:9"])
    err = capsys.readouterr().err
    assert rc == 2 and err.count("\n") == 1 and "--scheduler = 'tcp://127.0.0.1:9': cannot be " \
        "reached as a Dask scheduler" in err, err
    assert not list((out / "parts").glob("part-*"))


@pytest.mark.parametrize("given,kind,want", [
    ("{from = 2, to = 4}", "centre_force", (2, 3, 4)),
    ("{from = 7}", "centre_force", (7, 8, 9)),          # 'to' defaults to the last module, 9
    ("{to = 2}", "centre_force", (1, 2)),               # 'from' defaults to the first, 1
    ("{from = 3, to = 3}", "centre_force", (3,)),       # 'from' may equal 'to'
    ("{from = 9}", "joint_force", (9, 10)),             # joints 1..n+1 = 1..10
    ('"all"', "joint_force", tuple(range(1, 11))),
], ids=["from-to", "from", "to", "one", "joints from", "all joints"])
def test_positions_from_to_are_the_modules_or_joints_docs_sweep_md_names(tmp_path, given, kind,
                                                                         want):
    """docs/sweep.md: ``positions`` is a list, "all" or ``{from = 2, to = 14}``, modules 1..n
    (Table 1's base case: 9 modules) or joints 1..n+1 for ``joint_force``."""
    text = GOOD.replace("[1, 5, 9]", given).replace('"centre_force"', f'"{kind}"')
    spec = load_spec(write(tmp_path, text))
    assert spec.load.positions == want
    assert [cases.case(spec, i).position for i in range(0, spec.total, 4)] == list(want)


def test_positions_from_to_with_another_key_is_refused_by_name(tmp_path, capsys):
    text = GOOD.replace("[1, 5, 9]", "{from = 2, till = 4}")
    assert refused(tmp_path, capsys, text).strip() == (
        "pontoon sweep: error: load.positions.till = 4: is not a known key; known: ['from', 'to']")


def test_a_loaded_spec_and_its_cases_cannot_be_changed_after_they_are_fingerprinted(tmp_path):
    """Spec.fingerprint() decides whether a sweep folder may be resumed (docs/sweep.md), so the
    spec, its [load] and [locks] parts and each Case are frozen: an assignment is refused."""
    import dataclasses
    spec = load_spec(write(tmp_path, GOOD))
    before = spec.fingerprint()
    for obj, field, value in ((spec, "seed", 99), (spec.load, "positions", (2,)),
                              (spec.locks, "tolerance", 0.5), (cases.case(spec, 0), "magnitude", 1.0)):
        with pytest.raises(dataclasses.FrozenInstanceError):
            setattr(obj, field, value)
    assert spec.fingerprint() == before


def test_a_sweep_folder_without_finished_batches_reads_as_no_rows(tmp_path):
    """pontoon.sweep.store.read on a folder no batch was written to: an empty table of the rows'
    columns (docs/sweep.md: case, position, ..., error), not an error."""
    from pontoon.sweep.store import read
    table = read(tmp_path)
    assert table.num_rows == 0
    assert {"case", "position", "magnitude", "error", "displacement"} <= set(table.column_names)


def test_a_case_number_off_the_sweep_and_an_unknown_backend_are_refused(tmp_path):
    """cases.case numbers cases 0..total-1 (GOOD: 3 positions x 1 magnitude x 4 samples = 12);
    runner.client_for knows the backends of docs/sweep.md only."""
    from pontoon.sweep.runner import client_for
    spec = load_spec(write(tmp_path, GOOD))
    assert cases.case(spec, 11).case == 11 and cases.case(spec, 0).case == 0
    for bad in (12, -1):
        with pytest.raises(IndexError, match=rf"^case {bad} is not in 0\.\.11$"):
            cases.case(spec, bad)
    with pytest.raises(ValueError, match=r"^backend 'threads': must be one of \('in-process', "
                                         r"'processes', 'scheduler'\)$"):
        client_for("threads")


def test_a_sweep_folder_that_is_a_file_or_locked_by_another_sweep_is_refused(tmp_path):
    """store.Store.check / open: --out that is a file, and a folder whose lock another sweep
    holds (flock locks per open file, so a second open in this process meets the first's lock);
    the file and the folder are left as they were."""
    from pontoon.errors import ValidationError
    from pontoon.sweep.store import Store
    afile = tmp_path / "results"
    afile.write_text("the user's\n")
    with pytest.raises(ValidationError) as err:
        Store.check(afile, "fp")
    assert str(err.value) == f"--out = '{afile}': exists and is not a folder"
    assert afile.read_text() == "the user's\n"
    folder = tmp_path / "sweep"
    with Store.open(folder, "fp", {"what": "first"}):
        fds = len(os.listdir("/proc/self/fd"))
        with pytest.raises(ValidationError) as err:
            Store.open(folder, "fp", {"what": "second"}, field="out")
        assert len(os.listdir("/proc/self/fd")) == fds          # the refused open closed its file
        assert str(err.value) == (f"out = '{folder}': is being written by another pontoon sweep "
                                  "(its lock is held); wait for it or use another folder")
    with Store.open(folder, "fp", {"what": "third"}):       # free again once the first closed
        pass


def test_a_base_that_is_neither_a_chain_nor_a_mat_has_no_layout():
    from pontoon.sweep.layouts import layout_of
    with pytest.raises(TypeError, match="^a sweep's base must be a chain Structure or a Mat, not int$"):
        layout_of(3)


def test_an_empty_table_has_an_empty_per_joint_array():
    import pyarrow as pa
    from pontoon.sweep.envelope import per_joint
    empty = pa.table({"displacement": pa.array([], type=pa.list_(pa.float64()))})
    assert per_joint(empty, "displacement").shape == (0, 0)
    two = pa.table({"displacement": pa.array([[1.0, 2.0, 3.0], [4.0, 5.0, 6.0]])})
    assert per_joint(two, "displacement").tolist() == [[1.0, 2.0, 3.0], [4.0, 5.0, 6.0]]


def test_a_random_sweep_draws_its_magnitudes_uniformly_within_the_range(tmp_path):
    """load.magnitude_range = [low, high] (random mode only, docs/sweep.md): each case's magnitude
    is drawn uniformly in it: 400 draws lie inside, spread over it (mean (low+high)/2 within
    4 standard errors, sd (high-low)/sqrt(12) within 10 %), and the same seed gives the same."""
    text = GOOD.replace("magnitudes = [147.15]", "magnitude_range = [100.0, 200.0]").replace(
        "samples = 4\n", "")
    text += '[sweep]\nmode = "random"\ncases = 400\nseed = 3\n'
    spec = load_spec(write(tmp_path, text))
    m = np.array([cases.case(spec, i).magnitude for i in range(400)])
    assert m.min() >= 100.0 and m.max() <= 200.0
    sd = 100.0 / np.sqrt(12)
    assert abs(m.mean() - 150.0) < 4 * sd / np.sqrt(400)
    assert abs(m.std() / sd - 1) < 0.1
    assert cases.case(load_spec(write(tmp_path, text)), 17).magnitude == m[17]


def test_from_dict_refuses_a_base_that_is_not_a_table():
    """spec.from_dict is public (the moving-load section and the mat tests call it with tables
    they build); a ``base`` that is not a table is named, as load_spec names one in a file."""
    from pontoon.errors import ValidationError
    from pontoon.io.inputs import load_case
    from pontoon.sweep.spec import from_dict
    structure = load_case(TABLE1)[0]
    load = {"kind": "centre_force", "positions": [1], "magnitudes": [1.0]}
    with pytest.raises(ValidationError) as err:
        from_dict({"base": 3, "load": load}, structure)
    assert str(err.value) == "base = 3: must be a table"
    assert from_dict({"base": {}, "load": load}, structure).total == 1


def test_the_joints_csv_numbers_a_chain_s_joints_and_a_mat_s_modules_and_slots():
    """Envelope.joints_csv (docs/sweep.md): a chain has one row per joint 1..n+1; a mat one row
    per module 1..n, then one per rotation slot 1..2C, slot k of connector (k+1)//2, bending for
    odd k and twist for even k (the values as repr of the floats)."""
    import csv
    import io

    from pontoon.sweep.envelope import Envelope
    three = np.array([0.5, 0.25, 0.125])
    chain = Envelope(4, 0, 4, np.array([0.0, 1.0, 2.0]), three, -three, three * 2, three / 2,
                     three / 4, [])
    rows = list(csv.reader(io.StringIO(chain.joints_csv().decode())))
    assert rows[0] == ["joint", "x", "displacement_max", "displacement_min", "moment_abs_max",
                       "p_lock", "p_locked_end"]
    assert rows[1:] == [["1", "0.0", "0.5", "-0.5", "1.0", "0.25", "0.125"],
                        ["2", "1.0", "0.25", "-0.25", "0.5", "0.125", "0.0625"],
                        ["3", "2.0", "0.125", "-0.125", "0.25", "0.0625", "0.03125"]]
    four = np.array([1.0, 2.0, 3.0, 4.0])
    mat = Envelope(2, 0, 2, np.array([0.0, 1.0]), np.array([0.5, 0.75]), np.array([-0.5, 0.0]),
                   four, four / 8, four / 16, [])
    rows = list(csv.reader(io.StringIO(mat.joints_csv().decode())))
    assert rows[:3] == [["module", "x", "displacement_max", "displacement_min"],
                        ["1", "0.0", "0.5", "-0.5"], ["2", "1.0", "0.75", "0.0"]]
    assert rows[3] == ["slot", "connector", "rotation", "moment_abs_max", "p_lock", "p_locked_end"]
    assert rows[4:] == [["1", "1", "bending", "1.0", "0.125", "0.0625"],
                        ["2", "1", "twist", "2.0", "0.25", "0.125"],
                        ["3", "2", "bending", "3.0", "0.375", "0.1875"],
                        ["4", "2", "twist", "4.0", "0.5", "0.25"]]


def test_without_matplotlib_a_sweep_writes_its_tables_and_no_figures(tmp_path, monkeypatch, capsys):
    """matplotlib is the [plot] extra (pyproject.toml): without it a sweep writes the manifest,
    parts and envelope tables of docs/sweep.md and no figures/ folder."""
    import sys
    text = GOOD.replace("[1, 5, 9]", "[1, 9]").replace("samples = 4", "samples = 1")
    spec = write(tmp_path, text)
    import pontoon.sweep
    monkeypatch.setitem(sys.modules, "pontoon.sweep.figures", None)     # import fails
    monkeypatch.delattr(pontoon.sweep, "figures", raising=False)        # even once imported
    bare = tmp_path / "bare"
    assert main(["sweep", str(spec), "--out", str(bare), "--in-process", "--quiet"]) == 0
    names = {p.name for p in bare.iterdir()}
    assert {"sweep.json", "parts", "envelope.json", "envelope_joints.csv",
            "envelope_by_load.csv"} <= names and "figures" not in names
