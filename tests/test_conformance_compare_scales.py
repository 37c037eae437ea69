"""compare.compare_result's tolerance per field: 1e-9 (case.json "tolerances") times the field's
scale, the largest |value| over the scale's sources (case.json "scale"; compare.py: a slope's
scale is floored by the displacement scale, heave's by displacement and pitch's by slope), and
the event rules (load factors atol 1e-9; events within 1e-8 form one set); compare_bytes over
several differing lines.

The degenerate data this replaces: the committed table 1 result has max |joint moment| ==
max |end moment| and only the displacement's tolerance was read, so a scale source dropped or
swapped changed no verdict.  Here each source is made the largest in turn (the others scaled by
1/4), and a perturbation of 0.9 and 1.1 times the tolerance computed from it passes and fails."""
from __future__ import annotations

import copy
import json

import pytest

from pontoon.conformance.compare import compare_bytes, compare_result
from pontoon.conformance.suite import load_suite

CASE = load_suite(select="clean_table1_hinged_rigid")[0]
EXPECTED = json.loads((CASE.folder / "expected" / "result.json").read_text())

SLOPES = [("joints", "slope_left"), ("joints", "slope_right"), ("joints", "relative_rotation"),
          ("joints", "displacement")]
FIELDS = [  # (group, key, the sources of its scale)
    ("joints", "displacement", [("joints", "displacement")]),
    ("joints", "slope_left", SLOPES),
    ("joints", "slope_right", SLOPES),
    ("joints", "rotation", SLOPES),
    ("joints", "relative_rotation", SLOPES),
    ("joints", "moment", [("joints", "moment"), ("members", "end_moments")]),
    ("members", "end_moments", [("joints", "moment"), ("members", "end_moments")]),
    ("members", "end_shears", [("members", "end_shears")]),
    ("members", "heave", [("members", "heave"), ("joints", "displacement")]),
    ("members", "pitch", [("members", "pitch")] + SLOPES),
]
CASES = [(g, k, sources, s) for g, k, sources in FIELDS for s in sources]


def _scaled(doc: dict, group: str, key: str, factor: float) -> None:
    for row in doc[group]:
        v = row.get(key)
        if isinstance(v, list):
            row[key] = [x * factor for x in v]
        elif isinstance(v, (int, float)):
            row[key] = v * factor


def _largest(doc: dict, group: str, key: str) -> float:
    vals = []
    for row in doc[group]:
        v = row.get(key)
        vals += [abs(x) for x in (v if isinstance(v, list) else [v]) if x is not None]
    return max(vals)


def _nudged(doc: dict, group: str, key: str, by: float) -> dict:
    got = copy.deepcopy(doc)
    row = got[group][3]                       # joint 4 or member 4
    if isinstance(row[key], list):
        row[key][1] += by                     # the second end, not the first
    else:
        row[key] += by
    return got


@pytest.mark.parametrize("group, key, sources, source", CASES,
                         ids=[f"{k}-by-{s[1]}" for _, k, _, s in CASES])
def test_each_field_is_held_to_1e_9_of_each_source_of_its_scale(group, key, sources, source):
    exp = copy.deepcopy(EXPECTED)
    for other in sources:
        if other != source:
            _scaled(exp, *other, 0.25)
    scale = _largest(exp, *source)
    assert all(_largest(exp, *o) < scale for o in sources if o != source)
    field = f"{'joints' if group == 'joints' else 'members'}[].{key}"
    tol = 1e-9 * scale

    def verdict(by):
        (c,) = [c for c in compare_result(exp, _nudged(exp, group, key, by), CASE.tolerances)
                if c.field == field]
        return c

    assert verdict(0.9 * tol).status == "pass"
    c = verdict(1.1 * tol)
    assert c.status == "fail" and c.where == ("joint 4" if group == "joints" else "member 4")
    assert c.tolerance == pytest.approx(tol, rel=1e-12)
    assert c.error == pytest.approx(1.1 * tol, rel=1e-5)


