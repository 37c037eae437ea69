"""The oracle harness itself: missing tools skip locally and fail under CI; timeouts are reported."""
from __future__ import annotations

import sys

import pytest

from legacy import oracle
from tests.conftest import require_tool


def _missing(tool):
    raise oracle.OracleUnavailable(f"{tool} is not installed: {oracle.INSTALL_HINT[tool]}")


def test_missing_tool_skips_locally_with_install_hint(monkeypatch):
    monkeypatch.delenv("CI", raising=False)
    monkeypatch.setattr(oracle, "tool_path", _missing)
    with pytest.raises(pytest.skip.Exception, match="apt-get install gfortran"):
        require_tool("gfortran")


def test_missing_tool_fails_when_ci_is_set(monkeypatch):
    monkeypatch.setenv("CI", "true")
    monkeypatch.setattr(oracle, "tool_path", _missing)
    with pytest.raises(pytest.fail.Exception, match="may not be skipped"):
        require_tool("pcbasic")


def test_a_run_past_its_timeout_raises_oracle_timeout():
    with pytest.raises(oracle.OracleTimeout, match="did not finish within 0.5 s"):
        oracle._run_in_folder("SLEEPER", [sys.executable, "-c", "import time; time.sleep(5)"],
                              {}, "", timeout=0.5)


def test_a_run_returns_stdout_and_the_files_left_in_its_folder():
    code = "open('fort.1','w').write(input()[::-1]); print('done')"
    run = oracle._run_in_folder("ECHO", [sys.executable, "-c", code], {"IN": "x"}, "abc\n", 10)
    assert run.stdout.strip() == "done"
    assert run.text("FORT.1") == "cba"
    assert run.files["IN"] == b"x"


def test_unknown_program_names_are_refused():
    with pytest.raises(ValueError, match="program: 'NOPE'"):
        oracle.compile_fortran("NOPE", ".")
    with pytest.raises(ValueError, match="program: 'NOPE'"):
        oracle.run_basic("NOPE", {})
