"""Square hinged-rigid mats on the load path (issues 10, 11): full and fast path, events, seconds.

Each R x R mat of 2 m x 1 m modules (draft 0.2 m, height 0.5 m, gap 0.05 m, water 1000 kgf/m^3
with g = 1) has every connector hinged-rigid in both rotations (lock angles +-0.002 rad) and
carries a uniform pressure of 10 kgf/m^2 with a point load of 40 R kgf at the centre module: the
centre sags, its connectors lock, closed loops of locked connectors form (indeterminate moments)
and some stops unlock as the load grows.  The load path is pontoon.path.loadpath.load_path on
pontoon.formulations.rigid_mat.RigidMat: one sparse Schur-complement factorization per solve
and, where locked loops leave the moments free, the linear programme of admissible multiplier
rates (pontoon.formulations.mat_rates) over the loops' rows.

    PYTHONPATH=. python benchmarks/mat_loadpath.py                 # 5, 10, 20, 40 and 100
    PYTHONPATH=. python benchmarks/mat_loadpath.py --sizes 5 10    # chosen sizes
    PYTHONPATH=. python benchmarks/mat_loadpath.py --max-seconds 900

Times: wall seconds and CPU seconds (``time.process_time``; on a shared machine the wall time
is several times the CPU time).  A size whose path has not ended after ``--max-seconds`` (wall)
is reported with the events it reached,
the load factor and the seconds (marked 'stopped'; a path that stops with CyclingError is
marked 'cycled'), so the output always says how far it got.  The CPU time per solve is printed
beside it (an event costs one or more solves); ``--every N`` prints a progress line every N
events; ``--compare`` times one solve at the end state by the path's solve and by the former
one (minimum-norm multipliers at every solve) in the same process.

``--breakdown`` splits each path's CPU seconds, the full path's and then the fast path's, into
where they go (``Breakdown``: the SuperLU factorizations of the Schur complement, its assembly,
the solves with the factors, the probes for the undetermined rows, the linear programme of the
multiplier rates, the assembly of the active rows, the statics of the reported end state, the
fast path's border, and the rest: the load path's own bookkeeping):

    PYTHONPATH=. python benchmarks/mat_loadpath.py --sizes 20 40 --breakdown

``--series`` runs the fast path (pontoon.path.mat_fast: one factorization kept across events,
updated by a border) beside the full one in the same process: CPU seconds and seconds per
event for each, their ratio, whether they gave the same events (slot, change, load factor to
1e-10 relative), and the fast path's factorizations, bordered solves and the refactorizations
forced by drift and by a released slot of a locked loop (``loops``); the full path only while
its previous size took under ``--full-limit`` CPU seconds:

    PYTHONPATH=. python benchmarks/mat_loadpath.py --series --sizes 5 10 20 40 100 --full-limit 10
"""
from __future__ import annotations

import argparse
import time

import numpy as np

from benchmarks.loadpath_scaling import same_events
from pontoon.errors import CyclingError
from pontoon.formulations.rigid_mat import RigidMat
from pontoon.model import Module, Water
from pontoon.model.mat import Mat, MatConnection
from pontoon.model.mat_loads import MatLoads
from pontoon.path.loadpath import load_path


