"""pontoon/reproduction/report.py on small hand-made sections: the files write_report puts in
the folder (the layout its module docstring documents), the Markdown a table becomes (its CSV
link, the 80-row limit, the caption or the name), how a cell is spelled, the contents list."""
from __future__ import annotations

import csv
import json

from pontoon.reproduction.report import Figure, Section, Table, _cell, _fmt, render_markdown, write_report

PNG = b"\x89PNG\r\n\x1a\nnot a real image"


def _sections():
    a = Section("first", "The first part", text=["One paragraph.", "    R = 1\n    S = 2"],
                tables=[Table("small", ["x", "y"], [[1, 0.5], [2, 1 / 3]], "A caption")],
                figures=[Figure("pic", PNG, "The *caption* [1]")], summary={"b": 2, "a": 1})
    b = Section("second", "The second part",
                tables=[Table("long", ["k"], [[k] for k in range(85)]),
                        Table("fold", ["k"], [[1]], "Folded list", folded=True)])
    return [a, b]


def test_write_report_writes_the_documented_layout(tmp_path):
    out = write_report(tmp_path / "rep", "Title", _sections())
    files = sorted(p.relative_to(out).as_posix() for p in out.rglob("*") if p.is_file())
    assert files == [".pontoon-output.json", "figures/pic.png", "report.html", "report.md", "summary.json",
                     "tables/fold.csv", "tables/long.csv", "tables/small.csv"]
    assert (out / "figures" / "pic.png").read_bytes() == PNG
    with open(out / "tables" / "small.csv", newline="") as f:
        assert list(csv.reader(f)) == [["x", "y"], ["1", "0.5"], ["2", repr(1 / 3)]]
    with open(out / "tables" / "long.csv", newline="") as f:
        assert len(list(csv.reader(f))) == 86                 # every row, past the page's 80
    summary = (out / "summary.json").read_text()
    assert json.loads(summary) == {"first": {"a": 1, "b": 2}, "second": {}}
    assert summary.index('"a"') < summary.index('"b"') and summary.endswith("}\n")
    assert (out / "report.md").read_text() == render_markdown("Title", _sections())
    assert "data:image/png;base64," in (out / "report.html").read_text()


def test_markdown_has_contents_anchors_tables_and_figures_in_order():
    md = render_markdown("Title", _sections())
    lines = md.split("\n")
    assert lines[:4] == ["# Title", "", "- [The first part](#first)", "- [The second part](#second)"]
    assert md.index('<a id="first"></a>') < md.index("## The first part") < md.index('<a id="second">')
    assert "**A caption** ([tables/small.csv](tables/small.csv))" in md
    assert "| x | y |\n|---|---|\n| 1 | 0.5 |\n| 2 | 0.333333 |" in md
    assert "```text\nR = 1\nS = 2\n```" in md
    assert "![The caption 1](figures/pic.png)\n\n*The *caption* [1]*" in md
    # no caption: the table's name heads it
    assert "**long** ([tables/long.csv](tables/long.csv))" in md


def test_a_long_table_shows_80_rows_and_says_where_the_rest_are():
    md = render_markdown("T", _sections())
    body = md.split("**long**", 1)[1].split("<details>", 1)[0]
    assert body.count("\n| ") == 1 + 80                    # the header and 80 rows
    assert "| 79 |" in body and "| 80 |" not in body
    assert "The first 80 of 85 rows; all of them in [tables/long.csv](tables/long.csv)." in body
    short = render_markdown("T", [Section("s", "S", tables=[Table("t", ["k"], [[k] for k in range(80)])])])
    assert "The first 80" not in short


def test_a_folded_table_is_a_details_block_with_its_row_count():
    md = render_markdown("T", _sections())
    assert "<details><summary>Folded list (1 rows, tables/fold.csv)</summary>\n\n| k |" in md
    assert md.rstrip().endswith("</details>")


def test_cells_are_spelled_as_documented():
    assert _fmt(0.1 + 0.2) == "0.3" and _fmt(1234567.0) == "1.23457e+06" and _fmt(7) == "7"
    assert _cell("", False) == "" and _cell("  a \n b ", False) == "a b"
    assert _cell("a|b *c* _d_ [e] <f> #g ~h \\", False) == r"a\|b \*c\* \_d\_ \[e\] \<f\> \#g \~h \\"
    assert _cell("K(1) * L", True) == "`K(1) * L`"
    assert _cell("a`b", True) == "``a`b``"
    assert _cell("`a", True) == "`` `a ``" and _cell("a`", True) == "`` a` ``"
    assert _cell("`a`", True) == "`` `a` ``"
    # two runs of backticks, the longer first or last: the fence is one longer than the longest
    assert _cell("a`b``c", True) == "```a`b``c```" and _cell("a``b`c", True) == "```a``b`c```"
    assert _cell("a|b", True) == "`a\\|b`"


def test_embedded_figures_are_their_own_png_bytes_in_base64():
    """embed_figures (the HTML page's source; write_report's test sees only the prefix): each
    figure's link is the data URI of its own bytes, decoded back here."""
    import base64
    import re

    md = render_markdown("T", _sections(), embed_figures=True)
    (uri,) = re.findall(r"!\[The caption 1\]\(data:image/png;base64,([A-Za-z0-9+/=]+)\)", md)
    assert base64.b64decode(uri) == PNG
    assert "figures/pic.png" not in md


def test_an_empty_cell_is_empty_in_a_code_column_too():
    """A blank cell of a code column is no empty code span (two bare backticks on the page)."""
    assert _cell("", True) == "" and _cell(" \n ", True) == ""
    assert _cell(None, True) == "`None`"


def test_summary_json_is_indented_by_two_with_sorted_keys(tmp_path):
    """summary.json as written: the per-section counts, keys sorted, two spaces per level."""
    out = write_report(tmp_path / "rep", "Title", _sections())
    assert (out / "summary.json").read_text() == (
        '{\n  "first": {\n    "a": 1,\n    "b": 2\n  },\n  "second": {}\n}\n')


def test_png_gives_the_figure_s_png_bytes_and_closes_it():
    """report.png: the bytes of a PNG file (its signature and an IHDR chunk), and the figure
    closed afterwards, as its docstring says."""
    import matplotlib.pyplot as plt

    from pontoon.reproduction.report import png

    fig, ax = plt.subplots(figsize=(2, 1))
    ax.plot([0, 1], [0, 1])
    data = png(fig)
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and data[12:16] == b"IHDR"
    assert not plt.fignum_exists(fig.number)
