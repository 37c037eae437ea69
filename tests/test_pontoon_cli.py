"""`pontoon solve` on the three input kinds, its JSON and report, and its input errors."""
import json
from pathlib import Path

import numpy as np
import pytest

from pontoon.cli import main
from pontoon.io.inputs import load_case, read_fortran, read_pont_dat

ROOT = Path(__file__).resolve().parents[1]
CASE = ROOT / "golden" / "reference" / "case-format.toml"
T1 = ROOT / "legacy" / "cases" / "table1"

# PONT.DAT for the Appendix H example, written as PONTINPUT1 writes it (appendix F lines 93-107)
# from the input that Appendix H prints (golden/appendix_h_input.txt)
APPENDIX_H_DAT = """ 1            ; Structure type
 9            ; Number of Nodes
 21000000000  ; Modulus of Elasticity
 1            ; IF=1 Constant I ELSE variable I
 3.2
 1            ; IF=1 Constant K ELSE variable I
 12000
 .01          ; Positive Rigid Rotation
 .01          ; Negative Rigid Rotation
 12           ; Member Lengths
 1             0             0             0             1
; Load-Codes: Distributed; joint-Moment-& Forces
 0
 0
 0
 0
 0
 0
 0
 12000
"""


def test_case_file_json_has_joints_members_events(tmp_path, capsys):
    out = tmp_path / "r.json"
    assert main(["solve", str(CASE), "--json", str(out), "--report", str(tmp_path / "r.txt")]) == 0
    data = json.loads(out.read_text())
    assert [j["index"] for j in data["joints"]] == list(range(1, 11))
    assert {"displacement", "rotation", "state"} <= set(data["joints"][0])
    assert len(data["members"]) == 9 and len(data["members"][0]["end_shears"]) == 2
    assert data["events"][0] == {"load_factor": pytest.approx(data["events"][1]["load_factor"]),
                                 "joint": 4, "change": "lock -"}
    report = (tmp_path / "r.txt").read_text()
    assert report.count("CYCLE LOADS;") == len(data["steps"])
    assert "lock -" in capsys.readouterr().out


def test_pont_dat_appendix_h_first_load_factor(tmp_path):
    dat = tmp_path / "PONT.DAT"
    dat.write_text(APPENDIX_H_DAT)
    st = read_pont_dat(dat)
    assert st.n == 8 and st.symmetric_half and st.hydro[0].foundation == 12000
    out = tmp_path / "h.json"
    assert main(["solve", "--pont-dat", str(dat), "--coefficients", "printed", "--json", str(out)]) == 0
    events = json.loads(out.read_text())["events"]
    assert events[0]["load_factor"] == pytest.approx(.1074984088234942, rel=1e-12)   # Appendix H R(1)


def test_fortran_files_give_the_table1_structure():
    st = read_fortran(T1 / "T1PARAM", T1 / "T1LOAD", 9, "hinged-rigid")
    assert st.n == 9 and st.gap == 0.01
    assert st.connections[0].lock_positive == pytest.approx(2 * (0.0061765 - 0.005) / 0.2)
    np.testing.assert_allclose(st.loads.centre_forces, np.eye(9)[4] * 15 * 9.81)


@pytest.mark.parametrize("text,field", [
    ("[module]\nlength = -1\nbreadth = 1\nheight = 1\ndraft = 0.5\n[structure]\nmodules = 2\n",
     "module.length = -1"),
    ("[module]\nlength = 1\nbreadth = 1\nheight = 1\ndraft = 0.5\n[structure]\nmodules = 2\n"
     "[loads]\ncentre_forces = { 3 = 1.0 }\n", "loads.centre_forces[3] = 1.0: module 3 does not exist"),
    ("[module]\nlength = 1\nbreadth = 1\nheight = 1\ndraft = 0.5\nweight = 3\n", "weight"),
    ("[modul]\n", "case.modul"),
])
def test_bad_case_files_fail_with_the_field(tmp_path, capsys, text, field):
    case = tmp_path / "bad.toml"
    case.write_text(text)
    out = tmp_path / "never.json"
    assert main(["solve", str(case), "--json", str(out)]) == 2
    assert field in capsys.readouterr().err
    assert not out.exists()


def test_case_file_loads_are_applied_where_named():
    st, options = load_case(CASE)
    assert options == {"formulation": "rigid-modules", "coefficients": "derived"}
    assert st.loads.centre_forces[4] == 147.15 and st.loads.centre_forces.sum() == 147.15
