"""Appendix H, field by field: golden text, the original under pcbasic, the legacy port, the clean solver.

Figure 4.18 (the deflection after each load cycle) is drawn here from the golden values and the
port's together, on the half structure's own geometry: eight members of 12 m, the last one the
half centre module (6 m), so the symmetry axis, joint 9, is at 90 m, the middle of unit 8.

The input is ``legacy/cases/appendix_h/PONT.DAT`` (Appendix H's printed input header written as
PONTINPUT1 writes it). Each run's pont.out is parsed by :func:`golden.appendix_h.parse_report`
and compared with the 300 golden fields by :func:`golden.appendix_h.compare` (every printed digit).
"""
from __future__ import annotations

import importlib.util
from pathlib import Path

import numpy as np

from golden import appendix_h as gh
from pontoon.reproduction.report import Figure, Section, Table, png
from pontoon.reproduction.sections.common import have_tool, mismatch_table, optional

CASES = Path(__file__).resolve().parents[3] / "legacy" / "cases" / "appendix_h"
CASE = CASES / "PONT-exact.DAT"
#: The PONT.DAT spellings of Appendix H's input (legacy/cases/appendix_h/README.md).
SPELLINGS = {
    "PONT-exact.DAT": "values spelled so that every reader gets the exact double (3.2#, .01#)",
    "PONT-double.DAT": "as PONTINPUT1 writes it when its variables hold the double values",
    "PONT.DAT": "as PONTINPUT1 under pcbasic writes it (3.2 and .01 read as single precision)",
}
#: seconds one pcbasic run of PONTOON may take (a few on an idle machine; a loaded one is slower)
PCBASIC_TIMEOUT = 900.0
UNIT = 12.0
#: joint positions of the symmetric half (m): members 1-7 of 12 m, member 8 the half unit of 6 m
JOINT_X = np.array([*(UNIT * np.arange(8)), 7 * UNIT + UNIT / 2])
ARITHMETIC = {"x87": "x87 extended intermediates (QuickBASIC on an x87)",
              "ieee": "plain IEEE double",
              "mbf-double": "Microsoft Binary Format double with double SQR (GW-BASIC /D, as pcbasic)"}


def _runs(notes: list[str]) -> list[tuple[str, str, str]]:
    """(key, what was run, pont.out text) for every ingredient available here; what could not be
    run is said in ``notes``."""
    runs = []
    port = optional("legacy.pontoon")
    if port is not None:
        for name, spelling in SPELLINGS.items():
            text = (CASES / name).read_text(encoding="latin-1")
            for arith, what in ARITHMETIC.items():
                if arith.startswith("mbf") and importlib.util.find_spec("pcbasic") is None:
                    continue  # legacy/mbf.py takes MBF arithmetic from pcbasic's own modules
                out, _ = port.run(text, masks="appendix-h", arithmetic=arith)
                key = f"port_{arith.replace('-', '_')}_{Path(name).stem.lower().replace('-', '_')}"
                runs.append((key, f"legacy.pontoon --masks appendix-h "
                             f"--arithmetic {arith} ({what}) on {name} ({spelling})", out))
    if have_tool("pcbasic"):
        from legacy import oracle

        inputs = {"PONT.DAT": CASE.read_bytes(), "PCBASIC.INI": (CASES / "PCBASIC.INI").read_bytes()}
        for masks in ("printed", "appendix-h"):
            try:
                out = oracle.run_basic("PONTOON", inputs, source=oracle.pontoon_source(masks),
                                       timeout=PCBASIC_TIMEOUT).text("PONT.OUT")
            except oracle.OracleTimeout:
                notes.append(f"pcbasic did not finish PONTOON ({masks} masks) within "
                             f"{PCBASIC_TIMEOUT:.0f} s on this machine (it takes seconds on an idle "
                             "one): that row of the original under the emulator is missing.")
                continue
            runs.append((f"pcbasic_{masks.replace('-', '_')}_masks",
                         f"transcribed PONTOON.BAS under pcbasic 2.0.8 with /D (GW-BASIC, MBF "
                         f"double, double-precision SQR), {masks} output masks, on {CASE.name}", out))
    return runs


