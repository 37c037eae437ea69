"""The mat case file, its JSON result and ``pontoon solve`` on it (issue 10 "Interfaces")."""
import json
import os
import subprocess
import sys

import numpy as np
import pytest

from pontoon.errors import ValidationError
from pontoon.io.inputs import load_case
from pontoon.io.mat_json import to_dict
from pontoon.model import Module, Water
from pontoon.model.mat import Mat, MatConnection
from pontoon.model.mat_loads import MatLoads
from pontoon.solver import solve

CASE = """
[water]
density = 1000.0
g = 9.81

[mat]
rows = 3
columns = 5
gap = 0.01

[module]
length = 0.6
breadth = 0.28
height = 0.2
draft = 0.03

[connection.row]
kind = "hinged-rigid"
lock_positive = 0.011765

[connection.column]
kind = "hinged-rigid"
lock_positive = 0.011765
twist_lock_positive = 0.02

[[connections]]
modules = [14, 15]
kind = "rigid"

[[loads.module]]
module = 8
force = 196.2

[[loads.module]]
at = [3, 1]
pressure = 50.0
roll_moment = 1.5

[[loads.point]]
at = [1, 2]
x = 0.1
y = 0.05
force = 30.0
"""


def _write(tmp_path, text, name="mat.toml"):
    p = tmp_path / name
    p.write_text(text)
    return p


def expected_mat() -> Mat:
    """The same mat built through the Python API."""
    hr = MatConnection("hinged-rigid", lock_positive=0.011765)
    col = MatConnection("hinged-rigid", lock_positive=0.011765, twist_lock_positive=0.02)
    f, p, r = np.zeros(15), np.zeros(15), np.zeros(15)
    f[7], p[10], r[10] = 196.2, 50.0, 1.5
    loads = MatLoads(15, force=f, pressure=p, roll_moment=r, point_module=[1], point_x=[0.1],
                     point_y=[0.05], point_force=[30.0])
    return Mat.grid(3, 5, Module(0.6, 0.28, 0.2, 0.03), hr, col, {(13, 14): MatConnection("rigid")},
                    loads, Water(1000.0, 9.81), 0.01)


def test_case_file_reads_the_mat_it_describes(tmp_path):
    mat, options = load_case(_write(tmp_path, CASE))
    want = expected_mat()
    assert options == {}
    for name in ("row", "column", "length", "breadth", "height", "draft"):
        assert np.array_equal(getattr(mat, name), getattr(want, name))
    for name in ("a", "b", "direction", "kind", "stiffness", "lock_positive", "lock_negative"):
        assert np.array_equal(getattr(mat.edges, name), getattr(want.edges, name)), name
    for name in ("force", "pressure", "roll_moment", "point_module", "point_x", "point_force"):
        assert np.array_equal(getattr(mat.loads, name), getattr(want.loads, name)), name
    assert mat.edges.lock_negative[0, 1] == 0.011765      # lock_negative defaults to positive
    k = list(zip(mat.edges.a, mat.edges.b)).index((13, 14))
    assert mat.edges.kind[k] == 2


def test_json_result_numbers_from_one_and_holds_every_connector(tmp_path):
    mat = expected_mat()
    data = to_dict(solve(mat), steps="all")
    assert data["format"] == "pontoon.mat-result/1" and (data["rows"], data["columns"]) == (3, 5)
    assert [m["index"] for m in data["modules"]] == list(range(1, 16))
    assert data["modules"][7]["row"] == 2 and data["modules"][7]["column"] == 3
    assert len(data["connectors"]) == mat.edges.size == 22
    c = data["connectors"][0]
    assert c["modules"] == [1, 2] and c["direction"] == "row"
    assert set(c["bending"]) == {"state", "rotation", "moment", "determined"}
    assert data["events"] and data["events"][0]["rotation"] in ("bending", "twist")
    # a step after the events at each load factor (tied events share one) and at load factor 1
    step_lfs = [s["load_factor"] for s in data["steps"]]
    assert step_lfs[-1] == 1.0 and step_lfs == sorted(step_lfs)
    assert {e["load_factor"] for e in data["events"]} == set(step_lfs[:-1])
    assert len(data["steps"]) - 1 <= len(data["events"])


def _cli(*args, cwd):
    env = dict(os.environ)
    return subprocess.run([sys.executable, "-m", "pontoon.cli", "solve", *map(str, args)],
                          capture_output=True, text=True, cwd=cwd, env=env)


def test_pontoon_solve_mat_writes_json_and_plot_and_checks(tmp_path):
    case = _write(tmp_path, CASE)
    out, png = tmp_path / "r.json", tmp_path / "plan.png"
    run = _cli(case, "--json", out, "--plot", png, "--check", cwd=tmp_path)
    assert run.returncode == 0, run.stderr
    assert "3 x 5 mat" in run.stdout and "(ok)" in run.stdout and "FAILED" not in run.stdout
    data = json.loads(out.read_text())
    assert data["format"] == "pontoon.mat-result/1"
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


@pytest.mark.parametrize("change, field", [
    ("rows = 3", "mat.rows = 0"),
    ("modules = [14, 15]", "connections.modules"),
    ("x = 0.1", "loads.point[1] (x, y)"),
    ("lock_positive = 0.011765\n\n[connection.column]", "connection.row.lock_positive"),
    ("module = 8", "loads.module[1].module = 16"),
])
def test_bad_mat_case_is_one_line_exit_2_and_nothing_written(tmp_path, change, field):
    bad = {"rows = 3": "rows = 0", "modules = [14, 15]": "modules = [14, 8]",
           "x = 0.1": "x = 0.4", "module = 8": "module = 16",
           "lock_positive = 0.011765\n\n[connection.column]":
               "lock_positive = -0.01\n\n[connection.column]"}[change]
    case = _write(tmp_path, CASE.replace(change, bad, 1))
    out = tmp_path / "r.json"
    run = _cli(case, "--json", out, cwd=tmp_path)
    assert run.returncode == 2
    lines = run.stderr.strip().splitlines()
    assert len(lines) == 1 and field in lines[0] and "Traceback" not in run.stderr, run.stderr
    assert not out.exists()


def test_report_does_not_apply_to_a_mat(tmp_path):
    run = _cli(_write(tmp_path, CASE), "--report", tmp_path / "r.txt", cwd=tmp_path)
    assert run.returncode == 2 and "--report" in run.stderr
    assert not (tmp_path / "r.txt").exists()


def test_unknown_key_and_formulation(tmp_path):
    with pytest.raises(ValidationError, match="mat.size"):
        load_case(_write(tmp_path, CASE.replace("gap = 0.01", "gap = 0.01\nsize = 3")))
    with pytest.raises(ValidationError, match="solve.formulation"):
        load_case(_write(tmp_path, CASE + '\n[solve]\nformulation = "beams"\n'))