def _events(*rows):
    return [{"load_factor": lf, "joint": j, "change": ch} for lf, j, ch in rows]


def _event_checks(expected, got):
    exp = copy.deepcopy(EXPECTED)
    exp["events"] = expected
    g = copy.deepcopy(EXPECTED)
    g["events"] = got
    return {c.field: c for c in compare_result(exp, g, CASE.tolerances)
            if c.field.startswith("events")}


def test_event_load_factors_are_held_to_1e_9_at_the_worst_event():
    exp = _events((0.1, 2, "lock +"), (0.3, 5, "lock -"), (0.6, 7, "unlock"))
    got = _events((0.1, 2, "lock +"), (0.3 + 0.5e-9, 5, "lock -"), (0.6 - 3e-9, 7, "unlock"))
    c = _event_checks(exp, got)["events[].load_factor"]
    assert (c.status, c.where, c.tolerance) == ("fail", "event 3", 1e-9)
    assert c.error == pytest.approx(3e-9, rel=1e-6)
    got[2]["load_factor"] = 0.6 - 0.8e-9
    c = _event_checks(exp, got)["events[].load_factor"]
    assert (c.status, c.where) == ("pass", "event 3")


def test_events_within_1e_8_are_one_set_in_any_order_and_further_apart_are_not():
    exp = _events((0.1, 2, "lock +"), (0.1 + 5e-9, 6, "lock -"), (0.4, 3, "unlock"))
    # the two near-simultaneous events listed the other way round: one set, equal
    got = _events((0.1, 6, "lock -"), (0.1 + 5e-9, 2, "lock +"), (0.4, 3, "unlock"))
    c = _event_checks(exp, got)
    assert c["events[].joint/change"].status == "pass"
    assert c["events[].joint/change"].note == "3 events"
    # 2e-8 apart they are two sets: the same swap fails at the first set
    exp[1]["load_factor"] = got[1]["load_factor"] = 0.1 + 2e-8
    c = _event_checks(exp, got)["events[].joint/change"]
    assert (c.status, c.where, c.expected, c.got) == ("fail", "event set 1", [(2, "lock +")],
                                                      [(6, "lock -")])


def test_a_text_output_s_worst_relative_difference_is_over_all_its_lines():
    a = b"A  1.0 2.0\nC  4.0\nB  0.15D+01\nD  same\n"
    b = b"A  1.0 1.9\nC  8.0\nB  0.16D+01\nD  same\n"
    (c,) = compare_bytes("out", a, b)
    # line 1: 0.1 / 2.0 = 0.05; line 2: 4 / 8 = 0.5; line 3 (Fortran D exponent): 0.1 / 1.6
    assert (c.where, c.expected, c.got) == ("line 1", "A  1.0 2.0", "A  1.0 1.9")
    assert c.error == pytest.approx(0.5, rel=1e-12)
    assert c.note == ("3 of 4 lines differ; only in their numbers, the largest relative "
                      "difference 0.5")
    (c,) = compare_bytes("out", a, b.replace(b"8.0", b"4.0"))
    assert c.error == pytest.approx(0.0625, rel=1e-12) and c.note.startswith("2 of 4 lines")


def test_a_list_field_s_scale_reads_every_end_not_only_the_first():
    # every member's first end shear set to 0: the scale is the largest second end
    exp = copy.deepcopy(EXPECTED)
    for row in exp["members"]:
        row["end_shears"] = [0.0, row["end_shears"][1]]
    tol = 1e-9 * max(abs(row["end_shears"][1]) for row in exp["members"])

    def verdict(by):
        (c,) = [c for c in compare_result(exp, _nudged(exp, "members", "end_shears", by),
                                          CASE.tolerances) if c.field == "members[].end_shears"]
        return c.status

    assert (verdict(0.9 * tol), verdict(1.1 * tol)) == ("pass", "fail")
