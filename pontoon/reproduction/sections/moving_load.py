"""Section 4.1.10.2: the load moved across the 15 units of the full-scale example (figs 4.13-4.18).

The structure (Table 3; Appendix H's input): 15 pontoon units of 12 m in line, E = 2.1e10,
I = 3.2, K = 12000, locking rotations +/-0.01, 12000 per metre over one unit. Appendix H is the
symmetric half with the load on the middle unit 8. Here the whole structure (PONTOON structure
type 2, 16 joints, 15 members) is run by the legacy PONTOON port with the load on each unit in
turn; the input is Appendix H's PONT.DAT with only the structure type, the number of joints and
the member loads changed, so every number is spelled as there. Figure 4.18 (the load steps with
the load on unit 8) is drawn from Appendix H itself, golden and port.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

from golden import appendix_h as gh
from pontoon.reproduction.report import Section, Table
from pontoon.reproduction.sections.common import optional, shape_figure

CASE = Path(__file__).resolve().parents[3] / "legacy" / "cases" / "appendix_h" / "PONT-exact.DAT"
UNITS = 15
UNIT_LENGTH = 12.0


def whole_structure_pont_dat(loaded_unit: int, template: str) -> str:
    """Appendix H's PONT.DAT turned into the whole 15-unit structure loaded on ``loaded_unit``."""
    lines = template.replace("\x1a", "").splitlines()
    head = lines[:12]
    if not (head[0].split(";")[1].strip() == "Structure type" and "Nodes" in head[1]):
        raise ValueError(f"{CASE} does not have PONTINPUT1's layout")
    head[0] = " 2" + head[0][2:]
    head[1] = f" {UNITS + 1}" + head[1][len(f" {UNITS + 1}"):]
    loads = [" 12000 " if u == loaded_unit else " 0 " for u in range(1, UNITS + 1)]
    return "\r\n".join(head + loads) + "\r\n\x1a"


def _cycles(report: str) -> dict[int, dict[str, np.ndarray]]:
    """Per cycle: R, DEFL.Y per joint and COND. per joint, from a pont.out."""
    out: dict[int, dict] = {}
    for f in gh.parse_report(report):
        c = out.setdefault(f.cycle, {"R": None, "DEFL.Y": {}, "COND.": {}})
        if f.kind == "R":
            c["R"] = float(f.value)
        elif f.kind in ("DEFL.Y", "COND."):
            c[f.kind][f.joint] = float(f.value) if f.kind == "DEFL.Y" else f.text.strip()
    return out


def build() -> Section:
    s = Section("moving_load", "Section 4.1.10.2: the load moved across the 15 units (figures 4.13-4.18)")
    s.text.append(__doc__.split("\n\n", 1)[1].replace("\n", " "))
    port = optional("legacy.pontoon")
    if port is None or not CASE.exists():
        s.text.append("The legacy PONTOON port or Appendix H's PONT.DAT is missing: nothing was run.")
        s.summary["available"] = False
        return s
    template = CASE.read_text(encoding="latin-1")
    x = np.arange(UNITS + 1) * UNIT_LENGTH
    finals, rows = [], []
    for unit in range(1, UNITS + 1):
        report, _ = port.run(whole_structure_pont_dat(unit, template), masks="appendix-h")
        cyc = _cycles(report)
        last = cyc[max(cyc)]
        y = np.array([last["DEFL.Y"][j] for j in range(1, UNITS + 2)])
        finals.append(y)
        locked = sum(1 for v in last["COND."].values() if v != "pin")
        rows.append([unit, len(cyc), float(y.max()), int(np.argmax(y)) + 1, locked])
    s.tables.append(Table("moving_load", ["loaded unit", "load cycles", "max deflection m",
                                          "at joint", "joints locked at the end"], rows,
                          "The whole structure with the load on each unit (legacy PONTOON port)"))
    for unit_set, fig in (((1, 2, 3), "4.13-4.15"), ((4, 6, 8), "4.16")):
        s.figures.append(shape_figure(
            f"moving_load_units_{'_'.join(map(str, unit_set))}",
            f"Deflected shape, load on units {unit_set} (cf. thesis figs {fig})", x,
            [finals[u - 1] for u in unit_set], [f"load on unit {u}" for u in unit_set],
            f"Final deflected shape of the 15-unit structure with 12000 per metre on units "
            f"{unit_set} (legacy PONTOON port; cf. thesis figures {fig})"))
    s.figures.append(shape_figure(
        "moving_load_all", "Deflected shapes, load on each unit in turn (cf. thesis fig 4.17)", x,
        finals, [f"unit {u}" for u in range(1, UNITS + 1)],
        "Final deflected shapes with the load on each of the 15 units (cf. thesis figure 4.17)"))
    # Figure 4.18: Appendix H's load cycles, golden and port, on the symmetric half.
    golden = {}
    for f in gh.load():
        if f.kind == "DEFL.Y":
            golden.setdefault(f.cycle, {})[f.joint] = float(f.value)
    xh = np.arange(9) * UNIT_LENGTH
    shapes = [np.array([golden[c][j] for j in range(1, 10)]) for c in sorted(golden)]
    s.figures.append(shape_figure(
        "appendix_h_cycles", "Load cycles with the load on unit 8 (cf. thesis fig 4.18)", xh,
        shapes, [f"cycle {c} (Appendix H)" for c in sorted(golden)],
        "Deflection of the symmetric half after each load cycle of Appendix H (golden values; "
        "joint 9 is the axis of symmetry; cf. thesis figure 4.18)"))
    mirror = max(float(np.max(np.abs(finals[u] - finals[UNITS - 1 - u][::-1]))) for u in range(UNITS))
    s.text.append(f"The original is not mirror-symmetric: the load on unit u and on unit {UNITS + 1}-u "
                  f"give deflected shapes that differ by up to {mirror:.4f} m (mirrored). The cause "
                  "is in the printed program, not the port (pcbasic gives the same digits): the "
                  "stiffness differences that subroutines 14-21 add when a joint locks are not "
                  "mirror images of each other (.01524 against .1524, -.081, -.03333), and line "
                  "111 zeroes a hinged joint's row but not its column; see "
                  "legacy/quirks/PONTOON-asymmetry.md.")
    s.summary.update(units=UNITS, runs=len(finals), mirror_residual_m=round(mirror, 6),
                     max_deflection_m=round(float(max(y.max() for y in finals)), 6))
    return s
