"""`pontoon solve` as a user meets it: the summary, validity warnings, --check, --plot, --steps,
progress on stderr, options that do not apply, and help texts (issue 14, "The command line and
the results")."""
import io
import json
from pathlib import Path

import numpy as np
import pytest

from pontoon.cli import main
from pontoon.io.progress import Progress

ROOT = Path(__file__).resolve().parents[1]
CASE = ROOT / "golden" / "reference" / "case-format.toml"
REF = ROOT / "golden" / "reference" / "cases"

ONE_MODULE = """[water]
density = 1000.0
g = 9.81
[module]
length = 2.0
breadth = 1.0
height = 0.5
draft = 0.2
[structure]
modules = 1
[loads]
centre_forces = {{ 1 = {F} }}
"""


def _run(argv, capsys):
    rc = main(["solve", *map(str, argv)])
    out, err = capsys.readouterr()
    assert "Traceback" not in err
    return rc, out, err


def _case(tmp_path, text, name="case.toml"):
    path = tmp_path / name
    path.write_text(text)
    return path


# --- summary ----------------------------------------------------------------------------------

def test_summary_gives_counts_and_the_largest_displacement_with_unit_and_place(capsys):
    rc, out, _ = _run([CASE], capsys)
    assert rc == 0
    data = {}
    for line in out.splitlines():
        key, _, rest = line.partition(": ")
        data[key] = rest
    assert "9 modules, 10 joints" in out.splitlines()[0]
    assert "coefficients n/a (rigid modules have no element coefficients)" in out
    assert data["end state (load factor 1)"] == "2 free end, 2 open, 2 locked +, 4 locked -"
    assert data["largest displacement"].startswith("0.0253638 m down, at joint 5")


def test_summary_of_a_long_path_stays_short(tmp_path, capsys):
    """60 hinged-rigid modules under a uniform load with a central peak: dozens of events; the
    summary lists a dozen and counts the rest, instead of one line per event."""
    text = CASE.read_text().split("[loads]")[0].replace("modules = 9", "modules = 60")
    text += "[loads]\nuniform = { " + ", ".join(f"{m} = {40.0 + 25 * (m % 7)}" for m in
                                                  range(1, 61)) + " }\n"
    rc, out, _ = _run([_case(tmp_path, text), "--json", tmp_path / "r.json"], capsys)
    events = json.loads((tmp_path / "r.json").read_text())["events"]
    assert rc == 0 and len(events) > 20
    assert f"more events (all of them: --json)" in out
    assert len(out.splitlines()) < 25
    # the first six and the last six events, and the count of those between (docs/results.md)
    lines = out.splitlines()
    i = next(k for k, ln in enumerate(lines) if ln.startswith("load path: "))
    assert lines[i].startswith(f"load path: {len(events)} events at ")
    want = [f"  load factor {e['load_factor']:.6f}  joint {e['joint']:d}  {e['change']}"
            for e in events]
    assert lines[i + 1:i + 7] == want[:6]
    assert lines[i + 7] == f"  ... {len(events) - 12} more events (all of them: --json) ..."
    assert lines[i + 8:i + 14] == want[-6:]


# --- validity warnings -------------------------------------------------------------------------

@pytest.mark.parametrize("force,warned", [(5800.0, False), (5950.0, True)])
def test_deck_submerged_warning_at_the_freeboard(tmp_path, capsys, force, warned):
    """One free module heaves F / (rho g L b) = F / 19620 m; its freeboard is 0.5 - 0.2 = 0.3 m,
    reached at F = 5886 N: below it no warning, above it one, on stderr and in the notes."""
    out_json = tmp_path / "r.json"
    rc, out, err = _run([_case(tmp_path, ONE_MODULE.format(F=force)), "--json", out_json], capsys)
    assert rc == 0
    notes = json.loads(out_json.read_text())["notes"]
    assert ("submerges its deck" in err) == warned
    assert any("submerges its deck" in n for n in notes) == warned
    if warned:
        assert f"sinks {force / 19620:.4g}" in err and "freeboard (height - draft) 0.3" in err


