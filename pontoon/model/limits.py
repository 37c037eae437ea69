"""The largest structure pontoon accepts, and why: the one place where the limit is set.

Every entry point that is given a number of modules checks it here before it allocates anything
(``Loads``, ``Structure``, ``Structure.uniform``, the TOML case file, PONT.DAT's N, the Fortran
programs' NP), so that a count of 2**31 or 1e308 is refused up front with the memory it would
need instead of ending in a MemoryError or an OverflowError after minutes.

Why 10**6 modules: a solve holds, per module, its Module and Hydrostatics objects, the banded
system and the result arrays.  Measured with tracemalloc (peak of ``solve`` on a rigid-jointed
chain of 20 000 modules, ``python benchmarks/memory_per_module.py``): about 1.0 kB per module
for rigid modules and 3.3 kB for beams; :data:`BYTES_PER_MODULE` takes 4 kB, so 10**6 modules
need about 4 GB, which a workstation has.  A hinged-rigid load path also keeps the state after
each event (about :data:`BYTES_PER_JOINT_STEP` per joint per event, events being typically one
or two per joint) unless the steps are left out.

Why every real input (a length, a load, a stiffness, a lock angle, the gap, the water) is 0 or
between :data:`SMALLEST` = 1e-30 and :data:`LARGEST` = 1e30 in magnitude: the solver works in
double precision (largest 1.8e308, smallest normal 2.2e-308), and the largest products it forms
have about eight input factors (the pitch stiffness rho g b L^3 GM_L/L, times a load, over a
stiffness ...); with each factor within 1e+-30 every such product stays within 1e+-240, so no
overflow, underflow or 0/0 can arise from the magnitudes alone.  Physical inputs in any unit
system lie far inside this range (EI of a large pontoon in N mm^2 is about 1e18).  Before this
rule, loads of 1e308 were reported as "system is singular" and a gap of 1e300 or a rotational
stiffness of 1e-300 gave numpy RuntimeWarnings (issue 12, finding 5).
"""
from __future__ import annotations

import math
import numbers

import numpy as np

from pontoon.errors import LARGEST, SMALLEST, ValidationError

__all__ = ["MAX_MODULES", "SMALLEST", "LARGEST", "check_modules", "memory_needed"]

#: the largest number of modules any entry point accepts
MAX_MODULES = 10**6
#: memory of one solve per module (measured peak 3.3 kB for beams, rounded up)
BYTES_PER_MODULE = 4096
#: memory of one kept load-path step per joint: displacement, two slopes, relative rotation,
#: moment, state, two end shears, two end moments, the accumulated rotation (11 float64)
BYTES_PER_JOINT_STEP = 88


def memory_needed(modules: float) -> float:
    """Bytes one solve of ``modules`` modules needs (without the kept load-path steps); inf for
    a count beyond floating point (an int over 1.8e308, which float() refuses)."""
    try:
        return float(modules) * BYTES_PER_MODULE
    except OverflowError:
        return math.inf


def _gib(nbytes: float) -> str:
    if not math.isfinite(nbytes) or nbytes > 1e300:
        return "more memory than any computer has"
    if nbytes >= 2**40:
        return f"about {nbytes / 2**40:.3g} TiB of memory"
    return f"about {nbytes / 2**30:.3g} GiB of memory"


def check_modules(field: str, count, what: str = "modules") -> int:
    """``count`` as an int; ValidationError unless it is a whole number 1..MAX_MODULES (a
    boolean, a string, NaN, infinity and a fraction are not counts).  ``what`` names the unit
    counted in the message (PONT.DAT counts joints, one more than modules)."""
    rule = f"must be a positive whole number of {what}"
    if isinstance(count, (bool, np.bool_)) or not isinstance(count, numbers.Real):
        raise ValidationError(field, count, rule)
    if not isinstance(count, numbers.Integral):
        x = float(count)
        if not math.isfinite(x) or x != int(x):
            raise ValidationError(field, count, rule)
    n = int(count)
    if n < 1:
        raise ValidationError(field, count, rule)
    if n > MAX_MODULES + (what == "joints"):
        largest = MAX_MODULES + (what == "joints")
        raise ValidationError(field, count, f"is more than the largest structure pontoon "
                              f"accepts, {largest:,} {what} (pontoon/model/limits.py): it would "
                              f"need {_gib(memory_needed(n))}")
    return n
