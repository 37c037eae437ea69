"""pontoon/conformance/compare.py's verdicts on a port's result.json that is wrong in shape, not
only in its numbers (a joint or member short, an event missing or at another joint, a value that
is no finite number), and on a port's text output that differs in its numbers or in its text;
each read against the committed expected result of clean_table1_hinged_rigid and a
hand-made two-line file.  Only the suite's whole runs reached these branches before."""
from __future__ import annotations

import copy
import json

from pontoon.conformance.compare import compare_bytes, compare_result
from pontoon.conformance.suite import load_suite

CASE = load_suite(select="clean_table1_hinged_rigid")[0]
EXPECTED = json.loads((CASE.folder / "expected" / "result.json").read_text())


def _failed(got):
    return [c for c in compare_result(EXPECTED, got, CASE.tolerances) if c.status == "fail"]


def test_the_expected_result_passes_itself_with_its_event_count():
    checks = compare_result(EXPECTED, copy.deepcopy(EXPECTED), CASE.tolerances)
    assert all(c.status == "pass" for c in checks)
    (which,) = [c for c in checks if c.field == "events[].joint/change"]
    assert which.note == f"{len(EXPECTED['events'])} events"


def test_a_joint_or_a_member_short_is_told_the_counts():
    got = copy.deepcopy(EXPECTED)
    got["joints"].pop()
    (c,) = _failed(got)
    assert (c.field, c.expected, c.got, c.note) == ("joints", 10, 9, "a different number of joints")
    got = copy.deepcopy(EXPECTED)
    got["members"] = {"not": "a list"}
    (c,) = _failed(got)
    assert (c.field, c.expected, c.got) == ("members", 9, {"not": "a list"})
    got = copy.deepcopy(EXPECTED)           # a list, one short (sample C's survivor compare.py:152)
    got["members"].pop()
    (c,) = _failed(got)
    assert (c.field, c.expected, c.got, c.note) == ("members", 9, 8, "a different number of members")


def test_an_event_missing_or_at_another_joint_is_told_where():
    got = copy.deepcopy(EXPECTED)
    got["events"].pop()
    (c,) = _failed(got)
    n = len(EXPECTED["events"])
    assert (c.field, c.expected, c.got) == ("events", n, n - 1)
    got = copy.deepcopy(EXPECTED)
    last = got["events"][-1]
    last["joint"] += 1
    (c,) = _failed(got)
    assert c.field == "events[].joint/change" and c.where.startswith("event set ")
    k = int(c.where.split()[-1]) - 1
    assert (last["joint"], last["change"]) in c.got and (last["joint"] - 1, last["change"]) in c.expected
    assert k < len(EXPECTED["events"])


def test_a_value_that_is_no_finite_number_or_is_missing_is_told_which_joint():
    got = copy.deepcopy(EXPECTED)
    got["joints"][3]["displacement"] = "0.01"
    (c,) = _failed(got)
    assert (c.field, c.where, c.note) == ("joints[].displacement", "joint 4", "not a finite number")
    got["joints"][3]["displacement"] = float("nan")
    assert _failed(got)[0].note == "not a finite number"
    got = copy.deepcopy(EXPECTED)
    del got["members"][2]["end_shears"]
    (c,) = _failed(got)
    assert (c.field, c.where, c.note) == ("members[].end_shears", "member 3",
                                          "missing or of another length")


def test_a_text_output_is_told_whether_only_its_numbers_differ():
    a = b"  X = 1.5  Y = 2\nend\n"
    (c,) = compare_bytes("out", a, b"  X = 1.5  Y = 2.5\nend\n")
    assert (c.where, c.error) == ("line 1", 0.2)
    assert c.note == "1 of 2 lines differ; only in their numbers, the largest relative difference 0.2"
    (c,) = compare_bytes("out", a, b"  X = 1.5  Z = 2\nend\n")
    assert c.error is None and c.note == "1 of 2 lines differ; the text differs, not only the numbers"
    (c,) = compare_bytes("out", a, b"  X = 1.5  Y = 2\n")
    assert (c.where, c.expected, c.got) == ("line 2", "end", "<end of file>")
    assert c.note.endswith("the text differs, not only the numbers")


def test_events_at_distinct_load_factors_are_compared_in_order_not_as_one_set():
    """Events within 1e-8 of each other form one simultaneous set (compare.py, the tie tolerance
    of pontoon/path/loadpath.py); events further apart are not interchangeable: the first and
    the last event's joints swapped is a failure."""
    got = copy.deepcopy(EXPECTED)
    first, last = got["events"][0], got["events"][-1]
    assert last["load_factor"] - first["load_factor"] > 1e-8
    assert (first["joint"], first["change"]) != (last["joint"], last["change"])
    (first["joint"], first["change"]), (last["joint"], last["change"]) = \
        (last["joint"], last["change"]), (first["joint"], first["change"])
    (c,) = _failed(got)
    assert (c.field, c.where) == ("events[].joint/change", "event set 1")