def build() -> Section:
    golden = gh.load()
    s = Section("appendix_h", "Appendix H: PONTOON on the full-scale example, field by field")
    s.text.append(f"Appendix H prints {len(golden)} fields: for each of 5 load cycles the load "
                  "factor R, each of 9 joints' deflection, rotation and condition, and each of 16 "
                  "member ends' shear and moment. A field counts as matched only when every "
                  "printed digit is reproduced (golden/appendix_h.py, compare()).")
    s.summary["golden_fields"] = len(golden)
    if not CASE.exists():
        s.text.append(f"The input {CASE} is not in this checkout: nothing was run.")
        return s
    rows = []
    notes: list[str] = []
    runs = _runs(notes)
    s.text += notes
    for key, what, out in runs:
        cmp = gh.compare(golden, gh.parse_report(out))
        rows.append([key, what, cmp.matched, cmp.total, cmp.consistent])
        s.summary[f"{key}_matched"] = cmp.matched
        if key == "port_x87_pont_exact":
            s.summary["legacy_port_matched"] = cmp.matched
        if cmp.mismatches:
            s.tables.append(mismatch_table(f"appendix_h_mismatches_{key}",
                                           f"Appendix H fields not reproduced by {key}", cmp))
    if not have_tool("pcbasic"):
        s.text.append("pcbasic is not installed here (pip install pcbasic==2.0.8): the original "
                      "was not run under the emulator.")
    s.text.append("Why fields are missed: the printed masks of lines 101, 105 and 106 print 5 "
                  "decimals where Appendix H has 6 (joints) and 4 (forces), so they cannot have "
                  "produced its layout; MBF double arithmetic (pcbasic) and plain IEEE double miss "
                  "the last digits of the 16-digit R values; PONT.DAT as PONTINPUT1 writes it under "
                  "pcbasic spells .01 so that it is read in single precision, which moves every R "
                  "in the 8th digit. Each mismatch is listed in "
                  "legacy/sources/repairs/PONTOON-mismatches.md and in the tables below.")
    if optional("legacy.pontoon") is None:
        s.text.append("The legacy PONTOON port (legacy/pontoon.py) is not in this build.")
    port_x87 = next((out for key, _, out in runs if key == "port_x87_pont_exact"), None)
    data = cycles_figure_data(golden, port_x87)
    s.figures.append(cycles_figure(data))
    s.summary.update(fig_4_18_axis_x_m=float(data["x"][-1]),
                     fig_4_18_series=sorted(k for k in ("golden", "port") if data[k]))
    reconcile(s)
    s.tables.insert(0, Table("appendix_h_counts", ["run", "what", "matched", "of", "consistent"],
                             rows, "Appendix H fields reproduced to every printed digit "
                             "(consistent: within the rounding of the printed digits)"))
    return s


def _deflections(fields) -> list[np.ndarray]:
    """DEFL.Y of joints 1-9 after each cycle, from parsed Appendix H fields."""
    by_cycle: dict[int, dict[int, float]] = {}
    for f in fields:
        if f.kind == "DEFL.Y":
            by_cycle.setdefault(f.cycle, {})[f.joint] = float(f.value)
    return [np.array([c[j] for j in sorted(c)]) for _, c in sorted(by_cycle.items())]


def cycles_figure_data(golden, port_out: str | None) -> dict:
    """Figure 4.18's data: joint positions (m), and per cycle the golden and the port deflections."""
    return {"x": JOINT_X, "golden": _deflections(golden),
            "port": _deflections(gh.parse_report(port_out)) if port_out else []}


