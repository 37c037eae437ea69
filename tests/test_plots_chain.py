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


def test_each_rigid_module_is_drawn_straight_through_its_heave_and_pitch(drawn):
    """Rigid modules (pontoon.model.shape): z(x) = z_m + theta_m (x - x_m), x_m the module's
    centre m (L + gap) + L / 2, plotted as -z; the legend names the curve, the rest line and
    each joint state once, in that order; the moment stems run from 0 to each joint's moment."""
    structure, opts = load_case(TABLE1)
    result = solve(structure, "rigid-modules")
    chain_png(structure, result, dpi=20)
    ax, bx = drawn[0].axes
    n, L, gap = structure.n, structure.modules[0].length, structure.gap
    assert gap > 0 and np.ptp(result.pitch) > 0
    shapes = [ln for ln in ax.get_lines() if ln.get_color() == "tab:blue" and ln.get_linestyle() == "-"]
    for m, ln in enumerate(shapes):
        x = ln.get_xdata()
        centre = m * (L + gap) + L / 2
        assert np.allclose(ln.get_ydata(), -(result.heave[m] + result.pitch[m] * (x - centre)),
                           rtol=1e-12, atol=1e-15)
    labels = result.final.labels()
    legend = [t.get_text() for t in ax.get_legend().get_texts()]
    assert legend == ["deflected shape", "at rest", *dict.fromkeys(labels)]
    xj = np.array([0.0] + [(j + 1) * (L + gap) - gap / 2 for j in range(n - 1)]
                  + [n * L + (n - 1) * gap])
    stems, = bx.collections
    segments = stems.get_segments()
    assert len(segments) == n + 1
    for seg, x, mu in zip(segments, xj, result.final.moment):
        assert np.allclose(seg, [[x, 0.0], [x, mu]])


def test_a_symmetric_half_of_beams_is_drawn_to_its_axis_in_the_case_s_units(drawn, tmp_path):
    """The Appendix H PONT.DAT (M0 = 1: a symmetric half; 9 joints, members of 12 m, g = 1:
    kgf): eight beam spans joined at their ends, the centre member drawn to the axis (6 m, half
    of it), each curve from the displacement of one joint to the next, the title saying half."""
    from test_pontoon_cli import APPENDIX_H_DAT

    from pontoon.io.pont_dat import read_pont_dat
    structure = read_pont_dat(APPENDIX_H_DAT)
    result = solve(structure, "beams")
    chain_png(structure, result, dpi=20)
    ax, bx = drawn[0].axes
    f = result.final
    assert ax.get_title() == f"beams: 8 modules, {len(result.events)} events (symmetric half)"
    assert ax.get_ylabel() == "displacement (m),\ndownward plotted down"
    assert bx.get_ylabel() == "joint moment (kgf m),\nsagging +"
    shapes = [ln for ln in ax.get_lines() if ln.get_color() == "tab:blue" and ln.get_linestyle() == "-"]
    assert len(shapes) == 8
    for m, ln in enumerate(shapes):
        x, y = ln.get_xdata(), ln.get_ydata()
        assert (x[0], x[-1]) == pytest.approx((12.0 * m, 12.0 * m + (6.0 if m == 7 else 12.0)))
        assert (y[0], y[-1]) == pytest.approx((-f.displacement[m], -f.displacement[m + 1]))
    xj = np.array([12.0 * j for j in range(8)] + [90.0])
    labels = f.labels()
    assert labels[-1] == "axis"
    for ln in (ln for ln in ax.get_lines() if ln.get_linestyle() == "None"):
        sel = np.array([s == ln.get_label() for s in labels])
        assert np.allclose(ln.get_xdata(), xj[sel])
        assert np.allclose(ln.get_ydata(), -f.displacement[sel])
