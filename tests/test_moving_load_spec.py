"""Section 4.1.10.2's moving load: the clean solver's sweep (``moving_load.clean_sweep_spec``,
typed in the section) is the structure the legacy port is given (Appendix H's PONT.DAT made
whole, ``whole_structure_pont_dat``), read by ``pontoon.io.pont_dat``: the same members, EI,
foundation modulus, lock angles and load per metre, so the section compares like with like.
Seed 8117's survivor moving_load.py:59 (I = 3.2 typed as 4.8: EI 1.5 times too stiff) fails it."""
from __future__ import annotations

import numpy as np
import pytest

from pontoon.io.pont_dat import read_pont_dat
from pontoon.reproduction.sections import moving_load as ml


def test_the_clean_sweep_is_the_structure_the_port_is_given():
    spec = ml.clean_sweep_spec()
    base = spec.base
    template = ml.CASE.read_text(encoding="latin-1")
    for unit in (1, 8, 15):
        dat = read_pont_dat(ml.whole_structure_pont_dat(unit, template))
        assert base.n == dat.n == ml.UNITS
        for a, b in zip(base.modules, dat.modules):
            assert a.EI == pytest.approx(b.EI, rel=1e-12)
            assert a.length == b.length
            # PONT.DAT's K is rho g b with rho g = 1 (read_pont_dat); the sweep's Water is kgf
            w_a, w_b = base.water.density * base.water.g, dat.water.density * dat.water.g
            assert a.breadth * w_a == pytest.approx(b.breadth * w_b, rel=1e-12)
        for a, b in zip(base.connections, dat.connections):
            assert (a.kind, a.lock_positive, a.lock_negative) == (b.kind, b.lock_positive,
                                                                   b.lock_negative)
        # the port's case loads one unit with 12000 per metre; the sweep's magnitude is that
        assert np.count_nonzero(dat.loads.uniform) == 1
        assert dat.loads.uniform[unit - 1] == spec.load.magnitudes[0] == 12000.0
