"""The beam formulation with printed coefficients against the legacy PONTOON port (appendix G,
``legacy.pontoon``, IEEE double arithmetic) on Appendix H and on generated PONT.DAT cases.

What agrees and why the rest does not (legacy/QUIRKS.md, PONTOON entries):

* cycle 1 (every joint still pinned) of every whole-structure case (M0 = 2) without joint
  moments: R(1), every deflection, shear and moment, to 1e-6 of the largest value of its kind
  (plus half a unit of the last printed digit);
* later cycles differ: PONTOON locks on the chord rotation beside locked joints and unlocks on it
  (entry 12), snaps near-simultaneous events (11) and keeps the change beyond R = 1 (4); the
  clean solver uses element end slopes and unlocks at zero moment;
* symmetric halves (M0 = 1): the axis rotation comes from the row PONTOON leaves unreduced
  (entry 2), exactly zero only for exact coefficients, so cycle 1 differs when EI is small;
* continuous beams (M0 = 3): subroutine 22 enters subroutines 19 and 18 mid-way (entry 8);
* joint moments: PONTOON zeroes the rotation row of a pinned joint (entry 3), so a moment on a
  hinged joint (or a free end) is lost; the clean solver shares it between the two modules.
"""
import sys
from pathlib import Path

import numpy as np
import pytest

legacy_pontoon = pytest.importorskip("legacy.pontoon")
from golden import appendix_h as gh  # noqa: E402
from pontoon.io.inputs import read_pont_dat  # noqa: E402
from pontoon.io.report import report  # noqa: E402
from pontoon.solver import solve  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))
import pontdat_cases as pc  # noqa: E402
from test_pontoon_cli import APPENDIX_H_DAT  # noqa: E402

if not all(hasattr(pc, name) for name in ("fixed_cases", "describe", "screen_events")):
    pytest.skip("tests/pontdat_cases.py no longer has fixed_cases/describe/screen_events",
                allow_module_level=True)

KINDS = ("DEFL.Y", "SHEAR.Y", "MOMENT.Z")


def _both(text: str, tmp_path):
    out, screen = legacy_pontoon.run(text, masks="appendix-h", arithmetic="ieee")
    dat = tmp_path / "PONT.DAT"
    dat.write_text(text, encoding="latin-1")
    st = read_pont_dat(dat)
    res = solve(st, "beams", "printed")
    return ({f.key: f for f in gh.parse_report(out)}, {f.key: f for f in gh.parse_report(report(st, res))},
            screen, res)


def _no_event_where_pontoon_stops_at_213(exc, text: str, tmp_path) -> None:
    """PONTOON stops with "Subscript out of range in 213" when its chord-rotation test finds no
    joint reaching a limit (QUIRK 10: S1 stays 0 and line 213 reads J(-1)); the clean solver
    with PONTOON's rules must come to the same dead end, and say so."""
    from pontoon.errors import CyclingError

    assert "213" in str(exc), f"PONTOON stops for another reason: {exc}"
    dat = tmp_path / "PONT.DAT"
    dat.write_text(text, encoding="latin-1")
    with pytest.raises(CyclingError, match="QUIRK 10"):
        solve(read_pont_dat(dat), "beams", "printed", rules="pontoon")


def _cycle1_agrees(A, B):
    r_a, r_b = float(A[(1, "R", None, None)].value), float(B[(1, "R", None, None)].value)
    assert r_b == pytest.approx(r_a, rel=1e-6)
    for kind in KINDS:
        keys = [k for k in A if k[0] == 1 and k[1] == kind]
        a = np.array([float(A[k].value) for k in keys])
        b = np.array([float(B[k].value) for k in keys])
        tol = 1e-6 * np.abs(a).max() + 0.6 * 10.0 ** -A[keys[0]].places
        assert np.abs(a - b).max() <= tol, (kind, np.abs(a - b).max(), tol)


