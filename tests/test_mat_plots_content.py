"""What the mat figure of ``pontoon solve --plot`` shows (pontoon.io.mat_plots, its module
docstring): every module a rectangle at its place in the plan, coloured by its heave on the colour
bar's scale; every connector a bar on the shared edge, black when rigid, else red / blue / grey by
the state of its bending, with a dot when its twist is locked; the heave along each row and each
column in the panels on the right; the labels and titles a reader goes by.  Read from the Figure
that mat_png saves; the places are counted by hand from the mat's lengths, breadths and gap.

Look settings no document fixes (line widths, marker and font sizes, the grid's shade, the bar's
0.8 of the edge, the figure size) are not pinned."""
from __future__ import annotations

import numpy as np
import pytest

pytest.importorskip("matplotlib")

from matplotlib.colors import to_rgba  # noqa: E402

from pontoon.io.mat_plots import mat_png  # noqa: E402
from pontoon.model import Module  # noqa: E402
from pontoon.model.mat import ROW, Mat, MatConnection  # noqa: E402
from pontoon.model.mat_loads import MatLoads  # noqa: E402
from pontoon.solver import solve  # noqa: E402

L, B, GAP = 0.6, 0.28, 0.05
# module centres counted from the docstring of Mat.centres: lengths and gaps add up from 0
X = [L / 2, L + GAP + L / 2, 2 * (L + GAP) + L / 2]          # 0.3, 0.95, 1.6
Y = [B / 2, B + GAP + B / 2]                                   # 0.14, 0.47


def _figure(monkeypatch, mat, result, **kw):
    """The Figure mat_png saves, kept and not rendered (the test reads its artists, not pixels;
    tests/test_mat_case.py checks the PNG itself)."""
    from matplotlib.figure import Figure
    kept = []
    monkeypatch.setattr(Figure, "savefig", lambda self, buf, **k: (kept.append(self), buf.write(b"png"))[1])
    assert mat_png(mat, result, **kw) == b"png"
    fig, = kept
    axes = [a for a in fig.axes if a.get_label() != "<colorbar>"]
    bars = [a for a in fig.axes if a.get_label() == "<colorbar>"]
    return fig, axes, bars


@pytest.fixture(scope="module")
def solved():
    """2 x 3, hinged-rigid both ways (twist too), module 1 - 4 rigid; uneven loads and roll
    moments lock bendings at both stops and two twists."""
    c = MatConnection("hinged-rigid", lock_positive=0.004, twist_lock_positive=0.003)
    mat = Mat.grid(2, 3, Module(L, B, 0.2, 0.03), c, c, {(0, 3): MatConnection("rigid")},
                   loads=MatLoads(6, force=[30, -40, 30, 0, 0, 0], roll_moment=[0, 2.0, 0, 0, -1.5, 0]),
                   gap=GAP)
    result = solve(mat)
    with pytest.MonkeyPatch.context() as mp:
        fig, axes, bars = _figure(mp, mat, result)
    return mat, result, fig, axes, bars


def _hue(colour) -> str:
    r, g, b, _ = to_rgba(colour)
    if r == g == b:
        return "black" if r == 0 else "grey"
    return "red" if r > max(g, b) else "blue" if b > max(r, g) else "other"


