"""Running a sweep: batches of cases submitted as Dask futures, written as each one finishes.

One code path for every backend: a ``distributed.Client`` is made for

- ``in-process``: a scheduler and one single-threaded worker in this process (``processes=False``);
- ``processes`` (the default): a ``LocalCluster`` of N single-threaded worker processes (N = all
  cores unless given);
- ``scheduler``: an existing Dask cluster at ``tcp://HOST:PORT`` (its workers need pontoon
  installed, the same version);

and the batches go to it with ``client.submit(run_batch, spec, ids)``; finished batches come back
through ``distributed.as_completed`` in whatever order and are written one Parquet file each
(pontoon.sweep.store).  A batch whose worker dies is rerun by Dask on another worker; a run that
is killed loses only the batches in flight, and a rerun of the same spec skips what was written.
"""
from __future__ import annotations

import logging
import math
import os
import sys
import time
from dataclasses import dataclass
from pathlib import Path

from pontoon.sweep.evaluate import run_batch
from pontoon.sweep.spec import Spec
from pontoon.sweep.store import Store

BACKENDS = ("in-process", "processes", "scheduler")


@dataclass
class RunSummary:
    """What a run did: ``total`` cases of the spec, ``done_before`` (skipped: already written),
    ``ran`` (solved now), ``failed`` (rows with an error, all runs), ``seconds``, ``backend``,
    ``workers``."""

    total: int
    done_before: int
    ran: int
    failed: int
    seconds: float
    backend: str
    workers: int

    @property
    def complete(self) -> bool:
        return self.done_before + self.ran == self.total


def batches(todo: list[int], size: int) -> list[list[int]]:
    """``todo`` cut into consecutive batches of ``size`` case ids."""
    return [todo[i:i + size] for i in range(0, len(todo), size)]


def batch_size(spec: Spec, remaining: int, workers: int) -> int:
    """``spec.batch``, or enough batches for about 8 per worker, 1..100 cases each."""
    if spec.batch:
        return spec.batch
    return max(1, min(100, math.ceil(remaining / (8 * max(1, workers)))))


def client_for(backend: str, workers: int | None = None, scheduler: str | None = None):
    """A ``distributed.Client`` for ``backend`` (see the module docstring) and its worker count."""
    from distributed import Client, LocalCluster

    if backend == "in-process":
        client = Client(processes=False, n_workers=1, threads_per_worker=1,
                        dashboard_address=None, silence_logs=logging.ERROR)
    elif backend == "processes":
        cluster = LocalCluster(n_workers=workers or os.cpu_count() or 1, threads_per_worker=1,
                               processes=True, dashboard_address=None,
                               silence_logs=logging.ERROR)
        client = Client(cluster)
    elif backend == "scheduler":
        try:
            client = Client(scheduler, timeout="20s")
        except (OSError, TimeoutError, ValueError, TypeError) as exc:
            from pontoon.errors import ValidationError
            raise ValidationError("--scheduler", scheduler, "cannot be reached as a Dask "
                                  f"scheduler ({type(exc).__name__}: {exc})") from None
    else:
        raise ValueError(f"backend {backend!r}: must be one of {BACKENDS}")
    count = sum(w.get("nthreads", 1) for w in client.scheduler_info()["workers"].values())
    return client, max(1, count)


def _close(client) -> None:
    cluster = getattr(client, "cluster", None)
    client.close()
    if cluster is not None:
        cluster.close()


def run(spec: Spec, out: str | Path, backend: str = "processes", workers: int | None = None,
        scheduler: str | None = None, max_cases: int | None = None, progress: bool = True,
        client=None) -> RunSummary:
    """Run the cases of ``spec`` not yet written in ``out`` (at most ``max_cases`` of them, in
    case order) and write each finished batch there.  ``client``: an existing
    ``distributed.Client`` to use instead of making one (it is left open)."""
    from distributed import as_completed
    from tqdm import tqdm

    start = time.perf_counter()
    with Store.open(out, spec.fingerprint(), spec.describe()) as store:
        done = store.done()
        todo = [i for i in range(spec.total) if i not in done]
        if max_cases is not None:
            todo = todo[:max_cases]
        ran = 0
        own = client is None
        count = 0
        if todo:
            if own:
                client, count = client_for(backend, workers, scheduler)
            else:
                count = max(1, len(client.scheduler_info()["workers"]))
            bar = tqdm(total=spec.total, initial=len(done), unit="case", file=sys.stderr,
                       disable=not progress, mininterval=0.5 if sys.stderr.isatty() else 5.0,
                       dynamic_ncols=True, desc="sweep")
            try:
                shared = client.scatter(spec, broadcast=True)
                futures = [client.submit(run_batch, shared, ids, pure=False)
                           for ids in batches(todo, batch_size(spec, len(todo), count))]
                for fut in as_completed(futures):
                    rows = fut.result()
                    store.write_batch(rows)
                    ran += len(rows)
                    bar.update(len(rows))
                    fut.release()
            finally:
                bar.close()
                if own:
                    _close(client)
        failed = _failed(store)
    return RunSummary(spec.total, len(done), ran, failed, time.perf_counter() - start,
                      backend if own or not todo else "client", count)


def _failed(store: Store) -> int:
    import pyarrow.compute as pc

    t = store.table()
    return int(pc.sum(pc.not_equal(t.column("error"), "")).as_py() or 0) if t.num_rows else 0
