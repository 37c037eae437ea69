"""Mat arrays: chapter 5's 3 x 5 experiments, the thesis's failed methods 3.4.3 a-c beside the
clean solver, and section 4.1.10.2's 4 x 15 mat beside the 15-unit chain.

The clean solver (pontoon.solver.solve on a pontoon.model.mat.Mat; rigid modules with heave,
pitch and roll, connectors holding the edge midpoints together, hinged-rigid connectors locking
each of their two rotations at its stop and unlocking when the load path turns) is run on the
cases of pontoon.reproduction.mat_cases. The thesis prints no measured mat number (figures
5.34-5.49 are images): the tables and figures below are the theory the experiments were to be
compared with, drawn as the thesis draws the measurements (the displacement of the module ends
along every row and across every column, one curve per load). The thesis's own methods are
the reconstruction legacy/mat_methods.py (docs/mat-methods.md explains their asymmetries).
"""
from __future__ import annotations

import numpy as np

from golden import chapter_5_mat as g5
from pontoon.io.summary import residual_m, residual_text
from pontoon.reproduction import mat_cases as mc
from pontoon.reproduction.report import Section, Table

HEAVE_MM = [f"P{k} heave mm" for k in range(1, mc.ROWS * mc.COLUMNS + 1)]


def response(result, loads_kg, max_kg: float):
    """(heave, pitch, roll) as (rows, columns) arrays and the number of locked rotations, at each
    load of ``loads_kg``, from one load path to ``max_kg``: between two events the response is
    linear in the load factor, so the states after consecutive events are interpolated."""
    shape = (mc.ROWS, mc.COLUMNS)
    lam = np.array([0.0] + [s.load_factor for s in result.steps])
    fields = [np.zeros((len(lam), mc.ROWS * mc.COLUMNS)) for _ in range(3)]
    for k, s in enumerate(result.steps, start=1):
        for f, v in zip(fields, (s.heave, s.pitch, s.roll)):
            f[k] = v
    locked = [0] + [int(np.count_nonzero(s.states)) for s in result.steps]
    out = []
    for kg in loads_kg:
        x = kg / max_kg
        k = min(int(np.searchsorted(lam, x, side="left")), len(lam) - 1)
        k = max(k, 1)
        w = (x - lam[k - 1]) / (lam[k] - lam[k - 1]) if lam[k] > lam[k - 1] else 1.0
        z, t, p = ((f[k - 1] + w * (f[k] - f[k - 1])).reshape(shape) for f in fields)
        out.append(((z, t, p), locked[k - 1] if w < 1.0 else locked[k]))
    return out


def _experiments(s: Section, solve) -> None:
    holds, mirror_worst, ends = 0, 0.0, []
    for case in mc.experiment_cases():
        top = max(case.loads_kg)
        mat = mc.experiment_mat(case.connection, case.pontoon, top)
        result = solve(mat)
        if case.connection == "hinged-rigid":
            ends.append(_end_state(s, case, mat, result, top))
        rows = response(result, case.loads_kg, top)
        table = [[kg, n_locked, *np.round(1000 * z.ravel(), 4)] for kg, ((z, _, _), n_locked) in
                 zip(case.loads_kg, rows)]
        s.tables.append(Table(f"mat_{case.key}", ["load kg", "locked rotations", *HEAVE_MM], table,
                              f"Test series {case.series} ({case.connection}), load on pontoon "
                              f"{case.pontoon} (thesis figures {case.figures[0]}, {case.figures[1]}):"
                              f" heave of every pontoon (mm, + down) against the load"))
        states = [st for st, _ in rows]
        from pontoon.reproduction.mat_plots import profiles
        s.figures.append(profiles(
            f"mat_{case.key}",
            f"Series {case.series} ({case.connection}), {case.loads_kg[0]:g}-{top:g} kg on "
            f"pontoon {case.pontoon}: rows (top, cf. thesis fig {case.figures[0]}) and columns "
            f"(bottom, cf. fig {case.figures[1]})",
            f"Test series {case.series}, load on pontoon {case.pontoon}: displacement of the "
            f"module ends along every row and across every column (clean solver; one curve per "
            f"load; cf. thesis figures {case.figures[0]} and {case.figures[1]})",
            case.loads_kg, states, 0.6, 0.28, mc.GAP))
        z = states[-1][0]
        r, c = mc.position(case.pontoon)
        holds += int(np.unravel_index(np.argmax(z), z.shape) == (r, c))
        mirror_worst = max(mirror_worst, _kept_mirror(case.pontoon, *states[-1]))
        s.summary[f"{case.key}_events"] = len(result.events)
        s.summary[f"{case.key}_max_heave_mm"] = round(float(1000 * z.max()), 4)
    s.tables.append(Table("mat_series2_end_state", ["loaded pontoon", "load kg", "events",
                                                    "locked rotations", "max |path - QP| heave m",
                                                    "QP worst KKT residual", "QP solver"], ends,
                          "Test series 2 at the largest load: the load path's end state against "
                          "the convex QP of the same mat (pontoon.checks.mat_end_state, assembled "
                          "independently of the path), with the QP's own KKT residuals"))
    s.text.append(
        f"Test series 2 (hinged-rigid, both rotations of every connector locking at +-{mc.LOCK} "
        f"rad): at each case's largest load the load path's end state is the convex QP's to "
        f"{max(r[4] for r in ends):.1e} m, and the QP's KKT residuals are below "
        f"{max(r[5] for r in ends):.1e}.")
    s.summary["series2_max_path_vs_qp_m"] = max(r[4] for r in ends)
    s.summary["series2_max_kkt"] = max(r[5] for r in ends)
    s.summary["cases"] = len(mc.experiment_cases())
    s.summary["loaded_pontoon_moves_most"] = holds
    s.summary["clean_mirror_residual"] = mirror_worst
    s.text.append(
        f"The thesis's observation (line {g5.NEAREST_MOVE_MOST[1]}: \"{g5.NEAREST_MOVE_MOST[0]}\") "
        f"holds in {holds} of the {len(mc.experiment_cases())} cases at the largest load: the "
        "loaded pontoon sinks most. Loads on pontoons 6 and 7 are symmetric across the rows, on 3 "
        "along them, on 8 both ways; the clean solver keeps each such mirror to "
        f"{mirror_worst:.1e} of the largest displacement.")


