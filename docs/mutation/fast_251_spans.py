"""Evidence that the seed-1217 mutant pontoon/path/fast.py:251 (``t0 = t1 = 0`` deleted) is
equivalent: the branch ``if t1 < t0`` of Engine._windows runs only for a changed slot whose
matrix and right-hand-side terms touch no unknown (tlo > thi, pontoon.path.fast._spans), and
only hinged-rigid slots change state.  This checks that every hinged-rigid slot touches at least
one unknown, for 60 random chains of every connection kind in both formulations.

    PYTHONPATH=. python docs/mutation/fast_251_spans.py      (about 10 s)
"""
import numpy as np

from pontoon.model import Connection, Loads, Module, Structure
from pontoon.path.fast import _spans, supports
from pontoon.solver import build

rng = np.random.default_rng(0)
checked = 0
for trial in range(60):
    n = int(rng.integers(2, 40))
    conns = []
    for k in rng.choice(["hinged", "rigid", "hinged_rigid", "elastic"], n - 1):
        if k == "hinged":
            conns.append(Connection.hinged())
        elif k == "rigid":
            conns.append(Connection.rigid())
        elif k == "elastic":
            conns.append(Connection.elastic(float(rng.uniform(1e2, 1e5))))
        else:
            conns.append(Connection.hinged_rigid(float(rng.uniform(1e-4, 1e-2)),
                                                 float(rng.uniform(1e-4, 1e-2))))
    s = Structure([Module(3.0, 1.0, 0.4, 0.2, EI=1e4)] * n, conns,
                  Loads(n, centre_forces=list(rng.uniform(-50, 100, n))))
    for formulation in ("rigid-modules", "beams"):
        model = build(s, formulation)
        if not supports(model):
            continue
        terms = model.terms(model.slots.compliance)
        tlo, thi = _spans(terms, model.slots.size)
        hr = np.flatnonzero(model.slots.hinged_rigid)
        assert (tlo[hr] <= thi[hr]).all(), (trial, formulation)
        checked += len(hr)
print(f"hinged-rigid slots checked: {checked}; every one touches an unknown")