def test_the_issues_20_kn_case_warns_of_all_three(tmp_path, capsys):
    """Five hinged modules, 20 kN on the centre one: ends rise beyond the draft, the centre
    sinks beyond the freeboard, modules pitch far beyond 0.1 rad.  Still an answer (exit 0)."""
    text = ONE_MODULE.format(F=20000.0).replace("modules = 1", "modules = 5").replace(
        "{ 1 = 20000.0 }", "{ 3 = 20000.0 }") + '[connection]\nkind = "hinged"\n'
    rc, out, err = _run([_case(tmp_path, text)], capsys)
    assert rc == 0
    for what in ("leave the water", "submerge their deck", "beyond the small-angle limit 0.1 rad"):
        assert what in err
    assert "3 validity warnings" in out


def test_no_warning_for_the_thesis_case(capsys):
    rc, out, err = _run([CASE], capsys)
    assert rc == 0 and "warning" not in err + out


# --- --check ------------------------------------------------------------------------------------

def test_check_passes_and_prints_its_residuals(capsys):
    rc, out, _ = _run([CASE, "--check"], capsys)
    assert rc == 0
    assert "check vertical equilibrium:" in out and "check joint conditions:" in out
    assert "independent QP: passed" in out and "kkt stationarity" in out


def test_check_fails_with_exit_4_when_the_answer_is_wrong(capsys, monkeypatch):
    """A planted error: the solver's end-state displacements 1 % too large.  Equilibrium
    (foundation reactions against the loads) and the independent QP both see it."""
    import pontoon.solver as solver
    real = solver.solve

    def wrong(*args, **kwargs):
        result = real(*args, **kwargs)
        result.final.displacement = result.final.displacement * 1.01
        result.heave = result.heave * 1.01
        return result

    monkeypatch.setattr(solver, "solve", wrong)
    rc, out, err = _run([CASE, "--check"], capsys)
    assert rc == 4 and "a check failed" in err
    assert "check vertical equilibrium: 1.00e-02" in out and "FAILED" in out


def test_check_shows_that_printed_coefficients_break_equilibrium(tmp_path, capsys):
    """The thesis's printed beam coefficients (docs/errata.md) do not balance the foundation
    against the load: on Appendix H by about 6 %.  The derived ones do, to round-off."""
    case = REF / "appendix_h_beams_printed.toml"
    rc, out, _ = _run([case, "--check"], capsys)
    assert rc == 4 and "check vertical equilibrium: 6.28e-02" in out
    rc, out, _ = _run([case, "--check", "--coefficients", "derived"], capsys)
    assert rc == 0 and "not applicable (beams" in out


# --- --plot, --steps ----------------------------------------------------------------------------

@pytest.mark.parametrize("case", ["case-format.toml", "cases/half_hinged_rigid_rigid_modules.toml",
                                  "cases/mixed_beams_derived.toml"])
def test_plot_writes_a_png(tmp_path, capsys, case):
    pytest.importorskip("matplotlib")
    png = tmp_path / "shape.png"
    rc, out, _ = _run([ROOT / "golden" / "reference" / case, "--plot", png], capsys)
    assert rc == 0 and f"wrote {png} (plot)" in out
    data = png.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 10_000


def test_plot_without_matplotlib_is_refused_before_anything_runs(tmp_path, capsys, monkeypatch):
    import builtins
    real = builtins.__import__

    def no_mpl(name, *args, **kwargs):
        if name == "matplotlib" or name.startswith("matplotlib."):
            raise ImportError(name)
        return real(name, *args, **kwargs)

    monkeypatch.setattr(builtins, "__import__", no_mpl)
    rc, _, err = _run([CASE, "--plot", tmp_path / "p.png", "--json", tmp_path / "r.json"], capsys)
    assert rc == 2 and "--plot = " in err and "needs matplotlib" in err
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("argv,written", [(["--no-steps"], "none"), (["--steps", "all"], "all"),
                                          ([], "events")])
def test_steps_option(tmp_path, capsys, argv, written):
    out = tmp_path / "r.json"
    assert _run([CASE, "--json", out, *argv], capsys)[0] == 0
    data = json.loads(out.read_text())
    assert data["steps_written"] == written
    assert (len(data["steps"]) == 0) == (written == "none")


# --- progress -----------------------------------------------------------------------------------

class _Clock:
    def __init__(self):
        self.t = 0.0

    def __call__(self):
        return self.t


