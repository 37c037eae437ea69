"""Random valid soft-beam chains like issue 12's finding 6, and which of them the load path
cannot follow (CyclingError), on both load paths.

    nice -n 10 python scripts/cycling_cases.py --seed 1 --count 400 [--seed 2 ...] \
        [--record tests/recordings/cycling_beam_cases.json]

Each chain is the issue's case with the rest drawn at random: 3 beam modules of length 12 and
EI 125.2 with a breadth each (the "uneven foundation": K = rho g b per module), hinged-rigid
joints locking at +-0.001, a random water (density, g), draft and height, and random positive
loads (centre forces, joint forces, uniform loads).  Each is solved with ``path="full"`` and
``path="fast"``; a case that raises CyclingError on either is printed.  ``--record`` writes the
cycling cases (inputs, the seed and draw, the message on each path, the commit) to a JSON file:
tests/test_cycling_rule.py reads it (recorded on main at 0d9e5a8, before the settling rule of
pontoon/path/loadpath.py ``resolve``).
"""
from __future__ import annotations

import argparse
import json
import subprocess
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from pontoon.errors import CyclingError, ValidationError  # noqa: E402
from pontoon.model import Connection, Loads, Module, Structure, Water  # noqa: E402
from pontoon.solver import solve  # noqa: E402


def _g4(x: float) -> float:
    return float(f"{x:.4g}")


def draw(rng: np.random.Generator) -> dict:
    """One chain as plain data (the keys of :func:`structure`)."""
    n = 3
    rho, g = _g4(10 ** rng.uniform(0, 3.3)), _g4(10 ** rng.uniform(0, 1))
    height = _g4(10 ** rng.uniform(-1, 0.7))
    draft = _g4(height * rng.uniform(0.05, 0.95))
    modules = [dict(length=12.0, breadth=_g4(10 ** rng.uniform(-1.3, 1.3)), height=height,
                    draft=draft, EI=125.2) for _ in range(n)]

    def loads(count: int, p: float) -> list[float]:
        return [_g4(10 ** rng.uniform(0, 4)) if rng.random() < p else 0.0 for _ in range(count)]
    return dict(n=n, modules=modules, lock=[0.001, 0.001], centre_forces=loads(n, 0.6),
                joint_forces=loads(n + 1, 0.3), uniform=loads(n, 0.3), water=[rho, g])


def structure(case: dict) -> Structure:
    """The Structure of a drawn ``case``."""
    n = case["n"]
    return Structure([Module(**m) for m in case["modules"]],
                     [Connection.hinged_rigid(*case["lock"])] * (n - 1),
                     Loads(n, centre_forces=case["centre_forces"],
                           joint_forces=case["joint_forces"], uniform=case["uniform"]),
                     Water(*case["water"]))


def outcome(case: dict, path: str) -> str:
    """'ok: N events' or the CyclingError's message."""
    try:
        result = solve(structure(case), "beams", keep_steps=False, path=path)
    except CyclingError as exc:
        return f"CyclingError: {exc}"
    return f"ok: {len(result.events)} events"


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seed", type=int, action="append", required=True)
    ap.add_argument("--count", type=int, default=400)
    ap.add_argument("--record", type=Path)
    args = ap.parse_args(argv)
    commit = subprocess.run(["git", "-C", str(ROOT), "rev-parse", "--short", "HEAD"],
                            capture_output=True, text=True).stdout.strip()
    found, valid = [], 0
    for seed in args.seed:
        rng = np.random.default_rng(seed)
        for k in range(args.count):
            case = draw(rng)
            try:
                structure(case)
            except ValidationError:
                continue
            valid += 1
            result = {path: outcome(case, path) for path in ("full", "fast")}
            if any(r.startswith("CyclingError") for r in result.values()):
                print(seed, k, result, flush=True)
                found.append(dict(seed=seed, draw=k, case=case, outcome=result, commit=commit))
    print(f"{len(found)} of {valid} valid chains cycle (commit {commit})")
    if args.record:
        args.record.write_text(json.dumps({"source": f"scripts/cycling_cases.py --seed "
                                           f"{' --seed '.join(map(str, args.seed))} --count "
                                           f"{args.count}, run on commit {commit}",
                                           "valid": valid, "cases": found}, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
