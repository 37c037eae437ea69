"""Why PONTOON (appendix G) gives different results for mirror-image inputs, cause by cause.

The whole 15-unit structure of section 4.1.10.2 (structure type 2, 16 joints; Appendix H's
PONT.DAT with the load on one unit, ``pontoon.reproduction.sections.moving_load
.whole_structure_pont_dat``) is run by the legacy port ``legacy.pontoon`` with the load on unit u
and on its mirror image 16 - u. Each suspected cause is removed in a subclass of the port (never
in ``legacy/pontoon.py`` itself), alone and together, and the asymmetry is measured:

* R per cycle (cumulative, as pont.out prints it) of both runs and the largest difference;
* the final largest deflection DEFL.Y of both runs (full precision, not the printed 6 decimals);
* the mirror residual max_j |y_u(j) - y_v(17 - j)| of the final deflections;
* whether the joint states of every cycle are mirror images.

Causes (numbered as in ``legacy/quirks/PONTOON-asymmetry.md``):

1. line 329/435 ``.01524`` (mirror partner 359/446 ``.1524``),
2. line 377/416 ``-.081`` (mirror partner 346/399 ``-.0083`` with the rotation's sign),
3. line 382/421 ``-.03333`` (mirror partner 342/395 ``-.0333`` with the rotation's sign),
4. line 111 zeroes the row of a hinged joint's rotation in KA but not its column (the entries of
   the rows below), and the decimals ``.0083`` (346/399), ``.0333`` (342/395) are not exact,
   so a member that locks at both ends and then unlocks one keeps a residual
   (11/280 - 13/420 - .0083) K L^2 = 57.6 in that column, which the factorisation uses when the
   residual lies below the diagonal and drops when it lies in the zeroed row (the mirror image);
5. (pcbasic as GW-BASIC by default only) single-precision ``SQR`` in lines 116, 132;
6. (a symmetric structure: unit 8) when two joints change in one cycle, lines 178/181/184 pick
   one and lines 197-206 take the others in index order, so the path of the member between them
   (and so its not-exactly-consistent decimals) depends on the index direction.

Usage::

    python scripts/measure_pontoon_asymmetry.py            # the port, all tables (~1 min)
    python scripts/measure_pontoon_asymmetry.py --pcbasic  # also pcbasic confirmation runs

The figures quoted in legacy/quirks/PONTOON-asymmetry.md and tests/test_pontoon_asymmetry.py
come from this script.
"""
from __future__ import annotations

import argparse
import sys
from dataclasses import dataclass, field
from fractions import Fraction
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from legacy import pontoon as lp  # noqa: E402
from pontoon.reproduction.sections.moving_load import whole_structure_pont_dat  # noqa: E402

TEMPLATE_PATH = ROOT / "legacy" / "cases" / "appendix_h" / "PONT-exact.DAT"
INI_PATH = ROOT / "legacy" / "cases" / "appendix_h" / "PCBASIC.INI"
UNITS = 15
PAIRS = ((1, 15), (7, 9), (8, 8))

#: a replacement of a decimal literal: a literal text (single precision, as the program's own
#: literals; a leading '-' negates it) or an exact Fraction (evaluated as the double division
#: ``p# / q#``, as the BASIC text ``(p# / q#)`` would be)
Repl = "str | Fraction"

#: causes 1-3: the mirror partner's literal (with the sign the mirror image needs)
MIRROR_LITERALS = {".01524": ".1524", ".081": "-.0083", ".03333": "-.0333"}
#: the exact fractions of every decimal literal of subroutines 14-21 (QUIRK 6 of PONTOON.md)
EXACT = {".0976": Fraction(41, 420), ".0274": Fraction(23, 840), ".01524": Fraction(16, 105),
         ".1524": Fraction(16, 105), ".1143": Fraction(4, 35), ".0333": Fraction(1, 30),
         ".0107": Fraction(3, 280), ".0083": Fraction(1, 120), ".1357": Fraction(19, 140),
         ".081": Fraction(-1, 120), ".03333": Fraction(-1, 30)}