def case(size: int) -> Mat:
    """The R x R benchmark mat (see the module docstring)."""
    n = size * size
    force = np.zeros(n)
    force[(size // 2) * size + size // 2] = 40.0 * size
    hr = MatConnection("hinged-rigid", lock_positive=0.002)
    return Mat.grid(size, size, Module(2.0, 1.0, 0.5, 0.2), hr, hr,
                    loads=MatLoads(n, force=force, pressure=np.full(n, 10.0)),
                    water=Water(1000.0, 1.0), gap=0.05)


class Budget(RigidMat):
    """RigidMat that stops the path (TimeoutError) once ``seconds`` have passed."""

    def __init__(self, mat: Mat, seconds: float):
        super().__init__(mat)
        self.deadline = time.perf_counter() + seconds
        self.solves = 0

    def increment_for(self, states, phi, mu):
        if time.perf_counter() > self.deadline:
            raise TimeoutError
        self.solves += 1
        return super().increment_for(states, phi, mu)


def run(size: int, seconds: float, every: int = 0, compare: bool = False) -> str:
    mat = case(size)
    t0, c0 = time.perf_counter(), time.process_time()
    model = Budget(mat, seconds)
    reached = [0, 0.0]

    def progress(events: int, load_factor: float, *_):
        if every and events // every > reached[0] // every:
            print(f"  {size} x {size}: {events} events at load factor {load_factor:.6f}, "
                  f"{model.solves} solves, CPU {time.process_time() - c0:.1f} s", flush=True)
        reached[:] = [events, load_factor]
    path = None
    try:
        path = load_path(model, keep_steps=False, progress=progress)
        status = "done"
    except TimeoutError:
        status = "stopped"
    except CyclingError:
        status = "cycled"
    dt, cpu = time.perf_counter() - t0, time.process_time() - c0
    line = (f"{size:>4} x {size:<4} {mat.n:>7} modules {2 * mat.edges.size:>7} slots  "
            f"{status:>7} at load factor {reached[1]:.4f}  events {reached[0]:>6}  "
            f"solves {model.solves:>6}  wall {dt:9.2f} s  CPU {cpu:9.2f} s  "
            f"{cpu / max(model.solves, 1):8.3f} CPU s/solve")
    if compare and path is not None:
        line += "\n" + baseline(model, path.final)
    return line


class Breakdown:
    """Exclusive CPU seconds (``time.process_time``) per part of the mat load path, by wrapping
    the functions that do each part for the duration of a ``with`` block: a wrapped call's time
    less the time of the wrapped calls inside it goes to its part, so the parts add up to the
    path's time less the rest (the path's own bookkeeping).  The rates LP is counted whole (its
    row-independence factorization, schur.independent_rows, included)."""

    #: parts counted with every wrapped call inside them
    WHOLE = ("rates LP (mat_rates)",)

    PARTS = (("factorization (SuperLU of S)", "pontoon.formulations.schur", None, "_factor"),
             ("Schur complement S assembly", "pontoon.formulations.schur", "SchurSolve", "factor"),
             ("solves with the factors", "pontoon.formulations.schur", None, "_iterate"),
             ("undetermined rows (probes)", "pontoon.formulations.schur", "SchurSolve",
              "undetermined"),
             ("rates LP (mat_rates)", "pontoon.formulations.rigid_mat", None, "admissible_rates"),
             ("active rows G assembly", "pontoon.formulations.rigid_mat", "RigidMat",
              "constraints"),
             ("statics of the end state", "pontoon.formulations.mat_statics", None,
              "connector_forces"),
             # the fast path's parts (pontoon.formulations.schur_update)
             ("border: solves through it", "pontoon.formulations.schur_update", "BorderedSchur",
              "_apply"),
             ("border: new columns (kept factor)", "pontoon.formulations.schur_update",
              "KeptSchur", "_columns"),
             ("border: capacitance matrix", "pontoon.formulations.schur_update",
              "BorderedSchur", "__init__"),
             ("undetermined rows (probes)", "pontoon.formulations.schur_update",
              "BorderedSchur", "_probe"))

    def __init__(self):
        self.seconds: dict[str, float] = {}
        self._stack: list[float] = []
        self._undo: list = []
        self._whole = 0

    def _timed(self, label: str, f):
        whole = label in self.WHOLE

        def g(*args, **kwargs):
            if self._whole and not whole:
                return f(*args, **kwargs)
            self._whole += whole
            t = time.process_time()
            self._stack.append(0.0)
            try:
                return f(*args, **kwargs)
            finally:
                dt = time.process_time() - t
                inner = self._stack.pop()
                self._whole -= whole
                self.seconds[label] = self.seconds.get(label, 0.0) + dt - inner
                if self._stack:
                    self._stack[-1] += dt
        return g

    def __enter__(self) -> "Breakdown":
        import importlib
        for label, module, owner, name in self.PARTS:
            host = importlib.import_module(module)
            host = getattr(host, owner) if owner else host
            raw = host.__dict__[name]
            f = raw.__func__ if isinstance(raw, classmethod) else raw
            wrapped = self._timed(label, f)
            setattr(host, name, classmethod(wrapped) if isinstance(raw, classmethod) else wrapped)
            self._undo.append((host, name, raw))
        return self

    def __exit__(self, *exc) -> None:
        for host, name, raw in reversed(self._undo):
            setattr(host, name, raw)
        self._undo.clear()

    def table(self, total: float) -> str:
        rows = sorted(self.seconds.items(), key=lambda kv: -kv[1])
        rest = total - sum(self.seconds.values())
        lines = [f"      {label:32s} {sec:9.3f} CPU s {100 * sec / total:6.1f} %"
                 for label, sec in rows + [("rest (load-path bookkeeping)", rest)]]
        return "\n".join(lines)


def breakdown(size: int, fast: bool = False) -> str:
    """The full path (or with ``fast`` the fast path, pontoon.path.mat_fast) of the ``size``
    mat (as ``run``), and the statics of its end state (as pontoon.solver.solve_mat reports
    it), with the CPU seconds of each part (Breakdown)."""
    from pontoon.path.mat_fast import KeptRigidMat, mat_fast_load_path
    from pontoon.formulations import mat_statics
    from pontoon.path.loadpath import _ufuncs
    _ufuncs(True)                        # load the compiled rules before timing
    mat = case(size)
    with Breakdown() as parts:
        c0 = time.process_time()
        model = KeptRigidMat(mat) if fast else RigidMat(mat)
        path = (mat_fast_load_path if fast else load_path)(model, keep_steps=False)
        final = path.final
        mode, comp = model.slots.modes(final.states)
        mat_statics.connector_forces(model, final.vector[:3 * model.n], mode, comp, final.load_factor)
        cpu = time.process_time() - c0
    head = (f"{size:>4} x {size:<4} {'fast' if fast else 'full'} events {len(path.events):>6}  solves {path.solves:>6}  "
            f"CPU {cpu:9.2f} s  {cpu / max(len(path.events), 1):8.4f} CPU s/event")
    return head + "\n" + parts.table(cpu)


SERIES_HEAD = (f"{'mat':>9s} {'modules':>7s} {'events':>6s} {'full s':>8s} {'fast s':>8s} "
               f"{'full s/ev':>9s} {'fast s/ev':>9s} {'ratio':>6s} {'same':>4s} "
               f"{'factor':>6s} {'border':>6s} {'drift':>5s} {'loops':>5s}")


def series_row(size: int, run_full: bool, clock=time.process_time) -> tuple[str, float]:
    """One row of the fast / full series (see the module docstring) and the full path's
    seconds (0 if not run) by ``clock`` (CPU seconds by default)."""
    from pontoon.path.mat_fast import KeptRigidMat, mat_fast_load_path
    mat = case(size)
    c0 = clock()
    fast = mat_fast_load_path(KeptRigidMat(mat), keep_steps=False)
    t_fast = clock() - c0
    ev = max(len(fast.events), 1)
    t_full, cells = 0.0, f"{'-':>8s}"
    if run_full:
        c0 = clock()
        full = load_path(RigidMat(mat), keep_steps=False)
        t_full = clock() - c0
        cells = f"{t_full:8.2f}"
    st = fast.stats
    row = (f"{f'{size} x {size}':>9s} {mat.n:7d} {len(fast.events):6d} {cells} {t_fast:8.2f} "
           + (f"{t_full / ev:9.4f} " if run_full else f"{'-':>9s} ")
           + f"{t_fast / ev:9.4f} "
           + (f"{t_full / t_fast:6.2f} {'yes' if same_events(full, fast) else 'NO':>4s} "
              if run_full else f"{'-':>6s} {'-':>4s} ")
           + f"{st['factorizations']:6d} {st['bordered']:6d} {st['drift']:5d} {st['loops']:5d}")
    return row, t_full


def series(sizes, full_limit: float, clock=time.process_time) -> None:
    """The fast path beside the full one, sizes in order (see the module docstring)."""
    from pontoon.path.loadpath import _ufuncs
    _ufuncs(True)
    print(SERIES_HEAD, flush=True)
    run_full = True
    for size in sizes:
        row, t_full = series_row(size, run_full, clock)
        print(row, flush=True)
        run_full = run_full and t_full < full_limit


def reach(size: int, every: int = 1, eps: float = 2.2e-16) -> str:
    """How far an event's correction of the increment reaches (issue 11's windows): on the full
    path of the ``size`` mat, for every ``every``-th event the displacement rates before and
    after it (RigidMat.increment_for at the two states, the path's own increments) and the
    smallest window, in rings of modules around the event's slots (Chebyshev distance on the
    grid), outside which their difference is below ``eps`` times the larger rate of its kind
    (heave, pitch, roll): the window that a local update exact to round-off would need.
    Returns the mean and smallest window as a share of the mat's modules, and the decay of
    the correction by ring for the median event."""
    mat = case(size)
    model = RigidMat(mat)
    path = load_path(model, keep_steps=True)
    e = mat.edges
    shares, profiles = [], []
    for k in range(1, len(path.steps) - 1, every):
        before, after = path.steps[k - 1], path.steps[k]
        slots = np.flatnonzero(before.states != after.states)
        if slots.size == 0:
            continue
        u0 = model.increment_for(before.states, before.phi, before.mu).vector[:3 * mat.n]
        u1 = model.increment_for(after.states, after.phi, after.mu).vector[:3 * mat.n]
        scale = np.maximum(np.abs(u0).reshape(-1, 3).max(axis=0), np.abs(u1).reshape(-1, 3).max(axis=0))
        d = (np.abs(u1 - u0).reshape(-1, 3) / np.maximum(scale, 1e-300)).max(axis=1)
        ends = np.concatenate([e.a[slots // 2], e.b[slots // 2]])
        ring = np.min(np.maximum(np.abs(mat.row[:, None] - mat.row[ends]),
                                 np.abs(mat.column[:, None] - mat.column[ends])), axis=1)
        beyond = np.array([d[ring > r].max(initial=0.0) for r in range(int(ring.max()) + 1)])
        r_star = int(np.argmax(beyond <= eps))
        shares.append(float((ring <= r_star).mean()))
        profiles.append([d[ring == r].max(initial=0.0) for r in range(0, int(ring.max()) + 1)])
    shares = np.array(shares)
    mid = profiles[int(np.argsort(shares)[len(shares) // 2])]
    decay = " ".join(f"{r}:{v:.0e}" for r, v in enumerate(mid) if r % 4 == 0)
    return (f"{size:>4} x {size:<4} events {len(path.events):>5}  sampled {len(shares):>4}  "
            f"window for round-off: mean {100 * shares.mean():5.1f} % of the modules, "
            f"smallest {100 * shares.min():5.1f} %, whole mat in {100 * (shares >= 1).mean():5.1f} % "
            f"of the events\n      median event's correction by ring (relative): {decay}")


def baseline(model: RigidMat, final, repeat: int = 3) -> str:
    """One solve at the end state's slot modes by the path's solve (increment_for) and by the
    solve the path used before (RigidMat.solve: the minimum-norm multipliers of the whole mat
    from a factorization of G^T G at every solve), in this process, CPU seconds (best of
    ``repeat``)."""
    mode, comp = model.slots.modes(final.states)

    def best(f) -> float:
        times = []
        for _ in range(repeat):
            model._rates = None                     # no cached factorization
            c = time.process_time()
            f()
            times.append(time.process_time() - c)
        return min(times)
    new = best(lambda: RigidMat.increment_for(model, final.states, final.phi, final.mu))
    old = best(lambda: RigidMat.solve(model, mode, comp))
    return (f"      one solve at the end state ({int((final.states != 0).sum())} locked slots): "
            f"path {new:.3f} CPU s, former (minimum-norm per solve) {old:.3f} CPU s, "
            f"ratio {old / max(new, 1e-12):.1f}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--sizes", type=int, nargs="+", default=[5, 10, 20, 40, 100])
    parser.add_argument("--max-seconds", type=float, default=1800.0,
                        help="stop a size's path after this many seconds (default 1800)")
    parser.add_argument("--every", type=int, default=0,
                        help="print a progress line every N events (default: none)")
    parser.add_argument("--compare", action="store_true",
                        help="also time one solve at the end state against the former solve")
    parser.add_argument("--breakdown", action="store_true",
                        help="split each size's CPU seconds into the parts of the path")
    parser.add_argument("--series", action="store_true",
                        help="the fast path beside the full one (see above)")
    parser.add_argument("--reach", action="store_true",
                        help="how far each event's correction reaches (the window it needs)")
    parser.add_argument("--full-limit", type=float, default=60.0,
                        help="--series: run the full path while its previous size took under "
                             "this many CPU seconds (default 60)")
    args = parser.parse_args()
    print(__doc__.split("\n")[0])
    if args.series:
        series(args.sizes, args.full_limit)
        return
    if args.reach:
        for size in args.sizes:
            print(reach(size), flush=True)
        return
    for size in args.sizes:
        if args.breakdown:
            print(breakdown(size), flush=True)
            print(breakdown(size, fast=True), flush=True)
            continue
        print(run(size, args.max_seconds, args.every, args.compare), flush=True)


if __name__ == "__main__":
    main()
