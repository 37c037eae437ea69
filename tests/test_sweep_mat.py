"""A sweep over a mat (pontoon.model.mat) through the same spec: the 1 x 9 mat of the Table 1
chain gives, case for case, the chain sweep's lock states and |moments| at the bending slots, and
module heaves equal to the mean of the chain's joint displacements (rigid modules)."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from pontoon.errors import ValidationError
from pontoon.io.inputs import load_case
from pontoon.sweep import from_dict
from pontoon.sweep.runner import run
from pontoon.sweep.store import read

mat_chain = pytest.importorskip("pontoon.model.mat_chain")

ROOT = Path(__file__).resolve().parents[1]
TABLE1 = ROOT / "golden" / "reference" / "cases" / "table1_hinged_rigid.toml"
LOAD = {"kind": "centre_force", "positions": "all", "magnitudes": [147.15, -147.15]}


@pytest.fixture(scope="module")
def both(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("mat")
    chain, _ = load_case(TABLE1)
    mat = mat_chain.mat_from_chain(chain)
    out = {}
    for name, base in (("chain", chain), ("mat", mat)):
        spec = from_dict({"load": dict(LOAD)}, base)
        assert run(spec, tmp / name, "in-process", progress=False).complete
        out[name] = read(tmp / name).to_pylist()
    return out


def test_mat_of_one_row_gives_the_chain_sweep(both):
    chain, mat = both["chain"], both["mat"]
    assert len(chain) == len(mat) == 18
    for c, m in zip(chain, mat):
        assert c["error"] == m["error"] == ""
        w = np.array(c["displacement"])
        heave = np.array(m["displacement"])
        scale = np.abs(w).max()
        assert np.abs(heave - (w[:-1] + w[1:]) / 2).max() <= 1e-9 * scale
        bending = slice(0, None, 2)
        assert m["state"][bending] == c["state"][1:-1]
        mc, mm = np.array(c["moment_abs_max"][1:-1]), np.array(m["moment_abs_max"][bending])
        assert np.abs(mc - mm).max() <= 1e-9 * mc.max()
        assert c["events"] <= m["events"]   # the mat has twist slots too (never loaded here)


def test_mat_specs_are_checked_like_chain_specs():
    chain, _ = load_case(TABLE1)
    mat = mat_chain.mat_from_chain(chain)
    with pytest.raises(ValidationError, match="load.kind = 'uniform': must be one of"):
        from_dict({"load": dict(LOAD, kind="uniform")}, mat)
    with pytest.raises(ValidationError, match="load.positions\\[1\\] = 10: module 10 is off"):
        from_dict({"load": dict(LOAD, positions=[10])}, mat)
    with pytest.raises(ValidationError, match="locks.connectors\\[1\\] = 9: connector 9 is off"):
        from_dict({"load": dict(LOAD), "locks": {"connectors": [9], "tolerance": 0.001}}, mat)
    with pytest.raises(ValidationError, match="locks.joints = \\[2\\]: is not a known key"):
        from_dict({"load": dict(LOAD), "locks": {"joints": [2], "tolerance": 0.001}}, mat)
    with pytest.raises(ValidationError, match="a mat is solved with 'rigid-modules'"):
        from_dict({"base": {"formulation": "beams"}, "load": dict(LOAD)}, mat)
    spec = from_dict({"load": dict(LOAD), "locks": {"tolerance": 0.001, "samples": 2}}, mat)
    assert spec.locks.joints == tuple(range(1, 9)) and spec.total == 36


def test_a_mat_case_file_sweeps_from_the_command_line(tmp_path):
    from pontoon.cli import main

    out = tmp_path / "out"
    spec = ROOT / "examples" / "sweep" / "mat_3x5_tolerance.toml"
    assert main(["sweep", str(spec), "--out", str(out), "--in-process", "--quiet",
                 "--max-cases", "2"]) == 0
    rows = read(out).to_pylist()
    assert [r["case"] for r in rows] == [0, 1] and all(r["error"] == "" for r in rows)
    assert len(rows[0]["displacement"]) == 15                 # heave of each module
    assert len(rows[0]["state"]) == 2 * (3 * 4 + 2 * 5)       # bending and twist per connector
    lp = np.array(rows[0]["lock_positive"])
    assert np.all(np.abs(lp / 0.011765 - 1) <= 0.1) and len(set(lp.tolist())) == len(lp)
    assert (out / "figures" / "envelope.png").exists()
    assert (out / "figures" / "lock_probability.png").exists()
