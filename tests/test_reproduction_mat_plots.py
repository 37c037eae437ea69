"""The report's mat profiles figure (pontoon/reproduction/mat_plots.py, figures 5.34-5.49): one
panel per row (top) and per column (bottom), one curve per load, for any number of loads, one
load included.  Seed 8117's survivor mat_plots.py:26 (the mat's shape read from the second
load's heave: a one-load figure fails) is caught by the one-load case."""
from __future__ import annotations

import numpy as np
import pytest

from pontoon.reproduction import mat_plots


@pytest.mark.parametrize("loads", [[5.0], [5.0, 10.0, 15.0]])
def test_profiles_draw_a_panel_per_row_and_column_and_a_curve_per_load(monkeypatch, loads):
    rows, cols = 2, 3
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
    assert [a.get_title() for a in axes] == ["row 1", "row 2", "column 1", "column 2", "column 3"]
    for ax in axes:
        assert [ln.get_label() for ln in ax.get_lines()] == [f"{kg:g} kg" for kg in loads]
    # row 1's first curve: one segment per module, each of the module's length
    x = axes[0].get_lines()[0].get_xdata()
    assert np.count_nonzero(np.isnan(x)) == cols
    assert np.nanmax(x) - np.nanmin(x) == pytest.approx(cols * 0.6 + (cols - 1) * 0.01)
