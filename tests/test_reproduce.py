"""``pontoon reproduce`` writes the whole report: counts in summary.json, readable PNG figures."""
from __future__ import annotations

import json
import re

import pytest

from pontoon.cli import main


@pytest.fixture(scope="module")
def report(reproduced_report):
    return reproduced_report


def test_reproduce_writes_markdown_html_summary_tables_and_figures(report):
    for name in ("report.md", "report.html", "summary.json"):
        assert (report / name).stat().st_size > 0
    assert list((report / "tables").glob("*.csv"))
    assert list((report / "figures").glob("*.png"))


def test_summary_counts_appendix_h_fields_matched_by_the_legacy_port(report):
    summary = json.loads((report / "summary.json").read_text())
    assert summary["appendix_h"]["golden_fields"] == 300
    assert summary["appendix_h"]["legacy_port_matched"] == 300


def test_summary_counts_of_the_other_sections(report):
    summary = json.loads((report / "summary.json").read_text())
    assert summary["section_4_1_10_1"]["load_factors_matched"] == 5
    assert summary["section_4_1_10_1"]["event_sets_matched"] == 6
    assert summary["errata"]["checked"] == sum(summary["errata"][k] for k in
                                               ("agrees", "text", "code", "rounding", "ocr",
                                                "undecidable"))
    assert summary["chapter3"]["rigid1_runs"] == 15
    assert summary["moving_load"]["runs"] == 15
    # the original is not mirror-symmetric (legacy/quirks/PONTOON-asymmetry.md); the clean
    # solver with derived coefficients is, to round-off of the largest deflection (~1 m)
    assert summary["moving_load"]["mirror_residual_m"] > 1e-3
    assert summary["clean_solver"]["moving_load_mirror_residual_m"] < 1e-9
    # the same 15 positions run by pontoon sweep (pontoon.sweep) agree with that
    assert summary["moving_load"]["sweep_cases"] == 15
    assert summary["moving_load"]["sweep_mirror_residual_m"] < 1e-9
    assert summary["clean_solver"]["chapter3_unlocks"] >= 1


def test_every_figure_is_a_readable_png_linked_from_the_report(report):
    from PIL import Image

    md = (report / "report.md").read_text()
    linked = set(re.findall(r"\(figures/([^)]+\.png)\)", md))
    files = {p.name for p in (report / "figures").glob("*.png")}
    assert linked == files
    for name in files:
        with Image.open(report / "figures" / name) as im:
            im.verify()
            assert im.format == "PNG"
        with Image.open(report / "figures" / name) as im:
            assert im.size[0] > 300 and im.size[1] > 200


def test_html_page_embeds_every_figure(report):
    html = (report / "report.html").read_text()
    assert html.count("data:image/png;base64,") == len(list((report / "figures").glob("*.png")))


def test_unknown_section_is_refused_with_the_choices(capsys):
    assert main(["reproduce", "--only", "nope"]) == 2
    assert "'nope' is not a section" in capsys.readouterr().err
