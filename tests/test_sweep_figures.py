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


# --- what each figure shows, read back from the matplotlib Figure (its axes, lines, bars, labels)
from types import SimpleNamespace  # noqa: E402

import pytest  # noqa: E402

from tests.figure_recorder import record_figures  # noqa: E402


@pytest.fixture
def drawn(monkeypatch):
    """The Figures the functions draw, kept instead of turned into PNG bytes."""
    return record_figures(monkeypatch, figures, "_png", b"png")


def _data_lines(ax):
    return [ln for ln in ax.get_lines() if len(ln.get_xdata()) > 2]


def test_the_envelope_figure_shows_both_envelopes_the_moment_and_the_case_count(drawn):
    x = np.array([0.0, 0.6, 1.2, 1.8])
    env = SimpleNamespace(x=x, displacement_max=np.array([0.01, 0.03, 0.02, 0.0]),
                          displacement_min=np.array([-0.01, 0.0, -0.02, -0.005]),
                          moment_abs_max=np.array([0.0, 5.0, 7.0, 0.0]), cases=40, failed=0)
    assert figures.envelope_figure(env, unit="mm", force="(N m)") == b"png"
    (fig,) = drawn
    a, b = fig.axes
    down, up = _data_lines(a)
    assert np.array_equal(down.get_xdata(), x) and np.array_equal(down.get_ydata(), env.displacement_max)
    assert np.array_equal(up.get_ydata(), env.displacement_min)
    assert [t.get_text() for t in a.get_legend().get_texts()] == ["largest displacement (down)",
                                                                   "largest uplift"]
    assert a.yaxis_inverted() and a.get_ylabel() == "joint displacement (mm, + down)"
    assert a.get_title() == "Envelope over 40 cases"
    (moment,) = _data_lines(b)
    assert np.array_equal(moment.get_ydata(), env.moment_abs_max)
    assert b.get_ylabel() == "largest |joint moment| (N m)"
    assert b.get_xlabel() == "position along the structure (mm)"
    env.failed = 3
    figures.envelope_figure(env)
    assert drawn[1].axes[0].get_title() == "Envelope over 40 cases (3 failed)"
    assert drawn[1].axes[1].get_ylabel() == "largest |joint moment|"   # no force unit given


def test_the_lock_figure_shows_two_bars_per_hinged_rigid_joint(drawn):
    mask = np.array([False, True, False, True, True])
    env = SimpleNamespace(p_lock=np.array([0, 0.5, 0, 0.25, 1.0]),
                          p_locked_end=np.array([0, 0.4, 0, 0.0, 0.75]), cases=20)
    figures.lock_figure(env, mask)
    (a,) = drawn[0].axes
    bars = a.patches
    assert len(bars) == 6                                   # joints 2, 4, 5, twice each
    path = [(round(p.get_x() + p.get_width() / 2, 9), p.get_height()) for p in bars[:3]]
    end = [(round(p.get_x() + p.get_width() / 2, 9), p.get_height()) for p in bars[3:]]
    assert path == [(1.8, 0.5), (3.8, 0.25), (4.8, 1.0)]    # left of each joint number
    assert end == [(2.2, 0.4), (4.2, 0.0), (5.2, 0.75)]     # right of it
    assert list(a.get_xticks()) == [2, 4, 5] and a.get_ylim() == (0, 1.05)
    assert [t.get_text() for t in a.get_legend().get_texts()] == ["locks on the load path",
                                                                   "locked at the end"]
    assert a.get_title() == "How likely each joint is to lock (20 cases)"
    assert a.get_ylabel() == "fraction of cases"
    assert a.get_xlabel() == "joint (1-based; joint 1 is the left end)"


def test_the_plan_figure_puts_each_module_s_heave_at_its_grid_place(drawn):
    mat = SimpleNamespace(row=np.array([0, 0, 1]), column=np.array([0, 2, 1]))
    env = SimpleNamespace(displacement_max=np.array([1.0, 2.0, 3.0]), cases=5)
    figures.plan_figure(env, mat)
    a = drawn[0].axes[0]
    grid = a.get_images()[0].get_array()
    assert grid.shape == (2, 3)
    assert grid[0, 0] == 1.0 and grid[0, 2] == 2.0 and grid[1, 1] == 3.0
    assert np.ma.getmaskarray(grid)[0, 1] or np.isnan(grid[0, 1])   # no module there
    assert a.get_title() == "Envelope over 5 cases: largest heave of each module"
    assert (a.get_xlabel(), a.get_ylabel()) == ("column (along x, 0-based)", "row (across y, 0-based)")
    assert drawn[0].axes[1].get_ylabel() == "largest heave (+ down)"          # the colour bar