#: the six literals whose values decide both the mirror image (causes 1-3) and the residual of
#: cause 4: the three errors and their partners, exact
EXACT6 = {k: EXACT[k] for k in (".01524", ".1524", ".081", ".0083", ".03333", ".0333")}
#: the audit's correction (symbolic/audit_pontoon.py WRONG_LITERALS): the three errors exact,
#: their partners left as printed
AUDIT3 = {k: EXACT[k] for k in (".01524", ".081", ".03333")}
#: the other way round: the partners made as wrong as the errors (mirror images again)
SYMMETRISED_WRONG = {".1524": ".01524", ".0083": "-.081", ".0333": "-.03333"}


@dataclass(frozen=True)
class Variant:
    """One way of running the port: decimal literals replaced, and/or cause 4 removed."""

    name: str
    literals: dict = field(default_factory=dict)
    column_zero: bool = False
    note: str = ""


def _v(name, lits=None, col=False, note=""):
    return Variant(name, dict(lits or {}), col, note)


VARIANTS = {v.name: v for v in (
    _v("printed", note="appendix G as printed"),
    _v("-1", {".01524": ".1524"}, note="cause 1 removed (329/435 .01524 -> .1524)"),
    _v("-2", {".081": "-.0083"}, note="cause 2 removed (377/416 -.081 -> +.0083)"),
    _v("-3", {".03333": "-.0333"}, note="cause 3 removed (382/421 -.03333 -> +.0333)"),
    _v("-4", col=True, note="cause 4 removed (hinged rotation's column zeroed too)"),
    _v("-1-2-3", MIRROR_LITERALS, note="causes 1-3 removed: subs 14/16 and 15/17 mirror images"),
    _v("only 1", {".081": "-.0083", ".03333": "-.0333"}, True, note="causes 2-4 removed"),
    _v("only 2", {".01524": ".1524", ".03333": "-.0333"}, True, note="causes 1, 3, 4 removed"),
    _v("only 3", {".01524": ".1524", ".081": "-.0083"}, True, note="causes 1, 2, 4 removed"),
    _v("-1-2-3-4", MIRROR_LITERALS, True, note="causes 1-4 removed"),
    _v("exact6", EXACT6,
       note="the 3 errors and their partners exact (removes 1-3, and 4's residual)"),
    _v("exact-all", EXACT, note="every decimal of subs 14-21 exact"),
    _v("audit3", AUDIT3, note="the 3 errors exact, partners as printed (symbolic audit's fix)"),
    _v("sym-wrong-4", SYMMETRISED_WRONG, True,
       note="partners made as wrong as the errors, cause 4 removed"),
)}


def template() -> str:
    return TEMPLATE_PATH.read_text(encoding="latin-1")


def pont_dat(unit: int) -> str:
    """PONT.DAT of the whole 15-unit structure with 12000 per metre on ``unit``."""
    return whole_structure_pont_dat(unit, template())


def variant_class(variant: Variant) -> type:
    """A subclass of the port's ``Pontoon`` that runs ``variant`` (the port is not touched)."""
    lits = variant.literals

    class Patched(lp.Pontoon):
        def c(self, text):
            if text in lits:
                r = lits[text]
                ar = self.arith
                if isinstance(r, Fraction):
                    q = ar.div(ar.store(abs(r.numerator)), ar.store(r.denominator))
                    return ar.zero() - q if r < 0 else q
                if r.startswith("-"):
                    return ar.zero() - ar.lit(r[1:])
                return ar.lit(r)
            return super().c(text)

        def gosub_109(self):
            if not variant.column_zero:
                return super().gosub_109()
            # cause 4 removed: the entries K(r + d, 4 - d), d = 1..3, of the column of every
            # hinged joint's rotation r are given to lines 110-113 as 0 (the row already is);
            # K itself keeps them, so the accumulation of lines 319-452 is unchanged
            ex = self.arith.exact
            n = int(ex(self.n))
            saved = []
            for joint in range(1, n + 1):
                if ex(self.j_[joint]) == 0:
                    for d in (1, 2, 3):
                        r = 2 * joint + d
                        if r <= 2 * n:
                            saved.append((r, 4 - d, self.k_[r, 4 - d]))
                            self.k_[r, 4 - d] = 0
            try:
                super().gosub_109()
            finally:
                for r, c, v in saved:
                    self.k_[r, c] = v

    Patched.__name__ = f"Pontoon_{variant.name}"
    return Patched


