"""Section 4.1.10.2: the load moved across the 15 units of the full-scale example (figs 4.13-4.18).

The structure (Table 3; Appendix H's input): 15 pontoon units of 12 m in line, E = 2.1e10,
I = 3.2, K = 12000, locking rotations +/-0.01, 12000 per metre over one unit. Appendix H is the
symmetric half with the load on the middle unit 8. Here the whole structure (PONTOON structure
type 2, 16 joints, 15 members) is run by the legacy PONTOON port with the load on each unit in
turn; the input is Appendix H's PONT.DAT with only the structure type, the number of joints and
the member loads changed, so every number is spelled as there. Beside it, the clean solver (beams,
derived coefficients) runs the same 15 positions as a sweep (``pontoon sweep``,
pontoon.sweep): its deflected shapes, its envelope, and its mirror symmetry, which the original
lacks. Figure 4.18 (the load steps with the load on unit 8) is in the Appendix H section.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

from golden import appendix_h as gh
from pontoon.io.summary import largest, residual_m, residual_text
from pontoon.reproduction.report import Figure, Section, Table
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


def clean_sweep_spec():
    """The moving load of section 4.1.10.2 as a sweep spec for the clean solver: the whole
    15-unit structure (kgf units, K = rho g b = 1000 * 12), 12000 per metre on each unit."""
    from pontoon.model import Connection, Loads, Module, Structure, Water
    from pontoon.sweep import from_dict

    base = Structure.uniform(Module(UNIT_LENGTH, 12.0, 2.0, 0.5, EI=2.1e10 * 3.2), UNITS,
                             Connection.hinged_rigid(0.01), Loads(UNITS), Water(1000.0, 1.0))
    data = {"base": {"formulation": "beams", "coefficients": "derived"},
            "load": {"kind": "uniform", "positions": "all", "magnitudes": [12000.0]}}
    return from_dict(data, base, source={"what": "section 4.1.10.2, whole structure"})


def clean_sweep():
    """Run ``clean_sweep_spec()`` in this process (a temporary sweep folder); its rows and spec."""
    import tempfile

    from pontoon.sweep.runner import run
    from pontoon.sweep.store import read

    spec = clean_sweep_spec()
    with tempfile.TemporaryDirectory(prefix="pontoon-moving-load-") as tmp:
        summary = run(spec, Path(tmp) / "sweep", "in-process", progress=False)
        if not summary.complete or summary.failed:
            raise RuntimeError(f"the moving-load sweep did not complete: {summary}")
        return spec, read(Path(tmp) / "sweep")


def _port_runs():
    port = optional("legacy.pontoon")
    if port is None or not CASE.exists():
        return None
    template = CASE.read_text(encoding="latin-1")
    finals, rows = [], []
    for unit in range(1, UNITS + 1):
        report, _ = port.run(whole_structure_pont_dat(unit, template), masks="appendix-h")
        cyc = _cycles(report)
        last = cyc[max(cyc)]
        y = np.array([last["DEFL.Y"][j] for j in range(1, UNITS + 2)])
        finals.append(y)
        locked = sum(1 for v in last["COND."].values() if v != "pin")
        rows.append([unit, len(cyc), float(y.max()), int(np.argmax(y)) + 1, locked])
    return finals, rows


def build() -> Section:
    from pontoon.sweep import figures
    from pontoon.sweep.envelope import envelope, per_joint
    from pontoon.sweep.outputs import moving_load_shapes

    s = Section("moving_load", "Section 4.1.10.2: the load moved across the 15 units (figures 4.13-4.17)")
    s.text.append(__doc__.split("\n\n", 1)[1].replace("\n", " "))
    x = np.arange(UNITS + 1) * UNIT_LENGTH
    spec, table = clean_sweep()
    positions, clean, _ = moving_load_shapes(table, spec)
    assert positions == list(range(1, UNITS + 1))
    clean_mirror = max(float(np.max(np.abs(d))) for d in figures.mirror_differences(clean))
    port = _port_runs()
    if port is None:
        s.text.append("The legacy PONTOON port or Appendix H's PONT.DAT is missing: only the "
                      "clean solver's sweep was run.")
        s.summary["available"] = False
        finals, rows = None, None
    else:
        finals, rows = port
    if rows is not None:
        for r, w in zip(rows, clean):
            r += [round(float(w.max()), 6), largest(w, absolute=False)[0] + 1]
        s.tables.append(Table("moving_load", [
            "loaded unit", "load cycles (port)", "max deflection m (port)", "at joint (port)",
            "joints locked at the end (port)", "max deflection m (clean sweep)",
            "at joint (clean sweep)"], rows,
            "The whole structure with the load on each unit: the legacy PONTOON port, and the "
            "clean solver's sweep (beams, derived coefficients)"))
        for unit_set, fig in (((1, 2, 3), "4.13-4.15"), ((4, 6, 8), "4.16")):
            s.figures.append(shape_figure(
                f"moving_load_units_{'_'.join(map(str, unit_set))}",
                f"Deflected shape, load on units {unit_set} (cf. thesis figs {fig})", x,
                [finals[u - 1] for u in unit_set], [f"load on unit {u}" for u in unit_set],
                f"Final deflected shape of the 15-unit structure with 12000 per metre on units "
                f"{unit_set} (legacy PONTOON port; cf. thesis figures {fig})"))
        s.figures.append(Figure("moving_load_all", figures.shapes_figure(
            x, finals, [f"load on unit {u}" for u in range(1, UNITS + 1)],
            "Deflected shapes, load on each unit in turn (legacy PONTOON port; cf. thesis fig 4.17)"),
            "Final deflected shapes with the load on each of the 15 units (legacy PONTOON port; "
            "cf. thesis figure 4.17): colour runs with the loaded unit, and each curve has its own "
            "marker and line style"))
        mirror = max(float(np.max(np.abs(d))) for d in figures.mirror_differences(finals))
        s.figures.append(Figure("moving_load_mirror", figures.mirror_figure(
            x, finals, "Departure from mirror symmetry: unit k minus the mirror image of unit 16-k"),
            "The legacy PONTOON port's deflected shape with the load on unit k minus the mirror "
            "image of its shape with the load on unit 16-k, in mm (zero for a mirror-symmetric "
            f"program; the clean solver's sweep is mirror-symmetric to {residual_text(clean_mirror)})"))
        interior = [r[2] for r in rows[1:-1]]
        ends = (rows[0][2], rows[-1][2])
        end_ratio = [min(ends) / max(interior), max(ends) / min(interior)]
        s.text.append(f"With the load on an end unit the end sinks {ends[0]:.4f} m (unit 1) and "
                      f"{ends[1]:.4f} m (unit 15): {end_ratio[0]:.2f} to {end_ratio[1]:.2f} times "
                      f"the largest deflection under an interior unit ({min(interior):.4f} to "
                      f"{max(interior):.4f} m, units 2-14). The clean solver's sweep gives "
                      f"{rows[0][5]:.4f} m at both ends.")
        s.text.append(f"The original is not mirror-symmetric: the load on unit u and on unit "
                      f"{UNITS + 1}-u give deflected shapes that differ by up to {mirror:.4f} m "
                      "(mirrored; the difference plot shows each pair). The cause "
                      "is in the printed program, not the port (pcbasic gives the same digits): the "
                      "stiffness differences that subroutines 14-21 add when a joint locks are not "
                      "mirror images of each other (.01524 against .1524, -.081, -.03333), and line "
                      "111 zeroes a hinged joint's row but not its column; see "
                      "legacy/quirks/PONTOON-asymmetry.md.")
        s.summary.update(units=UNITS, runs=len(finals), mirror_residual_m=round(mirror, 6),
                         max_deflection_m=round(float(max(y.max() for y in finals)), 6),
                         end_to_interior_ratio=[round(r, 3) for r in end_ratio])
    # the clean solver's sweep: its shapes and envelope
    s.figures.append(Figure("moving_load_sweep", figures.shapes_figure(
        x, clean, [f"load on unit {u}" for u in positions],
        "Deflected shapes by the sweep (clean solver, beams, derived coefficients)"),
        "The same 15 positions run as a sweep by the clean solver (pontoon sweep; beams, derived "
        f"coefficients): mirror-symmetric to {residual_text(clean_mirror)}"))
    env = envelope(table, spec.base, spec.total)
    s.figures.append(Figure("moving_load_envelope", figures.envelope_figure(env, force="(kgf m)"),
                            "Envelope of the 15 load positions (clean solver's sweep): the largest "
                            "displacement and uplift, and the largest |joint moment|, at each joint"))
    locked_end = int((per_joint(table, "state") != 0).sum())
    s.summary.update(sweep_cases=int(table.num_rows), sweep_mirror_residual_m=residual_m(clean_mirror),
                     sweep_max_deflection_m=round(float(env.displacement_max.max()), 6),
                     sweep_locked_joints_at_end=locked_end)
    return s
