"""The fast load path's kernels run by the Python interpreter (the same source, not compiled), and
when to run them compiled instead (``compiled_pays``).

pontoon.path.kernels, twisted, fast_state and fast_kernel are numba kernels (``@njit``).  On a
small structure loading them costs more than the whole load path: numba's import and its
on-disk cache take about 1.5 CPU s in a new process (a fresh install compiles for about a
minute), while a 100-joint chain's path interpreted takes a fraction of that
(benchmarks/README.md, the load-path section).  ``module(name)`` executes the named kernel
module's own source file into a separate module object in which ``numba.njit`` is the identity
and the other kernel modules are their interpreted copies, so the same functions run as plain
Python without numba being imported.  The arithmetic is the same IEEE double arithmetic in the
same order (numba compiles without fast-math), so both give bit-identical paths
(tests/test_fast_path.py); integer overflow in the cycling guard's hashes wraps in both (numpy
warns about it, so pontoon.path.fast runs the interpreted kernels under
``np.errstate(over="ignore")``).

Nothing is imported into ``sys.modules`` under the kernels' names: the compiled modules stay
what ``import pontoon.path.fast_kernel`` gives.
"""
from __future__ import annotations

import builtins
import importlib.util
import sys
import types
from pathlib import Path

#: the kernel modules, each interpreted with the interpreted copies of the others
KERNELS = ("pontoon.path.kernels", "pontoon.path.twisted", "pontoon.path.fast_state",
           "pontoon.path.fast_kernel")

_copies: dict[str, types.ModuleType] = {}


def _njit(*args, **options):
    """numba.njit as the identity: ``@njit``, ``@njit(cache=True, ...)`` and ``njit(f)``."""
    if len(args) == 1 and callable(args[0]) and not options:
        return args[0]
    return lambda function: function


_NUMBA = types.ModuleType("numba (interpreted kernels: not imported)")
_NUMBA.njit = _njit


def _import(name, globals=None, locals=None, fromlist=(), level=0):
    """``__import__`` of an interpreted kernel module: numba and the kernel modules replaced."""
    if level == 0 and name == "numba":
        return _NUMBA
    if level == 0 and name in KERNELS and fromlist:
        return module(name)
    return builtins.__import__(name, globals, locals, fromlist, level)


def module(name: str) -> types.ModuleType:
    """The interpreted copy of the kernel module ``name`` (one of KERNELS), made once."""
    if name not in KERNELS:
        raise ValueError(f"{name} is not one of the fast path's kernel modules {KERNELS}")
    if name in _copies:
        return _copies[name]
    origin = importlib.util.find_spec(name).origin
    copy = types.ModuleType(f"{name} (interpreted)")
    copy.__file__ = origin
    copy.__dict__["__builtins__"] = dict(vars(builtins), __import__=_import)
    _copies[name] = copy
    try:
        exec(compile(Path(origin).read_text(encoding="utf-8"), origin, "exec"), copy.__dict__)
    except BaseException:
        del _copies[name]
        raise
    return copy


#: the compiled kernels pay from this many slots (joints) up: below it loading them (numba's
#: import and its on-disk cache: about 1.5 CPU s in a new process) costs more than the whole
#: path interpreted (benchmarks/README.md, the load-path section)
COMPILED_FROM = 200
#: CPU seconds that loading the compiled kernels costs in a new process (measured: 1.45-1.5)
LOAD_COST = 1.5
_interpreted = {"seconds": 0.0}      # CPU seconds this process has spent on interpreted paths


def compiled_pays(model) -> bool:
    """Whether to run ``model``'s path compiled: from COMPILED_FROM slots up, once the compiled
    kernels are loaded in this process (they cost nothing more then), and once this process has
    spent LOAD_COST CPU seconds on interpreted paths (many small solves: a sweep, a
    reproduction; the rule of renting until the rent paid equals the price, so that a process
    never spends more than twice what the better choice in hindsight would have).  Which one
    runs does not change a result: both are the same code, bit for bit."""
    if model.slots.size >= COMPILED_FROM or _interpreted["seconds"] >= LOAD_COST:
        return True
    loaded = sys.modules.get("pontoon.path.fast_kernel")
    return loaded is not None and bool(loaded.run.signatures)


def spent_interpreted(seconds: float) -> None:
    """Count CPU ``seconds`` spent on an interpreted path (compiled_pays' rent)."""
    _interpreted["seconds"] += seconds


def kernels(compiled: bool):
    """(event loop, update rules): pontoon.path.fast_kernel and fast_state compiled by numba,
    or their interpreted copies (numba is then not imported)."""
    if compiled:
        from pontoon.path import fast_kernel, fast_state
        return fast_kernel, fast_state
    return module("pontoon.path.fast_kernel"), module("pontoon.path.fast_state")
