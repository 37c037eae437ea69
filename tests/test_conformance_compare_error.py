"""The conformance suite's verdict on a port's answer to a bad input
(pontoon/conformance/compare.py:compare_error, conformance/README.md's rule: exit status 2, one
line on stderr and no traceback, no output written), case by case.  Only the suite's whole runs
reached this function before (slow tests the coverage map leaves out)."""
from __future__ import annotations

from pontoon.conformance.compare import compare_error

EXPECT = {"exit_status": 2, "field": "module.length = -1.0"}
LINE = "pontoon solve: error: module.length = -1.0: must be positive\n"


def _statuses(checks):
    return {c.field: c.status for c in checks}


def test_one_line_exit_2_nothing_written_passes_and_names_the_field():
    checks = compare_error(EXPECT, 2, "\n" + LINE + "  \n", False)
    assert _statuses(checks) == {"exit_status": "pass", "stderr": "pass", "output": "pass",
                                 "field named": "pass"}
    by = {c.field: c for c in checks}
    assert by["stderr"].got == LINE.strip()          # blank lines do not count
    assert by["field named"].note.startswith("names 'module.length = -1.0'")


def test_each_rule_broken_fails_its_own_check_only():
    assert _statuses(compare_error(EXPECT, 1, LINE, False))["exit_status"] == "fail"
    two = compare_error(EXPECT, 2, LINE + "and a second line\n", False)
    assert _statuses(two)["stderr"] == "fail" and {c.field: c for c in two}["stderr"].got == "2 lines"
    assert _statuses(compare_error(EXPECT, 2, "Traceback (most recent call last)\n", False))[
        "stderr"] == "fail"
    assert _statuses(compare_error(EXPECT, 2, "", False))["stderr"] == "fail"
    wrote = compare_error(EXPECT, 2, LINE, True)
    assert _statuses(wrote) == {"exit_status": "pass", "stderr": "pass", "output": "fail",
                                "field named": "pass"}
    other = compare_error(EXPECT, 2, "error: the length is wrong\n", False)
    assert {c.field: c for c in other}["field named"].note.startswith("does not name ")
