"""pontoon/reproduction/examples.py: the two worked examples typed in by hand are the inputs the
legacy program is given (legacy/cases/*/PONT*.DAT read by pontoon.io.pont_dat, whose K is
rho g b with rho g = 1), with the dimensions the module docstring cites (Tables 2 and 3), and
``event_steps`` groups ties as documented."""
from __future__ import annotations

from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest

from pontoon.io.pont_dat import read_pont_dat
from pontoon.reproduction import examples as ex

CASES = Path(__file__).resolve().parents[1] / "legacy" / "cases"
T1PARAM = [float(v) for v in (CASES / "table1" / "T1PARAM").read_text().split()]


def _same_as_pont_dat(st, dat):
    """The clean structure and the PONT.DAT one: members, EI, K = rho g b, joints, loads."""
    assert st.n == dat.n and st.symmetric_half == dat.symmetric_half
    rho_g = st.water.density * st.water.g
    for a, b in zip(st.modules, dat.modules):
        assert a.length == b.length and a.EI == pytest.approx(b.EI, rel=1e-12)
        assert a.breadth * rho_g == pytest.approx(b.breadth * dat.water.density * dat.water.g,
                                                  rel=1e-12)
    assert [(c.kind, c.lock_positive, c.lock_negative) for c in st.connections] == \
        [(c.kind, c.lock_positive, c.lock_negative) for c in dat.connections]


def test_appendix_h_is_appendix_h_s_pont_dat_in_kgf_units():
    st = ex.appendix_h()
    dat = read_pont_dat((CASES / "appendix_h" / "PONT-exact.DAT").read_text(encoding="latin-1"))
    _same_as_pont_dat(st, dat)
    assert st.symmetric_half and st.n == 8
    assert np.array_equal(st.loads.uniform, dat.loads.uniform)       # 12000 on member 8
    assert (st.water.density, st.water.g) == (1000.0, 1.0)           # kgf units
    for m in st.modules:                                             # Table 3: height 2, draft 0.5
        assert (m.length, m.breadth, m.height, m.draft) == (12.0, 12.0, 2.0, 0.5)
        assert m.EI == 2.1e10 * 3.2


@pytest.mark.parametrize("load", ["uniform", "centre"])
def test_section_4_1_10_1_is_the_reconstructed_case_and_table_2(load):
    st = ex.section_4_1_10_1(load=load)
    dat = read_pont_dat((CASES / "section_4_1_10_1" / "PONT.DAT").read_text(encoding="latin-1"))
    _same_as_pont_dat(st, dat)
    L, B, D, T = T1PARAM[:4]
    for m in st.modules:
        assert (m.length, m.breadth, m.height, m.draft) == (L, B, D, T)
        assert m.mass == pytest.approx(1000.0 * L * B * T, rel=1e-12) and m.EI == 17000.0
    assert st.gap == 0.0 and (st.water.density, st.water.g) == (1000.0, 1.0)
    total = np.sum(st.loads.centre_forces) + L * np.sum(st.loads.uniform)
    assert total == pytest.approx(15.0, rel=1e-12)                   # 15 kg on pontoon 5
    if load == "uniform":                                            # 25 kg/m, as the PONT.DAT
        assert np.array_equal(st.loads.uniform, dat.loads.uniform)
        assert not np.any(st.loads.centre_forces)
    else:
        assert np.flatnonzero(st.loads.centre_forces).tolist() == [4]
        assert not np.any(st.loads.uniform)


def test_section_4_1_10_1_defaults_and_options():
    assert ex.EI_SECTION_4_1_10_1 == 17000.0
    default = ex.section_4_1_10_1()
    assert np.flatnonzero(default.loads.centre_forces).tolist() == [4]       # 'centre'
    assert default.modules[0].EI == 17000.0 and default.gap == 0.0
    other = ex.section_4_1_10_1(EI=5000.0, gap=0.01)
    assert {m.EI for m in other.modules} == {5000.0} and other.gap == 0.01


def test_an_unknown_load_is_refused_naming_it_and_the_choices():
    with pytest.raises(ValueError) as e:
        ex.section_4_1_10_1(load="point")
    assert str(e.value) == "load = 'point': must be 'centre' or 'uniform'"


def _events(*pairs):
    return SimpleNamespace(events=[SimpleNamespace(load_factor=r, joint=j, change=c)
                                   for r, j, c in pairs])


def test_event_steps_groups_ties_within_1e_9_and_numbers_joints_from_1():
    steps = ex.event_steps(_events((0.1, 3, "lock +"), (0.1 + 5e-11, 6, "lock +"),
                                   (0.2, 0, "lock -"), (0.2 + 5e-9, 1, "unlock -"),
                                   (2.0, 2, "lock +"), (2.0 + 1.5e-9, 5, "lock +"),
                                   (2.0 + 3e-9, 7, "lock +")))
    assert steps == [(0.1, [(4, "lock +"), (7, "lock +")]), (0.2, [(1, "lock -")]),
                     (0.2 + 5e-9, [(2, "unlock -")]),
                     # above R = 1 the tolerance is relative: 1e-9 * R (2e-9 here), measured
                     # from the group's first event
                     (2.0, [(3, "lock +"), (6, "lock +")]), (2.0 + 3e-9, [(8, "lock +")])]
    assert all(isinstance(r, float) for r, _ in steps)
    assert ex.event_steps(_events()) == []


def test_event_steps_tolerance_is_relative_from_r_1_not_later():
    """At R = 1.2 the tolerance is 1.2e-9: events 1.1e-9 apart are one step, 1.3e-9 apart two
    (an absolute floor above 1, say 1.5e-9, would join them)."""
    tied = ex.event_steps(_events((1.2, 0, "lock +"), (1.2 + 1.1e-9, 8, "lock +")))
    assert tied == [(1.2, [(1, "lock +"), (9, "lock +")])]
    apart = ex.event_steps(_events((1.2, 0, "lock +"), (1.2 + 1.3e-9, 8, "lock +")))
    assert [r for r, _ in apart] == [1.2, 1.2 + 1.3e-9]
    # below R = 1 the floor is 1e-9 itself: 0.9e-9 apart tie, 1.1e-9 apart do not
    assert len(ex.event_steps(_events((0.5, 0, "lock -"), (0.5 + 0.9e-9, 1, "lock -")))) == 1
    assert len(ex.event_steps(_events((0.5, 0, "lock -"), (0.5 + 1.1e-9, 1, "lock -")))) == 2
    # the tolerance is inclusive: exactly 1e-9 apart (from R = 0, where the difference is exact)
    assert len(ex.event_steps(_events((0.0, 0, "lock -"), (1e-9, 1, "lock -")))) == 1