@dataclass
class Run:
    """One run: R per cycle (printed text and float), joint states per cycle, final DEFL.Y."""

    unit: int
    r_text: list[str]
    r: list[float]
    states: list[tuple[str, ...]]
    y: np.ndarray
    screen: str

    @property
    def ymax(self) -> float:
        return float(self.y.max())

    @property
    def ymax_joint(self) -> int:
        return int(np.argmax(self.y)) + 1


def parse_pont_out(text: str) -> tuple[list[str], list[tuple[str, ...]]]:
    """R(S) as printed (line 98) and COND. per joint (line 101) of every cycle of a pont.out."""
    r, states = [], []
    for block in text.split("CYCLE LOADS;")[1:]:
        lines = block.replace("\r", "").split("\n")
        r.append(lines[1].split("=", 1)[1].strip())
        st = []
        for ln in lines[2:]:
            if ln.startswith(" FORCES"):
                break
            for cond in ("fixed (-)", "fixed (+)", "pin"):
                if ln.rstrip().endswith(cond) and ln.split()[0].isdigit():
                    st.append(cond)
                    break
        states.append(tuple(st))
    return r, states


def run_port(unit: int, variant: Variant | str = "printed", arithmetic: str = "x87") -> Run:
    """The port (subclassed for ``variant``) on the 15-unit structure loaded on ``unit``."""
    if isinstance(variant, str):
        variant = VARIANTS[variant]
    prog = variant_class(variant)(pont_dat(unit), masks="appendix-h", arithmetic=arithmetic)
    try:
        prog.program()
    except lp._End:
        pass
    ex = prog.arith.exact
    n = int(ex(prog.n))
    y = np.array([float(ex(prog.y_[i])) for i in range(1, n + 1)])
    r_text, states = parse_pont_out(prog.out.getvalue())
    return Run(unit, r_text, [float(t.replace("D", "E")) for t in r_text], states, y,
               prog.scr.getvalue())


def compare(a: Run, b: Run) -> dict:
    """The asymmetry of two runs whose loads are mirror images."""
    common = min(len(a.r), len(b.r))
    return {
        "cycles": (len(a.r), len(b.r)),
        "R": (a.r, b.r),
        "max_dR": max(abs(x - y) for x, y in zip(a.r[:common], b.r[:common])),
        "ymax": (a.ymax, b.ymax),
        "ymax_joint": (a.ymax_joint, b.ymax_joint),
        "mirror_residual": float(np.max(np.abs(a.y - b.y[::-1]))),
        "states_mirrored": len(a.states) == len(b.states) and all(
            s == t[::-1] for s, t in zip(a.states, b.states)),
    }


def asymmetry(u: int, v: int, variant: Variant | str = "printed", arithmetic: str = "x87") -> dict:
    a = run_port(u, variant, arithmetic)
    b = a if v == u else run_port(v, variant, arithmetic)
    return compare(a, b)


def signed_shares(u: int = 1, v: int = 15, arithmetic: str = "x87") -> str:
    """Each cause alone (the others removed): its signed asymmetry R_u(S) - R_v(S) per cycle and
    max DEFL.Y_u - max DEFL.Y_v, beside the printed program's and the sum of the three. Only
    meaningful where every run has the same events (units 1/15)."""
    rows = ["| case | " + " | ".join(f"dR({k})" for k in range(1, 5)) + " | d max DEFL.Y |",
            "|---|---|---|---|---|---|"]
    total = np.zeros(5)
    for name in ("printed", "only 1", "only 2", "only 3"):
        c = asymmetry(u, v, name, arithmetic)
        d = np.array([a - b for a, b in zip(c["R"][0][:4], c["R"][1][:4])]
                     + [c["ymax"][0] - c["ymax"][1]])
        if name != "printed":
            total += d
        rows.append(f"| {name} | " + " | ".join(f"{x:+.6f}" for x in d) + " |")
    rows.append("| sum of the three | " + " | ".join(f"{x:+.6f}" for x in total) + " |")
    return "\n".join(rows)


# -- stiffness snapshots: the mirror defect of K itself -----------------------------------------

