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
    rows = []
    for k, st in enumerate(st for st in golden.steps() if st.r is not None):
        group = sc.groups[k] if k < len(sc.groups) else ()
        port_r = ", ".join(cycles[c - 1].r_text for c in group) if group else "(not reached)"
        events = "; ".join(f"{e.joint} {e.action} {e.direction}" for e in st.events)
        rows.append([st.step, st.r_text, events, ", ".join(map(str, group)), port_r,
                     "yes" if sc.r_match[k] else "no", "yes" if sc.event_match[k] else "no"])
    s.tables.append(Table("section_4_1_10_1_events",
                          ["thesis step", "thesis R", "thesis events", "port cycles", "port R",
                           "R matches (4 decimals)", "events match"], rows,
                          "Thesis section 4.1.10.1 beside the legacy PONTOON port (x87)"))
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
    s.summary.update(printed_load_factors=len(rows), load_factors_matched=sc.n_r,
                     event_sets_matched=sc.n_events, port_cycles=sc.n_cycles)
    s.text.append(f"Matched: {sc.n_r} of the {len(rows)} printed load factors and {sc.n_events} "
                  f"of the {len(rows)} sets of joint events. No single EI matches all six "
                  "(docs/section-4.1.10.1.md gives the EI windows of each step).")
    return s
