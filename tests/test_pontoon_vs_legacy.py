"""The rigid-module formulation against the legacy ports of HINGE, RIGID and ELASTIC (appendices
A-C; each port writes its compiled original's fort.1 byte for byte, tests/test_ports_abc.py).

The ports print 5 significant digits (E12.5) of a float32 solution, so agreement is to the printed
digits: |clean - printed| <= 5e-5 |printed| + 1e-6 max|printed|."""
import re

import numpy as np
import pytest

from pontoon.io.inputs import read_fortran
from pontoon.model.chain import joint_modes
from pontoon.model import Connection, Structure
from pontoon.formulations.rigid import RigidModules

legacy_hinge = pytest.importorskip("legacy.hinge")
legacy_rigid = pytest.importorskip("legacy.rigid")
legacy_elastic = pytest.importorskip("legacy.elastic")

T1PARAM = "0.6\n0.28\n0.2\n0.03\n0.0061765\n0.005\n0.01\n0.2\n9.81\n1000.\n"


def _block(text: str, name: str) -> np.ndarray:
    body = text.split(f"*****{name}*****")[1].split("*****")[0]
    return np.array([float(v) for v in re.findall(r"[-+]?\d\.\d+E[-+]\d+", body)])


def _clean(param: str, loads: list[float], np_: int, connection: str, ke=None, tmp=None):
    (tmp / "P").write_text(param)
    (tmp / "F").write_text("\n".join(map(str, loads)) + "\n")
    st = read_fortran(tmp / "P", tmp / "F", np_, connection, ke)
    mode, comp = joint_modes(st, np.zeros(np_ + 1, int))
    return st, RigidModules(st).solve(mode, comp, np.zeros(np_ + 1))


def _close(clean, printed):
    tol = 5e-5 * np.abs(printed) + 1e-6 * np.abs(printed).max()
    np.testing.assert_array_less(np.abs(clean - printed), tol + 1e-30)


CASES = [(T1PARAM, [0.0] * 8 + [15.0] + [0.0] * 9, 9)]
rng = np.random.default_rng(6)
for np_ in (2, 5, 12):
    L, B = rng.uniform(0.4, 3.0), rng.uniform(0.2, 2.0)
    T = rng.uniform(0.05, 0.2) * L
    params = [L, B, T * rng.uniform(1.0, 2.0), T, 0.01, 0.005, rng.uniform(0, 0.1) * L, 0.2, 9.81,
              1025.0]
    loads = list(np.round(rng.uniform(-5, 20, 2 * np_), 3))
    CASES.append(("\n".join(f"{v:.6g}" for v in params) + "\n", loads, np_))


@pytest.mark.parametrize("param,loads,np_", CASES)
def test_hinged_chain_equals_hinge(param, loads, np_, tmp_path):
    text = legacy_hinge.run(param, "\n".join(map(str, loads)) + "\n", np_)
    st, sol = _clean(param, loads, np_, "hinged", tmp=tmp_path)
    dis_te = _block(text, "DIS(I),TE(I)").reshape(-1, 2)
    _close(sol.z, dis_te[:, 0])
    _close(sol.theta, dis_te[:, 1])
    _close(-sol.phi[1:-1], _block(text, "DTE(I)"))           # DTE = theta_(i+1) - theta_i
    ends = _block(text, "DIS1(I),DIS2(I)").reshape(-1, 2)     # at the hinges (QUIRK 12)
    _close(sol.w[:-1], ends[:, 0])
    _close(sol.w[1:], ends[:, 1])


@pytest.mark.parametrize("param,loads,np_", CASES)
def test_rigid_chain_equals_rigid(param, loads, np_, tmp_path):
    text = legacy_rigid.run(param, "\n".join(map(str, loads)) + "\n", np_)
    st, sol = _clean(param, loads, np_, "rigid", tmp=tmp_path)
    dis_te = _block(text, "DIS(I),TE(I)").reshape(-1, 2)
    _close(sol.z, dis_te[:, 0])
    scale = np.abs(sol.z).max() / (st.modules[0].length + st.gap)
    assert np.abs(dis_te[:, 1] - sol.theta).max() < 1e-5 * scale      # both ~0 (float32 noise)


def test_elastic_with_ke_0_equals_hinge_and_ke_100_differs_by_quirk_1(tmp_path):
    """ELASTIC QUIRK 1 (legacy/QUIRKS.md): its springs are assembled with '=' instead of '+=',
    so an interior pontoon gets one KE instead of two.  With KE = 0 it is HINGE; with KE = 100 on
    Table 1 the clean solver gives the value QUIRKS.md measured with the assembly fixed
    (DIS(5) = 0.041178), the original 0.046785."""
    param, loads, np_ = CASES[0]
    text0 = legacy_elastic.run(param, "\n".join(map(str, loads)) + "\n", np_, ke="0")
    _, sol0 = _clean(param, loads, np_, "hinged", tmp=tmp_path)
    _close(sol0.z, _block(text0, "DIS(I),TE(I)").reshape(-1, 2)[:, 0])
    text = legacy_elastic.run(param, "\n".join(map(str, loads)) + "\n", np_, ke="100")
    _, sol = _clean(param, loads, np_, "elastic", ke=100.0, tmp=tmp_path)
    printed = _block(text, "DIS(I),TE(I)").reshape(-1, 2)[:, 0]
    assert printed[4] == pytest.approx(0.046785, abs=5e-7)
    assert sol.z[4] == pytest.approx(0.041178, abs=5e-7)
