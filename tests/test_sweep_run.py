"""`pontoon sweep` runs: the same rows in-process, on the process pool and on a Dask LocalCluster;
a killed worker or a SIGKILLed run, rerun, completes the sweep with every case exactly once;
a rerun skips what was written; each row is the clean solver's answer for its case."""
from __future__ import annotations

import math
import os
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import numpy as np
import pytest

from pontoon.cli import main
from pontoon.sweep import cases, load_spec
from pontoon.sweep.runner import run
from pontoon.sweep.store import PARTS, read

ROOT = Path(__file__).resolve().parents[1]
TABLE1 = ROOT / "golden" / "reference" / "cases" / "table1_hinged_rigid.toml"

SPEC = f"""[base]
case = "{TABLE1}"
[load]
kind = "centre_force"
positions = "all"
magnitudes = [147.15, -98.1]
[locks]
distribution = "uniform"
tolerance = 0.1
relative = true
samples = 2
[sweep]
seed = 3
batch = 3
"""   # 9 positions x 2 magnitudes x 2 lock samples = 36 cases, 12 batches


def spec_file(tmp_path: Path, text: str = SPEC) -> Path:
    p = tmp_path / "spec.toml"
    p.write_text(text)
    return p


def rows(folder: Path) -> list[dict]:
    """The rows of a sweep folder, NaN as None so that rows compare with ==."""
    def clean(v):
        if isinstance(v, float) and math.isnan(v):
            return None
        if isinstance(v, list):
            return [clean(x) for x in v]
        return v
    return [{k: clean(v) for k, v in r.items()} for r in read(folder).to_pylist()]


@pytest.fixture(scope="module")
def cluster():
    from distributed import LocalCluster

    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                      dashboard_address=None) as c:
        yield c


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("ref")
    spec = load_spec(spec_file(tmp))
    summary = run(spec, tmp / "out", "in-process", progress=False)
    assert summary.complete and summary.ran == 36 and summary.failed == 0
    return spec, rows(tmp / "out")


def test_each_row_is_the_solver_answer_for_its_case(reference):
    from pontoon.solver import solve

    spec, ref = reference
    assert [r["case"] for r in ref] == list(range(36))
    for i in (0, 7, 35):
        c = cases.case(spec, i)
        result = solve(cases.structure(spec, c), "rigid-modules", "derived")
        assert ref[i]["displacement"] == result.final.displacement.tolist()
        assert ref[i]["events"] == len(result.events)
        assert ref[i]["position"] == c.position and ref[i]["magnitude"] == c.magnitude


def test_extremes_over_the_load_path_include_its_start_and_end(reference):
    """The path starts unloaded (w = 0) and ends at the final state: min <= 0, final <= max."""
    _, ref = reference
    for r in ref:
        lo, hi, w = (np.array(r[k]) for k in ("displacement_min", "displacement_max", "displacement"))
        assert (lo <= 0).all() and (hi >= 0).all(), r["case"]
        assert (lo <= w).all() and (w <= hi).all(), r["case"]
        assert r["max_displacement"] == hi.max()


def test_moving_load_is_where_the_row_says(reference):
    """Under a downward load on module p the largest displacement is at one of module p's
    joints or beyond it toward the nearer free end (section 4.1.10.2: the loaded end sinks)."""
    _, ref = reference
    for r in ref:
        if r["magnitude"] > 0:
            p, j = r["position"], r["max_displacement_joint"]
            assert j in (p, p + 1) or (p <= 2 and j == 1) or (p >= 8 and j == 10), r


def test_same_rows_in_process_on_the_pool_and_on_a_local_cluster(tmp_path, reference, cluster):
    spec, ref = reference
    pool = run(spec, tmp_path / "pool", "processes", workers=2, progress=False)
    assert pool.ran == 36 and pool.workers == 2
    assert rows(tmp_path / "pool") == ref
    dask = run(spec, tmp_path / "dask", "scheduler", scheduler=cluster.scheduler_address,
               progress=False)
    assert dask.ran == 36
    assert rows(tmp_path / "dask") == ref


def test_rerun_skips_done_cases_and_max_cases_gives_a_quick_look(tmp_path, reference):
    spec, ref = reference
    out = tmp_path / "out"
    first = run(spec, out, "in-process", max_cases=10, progress=False)
    assert (first.done_before, first.ran, first.complete) == (0, 10, False)
    assert [r["case"] for r in rows(out)] == list(range(10))
    second = run(spec, out, "in-process", progress=False)
    assert (second.done_before, second.ran, second.complete) == (10, 26, True)
    third = run(spec, out, "in-process", progress=False)
    assert (third.done_before, third.ran) == (36, 0)
    assert rows(out) == ref


