"""The report page as a reader sees it: ``report.html`` parsed (no raw Markdown left, every image
loads, every table has its header, lists are lists) and, where Chromium is installed, rendered by
headless Chromium to a screenshot that is checked for being a page and not a blank.

The renderer is checked twice: on a small report that holds every kind of markup the sections use
(fast, and the place where a rendering error shows first), and on the real ``pontoon reproduce``
page (the session fixture of tests/conftest.py, shared with tests/test_reproduce.py).
"""
from __future__ import annotations

import base64
import io
import os
import shutil
import subprocess
import tempfile
from html.parser import HTMLParser
from pathlib import Path

import pytest

from pontoon.reproduction.report import Figure, Section, Table, render_html, render_markdown

ROOT = Path(__file__).resolve().parents[1]
PNG_MAGIC = b"\x89PNG\r\n\x1a\n"
CHROMIUM_FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                  "--disable-background-networking", "--disable-component-update", "--disable-sync"]


class Page(HTMLParser):
    """What a reader sees: the text outside code (with the tag it is in), images, tables, lists."""

    def __init__(self) -> None:
        super().__init__(convert_charrefs=True)
        self.stack: list[str] = []
        self.prose: list[tuple[str, str]] = []     # (enclosing tag, text) outside <code>/<pre>
        self.images: list[str] = []
        self.tables: list[dict] = []
        self.lists: list[int] = []                 # number of <li> in each <ul>/<ol>
        self.ids: set[str] = set()
        self.links: list[str] = []

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if "id" in a:
            self.ids.add(a["id"])
        if tag == "img":
            self.images.append(a.get("src", ""))
            return
        if tag == "a" and "href" in a:
            self.links.append(a["href"])
        if tag == "table":
            self.tables.append({"head": [], "rows": [], "in_head": False})
        elif tag == "thead" and self.tables:
            self.tables[-1]["in_head"] = True
        elif tag == "tr" and self.tables:
            t = self.tables[-1]
            (t["head"] if t["in_head"] else t["rows"]).append([])
        elif tag in ("th", "td") and self.tables:
            t = self.tables[-1]
            rows = t["head"] if t["in_head"] else t["rows"]
            if rows:
                rows[-1].append(tag)
        elif tag in ("ul", "ol"):
            self.lists.append(0)
        elif tag == "li" and self.lists:
            self.lists[-1] += 1
        if tag not in ("br", "hr", "meta", "input"):
            self.stack.append(tag)

    def handle_endtag(self, tag):
        if tag == "thead" and self.tables:
            self.tables[-1]["in_head"] = False
        while self.stack:
            if self.stack.pop() == tag:
                break

    def handle_data(self, data):
        if data.strip() and not {"code", "pre", "style", "title"} & set(self.stack):
            self.prose.append((self.stack[-1] if self.stack else "", data))


def parse(html: str) -> Page:
    page = Page()
    page.feed(html)
    page.close()
    return page


def raw_markup(page: Page) -> list[str]:
    """Pieces of Markdown a reader would see as such: backticks, ``**``, table rules, link syntax."""
    bad = []
    for tag, text in page.prose:
        for mark in ("`", "**", "|---", "---|", "](", "\\|", "<a id", "<details"):
            if mark in text:
                bad.append(f"{mark!r} in <{tag}>: {text.strip()[:80]!r}")
    return bad


def image_problems(page: Page, folder: Path | None) -> list[str]:
    """Every <img> must load: an embedded PNG, or a file beside the page that is a PNG."""
    from PIL import Image

    bad = []
    for src in page.images:
        if src.startswith("data:image/png;base64,"):
            data = base64.b64decode(src.split(",", 1)[1], validate=True)
        elif folder is not None and (folder / src).is_file():
            data = (folder / src).read_bytes()
        else:
            bad.append(f"{src[:60]!r} does not load")
            continue
        if not data.startswith(PNG_MAGIC):
            bad.append(f"{src[:60]!r} is not a PNG")
            continue
        with Image.open(io.BytesIO(data)) as im:
            im.verify()
    return bad


