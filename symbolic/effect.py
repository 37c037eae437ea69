"""Measure what each code erratum of PONTOON does to the results: run the legacy port
(``legacy.pontoon``, a statement-by-statement translation of appendix G) as printed and with one
correction, on Appendix H's input and on the other thesis example, and compare.

A correction is applied without touching the port: a subclass replaces the value of one decimal
literal (``.01524`` appears only in lines 329 and 435, ``.081`` only in 377 and 416, ``.03333``
only in 382 and 421, so a literal names the pair of lines that add and subtract the same
coefficient), or replaces one subroutine (2: an exact solve of the same equations, with the slope of the
symmetry-axis joint N held at zero when M0 = 1, which the printed factorisation only approximates
by never reducing row 2N (legacy QUIRK 2); 13 in the
continuous-beam mode: the fixed-end terms that match the member kind). Both runs use the port's
IEEE-double model (``arithmetic='ieee'``) so that the difference is the correction's alone.

Nothing here is used by the solver; :func:`available` says whether the port is importable.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from fractions import Fraction
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]

#: Appendix H's input (thesis lines 4969-5001) as PONTINPUT1 (appendix F) writes PONT.DAT under
#: QuickBASIC (legacy/cases/appendix_h/PONT-double.DAT, used instead when it is there).
APPENDIX_H_DAT = "\r\n".join([
    " 1            ; Structure type", " 9            ; Number of Nodes",
    " 21000000000  ; Modulus of Elasticity", " 1            ; IF=1 Constant I ELSE variable I",
    " 3.2 ", " 1            ; IF=1 Constant K ELSE variable I", " 12000 ",
    " .01          ; Positive Rigid Rotation", " .01          ; Negative Rigid Rotation",
    " 12           ; Member Lengths", " 1             0             0             0             1 ",
    "; Load-Codes: Distributed; joint-Moment-& Forces",
    " 0 ", " 0 ", " 0 ", " 0 ", " 0 ", " 0 ", " 0 ", " 12000 ",
]) + "\r\n"


def section_4_1_10_1_dat(ei: float = 17000.0, k: float = 280.0) -> str:
    """Section 4.1.10.1's example as a PONT.DAT: 9 pontoons of Table 2 (L = 0.6 m, b = 0.28 m,
    so K = 1000 kg/m^3 * 0.28 m = 280 kgf/m per m), whole structure (M0 = 2, 10 joints),
    15 kg at the centre of pontoon 5 spread over it (P(5) = 15/0.6 = 25 kgf/m: PONTOON takes
    point loads only at joints), locking angle 0.011765 rad. The thesis prints no EI for it:
    ``ei`` is chosen (kgf m^2) and said so in every result."""
    lines = [" 2 ", " 10 ", f" {ei} ", " 1 ", " 1 ", " 1 ", f" {k} ", " .011765 ", " .011765 ",
             " .6 ", " 1 0 0 0 1 ", "; loads"]
    lines += [" 25 " if i == 5 else " 0 " for i in range(1, 10)]
    return "\r\n".join(lines) + "\r\n"


def beam_dat() -> str:
    """A continuous beam on an elastic foundation (M0 = 3, subroutine 22): Appendix H's module
    (L = 12 m, EI = 21e9 * 3.2, K = 12000) in 8 members under a uniform P = 12000 on every member."""
    lines = [" 3 ", " 9 ", " 21000000000 ", " 1 ", " 3.2 ", " 1 ", " 12000 ", " .01 ", " .01 ",
             " 12 ", " 1 0 0 1 0 ", "; loads", " 12000 "]
    return "\r\n".join(lines) + "\r\n"


def available() -> bool:
    """True when the legacy port of PONTOON can be imported (the effect can be measured)."""
    try:
        import legacy.pontoon  # noqa: F401
    except ImportError:
        return False
    return True


@dataclass(frozen=True)
class Correction:
    """One correction: literal text -> value (a Fraction, as double), or a patched subroutine."""

    literals: dict = field(default_factory=dict)
    exact_solve: bool = False
    beam_end_fef: bool = False
    label: str = ""


@dataclass
class RunResult:
    """What one run gave: the report text, its load factors, the joint states after every
    cycle, and the final (cumulative, full precision) joint and member-end arrays."""

    report: str
    r: list[float]
    states: list[tuple[str, ...]]
    y: np.ndarray
    rt: np.ndarray
    tl: np.ndarray
    ml: np.ndarray
    tr: np.ndarray
    mr: np.ndarray
    error: str | None = None


def _patched_class(correction: Correction):
    from legacy import pontoon as lp

    class Patched(lp.Pontoon):
        def c(self, text):
            if text in correction.literals:
                return self.arith.num(float(Fraction(correction.literals[text])))
            return super().c(text)

        def gosub_109(self):
            if not correction.exact_solve:
                return super().gosub_109()
            # lines 110-113 as printed (rotation rows of hinged joints zeroed), then an exact
            # dense solve of the same equations instead of the banded Cholesky of 114-170
            n2 = 2 * int(self.n)
            ka, k, fa, f, jj = self.ka_, self.k_, self.fa_, self.f_, self.j_
            A = np.zeros((n2, n2))
            b = np.zeros(n2)
            for r in range(1, n2 + 1):
                hinged_rot = (r % 2 == 0) and jj[r // 2] == 0
                for c in range(1, 5):
                    d = 4 - c
                    if r - d < 1:
                        continue
                    v = 0.0 if hinged_rot else float(k[r, c])
                    ka[r, c] = v
                    A[r - 1, r - 1 - d] = v
                    A[r - 1 - d, r - 1] = v
                b[r - 1] = 0.0 if hinged_rot else float(f[r])
            keep = [i for i in range(n2) if A[i, i] != 0]
            if self.m0 == 1:   # symmetric half structure: the axis joint N has zero slope
                keep = [i for i in keep if i != n2 - 1]
            x = np.zeros(n2)
            x[keep] = np.linalg.solve(A[np.ix_(keep, keep)], b[keep])
            for r in range(1, n2 + 1):
                fa[r] = float(x[r - 1])

        def gosub_312(self):
            if correction.beam_end_fef and self.m0 == 3 and int(self.n) > 2:
                if self.i == 1:
                    return self.gosub_300()
                if self.i == self.n - 1:
                    return self.gosub_306()
            return super().gosub_312()

    return Patched


def run(pont_dat: str, correction: Correction | None = None, max_cycles: int = 200) -> RunResult:
    """Run the port (IEEE double) on a PONT.DAT text, as printed or with one correction."""
    from legacy import pontoon as lp

    cls = _patched_class(correction or Correction())
    prog = cls(pont_dat, masks="appendix-h", arithmetic="ieee", max_cycles=max_cycles)
    error = None
    try:
        prog.program()
    except lp._End:
        pass
    except Exception as exc:  # NonTermination, BASIC errors: part of the measured effect
        error = f"{type(exc).__name__}: {exc}"
    out = prog.out.getvalue()
    n = int(prog.n) if prog.n else 0
    r, states = [], []
    for block in out.split("CYCLE LOADS;")[1:]:
        head = block.split("\n", 2)
        try:
            r.append(float(head[1].split("=")[1].replace("D", "E")))
        except (IndexError, ValueError):
            continue
        st = tuple(ln.split()[-1] if ln.split()[-1] in ("pin", "(-)", "(+)") else "?"
                   for ln in block.splitlines() if ln.strip()[:1].isdigit() and
                   ("pin" in ln or "fixed" in ln))
        states.append(st)

    def arr(a, m):
        return np.array([float(a[i]) for i in range(1, m + 1)])

    return RunResult(out, r, states, arr(prog.y_, n), arr(prog.rt_, n), arr(prog.tl_, n - 1),
                     arr(prog.ml_, n - 1), arr(prog.tr_, n - 1), arr(prog.mr_, n - 1), error)


def equilibrium_residuals(res: RunResult, joint_loads: dict[int, float] | None = None) -> dict:
    """Joint equilibrium of the final member-end forces (PONTOON's signs: a member end pair is
    continuous when TR(i-1) = TL(i) + AF(i) and MR(i-1) = ML(i)): the largest shear and moment
    jumps at joints 2..N-1, and the shear at joint N (0 at a symmetry axis)."""
    jl = joint_loads or {}
    n = len(res.y)
    shear = [abs(res.tr[i - 2] - res.tl[i - 1] - jl.get(i, 0.0)) for i in range(2, n)]
    moment = [abs(res.mr[i - 2] - res.ml[i - 1]) for i in range(2, n)]
    return {"max_shear_jump": max(shear, default=0.0), "max_moment_jump": max(moment, default=0.0),
            "shear_at_last_joint": float(res.tr[-1]) if n > 1 else 0.0}


def compare(base: RunResult, new: RunResult) -> dict:
    """What a correction changed: events, load factors, largest changes of the final results,
    and the joint-equilibrium residuals before and after."""
    def rel(a, b):
        scale = max(np.max(np.abs(a)), 1e-300) if a.size else 1.0
        return float(np.max(np.abs(a - b)) / scale) if a.size == b.size and a.size else None

    same_events = base.states == new.states and len(base.r) == len(new.r)
    out = {
        "cycles": [len(base.r), len(new.r)],
        "same_event_sequence": same_events,
        "load_factors": {"printed": base.r, "corrected": new.r},
        "max_rel_change": {k: rel(getattr(base, k), getattr(new, k))
                           for k in ("y", "rt", "tl", "ml", "tr", "mr")},
        "equilibrium": {"printed": equilibrium_residuals(base),
                        "corrected": equilibrium_residuals(new)},
    }
    if base.error or new.error:
        out["errors"] = {"printed": base.error, "corrected": new.error}
    return out


def golden_fields_changed(new: RunResult) -> dict:
    """How many of Appendix H's 300 printed fields the corrected run still reproduces."""
    from golden import appendix_h as gh

    c = gh.compare(gh.load(), gh.parse_report(new.report))
    return {"matched": c.matched, "total": c.total}


