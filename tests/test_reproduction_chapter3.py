"""The report's chapter 3 section (pontoon/reproduction/sections/chapter3.py) built in the test,
figures recorded rather than rendered: its heave table against vertical equilibrium and the
lock counts legacy/cases/table1/RIGID12.md documents, its figures' panels, curves and labels,
its counts, and its small helpers on hand-made input."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from pontoon.reproduction.sections import chapter3 as ch
from tests.figure_recorder import close_figures, record_figures

pytest.importorskip("matplotlib")
pytest.importorskip("legacy.rigid1")

TABLE1 = Path(__file__).resolve().parents[1] / "legacy" / "cases" / "table1"
L, B, D, T, D1, D2, L1, H, G, RO = (float(v) for v in (TABLE1 / "T1PARAM").read_text().split())
EP = 2 * (D1 - D2) / H          # Table 1's locking angle, 0.011765 rad


@pytest.fixture(scope="module")
def built():
    with pytest.MonkeyPatch.context() as mp:
        figures = record_figures(mp, ch)
        s = ch.build()
    yield s, figures
    close_figures(figures)


def test_load_file_is_t1loadup_for_the_15_kg_lift():
    ours = ch.load_file(-15.0).splitlines()
    theirs = (TABLE1 / "T1LOADUP").read_text().splitlines()
    assert len(ours) == len(theirs) == 2 * ch.NP
    assert [float(v) for v in ours] == [float(v) for v in theirs]
    assert ch.load_file(-2.5).splitlines()[8] == "-2.5"


def test_parse_block_reads_the_last_block_up_to_the_next_heading_and_refuses_a_missing_one():
    fort1 = "\n".join(["*****DTE(I)*****", "9 9", "*****DIS(I),TE(I)*****", " 1.5 -2.0",
                       "  3.0  4.0", "*****DTE(I)*****", "0.25 -0.5", " 0.75", "*****END*****",
                       "7"])
    assert ch.parse_block(fort1, "DTE(I)").tolist() == [0.25, -0.5, 0.75]
    assert ch.parse_block(fort1, "DIS(I),TE(I)").tolist() == [1.5, -2.0, 3.0, 4.0]
    with pytest.raises(ValueError) as e:
        ch.parse_block(fort1, "SHEAR")
    assert str(e.value) == "fort.1 has no *****SHEAR***** block"


def test_beyond_lock_allows_a_thousandth_of_ep():
    runs = [{"DTE": np.array([EP * 1.0009, -EP * 1.0011, 0.0])},
            {"DTE": np.array([0.0, 0.0, -EP * 1.5])}]
    assert ch.beyond_lock(runs, EP) == [2, 3]
    assert ch.beyond_lock([{"DTE": np.zeros(8)}], EP) == []


def test_heave_table_balances_the_load_and_counts_the_documented_locks(built):
    s, _ = built
    (t,) = s.tables
    assert t.name == "chapter3_heave"
    assert t.columns == ["program", "load kg", *[f"DIS({i})" for i in range(1, 10)], "joints at EP"]
    assert [r[:2] for r in t.rows] == ([["RIGID1", w] for w in range(1, 16)] +
                                       [["RIGID2", w] for w in range(1, 16)] +
                                       [["HINGE", 15], ["RIGID", 15]])
    for r in t.rows:
        dis = np.array(r[2:11], dtype=float)
        assert all(round(v, 6) == v for v in dis)          # printed to 6 decimals, as fort.1
        # rho L B sum DIS = -W: the W kg lift carried by the nine pontoons' buoyancy
        assert RO * L * B * dis.sum() == pytest.approx(-r[1], abs=RO * L * B * 9 * 5e-7), r
    # RIGID12.md: locked joints 4 and 5 from 2 kg on, 3, 4, 5, 6 from 9 kg on (none at 1 kg)
    expected = [0] + [2] * 7 + [4] * 7
    assert [r[11] for r in t.rows[:30]] == expected * 2
    assert [r[11] for r in t.rows[30:]] == ["", ""]
    # RIGID: every joint rigid, the nine pontoons heave alike
    assert t.rows[-1][2:11] == pytest.approx([-15 / (9 * RO * L * B)] * 9, abs=5e-7)
    # RIGID2 as printed is RIGID1 (legacy/quirks/RIGID2.md): the same rows
    assert [r[2:] for r in t.rows[:15]] == [r[2:] for r in t.rows[15:30]]
    assert s.summary == {"rigid1_runs": 15, "rigid1_joints_at_lock_at_15kg": 4,
                         "rigid2_runs": 15, "rigid2_joints_at_lock_at_15kg": 4}


def test_each_program_s_figure_has_heave_pitch_and_relative_pitch_panels(built):
    s, figures = built
    assert [f.name for f in s.figures] == ["chapter3_rigid1", "chapter3_rigid2"]
    assert len(figures) == 2
    for fig, name, thesis in zip(figures, ("RIGID1", "RIGID2"), ("fig 3.4", "fig 3.5")):
        title = fig._suptitle.get_text()
        assert title.startswith(f"{name} on the Table 1 pontoons (cf. thesis {thesis})")
        heave, pitch, rel = fig.axes
        for ax, what, n in ((heave, "pontoon", 9), (pitch, "pontoon", 9), (rel, "joint", 8)):
            curves = [ln for ln in ax.lines if ln.get_label().startswith(what)]
            assert [ln.get_label() for ln in curves] == [f"{what} {i}" for i in range(1, n + 1)]
            for ln in curves:
                assert list(ln.get_xdata()) == list(range(1, 16))
            assert ax.get_xlabel() == "upward load at the centre of pontoon 5 (kg)"
            # mirror pairs share a colour: item i and n+1-i
            assert curves[0].get_color() == curves[-1].get_color()
            assert curves[0].get_linestyle() != curves[-1].get_linestyle()
        assert len(heave.lines) == len(pitch.lines) == 9          # no stop lines there
        for ax, n in ((heave, 9), (pitch, 9), (rel, 8)):
            assert len(ax.get_legend().get_texts()) == n
        stops = sorted(ln.get_ydata()[0] for ln in rel.lines if not ln.get_label().startswith("joint"))
        assert stops == pytest.approx([-EP, EP], rel=1e-4)
        assert "heave" in heave.get_ylabel() and "+ down" in heave.get_ylabel()
        assert "pitch TE" in pitch.get_ylabel() and "DTE" in rel.get_ylabel()
        # the heave panel's curves are the table's rows, load by load
        table = [r for r in s.tables[0].rows if r[0] == name]
        for i, ln in enumerate(heave.lines):
            assert ln.get_ydata() == pytest.approx([r[2 + i] for r in table], abs=5e-7)
    for f, thesis in zip(s.figures, ("fig 3.4", "fig 3.5")):
        assert f"thesis {thesis}b-d" in f.caption
        assert "pontoon i and 10-i, joint I and 9-I" in f.caption


def test_the_caption_note_names_one_joint_or_several_in_english():
    import matplotlib.pyplot as plt

    dte = [np.array([0.0, -2 * EP, 0.0]), np.array([0.0, -3 * EP, 0.0])]
    runs = [{"DIS": np.zeros(3), "TE": np.zeros(3), "DTE": d} for d in dte]
    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(ch, "png", lambda fig: (plt.close(fig), b"")[1])
        one = ch._figure("RIGID1", "fig 3.4", [1, 2], runs, EP).caption
        runs[0]["DTE"] = np.array([-2 * EP, -2 * EP, 0.0])
        two = ch._figure("RIGID1", "fig 3.4", [1, 2], runs, EP).caption
        none = ch._figure("RIGID1", "fig 3.4", [1, 2], [dict(r, DTE=np.zeros(3)) for r in runs],
                          EP).caption
    assert " Joint 2 runs past the lock line -EP" in one
    assert " Joints 1 and 2 run past the lock line -EP" in two
    assert "past the lock line" not in none and none.endswith("over the left one.")


def test_the_linear_limits_balance_the_load():
    for name in ("HINGE", "RIGID"):
        r = ch.run_program(name, -15.0)
        assert len(r["DIS"]) == len(r["TE"]) == 9
        assert RO * L * B * float(np.sum(r["DIS"])) == pytest.approx(-15.0, abs=1e-3)
        assert np.allclose(r["DIS"], r["DIS"][::-1], atol=1e-6)        # mirror symmetric load


# ---- session 8: the section's two paragraphs, the mirror style of odd and even counts -------

def test_the_section_says_what_it_runs_and_that_rigid2_is_rigid1(built):
    s, _ = built
    assert (s.key, s.title) == ("chapter3", "Chapter 3 programs on the Table 1 pontoons (figures 3.4, 3.5)")
    opening, same = s.text
    assert opening.startswith("RIGID1 and RIGID2 (appendices D, E; legacy ports, byte-identical to "
                              "the compiled originals) are run on ``legacy/cases/table1``")
    assert "\n" not in opening and "W = 1 ... 15 kg" in opening
    assert same.startswith("RIGID1 and RIGID2 as printed are the same program (legacy/quirks/RIGID2.md)")


@pytest.mark.parametrize("n", [8, 9, 3, 2])
def test_mirror_style_draws_the_left_of_a_pair_solid_and_the_right_dashed_on_top(n):
    """mirror_style's docstring for every item of n = 8, 9 (the joints and pontoons), 3 and 2: i
    and n+1-i share a colour; the left one (i < n+1-i) is solid with dots, the right one dashed
    with crosses and drawn on top (a higher zorder); a middle item (odd n) is its own left one."""
    for i in range(1, n + 1):
        style, mirror = ch.mirror_style(i, n), ch.mirror_style(n + 1 - i, n)
        assert style["color"] == mirror["color"]
        if i <= n + 1 - i:
            assert (style["ls"], style["marker"]) == ("-", ".")
        else:
            assert (style["ls"], style["marker"]) == ("--", "x")
            assert style["zorder"] > mirror["zorder"]
    assert len({ch.mirror_style(i, n)["color"] for i in range(1, n + 1)}) == (n + 1) // 2
