"""``pontoon solve --plot FILE``: the deflected shape of a chain with its joint states.

Top: every module's deflected shape (pontoon.model.shape: straight rigid modules, cubic beam
elements), drawn downward as the water sees it (displacement positive downward is plotted
down), the rest position as a thin line, each joint marked by its state (docs/results.md).
Bottom: the moment each joint carries (sagging positive).  matplotlib with the Agg backend, so
it runs without a display; the figure is returned as PNG bytes for the caller to write whole.
"""
from __future__ import annotations

import io

import numpy as np

from pontoon.model.results import Result
from pontoon.model.shape import module_shapes
from pontoon.model.structure import Structure

#: marker and colour of each joint state
STYLE = {"free end": ("o", "0.4"), "hinged": ("o", "tab:blue"), "elastic": ("s", "tab:purple"),
         "rigid": ("s", "k"), "open": ("o", "tab:green"), "locked +": ("^", "tab:red"),
         "locked -": ("v", "tab:orange"), "held +": ("^", "tab:brown"),
         "held -": ("v", "tab:brown"), "axis": ("D", "tab:cyan")}


def chain_png(structure: Structure, result: Result, title: str = "", dpi: int = 120) -> bytes:
    """The figure described in the module docstring, as PNG bytes."""
    import matplotlib
    matplotlib.use("Agg")
    from matplotlib.figure import Figure

    from pontoon.io.summary import units
    length, force = units(structure)
    shapes = module_shapes(structure, result)
    f = result.final
    fig = Figure(figsize=(10, 5.5), constrained_layout=True)
    ax, bx = fig.subplots(2, 1, sharex=True, gridspec_kw={"height_ratios": [3, 2]})
    t = np.linspace(0.0, 1.0, 17)
    z = shapes.at(t)
    x = shapes.x0[:, None] + shapes.length[:, None] * t[None, :]
    for m in range(structure.n):
        ax.plot(x[m], -z[m], color="tab:blue", lw=1.6, label="deflected shape" if m == 0 else None)
    ax.axhline(0.0, color="0.6", lw=0.8, label="at rest")
    # joint positions: the module ends (rigid modules: the hinge sits mid-gap, eq 3.20)
    xj = np.concatenate([shapes.x0, [shapes.x1[-1]]])
    zj = np.concatenate([shapes.z0, [shapes.z1[-1]]])
    if result.formulation == "rigid-modules" and structure.n > 1:
        xj[1:-1] = (shapes.x1[:-1] + shapes.x0[1:]) / 2
        zj[1:-1] = f.displacement[1:-1]
    labels = f.labels()
    for state in dict.fromkeys(labels):
        sel = np.array([s == state for s in labels])
        marker, colour = STYLE.get(state, ("x", "k"))
        ax.plot(xj[sel], -zj[sel], marker, color=colour, ms=6, ls="none", label=state)
        bx.plot(xj[sel], f.moment[sel], marker, color=colour, ms=5, ls="none")
    bx.vlines(xj, 0.0, f.moment, color="0.5", lw=1)
    bx.axhline(0.0, color="0.6", lw=0.8)
    ax.set_ylabel(f"displacement ({length}),\ndownward plotted down")
    bx.set_ylabel(f"joint moment ({force} {length}),\nsagging +")
    bx.set_xlabel(f"x along the array ({length})")
    ax.legend(fontsize=8, ncol=4, loc="best")
    ax.set_title(title or f"{result.formulation}: {structure.n} modules, "
                 f"{len(result.events)} events" + (" (symmetric half)" if structure.symmetric_half
                                                   else ""))
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=dpi)
    return buf.getvalue()
