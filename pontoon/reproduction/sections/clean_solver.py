"""The clean solver (pontoon/) on the thesis's examples, beside the legacy port and the golden data.

- Appendix H with the printed coefficients and PONTOON's own event rules (``rules="pontoon"``:
  the chord-rotation lock test, the unlock test and the last-cycle cut), with the printed
  coefficients and the physical rules (a joint unlocks when its moment returns to zero), and with
  the derived coefficients: fields matched, and the largest differences from the legacy port.
- Section 4.1.10.1 in both formulations: the thesis's steps beside this solver's events.
- The chapter 3 case (Table 1, RIGID1's upward load) as rigid modules: the load path with
  unlocking, which RIGID1/RIGID2 cannot do (section 3.3.5).
- The moving load with derived coefficients: mirror symmetric, unlike the original.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

from golden import appendix_h as gh
from pontoon.reproduction.report import Figure, Section, Table, png
from pontoon.reproduction.sections.common import optional

ROOT = Path(__file__).resolve().parents[3]
APPENDIX_H = ROOT / "legacy" / "cases" / "appendix_h" / "PONT-exact.DAT"


def _numbers(fields) -> dict:
    return {f.key: float(f.value) for f in fields if f.kind in gh.NUMERIC_KINDS}


def _largest_differences(port: dict, ours: dict) -> list[list]:
    """Per kind, the largest difference between two parsed reports and where it is."""
    rows = []
    for kind in ("R", "DEFL.Y", "ROTN.Z", "SHEAR.Y", "MOMENT.Z"):
        keys = [k for k in port if k[1] == kind and k in ours]
        if not keys:
            continue
        scale = max(abs(port[k]) for k in keys) or 1.0
        worst = max(keys, key=lambda k: abs(port[k] - ours[k]))
        rows.append([kind, len(keys), worst[0], worst[2] or "", worst[3] or "", port[worst],
                     ours[worst], abs(port[worst] - ours[worst]) / scale])
    return rows


def _appendix_h(s: Section) -> None:
    from pontoon import solve
    from pontoon.io import inputs, report

    st = inputs.read_pont_dat(APPENDIX_H)
    golden = gh.load()
    port = optional("legacy.pontoon")
    port_numbers = None
    if port is not None:
        out, _ = port.run(APPENDIX_H.read_text(encoding="latin-1"), masks="appendix-h")
        port_numbers = _numbers(gh.parse_report(out))
    rows = []
    for coef, rules in (("printed", "pontoon"), ("printed", "physical"), ("derived", "physical")):
        result = solve(st, "beams", coef, rules=rules)
        fields = gh.parse_report(report.report(st, result))
        cmp = gh.compare(golden, fields)
        events = "; ".join(f"{e.load_factor:.10f} {e.joint + 1} {e.change}" for e in result.events)
        rows.append([coef, rules, cmp.matched, cmp.consistent, events])
        s.summary[f"appendix_h_{coef}_{rules}_matched"] = cmp.matched
        if port_numbers is not None and (coef, rules) == ("printed", "pontoon"):
            s.tables.append(Table(
                "clean_vs_port_appendix_h",
                ["field", "fields compared", "cycle", "joint", "member", "legacy port",
                 "clean solver", "difference / largest |value| of its kind"],
                _largest_differences(port_numbers, _numbers(fields)),
                "Appendix H: the clean solver (beams, printed coefficients, PONTOON's rules) "
                "against the legacy port (x87), largest difference of each kind"))
    s.tables.insert(0, Table("clean_appendix_h", ["coefficients", "event rules", "Appendix H fields "
                             "matched", "consistent", "events (load factor, joint, change)"], rows,
                             "The clean solver's beam formulation on Appendix H's input"))
    s.text.append("With the printed coefficients and PONTOON's rules the clean solver follows the "
                  "legacy program through cycles 1-3; from cycle 4 on it differs because the "
                  "original keeps a rounding residue in the column of a skipped pivot "
                  "(legacy/QUIRKS.md, PONTOON quirk 17: R(4) = .46070 printed against .46409). "
                  "With the physical rules a joint unlocks when its moment returns to zero, not "
                  "when its chord rotation returns to the stop (PONTOON quirk 12), so the later "
                  "load factors differ; with the derived coefficients the three wrong decimals "
                  "are gone too (see Errata).")


def align_by_event(thesis: list[tuple[int, float, set]], ours: list[tuple[float, list]]) -> list[list]:
    """Thesis steps beside this solver's event steps, matched by their events, not by position.

    ``thesis``: (step, R, {(joint, change)}); ``ours``: :func:`examples.event_steps`. Consecutive
    steps of ours whose events together are a thesis step's events stand beside it (a mirror pair
    that locks in two events); the R shown is that of the last. A row is blank on one side when
    the other side has no step with those events, and its note says why.
    Returns rows [step, thesis R, thesis events, our R, our events, note].
    """
    def text(events) -> str:
        return ", ".join(f"{j} {c}" for j, c in sorted(events))

    def group_at(k: int, want: set) -> tuple[int, set]:
        """The end of the group of consecutive steps from k whose events make up ``want``."""
        got = set()
        while k < len(ours) and set(ours[k][1]) <= want - got:
            got |= set(ours[k][1])
            k += 1
            if got == want:
                break
        return k, got

    def extra(k: int) -> list:
        return ["", "", "", round(ours[k][0], 4), text(ours[k][1]),
                "blank: the thesis prints no step with these events"]

    rows, pos = [], 0
    for step, r, want in thesis:
        found = next(((k, *group_at(k, want)) for k in range(pos, len(ours))
                      if group_at(k, want)[1] == want), None)
        if found is None:                     # no complete group: a partial one at pos?
            end, got = group_at(pos, want)
            if got and end == len(ours):
                rows.append([step, r, text(want), round(ours[end - 1][0], 4), text(got),
                             f"{text(want - got)}: no such event before R = 1"])
                pos = end
            else:
                rows.append([step, r, text(want), "", "", "blank: the load path reaches R = 1 "
                             "with no further event (the thesis's R = 1 step is PONTOON's cut of "
                             "its last cycle, legacy/QUIRKS.md PONTOON quirk 4)"
                             if pos == len(ours) else "blank: no event here has these joints"])
            continue
        start, end, got = found
        rows += [extra(k) for k in range(pos, start)]
        group = ours[start:end]
        note = "" if len(group) == 1 else (f"in {len(group)} events at R = "
                                           + ", ".join(f"{g[0]:.4f}" for g in group))
        rows.append([step, r, text(want), round(group[-1][0], 4), text(got), note])
        pos = end
    rows += [extra(k) for k in range(pos, len(ours))]
    return rows


def _section_4_1_10_1(s: Section) -> None:
    from golden import section_4_1_10_1 as golden
    from pontoon import solve
    from pontoon.reproduction import examples

    thesis = [(st.step, float(st.r), {(e.joint, f"{e.action} {'+' if e.direction == 'positive' else '-'}")
                                      for e in st.events}) for st in golden.steps() if st.events]
    rows = []
    for formulation, coef in (("beams", "printed"), ("beams", "derived"), ("rigid-modules", "derived")):
        for load in ("uniform", "centre"):
            ours = examples.event_steps(solve(examples.section_4_1_10_1(load=load), formulation, coef))
            for row in align_by_event(thesis, ours):
                rows.append([formulation, coef if formulation == "beams" else "n/a", load, *row])
    s.tables.append(Table("clean_section_4_1_10_1",
                          ["formulation", "coefficients", "15 kg as", "thesis step", "thesis R",
                           "thesis events", "clean R", "clean events", "note"], rows,
                          "Section 4.1.10.1 (EI = 17000 kgf m^2 for beams): the thesis's steps "
                          "beside the clean solver's events, matched by event (ties grouped)"))
    s.text.append("The clean solver with the derived coefficients locks each mirror pair in one "
                  "event, as the thesis describes; with the printed coefficients it splits them, "
                  "as the printed program does (PONTOON-asymmetry), and the table groups the two "
                  "events beside the thesis step. Its load factors are not the thesis's: they "
                  "are those of the corrected model. Where the thesis has its step 6 (joints 4 and "
                  "7 locking at R = 1) the corrected model has no event before R = 1: PONTOON's "
                  "step 6 is the cut of its last cycle at R = 1 (joint 4 would lock at 1.0037).")


def _chapter3(s: Section) -> None:
    import matplotlib.pyplot as plt

    from pontoon import Connection, Loads, Module, Structure, Water, solve

    n, ep = 9, 0.011765
    cf = np.zeros(n)
    cf[4] = -15.0 * 9.81
    st = Structure.uniform(Module(0.6, 0.28, 0.2, 0.03, 5.04), n, Connection.hinged_rigid(ep),
                           Loads(n, centre_forces=cf), Water(1000.0, 9.81), gap=0.01)
    result = solve(st, "rigid-modules")
    lf = np.array([0.0] + [st_.load_factor for st_ in result.steps])
    phi = np.array([np.zeros(n + 1)] + [st_.relative_rotation for st_ in result.steps])
    from pontoon.reproduction.sections.chapter3 import mirror_style

    fig, ax = plt.subplots(figsize=(9, 4.8), layout="constrained")
    inner = list(range(1, n))                      # joints between modules (0-based slots)
    for k, j in enumerate(inner, 1):
        ax.plot(lf * 15, phi[:, j], label=f"joint {j + 1}", **mirror_style(k, len(inner)))
    for v in (ep, -ep):
        ax.axhline(v, color="k", ls=":", lw=1)
    ax.set_xlabel("upward load at the centre of module 5 (kg)")
    ax.set_ylabel("relative rotation (rad, + sagging)")
    ax.set_title("Clean solver, rigid modules, Table 1: locking and unlocking (cf. thesis figs 3.4d, 3.5d)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, ncol=2)
    s.figures.append(Figure("clean_chapter3_relative_pitch", png(fig),
                            "Relative rotation of each joint against load, Table 1 pontoons, load "
                            "lifting module 5, clean solver (rigid modules, hinged-rigid joints at "
                            "+/-0.011765 rad): joints lock and unlock, unlike RIGID1/RIGID2. In the "
                            "clean solver's own numbering and sign, as `pontoon solve --json` "
                            f"reports them: joint k between modules k-1 and k (joints 1 and {n + 1} "
                            f"are the free ends, so the inner joints are 2-{n}), relative rotation "
                            "positive sagging. RIGID1's DTE(I) of the figures above is this "
                            "joint I+1 with the opposite sign. Mirror pairs (joint k and "
                            f"{n + 2}-k) share a colour, the right one dashed with crosses."))
    unlocks = sum(1 for e in result.events if e.change.startswith("unlock"))
    s.summary.update(chapter3_events=len(result.events), chapter3_unlocks=unlocks)
    s.text.append(f"Table 1 as rigid modules under the 15 kg lifting pontoon 5: {len(result.events)} "
                  f"events, {unlocks} of them unlocks; RIGID1/RIGID2 lock only "
                  "(legacy/QUIRKS.md, RIGID1 quirks 1 and 15).")


def _moving_load(s: Section) -> None:
    from pontoon import Connection, Loads, Module, Structure, Water, solve
    from pontoon.io.summary import residual_m, residual_text

    finals = []
    for unit in range(15):
        u = np.zeros(15)
        u[unit] = 12000.0
        st = Structure.uniform(Module(12.0, 12.0, 2.0, 0.5, EI=2.1e10 * 3.2), 15,
                               Connection.hinged_rigid(0.01), Loads(15, uniform=u), Water(1000.0, 1.0))
        finals.append(solve(st, "beams", "derived").final.displacement)
    mirror = max(float(np.max(np.abs(finals[u] - finals[14 - u][::-1]))) for u in range(15))
    s.summary["moving_load_mirror_residual_m"] = residual_m(mirror)
    s.text.append(f"The load moved over the 15 units with derived coefficients: unit u and unit "
                  f"16-u give mirror-image shapes to {residual_text(mirror)} (the original: 0.03 m).")


def build() -> Section:
    s = Section("clean_solver", "The clean solver on the thesis's examples")
    s.text.append(__doc__.split("\n\n", 1)[1])
    for part in (_appendix_h, _section_4_1_10_1, _chapter3, _moving_load):
        part(s)
    return s
