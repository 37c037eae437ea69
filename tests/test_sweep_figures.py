"""The sweep's figures: 15 curves that can be told apart (issue 14, figure 4.17), the mirror
difference that is zero exactly for mirror images, and figures that are readable PNGs."""
from __future__ import annotations

import io

import numpy as np

from pontoon.sweep import figures


def test_fifteen_styles_differ_in_colour_and_in_marker_and_line_style():
    st = figures.styles(15)
    colours = {tuple(np.round(s["color"], 6)) for s in st}
    assert len(colours) == 15
    assert len({(s["marker"], s["linestyle"]) for s in st}) == 15
    assert len({s["marker"] for s in st}) == 15


def test_mirror_difference_is_zero_for_mirror_images_and_shows_a_planted_asymmetry():
    rng = np.random.default_rng(0)
    half = [rng.normal(size=16) for _ in range(15)]
    shapes = [half[k] if k <= 7 else half[14 - k][::-1] for k in range(15)]
    shapes[7] = (shapes[7] + shapes[7][::-1]) / 2          # the middle unit is its own mirror
    assert max(np.abs(d).max() for d in figures.mirror_differences(shapes)) < 1e-15
    shapes[14] = shapes[14].copy()
    shapes[14][15] += 0.0033                               # unit 15's end sinks 3.3 mm further
    d = figures.mirror_differences(shapes)
    assert np.isclose(d[0][0], -0.0033) and np.isclose(d[14][15], 0.0033)
    assert np.abs(d[0][1:]).max() < 1e-15


def test_figures_are_pngs():
    from PIL import Image

    x = np.arange(16) * 12.0
    shapes = [np.sin(x / 30 + k) for k in range(15)]
    for data in (figures.shapes_figure(x, shapes, [str(k) for k in range(15)], "t"),
                 figures.mirror_figure(x, shapes, "t")):
        with Image.open(io.BytesIO(data)) as im:
            assert im.format == "PNG" and im.size[0] > 300