def stiffness_snapshots(unit: int, variant: Variant | str = "printed",
                        arithmetic: str = "x87") -> list[tuple[np.ndarray, tuple[int, ...]]]:
    """K (full symmetric matrix from the band, as lines 319-452 left it) and J() at the start of
    every cycle's solution (line 63 GOSUB 109)."""
    if isinstance(variant, str):
        variant = VARIANTS[variant]
    base = variant_class(variant)
    snaps: list = []

    class Snap(base):
        def gosub_109(self):
            ex = self.arith.exact
            n2 = 2 * int(ex(self.n))
            a = np.zeros((n2, n2))
            for r in range(1, n2 + 1):
                for c in range(1, 5):
                    d = 4 - c
                    if r - d >= 1:
                        a[r - 1, r - 1 - d] = a[r - 1 - d, r - 1] = float(ex(self.k_[r, c]))
            snaps.append((a, tuple(int(ex(self.j_[i])) for i in range(1, n2 // 2 + 1))))
            return super().gosub_109()

    prog = Snap(pont_dat(unit), masks="appendix-h", arithmetic=arithmetic)
    try:
        prog.program()
    except lp._End:
        pass
    return snaps


def mirror_matrix(a: np.ndarray) -> np.ndarray:
    """The stiffness matrix of the mirror image: joints reversed, rotations negated."""
    n2 = a.shape[0]
    p = np.zeros((n2, n2))
    for j in range(n2 // 2):
        m = n2 // 2 - 1 - j
        p[2 * m, 2 * j] = 1.0
        p[2 * m + 1, 2 * j + 1] = -1.0
    return p @ a @ p.T


def residual_in_hinged_columns(a: np.ndarray,
                               states: tuple[int, ...]) -> list[tuple[int, int, float]]:
    """Non-zero entries (row, column, value; 1-based global rows) below the diagonal in the
    column of a hinged joint's rotation: what line 111 does not zero (cause 4)."""
    out = []
    n2 = a.shape[0]
    for joint, st in enumerate(states, start=1):
        col = 2 * joint
        if st == 0:
            for d in (1, 2, 3):
                if col + d <= n2 and a[col + d - 1, col - 1] != 0:
                    out.append((col + d, col, float(a[col + d - 1, col - 1])))
    return out


# -- pcbasic --------------------------------------------------------------------------------

def basic_source(variant: Variant | str) -> str:
    """PONTOON.BAS (Appendix H's masks) with ``variant``'s literals replaced in lines 319-452:
    a literal by the literal (a negative one in parentheses), a Fraction by ``(p# / q#)``."""
    from legacy.oracle import pontoon_source

    if isinstance(variant, str):
        variant = VARIANTS[variant]
    if variant.column_zero:
        raise ValueError("cause 4's removal is a patch of the port, not of the BASIC text")
    out = []
    for line in pontoon_source("appendix-h").split("\r\n"):
        number = line.split(" ", 1)[0]
        if number.isdigit() and 319 <= int(number) <= 452:
            head, body = line.split(" ", 1)
            for text, r in variant.literals.items():
                if isinstance(r, Fraction):
                    sign = "-" if r < 0 else ""
                    rep = f"({sign}{abs(r.numerator)}# / {r.denominator}#)"
                else:
                    rep = f"({r})" if r.startswith("-") else r
                body = body.replace(f" {text} ", f" {rep} ")
            line = f"{head} {body}"
        out.append(line)
    return "\r\n".join(out)


def run_pcbasic(unit: int, variant: Variant | str = "printed", double: bool = True) -> Run:
    """The transcribed PONTOON.BAS (literals replaced for ``variant``) under pcbasic; ``double``
    passes legacy/cases/appendix_h/PCBASIC.INI (/D: SQR in double)."""
    from legacy.oracle import run_basic

    inputs: dict = {"PONT.DAT": pont_dat(unit)}
    if double:
        inputs["PCBASIC.INI"] = INI_PATH.read_bytes()
    run = run_basic("PONTOON", inputs, source=basic_source(variant), timeout=300)
    out = run.files.get("PONT.OUT", b"")
    text = out.decode("latin-1") if isinstance(out, bytes) else out
    r_text, states = parse_pont_out(text)
    return Run(unit, r_text, [float(t.replace("D", "E")) for t in r_text], states,
               np.array([]), run.stdout if isinstance(run.stdout, str) else "")


# -- report ---------------------------------------------------------------------------------

def _fmt_r(r: list[float]) -> str:
    return ", ".join(f"{x:.10f}".rstrip("0") for x in r)


def table(variants: list[str], arithmetic: str = "x87", pairs=PAIRS) -> str:
    rows = ["| variant | units | cycles | R per cycle (u) | R per cycle (v) | max abs dR | "
            "max DEFL.Y u / v (joint) | mirror residual (m) | states mirrored |",
            "|---|---|---|---|---|---|---|---|---|"]
    for name in variants:
        for u, v in pairs:
            c = asymmetry(u, v, name, arithmetic)
            (ya, yb), (ja, jb) = c["ymax"], c["ymax_joint"]
            rows.append(
                f"| {name} | {u} / {v} | {c['cycles'][0]} / {c['cycles'][1]} | "
                f"{_fmt_r(c['R'][0])} | {_fmt_r(c['R'][1])} | {c['max_dR']:.3g} | "
                f"{ya:.6f} ({ja}) / {yb:.6f} ({jb}) | {c['mirror_residual']:.3g} | "
                f"{'yes' if c['states_mirrored'] else 'no'} |")
    return "\n".join(rows)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--pcbasic", action="store_true", help="also run pcbasic (~20 s a run)")
    args = ap.parse_args(argv)
    print("## The port, x87 arithmetic (QuickBASIC: Appendix H's run)\n")
    print(table(list(VARIANTS)))
    print("\n## Signed shares, units 1 / 15 (x87)\n")
    print(signed_shares())
    print("\n## The port, pcbasic's arithmetic (mbf: SQR single; mbf-double: /D)\n")
    for ar in ("mbf", "mbf-double"):
        print(f"\n### {ar}\n")
        print(table(["printed", "-1-2-3", "-1-2-3-4", "exact6"], ar, pairs=PAIRS[:2]))
    print("\n## Stiffness matrix K: max |K - mirror(K)| at each cycle's solution (x87)\n")
    for unit, other, name in ((7, 9, "-1-2-3"), (8, 8, "-1-2-3"), (8, 8, "exact6"),
                              (8, 8, "exact-all")):
        sa = stiffness_snapshots(unit, name)
        sb = sa if other == unit else stiffness_snapshots(other, name)
        defects = [f"{np.max(np.abs(a - mirror_matrix(b))):.3g}"
                   + ("" if s == t[::-1] else " (states differ)") for (a, s), (b, t) in zip(sa, sb)]
        print(f"- units {unit} / {other}, {name}: {', '.join(defects)}")
    for unit in (7, 9):
        for c, (a, s) in enumerate(stiffness_snapshots(unit, "-1-2-3"), start=1):
            res = [(r, col, round(val, 6)) for r, col, val in residual_in_hinged_columns(a, s)
                   if abs(val) > 1e-3]
            if res:
                print(f"- unit {unit}, -1-2-3, cycle {c}: entries below the diagonal in hinged "
                      f"rotation columns (row, column, value): {res}")
    print(f"- (11/280 - 13/420 - single(.0083)) * K * L^2 = "
          f"{(11 / 280 - 13 / 420 - float(np.float32(.0083))) * 12000 * 144:.6f}")
    print("\n## Entry 7: joint events of units 7 and 9 under pcbasic's default arithmetic (mbf)\n")
    for unit in (7, 9):
        events = [ln.strip() for ln in run_port(unit, "-1-2-3-4", "mbf").screen.splitlines()
                  if "JOINT" in ln or ln.startswith("R(")]
        print(f"- unit {unit}, -1-2-3-4: {'; '.join(events)}")
    if args.pcbasic:
        print("\n## pcbasic (transcribed PONTOON.BAS, Appendix H masks)\n")
        for name, double, pairs in (("printed", True, PAIRS[:2]), ("printed", False, PAIRS[:1]),
                                    ("-1-2-3", True, PAIRS[:2]), ("exact6", True, PAIRS[1:2])):
            arith = "mbf-double" if double else "mbf"
            for u, v in pairs:
                a, b = run_pcbasic(u, name, double), run_pcbasic(v, name, double)
                same = (a.r_text == run_port(u, name, arith).r_text
                        and b.r_text == run_port(v, name, arith).r_text)
                mirrored = len(a.states) == len(b.states) and all(
                    s == t[::-1] for s, t in zip(a.states, b.states))
                print(f"- {name}, {'/D' if double else 'default'}, units {u} / {v}: "
                      f"R {a.r_text} / {b.r_text}; port ({arith}) identical: {same}; "
                      f"states mirrored: {mirrored}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
