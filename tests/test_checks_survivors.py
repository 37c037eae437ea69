"""Tests written for the survivors of the recorded mutation run (docs/verification.md)."""
from __future__ import annotations

import os
import re
from pathlib import Path

import numpy as np
import pytest
import sympy as sp

ROOT = Path(__file__).resolve().parents[1]
THESIS = ROOT.parent / "shared" / "seed" / "articulations-in-floating-arrays.txt"


def test_hydrostatic_roll_stiffness_from_first_principles_is_eq_3_42():
    """C = rho g L b d GM_T with GM_T = d/2 + b^2/(12 d) - D/2 (eq 3.44, printed as GM_t).
    Survivor: symbolic/hydrostatics.py:39, V (z_B - z_G) as V / (z_B - z_G)."""
    from symbolic import hydrostatics as H
    gm_t = H.d / 2 + H.b**2 / (12 * H.d) - H.D / 2
    assert sp.simplify(H.roll_stiffness() - H.rho * H.g * H.L * H.b * H.d * gm_t) == 0
    # by hand for Table 1's module (0.6 x 0.28 x 0.2 m, draft 0.03 m, kgf: g = 1):
    # GM_T = 0.015 + 0.0784/0.36 - 0.1 = 0.132777..., C = 5.04 * 0.132777... = 0.6692 kgf m
    v = {H.rho: 1000, H.g: 1, H.L: sp.Rational(6, 10), H.b: sp.Rational(28, 100),
         H.D: sp.Rational(2, 10), H.d: sp.Rational(3, 100)}
    assert H.roll_stiffness().subs(v) == sp.Rational(1000 * 6 * 28, 10 * 100) * (
        sp.Rational(3, 200) + sp.Rational(784, 3600) - sp.Rational(1, 10)) * sp.Rational(3, 100)


def _thesis_lines() -> list[str]:
    if not THESIS.exists():
        if os.environ.get("CI"):
            pytest.fail(f"{THESIS} is missing (CI is set: the thesis must sit beside the clone)")
        pytest.skip(f"{THESIS} is missing: clone beside ../shared")
    return THESIS.read_text(encoding="utf-8").splitlines()


def test_every_printed_pontoon_line_is_on_the_thesis_line_it_cites():
    """symbolic.printed.pontoon.LINES: (program line, thesis text line, statement); the statement
    stands on that thesis line (blanks and case aside).  Survivor: a thesis line number changed
    (symbolic/printed/pontoon.py:196, 4842 -> 4843)."""
    from symbolic.printed.pontoon import LINES
    thesis = _thesis_lines()
    norm = lambda t: re.sub(r"\s+", "", t.replace("\\quad", "")).upper()   # noqa: E731 (OCR's LaTeX spacing)
    # line 321's art holds a tab where the thesis has "\text" (a "\t" escape in LINES)
    missing = [(p, t, s) for p, t, s in LINES
               if norm(s.replace("\t", "\\t")) not in norm(thesis[t - 1])]
    assert missing == []
    assert len(LINES) > 250


def test_every_printed_fortran_statement_is_on_the_thesis_line_it_cites():
    """symbolic.printed.fortran.STATEMENTS: (program, routine, statement, thesis text line); the
    statement stands on that line (blanks, case and the OCR's escaped ``\\*`` aside;
    tests/test_symbolic_guard.py checks the statements against legacy/sources only).  Survivor
    (run of seed 1517): symbolic/printed/fortran.py:301, RIGID2's COND line 3936 -> 3937."""
    from symbolic.printed.fortran import STATEMENTS
    thesis = _thesis_lines()
    norm = lambda t: re.sub(r"\s+", "", t.replace("\\*", "*")).upper()   # noqa: E731
    cited = [(p, r, s, t) for p, r, s, t in STATEMENTS if t is not None]
    assert len(cited) > 250
    assert [c for c in cited if norm(c[2]) not in norm(thesis[c[3] - 1])] == []


