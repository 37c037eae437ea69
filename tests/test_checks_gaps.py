"""Tests for what a sampled mutation run found unchecked (issue 15): each was a surviving mutant.

* ROTN.Z and ``State.dof_rotation`` against Appendix H's ROTN.Z fields;
* the JSON members' ``joints`` pairs;
* the audit's measured effects (how docs/errata.md is made) and ``symbolic.effect.ei_scan``,
  whose result the audit text cites.

(The single-flip recovery of the load path's joint-state search: tests/test_checks_resolve.py.)
"""
from __future__ import annotations

import json
import re
from pathlib import Path

import numpy as np
import pytest

from golden import appendix_h as gh
from pontoon.io.report import report
from pontoon.io.result_json import to_dict
from pontoon.model import Connection, Loads, Module, Structure, Water
from pontoon.reproduction.examples import appendix_h
from pontoon.solver import solve

ROOT = Path(__file__).resolve().parents[1]


# -- ROTN.Z ---------------------------------------------------------------------------------------

def _golden_rotn(cycle: int) -> tuple[np.ndarray, int]:
    fields = sorted((f for f in gh.load() if f.cycle == cycle and f.kind == "ROTN.Z"),
                    key=lambda f: f.joint)
    assert [f.joint for f in fields] == list(range(1, 10))
    return np.array([float(f.value) for f in fields]), min(f.places for f in fields)


@pytest.fixture(scope="module")
def appendix_h_pontoon_rules():
    st = appendix_h()
    return st, solve(st, "beams", "printed", rules="pontoon")


@pytest.mark.parametrize("cycle", [1, 2, 3, 4])
def test_dof_rotation_is_appendix_h_rotn_z(appendix_h_pontoon_rules, cycle):
    """PONTOON's ROTN.Z is the rotation DOF, which a pinned joint does not have: it grows only
    while the joint is locked and keeps its value after the joint opens (joint 7 in cycles 3-5:
    0.002118 while 'pin').  With PONTOON's rules the clean printed assembly reproduces cycles 1-4
    (cycle 5 differs by PONTOON's Cholesky, docs/method.md section 8) to half a unit of the
    printed sixth decimal."""
    _, res = appendix_h_pontoon_rules
    golden, places = _golden_rotn(cycle)
    got = res.steps[cycle - 1].dof_rotation
    np.testing.assert_allclose(got, golden, rtol=0, atol=0.5 * 10.0 ** -places + 1e-12)
    if cycle >= 2:
        assert golden[6] > 0.002          # joint 7: the field that an empty ROTN.Z would miss


def test_report_rotn_z_column_is_appendix_h(appendix_h_pontoon_rules):
    st, res = appendix_h_pontoon_rules
    got = {f.key: f for f in gh.parse_report(report(st, res))}
    for cycle in (1, 2, 3, 4):
        golden, places = _golden_rotn(cycle)
        col = np.array([float(got[(cycle, "ROTN.Z", j, None)].value) for j in range(1, 10)])
        np.testing.assert_allclose(col, golden, rtol=0, atol=0.5 * 10.0 ** -places + 1e-12)


def _rigid_chain(lock: float) -> Structure:
    m = Module(2.0, 1.0, 0.4, 0.2)
    cons = [Connection.hinged(), Connection.rigid(), Connection.hinged_rigid(lock),
            Connection.hinged_rigid(lock)]
    return Structure([m] * 5, cons, Loads(5, centre_forces=[0.0, 0.0, 400.0, 0.0, 0.0]),
                     Water(1000.0, 9.81))


def test_dof_rotation_in_rigid_modules_counts_only_locked_or_rigid_rotation():
    """Rigid modules have a slope on each side of every joint, so ``rotation`` (the mean slope)
    moves at a pinned joint too; ROTN.Z must not: 0 at a hinge, the whole rotation at a rigid
    joint, and at a hinged-rigid joint the rotation gained since it locked."""
    st = _rigid_chain(2e-3)
    res = solve(st, "rigid-modules")
    locks = [e for e in res.events if e.change.startswith("lock")]
    assert locks, "the case must lock a joint"
    for s in res.steps:
        assert s.dof_rotation[1] == 0.0                                  # hinge: no rotation DOF
        np.testing.assert_allclose(s.dof_rotation[2], s.rotation[2], rtol=1e-12)   # rigid joint
        assert np.all(s.dof_rotation[[0, 5]] == 0.0)                     # free ends
    f = res.final
    assert abs(f.rotation[1]) > 1e-6 and abs(f.rotation[2]) > 1e-6
    for e in locks:
        j = e.joint
        at_lock = next(s for s in res.steps if s.load_factor == e.load_factor)
        assert f.states[j] != 0
        np.testing.assert_allclose(f.dof_rotation[j], f.rotation[j] - at_lock.rotation[j],
                                   rtol=0, atol=1e-12 * abs(f.rotation).max())
        assert abs(f.dof_rotation[j]) < abs(f.rotation[j])


