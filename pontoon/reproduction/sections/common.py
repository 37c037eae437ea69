"""Helpers shared by the report sections: optional ingredients and the golden comparison table."""
from __future__ import annotations

import importlib

from pontoon.reproduction.report import Table


def optional(module: str):
    """Import ``module`` or return None when it is not built or installed."""
    try:
        return importlib.import_module(module)
    except ModuleNotFoundError:
        return None


def have_tool(name: str) -> bool:
    """Whether the legacy oracle can find ``name`` (gfortran or pcbasic)."""
    from legacy import oracle

    try:
        oracle.tool_path(name)
        return True
    except oracle.OracleUnavailable:
        return False


def mismatch_table(name: str, caption: str, comparison) -> Table:
    """The mismatches of a golden.appendix_h.Comparison as a table."""
    rows = []
    for e, a in comparison.mismatches:
        rows.append([e.cycle, e.kind, e.joint if e.joint is not None else "",
                     e.member if e.member is not None else "", e.text,
                     a.text if a is not None else "(missing)", e.line or ""])
    return Table(name, ["cycle", "field", "joint", "member", "thesis", "here", "thesis line"],
                 rows, caption, folded=True)



def script_module(name: str):
    """Import ``scripts/<name>.py`` of this checkout (the analysis scripts are not a package)."""
    import importlib.util
    import sys
    from pathlib import Path

    path = Path(__file__).resolve().parents[3] / "scripts" / f"{name}.py"
    spec = importlib.util.spec_from_file_location(name, path)
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module  # dataclasses look their module up there
    spec.loader.exec_module(module)
    return module


def shape_figure(name: str, title: str, x, shapes, labels, caption: str,
                 xlabel: str = "position along the structure (m)", mm: bool = False,
                 legend_outside: bool = False):
    """A figure of deflected shapes (joint deflection, positive down, drawn downward)."""
    import matplotlib.pyplot as plt

    from pontoon.reproduction.report import Figure, png

    fig, ax = plt.subplots(figsize=(9, 4.5), layout="constrained")
    for y, lab in zip(shapes, labels):
        ax.plot(x, y * (1000 if mm else 1), marker=".", label=lab)
    ax.invert_yaxis()
    ax.set_xlabel(xlabel)
    ax.set_ylabel(f"joint deflection DEFL.Y ({'mm' if mm else 'm'}, + down)")
    ax.set_title(title)
    ax.grid(alpha=0.3)
    if legend_outside:
        ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    else:
        ax.legend(fontsize=7, ncol=3)
    return Figure(name, png(fig), caption)
