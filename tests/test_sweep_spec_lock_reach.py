"""The sweep spec's lock-reach rule (docs/sweep.md, [locks]): a tolerance is refused when a draw
could make a lock angle <= 0, the reach being tolerance x truncate (normal) or tolerance
(uniform), times the nominal angle when ``relative``; each side's own nominal is checked.

Non-degenerate data on purpose: the tests of test_sweep_spec.py use one nominal for both sides
(table 1: 0.011765) and only refuse absolute tolerances far over the line, so relative reach,
the truncation factor, the boundary low == 0 and the side named were never told apart.
Expected numbers are hand computations from the nominal angles written here."""
from __future__ import annotations

from pathlib import Path

import pytest

from pontoon.errors import ValidationError
from pontoon.sweep import load_spec

ROOT = Path(__file__).resolve().parents[1]
TABLE1 = ROOT / "golden" / "reference" / "cases" / "table1_hinged_rigid.toml"
NOMINAL = 0.011765                     # table 1's lock angle, both sides


def spec_text(case: Path, locks: str) -> str:
    return (f'[base]\ncase = "{case}"\n[load]\nkind = "centre_force"\npositions = [1, 5]\n'
            f"magnitudes = [147.15]\n[locks]\n{locks}\n")


def load(tmp_path: Path, locks: str, case: Path = TABLE1):
    p = tmp_path / "spec.toml"
    p.write_text(spec_text(case, locks))
    return load_spec(p)


def refusal(tmp_path: Path, locks: str, case: Path = TABLE1) -> str:
    with pytest.raises(ValidationError) as info:
        load(tmp_path, locks, case)
    return str(info.value)


def test_a_relative_tolerance_reaches_a_fraction_of_the_nominal_angle(tmp_path):
    # relative 0.3, normal truncated at 3 sd: reach 0.9 x nominal, low = 0.1 x 0.011765 > 0
    spec = load(tmp_path, "tolerance = 0.3\nrelative = true")
    assert spec.locks.relative is True and spec.locks.tolerance == 0.3
    # relative 0.34: reach 1.02 x nominal, low = -0.02 x 0.011765 = -0.0002353
    err = refusal(tmp_path, "tolerance = 0.34\nrelative = true")
    assert err == ("locks.tolerance = 0.34: could draw a lock_positive angle of -0.0002353 <= 0 "
                   "at joint 2 (nominal 0.011765, normal truncated at 3 sd): a lock angle must "
                   "stay positive")


def test_the_normal_reach_is_the_tolerance_times_the_truncation(tmp_path):
    # 0.005 x 2 = 0.010 < 0.011765: accepted; 0.005 x 2.5 = 0.0125: low = -0.000735
    assert load(tmp_path, "tolerance = 0.005\ntruncate = 2").locks.truncate == 2
    err = refusal(tmp_path, "tolerance = 0.005\ntruncate = 2.5")
    assert "lock_positive angle of -0.000735 <= 0 at joint 2 (nominal 0.011765, normal " \
           "truncated at 2.5 sd)" in err


def test_a_uniform_reach_is_the_tolerance_and_a_low_of_exactly_zero_is_refused(tmp_path):
    # uniform 0.011 < 0.011765: accepted (truncate does not apply: it would be 3 x 0.011)
    assert load(tmp_path, 'distribution = "uniform"\ntolerance = 0.011').locks.distribution \
        == "uniform"
    # uniform tolerance == nominal: low = 0 exactly, which is not > 0
    err = refusal(tmp_path, f'distribution = "uniform"\ntolerance = {NOMINAL}')
    assert err == (f"locks.tolerance = {NOMINAL}: could draw a lock_positive angle of 0 <= 0 at "
                   "joint 2 (nominal 0.011765, uniform): a lock angle must stay positive")


def test_each_side_is_checked_against_its_own_nominal(tmp_path):
    # lock_positive 0.02, lock_negative 0.005; absolute normal 0.002 x 3 = 0.006:
    # positive side 0.014 > 0, negative side 0.005 - 0.006 = -0.001 <= 0
    case = tmp_path / "uneven.toml"
    case.write_text(TABLE1.read_text().replace("lock_positive = 0.011765", "lock_positive = 0.02")
                    .replace("lock_negative = 0.011765", "lock_negative = 0.005"))
    err = refusal(tmp_path, "tolerance = 0.002", case)
    assert "could draw a lock_negative angle of -0.001 <= 0 at joint 2 (nominal 0.005," in err
    # the other way round the positive side is named, with its own nominal
    case.write_text(TABLE1.read_text().replace("lock_positive = 0.011765", "lock_positive = 0.005")
                    .replace("lock_negative = 0.011765", "lock_negative = 0.02"))
    err = refusal(tmp_path, "tolerance = 0.002", case)
    assert "could draw a lock_positive angle of -0.001 <= 0 at joint 2 (nominal 0.005," in err
    # and 0.0015 x 3 = 0.0045 < 0.005 passes on both sides
    assert load(tmp_path, "tolerance = 0.0015", case).locks.tolerance == 0.0015
