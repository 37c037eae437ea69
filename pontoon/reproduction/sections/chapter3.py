"""Chapter 3 programs on the Table 1 pontoons: curves of the kind of figures 3.4 and 3.5.

RIGID1 and RIGID2 (appendices D, E; legacy ports, byte-identical to the compiled originals) are
run on ``legacy/cases/table1`` (nine pontoons, Table 1) with the load at the centre of pontoon 5
lifting it by W = 1 ... 15 kg (V(9) = -W: with a downward load they never lock a joint,
legacy/quirks/RIGID1.md quirk 1). HINGE and RIGID give the linear limits. For each run the final
DIS(I) (heave), TE(I) (pitch) and DTE(I) (relative pitch of joint I) of fort.1 are plotted
against the load, one line per pontoon or joint, as the thesis's figures 3.4b-d and 3.5b-d do.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

from pontoon.reproduction.report import Figure, Section, Table, png

CASE = Path(__file__).resolve().parents[3] / "legacy" / "cases" / "table1"
NP = 9
LOADS_KG = list(range(1, 16))


def load_file(w: float) -> str:
    """A load file of 2*NP records with V(9) = w kg (the centre of pontoon 5)."""
    return "".join(f"{w!r}\n" if i == 9 else "0.\n" for i in range(1, 2 * NP + 1))


def parse_block(fort1: str, heading: str) -> np.ndarray:
    """The numbers printed after the last ``*****heading*****`` line of a fort.1, up to the next heading."""
    lines = fort1.splitlines()
    marks = [i for i, ln in enumerate(lines) if ln.strip() == f"*****{heading}*****"]
    if not marks:
        raise ValueError(f"fort.1 has no *****{heading}***** block")
    values = []
    for ln in lines[marks[-1] + 1:]:
        if ln.strip().startswith("*****"):
            break
        values += [float(v) for v in ln.split()]
    return np.array(values)


def run_program(name: str, w: float) -> dict[str, np.ndarray]:
    """Run the legacy port ``name`` on Table 1 with V(9) = w; DIS, TE (per pontoon) and DTE."""
    import importlib

    port = importlib.import_module(f"legacy.{name.lower()}")
    params = (CASE / "T1PARAM").read_text()
    if name in ("RIGID1", "RIGID2"):
        fort1 = port.run(f"T1PARAM\n{NP}\nLOADS\n", {"T1PARAM": params, "LOADS": load_file(w)})
    else:
        fort1 = port.run(params, load_file(w), NP)
    both = parse_block(fort1, "DIS(I),TE(I)").reshape(-1, 2)
    return {"DIS": both[:, 0], "TE": both[:, 1], "DTE": parse_block(fort1, "DTE(I)")}


def mirror_style(i: int, n: int) -> dict:
    """Line style of item ``i`` (1-based) of ``n`` in a symmetric case: an item and its mirror
    image n+1-i share a colour; the left one is a solid line with dots, the right one a dashed
    line with crosses drawn on top, so that a pair whose curves coincide shows both."""
    import matplotlib.pyplot as plt

    left = min(i, n + 1 - i)
    colour = plt.get_cmap("tab10")(left - 1)
    if i <= n + 1 - i:
        return dict(color=colour, ls="-", marker=".", lw=2.2, zorder=2)
    return dict(color=colour, ls="--", marker="x", ms=5, lw=1.1, zorder=3)


def beyond_lock(runs, ep: float) -> list[int]:
    """The joints (1-based, DTE numbering) whose relative pitch goes past +-EP at some load."""
    dte = np.array([r["DTE"] for r in runs])
    return [j + 1 for j in range(dte.shape[1]) if np.max(np.abs(dte[:, j])) > ep * (1 + 1e-3)]


def _figure(name: str, thesis_fig: str, loads, runs, ep: float) -> Figure:
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 3, figsize=(15, 4.8), layout="constrained")
    panels = [("DIS", "heave of pontoon centre DIS (m, + down)", "pontoon"),
              ("TE", "pitch TE (rad)", "pontoon"),
              ("DTE", "relative pitch DTE = TE(I+1)-TE(I) (rad)", "joint")]
    for ax, (key, label, what) in zip(axes, panels):
        data = np.array([r[key] for r in runs])
        n = data.shape[1]
        for i in range(n):
            ax.plot(loads, data[:, i], label=f"{what} {i + 1}", **mirror_style(i + 1, n))
        if key == "DTE":
            for s in (ep, -ep):
                ax.axhline(s, color="k", ls=":", lw=1)
        ax.set_xlabel("upward load at the centre of pontoon 5 (kg)")
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, ncol=2)
    fig.suptitle(f"{name} on the Table 1 pontoons (cf. thesis {thesis_fig}); dotted: lock angle "
                 "+/-EP; mirror pairs share a colour (left solid, right dashed with crosses)")
    past = beyond_lock(runs, ep)
    names = " and ".join(filter(None, [", ".join(map(str, past[:-1])), str(past[-1])])) if past else ""
    note = (f" Joint{'s' * (len(past) > 1)} {names} run{'s' * (len(past) == 1)} past the lock "
            "line -EP: RIGID1 locks "
            "only at +EP, its MINM branch never locks a joint, so a rotation beyond -EP stays free "
            "(legacy/QUIRKS.md, RIGID1 quirk 1)." if past else "")
    return Figure(f"chapter3_{name.lower()}", png(fig),
                  f"{name}, legacy port, Table 1 pontoons, load lifting pontoon 5: heave, pitch and "
                  f"relative pitch against load (the kind of curves of thesis {thesis_fig}b-d). "
                  "Under this symmetric load pontoon i and 10-i, joint I and 9-I are mirror images "
                  "and their curves coincide in heave and relative pitch: the right one is drawn "
                  f"dashed with crosses over the left one.{note}")


def build() -> Section:
    s = Section("chapter3", "Chapter 3 programs on the Table 1 pontoons (figures 3.4, 3.5)")
    s.text.append(__doc__.split("\n\n", 1)[1].replace("\n", " "))
    ep = 0.011765
    rows = []
    for name, thesis_fig in (("RIGID1", "fig 3.4"), ("RIGID2", "fig 3.5")):
        runs = [run_program(name, -float(w)) for w in LOADS_KG]
        s.figures.append(_figure(name, thesis_fig, LOADS_KG, runs, ep))
        locked = [int(np.sum(np.isclose(np.abs(r["DTE"]), ep, rtol=1e-4))) for r in runs]
        for w, r, k in zip(LOADS_KG, runs, locked):
            rows.append([name, w, *np.round(r["DIS"], 6), k])
        s.summary[f"{name.lower()}_runs"] = len(runs)
        s.summary[f"{name.lower()}_joints_at_lock_at_15kg"] = locked[-1]
    for name in ("HINGE", "RIGID"):
        r = run_program(name, -15.0)
        rows.append([name, 15, *np.round(r["DIS"], 6), ""])
    s.tables.append(Table("chapter3_heave", ["program", "load kg", *[f"DIS({i})" for i in
                                                                  range(1, NP + 1)], "joints at EP"],
                          rows, "Final heave per pontoon (m) against the load lifting pontoon 5"))
    s.text.append("RIGID1 and RIGID2 as printed are the same program (legacy/quirks/RIGID2.md), "
                  "so figures for both are the same; neither can unlock a joint (thesis section "
                  "3.3.5), which the clean solver's load path below does.")
    return s
