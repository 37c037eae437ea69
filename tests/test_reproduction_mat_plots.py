"""The report's mat profiles figure (pontoon/reproduction/mat_plots.py, figures 5.34-5.49): one
panel per row (top) and per column (bottom), one curve per load, for any number of loads, one
load included.  Seed 8117's survivor mat_plots.py:26 (the mat's shape read from the second
load's heave: a one-load figure fails) is caught by the one-load case."""
from __future__ import annotations

import numpy as np
import pytest

from pontoon.reproduction import mat_plots
from tests.figure_recorder import record_figures


@pytest.mark.parametrize("loads, rows, cols", [([5.0], 2, 3), ([5.0, 10.0, 15.0], 2, 3),
                                               ([5.0, 10.0], 3, 5), ([5.0], 4, 1)])
def test_profiles_draw_a_panel_per_row_and_column_and_a_curve_per_load(monkeypatch, loads, rows, cols):
    rng = np.random.default_rng(0)
    states = [tuple(rng.normal(size=(rows, cols)) * 1e-3 for _ in range(3)) for _ in loads]
    seen = {}

    def capture(fig):
        seen["axes"] = fig.axes
        return b"\x89PNG"
    monkeypatch.setattr(mat_plots, "png", capture)
    fig = mat_plots.profiles("p", "title", "caption", loads, states, 0.6, 0.28, 0.01)
    assert (fig.name, fig.png, fig.caption) == ("p", b"\x89PNG", "caption")
    axes = seen["axes"]
    assert [a.get_title() for a in axes] == ([f"row {k}" for k in range(1, rows + 1)]
                                             + [f"column {k}" for k in range(1, cols + 1)])
    # the grid has rows x cols cells a line: a row panel spans cols of them, a column panel rows
    for p, ax in enumerate(axes):
        spec = ax.get_subplotspec()
        along = p < rows
        k = p if along else p - rows
        span = cols if along else rows
        assert spec.get_gridspec().get_geometry() == (2, rows * cols)
        assert (spec.rowspan, spec.colspan) == (range(0 if along else 1, 1 if along else 2),
                                                range(k * span, (k + 1) * span))
    assert [a.get_ylabel() for a in axes] == ["displacement (mm, + down)" if p in (0, rows) else ""
                                              for p in range(rows + cols)]
    assert [a.get_legend() is not None for a in axes] == [p == rows - 1 for p in range(rows + cols)]
    for ax in axes:
        assert [ln.get_label() for ln in ax.get_lines()] == [f"{kg:g} kg" for kg in loads]
    # row 1's first curve: one segment per module, each of the module's length
    x = axes[0].get_lines()[0].get_xdata()
    assert np.count_nonzero(np.isnan(x)) == cols
    assert np.nanmax(x) - np.nanmin(x) == pytest.approx(cols * 0.6 + (cols - 1) * 0.01)


def _recorded(monkeypatch):
    return record_figures(monkeypatch, mat_plots, returns=b"\x89PNG")


def test_profiles_draw_each_module_as_its_heave_and_slope_in_mm(monkeypatch):
    """A module of the row at centre x_c is the segment from (x_c - L/2, z - L/2 t) to
    (x_c + L/2, z + L/2 t) (mm, + down, drawn downward); across a column the roll p with b/2."""
    seen = _recorded(monkeypatch)
    L, b, gap = 0.6, 0.28, 0.01
    z = np.array([[1e-3, 2e-3, 3e-3], [4e-3, 5e-3, 6e-3]])
    t = np.array([[0.01, 0.0, -0.01], [0.02, 0.0, 0.0]])
    p = np.array([[0.0, 0.03, 0.0], [0.0, -0.03, 0.0]])
    mat_plots.profiles("p", "title", "caption", [7.0], [(z, t, p)], L, b, gap)
    (fig,) = seen
    row2, col2 = fig.axes[1], fig.axes[3]
    x, y = row2.get_lines()[0].get_xdata(), row2.get_lines()[0].get_ydata()
    for k in range(3):                        # row 2, module k: centre k (L + gap) + L/2
        centre = k * (L + gap) + L / 2
        assert x[3 * k:3 * k + 2] == pytest.approx([centre - L / 2, centre + L / 2])
        assert y[3 * k:3 * k + 2] == pytest.approx([1000 * (z[1, k] - L / 2 * t[1, k]),
                                                   1000 * (z[1, k] + L / 2 * t[1, k])])
    x, y = col2.get_lines()[0].get_xdata(), col2.get_lines()[0].get_ydata()
    for r in range(2):                        # column 2, module r: centre r (b + gap) + b/2
        centre = r * (b + gap) + b / 2
        assert x[3 * r:3 * r + 2] == pytest.approx([centre - b / 2, centre + b / 2])
        assert y[3 * r:3 * r + 2] == pytest.approx([1000 * (z[r, 1] - b / 2 * p[r, 1]),
                                                   1000 * (z[r, 1] + b / 2 * p[r, 1])])
    assert fig.axes[0].yaxis_inverted()
    assert fig.axes[0].get_ylabel() == fig.axes[2].get_ylabel() == "displacement (mm, + down)"
    assert fig.axes[0].get_xlabel() == "x along the row (m)" and col2.get_xlabel() == "y across (m)"
    assert fig._suptitle.get_text() == "title"
    assert [t.get_text() for t in fig.axes[1].get_legend().get_texts()] == ["7 kg"]


