"""``pontoon reproduce`` writes the whole report: counts in summary.json, readable PNG figures."""
from __future__ import annotations

import json
import re
from pathlib import Path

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


def test_chapter3_heave_table_holds_vertical_equilibrium_in_every_row(report):
    """Every row of the chapter 3 heave table (RIGID1, RIGID2 at 1..15 kg; HINGE and RIGID at
    15 kg) balances the load: rho L B sum DIS(i) = V(9) = -W (the programs' convention:
    stiffness rho g L B per pontoon, the load W kg times g; legacy/cases/table1/T1PARAM gives
    L = 0.6, B = 0.28, rho = 1000), whatever the joints do; RIGID (every joint rigid) heaves
    all nine pontoons alike by -W / (9 rho L B).  Seed 8117's survivor
    reproduction/sections/chapter3.py:124 (HINGE and RIGID run at +15 kg instead of -15) breaks
    both."""
    import csv

    params = [float(x) for x in (Path(__file__).resolve().parents[1] / "legacy" / "cases" /
                                 "table1" / "T1PARAM").read_text().split()]
    L, B, rho = params[0], params[1], params[9]
    with open(report / "tables" / "chapter3_heave.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    assert [r["program"] for r in rows] == ["RIGID1"] * 15 + ["RIGID2"] * 15 + ["HINGE", "RIGID"]
    for r in rows:
        dis = [float(r[f"DIS({i})"]) for i in range(1, 10)]
        w = float(r["load kg"])
        # each DIS is printed to 6 decimals: nine roundings of at most 5e-7 m
        assert rho * L * B * sum(dis) == pytest.approx(-w, abs=rho * L * B * 9 * 5e-7), r
    rigid = [float(rows[-1][f"DIS({i})"]) for i in range(1, 10)]
    assert rigid == pytest.approx([-15 / (9 * rho * L * B)] * 9, abs=5e-7)