def test_end_state_hinge_force_difference_is_relative_to_the_uniform_load():
    """The force scale of check_end_state includes the uniform load's resultant q L on a module.
    A hinge force off by delta, on a chain whose largest force is q L (L = 3), reads
    delta / (q L).  Survivor: pontoon/checks/end_state.py:97, q L as q / L."""
    from pontoon.checks.end_state import check_end_state
    from pontoon.model import Connection, Loads, Module, Structure, Water
    from pontoon.solver import solve
    m = Module(3.0, 1.0, 0.5, 0.25)
    q = 2000.0
    s = Structure([m] * 3, [Connection.hinged()] * 2, Loads(3, uniform=[q, 0.0, 0.0]),
                  Water(1000.0, 9.81))
    res = solve(s, "rigid-modules")
    assert np.abs(res.final.end_shear).max() < q * 3.0          # q L is the largest force
    delta = 1e-3 * q
    res.final.end_shear = res.final.end_shear.copy()
    res.final.end_shear[1, 0] += delta
    check = check_end_state(s, res)
    assert check.differences["hinge_force"] == pytest.approx(delta / (q * 3.0), rel=1e-6)


def test_the_audit_lists_exactly_the_errata_of_the_checked_in_errata_md():
    """docs/errata.md's errata table and audit.errata() name the same items, in both directions
    (tests/test_symbolic_audit.py checks only that each current erratum is in the file), and the
    file's count of checked items is the audit's.  Survivor: symbolic/audit_text.py:302, the
    entries of the chapter 3 matrices (eq 3.27, 3.28, 3.33) dropped."""
    from symbolic import audit
    md = (ROOT / "docs" / "errata.md").read_text(encoding="utf-8")
    # the errata tables: every section from the first after the findings up to the side-by-side
    body = md.split("\n## PONTOON's decimal coefficients", 1)[0].split("\n## All corrections together", 1)[1]
    listed = {row.split(" | ")[0].lstrip("| ").strip() for row in body.splitlines()
              if row.startswith("| ") and not row.startswith("| id ")}
    items = audit.build(False)
    assert listed == {e.id for e in items if e.status == "differs"}
    checked = int(re.search(r"Checked (\d+) items", md).group(1))
    assert checked == len(items)


def test_a_pont_dat_half_structure_equals_the_whole_it_is_half_of():
    """A symmetric half (M0 = 1, N joints) read from PONT.DAT solves to the first N - 1 joints
    of the whole structure (M0 = 2, 2N - 2 joints, the centre member split by the axis) with
    the mirrored joint loads, whichever joint carries them: here the joint next to the axis,
    the one pontoon/io/pont_dat.py's half-structure branch must leave alone.  Survivor (run of
    seed 1517): pontoon/io/pont_dat.py:145, ``jf[-1] = 0.0`` (the axis joint's force, moved
    into the centre load) as ``jf[-2] = 0.0``, which dropped that load."""
    import sys
    from fractions import Fraction as F

    sys.path.insert(0, str(ROOT / "tests"))
    import pontdat_cases as pc
    from pontoon.io.pont_dat import read_pont_dat
    from pontoon.solver import solve

    N, a, ee, ai = 6, F(3), F(200000), F(1, 64)
    half_loads = [F(0)] * N
    half_loads[N - 2] = a
    whole_loads = [F(0)] * (2 * N - 2)
    whole_loads[N - 2] = whole_loads[N - 1] = a
    half, whole = (pc.PontDat(m0, len(af), ee, (ai,), (F(1),), F(1), F(1), F(2), None,
                              tuple(af), None)
                   for m0, af in ((1, half_loads), (2, whole_loads)))
    dh = solve(read_pont_dat(half.text()), "beams").final.displacement
    dw = solve(read_pont_dat(whole.text()), "beams").final.displacement
    assert np.abs(dw).max() > 1.0                              # the loads move it
    np.testing.assert_allclose(dh[:N - 1], dw[:N - 1], rtol=0, atol=1e-9 * np.abs(dw).max())
    np.testing.assert_allclose(dw, dw[::-1], rtol=0, atol=1e-9 * np.abs(dw).max())