def printed_numbers_changed(new: RunResult) -> dict:
    """Which of Appendix H's printed numbers the corrected run changes, and by how much: the
    count per kind and, per kind, the field with the largest change (golden text against the
    corrected run's text, both as printed)."""
    from golden import appendix_h as gh

    gold = {(f.cycle, f.kind, f.joint, f.member): f for f in gh.load() if f.kind in gh.NUMERIC_KINDS}
    mine = {(f.cycle, f.kind, f.joint, f.member): f for f in gh.parse_report(new.report)
            if f.kind in gh.NUMERIC_KINDS}
    count: dict[str, int] = {}
    largest: dict[str, dict] = {}
    for key, g in gold.items():
        m = mine.get(key)
        if m is None:
            count[key[1]] = count.get(key[1], 0) + 1
            continue
        try:
            dv = abs(float(m.text.lstrip("%")) - float(g.text.lstrip("%")))
        except ValueError:
            continue
        if gh.field_matches(g, m):
            continue
        count[key[1]] = count.get(key[1], 0) + 1
        if dv > largest.get(key[1], {}).get("abs_change", -1):
            largest[key[1]] = {"cycle": key[0], "joint": key[2], "member": key[3],
                               "printed": g.text, "corrected": m.text, "abs_change": dv,
                               "thesis_line": g.line}
    return {"changed": count, "largest": largest}


