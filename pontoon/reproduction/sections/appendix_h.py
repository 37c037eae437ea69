"""Appendix H, field by field: golden text, the original under pcbasic, the legacy port, the clean solver.

The input is ``legacy/cases/appendix_h/PONT.DAT`` (Appendix H's printed input header written as
PONTINPUT1 writes it). Each run's pont.out is parsed by :func:`golden.appendix_h.parse_report`
and compared with the 300 golden fields by :func:`golden.appendix_h.compare` (every printed digit).
"""
from __future__ import annotations

import importlib.util
from pathlib import Path

from golden import appendix_h as gh
from pontoon.reproduction.report import Section, Table
from pontoon.reproduction.sections.common import have_tool, mismatch_table, optional

CASES = Path(__file__).resolve().parents[3] / "legacy" / "cases" / "appendix_h"
CASE = CASES / "PONT-exact.DAT"
#: The PONT.DAT spellings of Appendix H's input (legacy/cases/appendix_h/README.md).
SPELLINGS = {
    "PONT-exact.DAT": "values spelled so that every reader gets the exact double (3.2#, .01#)",
    "PONT-double.DAT": "as PONTINPUT1 writes it when its variables hold the double values",
    "PONT.DAT": "as PONTINPUT1 under pcbasic writes it (3.2 and .01 read as single precision)",
}
ARITHMETIC = {"x87": "x87 extended intermediates (QuickBASIC on an x87)",
              "ieee": "plain IEEE double",
              "mbf-double": "Microsoft Binary Format double with double SQR (GW-BASIC /D, as pcbasic)"}


def _runs() -> list[tuple[str, str, str]]:
    """(key, what was run, pont.out text) for every ingredient available here."""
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
            out = oracle.run_basic("PONTOON", inputs, source=oracle.pontoon_source(masks)
                                   ).text("PONT.OUT")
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
    for key, what, out in _runs():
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
    s.tables.insert(0, Table("appendix_h_counts", ["run", "what", "matched", "of", "consistent"],
                             rows, "Appendix H fields reproduced to every printed digit "
                             "(consistent: within the rounding of the printed digits)"))
    return s