def cycles_figure(data: dict) -> Figure:
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(9, 4.8), layout="constrained")
    colours = plt.get_cmap("viridis")(np.linspace(0, 0.9, len(data["golden"])))
    for c, (y, col) in enumerate(zip(data["golden"], colours), 1):
        ax.plot(data["x"], y, "o", mfc="none", ms=8, color=col, label=f"cycle {c}, Appendix H")
        if c <= len(data["port"]):
            ax.plot(data["x"], data["port"][c - 1], "-", marker=".", color=col,
                    label=f"cycle {c}, port")
    ax.axvline(data["x"][-1], color="k", ls="--", lw=0.8)
    ax.invert_yaxis()
    top = max(float(np.max(y)) for y in data["golden"])
    ax.annotate("axis of symmetry: joint 9,\nthe middle of unit 8 (90 m)", (data["x"][-1], -0.1 * top),
                xytext=(-6, 0), textcoords="offset points", ha="right", va="center", fontsize=8)
    joints = ax.secondary_xaxis("top")
    joints.set_xticks(data["x"], [str(j) for j in range(1, len(data["x"]) + 1)], fontsize=8)
    joints.set_xlabel("joint", fontsize=8)
    ax.set_xlabel("position along the half structure (m)")
    ax.set_ylabel("joint deflection DEFL.Y (m, + down)")
    ax.set_title("Appendix H: deflection after each load cycle (cf. thesis fig 4.18)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, ncol=2, loc="lower left")
    return Figure("appendix_h_fig_4_18", png(fig),
                  "Appendix H, the symmetric half with the load on unit 8: deflection of joints 1-9 "
                  "after each of the 5 load cycles, the printed values (circles) and the legacy "
                  "port (x87, lines) on top of each other. Members 1-7 are 12 m and member 8 is "
                  "the half centre module (6 m), so joint 9, the axis, is at 90 m.")


def reconcile(s: Section) -> None:
    """Appendix H's 0.331376 m beside the moving-load table's 0.32673 m for unit 8: which point,
    which structure, which coefficients (the port, IEEE double, :func:`symbolic.effect.run`)."""
    if optional("legacy.pontoon") is None:
        return
    from symbolic import audit, effect
    from pontoon.reproduction.sections.moving_load import whole_structure_pont_dat

    half = CASE.read_text(encoding="latin-1")
    whole = whole_structure_pont_dat(8, half)
    rows = []
    for name, dat in (("symmetric half (Appendix H)", half), ("whole, 15 units, load on unit 8", whole)):
        for coef, corr in (("printed", None), ("exact", audit.correction_for("all"))):
            res = effect.run(dat, corr)
            y = res.y
            at = {84: y[7], 90: y[8] if len(y) == 9 else None, 96: y[8] if len(y) == 16 else None}
            rows.append([name, coef, len(res.r), f"{res.r[0]:.6f}", f"{at[84]:.6f}",
                         "" if at[90] is None else f"{at[90]:.6f}",
                         "" if at[96] is None else f"{at[96]:.6f}"])
    s.tables.append(Table("appendix_h_vs_moving_load",
                          ["structure", "coefficients", "cycles", "R(1)", "deflection at 84 m "
                           "(joint 8)", "at 90 m (half: joint 9, the axis)", "at 96 m (whole: joint 9)"],
                          rows, "Appendix H's half beside the whole structure loaded on unit 8 "
                          "(legacy port, IEEE double; exact: every coefficient its fraction)"))
    p_half, e_half, p_whole, e_whole = rows
    s.text.append(
        f"Appendix H's largest deflection, {p_half[5]} m, and the moving-load table's {p_whole[6]} "
        "m for unit 8 are different points of different runs. Appendix H's is joint 9 of the "
        "symmetric half, the axis, at 90 m: the middle of unit 8. The moving-load table's is the "
        "largest joint deflection of the whole 15-unit structure, joint 9 at 96 m: an end of unit "
        f"8, whose counterpart in the half is joint 8 at 84 m ({p_half[4]} m). The remaining "
        f"difference, {p_half[4]} against {p_whole[4]} and {p_whole[6]} m, is the printed "
        "program's: the half's axis member is made pinned-built-in from the start (line 60, "
        "subroutine 14 with the wrong `.01524`), so its first load factor is "
        f"{p_half[3]} where the whole structure's is {p_whole[3]}, and the whole structure, not "
        f"mirror-symmetric as printed, takes {p_whole[2]} cycles to the half's {p_half[2]}. With "
        f"every coefficient exact the two agree: {e_half[4]} m at 84 m in the half, {e_whole[4]} "
        f"and {e_whole[6]} m at 84 and 96 m in the whole.")
