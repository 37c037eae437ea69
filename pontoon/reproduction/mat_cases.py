"""The thesis's mat cases as clean-solver structures: chapter 5's experiments and section 4.1.10.2.

* **Chapter 5** (section 5.2.2, golden/chapter_5_mat.py): 3 rows x 5 columns of Table 4 pontoons
  (0.6 x 0.28 x 0.2 m, draft 0.03 m, 5.04 kg), rows along x. Test series 1: universal joints
  (hinged both ways); test series 2: hinged-rigid both ways, both rotations of every connector
  locking at +-0.011765 rad (Table 4; "the action is in both axes", section 5.1). Loads at the
  centre of pontoon 6, 7, 8 or 3, in kg (SI: force = kg * 9.81 N, water 1000 kg/m^3).
* **Section 4.1.10.2**: 4 rows x 15 columns of Table 3 pontoons (12 m along x, 3 m across,
  height 2 m, draft 0.5 m), rigid across the rows and hinged-rigid along them with Appendix H's
  lock angles +-0.01 (Table 3 prints 0.005: golden/README.md), 12000 kgf per metre over one
  column of four pontoons (1000 kgf/m^2 on each; kgf units, water Water(1000, 1), as
  pontoon.reproduction.examples.appendix_h), beside the 15-unit chain of 12 m x 12 m rigid modules
  with the same joints and load.

Choices the thesis does not print (stated in the report):

* Figure 5.33's numbering: row-major from the first row, pontoon k is (row, column) =
  divmod(k-1, 5) (0-based), the numbering of pontoon.model.mat.Mat.grid; 8 is the centre
  (figure 6.10's "central pontoon" is compared with figures 5.38-39, load on 8),
  legacy/quirks/MAT-METHODS.md choice 14.
* The loads within each printed range: every 2 kg from the first value (2, 4, ..., 18), and for
  the range "1 - 30 kg" 1 then 2, 4, ..., 30: the text prints only the range.
* The gap between neighbours: 0.01 m (legacy/cases/table1's choice; the thesis prints none).
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from golden import chapter_5_mat as g5

if TYPE_CHECKING:
    from pontoon.model import Structure
    from pontoon.model.mat import Mat, MatConnection

ROWS, COLUMNS = 3, 5
GAP = 0.01
G = 9.81
LOCK = 0.011765          # Table 4, rad
LOCK_4x15 = 0.01         # Appendix H's +-0.01 (Table 3: 0.005)
UNITS, UNIT_ROWS = 15, 4
LOAD_PER_METRE = 12000.0  # kgf/m over one 12 m unit (section 4.1.10.2)


@dataclass(frozen=True)
class MatCase:
    """One experiment: ``key``, test ``series``, ``connection`` ('hinged' or 'hinged-rigid'),
    loaded ``pontoon`` (1-based, figure 5.33), ``loads_kg`` tabulated, thesis ``figures``."""

    key: str
    series: int
    connection: str
    pontoon: int
    loads_kg: tuple[float, ...]
    figures: tuple[str, str]


def load_steps(lo: float, hi: float) -> tuple[float, ...]:
    """The loads of a printed range lo - hi kg: every 2 kg from lo; from 1, then 2, 4, ..."""
    if not 0 < lo <= hi:
        raise ValueError(f"load range {lo} - {hi} kg: must be 0 < lo <= hi")
    first = [float(lo)] if lo % 2 else []
    start = lo if lo % 2 == 0 else lo + 1
    return tuple(first + [float(v) for v in np.arange(start, hi + 1e-9, 2.0)])


def experiment_cases(series: int | None = None) -> list[MatCase]:
    """The eight loadings of section 5.2.2 (or one series' four), in the thesis's order."""
    return [MatCase(f"series{c.series}_pontoon{c.pontoon}", c.series, c.connection, c.pontoon,
                    load_steps(float(c.load_min), float(c.load_max)), c.figures)
            for c in g5.cases(series)]


def position(pontoon: int) -> tuple[int, int]:
    """(row, column), 0-based, of ``pontoon`` (1-based) on the 3 x 5 mat (assumed numbering)."""
    if not 1 <= pontoon <= ROWS * COLUMNS:
        raise ValueError(f"pontoon {pontoon}: the mat has pontoons 1..{ROWS * COLUMNS}")
    return divmod(pontoon - 1, COLUMNS)


def connection(kind: str, lock: float = LOCK) -> "MatConnection":
    """The connector of a series: universal joint or hinged-rigid in both axes."""
    from pontoon.model.mat import MatConnection
    from pontoon.model.structure import Kind

    if kind == "hinged":
        return MatConnection(Kind.HINGED)
    if kind == "hinged-rigid":
        return MatConnection(Kind.HINGED_RIGID, lock_positive=lock, lock_negative=lock)
    raise ValueError(f"connection {kind!r}: 'hinged' or 'hinged-rigid'")


def experiment_mat(kind: str, pontoon: int, kg: float) -> "Mat":
    """The 3 x 5 mat of Table 4 pontoons, connectors ``kind``, ``kg`` on ``pontoon``'s centre."""
    from pontoon.model.mat import Mat
    from pontoon.model.mat_loads import MatLoads
    from pontoon.model.structure import Module, Water

    position(pontoon)                 # refuses a pontoon not on the mat before it is indexed
    force = np.zeros(ROWS * COLUMNS)
    force[pontoon - 1] = kg * G
    c = connection(kind)
    return Mat.grid(ROWS, COLUMNS, Module(0.6, 0.28, 0.2, 0.03, 5.04), c, c,
                    loads=MatLoads(ROWS * COLUMNS, force=force), water=Water(1000.0, G), gap=GAP)


def mat_4x15(loaded_unit: int = 8, lock: float = LOCK_4x15,
             rows: tuple[int, ...] = (1, 2, 3, 4)) -> "Mat":
    """Section 4.1.10.2's 4 x 15 mat: rigid across, hinged-rigid along, the load on one column
    (12000 kgf/m over the unit, spread over the pontoons of ``rows``, 1-based; all four by
    default: the thesis does not say where across the unit the two loads stand)."""
    from pontoon.model.mat import Mat, MatConnection
    from pontoon.model.mat_loads import MatLoads
    from pontoon.model.structure import Kind, Module, Water

    if not 1 <= loaded_unit <= UNITS:
        raise ValueError(f"unit {loaded_unit}: the structure has units 1..{UNITS}")
    if not rows or any(r not in range(1, UNIT_ROWS + 1) for r in rows):
        raise ValueError(f"rows {rows}: the structure has rows 1..{UNIT_ROWS}")
    pressure = np.zeros(UNIT_ROWS * UNITS)
    pressure[[(r - 1) * UNITS + loaded_unit - 1 for r in rows]] = LOAD_PER_METRE / (3.0 * len(rows))
    return Mat.grid(UNIT_ROWS, UNITS, Module(12.0, 3.0, 2.0, 0.5, 18000.0),
                    MatConnection(Kind.HINGED_RIGID, lock_positive=lock, lock_negative=lock),
                    MatConnection(Kind.RIGID), loads=MatLoads(UNIT_ROWS * UNITS, pressure=pressure),
                    water=Water(1000.0, 1.0), gap=0.0)


def chain_15(loaded_unit: int = 8, lock: float = LOCK_4x15) -> "Structure":
    """The 15-unit chain of 12 m x 12 m rigid modules with the same joints and load."""
    from pontoon.model import Connection, Loads, Module, Structure, Water

    if not 1 <= loaded_unit <= UNITS:
        raise ValueError(f"unit {loaded_unit}: the structure has units 1..{UNITS}")
    u = np.zeros(UNITS)
    u[loaded_unit - 1] = LOAD_PER_METRE
    return Structure.uniform(Module(12.0, 12.0, 2.0, 0.5, 72000.0), UNITS,
                             Connection.hinged_rigid(lock), Loads(UNITS, uniform=u),
                             Water(1000.0, 1.0))