def test_no_effect_runs_no_legacy_port_and_says_so(monkeypatch):
    """``pontoon audit --no-effect`` (audit.build(False)) measures nothing: the legacy port is
    never run, and each code erratum's effect says the measurement was switched off.
    Survivor (run of seed 1517): symbolic/audit.py:117, the ``return e`` after the switched-off
    text deleted, which measured every effect anyway."""
    from symbolic import audit

    def no_port(key):
        raise AssertionError(f"the effect of {key} was measured with measurement switched off")
    monkeypatch.setattr(audit, "measured_effect", no_port)
    items = audit.build.__wrapped__(False)          # not the cached build of another test
    code = [e for e in items if e.cls == "code"]
    assert code
    assert all(e.effect == "not yet measured (effect measurement switched off)" for e in code)


def test_a_port_output_longer_or_shorter_than_expected_is_told_where_it_ends():
    """compare_bytes on a port that writes one line too many (or too few): the first differing
    line is where the expected file (or the port's) ends, and that side reads '<end of file>'.
    Survivor (run of seed 1517, confirm stage not run): pontoon/conformance/compare.py:72,
    ``first < len(a)`` as ``first <= len(a)``, an IndexError on the longer port output."""
    from pontoon.conformance.compare import compare_bytes
    expected = b"line 1\r\n 0.14715E+03\r\n"
    (longer,) = compare_bytes("fort.1", expected, expected + b"extra\r\n")
    assert (longer.status, longer.where, longer.expected, longer.got) == \
        ("fail", "line 3", "<end of file>", "extra")
    assert "the text differs" in longer.note
    (shorter,) = compare_bytes("fort.1", expected, b"line 1\r\n")
    assert (shorter.where, shorter.expected, shorter.got) == ("line 2", " 0.14715E+03", "<end of file>")


@pytest.mark.skipif(not __import__("importlib").util.find_spec("legacy.pontoon"),
                    reason="legacy.pontoon missing")
def test_the_findings_are_measured_and_agree_with_appendix_h_and_the_physics():
    """audit._findings() run with the real measurements (the effect tests replace it by a
    stand-in): its numbers agree with what they must be independently of the audit: R(1) as
    printed is Appendix H's R( 1 )= .1074984... (golden), with every coefficient exact the joints
    balance and the free beam under p settles by p/K = 1 to round-off, and the checked-in
    docs/errata.md holds the section as generated.  Survivor (run of seed 1217):
    symbolic/audit.py:283, ``h = allc["appendix_h"]`` deleted (a NameError whenever
    docs/errata.md is regenerated)."""
    from golden import appendix_h as gh
    from symbolic import audit
    lines = audit._findings()
    text = "\n".join(lines)
    r1 = next(float(f.value) for f in gh.load() if f.cycle == 1 and f.kind == "R")
    moves = re.search(r"R\(1\) moves from (\d\.\d{4}) to (\d\.\d{4})", text)
    assert moves and float(moves.group(1)) == round(r1, 4) != float(moves.group(2))
    balance = re.search(r"With every coefficient exact the joints balance to (\S+) and the axis "
                        r"shear is (\S+);", text)
    assert balance and abs(float(balance.group(1))) < 1e-5 and abs(float(balance.group(2))) < 1e-5
    settle = re.search(r"largest \|y - p/K\| = (\S+)\)", text)
    assert settle and float(settle.group(1)) < 1e-9
    md = (ROOT / "docs" / "errata.md").read_text(encoding="utf-8")
    assert "\n".join(lines[2:]).strip() in md


