"""pontoon/cli.py: the command list and the parser's one-line errors (DESIGN.md, "Input that is
wrong": field, value and rule, exit status 2)."""
from __future__ import annotations

import importlib

import pytest

from pontoon import cli


def test_a_command_whose_module_is_absent_is_left_out_but_a_missing_dependency_is_not_hidden(
        monkeypatch):
    """_available: a command module that is not installed is left out of the command list; an
    import error inside a command module (a dependency it needs) reaches the user."""
    real = importlib.import_module

    def absent_sweep(name, *a):
        if name == "pontoon.commands.sweep":
            raise ModuleNotFoundError(f"No module named {name!r}", name=name)
        return real(name, *a)
    monkeypatch.setattr(cli.importlib, "import_module", absent_sweep)
    assert sorted(cli._available()) == sorted(set(cli.COMMANDS) - {"sweep"})

    def broken_sweep(name, *a):
        if name == "pontoon.commands.sweep":
            raise ModuleNotFoundError("No module named 'pyarrow'", name="pyarrow")
        return real(name, *a)
    monkeypatch.setattr(cli.importlib, "import_module", broken_sweep)
    with pytest.raises(ModuleNotFoundError) as err:
        cli._available()
    assert err.value.name == "pyarrow"


@pytest.mark.parametrize("kind, rule", [(int, "must be a whole number"),
                                        (float, "must be a real number"),
                                        (complex, "must be a valid complex")])
def test_a_value_of_the_wrong_type_is_one_line_with_the_type_named(capsys, kind, rule):
    """argparse's 'invalid int value' becomes "--n = 'x': must be a whole number"; a type the
    table of names lacks is named by its own name ("a valid complex")."""
    parser = cli.Parser(prog="pontoon")
    parser.add_argument("--n", type=kind)
    with pytest.raises(SystemExit) as stop:
        parser.parse_args(["--n", "x"])
    assert stop.value.code == 2
    assert capsys.readouterr().err == f"pontoon: error: --n = 'x': {rule} (see pontoon --help)\n"


@pytest.mark.parametrize("text, value", [("7", 7), ("+3", 3), ("-2", -2), (" 4 ", 4)])
def test_a_count_in_ascii_digits_is_read(text, value):
    from pontoon.commands.options import count
    assert count(text) == value


@pytest.mark.parametrize("text, rule", [("2.5", "must be a whole number"),
                                        ("1e3", "must be a whole number"),
                                        ("\u0663", "must be a whole number in the digits 0-9"),
                                        ("nine", "must be a whole number in the digits 0-9"),
                                        ("+", "must be a whole number in the digits 0-9")])
def test_a_count_that_is_not_a_whole_number_in_ascii_digits_is_told_which_rule(text, rule):
    """options.count: a real number is told it must be whole; anything else (an Arabic-Indic
    digit three, a word, a bare sign) that it must be written in the digits 0-9."""
    import argparse

    from pontoon.commands.options import count
    with pytest.raises(argparse.ArgumentTypeError) as err:
        count(text)
    assert str(err.value) == f"{text!r}: {rule}"


def test_a_fractional_pontoon_count_is_one_line_naming_the_option(tmp_path, capsys):
    with pytest.raises(SystemExit) as stop:
        cli.main(["solve", "--fortran", "P", "L", "--pontoons", "2.5", "--connection", "hinged"])
    assert stop.value.code == 2
    assert capsys.readouterr().err == ("pontoon solve: error: --pontoons = '2.5': must be a whole "
                                       "number (see pontoon solve --help)\n")
