"""What ``pontoon sweep`` prints after a run (pontoon/commands/sweep.py): the count line (done of
total, already there, solved now, the rate, backend and workers), the largest displacement at
its joint (or a mat's module) and the largest |moment|, the cases still to go after
--max-cases, and the failed cases on stderr with exit status 3.  The run and the summary files
are stand-ins (hand-made RunSummary and envelope), so each case costs milliseconds."""
from __future__ import annotations

from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest

import pontoon.sweep.outputs as outputs
import pontoon.sweep.runner as runner
from pontoon.cli import main

ROOT = Path(__file__).resolve().parents[1]
TABLE1 = ROOT / "golden" / "reference" / "cases" / "table1_hinged_rigid.toml"


@pytest.fixture
def sweep(tmp_path, monkeypatch, capsys):
    spec = tmp_path / "spec.toml"
    spec.write_text(f'[base]\ncase = "{TABLE1}"\n[load]\nkind = "centre_force"\npositions = [1, 5]\n'
                    "magnitudes = [10.0]\n")

    def run(summary, env):
        monkeypatch.setattr(runner, "run", lambda *a, **k: summary)
        monkeypatch.setattr(outputs, "write_summary", lambda store, spec: env)
        rc = main(["sweep", str(spec), "--out", str(tmp_path / "out"), "--quiet", "--in-process"])
        out, err = capsys.readouterr()
        return rc, out.splitlines(), err.splitlines()
    return run, tmp_path / "out"


def _summary(**kw):
    base = dict(total=10, done_before=3, ran=4, seconds=2.0, backend="processes", workers=2,
                failed=0, complete=False)
    return SimpleNamespace(**{**base, **kw})


ENV = SimpleNamespace(worst=4, displacement_max=np.array([0, 1, 2, 3, 0.0123456789, 0]),
                      moment_abs_max=np.array([np.nan, 2.5, 7.25, 1.0]))


def test_the_count_line_the_largest_values_and_the_cases_to_go(sweep):
    run, out = sweep
    rc, lines, err = run(_summary(), ENV)
    assert (rc, err) == (0, [])
    assert lines == [f"sweep: 7 of 10 cases in {out} (3 already there, 4 solved now in 2.0 s, "
                     "2.0 cases/s, processes, 2 worker(s))",
                     "  largest displacement 0.0123457 at joint 5; largest |moment| 7.25",
                     "  3 cases to go: rerun without --max-cases to finish"]


def test_a_complete_sweep_of_no_time_and_no_envelope(sweep):
    run, out = sweep
    rc, lines, err = run(_summary(done_before=10, ran=0, seconds=0.0, complete=True,
                                  backend="in-process", workers=1), SimpleNamespace(worst=None))
    assert (rc, err) == (0, [])
    assert lines == [f"sweep: 10 of 10 cases in {out} (10 already there, 0 solved now in 0.0 s, "
                     "0.0 cases/s, in-process, 1 worker(s))"]


def test_failed_cases_are_told_on_stderr_with_exit_3(sweep):
    run, out = sweep
    rc, lines, err = run(_summary(failed=2, complete=True, done_before=6), ENV)
    assert rc == 3 and len(lines) == 2
    assert err == ["pontoon sweep: 2 case(s) failed; their rows give the reason (column 'error')"]