def test_appendix_h_events_in_pontoon_s_order(tmp_path):
    A, B, screen, res = _both(APPENDIX_H_DAT, tmp_path)
    _cycle1_agrees(A, B)
    theirs = [(j, "unlock" if "OPENED" in t else "lock") for _, j, t in pc.screen_events(screen)]
    ours = [(e.joint + 1, e.change.split()[0]) for e in res.events]
    # PONTOON's last change (joint 5 in cycle 5) lies beyond R = 1 (QUIRK 4)
    assert ours == theirs[:-1] == [(7, "lock"), (8, "lock"), (7, "unlock"), (6, "lock")]


WHOLE = [(name, case) for name, case in pc.fixed_cases()
         if "M0=2" in pc.describe(case) and "joint moments" not in pc.describe(case)][:25]


@pytest.mark.parametrize("name,case", WHOLE, ids=[n for n, _ in WHOLE])
def test_generated_whole_structures_cycle_1(name, case, tmp_path):
    try:
        A, B, _, _ = _both(case.text(), tmp_path)
    except legacy_pontoon.PontoonError as exc:      # the original stops on this input
        _no_event_where_pontoon_stops_at_213(exc, case.text(), tmp_path)
        return
    _cycle1_agrees(A, B)


# --- PONTOON's own event rules on the clean printed assembly (pontoon.path.pontoon_rules) ----------

H_EVENTS = [(7, "lock -"), (8, "lock +"), (7, "unlock -"), (6, "lock -"), (5, "lock -")]


def test_pontoon_rules_reproduce_appendix_h_cycles_1_to_3():
    """With PONTOON's rules the clean printed assembly gives Appendix H's five events (the last,
    joint 5, beyond R = 1: QUIRK 4) and every field of cycles 1-3 as printed.  Cycle 4 differs
    (R .46409 against .46070): PONTOON's Cholesky skips the zero pivot of the pinned rotation of
    joint 7 but keeps its column entry K(y_8, r_7) = 57.6, a residual of the printed decimals
    along subroutines 16, 15 and 19 ((11/280 - .0083 - 13/420) K L^2), which the clean solve drops."""
    from pontoon.reproduction.examples import appendix_h
    st = appendix_h()
    res = solve(st, "beams", "printed", rules="pontoon")
    assert [(e.joint + 1, e.change) for e in res.events] == H_EVENTS
    got = {f.key: f for f in gh.parse_report(report(st, res))}
    golden = [f for f in gh.load() if f.cycle <= 3]
    for kind in ("R",) + KINDS:
        fields = [f for f in golden if f.kind == kind]
        a = np.array([float(f.value) for f in fields])
        b = np.array([float(got[f.key].value) for f in fields])
        tol = 1e-6 * np.abs(a).max() + 0.6 * 10.0 ** -min(f.places for f in fields)
        assert np.abs(a - b).max() <= tol, kind


def _before_first_unlock(events, n_cycles):
    for k, (_, _, text) in enumerate(events):
        if "OPENED" in text:
            return events[k][0]
    return n_cycles


@pytest.mark.parametrize("name,case", [(n, c) for n, c in pc.fixed_cases()
                                       if "M0=2" in pc.describe(c)][:30],
                         ids=[n for n, c in pc.fixed_cases() if "M0=2" in pc.describe(c)][:30])
def test_pontoon_rules_match_the_port_until_the_first_unlock(name, case, tmp_path):
    """Until a joint first unlocks, no printed residual sits in a pinned rotation's column, and
    PONTOON's rules on the clean printed assembly give every load factor of the port to 1e-6."""
    try:
        out, screen = legacy_pontoon.run(case.text(), masks="appendix-h", arithmetic="ieee")
    except legacy_pontoon.PontoonError as exc:
        _no_event_where_pontoon_stops_at_213(exc, case.text(), tmp_path)
        return
    dat = tmp_path / "PONT.DAT"
    dat.write_text(case.text(), encoding="latin-1")
    res = solve(read_pont_dat(dat), "beams", "printed", rules="pontoon")
    theirs = [float(f.value) for f in gh.parse_report(out) if f.kind == "R"]
    ours = [s.load_factor for s in res.steps]
    upto = _before_first_unlock(pc.screen_events(screen), len(theirs))
    np.testing.assert_allclose(ours[:upto], theirs[:upto], rtol=1e-6)