def _case_file(name: str, fallback, filename: str = "PONT.DAT"):
    """The committed case ``legacy/cases/<name>/<filename>`` if present, else the text here."""
    path = ROOT / "legacy" / "cases" / name / filename
    return path.read_bytes().decode("latin-1") if path.exists() else fallback()


def thesis_load_factors_reproduced(res: RunResult) -> dict:
    """Section 4.1.10.1 prints six load factors (0.0775 ... 1): how many of them the run's
    cumulative R values give to the 4 printed decimals."""
    from decimal import ROUND_HALF_UP, Decimal
    printed = ["0.0775", "0.1298", "0.1512", "0.3296", "0.6915", "1"]
    got = {Decimal(repr(r)).quantize(Decimal("0.0001"), rounding=ROUND_HALF_UP) for r in res.r}
    hits = [p for p in printed if Decimal(p).quantize(Decimal("0.0001")) in got]
    return {"matched": len(hits), "of": len(printed), "which": hits}


CASES = {
    "appendix_h": ("Appendix H (section 4.1.10.2, load on unit 8)",
                   lambda: _case_file("appendix_h", lambda: APPENDIX_H_DAT, "PONT-double.DAT")),
    "section_4_1_10_1": ("section 4.1.10.1 example as reconstructed in legacy/cases/"
                         "section_4_1_10_1 (EI = 17000 kgf m^2 fitted: the thesis prints none)",
                         lambda: _case_file("section_4_1_10_1",
                                            lambda: section_4_1_10_1_dat(17000.0))),
    "beam_M0_3": ("continuous beam (M0 = 3), Appendix H's module, uniform P on all 8 members",
                  beam_dat),
}


def measure(correction: Correction) -> dict:
    """The effect of one correction on each case of :data:`CASES` (needs legacy.pontoon)."""
    if not available():
        return {"status": "not yet measured: legacy.pontoon is not importable"}
    result = {}
    for key, (title, dat) in CASES.items():
        text = dat()
        base, new = run(text), run(text, correction)
        entry = {"case": title, **compare(base, new)}
        if key == "appendix_h":
            entry["appendix_h_fields"] = {"printed_coefficients": golden_fields_changed(base),
                                          "corrected": golden_fields_changed(new)}
            entry["appendix_h_numbers_changed"] = printed_numbers_changed(new)
        if key == "section_4_1_10_1":
            entry["thesis_load_factors"] = {"printed_coefficients": thesis_load_factors_reproduced(base),
                                            "corrected": thesis_load_factors_reproduced(new)}
        result[key] = entry
    return result


def ei_scan(eis, correction: Correction | None = None) -> list[tuple[float, int, list[float]]]:
    """Section 4.1.10.1 with each EI of ``eis``: (EI, printed load factors reproduced, R values).

    Measured (``ei_scan(numpy.geomspace(5000, 60000, 40), audit.correction_for('all'))``): with
    every coefficient exact no EI in that range reproduces more than 3 of the 6 printed values.
    """
    out = []
    for ei in eis:
        res = run(section_4_1_10_1_dat(float(ei)), correction)
        out.append((float(ei), thesis_load_factors_reproduced(res)["matched"], res.r))
    return out
