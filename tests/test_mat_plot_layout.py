"""The mat figure of ``pontoon solve --plot`` (pontoon.io.mat_plots.mat_png, docs/user-guide.md):
the plan on the left (over both rows of the grid, drawn to equal aspect), the heave along the rows at the top right and
across the rows at the bottom right, each with its own line per row / column.  Read from the
Figure that mat_png saves (its savefig is wrapped to keep it).  Fresh sample seed 4207:
mat_plots.py:36 ``0 -> 1`` (the row panel drawn over the column panel) survived every test."""
from __future__ import annotations

import pytest

pytest.importorskip("matplotlib")


def test_the_mat_figure_has_the_plan_left_and_the_row_and_column_panels_right(monkeypatch):
    from matplotlib.figure import Figure

    from pontoon.io.mat_plots import mat_png
    from pontoon.model import Module
    from pontoon.model.mat import Mat, MatConnection
    from pontoon.model.mat_loads import MatLoads
    from pontoon.solver import solve
    kept = []
    save = Figure.savefig
    monkeypatch.setattr(Figure, "savefig", lambda self, *a, **k: (kept.append(self), save(self, *a, **k))[1])
    mat = Mat.grid(2, 3, Module(0.6, 0.28, 0.2, 0.03), MatConnection("hinged-rigid", lock_positive=0.01),
                   MatConnection("hinged"), loads=MatLoads(6, force=[0, 30.0, 0, 0, 0, 0]))
    png = mat_png(mat, solve(mat))
    assert png.startswith(b"\x89PNG") and len(kept) == 1
    axes = [a for a in kept[0].axes if a.get_label() != "<colorbar>"]
    plan, top, bottom = axes[:3]
    p, t, b = (a.get_position() for a in (plan, top, bottom))
    assert p.x1 < t.x0 and p.x1 < b.x0                      # the plan left of both panels
    assert b.y1 < t.y0                                      # rows above, columns below
    assert b.y0 < (p.y0 + p.y1) / 2 < t.y1                  # the plan beside both (equal aspect)
    assert [ln.get_label() for ln in top.get_lines()] == ["row 1", "row 2"]
    assert [ln.get_label() for ln in bottom.get_lines()] == ["column 1", "column 2", "column 3"]
