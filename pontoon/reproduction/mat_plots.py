"""Figures of the "Mat arrays" report section: row and column profiles (figures 5.34-5.49), plan
views of the heave, and the 4 x 15 mat beside the 15-unit chain."""
from __future__ import annotations

import numpy as np

from pontoon.reproduction.report import Figure, png


def _segments(centres, heave, slope, half):
    """Polyline of one straight segment per rigid module (NaN between modules): its ends at
    centre -/+ half, displacement heave -/+ half * slope (mm)."""
    x = np.stack([centres - half, centres + half, np.full_like(centres, np.nan)], 1).ravel()
    y = np.stack([heave - half * slope, heave + half * slope, np.full_like(heave, np.nan)], 1)
    return x, 1000 * y.ravel()


def profiles(name: str, title: str, caption: str, loads, states, L: float, b: float,
             gap: float) -> Figure:
    """The displacement of the module ends along every row (top panels) and across every column
    (bottom panels), one curve per load, as the thesis's figures 5.34-5.49 show the joints.
    ``states`` holds (heave, pitch, roll) arrays of shape (rows, columns) per load."""
    import matplotlib.pyplot as plt
    from matplotlib.gridspec import GridSpec

    rows, cols = states[0][0].shape
    fig = plt.figure(figsize=(15, 6.4))
    grid = GridSpec(2, rows * cols, figure=fig, hspace=0.45, wspace=1.2)
    colours = plt.cm.viridis(np.linspace(0, 0.9, len(loads)))
    x = np.arange(cols) * (L + gap) + L / 2
    y = np.arange(rows) * (b + gap) + b / 2
    axes = []
    for p in range(rows + cols):
        along = p < rows
        k = p if along else p - rows
        span = cols if along else rows
        ax = fig.add_subplot(grid[0 if along else 1, k * span:(k + 1) * span],
                             sharey=axes[0] if axes else None)
        for kg, (z, t, f), colour in zip(loads, states, colours):
            px, py = (_segments(x, z[k], t[k], L / 2) if along else
                      _segments(y, z[:, k], f[:, k], b / 2))
            ax.plot(px, py, color=colour, lw=1.2, label=f"{kg:g} kg")
        ax.set_title(f"{'row' if along else 'column'} {k + 1}", fontsize=9)
        ax.set_xlabel("x along the row (m)" if along else "y across (m)", fontsize=8)
        ax.tick_params(labelsize=7)
        ax.grid(alpha=0.3)
        axes.append(ax)
    axes[0].set_ylabel("displacement (mm, + down)", fontsize=8)
    axes[rows].set_ylabel("displacement (mm, + down)", fontsize=8)
    axes[0].invert_yaxis()
    axes[rows - 1].legend(fontsize=6, loc="upper left", bbox_to_anchor=(1.02, 1.0))
    fig.suptitle(title)
    return Figure(name, png(fig), caption)


def plan_views(name: str, title: str, caption: str, fields: list[tuple[str, np.ndarray]],
               loaded: tuple[int, int] | None = None) -> Figure:
    """Heave (mm) of every module as colour, one panel per (label, (rows, columns) array), the
    numbers written in the cells; ``loaded`` (row, column) marked."""
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, len(fields), figsize=(3.6 * len(fields), 2.8), layout="constrained",
                             squeeze=False)
    for ax, (label, z) in zip(axes[0], fields):
        mm = 1000 * np.asarray(z)
        lim = float(np.max(np.abs(mm))) or 1.0
        im = ax.imshow(mm, cmap="coolwarm", vmin=-lim, vmax=lim, origin="lower")
        for (r, c), v in np.ndenumerate(mm):
            ax.text(c, r, f"{v:.1f}", ha="center", va="center", fontsize=7)
        if loaded is not None:
            ax.plot(loaded[1], loaded[0], marker="s", ms=22, mfc="none", mec="k")
        ax.set_title(label, fontsize=9)
        ax.set_xlabel("column (along x)")
        ax.set_ylabel("row")
        ax.set_xticks(range(mm.shape[1]), [str(k + 1) for k in range(mm.shape[1])])
        ax.set_yticks(range(mm.shape[0]), [str(k + 1) for k in range(mm.shape[0])])
        fig.colorbar(im, ax=ax, shrink=0.8, label="heave (mm, + down)")
    fig.suptitle(title)
    return Figure(name, png(fig), caption)


def mat_and_chain(name: str, title: str, caption: str, x, chain, mat_rows) -> Figure:
    """The 15-unit chain's heave per unit and each row of the 4 x 15 mat on top of it."""
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(9, 4), layout="constrained")
    ax.plot(x, chain, color="k", lw=4, alpha=0.35, label="15-unit chain (rigid modules)")
    for r, z in enumerate(mat_rows):
        ax.plot(x, z, marker=".", ls="--", label=f"4 x 15 mat, row {r + 1}")
    ax.invert_yaxis()
    ax.set_xlabel("unit centre x (m)")
    ax.set_ylabel("heave (m, + down)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    ax.set_title(title)
    return Figure(name, png(fig), caption)
