"""Figures of a mat solve (matplotlib, Agg): a plan view and the row and column profiles.

Left: the plan, each module a rectangle coloured by its heave (positive down, colour bar), each
connector a bar on the shared edge coloured by the state of its bending (pin grey, locked at the
positive stop red, at the negative stop blue; rigid connectors black) with a dot in the middle
when its twist is locked.  Right, top: the heave along every row (against x); right, bottom:
along every column (against y), as the thesis's figures 5.34-5.49 show the experiments.
"""
from __future__ import annotations

import io

import numpy as np

from pontoon.model.mat import ROW, Mat
from pontoon.model.results import MatResult
from pontoon.model.structure import Kind

STATE_COLOURS = {-1: "tab:blue", 0: "0.6", 1: "tab:red"}


def mat_png(mat: Mat, result: MatResult, title: str = "", dpi: int = 120) -> bytes:
    """The figure as PNG bytes (see the module docstring)."""
    import matplotlib
    matplotlib.use("Agg")
    from matplotlib.cm import ScalarMappable
    from matplotlib.colors import Normalize
    from matplotlib.figure import Figure
    from matplotlib.patches import Rectangle

    f = result.final
    x, y = mat.centres()
    fig = Figure(figsize=(12, 5.5))
    grid = fig.add_gridspec(2, 2, width_ratios=[1.3, 1])
    plan = fig.add_subplot(grid[:, 0])
    top, bottom = fig.add_subplot(grid[0, 1]), fig.add_subplot(grid[1, 1])
    lo, hi = float(f.heave.min()), float(f.heave.max())
    norm = Normalize(lo, hi if hi > lo else lo + 1e-12)
    cmap = matplotlib.colormaps["viridis"]
    for m in range(mat.n):
        L, b = mat.length[m], mat.breadth[m]
        plan.add_patch(Rectangle((x[m] - L / 2, y[m] - b / 2), L, b,
                                 facecolor=cmap(norm(f.heave[m])), edgecolor="white", lw=0.5))
        if mat.n <= 60:
            plan.text(x[m], y[m], str(m + 1), ha="center", va="center", fontsize=7, color="w")
    e = mat.edges
    arms = mat.arms()
    for k in range(e.size):
        a = e.a[k]
        if e.direction[k] == ROW:
            px, py = x[a] + arms[k, 0], y[a]
            half = mat.breadth[a] / 2
            seg = ([px, px], [py - half * 0.8, py + half * 0.8])
        else:
            px, py = x[a], y[a] + arms[k, 0]
            half = mat.length[a] / 2
            seg = ([px - half * 0.8, px + half * 0.8], [py, py])
        rigid = e.kind[k] == Kind.RIGID
        colour = "k" if rigid else STATE_COLOURS[int(f.states[2 * k])]
        plan.plot(*seg, color=colour, lw=3 if (rigid or f.states[2 * k]) else 1.5,
                  solid_capstyle="butt")
        if not rigid and f.states[2 * k + 1]:
            plan.plot(px, py, "o", ms=4, color=STATE_COLOURS[int(f.states[2 * k + 1])])
    plan.set_aspect("equal")
    plan.autoscale_view()
    plan.invert_yaxis()
    plan.set_xlabel("x (along the rows)")
    plan.set_ylabel("y (across the rows)")
    plan.set_title("plan: heave (colour), connector states (red +, blue -, grey pin, black rigid)",
                   fontsize=9)
    fig.colorbar(ScalarMappable(norm, cmap), ax=plan, label="heave (positive down)", shrink=0.8)
    grid_index = mat.index()
    for r in range(mat.rows):
        ms = grid_index[r][grid_index[r] >= 0]
        top.plot(x[ms], f.heave[ms], "o-", ms=3, label=f"row {r + 1}")
    for c in range(mat.columns):
        ms = grid_index[:, c][grid_index[:, c] >= 0]
        bottom.plot(y[ms], f.heave[ms], "o-", ms=3, label=f"column {c + 1}")
    for ax, what in ((top, "x"), (bottom, "y")):
        ax.invert_yaxis()
        ax.set_xlabel(what)
        ax.set_ylabel("heave (down)")
        ax.grid(alpha=0.3)
        if (mat.rows if ax is top else mat.columns) <= 10:
            ax.legend(fontsize=7, ncol=2)
    top.set_title("row profiles", fontsize=9)
    bottom.set_title("column profiles", fontsize=9)
    fig.suptitle(title or f"{mat.rows} x {mat.columns} mat, {len(result.events)} events",
                 fontsize=11)
    fig.tight_layout()
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=dpi)
    return buf.getvalue()
