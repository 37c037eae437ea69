"""pontoon.commands.solve.load: which formulation and coefficients a solve gets (the option, else
the case file's [solve], else the input's default: rigid-modules, beams for --pont-dat; the
module docstring), which source a refusal names (--coefficients or solve.coefficients), and
each --fortran-only option refused by its own name elsewhere.

The degenerate data this replaces: the command tests gave either the option or the case
file's key, rarely both against each other, and refused one --fortran-only option."""
from __future__ import annotations

import argparse
from pathlib import Path

import pytest

from pontoon.commands.solve import add_arguments, load
from pontoon.errors import ValidationError

ROOT = Path(__file__).resolve().parents[1]
BEAMS = ROOT / "golden" / "reference" / "cases" / "appendix_h_beams_derived.toml"
TABLE1 = ROOT / "golden" / "reference" / "cases" / "table1_hinged_rigid.toml"


def _args(*argv: str) -> argparse.Namespace:
    p = argparse.ArgumentParser()
    add_arguments(p)
    return p.parse_args(list(argv))


def _case(tmp_path: Path, solve: str) -> str:
    text = TABLE1.read_text().split("[solve]")[0] + "[solve]\n" + solve
    p = tmp_path / "case.toml"
    p.write_text(text)
    return str(p)


def test_the_option_wins_over_the_case_file_which_wins_over_the_default(tmp_path):
    assert "beams" in BEAMS.read_text()
    case = _case(tmp_path, 'formulation = "beams"\ncoefficients = "printed"\n')
    _, f, c = load(_args(case))
    assert (f, c) == ("beams", "printed")
    _, f, c = load(_args(case, "--coefficients", "derived"))
    assert (f, c) == ("beams", "derived")
    _, f, c = load(_args(_case(tmp_path, ""), "--formulation", "beams"))
    assert (f, c) == ("beams", "derived")
    _, f, c = load(_args(_case(tmp_path, "")))
    assert (f, c) == ("rigid-modules", "derived")


def test_a_coefficient_refusal_names_where_the_coefficients_came_from(tmp_path):
    with pytest.raises(ValidationError) as err:
        load(_args(_case(tmp_path, ""), "--coefficients", "derived"))
    assert str(err.value).startswith("--coefficients = 'derived': applies to the beam "
                                     "formulation only")
    with pytest.raises(ValidationError) as err:
        load(_args(_case(tmp_path, 'coefficients = "printed"\n')))
    assert str(err.value).startswith("solve.coefficients = 'printed': applies to the beam")
    # the case's beams overridden by --formulation rigid-modules: its printed is refused too
    with pytest.raises(ValidationError) as err:
        load(_args(_case(tmp_path, 'formulation = "beams"\ncoefficients = "printed"\n'),
                   "--formulation", "rigid-modules"))
    assert str(err.value).startswith("solve.coefficients = 'printed'")
    _, f, c = load(_args(_case(tmp_path, 'coefficients = "derived"\n')))
    assert (f, c) == ("rigid-modules", "derived")


@pytest.mark.parametrize("option, value, shown", [("--pontoons", "3", "3"),
                                                  ("--connection", "rigid", "'rigid'"),
                                                  ("--ke", "5", "5.0"), ("--ei", "7", "7.0")])
def test_each_fortran_only_option_is_refused_by_its_name_elsewhere(tmp_path, option, value,
                                                                   shown):
    with pytest.raises(ValidationError) as err:
        load(_args(_case(tmp_path, ""), option, value))
    assert str(err.value) == f"{option} = {shown}: applies only to --fortran PARAMS LOADS"