# -- JSON members' joints ---------------------------------------------------------------------------

@pytest.mark.parametrize("form", ["rigid-modules", "beams"])
def test_json_members_join_the_joints_whose_moments_they_end_with(form):
    """Each member's ``joints`` pair names the joints at its ends (1-based, neighbours): its end
    moments are those joints' moments and its end displacements those joints' displacements."""
    m = Module(2.0, 1.0, 0.4, 0.2, EI=5e5)
    cons = [Connection.elastic(3e4), Connection.rigid(), Connection.hinged_rigid(1e-3),
            Connection.elastic(1e3)]
    st = Structure([m] * 5, cons, Loads(5, centre_forces=[100.0, -50.0, 400.0, 20.0, 60.0],
                                        joint_moments=[0, 30.0, 0, -20.0, 0, 0]),
                   Water(1000.0, 9.81))
    data = json.loads(json.dumps(to_dict(solve(st, form))))
    joints = {j["index"]: j for j in data["joints"]}
    scale = max(abs(j["moment"]) for j in data["joints"])
    assert [mb["joints"] for mb in data["members"]] == [[i, i + 1] for i in range(1, 6)]
    for mb in data["members"]:
        left, right = (joints[i] for i in mb["joints"])
        assert mb["end_moments"][0] == pytest.approx(left["moment"], abs=1e-9 * scale)
        assert mb["end_moments"][1] == pytest.approx(right["moment"], abs=1e-9 * scale)
    moments = [j["moment"] for j in data["joints"]]
    assert max(abs(x) for x in moments[1:-1]) > 1.0     # the pairs are tested on non-zero moments


# -- the audit's measured effects (docs/errata.md) ------------------------------------------------

legacy_needed = pytest.mark.skipif(
    not __import__("importlib").util.find_spec("legacy.pontoon"), reason="legacy.pontoon missing")


@legacy_needed
@pytest.mark.parametrize("literal", [".01524", ".081", ".03333"])
def test_each_wrong_decimal_is_in_appendix_h(literal):
    """Appendix H contains each of the three wrong decimals: the port as printed reproduces 294
    of the 300 golden fields in IEEE double (300 with its x87 model), and with that one decimal
    corrected fewer; the effect's summary (the errata's effect column) says so."""
    from symbolic import audit
    eff = audit.measured_effect(literal)
    fields = eff["appendix_h"]["appendix_h_fields"]
    assert fields["printed_coefficients"] == {"matched": 294, "total": 300}
    assert fields["corrected"]["matched"] < 294
    text = audit.summary(eff)
    assert text.startswith("Appendix H: ")
    assert f"fields 294->{fields['corrected']['matched']}/300" in text


@legacy_needed
def test_01524_is_the_shear_appendix_h_prints_at_the_axis():
    from symbolic import audit
    h = audit.measured_effect(".01524")["appendix_h"]
    axis = next(float(f.value) for f in gh.load()
                if (f.cycle, f.kind, f.joint, f.member) == (5, "SHEAR.Y", 9, 8))   # -3272.5105
    eq = h["equilibrium"]
    assert eq["printed"]["shear_at_last_joint"] == pytest.approx(axis, abs=1e-3)
    assert abs(eq["corrected"]["shear_at_last_joint"]) < 1e-3 * abs(axis)


@pytest.fixture
def cheap_effects(monkeypatch):
    """audit.build(True) with every measurement replaced by a recorded-shape stand-in (the real
    one takes minutes): the wiring from errata to the effect column is what is tested."""
    from symbolic import audit, effect
    calls = []

    def fake(key):
        calls.append(key)
        case = {"same_event_sequence": True, "max_rel_change": {"y": 0.01},
                "load_factors": {"printed": [0.1], "corrected": [0.2]},
                "equilibrium": {k: {"shear_at_last_joint": 1.0, "max_moment_jump": 2.0}
                                for k in ("printed", "corrected")},
                "appendix_h_fields": {"printed_coefficients": {"matched": 294, "total": 300},
                                      "corrected": {"matched": 200, "total": 300}}}
        return {"correction": f"fix {key}", "appendix_h": case}
    monkeypatch.setattr(audit, "measured_effect", fake)
    monkeypatch.setattr(effect, "available", lambda: True)
    # the prose findings come from the real numbers: a stand-in section
    monkeypatch.setattr(audit, "_findings", lambda: ["## Findings", "", "- stand-in finding", ""])
    audit.build.cache_clear()
    yield calls
    audit.build.cache_clear()


def test_every_code_erratum_and_only_those_get_a_measured_effect(cheap_effects):
    from symbolic import audit
    items = audit.errata(True)
    with_effect = {e.id for e in items if isinstance(e.effect, dict)}
    code = {e.id for e in items if e.cls in ("code", "rounding")}
    # the code errata (wrong coefficients and subroutines, and the correctly rounded decimals,
    # whose rounding is measured too), and PONTOON:60 (undecidable: its solve is measured
    # against an exact one)
    assert with_effect == code | {"PONTOON:60"}
    assert len(code) >= 33 and cheap_effects


