"""Appendix H, field by field: golden text, the original under pcbasic, the legacy port, the clean solver.

The input is ``legacy/cases/appendix_h/PONT.DAT`` (Appendix H's printed input header written as
PONTINPUT1 writes it). Each run's pont.out is parsed by :func:`golden.appendix_h.parse_report`
and compared with the 300 golden fields by :func:`golden.appendix_h.compare` (every printed digit).
"""
from __future__ import annotations

from pathlib import Path

from golden import appendix_h as gh
from pontoon.reproduction.report import Section, Table
from pontoon.reproduction.sections.common import have_tool, mismatch_table, optional

CASE = Path(__file__).resolve().parents[3] / "legacy" / "cases" / "appendix_h" / "PONT.DAT"


def _runs(pont_dat: str) -> list[tuple[str, str, str]]:
    """(key, what was run, pont.out text) for every ingredient available here."""
    runs = []
    if have_tool("pcbasic"):
        from legacy import oracle

        out = oracle.run_basic("PONTOON", {"PONT.DAT": pont_dat}).text("PONT.OUT")
        runs.append(("pcbasic", "transcribed PONTOON.BAS under pcbasic 2.0.8 (GW-BASIC, MBF "
                                "double), output masks as printed", out))
    port = optional("legacy.pontoon")
    if port is not None:
        out, _ = port.run(pont_dat, masks="appendix-h")
        runs.append(("legacy_port", "legacy.pontoon --masks appendix-h (x87 extended "
                                    "arithmetic, single-precision literals)", out))
        out, _ = port.run(pont_dat, masks="appendix-h", arithmetic="ieee")
        runs.append(("legacy_port_ieee", "legacy.pontoon --masks appendix-h --arithmetic ieee "
                                         "(plain IEEE double, for comparison)", out))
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
    for key, what, out in _runs(CASE.read_text(encoding="latin-1")):
        cmp = gh.compare(golden, gh.parse_report(out))
        rows.append([key, what, cmp.matched, cmp.total, cmp.consistent])
        s.summary[f"{key}_matched"] = cmp.matched
        if cmp.mismatches:
            s.tables.append(mismatch_table(f"appendix_h_mismatches_{key}",
                                           f"Appendix H fields not reproduced by {key}", cmp))
    if not have_tool("pcbasic"):
        s.text.append("pcbasic is not installed here (pip install pcbasic==2.0.8): the original "
                      "was not run under the emulator.")
    if optional("legacy.pontoon") is None:
        s.text.append("The legacy PONTOON port (legacy/pontoon.py) is not in this build.")
    s.tables.insert(0, Table("appendix_h_counts", ["run", "what", "matched", "of", "consistent"],
                             rows, "Appendix H fields reproduced to every printed digit "
                             "(consistent: within the rounding of the printed digits)"))
    return s
