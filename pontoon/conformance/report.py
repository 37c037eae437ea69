"""The conformance runner's reports: JSON (every check) and Markdown (for a reader)."""
from __future__ import annotations

import json

from pontoon.conformance.runner import CaseResult


def summary(results: list[CaseResult]) -> dict:
    by_kind: dict[str, dict[str, int]] = {}
    for r in results:
        k = by_kind.setdefault(r.case.kind, {"pass": 0, "fail": 0, "explained": 0})
        k[r.status] += 1
        k["explained"] += bool(r.explained_by)
    failed = [r for r in results if r.status == "fail"]
    return {"cases": len(results), "passed": len(results) - len(failed), "failed": len(failed),
            "failed_unexplained": sum(not r.explained_by for r in failed), "by_kind": by_kind}


def to_json(results: list[CaseResult], exe: str) -> str:
    return json.dumps({"implementation": exe, "summary": summary(results),
                       "cases": [r.as_dict() for r in results]}, indent=1) + "\n"


def _fmt(v) -> str:
    if isinstance(v, float):
        return f"{v:.4g}"
    text = str(v)
    return text if len(text) <= 60 else text[:57] + "..."


def to_markdown(results: list[CaseResult], exe: str) -> str:
    s = summary(results)
    out = [f"# Conformance report", "", f"Implementation: `{exe}`", "",
           f"**{s['passed']} of {s['cases']} cases pass**; {s['failed']} fail"
           f" ({s['failed'] - s['failed_unexplained']} of them explained by a known difference).",
           "", "| kind | pass | fail | explained |", "|---|---|---|---|"]
    out += [f"| {k} | {v['pass']} | {v['fail']} | {v['explained']} |" for k, v in s["by_kind"].items()]
    failed = [r for r in results if r.status == "fail"]
    if failed:
        out += ["", "## Failures", ""]
        for r in failed:
            out += [f"### {r.case.id} ({r.case.kind}, {r.case.program})", "", r.case.description, ""]
            if r.error:
                out += [f"Error: {r.error}", ""]
            out += ["| field | error | tolerance | where | expected | got | note |",
                    "|---|---|---|---|---|---|---|"]
            for c in r.checks:
                if c.status == "fail":
                    out.append("| " + " | ".join(_fmt(x) if x not in (None, "") else "" for x in (
                        c.field, c.error, c.tolerance, c.where, c.expected, c.got, c.note)) + " |")
            for e in r.explained_by:
                out += ["", f"Explained by **{e['name']}**: {e['explains']} ({e.get('reference', '')})"]
            out.append("")
    out += ["", "## Every case", "", "| case | kind | status | seconds |", "|---|---|---|---|"]
    out += [f"| {r.case.id} | {r.case.kind} | {r.status} | {r.seconds:.2f} |" for r in results]
    return "\n".join(out) + "\n"