def test_progress_lines_carry_events_load_factor_and_rate():
    clock, err = _Clock(), io.StringIO()
    p = Progress("auto", interval=2.0, stream=err, clock=clock)
    p.start("1000 modules (beams)")
    for k in range(1, 101):            # 100 events over 10 s
        clock.t = k * 0.1
        p(k, k / 100)
    p.done(100, 140)
    lines = err.getvalue().splitlines()
    assert lines[0] == "pontoon solve: solving 1000 modules (beams) ..."
    assert lines[1] == "pontoon solve: 20 events, load factor 0.2000, 10 events/s, 2 s"
    assert len(lines) == 7 and lines[-1].startswith("pontoon solve: solved in 10.0 s: 100 events")


def test_progress_is_silent_for_a_short_solve_in_auto_mode():
    clock, err = _Clock(), io.StringIO()
    p = Progress("auto", stream=err, clock=clock)
    p.start("9 modules")
    clock.t = 0.5
    p(3, 0.4)
    p.done(3, 4)
    assert err.getvalue() == ""


def test_progress_follows_the_real_load_path():
    """The load path's progress callback feeds Progress: with no minimum interval, one line per
    callback, the events counting up to the path's and the load factor growing to 1."""
    import re
    from pontoon.io.inputs import load_case
    from pontoon.solver import solve
    structure, _ = load_case(CASE)
    err = io.StringIO()
    p = Progress("always", interval=0.0, stream=err)
    p.start("9 modules")
    result = solve(structure, progress=p)
    lines = err.getvalue().splitlines()[1:]
    got = [(int(a), float(b)) for a, b in (re.match(r"pontoon solve: (\d+) events, load factor "
                                                    r"([\d.]+), ", ln).groups() for ln in lines)]
    assert len(got) >= 5 and got[-1] == (len(result.events), 1.0)
    assert all(a <= b for a, b in zip(got, got[1:]))


def test_progress_on_stderr_of_a_real_run(tmp_path, capsys):
    """--progress always: the start line, and the end line with the events and the rate (the
    lines in between come from the load path's progress callback, every 2 s)."""
    rc, out, err = _run([CASE, "--progress", "always"], capsys)
    lines = err.splitlines()
    assert rc == 0 and lines[0] == "pontoon solve: solving 9 modules (rigid-modules) ..."
    assert lines[-1].startswith("pontoon solve: solved in ") and "10 events (" in lines[-1]
    assert "events/s" in lines[-1] and "solving" not in out


# --- options that do not apply; help ------------------------------------------------------------

def test_printed_coefficients_with_rigid_modules_are_refused(tmp_path, capsys):
    rc, _, err = _run([CASE, "--coefficients", "printed"], capsys)
    assert rc == 2 and err.count("\n") == 1
    assert "--coefficients = 'printed': applies to the beam formulation only" in err
    text = CASE.read_text().replace('coefficients = "derived"', 'coefficients = "printed"')
    assert 'coefficients = "printed"' in text
    rc, _, err = _run([_case(tmp_path, text)], capsys)
    assert rc == 2 and "solve.coefficients = 'printed'" in err


def test_coefficients_and_steps_that_do_not_apply_are_refused(tmp_path, capsys):
    rc, _, err = _run([CASE, "--coefficients", "derived"], capsys)
    assert rc == 2 and "--coefficients = 'derived': applies to the beam formulation only" in err
    rc, _, err = _run([CASE, "--no-steps"], capsys)
    assert rc == 2 and "--steps = 'none': applies only with --json FILE" in err
    rc, _, err = _run([CASE, "--rules", "pontoon"], capsys)
    assert rc == 2 and "applies to the beam formulation only" in err


def test_help_gives_defaults_and_units_without_internal_words(capsys):
    with pytest.raises(SystemExit):
        main(["solve", "--help"])
    text = " ".join(capsys.readouterr().out.split())
    with pytest.raises(SystemExit):
        main(["--help"])
    top = capsys.readouterr().out
    for word in ("pontoon.commands", "dispatcher"):
        assert word not in text + top
    for needed in ("default", "moment per radian", "force x length^2", "Exit status", "docs/"):
        assert needed in text


def test_a_progress_mode_other_than_auto_always_never_is_refused():
    """--progress auto|always|never (pontoon.io.progress.MODES): another mode is a programming
    error, refused by name; the default is 'auto'."""
    with pytest.raises(ValueError, match=r"^progress mode 'sometimes': must be one of \('auto', "
                                         r"'always', 'never'\)$"):
        Progress("sometimes")
    assert Progress().mode == "auto"