@pytest.mark.parametrize("foreign", ['{"writer": "a spreadsheet", "fingerprint": "x"}', "not json"])
def test_a_sweep_json_that_pontoon_sweep_did_not_write_is_refused_and_left_alone(
        tmp_path, capsys, foreign):
    """A --out folder whose sweep.json another program wrote (or that is not JSON) is refused
    with its own rule, one line, and left as it was.  Survivor (run of seed 1217):
    pontoon/sweep/store.py:93, ``if not ok:`` deleted (a foreign sweep.json was taken for a
    sweep of another spec, or, not JSON, crashed)."""
    from pontoon.cli import main
    case = ROOT / "golden" / "reference" / "cases" / "table1_hinged_rigid.toml"
    spec = tmp_path / "spec.toml"
    spec.write_text(f'[base]\ncase = "{case}"\n[load]\nkind = "centre_force"\npositions = [1]\n'
                    'magnitudes = [147.15]\n')
    out = tmp_path / "mine"
    out.mkdir()
    (out / "sweep.json").write_text(foreign)
    assert main(["sweep", str(spec), "--out", str(out), "--in-process"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "Traceback" not in err
    assert f"--out = '{out}': holds a sweep.json that pontoon sweep did not write" in err
    assert sorted(p.name for p in out.iterdir()) == ["sweep.json"]
    assert (out / "sweep.json").read_text() == foreign


def test_every_derived_integrand_of_chapter_4_integrates_to_its_element_entry():
    """Each chapter 4 integrand the audit derives (eqs 4.48-4.54: EI y_r'' y_c'', K y_r y_c,
    p y_r) integrates over the member to its entry of the derived bending or foundation matrix
    or load vector (themselves checked against the textbook 12-6-4-2 and 156-22-54-13 /420
    matrices in tests/test_symbolic_elements.py), so the audit compares the thesis's printed
    integrands with the right ones.  Survivor (run of seed 1217): symbolic/audit_text.py:81,
    ``EI * y_r'' * y_c''`` as ``EI / y_r'' * y_c''`` (only the derived column of the A
    integrands' errata changed)."""
    from symbolic import audit_text as T
    from symbolic.elements.derive import bending_matrix, foundation_matrix, load_vector
    from symbolic.symbols import L, mu
    seen = set()
    for e in T.chapter4_entries():
        if not e.item.endswith("integrand"):
            continue
        kind, name = e.item.split(" ", 1)
        m, r = name[0], int(name[1]) - 1
        ends = T.KIND[kind]
        target = (load_vector(ends)[r] if m == "P" else
                  (bending_matrix(ends) if m == "A" else foundation_matrix(ends))[r, int(name[2]) - 1])
        integral = sp.integrate(sp.sympify(e.derived, locals=T._LOC4), (mu, 0, L))
        assert sp.simplify(integral - target) == 0, (e.id, e.derived, target)
        seen.add(m)
    assert seen == {"A", "B", "P"}


def test_a_symmetric_half_reports_the_slopes_of_the_whole():
    """Beams: the slopes a symmetric half reports on both sides of each of its joints are the
    whole structure's (and zero at the axis, by symmetry) at every step, Appendix H's half
    (derived coefficients) against its mirror image.  Survivor (run of seed 1217):
    pontoon/formulations/beams.py:261, the centre element's left-end slope written to row
    ``slrow(e1, 2)`` (the axis) instead of ``slrow(e1, 1)`` (the joint left of it): the
    displacements, moments and shears, which the half = whole property compares, are unchanged."""
    from pontoon.reproduction.examples import appendix_h
    from pontoon.solver import solve
    half = appendix_h()
    n = half.n
    h, w = solve(half, "beams"), solve(half.mirrored(), "beams")
    assert [round(s.load_factor, 9) for s in h.steps] == sorted(
        {round(s.load_factor, 9) for s in w.steps})
    scale = max(np.abs(w.final.slope).max(), 1e-300)
    assert scale > 1e-3
    for sh in h.steps:
        sw = next(s for s in w.steps if abs(s.load_factor - sh.load_factor) < 1e-9)
        np.testing.assert_allclose(sh.slope[:n], sw.slope[:n], rtol=0, atol=1e-9 * scale)
        assert abs(sh.slope[n, 0]) < 1e-9 * scale


def _l_shaped_mat():
    """Three modules at (0, 0), (1, 0), (1, 1) of a 2 x 2 grid, (0, 1) empty: the Mat API
    accepts a grid with an empty position (pontoon.model.mat_checks refuses only negative or
    repeated positions); the TOML cases build full grids (Mat.grid)."""
    from pontoon.model.mat import COLUMN, ROW, Edges, Mat, MatConnection
    from pontoon.model.mat_loads import MatLoads
    c = MatConnection()
    edges = Edges.from_list([(0, 1, COLUMN, c), (1, 2, ROW, c)])
    return Mat(np.array([0, 1, 1]), np.array([0, 0, 1]), np.full(3, 0.6), np.full(3, 0.28),
               np.full(3, 0.2), np.full(3, 0.03), edges, MatLoads(3), gap=0.01)


def test_an_empty_grid_position_holds_no_module():
    """Mat.index() marks an empty grid position -1, which centres() and the mat plots skip: the
    module numbers of a full column and a full row of an L-shaped mat keep their places.
    Survivor (run of seed 1217): pontoon/model/mat.py:169, ``np.full(..., -1)`` as
    ``np.full(..., 1)`` (the empty position taken for module 2: its centre moved to row 1)."""
    mat = _l_shaped_mat()
    assert mat.index().tolist() == [[0, -1], [1, 2]]
    x, y = mat.centres()
    np.testing.assert_allclose(y[[0, 1]], [0.14, 0.28 + 0.01 + 0.14])   # column 1, full
    np.testing.assert_allclose(x[[1, 2]], [0.3, 0.6 + 0.01 + 0.3])      # row 2, full


def test_the_modules_of_one_grid_row_share_their_y_when_a_position_is_empty():
    """Found while classifying mat.py:169 (seed 1217): centres() added the sizes up over the
    modules present only, so module (1, 1) after the empty (0, 1) sat at y = 0.14, beside
    (1, 0) at y = 0.43.  An empty position now takes its grid row's and column's size."""
    x, y = _l_shaped_mat().centres()
    assert y[1] == pytest.approx(y[2]) == pytest.approx(0.28 + 0.01 + 0.14)
    assert x[0] == pytest.approx(x[1]) == pytest.approx(0.3)
    assert x[2] == pytest.approx(0.6 + 0.01 + 0.3)


@pytest.mark.parametrize("formulation", ["rigid-modules", "beams"])
def test_the_fast_path_counts_a_whole_structure_update_as_a_refresh(formulation):
    """Path.stats['refreshes'] (the benchmarks' column) counts the first solve, the periodic
    refreshes and each commit whose windows cover the whole structure.  A 9-module chain is
    shorter than one window, and under mirror-symmetric loads the events come in tied mirror pairs, which
    the fast path commits outside its compiled loop (loadpath.resolve): one refresh per tie.
    Survivor (run of seed 1217): pontoon/path/fast.py:312, that count deleted (refreshes 1)."""
    from collections import Counter

    from pontoon.model import Connection, Loads, Module, Structure, Water
    from pontoon.path.fast import fast_load_path
    from pontoon.solver import build
    n = 9
    cf = np.abs(np.sin(0.37 * np.arange(n))) * 150
    cf = 0.5 * (cf + cf[::-1])
    s = Structure([Module(0.6, 0.28, 0.2, 0.03, EI=50.0)] * n,
                  [Connection.hinged_rigid(0.004)] * (n - 1), Loads(n, centre_forces=cf),
                  Water(1000.0, 9.81))
    path = fast_load_path(build(s, formulation))
    at = Counter(round(e.load_factor, 9) for e in path.events)
    ties = [lf for lf, k in at.items() if k > 1]
    assert len(ties) >= 4
    assert path.stats["refreshes"] == 1 + len(ties)


def test_a_sweep_may_vary_the_lock_angles_of_joint_2_but_not_of_joint_1(tmp_path):
    """locks.joints numbers a chain's joints from 1: joint 1 is the free end, the first joint a
    lock tolerance can apply to is joint 2.  Survivor (run of seed 1217):
    pontoon/sweep/spec.py:214, ``low=2`` as ``low=3`` (joint 2 refused as off the structure)."""
    from pontoon.errors import ValidationError
    from pontoon.sweep import load_spec
    case = ROOT / "golden" / "reference" / "cases" / "table1_hinged_rigid.toml"
    spec = tmp_path / "spec.toml"
    text = (f'[base]\ncase = "{case}"\n[load]\nkind = "centre_force"\npositions = [1]\n'
            'magnitudes = [147.15]\n[locks]\ntolerance = 0.001\nsamples = 2\njoints = JOINTS\n')
    spec.write_text(text.replace("JOINTS", "[2, 9]"))
    assert load_spec(spec).locks.joints == (2, 9)
    spec.write_text(text.replace("JOINTS", "[1]"))
    with pytest.raises(ValidationError, match=r"joint 1 is off the structure \(joints 2\.\.9\)"):
        load_spec(spec)


def test_every_printed_pontoon_statement_is_the_listing_s_line_of_its_number():
    """symbolic.printed.pontoon.LINES: each row's statement is the line of that BASIC number in
    legacy/sources/PONTOON.BAS (blanks and case aside), except where the listing was repaired
    or the thesis text wraps: line 176 (the OCR's ``FA(2*I1)``, legacy/sources/REPAIRS.md),
    line 321 (a REM drawing), and REM lines the thesis breaks (the printed text is the start of
    the source's).  Survivor (run of seed 1217): symbolic/printed/pontoon.py:25, BASIC line 75
    given as 76 (the guard compares only the decimals of each numbered line)."""
    from symbolic.printed.pontoon import LINES
    src = {}
    for raw in (ROOT / "legacy" / "sources" / "PONTOON.BAS").read_text(encoding="latin-1").splitlines():
        m = re.match(r"\s*(\d+) ?(.*)$", raw)
        if m:
            src[int(m.group(1))] = m.group(2)
    norm = lambda t: re.sub(r"\s+", "", t).upper()          # noqa: E731
    other = [(n, t) for n, _, t in LINES if norm(t) != norm(src.get(n, ""))
             and not (t.startswith("REM ") and norm(src.get(n, "")).startswith(norm(t)))]
    assert [n for n, _ in other] == [176, 321], other
    assert len(LINES) > 250


@pytest.mark.parametrize("end", [0, -1])
def test_the_joint_conditions_check_sees_a_moment_at_a_free_end(end):
    """``pontoon solve --check``'s joint conditions: a free end carries no moment.  A solved
    chain passes; the same end state with 1 % of the largest joint moment planted on either free
    end fails, and the check names that end.  Survivor (run of seed 1217):
    pontoon/checks/solution.py:95, the free ends' note deleted."""
    from pontoon.checks.solution import joint_conditions
    from pontoon.model import Connection, Loads, Module, Structure
    from pontoon.solver import solve
    n = 8
    s = Structure.uniform(Module(0.6, 0.28, 0.2, 0.03), n, Connection.hinged_rigid(0.003),
                          Loads(n, centre_forces=[150.0, 0, 0, 40.0, 0, 0, 0, 90.0]))
    res = solve(s, "rigid-modules")
    assert joint_conditions(s, res).ok
    mu = res.final.moment
    mu[end] = 0.01 * np.abs(mu).max()
    check = joint_conditions(s, res)
    assert not check.ok
    assert f"joint {(end % (n + 1)) + 1} (free end) moment" in check.detail


def test_a_mat_case_without_a_module_table_names_the_table():
    """A mat case file needs its [module] table: one ValidationError naming ``case.module``, not
    a KeyError (exit 3).  Survivor (fresh sample, seed 1219 on 64db845):
    pontoon/io/mat_case.py:143, that refusal deleted."""
    from pontoon.errors import ValidationError
    from pontoon.io.mat_case import mat_from_case
    with pytest.raises(ValidationError) as info:
        mat_from_case({"mat": {"rows": 2, "columns": 2}})
    assert info.value.field == "case.module"
    assert "[module] table is required" in info.value.rule


def test_the_subroutine_of_each_pontoon_line_is_the_listing_s():
    """symbolic.printed.pontoon.subroutine_of against the transcribed listing's own
    ``REM SUBROUTINE NO.k`` lines (line 453 spells it ``SUBROUTIN``): every line from such a REM up to the next one belongs to
    subroutine k (3 and 5-22: the subroutines the printed forms are looked up in).  Survivor
    (fresh sample, seed 1219 on 64db845): symbolic/printed/pontoon.py:326, ``return 3``
    deleted (subroutine 3's lines 171-210 taken for the main program)."""
    import re
    from pathlib import Path

    from symbolic.printed.pontoon import subroutine_of
    text = (Path(__file__).parents[1] / "legacy" / "sources" / "PONTOON.BAS").read_text()
    numbers = [int(m.group(1)) for m in re.finditer(r"^(\d+) ", text, re.M)]
    starts = {int(m.group(1)): int(m.group(2))
              for m in re.finditer(r"^(\d+) REM SUBROUTINE? NO\.(\d+)", text, re.M)}
    bounds = sorted(starts) + [max(numbers) + 1]
    checked = 0
    for start, end in zip(bounds, bounds[1:]):
        k = starts[start]
        if k == 3 or k >= 5:
            for n in numbers:
                if start <= n < end:
                    assert subroutine_of(n) == k, (n, k)
                    checked += 1
    assert subroutine_of(95) is None
    assert checked > 100


def test_pontoon_rules_on_rigid_modules_are_refused_by_name(tmp_path, capsys):
    """``--rules pontoon`` acts on beam elements: with rigid modules it is one line naming
    ``--rules``, exit 2, nothing written.  Survivor (fresh sample, seed 1219 on 64db845):
    pontoon/commands/solve.py:173, that refusal deleted (the rigid chain solved with the
    physical rules instead)."""
    from pathlib import Path

    from pontoon.cli import main
    case = Path(__file__).parents[1] / "examples" / "chain_hinged_rigid.toml"
    out = tmp_path / "r.json"
    rc = main(["solve", str(case), "--formulation", "rigid-modules", "--rules", "pontoon",
               "--json", str(out), "--progress", "never"])
    err = capsys.readouterr().err
    assert rc == 2 and "--rules" in err and "beam formulation only" in err
    assert len(err.strip().splitlines()) == 1 and not out.exists()


def test_solve_mat_keeps_the_steps_unless_told_not_to():
    """pontoon.solver.solve_mat's documented default keeps every step (keep_steps=True).
    Survivor (fresh sample, seed 1219 on 64db845): pontoon/solver.py:144, that default False."""
    from pontoon.model import Module, Water
    from pontoon.model.mat import Mat, MatConnection
    from pontoon.model.mat_loads import MatLoads
    from pontoon.solver import solve_mat
    f = np.zeros(6)
    f[[1, 4]] = 3e4
    c = MatConnection("hinged-rigid", lock_positive=0.004)
    mat = Mat.grid(2, 3, Module(2.0, 1.5, 0.6, 0.3), c, c, loads=MatLoads(6, force=f),
                   water=Water(1000, 9.81), gap=0.05)
    kept = solve_mat(mat)
    assert len(kept.events) >= 1
    assert len(kept.steps) > len(solve_mat(mat, keep_steps=False).steps)


def test_the_fortran_cond_latent_error_is_reported_as_not_exact():
    """The audit's COND entry says the symmetrising COND with ALPHA != 0 is NOT the exact
    condensation (docs/errata.md: 'equal to exact with alpha != 0: False'), from the
    symmetrising branch.  Survivor (fresh sample, seed 1219 on 64db845):
    symbolic/audit_fortran.py:76, ``run(C.fortran_cond, True)`` as ``False`` (the
    non-symmetrising branch, which is exact, reported instead)."""
    from symbolic.audit_fortran import fortran_entries
    texts = [str(e) for e in fortran_entries() if "equal to exact with alpha" in str(e)]
    assert texts and all("equal to exact with alpha != 0: False" in t for t in texts)


def test_the_hydrostatic_stiffness_is_of_heave_and_pitch_by_default():
    """symbolic.hydrostatics.stiffness_matrix() is the (z, theta) stiffness of eqs 3.2-3.5
    unless three DOFs are asked for.  Survivor (fresh sample, seed 1219 on 64db845):
    symbolic/hydrostatics.py:52, the default 2 as 3."""
    from symbolic.hydrostatics import stiffness_matrix
    assert stiffness_matrix().shape == (2, 2)
    assert stiffness_matrix(3).shape == (3, 3)
