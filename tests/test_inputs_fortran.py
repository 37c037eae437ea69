"""The Fortran programs' input files (appendices A-E: PARAMS, ten values one a line, and LOADS,
force and moment per pontoon) and the reading of any input file: every refusal names the field
as the file calls it (``PARAMS L1``, never the model's ``structure.gap``), and the value.
"""
from __future__ import annotations

from pathlib import Path

import pytest

from pontoon.errors import ValidationError
from pontoon.io import inputs
from pontoon.io.inputs import read_fortran, read_text

ROOT = Path(__file__).resolve().parents[1]
T1 = ROOT / "legacy" / "cases" / "table1"
#: legacy/cases/table1/T1PARAM: L B D T D1 D2 L1 H G RO
PARAMS = ["0.6", "0.28", "0.2", "0.03", "0.0061765", "0.005", "0.01", "0.2", "9.81", "1000."]


def _files(tmp_path: Path, **change: str) -> tuple[Path, Path]:
    names = ["L", "B", "D", "T", "D1", "D2", "L1", "H", "G", "RO"]
    values = [change.get(n, v) for n, v in zip(names, PARAMS)]
    assert (T1 / "T1PARAM").read_text().split() == PARAMS
    params = tmp_path / "PARAMS"
    params.write_text("\n".join(values) + "\n")
    return params, T1 / "T1LOAD"


def test_the_table1_files_give_nine_pontoons_with_the_gap_and_water_of_params(tmp_path):
    st = read_fortran(*_files(tmp_path), 9, "hinged")
    assert st.n == 9 and st.gap == 0.01
    assert (st.water.density, st.water.g) == (1000.0, 9.81)
    assert st.modules[0].length == 0.6 and st.modules[0].draft == 0.03


def test_a_gap_longer_than_a_pontoon_is_named_as_params_l1(tmp_path):
    with pytest.raises(ValidationError) as err:
        read_fortran(*_files(tmp_path, L1="0.7"), 9, "hinged")
    assert str(err.value).startswith("PARAMS L1 = 0.7: must not exceed the shortest module length 0.6")
    assert read_fortran(*_files(tmp_path, L1="0.6"), 9, "hinged").gap == 0.6   # equal is allowed


def test_a_water_weight_density_out_of_range_is_named_as_params_ro_g(tmp_path):
    """RO = 1e20 and G = 1e20 are each inside the input range (1e-30..1e30) but their product is
    not: the refusal names the product of the two PARAMS values."""
    with pytest.raises(ValidationError) as err:
        read_fortran(*_files(tmp_path, RO="1e20", G="1e20"), 9, "hinged")
    assert str(err.value).startswith("PARAMS RO*G = 1e+40: must lie between 1e-30 and 1e+30")


def test_a_model_error_whose_field_has_no_input_name_passes_through_unchanged():
    def build():
        raise ValidationError("loads.n", 3, "must equal the number of modules 4")
    with pytest.raises(ValidationError) as err:
        inputs._renamed(build, inputs.FORTRAN_FIELDS)
    assert (err.value.field, err.value.value, err.value.rule) == (
        "loads.n", 3, "must equal the number of modules 4")


@pytest.mark.parametrize("exc, reason", [(PermissionError(13, "Permission denied"), "Permission denied"),
                                         (OSError("the disk went away"), "the disk went away")])
def test_a_file_that_cannot_be_read_is_named_with_the_system_s_reason(tmp_path, monkeypatch, exc,
                                                                      reason):
    """Tests run as root, so an unreadable file is made by making read_text fail: the refusal
    names the field and the path, and gives the system's reason (its strerror, or the error's
    text when it has none)."""
    path = tmp_path / "case.toml"
    path.write_text("x = 1\n")

    def fail(self, *a, **k):
        raise exc
    monkeypatch.setattr(Path, "read_text", fail)
    with pytest.raises(ValidationError) as err:
        read_text("case", path)
    assert str(err.value) == f"case = '{path}': cannot be read: {reason}"
