"""``pontoon solve --plot``'s chain figure (pontoon/io/plots.py:chain_png), read back from the
matplotlib Figure it draws: one deflected-shape curve per module, the rest line, each joint
marked at its place by its state (for rigid modules the hinge sits mid-gap, eq 3.20) at the
displacement and moment of the result, the units of the case in the axis labels, and the title
with the formulation, the module count and the event count (docs/results.md)."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from matplotlib.figure import Figure

from pontoon.io.inputs import load_case
from pontoon.io.plots import chain_png
from pontoon.solver import solve

ROOT = Path(__file__).resolve().parents[1]
TABLE1 = ROOT / "golden" / "reference" / "cases" / "table1_hinged_rigid.toml"


@pytest.fixture
def drawn(monkeypatch):
    kept = []
    real = Figure.savefig

    def keep(self, *a, **k):
        kept.append(self)
        return real(self, *a, **k)
    monkeypatch.setattr(Figure, "savefig", keep)
    return kept


def test_the_chain_figure_shows_every_module_and_joint_of_the_result(drawn):
    structure, opts = load_case(TABLE1)
    result = solve(structure, opts.get("formulation", "rigid-modules"))
    png = chain_png(structure, result)
    assert png[:8] == b"\x89PNG\r\n\x1a\n"
    (fig,) = drawn
    ax, bx = fig.axes
    n, L, gap = structure.n, structure.modules[0].length, structure.gap
    shapes = [ln for ln in ax.get_lines() if ln.get_color() == "tab:blue" and ln.get_linestyle() == "-"]
    assert len(shapes) == n and shapes[0].get_label() == "deflected shape"
    # module m spans [m (L + gap), m (L + gap) + L]
    for m, ln in enumerate(shapes):
        x = ln.get_xdata()
        assert x[0] == pytest.approx(m * (L + gap)) and x[-1] == pytest.approx(m * (L + gap) + L)
    # drawn downward: the module under the load (pontoon 5, displaced down) plots below 0, at
    # the joints' plotted depth where it meets them (its hinges, mid-gap, are beside its ends)
    down = shapes[4].get_ydata()
    assert result.final.displacement[4] > 0 and down.max() < 0
    f = result.final
    labels = f.labels()
    marks = [ln for ln in ax.get_lines() if ln.get_linestyle() == "None"]
    assert [ln.get_label() for ln in marks] == list(dict.fromkeys(labels))
    # the joints by hand: the free ends at 0 and n L + (n-1) gap, the hinges mid-gap
    xj = np.array([0.0] + [(j + 1) * (L + gap) - gap / 2 for j in range(n - 1)]
                  + [n * L + (n - 1) * gap])
    for ln in marks:
        sel = np.array([s == ln.get_label() for s in labels])
        assert np.allclose(ln.get_xdata(), xj[sel])
        if ln.get_label() != "free end":
            assert np.allclose(ln.get_ydata(), -f.displacement[sel])   # drawn downward
    moments = [ln for ln in bx.get_lines() if ln.get_linestyle() == "None"]
    assert len(moments) == len(marks)
    for ln, mk in zip(moments, marks):
        sel = np.array([s == mk.get_label() for s in labels])
        assert np.allclose(ln.get_ydata(), f.moment[sel])
    assert [ln.get_label() for ln in ax.get_lines() if ln.get_label() == "at rest"] == ["at rest"]
    assert ax.get_title() == f"rigid-modules: {n} modules, {len(result.events)} events"
    assert ax.get_ylabel() == "displacement (m),\ndownward plotted down"
    assert bx.get_ylabel() == "joint moment (N m),\nsagging +"
    assert bx.get_xlabel() == "x along the array (m)"
    assert chain_png(structure, result, title="given") and drawn[1].axes[0].get_title() == "given"