def test_the_shapes_and_mirror_figures_draw_one_labelled_curve_per_shape_or_pair(drawn):
    x = np.arange(6) * 1.0
    shapes = [np.full(6, k + 1.0) for k in range(5)]
    figures.shapes_figure(x, shapes, ["a", "b", "c", "d", "e"], "the shapes", unit="cm")
    a = drawn[0].axes[0]
    lines = _data_lines(a)
    assert [ln.get_label() for ln in lines] == ["a", "b", "c", "d", "e"]
    assert [ln.get_ydata()[0] for ln in lines] == [1.0, 2.0, 3.0, 4.0, 5.0]
    assert a.yaxis_inverted() and a.get_title() == "the shapes"
    assert (a.get_xlabel(), a.get_ylabel()) == ("position along the structure (cm)",
                                                "joint displacement (cm, + down)")
    figures.mirror_figure(x, shapes, "asymmetry", scale=10.0, scale_unit="dm")
    a = drawn[1].axes[0]
    lines = _data_lines(a)
    # 5 positions: pairs (1, 5), (2, 4) and 3 with itself; shape k - mirror of shape 6-k
    assert [ln.get_label() for ln in lines] == ["unit 1 - mirror of unit 5", "unit 2 - mirror of unit 4",
                                                "unit 3 - its own mirror image"]
    assert [ln.get_ydata()[0] for ln in lines] == [(1 - 5) * 10.0, (2 - 4) * 10.0, 0.0]
    assert a.get_ylabel() == "difference (dm)" and a.get_title() == "asymmetry"


def test_the_envelope_band_spans_uplift_to_displacement_and_each_curve_has_its_own_style(drawn):
    """The grey band of the envelope figure runs between the two envelopes at every x; the
    shapes figure gives curve k the style styles(n)[k] (colour, marker and line style told apart,
    test above) over the x it is given; with an even number of positions every curve of the
    mirror figure is a pair, shape k minus shape n+1-k read backwards."""
    x = np.array([0.0, 0.6, 1.3, 1.8])
    env = SimpleNamespace(x=x, displacement_max=np.array([0.01, 0.03, 0.02, 0.0]),
                          displacement_min=np.array([-0.01, 0.0, -0.02, -0.005]),
                          moment_abs_max=np.array([0.0, 5.0, 7.0, 0.0]), cases=4, failed=0)
    figures.envelope_figure(env)
    a, b = drawn[0].axes
    band, = a.collections
    vertices = band.get_paths()[0].vertices
    for xi, lo, hi in zip(x, env.displacement_min, env.displacement_max):
        at = vertices[np.isclose(vertices[:, 0], xi)][:, 1]
        assert lo == pytest.approx(at.min()) and hi == pytest.approx(at.max())
    assert [list(ln.get_ydata()) for ln in a.get_lines() if len(ln.get_xdata()) == 2] == [[0, 0]]
    moment, = _data_lines(b)
    assert np.array_equal(moment.get_xdata(), x)
    shapes = [x * (k + 1) for k in range(4)]
    figures.shapes_figure(x, shapes, list("abcd"), "t")
    lines = _data_lines(drawn[1].axes[0])
    for ln, st, y in zip(lines, figures.styles(4), shapes):
        assert np.array_equal(ln.get_xdata(), x) and np.array_equal(ln.get_ydata(), y)
        assert ln.get_color() == st["color"] and ln.get_marker() == st["marker"]
        assert ln.get_linestyle() == st["linestyle"]
    rising = [np.array([0.0, 1.0, 2.0, 4.0]) * (k + 1) for k in range(4)]
    figures.mirror_figure(x, rising, "m", scale=1.0)
    lines = _data_lines(drawn[2].axes[0])
    assert [ln.get_label() for ln in lines] == ["unit 1 - mirror of unit 4", "unit 2 - mirror of unit 3"]
    assert np.array_equal(lines[0].get_ydata(), rising[0] - rising[3][::-1])
    assert np.array_equal(lines[1].get_ydata(), rising[1] - rising[2][::-1])
    assert np.array_equal(lines[0].get_xdata(), x)
    assert figures.styles(1)[0]["marker"] == "o"          # one curve: no division by zero