def test_plan_views_write_each_module_s_heave_in_mm_and_mark_the_load(monkeypatch):
    seen = _recorded(monkeypatch)
    a = np.array([[0.001, -0.002, 0.0], [0.0125, 0.0, 0.004]])
    f = mat_plots.plan_views("n", "Plan", "cap", [("first", a), ("second", 2 * a)], (1, 0))
    assert (f.name, f.png, f.caption) == ("n", b"\x89PNG", "cap")
    (fig,) = seen
    panels = [ax for ax in fig.axes if ax.get_title()]
    assert [ax.get_title() for ax in panels] == ["first", "second"]
    for ax, scale in zip(panels, (1, 2)):
        texts = sorted((t.get_position(), t.get_text()) for t in ax.texts)
        assert texts == sorted(((c, r), f"{1000 * scale * v:.1f}") for (r, c), v in np.ndenumerate(a))
        (im,) = ax.images
        lim = 1000 * scale * 0.0125
        assert im.get_clim() == pytest.approx((-lim, lim))
        (mark,) = ax.lines
        assert list(mark.get_xdata()) == [0] and list(mark.get_ydata()) == [1]
        assert [t.get_text() for t in ax.get_xticklabels()] == ["1", "2", "3"]
        assert [t.get_text() for t in ax.get_yticklabels()] == ["1", "2"]
        assert ax.get_xlabel() == "column (along x)" and ax.get_ylabel() == "row"
    assert fig._suptitle.get_text() == "Plan"
    bars = [ax for ax in fig.axes if not ax.get_title()]          # one colour bar per panel
    assert [ax.get_ylabel() for ax in bars] == ["heave (mm, + down)"] * 2
    mat_plots.plan_views("z", "Zero", "cap", [("zero", np.zeros((1, 2)))])
    (zero,) = [ax for ax in seen[1].axes if ax.get_title()]
    assert zero.images[0].get_clim() == (-1.0, 1.0) and not zero.lines   # no load marked


def test_mat_and_chain_draw_the_chain_under_every_row(monkeypatch):
    seen = _recorded(monkeypatch)
    x = np.array([6.0, 18.0, 30.0])
    chain = np.array([0.1, 0.2, 0.1])
    rows = np.array([[0.1, 0.2, 0.1], [0.1, 0.2, 0.1]])
    mat_plots.mat_and_chain("m", "Title", "cap", x, chain, rows)
    (fig,) = seen
    (ax,) = fig.axes
    assert [ln.get_label() for ln in ax.lines] == ["15-unit chain (rigid modules)",
                                                   "4 x 15 mat, row 1", "4 x 15 mat, row 2"]
    for ln, y in zip(ax.lines, [chain, *rows]):
        assert list(ln.get_xdata()) == list(x) and list(ln.get_ydata()) == list(y)
    assert ax.yaxis_inverted() and ax.get_ylabel() == "heave (m, + down)"
    assert ax.get_xlabel() == "unit centre x (m)" and ax.get_title() == "Title"
    assert len(ax.get_legend().get_texts()) == 3