def table_problems(page: Page) -> list[str]:
    """Every table has one header row of <th>, and every body row as many cells as the header."""
    bad = []
    for k, t in enumerate(page.tables):
        if len(t["head"]) != 1 or not t["head"][0] or set(t["head"][0]) != {"th"}:
            bad.append(f"table {k + 1} has no header row")
            continue
        width = len(t["head"][0])
        bad += [f"table {k + 1} row {r + 1} has {len(row)} cells for {width} columns"
                for r, row in enumerate(t["rows"]) if len(row) != width]
    return bad


def _png(width: int = 40, height: int = 30) -> bytes:
    from PIL import Image

    buf = io.BytesIO()
    Image.new("RGB", (width, height), (200, 30, 30)).save(buf, format="PNG")
    return buf.getvalue()


@pytest.fixture(scope="module")
def sample() -> list[Section]:
    """Every kind of markup the sections use, including cells that look like Markdown."""
    s = Section("one", "A section with `code` in its title")
    s.text += ["Runs ``legacy.pontoon --masks appendix-h`` on `PONT.DAT` (see "
               "[the quirks](legacy/QUIRKS.md)); 2*3 = 6 and a_b_c stay as typed.",
               "What it compares:\n\n- Appendix H, field by field\n- section 4.1.10.1\n"
               "- the chapter 3 case",
               "    R      = .1074984088234942\n    joints = 9"]
    s.tables.append(Table("formulas", ["line", "printed", "derived", "evidence"],
                          [[329, "K(J1 + 2, 4) + .01524 * KK(I) * L", "16*K*L/105", "a | b, *one* _two_ 3*4"],
                           [421, "EI*4/L**2", "4*EI/L", "[bracketed] and <tag> and \\ and #"]],
                          "Printed against derived (the **caption** may use Markdown)",
                          code=("printed", "derived")))
    s.tables.append(Table("long", ["k", "value"], [[k, k / 7] for k in range(100)],
                          "A long folded table", folded=True))
    s.figures.append(Figure("red", _png(), "A red figure, `figures/red.png`, 12 m * 3"))
    return [s, Section("two", "Second", text=["Nothing else."])]


def test_sample_page_has_no_raw_markup_and_every_piece_is_rendered(sample):
    page = parse(render_html("Title", sample))
    assert raw_markup(page) == []
    assert image_problems(page, None) == []
    assert table_problems(page) == []
    assert len(page.images) == 1
    assert len(page.tables) == 2
    assert {"one", "two"} <= page.ids                    # the contents list's anchors exist
    assert [n for n in page.lists if n == 3]             # the bullet list is a list of 3 items
    texts = " ".join(t for _, t in page.prose)
    assert "2*3 = 6 and a_b_c stay as typed" in texts    # prose is not read as emphasis
    assert "a | b, *one* _two_ 3*4" in texts             # a cell's text is shown as typed


def test_sample_cells_keep_their_text_exactly(sample):
    html = render_html("Title", sample)
    assert "<code>K(J1 + 2, 4) + .01524 * KK(I) * L</code>" in html
    assert "<code>EI*4/L**2</code>" in html
    assert "<td>a | b, *one* _two_ 3*4</td>" in html
    assert "<td>[bracketed] and &lt;tag&gt; and \\ and #</td>" in html
    assert "<details>" in html and "(100 rows, tables/long.csv)" in html
    assert "<pre><code class=\"language-text\">R      = .1074984088234942" in html


def test_sample_markdown_links_figures_and_tables_beside_it(sample):
    md = render_markdown("Title", sample)
    assert "![A red figure, figures/red.png, 12 m  3](figures/red.png)" in md
    assert "[tables/formulas.csv](tables/formulas.csv)" in md
    assert "data:image/png" not in md


def test_a_hand_escaped_page_is_caught(sample):
    """The checks can fail: the former hand-written page (html.escape of the Markdown text)."""
    import html as h

    s = sample[0]
    page = parse("<html><body>" + "".join(f"<p>{h.escape(p)}</p>" for p in s.text)
                 + "<table><tr><td>1</td></tr></table><img src='figures/none.png'></body></html>")
    assert raw_markup(page)
    assert table_problems(page) == ["table 1 has no header row"]
    assert image_problems(page, Path(tempfile.gettempdir())) == ["'figures/none.png' does not load"]


