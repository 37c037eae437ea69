"""The section 4.1.10.1 case reconstructed for PONTOON: what the legacy port matches of the thesis.

The case (legacy/cases/section_4_1_10_1/PONT.DAT, see its README and docs/section-4.1.10.1.md):
whole structure (type 2), 10 joints, 9 members of 0.6 m, K = 280, locking angle 0.011765 rad,
P(5) = 25 kg/m (15 kg over pontoon 5), EI = 17000 kgf m^2 (not printed in the thesis: fitted by
scripts/fit_4_1_10_1.py). Golden values: the thesis text (golden/section_4_1_10_1.py). Measured:
5 of the 6 printed load factors (steps 1, 2, 4, 5, 6; step 3 gives 0.1511 for 0.1512), every
step's set of joint events, in 10 port cycles (each mirror pair of the thesis in one or two
consecutive cycles), in both the x87 and the IEEE number model. The tests pin that count, so
a change of the port (or of the case) that moves it is seen.
"""
from __future__ import annotations

import re
import sys
from decimal import ROUND_HALF_UP, Decimal
from pathlib import Path

import pytest

from golden import section_4_1_10_1 as golden
from legacy import pontoon as port

ROOT = Path(__file__).resolve().parents[1]
CASE = ROOT / "legacy" / "cases" / "section_4_1_10_1"
sys.path.insert(0, str(ROOT / "scripts"))
import fit_4_1_10_1 as fit  # noqa: E402

#: measured (scripts/fit_4_1_10_1.py --ei 17000 --encoding whole-dist, x87 and ieee)
MATCHED_STEPS = (1, 2, 4, 5, 6)
#: port cycles that make up each thesis step (a mirror pair split over two cycles from step 3)
GROUPS = ((1,), (2,), (3, 4), (5, 6), (7, 8), (9, 10))


def _dat() -> str:
    return (CASE / "PONT.DAT").read_bytes().decode("latin-1")


def _cumulative_r(pont_out: str) -> list[Decimal]:
    return [Decimal(m.group(1).replace("D", "E"))
            for m in re.finditer(r"R\(\s*\d+\s*\)=\s*(\S+)", pont_out)]


def _q4(x: Decimal) -> Decimal:
    return x.quantize(Decimal("0.0001"), rounding=ROUND_HALF_UP)


def test_committed_pont_dat_is_the_documented_reconstruction():
    assert _dat() == fit.case_pont_dat(fit.BEST["ei"], fit.BEST["encoding"])
    assert fit.BEST == {"encoding": "whole-dist", "ei": 17000.0}


@pytest.mark.parametrize("arithmetic", ["x87", "ieee"])
def test_section_4_1_10_1_case_matches_five_of_six_printed_load_factors(arithmetic):
    out, _ = port.run(_dat(), masks="appendix-h", arithmetic=arithmetic)
    r = _cumulative_r(out)
    assert len(r) == 10
    printed = golden.r_values()
    # each thesis step ends at the last cycle of its group
    ends = [r[g[-1] - 1] for g in GROUPS]
    matched = tuple(k for k, (got, want) in enumerate(zip(ends, printed), 1)
                    if _q4(got) == _q4(want))
    assert matched == MATCHED_STEPS
    # the miss is a near miss: step 3 (the unlock of joints 4 and 7) gives 0.1511 for 0.1512
    assert _q4(ends[2]) == Decimal("0.1511")
    assert golden.STEPS[2].r == Decimal("0.1512")


@pytest.mark.parametrize("arithmetic", ["x87", "ieee"])
def test_section_4_1_10_1_case_event_sets_match_every_step(arithmetic):
    cycles = fit.port_events(_dat(), arithmetic=arithmetic)
    sc = fit.score(cycles)
    assert sc.groups == GROUPS
    assert sc.event_match == (True,) * 6
    assert sc.r_match == tuple(k in MATCHED_STEPS for k in range(1, 7))
    # the thesis's pairs: (4, 7) lock -, (5, 6) lock +, (4, 7) unlock, (3, 8), (2, 9) lock -,
    # (4, 7) lock +; the port gives 7 before 4, 8 before 3, 9 before 2, 7 before 4 from step 3
    firsts = [sorted(j for j, _, _ in cycles[g[0] - 1].events) for g in GROUPS[2:]]
    assert firsts == [[7], [8], [9], [7]]


def test_whole_structure_first_load_factor_does_not_depend_on_ei():
    # all joints hinged: subroutines 5 and 6 carry no EI (pinned-pinned members are rigid
    # links on the foundation), so R(1) = 0.0775 of the thesis for any EI
    for ei in (1.0, 17000.0, 1e6):
        cycles = fit.port_events(fit.case_pont_dat(ei, "whole-dist"), arithmetic="ieee")
        assert cycles[0].r4() == Decimal("0.0775")
        assert cycles[0].events == frozenset({(4, "lock", "negative"), (7, "lock", "negative")})


def test_half_structure_first_load_factor_misses_the_thesis():
    # type 1 (axis at the centre of pontoon 5, half member 0.3 m): R(1) = 0.0709 at EI = 142.8
    # (in its best-fit range), not 0.0775: line 60 stiffens the half member with subroutine 14
    # at once
    cycles = fit.port_events((CASE / "PONT-half-joint.DAT").read_bytes().decode("latin-1"),
                             arithmetic="ieee")
    assert cycles[0].r4() == Decimal("0.0709")
    assert fit.score(cycles).n_r == 2
