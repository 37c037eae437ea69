"""The report of ``pontoon reproduce``: sections of text, tables and figures, written whole.

Output folder layout::

    report.md        the report in Markdown, figures linked beside it
    report.html      a standalone page, figures embedded as base64 PNG
    figures/*.png    every figure
    tables/*.csv     every table
    summary.json     per-section counts (for example Appendix H fields matched out of 300)

Nothing is written half, and nothing in ``out`` that pontoon did not write is touched: see
:mod:`pontoon.io.output_dir` (a new, empty or earlier-reproduction folder; staged, then renamed).
"""
from __future__ import annotations

import base64
import csv
import html
import io
import json
from dataclasses import dataclass, field
from pathlib import Path


@dataclass
class Table:
    """A table: ``name`` is its CSV file stem; ``rows`` hold plain values."""

    name: str
    columns: list[str]
    rows: list[list[object]]
    caption: str = ""


@dataclass
class Figure:
    """A PNG figure with the caption the report shows under it."""

    name: str
    png: bytes
    caption: str


@dataclass
class Section:
    """One part of the report: what it compares, the numbers, and the counts for summary.json."""

    key: str
    title: str
    text: list[str] = field(default_factory=list)
    tables: list[Table] = field(default_factory=list)
    figures: list[Figure] = field(default_factory=list)
    summary: dict = field(default_factory=dict)


def _fmt(value: object) -> str:
    if isinstance(value, float):
        return f"{value:.6g}"
    return str(value)


def _markdown_table(table: Table, limit: int = 60) -> list[str]:
    lines = ["| " + " | ".join(table.columns) + " |", "|" + "---|" * len(table.columns)]
    for row in table.rows[:limit]:
        lines.append("| " + " | ".join(_fmt(v).replace("|", "\\|") for v in row) + " |")
    if len(table.rows) > limit:
        lines.append(f"\n({len(table.rows) - limit} more rows in `tables/{table.name}.csv`)")
    return lines


def render_markdown(title: str, sections: list[Section]) -> str:
    """The whole report as Markdown, figures referenced as ``figures/<name>.png``."""
    out = [f"# {title}", ""]
    out += [f"- [{s.title}](#{s.key})" for s in sections] + [""]
    for s in sections:
        out += [f'<a id="{s.key}"></a>', f"## {s.title}", ""]
        for para in s.text:
            out += [para, ""]
        for t in s.tables:
            if t.caption:
                out += [f"**{t.caption}** (`tables/{t.name}.csv`)", ""]
            out += _markdown_table(t) + [""]
        for f in s.figures:
            out += [f"![{f.caption}](figures/{f.name}.png)", "", f"*{f.caption}*", ""]
    return "\n".join(out)


def render_html(title: str, sections: list[Section]) -> str:
    """A standalone HTML page: the same content, figures embedded as data URIs."""
    esc = html.escape
    body = [f"<h1>{esc(title)}</h1>", "<ul>"]
    body += [f'<li><a href="#{s.key}">{esc(s.title)}</a></li>' for s in sections] + ["</ul>"]
    for s in sections:
        body.append(f'<h2 id="{s.key}">{esc(s.title)}</h2>')
        body += [f"<p>{esc(p)}</p>" if not p.startswith("    ") else f"<pre>{esc(p)}</pre>"
                 for p in s.text]
        for t in s.tables:
            body.append(f"<table><caption>{esc(t.caption)}</caption><tr>"
                        + "".join(f"<th>{esc(c)}</th>" for c in t.columns) + "</tr>")
            for row in t.rows:
                body.append("<tr>" + "".join(f"<td>{esc(_fmt(v))}</td>" for v in row) + "</tr>")
            body.append("</table>")
        for f in s.figures:
            data = base64.b64encode(f.png).decode("ascii")
            body.append(f'<figure><img alt="{esc(f.caption)}" src="data:image/png;base64,{data}">'
                        f"<figcaption>{esc(f.caption)}</figcaption></figure>")
    style = ("body{font-family:sans-serif;max-width:70em;margin:auto;padding:1em}"
             "table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #999;"
             "padding:2px 6px;font-family:monospace}img{max-width:100%}")
    return (f"<!DOCTYPE html><html><head><meta charset='utf-8'><title>{esc(title)}</title>"
            f"<style>{style}</style></head><body>" + "\n".join(body) + "</body></html>")


def write_report(out: Path, title: str, sections: list[Section]) -> Path:
    """Write the report into the folder ``out`` whole, or leave ``out`` as it was on error; only
    ever replaces pontoon's own earlier output there (:mod:`pontoon.io.output_dir`)."""
    from pontoon.io.output_dir import replace_contents

    files: dict[str, bytes] = {}
    for s in sections:
        for f in s.figures:
            files[f"figures/{f.name}.png"] = f.png
        for t in s.tables:
            buf = io.StringIO(newline="")
            w = csv.writer(buf)
            w.writerow(t.columns)
            w.writerows(t.rows)
            files[f"tables/{t.name}.csv"] = buf.getvalue().encode("utf-8")
    files["report.md"] = render_markdown(title, sections).encode("utf-8")
    files["report.html"] = render_html(title, sections).encode("utf-8")
    summary = {s.key: s.summary for s in sections}
    files["summary.json"] = (json.dumps(summary, indent=2, sort_keys=True) + "\n").encode("utf-8")
    return replace_contents(Path(out), files).resolve()


def png(fig) -> bytes:
    """The PNG bytes of a matplotlib figure (which is then closed)."""
    import matplotlib.pyplot as plt

    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=110, bbox_inches="tight")
    plt.close(fig)
    return buf.getvalue()