def test_reproduced_page_has_no_raw_markup(reproduced_report):
    page = parse((reproduced_report / "report.html").read_text(encoding="utf-8"))
    assert raw_markup(page) == []


def test_reproduced_page_images_all_load(reproduced_report):
    page = parse((reproduced_report / "report.html").read_text(encoding="utf-8"))
    assert image_problems(page, reproduced_report) == []
    assert len(page.images) == len(list((reproduced_report / "figures").glob("*.png")))


def test_reproduced_page_tables_all_have_their_header(reproduced_report):
    page = parse((reproduced_report / "report.html").read_text(encoding="utf-8"))
    assert page.tables and table_problems(page) == []


def test_reproduced_page_shows_the_clean_solver_list_as_a_list(reproduced_report):
    page = parse((reproduced_report / "report.html").read_text(encoding="utf-8"))
    assert max(page.lists[1:]) >= 4        # after the contents list: the clean solver's 4 parts


def test_reproduced_markdown_links_resolve(reproduced_report):
    page = parse(render_markdown_html(reproduced_report))
    missing = [h for h in page.links if not h.startswith(("#", "http")) and
               not (reproduced_report / h).exists() and not (ROOT / h).exists()]
    assert missing == []


def render_markdown_html(folder: Path) -> str:
    from markdown_it import MarkdownIt

    return MarkdownIt("commonmark", {"html": True}).enable("table").render(
        (folder / "report.md").read_text(encoding="utf-8"))


def chromium() -> str:
    """The Chromium binary; skipped locally when it is not installed, a failure under CI."""
    path = shutil.which("chromium") or shutil.which("chromium-browser")
    if path is None:
        if os.environ.get("CI"):
            pytest.fail("chromium is not installed (the README's test command installs Debian's "
                        "chromium with apt-get); under CI the screenshot test may not be skipped")
        pytest.skip("chromium is not installed (apt-get install chromium)")
    return path


def screenshot(page: Path, out: Path, width: int = 1280, height: int = 4000) -> Path:
    with tempfile.TemporaryDirectory() as profile:
        run = subprocess.run([chromium(), *CHROMIUM_FLAGS, f"--user-data-dir={profile}",
                              f"--screenshot={out}", f"--window-size={width},{height}",
                              page.resolve().as_uri()], capture_output=True, text=True, timeout=120)
    assert out.is_file(), f"chromium wrote no screenshot: {run.stderr[-500:]}"
    return out


def test_reproduced_page_renders_in_chromium(reproduced_report, tmp_path):
    """The page as Chromium draws it: a 1280 x 4000 PNG with text and figures on it, not blank.

    The screenshot is kept beside the report (``report-screenshot.png``) for a person to look at.
    """
    from PIL import Image, ImageStat

    shot = screenshot(reproduced_report / "report.html", tmp_path / "report.png")
    with Image.open(shot) as im:
        assert im.size == (1280, 4000)
        grey = im.convert("L")
        stat = ImageStat.Stat(grey)
        assert stat.stddev[0] > 20                       # text and figures, not an empty page
        dark = sum(grey.histogram()[:128]) / (1280 * 4000)
        assert 0.005 < dark < 0.5                        # ink on white, not an error page
    shutil.copy(shot, reproduced_report.parent / "report-screenshot.png")


def test_chromium_screenshot_of_a_blank_page_is_caught(tmp_path):
    """The screenshot check can fail: an empty page gives no ink."""
    from PIL import Image, ImageStat

    blank = tmp_path / "blank.html"
    blank.write_text("<!DOCTYPE html><html><body></body></html>")
    shot = screenshot(blank, tmp_path / "blank.png", 400, 300)
    with Image.open(shot) as im:
        assert ImageStat.Stat(im.convert("L")).stddev[0] < 1


def test_reproduced_report_has_the_rows_of_the_original_under_pcbasic(reproduced_report):
    """The README's first command installs pcbasic, so the report has the original's rows: 294 of
    Appendix H's 300 fields with Appendix H's masks (README; legacy/cases/appendix_h/README.md)."""
    import json

    from conftest import require_tool

    require_tool("pcbasic")
    summary = json.loads((reproduced_report / "summary.json").read_text())["appendix_h"]
    assert summary["pcbasic_appendix_h_masks_matched"] == 294
