"""pontoon/reproduction/sections/common.py: optional ingredients, the golden mismatch table, the
analysis scripts' import and the deflected-shape figure, on hand-made input."""
from __future__ import annotations

import numpy as np
import pytest

from golden import appendix_h as gh
from pontoon.reproduction.sections import common
from tests.figure_recorder import record_figures


def test_optional_imports_what_is_there_and_answers_none_for_what_is_not():
    assert common.optional("json").dumps([1]) == "[1]"
    assert common.optional("pontoon_no_such_module") is None


def test_have_tool_asks_the_oracle(monkeypatch):
    from legacy import oracle

    monkeypatch.setattr(oracle.shutil, "which", lambda tool: None)
    monkeypatch.setattr(oracle.sys, "executable", "/nonexistent/bin/python")
    assert common.have_tool("gfortran") is False and common.have_tool("pcbasic") is False
    monkeypatch.setattr(oracle.shutil, "which", lambda tool: f"/usr/bin/{tool}")
    assert common.have_tool("gfortran") is True


def test_mismatch_table_lists_each_field_and_what_was_found():
    expected = [gh.Field(2, "DEFL.Y", 3, None, ".123456", 5071),
                gh.Field(4, "MOMENT.Z", 5, 9, "-12.3456", None), gh.Field(1, "R", None, None, ".5", 5005)]
    found = [gh.Field(2, "DEFL.Y", 3, None, ".123457", None), None, gh.Field(1, "R", None, None, ".6", None)]
    cmp = gh.Comparison(0, 3, list(zip(expected, found)))
    t = common.mismatch_table("m", "Caption", cmp)
    assert (t.name, t.caption, t.folded) == ("m", "Caption", True)
    assert t.columns == ["cycle", "field", "joint", "member", "thesis", "here", "thesis line"]
    assert t.rows == [[2, "DEFL.Y", 3, "", ".123456", ".123457", 5071],
                      [4, "MOMENT.Z", 5, 9, "-12.3456", "(missing)", ""],
                      [1, "R", "", "", ".5", ".6", 5005]]


def test_script_module_imports_the_checkout_s_script():
    fit = common.script_module("fit_4_1_10_1")
    assert fit.__file__.endswith("scripts/fit_4_1_10_1.py") and hasattr(fit, "score")


@pytest.mark.parametrize("mm, outside", [(False, False), (True, True), (True, False), (False, True)])
def test_shape_figure_draws_each_shape_downward_in_its_unit(monkeypatch, mm, outside):
    pytest.importorskip("matplotlib")
    import matplotlib.pyplot as plt

    from pontoon.reproduction import report

    drawn = record_figures(monkeypatch, report, returns=b"png")
    x = np.array([0.0, 1.0, 2.0])
    shapes = [np.array([0.001, 0.002, 0.003]), np.array([0.0, -0.001, 0.004])]
    f = common.shape_figure("n", "Title", x, shapes, ["a", "b"], "Cap", mm=mm,
                            legend_outside=outside)
    assert (f.name, f.png, f.caption) == ("n", b"png", "Cap")
    (fig,) = drawn
    (ax,) = fig.axes
    assert [ln.get_label() for ln in ax.lines] == ["a", "b"]
    for ln, y in zip(ax.lines, shapes):
        assert list(ln.get_xdata()) == list(x)
        assert ln.get_ydata() == pytest.approx(y * (1000 if mm else 1))
    assert ax.yaxis_inverted()
    assert ax.get_ylabel() == f"joint deflection DEFL.Y ({'mm' if mm else 'm'}, + down)"
    assert ax.get_xlabel() == "position along the structure (m)" and ax.get_title() == "Title"
    legend = ax.get_legend()
    assert [t.get_text() for t in legend.get_texts()] == ["a", "b"]
    assert (legend._loc == 2) == outside     # 'upper left', outside the axes, when asked
    plt.close(fig)


def test_shape_figure_labels_its_x_axis_as_asked(monkeypatch):
    pytest.importorskip("matplotlib")
    import matplotlib.pyplot as plt

    from pontoon.reproduction import report

    drawn = record_figures(monkeypatch, report, returns=b"png")
    common.shape_figure("n", "T", np.arange(2.0), [np.ones(2)], ["a"], "Cap", xlabel="unit (-)")
    (fig,) = drawn
    assert fig.axes[0].get_xlabel() == "unit (-)"
    # the defaults: metres, the legend inside the axes (moving_load and appendix_h rely on them)
    assert fig.axes[0].get_ylabel() == "joint deflection DEFL.Y (m, + down)"
    assert list(fig.axes[0].lines[0].get_ydata()) == [1.0, 1.0]
    assert fig.axes[0].get_legend()._loc != 2
    plt.close(fig)
