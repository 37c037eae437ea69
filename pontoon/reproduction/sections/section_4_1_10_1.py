"""Section 4.1.10.1: the load-factor events of the experimental example, and its deflected shapes.

Nine Table 2 pontoons, 15 kg on pontoon 5. The thesis prints no EI and not how the case was
entered; ``legacy/cases/section_4_1_10_1/PONT.DAT`` is the best reconstruction found by
``scripts/fit_4_1_10_1.py`` (whole structure, 25 kg/m over pontoon 5, EI = 17000 kgf m^2; see
docs/section-4.1.10.1.md). The legacy PONTOON port runs it; its cycles are set beside the
thesis's steps (consecutive cycles grouped where the port splits a mirror pair, as the printed
program's asymmetric coefficients make it do), and its deflected shape after each cycle is drawn,
as the thesis's figures 4.6-4.12 do.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

from golden import appendix_h as gh
from golden import section_4_1_10_1 as golden
from pontoon.reproduction.report import Section, Table
from pontoon.reproduction.sections.common import optional, script_module, shape_figure

CASE = Path(__file__).resolve().parents[3] / "legacy" / "cases" / "section_4_1_10_1" / "PONT.DAT"
LENGTH = 0.6


def _shapes(report: str) -> list[np.ndarray]:
    shapes: dict[int, dict[int, float]] = {}
    for f in gh.parse_report(report):
        if f.kind == "DEFL.Y":
            shapes.setdefault(f.cycle, {})[f.joint] = float(f.value)
    return [np.array([c[j] for j in sorted(c)]) for _, c in sorted(shapes.items())]


def build() -> Section:
    s = Section("section_4_1_10_1", "Section 4.1.10.1: load-factor events of the experimental example")
    s.text.append(__doc__.split("\n\n", 1)[1].replace("\n", " "))
    port = optional("legacy.pontoon")
    if port is None or not CASE.exists():
        s.text.append("The legacy PONTOON port or the reconstructed case is missing: nothing was run.")
        return s
    fit = script_module("fit_4_1_10_1")
    text = CASE.read_text(encoding="latin-1")
    cycles = fit.port_events(text, arithmetic="x87")
    sc = fit.score(cycles)
    rows, early = _event_rows(cycles, sc)
    s.tables.append(Table("section_4_1_10_1_events",
                          ["thesis step", "thesis R", "thesis events", "port cycle", "port R",
                           "port events", "how it matches"], rows,
                          "Thesis section 4.1.10.1 beside the legacy PONTOON port (x87): each "
                          "thesis step beside the port cycles that make up its events"))
    report, _ = port.run(text, masks="appendix-h")
    shapes = _shapes(report)
    labels = [f"cycle {i + 1}, R = {float(c.r_text.replace('D', 'E')):.4f}"
              for i, c in enumerate(cycles[:len(shapes)])]
    s.figures.append(shape_figure(
        "section_4_1_10_1_shapes",
        "Deflected shape after each load cycle, 15 kg on pontoon 5 (cf. thesis figs 4.6-4.12)",
        np.arange(len(shapes[0])) * LENGTH, shapes, labels,
        "Legacy PONTOON port on the reconstructed section 4.1.10.1 case: deflection of the 10 "
        "joints after each load cycle (cumulative R x 15 kg; cf. thesis figures 4.6-4.12)",
        xlabel="position along the nine pontoons (m)", mm=True, legend_outside=True))
    steps = len(sc.r_match)
    s.summary.update(printed_load_factors=steps, load_factors_matched=sc.n_r,
                     event_sets_matched=sc.n_events, port_cycles=sc.n_cycles,
                     load_factors_matched_one_cycle_per_step=sc.n_strict)
    split = [f"{first:.4f} against {second:.4f}" for first, second, _ in early]
    pct = [100 * (1 - first / second) for first, second, _ in early]
    s.text.append(
        f"Matched: {sc.n_r} of the {steps} printed load factors and {sc.n_events} of the {steps} "
        "sets of joint events, **but only by grouping**: the thesis prints each mirror pair (4 and "
        "7, 3 and 8, 2 and 9) as one event at one R, while the printed program locks the two "
        "joints of a pair in consecutive cycles (its lock subroutines are not mirror images: "
        "`.01524` in line 329 against `.1524` in line 359). The comparison groups those cycles "
        "and takes the R of the pair's *second* joint; the first locks "
        f"{min(pct):.0f}-{max(pct):.0f} % earlier ({'; '.join(split)}), at load factors the "
        f"thesis does not print. Taken one port cycle per thesis step, {sc.n_strict} of the "
        f"{steps} load factors match. No single EI matches all six (docs/section-4.1.10.1.md "
        "gives the EI window of each step).")
    return s


def _event_text(events) -> str:
    return "; ".join(f"{j} {action} {direction}" for j, action, direction in sorted(events))


def _event_rows(cycles, sc) -> tuple[list[list], list[tuple[float, float, int]]]:
    """One row per port cycle, under the thesis step whose events it is part of (a step's R is
    that of the last cycle of its group); also (first R, second R, step) of each split pair."""
    rows, early = [], []
    used = 0
    for k, st in enumerate(st for st in golden.steps() if st.r is not None):
        group = sc.groups[k] if k < len(sc.groups) else ()
        step = [st.step, st.r_text, _event_text((e.joint, e.action, e.direction) for e in st.events)]
        if not group:
            rows.append(step + ["", "", "", "no port cycle gives these events"])
            continue
        for n, c in enumerate(group):
            cyc = cycles[c - 1]
            last = n == len(group) - 1
            if last:
                how = ("R and events" if sc.r_match[k] else
                       f"events; R {cyc.r4()} misses {st.r_text} in the 4th decimal")
                if len(group) > 1:
                    how += f" (with cycle{'s' if len(group) > 2 else ''} " \
                           f"{', '.join(map(str, group[:-1]))})"
            else:
                second = float(cycles[group[-1] - 1].r)
                how = (f"first joint of the pair, {100 * (1 - float(cyc.r) / second):.1f} % "
                       "before the second: the thesis prints no R for it")
                if second >= 1 - 1e-12:
                    how += ("; the second is the cut at R = 1 (line 196, legacy/QUIRKS.md "
                            "PONTOON quirk 4)")
                elif len(group) == 2 and sc.r_match[k]:
                    early.append((float(cyc.r), second, st.step))
            rows.append((step if n == 0 else ["", "", ""]) +
                        [c, f"{float(cyc.r):.6f}", _event_text(cyc.events), how])
        used = group[-1]
    for c in range(used + 1, len(cycles) + 1):
        rows.append(["", "", "", c, f"{float(cycles[c - 1].r):.6f}",
                     _event_text(cycles[c - 1].events), "after the thesis's last step"])
    return rows, early