def test_the_effect_column_of_errata_md_holds_each_code_erratum_s_effect(cheap_effects):
    """... and the findings in prose (audit._findings) stand after the classes and before 'All
    corrections together'.  Survivor (run of seed 1517): symbolic/audit.py:191, ``lines +=
    _findings()`` deleted."""
    from symbolic import audit
    md = audit.to_markdown(True)
    assert "\n## Findings\n\n- stand-in finding\n" in md
    assert md.index("Classes: ") < md.index("## Findings") < md.index("## All corrections together")
    rows = {r.split(" | ")[0].lstrip("| "): r for r in md.splitlines() if r.startswith("| ")}
    for e in audit.errata(True):
        cells = [c.strip() for c in rows[e.id].strip().strip("|").split(" | ")]
        effect = cells[-1]
        if isinstance(e.effect, dict):
            assert effect == audit.summary(e.effect) != ""
            assert effect.startswith("Appendix H: ")
        else:
            assert "Appendix H: R(1)" not in effect


def test_pontoon_audit_measures_the_effects_unless_told_not_to(cheap_effects, tmp_path, capsys):
    """The command line's switch: ``pontoon audit`` measures each code erratum's effect,
    ``pontoon audit --no-effect`` measures none and says so in the effect column.  Survivor (run
    of seed 1217): pontoon/commands/audit.py:43, ``measure = not args.no_effect`` without the
    ``not`` (the default measured nothing, --no-effect measured everything)."""
    from pontoon.cli import main
    off, on = tmp_path / "off.md", tmp_path / "on.md"
    assert main(["audit", "--no-effect", "--md", str(off)]) == 0
    assert cheap_effects == []
    assert "| not yet measured (effect measurement switched off) |" in off.read_text()
    assert main(["audit", "--md", str(on)]) == 0
    assert len(cheap_effects) >= 33
    assert "switched off" not in on.read_text() and "| Appendix H: R(1) " in on.read_text()
    capsys.readouterr()


def test_checked_in_errata_give_every_code_erratum_an_effect():
    """docs/errata.md (generated with the real measurements): every code erratum's (and every
    rounded decimal's) row has a
    measured effect, which starts with the first case it changes (Appendix H for the decimals,
    the continuous beam for line 486's subroutine)."""
    from symbolic import audit
    md = (ROOT / "docs" / "errata.md").read_text(encoding="utf-8")
    rows = {r.split(" | ")[0].lstrip("| "): r for r in md.splitlines() if r.startswith("| ")}
    code = [e for e in audit.errata(False) if e.cls in ("code", "rounding")]
    assert len(code) >= 33
    for e in code:
        effect = rows[e.id].strip().strip("|").split(" | ")[-1].strip()
        assert effect.startswith(("Appendix H: R(1)", "4.1.10.1 (EI=17000): R(1)",
                                  "beam M0=3: R(1)")), (e.id, effect[:60])
        if any(lit.startswith(".") for lit in e.literals):
            assert effect.startswith("Appendix H: R(1)"), (e.id, effect[:60])


@legacy_needed
def test_ei_scan_supports_what_the_audit_text_cites():
    """The audit text says: no EI between A and B makes the exact-coefficient program give more
    than K of the 6 printed load factors of section 4.1.10.1.  Scan 8 EIs over that range (the
    claim was measured on 40): none exceeds K, the fitted EI = 17000 reaches it, and the printed
    coefficients give more (5 at EI = 17000), so the scan can tell them apart."""
    from symbolic import audit, effect
    md = (ROOT / "docs" / "errata.md").read_text(encoding="utf-8")
    claim = re.search(r"ei_scan`: no EI between (\d+) and (\d+) makes the exact-coefficient "
                      r"program give more than (\d+) of the 6", md)
    assert claim, "docs/errata.md no longer cites ei_scan"
    lo, hi, k = (int(x) for x in claim.groups())
    eis = list(np.geomspace(lo, hi, 7)) + [17000.0]
    scan = effect.ei_scan(eis, audit.correction_for("all"))
    assert [e for e, _, _ in scan] == pytest.approx(eis)
    matched = {e: m for e, m, _ in scan}
    assert max(matched.values()) <= k
    assert matched[17000.0] == k
    printed = effect.ei_scan([17000.0])
    assert printed[0][1] == 5 > k


def test_a_measured_erratum_that_appendix_h_shows_says_so_in_its_evidence(cheap_effects):
    """With fewer golden fields matched once corrected (294 -> 200 in the stand-in), the evidence
    says Appendix H contains the erratum.  Survivor: symbolic/audit.py:101 (the comparison
    deleted, every erratum read 'Appendix H does not show it')."""
    from symbolic import audit
    measured = [e for e in audit.errata(True) if isinstance(e.effect, dict)]
    assert measured
    for e in measured:
        assert "Appendix H itself contains it" in e.evidence and "corrected only 200" in e.evidence

