"""The thesis's two worked examples as clean-solver structures (section 4.1.10), and their event
sequences grouped by load factor (``event_steps``).

* ``appendix_h()``: section 4.1.10.2 / Appendix H, the full-scale example as PONTOON ran it
  (symmetric half, 9 joints, E = 2.1e10 kgf/m^2, I = 3.2 m^4, K = 12000 kgf/m per m, lock angles
  +-0.01, L = 12 m, 12000 kgf/m on the centre unit), in kgf units (Water(1000, 1)).
* ``section_4_1_10_1(EI, load)``: nine Table 2 pontoons (L 0.6, b 0.28, D 0.2, d 0.03 m,
  5.04 kg, lock angle 0.011765 rad) in kgf units, 15 kg on pontoon 5, either at its centre
  (``load='centre'``, as the text says) or spread over it (``'uniform'``, 25 kg/m: PONTOON takes
  no load at a module centre).  The thesis prints no EI; ``17000`` kgf m^2 is the value with which
  ``legacy/cases/section_4_1_10_1`` reproduces 5 of the 6 printed load factors with PONTOON.
"""
from __future__ import annotations

import numpy as np

from pontoon.model import Connection, Loads, Module, Structure, Water

EI_SECTION_4_1_10_1 = 17000.0


def appendix_h() -> Structure:
    u = np.zeros(8)
    u[7] = 12000.0
    module = Module(12.0, 12.0, 2.0, 0.5, EI=2.1e10 * 3.2)
    return Structure.uniform(module, 8, Connection.hinged_rigid(0.01), Loads(8, uniform=u),
                             Water(1000.0, 1.0), symmetric_half=True)


def section_4_1_10_1(EI: float = EI_SECTION_4_1_10_1, load: str = "centre",
                     gap: float = 0.0) -> Structure:
    cf, u = np.zeros(9), np.zeros(9)
    if load == "centre":
        cf[4] = 15.0
    elif load == "uniform":
        u[4] = 15.0 / 0.6
    else:
        raise ValueError(f"load = {load!r}: must be 'centre' or 'uniform'")
    return Structure.uniform(Module(0.6, 0.28, 0.2, 0.03, 5.04, EI=EI), 9,
                             Connection.hinged_rigid(0.011765), Loads(9, centre_forces=cf, uniform=u),
                             Water(1000.0, 1.0), gap)


def event_steps(result) -> list[tuple[float, list[tuple[int, str]]]]:
    """Events grouped by load factor (ties together): [(R, [(joint 1-based, change), ...])]."""
    out: list[tuple[float, list[tuple[int, str]]]] = []
    for e in result.events:
        if out and abs(e.load_factor - out[-1][0]) <= 1e-9 * max(1.0, e.load_factor):
            out[-1][1].append((e.joint + 1, e.change))
        else:
            out.append((float(e.load_factor), [(e.joint + 1, e.change)]))
    return out
