"""Measure the quirks of RIGID1/RIGID2 listed in legacy/quirks/RIGID1.md on the Table 1 case.

    python legacy/quirks/measure_rigid12.py

Runs the port legacy/rigid1.py, which tests/test_ports_de.py shows to write the same fort.1 as
the compiled original, byte for byte (and RIGID2 is the same program).  The float64 variant is
the same statements with every REAL in float64 and the values printed as REAL(4)
(tests/test_ports_de.py: _float64_rigid1).  Takes about a minute.
"""
from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tests"))

import test_ports_de as t  # noqa: E402

from legacy import rigid1  # noqa: E402
from legacy.fortran import NonTermination  # noqa: E402


def run(par_d1: str | None, np_: int, v: dict[int, str], body=rigid1.program):
    par = t.param_text(t.T1 if par_d1 is None else t.T1[:4] + [par_d1] + t.T1[5:])
    load = ["0."] * (2 * np_)
    for i, x in v.items():
        load[i - 1] = x
    locks: list = []
    try:
        text = rigid1.run(f"P\n{np_}\nV\n", {"P": par, "V": t.param_text(load)}, body=body, locks=locks)
    except NonTermination as err:
        return None, locks, str(err)
    return text, locks, None


def block(text: str, head: str) -> list[float]:
    part = text.split(f" *****{head}*****\n")[1].split(" *****")[0]
    return [float(x) for x in part.split()]


def main() -> None:
    ns = t._float64_rigid1()

    def body64(prog, locks=None):
        with np.errstate(all="ignore"):
            ns["_program"](t._PrintAsReal4(prog), "RIGID1", locks)

    down, _, _ = run(None, 9, {9: "15."})
    up, up_locks, _ = run(None, 9, {9: "-15."})
    ep = block(down, "EP,AA,BB")[0]
    dte = block(down, "DTE(I)")
    print(f"QUIRK 1  Table 1, 15 kg down: no lock; DTE(4), DTE(5) = {dte[3]:.5e}, {dte[4]:.5e} "
          f"= {abs(dte[3]) / ep:.2f} EP; DIS(5) = {block(down, 'DIS(I),TE(I)')[8]:.5e}")
    print(f"         15 kg up: DIS(5) = {block(up, 'DIS(I),TE(I)')[8]:.5e}; final DTE = "
          f"{block(up, 'DTE(I)')}; lock cycles (load, joints): {up_locks}")
    moved, _, _ = run(None, 9, {7: "15."})
    zero, _, _ = run(None, 9, {})
    print(f"QUIRK 3  15 kg at pontoon 4 (V(7)) instead of 5: fort.1 identical to no load at all: {moved == zero}")
    five, locks5, err5 = run(None, 5, {9: "15."})
    print(f"QUIRK 4  NP = 5, 15 kg down (C2 = EP/DTE(5), DTE(5) never set): {err5}; "
          f"last lock cycles {locks5[-3:]}")
    half, _, _ = run(None, 9, {9: "0.5"})
    last = half.split(" *****EP,AA,BB*****")[0].splitlines()[-1]
    print(f"QUIRK 9  V(9) = 0.5: the last load step written is F3(9) = {last.strip()} (the final state is at load 1)")
    for name, text in (("down", down), ("up", up)):
        text64, _, _ = run(None, 9, {9: "15." if name == "down" else "-15."}, body=body64)
        a, b = text.splitlines(), text64.splitlines()
        print(f"QUIRK 14 Table 1 {name}: float64 changes {sum(x != y for x, y in zip(a, b))} of "
              f"{len(a)} lines of fort.1; lock lists equal: {t._lock_lists(text) == t._lock_lists(text64)}")
    sweep = [f"{0.0061 + k * 0.0000005:.7f}" for k in range(400)]
    nt32 = nt64 = differ = 0
    for d1 in sweep:
        a, _, ea = run(d1, 9, {9: "-15."})
        b, _, eb = run(d1, 9, {9: "-15."}, body=body64)
        nt32 += ea is not None
        nt64 += eb is not None
        if ea is None and eb is None:
            differ += t._lock_lists(a) != t._lock_lists(b)
    both = len(sweep)
    print(f"QUIRK 13 D1 = 0.0061000 ... 0.0062995 (step 0.0000005, {both} values), 15 kg up: "
          f"{nt32} never terminate in float32 ({nt64} would in float64)")
    print(f"QUIRK 14 of the same sweep, runs that end in both precisions and lock other joint lists "
          f"in float64: {differ}")


if __name__ == "__main__":
    main()
