"""Report sections built in a test with their figures recorded, not rendered: the section
module's ``png`` (pontoon.reproduction.sections.common.png) replaced by a recorder that keeps
the matplotlib figure it is given, so that a test reads its curves, labels and titles."""
from __future__ import annotations


def record_figures(mp, module, name: str = "png", returns: bytes = b"not rendered") -> list:
    """Replace ``module.<name>`` (a function of a figure giving its PNG bytes) through the
    MonkeyPatch ``mp`` by one that keeps the figure and gives ``returns``; returns the list the
    figures go to."""
    figures = []

    def record(fig):
        figures.append(fig)
        return returns
    mp.setattr(module, name, record)
    return figures


def close_figures(figures: list) -> None:
    import matplotlib.pyplot as plt

    for fig in figures:
        plt.close(fig)
