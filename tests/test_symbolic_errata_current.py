"""docs/errata.md is the audit's output as checked in (``pontoon audit --md docs/errata.md``,
with the effects measured): every cell the audit computes without measuring must be what the
audit computes now.  This is a currency check (regression data, like the generated
symbolic/element_code.py): it makes the suite notice an audit change that alters a verdict's
text (a derived form, a kind, an evidence sentence, a headline count, a side-by-side decimal)
without changing which items differ, which tests/test_checks_survivors.py already checks.
When it fails on purpose, regenerate the file: ``pontoon audit --md docs/errata.md``."""
from __future__ import annotations

from pathlib import Path

import pytest

from symbolic import audit

ROOT = Path(__file__).resolve().parents[1]


def _cells(row: str) -> list[str]:
    inner = row.strip()[2:-2]
    out, cur, i = [], "", 0
    while i < len(inner):                       # split on " | " but not on an escaped "\|"
        if inner.startswith(" | ", i) and not inner[:i].endswith("\\"):
            out.append(cur)
            cur, i = "", i + 3
            continue
        cur += inner[i]
        i += 1
    return out + [cur]


@pytest.fixture(scope="module")
def md() -> str:
    return (ROOT / "docs" / "errata.md").read_text(encoding="utf-8")


@pytest.fixture(scope="module")
def items():
    return audit.build(False)


def _table(md: str, head: str) -> list[list[str]]:
    lines = md.splitlines()
    rows = []
    for n, ln in enumerate(lines):
        if ln == head:
            for r in lines[n + 2:]:
                if not r.startswith("| "):
                    break
                rows.append(_cells(r))
    return rows


def test_the_headline_counts_are_the_audit_s(md, items):
    assert audit.headline(audit.counts(items)) in md.splitlines()


def test_every_erratum_row_is_the_audit_s_entry(md, items):
    rows = {r[0]: r for r in _table(md, "| id | location | printed | derived | class | kind | "
                                         "evidence | effect |")}
    differs = [e for e in items if e.status == "differs"]
    assert set(rows) == {e.id for e in differs}
    for e in differs:
        want = [audit._md_cell(x) for x in (e.id, e.location, e.printed, e.derived, e.cls, e.kind)]
        assert rows[e.id][:6] == want, e.id
        # measured, the evidence gains sentences on Appendix H after its own (audit._attach)
        own = audit._md_cell(e.evidence)
        assert rows[e.id][6] == own or rows[e.id][6].startswith(own.rstrip(".") + ". "), e.id


def test_every_agreeing_item_is_listed_as_the_audit_has_it(md, items):
    rows = _table(md, "| id | location | item |")
    want = [[audit._md_cell(x) for x in (e.id, e.location, e.item)] for e in items
            if e.status == "agrees"]
    assert rows == want


def test_the_side_by_side_decimals_are_the_audit_s(md):
    rows = _table(md, "| line | entry | printed | exact | exact decimal | verdict |")
    want = [[str(r[k]) for k in ("line", "target", "printed", "exact", "exact_decimal", "verdict")]
            for r in audit.side_by_side()]
    assert rows == want and len(rows) >= 32