def _end_state(s: Section, case, mat, result, top: float) -> list:
    """The QP check of a hinged-rigid case's end state; a plan view for pontoons 8 and 3."""
    import warnings

    from pontoon.checks.mat_end_state import end_state
    from pontoon.reproduction.report import Figure

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")     # scipy's rank warning where locked loops are dependent
        qp = end_state(mat)
    final = result.final
    if case.pontoon in (8, 3):
        from pontoon.io.mat_plots import mat_png

        s.figures.append(Figure(
            f"mat_{case.key}_plan", mat_png(mat, result, f"Series 2, {top:g} kg on pontoon "
                                                         f"{case.pontoon}: end state"),
            f"Test series 2, {top:g} kg on pontoon {case.pontoon}: the plan (heave as colour, each "
            "connector's bending state on its edge: grey pin, red locked +, blue locked -; a dot "
            "where its twist is locked) and the rows' and columns' heave (clean solver)"))
    return [case.pontoon, top, len(result.events), int(np.count_nonzero(final.states)),
            float(np.max(np.abs(final.heave - qp.heave))), float(max(qp.kkt.values())), qp.method]


def _kept_mirror(pontoon: int, z, t, p) -> float:
    """The clean answer's residual under the mirrors that the load position keeps."""
    from legacy.mat_methods import mirrors

    r, c = mc.position(pontoon)
    sym = mirrors(z, t, p)
    kept = [k for k, ok in (("across", r == mc.ROWS // 2), ("along", c == mc.COLUMNS // 2)) if ok]
    return max(sym[k] for k in kept)


def _methods(s: Section, solve) -> None:
    from legacy import mat_methods as mm
    from pontoon.reproduction.mat_plots import plan_views

    pt = mm.Pontoon(0.6, 0.28, 0.2, 0.03, mc.GAP, 1000.0, mc.G)
    kg, rows = 18.0, []
    worst = {}
    for pontoon in (8, 6, 7, 3):
        r, c = mc.position(pontoon)
        force = np.zeros((mc.ROWS, mc.COLUMNS))
        force[r, c] = kg
        final = solve(mc.experiment_mat("hinged", pontoon, kg)).final
        right = tuple(v.reshape(mc.ROWS, mc.COLUMNS) for v in (final.heave, final.pitch, final.roll))
        scale = float(np.max(np.abs(right[0])))
        keeps = {(True, True): "both and the turn", (True, False): "across",
                 (False, True): "along"}[(r == mc.ROWS // 2, c == mc.COLUMNS // 2)]
        panels = [("clean solver (correct)", right[0])]
        for label, sol in [("clean", None)] + [(x, mm.solve(x, pt, mc.COLUMNS, mc.ROWS, force))
                                               for x in mm.METHODS]:
            got = right if sol is None else (sol.z, sol.theta, sol.phi)
            sym = mm.mirrors(*got)
            err = float(np.max(np.abs(got[0] - right[0])))
            rows.append([pontoon, keeps, label, sym["along"], sym["across"], sym["turn"],
                         round(1000 * err, 4), round(1000 * float(got[0][r, c]), 4)])
            if sol is not None:
                worst[label] = max(worst.get(label, 0.0), err / scale)
                panels.append((f"method ({label}) of section 3.4.3", sol.z))
        if pontoon == 8:
            s.figures.append(plan_views(
                "mat_methods_heave", f"Hinged 3 x 5 mat, {kg:g} kg on pontoon 8 (the centre)",
                "Heave of every pontoon (mm): the clean solver beside the thesis's methods a, b, c "
                "(legacy/mat_methods.py, a reconstruction): (a) is lopsided along the rows, (b) "
                "across them, (c) both (docs/mat-methods.md)", panels, (r, c)))
    s.tables.append(Table("mat_methods", ["loaded pontoon", "mirrors of the load", "method", "mirror along",
                                          "mirror across", "180-degree turn",
                                          "max |heave - correct| mm", "heave under load mm"], rows,
                          f"The thesis's methods (section 3.4.3 a, b, c; reconstructed) against "
                          f"the clean solver on the hinged 3 x 5 mat, {kg:g} kg: mirror residuals"
                          " (largest difference from the mirror image over the largest value)"))
    s.summary.update({f"method_{k}_max_relative_error": round(v, 6) for k, v in worst.items()})
    centre = [row for row in rows if row[0] == 8]
    s.summary["methods_mirrors_pontoon8"] = {row[2]: [row[3], row[4]] for row in centre}
    s.text.append(
        "Section 3.4.5 says method (a) loses the symmetry along the rows and keeps it across, (b) "
        "the reverse, (c) both. The reconstruction does exactly that (table: load on pontoon 8, "
        "the centre; on 6 and 7 (a) keeps the mirror across, on 3 (b) keeps the mirror along). "
        "The cause (docs/mat-methods.md): both hinges of a pontoon are written solved for its "
        "heave, so the second insertion by COND lands on an eliminated unknown and turns a hinge "
        "into a spring of negative stiffness -rho g L b.")


def _mat_vs_chain(s: Section, solve) -> None:
    from pontoon.reproduction.mat_plots import mat_and_chain

    rows, worst, detail = [], 0.0, None
    for unit in range(1, mc.UNITS + 1):
        mat = solve(mc.mat_4x15(unit))
        chain = solve(mc.chain_15(unit), "rigid-modules")
        zm = mat.final.heave.reshape(mc.UNIT_ROWS, mc.UNITS)
        diff = float(np.max(np.abs(zm - chain.heave[None, :])))
        worst = max(worst, diff)
        rows.append([unit, len(chain.events), len(mat.events), round(float(chain.heave.max()), 6),
                     round(float(zm.max()), 6), residual_m(diff)])
        if unit == 8:
            detail = (chain.heave, zm)
    s.tables.append(Table("mat_4x15_vs_chain", ["loaded unit", "chain events", "mat events",
                                                "chain max heave m", "mat max heave m",
                                                "max |mat - chain| m"], rows,
                          "Section 4.1.10.2: the 4 x 15 mat (rigid across, hinged-rigid +-0.01 "
                          "along) beside the 15-unit chain of rigid modules, 12000 kgf/m on one "
                          "unit"))
    x = (np.arange(mc.UNITS) + 0.5) * 12.0
    s.figures.append(mat_and_chain(
        "mat_4x15_vs_chain", "4 x 15 mat and 15-unit chain, load on unit 8", "Heave of every "
        "unit of the 15-unit chain and of every row of the 4 x 15 mat, load on unit 8 (clean "
        "solver, rigid modules)", x, detail[0], detail[1]))
    s.summary["mat_4x15_runs"] = len(rows)
    s.summary["mat_4x15_max_abs_diff_m"] = residual_m(worst)
    s.text.append(
        f"The 4 x 15 mat with rigid cross connections is the 15-unit chain: over the load on each "
        f"of the 15 units the heaves agree to {residual_text(worst)}. The mat has four connectors (each "
        "with a bending and a twist rotation) where the chain has one joint, so its events count "
        "each lock four times (ties).")


def build() -> Section:
    s = Section("mat_arrays", "Mat arrays: the 3 x 5 experiments, the thesis's methods 3.4.3 "
                              "a-c, the 4 x 15 mat")
    s.text.append(" ".join(__doc__.split("\n\n", 1)[1].split()))
    choices = mc.__doc__.split("Choices the thesis does not print (stated in the report):", 1)[1]
    s.text.append("Choices the thesis does not print: " + " ".join(choices.replace("* ", "").split()))
    try:
        from pontoon.model.mat import Mat  # noqa: F401  (the mat solver)
        from pontoon.solver import solve
    except ImportError as e:
        s.text.append(f"The mat solver is not available ({e}): nothing was run.")
        s.summary["available"] = False
        return s
    s.summary["available"] = True
    _experiments(s, solve)
    _methods(s, solve)
    _mat_vs_chain(s, solve)
    return s