def test_a_killed_worker_still_completes_the_sweep_every_case_once(tmp_path, reference, cluster):
    from distributed import Client

    spec, ref = reference
    out = tmp_path / "out"
    with Client(cluster) as client:
        pids = list(client.run(os.getpid).values())
        killed = []

        def kill_one():
            deadline = time.time() + 120
            while time.time() < deadline and not list((out / PARTS).glob("part-*")):
                time.sleep(0.02)
            os.kill(pids[0], signal.SIGKILL)
            killed.append(pids[0])

        t = threading.Thread(target=kill_one)
        t.start()
        summary = run(spec, out, client=client, progress=False)
        t.join()
    assert killed, "the worker was not killed"
    assert summary.complete
    got = rows(out)
    assert [r["case"] for r in got] == list(range(36))      # each case once
    assert got == ref


def test_a_run_killed_with_sigkill_resumes_to_the_same_rows(tmp_path, reference):
    _, ref = reference
    out = tmp_path / "out"
    cmd = [sys.executable, "-m", "pontoon.cli", "sweep", str(spec_file(tmp_path)), "--out",
           str(out), "--in-process", "--quiet"]
    env = dict(os.environ, PYTHONPATH=str(ROOT) + os.pathsep + os.environ.get("PYTHONPATH", ""))
    proc = subprocess.Popen(cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    deadline = time.time() + 300
    while time.time() < deadline and len(list((out / PARTS).glob("part-*"))) < 2:
        time.sleep(0.01)
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    written = len({r["case"] for r in rows(out)})
    assert 0 < written < 36, f"the run was killed too late to test anything ({written} cases)"
    (out / PARTS / ".tmp-half-written").write_bytes(b"PAR1 half")   # a batch cut off mid-write
    done = subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr
    assert f"({written} already there, {36 - written} solved now" in done.stdout
    assert not (out / PARTS / ".tmp-half-written").exists()
    assert rows(out) == ref
    assert (out / "envelope.json").exists() and (out / "figures" / "envelope.png").exists()


def test_another_spec_is_refused_in_a_sweep_folder(tmp_path, capsys, reference):
    out = tmp_path / "out"
    assert main(["sweep", str(spec_file(tmp_path)), "--out", str(out), "--in-process",
                 "--quiet", "--max-cases", "3"]) == 0
    before = sorted(p.name for p in (out / PARTS).iterdir())
    other = spec_file(tmp_path, SPEC.replace("seed = 3", "seed = 4"))
    assert main(["sweep", str(other), "--out", str(out), "--in-process"]) == 2
    assert "holds a sweep of a different spec" in capsys.readouterr().err
    assert sorted(p.name for p in (out / PARTS).iterdir()) == before


def test_summary_files_the_user_replaced_are_not_overwritten(tmp_path, capsys):
    out = tmp_path / "out"
    spec = spec_file(tmp_path)
    assert main(["sweep", str(spec), "--out", str(out), "--in-process", "--quiet",
                 "--max-cases", "4"]) == 0
    (out / "envelope.json").write_text("my own notes")
    assert main(["sweep", str(spec), "--out", str(out), "--in-process", "--quiet"]) == 2
    assert "envelope.json exists and is not the file pontoon sweep wrote" in capsys.readouterr().err
    assert (out / "envelope.json").read_text() == "my own notes"


def test_envelope_is_the_extreme_over_the_rows(reference, tmp_path):
    from pontoon.sweep.envelope import envelope

    spec, ref = reference
    run(spec, tmp_path / "out", "in-process", progress=False)
    env = envelope(read(tmp_path / "out"), spec.base, spec.total)
    wmax = np.array([r["displacement_max"] for r in ref]).max(axis=0)
    locked = np.array([r["ever_locked"] for r in ref]).mean(axis=0)
    assert np.array_equal(env.displacement_max, wmax)
    assert np.array_equal(env.p_lock, locked)
    assert env.cases == 36 and env.failed == 0


def test_a_given_client_s_workers_set_the_batch_size(tmp_path, reference):
    """run(client=...) sizes its batches for the client's own workers, as runner.batch_size's
    docstring says (about 8 batches per worker): 36 cases on a 2-worker client are 12 batches of
    ceil(36 / (8 x 2)) = 3, each written as one part (sample B's survivor runner.py:118: the
    worker count of a given client deleted, its batches were sized for 1 worker, 5 cases each)."""
    from distributed import Client

    import dataclasses

    spec, ref = reference
    spec = dataclasses.replace(spec, batch=0)         # the spec's default: no batch size given
    out = tmp_path / "out"
    with Client(processes=False, n_workers=2, threads_per_worker=1, dashboard_address=None) as client:
        summary = run(spec, out, client=client, progress=False)
    assert summary.complete and summary.ran == 36
    parts = sorted((out / PARTS).glob("part-*"))
    assert [len(read_part(p)) for p in parts] == [3] * 12
    assert rows(out) == ref


def read_part(path: Path) -> list[dict]:
    import pyarrow.parquet as pq
    return pq.read_table(path).to_pylist()
