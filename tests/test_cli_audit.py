"""``pontoon audit``'s refusals (DESIGN.md, "Input that is wrong": one line naming the option,
the value and the rule; exit 2; nothing written), checked before the audit runs."""
from __future__ import annotations

import pytest

from pontoon.cli import main


@pytest.mark.parametrize("which", ["--json", "--md"])
def test_an_output_that_is_a_folder_is_refused_naming_the_option(tmp_path, capsys, which):
    other = "--md" if which == "--json" else "--json"
    assert main(["audit", which, str(tmp_path), other, str(tmp_path / "ok.out")]) == 2
    out, err = capsys.readouterr()
    assert (out, err) == ("", f"pontoon audit: error: {which} = '{tmp_path}': is a folder, not a file\n")
    assert list(tmp_path.iterdir()) == []


def test_an_output_in_a_missing_folder_is_refused_naming_the_option(tmp_path, capsys):
    target = tmp_path / "missing" / "errata.md"
    assert main(["audit", "--json", str(tmp_path / "e.json"), "--md", str(target)]) == 2
    assert capsys.readouterr().err == (f"pontoon audit: error: --md = '{target}': its folder "
                                       f"{tmp_path / 'missing'} does not exist\n")
    assert list(tmp_path.iterdir()) == []
