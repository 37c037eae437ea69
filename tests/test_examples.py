"""Every case in examples/ runs through `pontoon solve` and its answer passes a physical check,
computed here from the JSON and the case file alone (not from pontoon's own checks):
equilibrium (the foundation reactions sum to the loads), mirror symmetry, what each connection
kind must do, the half equal to the whole, and closed forms where there is one."""
import json
import tomllib
from pathlib import Path

import numpy as np
import pytest

from pontoon.cli import main

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"
NAMES = sorted(p.stem for p in EXAMPLES.glob("*.toml"))
#: Table 1's locking angle, as the examples give it
LOCK = 0.011765


def _run(name, tmp_path, *extra):
    out = tmp_path / f"{name}.json"
    rc = main(["solve", str(EXAMPLES / f"{name}.toml"), "--json", str(out), "--progress", "never",
               *extra])
    assert rc == 0
    return json.loads(out.read_text()), tomllib.loads((EXAMPLES / f"{name}.toml").read_text())


def _column(data, key):
    return np.array([j[key] for j in data["joints"]])


def _equilibrium(data, case) -> float:
    """|sum of foundation reactions - sum of loads| / sum of |loads|, from the JSON alone:
    the foundation modulus K = rho g b; a rigid module's reaction is K L z (its heave), a beam
    element's K times the integral of its cubic (ends and end slopes: Hermite, exact)."""
    water, module, st = case.get("water", {}), case["module"], case["structure"]
    K = water.get("density", 1000.0) * water.get("g", 9.81) * module["breadth"]
    n, L = st["modules"], module["length"]
    share = np.ones(n)
    if st.get("symmetric_half"):
        share[-1] = 0.5
    if data["formulation"] == "rigid-modules":
        reactions = K * L * np.array([m["heave"] for m in data["members"]]) * share
    else:
        w, sl, sr = _column(data, "displacement"), _column(data, "slope_left"), \
            _column(data, "slope_right")
        span = L * share
        reactions = K * (span * (w[:-1] + w[1:]) / 2 + span**2 * (sr[:-1] - sl[1:]) / 12)
    loads = case.get("loads", {})
    total, scale = 0.0, 0.0
    for key, per in (("centre_forces", 1.0), ("uniform", L)):
        for i, v in loads.get(key, {}).items():
            f = v * per * share[int(i) - 1]
            total, scale = total + f, scale + abs(f)
    for i, v in loads.get("joint_forces", {}).items():
        total, scale = total + v, scale + abs(v)
    return abs(reactions.sum() - total) / scale


def test_every_example_is_tested():
    assert set(NAMES) == {"chain_hinged", "chain_rigid", "chain_elastic", "chain_hinged_rigid",
                          "half_hinged_rigid", "beams_hinged_rigid", "appendix_h_half_beams"}


@pytest.mark.parametrize("name", NAMES)
def test_example_is_in_equilibrium(name, tmp_path):
    data, case = _run(name, tmp_path)
    assert _equilibrium(data, case) < 1e-9


@pytest.mark.parametrize("name", ["chain_hinged", "chain_rigid", "chain_elastic",
                                  "chain_hinged_rigid", "beams_hinged_rigid"])
def test_symmetric_load_gives_a_mirror_symmetric_answer(name, tmp_path):
    data, _ = _run(name, tmp_path)
    w, mu, phi = (_column(data, k) for k in ("displacement", "moment", "relative_rotation"))
    # scales: the largest displacement; rotations that size over a module length; moments the
    # largest end shear times a module length (a rigid chain's rotations are round-off, 1e-16)
    scale, L = np.abs(w).max(), 0.6
    shear = max(np.abs(m["end_shears"]).max() for m in data["members"])
    np.testing.assert_allclose(w, w[::-1], rtol=0, atol=1e-9 * scale)
    np.testing.assert_allclose(phi, phi[::-1], rtol=0, atol=1e-9 * max(np.abs(phi).max(), scale / L))
    np.testing.assert_allclose(mu, mu[::-1], rtol=0, atol=1e-9 * max(np.abs(mu).max(), shear * L))
    states = [j["state"] for j in data["joints"]]
    assert states == states[::-1]


def test_hinges_carry_no_moment(tmp_path):
    data, _ = _run("chain_hinged", tmp_path)
    assert {j["state"] for j in data["joints"][1:-1]} == {"hinged"}
    assert np.abs(_column(data, "moment")).max() <= 1e-12 * 147.15 * 0.6


def test_a_rigid_chain_heaves_as_one_body(tmp_path):
    """Rigid joints make one body; under a load at its centre it heaves without pitching, by
    F / (rho g b n L) = 147.15 / (1000 * 9.81 * 0.28 * 9 * 0.6) = 0.0099206 m everywhere."""
    data, _ = _run("chain_rigid", tmp_path)
    expected = 147.15 / (1000 * 9.81 * 0.28 * 9 * 0.6)
    np.testing.assert_allclose(_column(data, "displacement"), expected, rtol=1e-9)
    assert np.abs(_column(data, "relative_rotation")).max() <= 1e-12


def test_an_elastic_chain_lies_between_hinged_and_rigid(tmp_path):
    elastic, _ = _run("chain_elastic", tmp_path)
    mu, phi = _column(elastic, "moment"), _column(elastic, "relative_rotation")
    np.testing.assert_allclose(mu[1:-1], 100.0 * phi[1:-1], rtol=1e-9)
    peak = {name: _column(_run(name, tmp_path)[0], "displacement").max()
            for name in ("chain_hinged", "chain_rigid")}
    assert peak["chain_rigid"] < _column(elastic, "displacement").max() < peak["chain_hinged"]


def test_hinged_rigid_joints_are_open_inside_their_stops_and_locked_at_them(tmp_path):
    data, _ = _run("chain_hinged_rigid", tmp_path)
    for j in data["joints"][1:-1]:
        if j["state"] == "open":
            assert abs(j["relative_rotation"]) < LOCK and abs(j["moment"]) < 1e-9
        else:
            sign = {"locked +": 1, "locked -": -1}[j["state"]]
            assert j["relative_rotation"] == pytest.approx(sign * LOCK, rel=1e-12)
            assert sign * j["moment"] > 0
    assert sum(j["state"] != "open" for j in data["joints"][1:-1]) == 6


def test_the_half_equals_the_whole(tmp_path):
    """Joints 1-5 of the half are joints 1-5 of the whole chain; joint 6 of the half is the axis
    (the centre of pontoon 5), whose displacement lies at the whole chain's centre."""
    half, _ = _run("half_hinged_rigid", tmp_path)
    whole, _ = _run("chain_hinged_rigid", tmp_path)
    a, b = _column(half, "displacement"), _column(whole, "displacement")
    np.testing.assert_allclose(a[:5], b[:5], rtol=0, atol=1e-9 * np.abs(b).max())
    assert [j["state"] for j in half["joints"][:5]] == [j["state"] for j in whole["joints"][:5]]
    assert half["joints"][-1]["state"] == "axis"
    assert a[5] == pytest.approx(whole["members"][4]["heave"], rel=1e-9)


def test_appendix_h_first_event_at_the_printed_load_factor(tmp_path):
    """With the thesis's printed coefficients the first lock comes at Appendix H's R(1)."""
    from golden import appendix_h as gh
    r1 = next(float(f.value) for f in gh.load() if f.kind == "R" and f.cycle == 1)
    data, _ = _run("appendix_h_half_beams", tmp_path, "--coefficients", "printed")
    assert data["events"][0]["load_factor"] == pytest.approx(r1, rel=1e-9)
