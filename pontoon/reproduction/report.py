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
import re
import textwrap
from dataclasses import dataclass, field
from pathlib import Path


@dataclass
class Table:
    """A table: ``name`` is its CSV file stem; ``rows`` hold plain values.

    ``code`` names the columns whose cells are formulas or program text (shown as code, never
    read as Markdown); ``folded`` shows the table collapsed under its caption in the HTML page
    (long lists of mismatches that a reader opens when wanted).
    """

    name: str
    columns: list[str]
    rows: list[list[object]]
    caption: str = ""
    code: tuple[str, ...] = ()
    folded: bool = False


@dataclass
class Figure:
    """A PNG figure with the caption the report shows under it (Markdown prose)."""

    name: str
    png: bytes
    caption: str


@dataclass
class Section:
    """One part of the report: what it compares, the numbers, and the counts for summary.json.

    ``text`` holds Markdown paragraphs (``code``, lists, links); a paragraph indented by four
    spaces is shown as preformatted text.
    """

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


#: characters that Markdown would read as markup inside a table cell of plain values
_MD_SPECIAL = re.compile(r"([\\`*_\[\]<>#|~])")


def _cell(value: object, code: bool) -> str:
    text = " ".join(_fmt(value).split())
    if not text:
        return ""
    if code:
        fence = "`" * (max((len(m) for m in re.findall(r"`+", text)), default=0) + 1)
        pad = " " if text.startswith("`") or text.endswith("`") else ""
        return f"{fence}{pad}{text.replace('|', chr(92) + '|')}{pad}{fence}"
    return _MD_SPECIAL.sub(r"\\\1", text)


def _markdown_table(table: Table, limit: int = 80) -> list[str]:
    """A GFM table (caption above it, the CSV beside it); past ``limit`` rows, the CSV has the rest."""
    csv_link = f"[tables/{table.name}.csv](tables/{table.name}.csv)"
    head = [_cell(c, False) for c in table.columns]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    code = [c in table.code for c in table.columns]
    for row in table.rows[:limit]:
        lines.append("| " + " | ".join(_cell(v, k) for v, k in zip(row, code)) + " |")
    if len(table.rows) > limit:
        lines += ["", f"The first {limit} of {len(table.rows)} rows; all of them in {csv_link}."]
    caption = table.caption or table.name
    if table.folded:
        return [f"<details><summary>{html.escape(caption)} ({len(table.rows)} rows, "
                f"tables/{html.escape(table.name)}.csv)</summary>", "", *lines, "", "</details>"]
    return [f"**{caption}** ({csv_link})", "", *lines]


def _paragraph(text: str) -> list[str]:
    if text.startswith("    "):
        return ["```text", textwrap.dedent(text).rstrip("\n"), "```"]
    return [textwrap.dedent(text).strip("\n")]


def render_markdown(title: str, sections: list[Section], embed_figures: bool = False) -> str:
    """The whole report as Markdown: figures linked as ``figures/<name>.png``, or embedded as
    data URIs when ``embed_figures`` (the source of the standalone HTML page)."""
    out = [f"# {title}", ""]
    out += [f"- [{s.title}](#{s.key})" for s in sections] + [""]
    for s in sections:
        out += [f'<a id="{s.key}"></a>', "", f"## {s.title}", ""]
        for para in s.text:
            out += _paragraph(para) + [""]
        for t in s.tables:
            out += _markdown_table(t) + [""]
        for f in s.figures:
            src = (f"data:image/png;base64,{base64.b64encode(f.png).decode('ascii')}"
                   if embed_figures else f"figures/{f.name}.png")
            alt = re.sub(r"[\[\]`*_]", "", f.caption)
            out += [f"![{alt}]({src})", "", f"*{f.caption}*", ""]
    return "\n".join(out)


_STYLE = """
body{font-family:system-ui,sans-serif;max-width:78em;margin:auto;padding:1em 2em;line-height:1.45}
h2{border-bottom:1px solid #ccc;padding-top:.5em}
table{border-collapse:collapse;margin:.5em 0 1.5em;font-size:88%}
th{background:#eee;position:sticky;top:0}
td,th{border:1px solid #bbb;padding:3px 7px;vertical-align:top;text-align:left}
td{max-width:48em;overflow-wrap:break-word}
td code{white-space:pre-wrap}
code{font-size:92%;background:#f4f4f4;padding:0 2px}
pre{background:#f4f4f4;padding:.5em;overflow-x:auto}
img{max-width:100%;border:1px solid #eee}
details{margin:.5em 0 1em}summary{cursor:pointer;font-weight:600}
p>em:only-child{color:#333}
"""


def render_html(title: str, sections: list[Section]) -> str:
    """A standalone HTML page: the Markdown report rendered by markdown-it-py (CommonMark with
    GFM tables), figures embedded as data URIs."""
    from markdown_it import MarkdownIt

    body = MarkdownIt("commonmark", {"html": True}).enable("table").render(
        render_markdown(title, sections, embed_figures=True))
    return ("<!DOCTYPE html>\n<html lang='en'><head><meta charset='utf-8'>"
            f"<title>{html.escape(title)}</title><style>{_STYLE}</style></head>\n<body>\n"
            + body + "</body></html>\n")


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
