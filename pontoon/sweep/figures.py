"""Figures of a sweep (matplotlib, no display needed): envelopes, lock probability, moving load.

- ``envelope_figure``: the largest displacement (down) and uplift, and the largest |moment|,
  at each joint along the structure over every case;
- ``plan_figure``: for a mat, the largest heave of each module in plan;
- ``lock_figure``: the fraction of cases in which each hinged-rigid joint locks (at some point of
  the load path, and at the end);
- ``shapes_figure``: deflected shapes, one per load position (thesis figure 4.17 when the load
  visits the 15 units): colour runs with the position along a sequential map, and each curve has
  its own marker and line style, so that all of them can be told apart;
- ``mirror_figure``: shape(unit k) minus the mirror image of shape(unit n+1-k), which is zero for
  a mirror-symmetric program, at a scale where the asymmetry can be seen.

Each returns PNG bytes; figures are built on ``matplotlib.figure.Figure`` (no pyplot state), so
they can be made in any thread.
"""
from __future__ import annotations

import io

import matplotlib  # noqa: F401  (the [plot] extra: without it a sweep writes no figures)
import numpy as np

MARKERS = ("o", "s", "^", "v", "D", "P", "X", "<", ">", "h", "*", "p", "d", "8", "H", "+", "x")
LINESTYLES = ("-", "--", "-.", ":")


def _png(fig) -> bytes:
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=110, bbox_inches="tight")
    return buf.getvalue()


def _figure(width=9.0, height=4.5, rows=1, sharex=True):
    from matplotlib.figure import Figure

    fig = Figure(figsize=(width, height), layout="constrained")
    axes = fig.subplots(rows, 1, sharex=sharex, squeeze=False)[:, 0]
    return fig, axes


def styles(count: int) -> list[dict]:
    """``count`` plotting styles that differ pairwise in colour, and in marker and line style."""
    from matplotlib import colormaps

    cmap = colormaps["viridis"]
    return [{"color": cmap(k / max(1, count - 1) * 0.9), "marker": MARKERS[k % len(MARKERS)],
             "linestyle": LINESTYLES[k % len(LINESTYLES)]} for k in range(count)]


def envelope_figure(env, unit: str = "m", force: str = "") -> bytes:
    """Envelopes of displacement and |moment| along the structure (an Envelope)."""
    fig, (a, b) = _figure(9, 6.5, 2)
    a.plot(env.x, env.displacement_max, "o-", color="C3", label="largest displacement (down)")
    a.plot(env.x, env.displacement_min, "s--", color="C0", label="largest uplift")
    a.fill_between(env.x, env.displacement_min, env.displacement_max, color="0.85")
    a.axhline(0, color="0.4", lw=0.8)
    a.invert_yaxis()
    a.set_ylabel(f"joint displacement ({unit}, + down)")
    a.set_title(f"Envelope over {env.cases} cases" + (f" ({env.failed} failed)" if env.failed
                                                       else ""))
    a.legend(fontsize=8)
    a.grid(alpha=0.3)
    b.plot(env.x, env.moment_abs_max, "D-", color="C2")
    b.set_ylabel(f"largest |joint moment| {force}".strip())
    b.set_xlabel(f"position along the structure ({unit})")
    b.grid(alpha=0.3)
    return _png(fig)


def lock_figure(env, hinged_rigid: np.ndarray,
                xlabel: str = "joint (1-based; joint 1 is the left end)") -> bytes:
    """Bar chart: the probability that each hinged-rigid joint (or a mat's rotation slot) locks
    (``hinged_rigid``: mask)."""
    fig, (a,) = _figure(9, 4)
    joints = np.flatnonzero(hinged_rigid) + 1
    width = 0.4
    a.bar(joints - width / 2, env.p_lock[hinged_rigid], width, label="locks on the load path")
    a.bar(joints + width / 2, env.p_locked_end[hinged_rigid], width, label="locked at the end")
    a.set_xticks(joints)
    a.set_ylim(0, 1.05)
    a.set_xlabel(xlabel)
    a.set_ylabel("fraction of cases")
    a.set_title(f"How likely each joint is to lock ({env.cases} cases)")
    a.legend(fontsize=8)
    a.grid(alpha=0.3, axis="y")
    return _png(fig)


def plan_figure(env, mat) -> bytes:
    """A mat's envelope in plan: the largest heave of each module (colour, + down), by grid row
    and column."""
    fig, (a,) = _figure(9, 4.5)
    grid = np.full((int(mat.row.max()) + 1, int(mat.column.max()) + 1), np.nan)
    grid[mat.row, mat.column] = env.displacement_max
    im = a.imshow(grid, cmap="viridis", origin="upper", aspect="auto")
    fig.colorbar(im, ax=a, label="largest heave (+ down)")
    a.set_xlabel("column (along x, 0-based)")
    a.set_ylabel("row (across y, 0-based)")
    a.set_title(f"Envelope over {env.cases} cases: largest heave of each module")
    return _png(fig)


def shapes_figure(x, shapes, labels, title: str, unit: str = "m") -> bytes:
    """Deflected shapes (joint displacement, + down, drawn downward), one distinguishable style
    each, the legend beside the axes."""
    fig, (a,) = _figure(10, 5)
    for y, lab, st in zip(shapes, labels, styles(len(shapes))):
        a.plot(x, y, label=lab, markersize=5, linewidth=1.3, **st)
    a.invert_yaxis()
    a.set_xlabel(f"position along the structure ({unit})")
    a.set_ylabel(f"joint displacement ({unit}, + down)")
    a.set_title(title)
    a.grid(alpha=0.3)
    a.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    return _png(fig)


def mirror_differences(shapes: list[np.ndarray]) -> list[np.ndarray]:
    """For position k of n (loads at mirror-image positions k and n+1-k): shape k minus shape
    n+1-k read backwards, i.e. the departure from mirror symmetry, per joint."""
    n = len(shapes)
    return [np.asarray(shapes[k]) - np.asarray(shapes[n - 1 - k])[::-1] for k in range(n)]


def mirror_figure(x, shapes, title: str, unit: str = "m", scale: float = 1000.0,
                  scale_unit: str = "mm") -> bytes:
    """The mirror asymmetry of shapes under loads at mirror-image positions 1..n: one curve per
    pair k <= n+1-k (the other half is its negative mirrored), in ``scale_unit``."""
    n = len(shapes)
    diffs = mirror_differences(shapes)
    pairs = [k for k in range(n) if k <= n - 1 - k]
    fig, (a,) = _figure(10, 4.8)
    for k, st in zip(pairs, styles(len(pairs))):
        label = (f"unit {k + 1} - mirror of unit {n - k}" if k < n - 1 - k else
                 f"unit {k + 1} - its own mirror image")
        a.plot(x, diffs[k] * scale, label=label, markersize=5, **st)
    a.axhline(0, color="0.3", lw=0.8)
    a.set_xlabel(f"position along the structure ({unit})")
    a.set_ylabel(f"difference ({scale_unit})")
    a.set_title(title)
    a.grid(alpha=0.3)
    a.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    return _png(fig)
