"""symbolic.audit_entry.Entry: the refusals of a malformed entry (the audit's own entries are all
well formed, so no other test meets them) and the JSON form of each kind of location, read back
against the docstring of ``to_json`` (program and line for PONTOON, program and routine for the
Fortran programs, text and equation for the thesis)."""
from __future__ import annotations

import pytest

from symbolic.audit_entry import Entry


def _e(location="PONTOON:329", status="differs", cls="code", **kw):
    return Entry("X", location, "item", "p", "d", status, cls, "ev", "k", **kw)


def test_a_status_other_than_agrees_or_differs_is_refused_by_name():
    with pytest.raises(ValueError, match=r"^X: status 'maybe' is not one of \('agrees', 'differs'\)$"):
        _e(status="maybe")


def test_a_difference_without_a_class_is_refused():
    with pytest.raises(ValueError, match=r"^X: a difference needs a class in \('text', 'code', "
                                         r"'rounding', 'ocr', 'undecidable'\), got 'typo'$"):
        _e(cls="typo")
    with pytest.raises(ValueError, match="got None$"):
        _e(cls=None)


def test_an_agreeing_item_with_a_class_is_refused():
    with pytest.raises(ValueError, match=r"^X: an agreeing item has no class$"):
        _e(status="agrees", cls="code")
    assert _e(status="agrees", cls=None).cls is None


def test_a_pontoon_location_gives_its_program_and_basic_line():
    e = _e("PONTOON:329.2")
    assert (e.program, e.line, e.equation) == ("PONTOON", 329, None)
    d = e.to_json()
    assert (d["program"], d["line"]) == ("PONTOON", 329) and "routine" not in d and "text" not in d
    assert d["effect"] == "not yet measured"          # a code erratum without a measurement
    assert {k: d[k] for k in ("id", "item", "printed", "derived", "status", "class", "kind",
                              "evidence")} == {"id": "X", "item": "item", "printed": "p",
                                               "derived": "d", "status": "differs",
                                               "class": "code", "kind": "k", "evidence": "ev"}


def test_a_fortran_location_gives_its_program_and_routine():
    e = _e("RIGID1:COND", cls="undecidable")
    assert (e.program, e.line) == ("RIGID1", None)
    d = e.to_json()
    assert (d["program"], d["routine"]) == ("RIGID1", "COND") and "line" not in d
    assert "effect" not in d                           # only code and rounding carry one


def test_a_thesis_location_gives_its_text_and_equation():
    e = _e("eq 4.54 (B44)", cls="text")
    assert (e.program, e.line, e.equation) == (None, None, "4.54")
    d = e.to_json()
    assert (d["text"], d["equation"]) == ("eq 4.54 (B44)", "4.54") and "program" not in d
    plain = _e("section 3.3.1 symbol list", cls="text").to_json()
    assert plain["text"] == "section 3.3.1 symbol list" and "equation" not in plain


def test_a_measured_effect_is_kept_in_the_dictionary_form():
    assert _e(cls="rounding", effect={"appendix_h": 1}).to_json()["effect"] == {"appendix_h": 1}
