"""golden/reference/cases: the clean solver's own test vectors, checked against the solver itself
(regression) and against independent sources where one applies (legacy ports, the QP, the
thesis)."""
import json
from pathlib import Path

import numpy as np
import pytest

from pontoon.io.result_json import to_dict
from pontoon.io.inputs import load_case
from pontoon.checks.qp import solve_qp
from pontoon.formulations.rigid import RigidModules
from pontoon.solver import solve

CASES = Path(__file__).resolve().parents[1] / "golden" / "reference" / "cases"
NAMES = sorted(p.stem for p in CASES.glob("*.toml"))


def _load(name):
    structure, opts = load_case(CASES / f"{name}.toml")
    return structure, opts, json.loads((CASES / f"{name}.json").read_text())


def test_there_are_a_dozen_reference_cases():
    assert len(NAMES) >= 12
    assert all((CASES / f"{n}.json").exists() for n in NAMES)


@pytest.mark.parametrize("name", NAMES)
def test_solver_reproduces_its_reference(name):
    structure, opts, ref = _load(name)
    assert "own result" in ref["source"]
    got = to_dict(solve(structure, opts["formulation"], opts["coefficients"]))
    assert [(e["joint"], e["change"]) for e in got["events"]] == \
        [(e["joint"], e["change"]) for e in ref["events"]]
    np.testing.assert_allclose([e["load_factor"] for e in got["events"]],
                               [e["load_factor"] for e in ref["events"]], rtol=1e-9)
    for key in ("displacement", "moment"):
        a = np.array([j[key] for j in got["joints"]])
        b = np.array([j[key] for j in ref["joints"]])
        np.testing.assert_allclose(a, b, rtol=0, atol=1e-9 * max(np.abs(b).max(), 1e-300))
    assert [j["state"] for j in got["joints"]] == [j["state"] for j in ref["joints"]]


QP_CASES = [n for n in NAMES if n.endswith("rigid_modules") or n in
            ("table1_elastic_100", "table1_hinged_rigid", "table1_hinged", "table1_rigid")]


@pytest.mark.parametrize("name", QP_CASES)
def test_rigid_module_references_are_the_qp_minimiser(name):
    pytest.importorskip("clarabel")
    structure, _, ref = _load(name)
    qp = solve_qp(RigidModules(structure)).check(1e-8)
    w = np.array([j["displacement"] for j in ref["joints"]])
    mu = np.array([j["moment"] for j in ref["joints"]])
    n = structure.n
    np.testing.assert_allclose(qp.w[:n], w[:n], rtol=0, atol=1e-7 * np.abs(w).max())
    np.testing.assert_allclose(qp.mu[:n], mu[:n], rtol=0, atol=1e-6 * max(np.abs(mu).max(), 1e-9))


@pytest.mark.parametrize("name,port", [("table1_hinged", "hinge"), ("table1_rigid", "rigid")])
def test_table1_references_equal_the_fortran_ports(name, port):
    legacy = pytest.importorskip(f"legacy.{port}")
    import re
    param = "0.6\n0.28\n0.2\n0.03\n0.0061765\n0.005\n0.01\n0.2\n9.81\n1000.\n"
    loads = "\n".join(["0."] * 8 + ["15."] + ["0."] * 9) + "\n"
    text = legacy.run(param, loads, 9)
    body = text.split("*****DIS(I),TE(I)*****")[1].split("*****")[0]
    dis = np.array([float(v) for v in re.findall(r"[-+]?\d\.\d+E[-+]\d+", body)]).reshape(-1, 2)
    _, _, ref = _load(name)
    heave = np.array([m["heave"] for m in ref["members"]])
    np.testing.assert_array_less(np.abs(heave - dis[:, 0]),
                                 5e-5 * np.abs(dis[:, 0]) + 1e-6 * np.abs(dis[:, 0]).max())


def test_half_reference_equals_the_whole_structure():
    structure, opts, ref = _load("half_hinged_rigid_rigid_modules")
    whole = to_dict(solve(structure.mirrored(), opts["formulation"]))
    n = structure.n
    a = np.array([j["displacement"] for j in ref["joints"]])[:n]
    b = np.array([j["displacement"] for j in whole["joints"]])[:n]
    np.testing.assert_allclose(a, b, rtol=0, atol=1e-9 * np.abs(b).max())


def test_section_4_1_10_1_references_follow_the_thesis_joints():
    from golden import section_4_1_10_1 as golden
    thesis = [sorted((e.joint, e.action) for e in s.events) for s in golden.steps() if s.events][:5]
    _, _, ref = _load("section_4_1_10_1_beams_derived")
    groups: list[list] = []
    last = None
    for e in ref["events"]:
        if last is None or abs(e["load_factor"] - last) > 1e-9:
            groups.append([])
        groups[-1].append((e["joint"], e["change"].split()[0]))
        last = e["load_factor"]
    assert [sorted(g) for g in groups[:5]] == thesis