def test_each_module_is_a_rectangle_at_its_place_numbered_and_coloured_by_its_heave(solved):
    mat, result, fig, (plan, top, bottom), _ = solved
    rects = plan.patches
    assert len(rects) == 6
    for k, rect in enumerate(rects):              # row-major from 1: module k+1 at (k // 3, k % 3)
        x, y = X[k % 3], Y[k // 3]
        assert rect.get_xy() == pytest.approx((x - L / 2, y - B / 2))
        assert (rect.get_width(), rect.get_height()) == pytest.approx((L, B))
    texts = [(t.get_text(), *t.get_position()) for t in plan.texts]
    assert [t[0] for t in texts] == ["1", "2", "3", "4", "5", "6"]
    assert np.ravel([t[1:] for t in texts]) == pytest.approx(np.ravel([(X[k % 3], Y[k // 3]) for k in range(6)]))
    heave = result.final.heave
    import matplotlib
    viridis = matplotlib.colormaps["viridis"]
    assert rects[int(np.argmax(heave))].get_facecolor() == pytest.approx(viridis(1.0))
    assert rects[int(np.argmin(heave))].get_facecolor() == pytest.approx(viridis(0.0))
    middle = np.argsort(heave)[2]
    assert rects[middle].get_facecolor() != pytest.approx(viridis(0.0))
    assert rects[middle].get_facecolor() != pytest.approx(viridis(1.0))


def test_each_connector_is_a_bar_on_the_shared_edge_in_its_state_s_colour(solved):
    mat, result, fig, (plan, top, bottom), _ = solved
    states = result.final.states
    e = mat.edges
    bending = [int(states[2 * k]) for k in range(e.size)]
    twist = [int(states[2 * k + 1]) for k in range(e.size)]
    rigid = [k for k in range(e.size) if e.kind[k] == e.kind[1] and k == 1]
    assert {-1, 0, 1} <= {b for k, b in enumerate(bending) if k not in rigid}   # the data tell apart
    assert sum(1 for k, t in enumerate(twist) if t and k not in rigid) == 2
    lines = [ln for ln in plan.get_lines() if len(ln.get_xdata()) == 2]
    dots = [ln for ln in plan.get_lines() if len(ln.get_xdata()) == 1]
    assert len(lines) == e.size == 7
    for k, ln in enumerate(lines):
        a, b = int(e.a[k]), int(e.b[k])
        xa, ya, xb, yb = X[a % 3], Y[a // 3], X[b % 3], Y[b // 3]
        xs, ys = ln.get_xdata(), ln.get_ydata()
        if e.direction[k] == ROW:                  # across the gap between (r, c) and (r, c+1)
            assert list(xs) == pytest.approx([(xa + xb) / 2] * 2) and np.mean(ys) == pytest.approx(ya)
            assert B / 2 < ys[1] - ys[0] <= B        # on the shared edge, which is B long
        else:
            assert list(ys) == pytest.approx([(ya + yb) / 2] * 2) and np.mean(xs) == pytest.approx(xa)
            assert L / 2 < xs[1] - xs[0] <= L        # the shared edge is L long
        want = "black" if k in rigid else {1: "red", -1: "blue", 0: "grey"}[bending[k]]
        assert _hue(ln.get_color()) == want, k
    twisted = [k for k in range(e.size) if twist[k] and k not in rigid]
    assert len(dots) == len(twisted)
    for k, dot in zip(twisted, dots):
        line = lines[k]
        assert (dot.get_xdata()[0], dot.get_ydata()[0]) == pytest.approx(
            (np.mean(line.get_xdata()), np.mean(line.get_ydata())))
        assert _hue(dot.get_color()) == {1: "red", -1: "blue"}[twist[k]]


def test_the_profiles_are_the_heave_along_every_row_and_every_column(solved):
    mat, result, fig, (plan, top, bottom), bars = solved
    heave = result.final.heave
    rows = top.get_lines()
    assert [ln.get_label() for ln in rows] == ["row 1", "row 2"]
    for r, ln in enumerate(rows):
        assert list(ln.get_xdata()) == pytest.approx(X)
        assert list(ln.get_ydata()) == pytest.approx(heave[3 * r:3 * r + 3])
    columns = bottom.get_lines()
    assert [ln.get_label() for ln in columns] == ["column 1", "column 2", "column 3"]
    for c, ln in enumerate(columns):
        assert list(ln.get_xdata()) == pytest.approx(Y)
        assert list(ln.get_ydata()) == pytest.approx([heave[c], heave[c + 3]])
    for ax, what in ((top, "x"), (bottom, "y")):
        assert (ax.get_xlabel(), ax.get_ylabel()) == (what, "heave (down)")
        assert ax.yaxis_inverted() and not ax.xaxis_inverted()       # positive down, drawn down
        assert [t.get_text() for t in ax.get_legend().get_texts()] == [ln.get_label() for ln in ax.get_lines()]
    assert (top.get_title(), bottom.get_title()) == ("row profiles", "column profiles")
    assert (plan.get_xlabel(), plan.get_ylabel()) == ("x (along the rows)", "y (across the rows)")
    assert plan.yaxis_inverted() and plan.get_aspect() == 1.0
    assert plan.get_title() == ("plan: heave (colour), connector states (red +, blue -, grey pin, "
                                "black rigid)")
    bar, = bars
    assert bar.get_ylabel() == "heave (positive down)"
    assert bar.get_ylim() == pytest.approx((heave.min(), heave.max()))
    assert fig._suptitle.get_text() == f"2 x 3 mat, {len(result.events)} events"
    assert len(result.events) > 1


def _unloaded(rows: int, columns: int):
    """A hinged mat and a stand-in result of it at rest (mat_png reads final.heave, final.states
    and events only): no solve, so that large mats cost only their drawing."""
    from types import SimpleNamespace
    mat = Mat.grid(rows, columns, Module(L, B, 0.2, 0.03), MatConnection("hinged"),
                   MatConnection("hinged"), gap=GAP)
    final = SimpleNamespace(heave=np.zeros(mat.n), states=np.zeros(2 * mat.edges.size, int))
    return mat, SimpleNamespace(final=final, events=[])


def test_a_title_given_replaces_the_default_and_a_large_mat_drops_numbers_and_long_legends(monkeypatch):
    """Module numbers up to 60 modules, a panel's legend up to 10 lines (each boundary from both
    sides); every heave equal gives a colour scale of width 0 that still draws."""
    fig, (plan, top, bottom), _ = _figure(monkeypatch, *_unloaded(11, 6), title="my mat")
    assert fig._suptitle.get_text() == "my mat"
    assert len(plan.texts) == 0 and len(plan.patches) == 66          # 66 > 60 modules
    assert len(top.get_lines()) == 11 and top.get_legend() is None   # 11 rows > 10
    assert [t.get_text() for t in bottom.get_legend().get_texts()] == [f"column {c}" for c in range(1, 7)]
    fig, (plan, top, bottom), _ = _figure(monkeypatch, *_unloaded(10, 6))
    assert len(plan.texts) == 60 and len(top.get_legend().get_texts()) == 10
    assert fig._suptitle.get_text() == "10 x 6 mat, 0 events"
    fig, (plan, top, bottom), _ = _figure(monkeypatch, *_unloaded(1, 11))
    assert len(bottom.get_lines()) == 11 and bottom.get_legend() is None    # 11 columns > 10
    assert [t.get_text() for t in top.get_legend().get_texts()] == ["row 1"]
