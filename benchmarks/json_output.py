"""Time the JSON writer (pontoon.io.result_json) against the writer it replaced, in one process.

    python benchmarks/json_output.py [--sizes 1000 2000 4000] [--large 100000]

Part 1, the ratio: for chains of each size, the time of ``to_json`` (steps as events) and of
the former writer (kept below as ``former_to_json``: the to_dict of commit 8e089c9, which
called ``labels()`` and ``rotation`` once per joint, so it cost joints^2), on the same Result.
The chain is the Table 1 pontoon with hinged-rigid joints (+-0.011765 rad) and 15 kg on every
20th module, so that joints lock (some events) and every state label is computed.

Part 2, the large structure: ``pontoon solve CASE --json FILE --no-steps`` for ``--large``
modules, run in-process through the command line, the solve and the writing timed apart
(the writing: ``to_json(result, steps='none')``), and the size of the file.

Times are CPU seconds (``time.process_time``), the command's also wall seconds.  Printed as
Markdown tables (benchmarks/README.md records a run).
"""
from __future__ import annotations

import argparse
import json
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from pontoon.io.result_json import to_json  # noqa: E402
from pontoon.model import Connection, Loads, Module, Structure, Water  # noqa: E402
from pontoon.solver import solve  # noqa: E402


def chain(n: int) -> Structure:
    cf = np.zeros(n)
    cf[n // 2 % 20::20] = 15 * 9.81
    return Structure.uniform(Module(0.6, 0.28, 0.2, 0.03, 5.04), n,
                             Connection.hinged_rigid(0.011765), Loads(n, centre_forces=cf),
                             Water(1000.0, 9.81))


def former_to_json(result) -> str:
    """The writer before issue 12 finding 7 (pontoon/io/result_json.py at 8e089c9), verbatim
    but for the old state labels, which the new State.labels() stands in for."""
    f = result.final
    joints = [{"index": j + 1, "displacement": float(f.displacement[j]),
               "rotation": float(f.rotation[j]), "slope_left": float(f.slope[j, 0]),
               "slope_right": float(f.slope[j, 1]),
               "relative_rotation": float(f.relative_rotation[j]),
               "moment": float(f.moment[j]), "state": f.labels()[j]}
              for j in range(len(f.displacement))]
    members = []
    for m in range(len(f.end_shear)):
        row = {"index": m + 1, "joints": [m + 1, m + 2],
               "end_shears": [float(v) for v in f.end_shear[m]],
               "end_moments": [float(v) for v in f.end_moment[m]]}
        if result.heave is not None:
            row["heave"], row["pitch"] = float(result.heave[m]), float(result.pitch[m])
        members.append(row)
    events = [{"load_factor": float(e.load_factor), "joint": e.joint + 1, "change": e.change}
              for e in result.events]
    steps = [{"load_factor": float(s.load_factor), "states": s.labels(),
              "displacement": [float(v) for v in s.displacement]} for s in result.steps]
    return json.dumps({"formulation": result.formulation, "coefficients": result.coefficients,
                       "joints": joints, "members": members, "events": events, "steps": steps,
                       "notes": result.notes}, indent=1)


def _time(fn, repeat: int = 1) -> float:
    """The least CPU time (process_time) of ``repeat`` calls: on a shared machine the wall clock
    also counts the other processes' turns."""
    best = np.inf
    for _ in range(repeat):
        t = time.process_time()
        fn()
        best = min(best, time.process_time() - t)
    return best


def ratio(sizes: list[int]) -> None:
    print("| modules | events | steps | former writer CPU s | to_json CPU s | former / new |")
    print("|---:|---:|---:|---:|---:|---:|")
    for n in sizes:
        result = solve(chain(n), "rigid-modules")
        old = _time(lambda: former_to_json(result))
        new = _time(lambda: to_json(result, steps="events"), repeat=3)
        print(f"| {n} | {len(result.events)} | {len(result.steps)} | {old:.3f} | {new:.4f} | "
              f"{old / new:.0f} |", flush=True)


def large(n: int) -> None:
    from pontoon.cli import main
    case = (f"[water]\ndensity = 1000.0\ng = 9.81\n[module]\nlength = 0.6\nbreadth = 0.28\n"
            f"height = 0.2\ndraft = 0.03\n[structure]\nmodules = {n}\n[connection]\n"
            f'kind = "hinged-rigid"\nlock_positive = 0.011765\nlock_negative = 0.011765\n'
            f"[loads]\ncentre_forces = {{ {n // 2} = 147.15 }}\n")
    with tempfile.TemporaryDirectory() as tmp:
        path, out = Path(tmp) / "large.toml", Path(tmp) / "large.json"
        path.write_text(case)
        t, cpu = time.perf_counter(), time.process_time()
        rc = main(["solve", str(path), "--json", str(out), "--no-steps", "--progress", "never"])
        total, total_cpu = time.perf_counter() - t, time.process_time() - cpu
        size = out.stat().st_size
        from pontoon.io.inputs import load_case
        structure, _ = load_case(path)
        t = time.process_time()
        result = solve(structure, "rigid-modules")
        solve_s = time.process_time() - t
        write_s = _time(lambda: to_json(result, steps="none"))
    print(f"\n| modules | command wall s | command CPU s | solve CPU s | to_json (no steps) CPU s "
          "| file MB | exit |")
    print("|---:|---:|---:|---:|---:|---:|---:|")
    print(f"| {n} | {total:.1f} | {total_cpu:.1f} | {solve_s:.2f} | {write_s:.2f} | "
          f"{size / 1e6:.1f} | {rc} |")


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sizes", type=int, nargs="+", default=[1000, 2000, 4000])
    ap.add_argument("--large", type=int, default=100_000)
    args = ap.parse_args(argv)
    ratio(args.sizes)
    large(args.large)


if __name__ == "__main__":
    main()
