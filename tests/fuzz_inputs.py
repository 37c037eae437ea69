"""Generators of the input fuzz test (issue 12, "Must show").

Three input formats, each generated valid and then, most of the time, mutated: the TOML case
file (golden/reference/case-format.toml), PONTOON's PONT.DAT (appendix G lines 6-22) and the
Fortran programs' PARAMS/LOADS files (appendix A), together with the command-line options of
``pontoon solve``.  The invariant each run must keep is tests/fuzz_runs.py's ``check_run``.

Used by tests/test_fuzz_inputs.py (a few hundred examples under CI) and by
scripts/fuzz_inputs.py (10 000, recorded in docs/fuzz.md).
"""
from __future__ import annotations

import math
import re

from hypothesis import strategies as st


# --- values: ordinary, edge and wrong -----------------------------------------------------------

EDGE_NUMBERS = ["0", "0.0", "-0.0", "-1", "1e-30", "1e30", "1e-31", "1e31", "5e-324", "1e-300",
                "1.8e308", "1e308", "1e400", "-1e400", "nan", "inf", "-inf", "1_0", "0_0.6",
                "2147483648", "18446744073709551616", "1e9"]
EDGE_TEXT = ['"0.6"', "true", "[]", "{}", '"\u0663"', '"x"', "[1, 2]", "{ a = 1 }"]
EDGE_TOKENS = ["/", ",", "abc", "\u0661\u0665", "0_0.6", "1e400", "1E+", "1D2", "+.5", "-", "",
               "nan", "Infinity", "1,2", "1 2", "\x1a", "; comment"]


def chance(p: float) -> st.SearchStrategy[bool]:
    """True with probability about ``p`` (hypothesis favours the first of sampled_from's
    elements, so a plain float draw below p would be True far more often than p)."""
    k = max(1, round(100 * p))
    return st.sampled_from([False] * (100 - k) + [True] * k)


def reals(low: float, high: float) -> st.SearchStrategy[float]:
    """Log-uniform-ish positive reals between low and high, as short decimals."""
    return st.floats(math.log10(low), math.log10(high)).map(lambda e: float(f"{10 ** e:.4g}"))


@st.composite
def numbers(draw, low: float, high: float, edge: float = 0.03) -> str:
    """A number for a text format: mostly valid, sometimes one of the edge spellings."""
    if draw(chance(edge)):
        return draw(st.sampled_from(EDGE_NUMBERS))
    return repr(draw(reals(low, high)))


# --- the structures ---------------------------------------------------------------------------

@st.composite
def sizes(draw) -> int:
    """Mostly small chains; a few long ones, up to 10**4 modules."""
    if draw(chance(0.9)):
        return draw(st.integers(1, 12))
    return draw(st.integers(13, 200) if draw(chance(0.9)) else st.sampled_from([1000, 3000, 10_000]))


@st.composite
def module_table(draw, beams: bool) -> dict[str, str]:
    height = draw(reals(0.05, 5))
    draft = float(f"{height * draw(st.floats(0.05, 0.95)):.4g}")
    # stable in pitch (eq 3.5): GM_L = d/2 + L^2/(12 d) - D/2 > 0 when L^2 > 6 d D
    length = draw(reals(1.05 * (6 * draft * height) ** 0.5, 100))
    table = {"length": repr(length), "breadth": repr(draw(reals(0.05, 20))),
             "height": repr(height), "draft": f"{draft:.4g}"}
    if beams or draw(st.booleans()):
        table["EI"] = draw(numbers(1e2, 1e9, 0.02))
    return table


@st.composite
def connection_table(draw) -> dict[str, str]:
    kind = draw(st.sampled_from(["hinged", "elastic", "rigid", "hinged-rigid"]))
    table = {"kind": f'"{kind}"'}
    if kind == "elastic":
        table["stiffness"] = draw(numbers(1e-2, 1e6))
    if kind == "hinged-rigid":
        table["lock_positive"] = draw(numbers(1e-4, 0.1))
        if draw(st.booleans()):
            table["lock_negative"] = draw(numbers(1e-4, 0.1))
    return table


def _toml(sections: list[tuple[str, dict[str, str]]]) -> str:
    out = []
    for header, table in sections:
        out.append(header)
        out += [f"{k} = {v}" for k, v in table.items()]
        out.append("")
    return "\n".join(out)


@st.composite
def loads_table(draw, n: int, edge: float = 0.03) -> dict[str, str]:
    table = {}
    for name, count in (("centre_forces", n), ("uniform", n), ("joint_forces", n + 1),
                        ("centre_moments", n), ("joint_moments", n + 1)):
        if draw(chance(0.7 if name == "centre_forces" else 0.2)):
            k = draw(st.integers(1, min(count, 4)))
            keys = draw(st.lists(st.integers(1, count), min_size=k, max_size=k, unique=True))
            table[name] = "{ " + ", ".join(f'"{i}" = {draw(numbers(1, 1e4, edge))}'
                                           for i in keys) + " }"
    return table


@st.composite
def case_files(draw) -> tuple[str, int, bool]:
    """(TOML text, number of modules, whether the beams formulation can apply)."""
    n = draw(sizes())
    beams = draw(st.booleans())
    sections = [("[water]", {"density": draw(numbers(1, 2000, 0.02)), "g": draw(numbers(1, 10, 0.02))})]
    if draw(chance(0.8)) or n > 50:
        sections.append(("[module]", draw(module_table(beams))))
        sections.append(("[structure]", {"modules": str(n)} | (
            {"gap": draw(numbers(1e-3, 0.1))} if draw(chance(0.2)) else {}) | (
            {"symmetric_half": "true"} if draw(chance(0.2)) else {})))
    else:
        sections += [("[[modules]]", draw(module_table(beams))) for _ in range(n)]
    sections.append(("[connection]", draw(connection_table())))
    for j in draw(st.lists(st.integers(2, max(2, n)), max_size=3, unique=True)) if n > 1 else []:
        sections.append(("[[joints]]", {"index": str(j)} | draw(connection_table())))
    sections.append(("[loads]", draw(loads_table(n))))
    if draw(chance(0.2)):
        sections.append(("[solve]", {"formulation": '"beams"' if beams else '"rigid-modules"'}))
    return _toml(sections), n, beams


@st.composite
def pont_dats(draw) -> tuple[str, int]:
    """(PONT.DAT text as PONTINPUT1 writes it, number of members)."""
    n = draw(sizes())
    N = n + 1
    num = lambda lo, hi: draw(numbers(lo, hi, 0.02))          # noqa: E731
    lines = [f" {draw(st.sampled_from([1, 2, 3]))}            ; Structure type",
             f" {N}            ; Number of Nodes", f" {num(1e6, 1e11)}  ; Modulus of Elasticity"]
    const_i, const_k = draw(st.booleans()) or n > 50, draw(st.booleans()) or n > 50
    lines.append(f" {1 if const_i else 0}            ; IF=1 Constant I ELSE variable I")
    lines += [f" {num(1e-3, 10)}" for _ in range(1 if const_i else n)]
    lines.append(f" {1 if const_k else 0}            ; IF=1 Constant K ELSE variable I")
    lines += [f" {num(1e2, 1e5)}" for _ in range(1 if const_k else n)]
    lines += [f" {num(1e-4, 0.1)}          ; Positive Rigid Rotation",
              f" {num(1e-4, 0.1)}          ; Negative Rigid Rotation",
              f" {num(1, 50)}           ; Member Lengths"]
    m7, m8, m9, m10 = (draw(st.booleans()) for _ in range(4))
    m9 = m9 and not m10
    lines.append("             ".join(f" {int(c)}" for c in (1, m7, m8, m9, m10)))
    lines.append("; Load-Codes: Distributed; joint-Moment-& Forces")
    if m9:
        lines.append(f" {num(1, 1e4)}")
    if m10:
        lines += [f" {num(1, 1e4)}" for _ in range(n)]
    if m7:
        lines += [f" {num(1, 1e5)}" for _ in range(N)]
    if m8:
        lines += [f" {num(1, 1e4)}" for _ in range(N)]
    return "\n".join(lines) + "\n", n


@st.composite
def fortran_inputs(draw) -> tuple[str, str, list[str], int]:
    """(PARAMS text, LOADS text, the --fortran options, NP)."""
    npont = draw(sizes())
    B, D = draw(reals(0.1, 5)), draw(reals(0.1, 2))
    T = float(f"{D * draw(st.floats(0.05, 0.9)):.4g}")
    L = draw(reals(1.05 * (6 * T * D) ** 0.5, 20))         # stable in pitch (eq 3.5)
    d2 = T * draw(st.floats(0.05, 0.9))
    params = [repr(L), repr(B), repr(D), f"{T:.4g}", f"{T:.4g}", f"{d2:.4g}",
              draw(numbers(1e-3, 0.05, 0.02)), repr(D), "9.81", "1000."]
    loads = [draw(numbers(1, 100, 0.02)) if draw(chance(0.3)) else "0."
             for _ in range(2 * npont)]
    connection = draw(st.sampled_from(["hinged", "elastic", "rigid", "hinged-rigid"]))
    options = ["--pontoons", str(npont), "--connection", connection]
    if connection == "elastic":
        options += ["--ke", draw(numbers(1, 1e5))]
    if draw(st.booleans()):
        options += ["--ei", draw(numbers(1e2, 1e8))]
    return "\n".join(params) + "\n", "\n".join(loads) + "\n", options, npont


# --- mutations ----------------------------------------------------------------------------------

@st.composite
def mutated(draw, text: str, tokens: list[str]) -> str:
    """``text`` with 0 to 3 mutations: a line deleted, duplicated, truncated, or a value replaced
    by an edge value; sometimes raw bytes."""
    lines = text.split("\n")
    for _ in range(draw(st.integers(0, 3))):
        if not lines:
            break
        k = draw(st.integers(0, len(lines) - 1))
        op = draw(st.sampled_from(["delete", "duplicate", "truncate", "value", "value", "insert"]))
        if op == "delete":
            del lines[k]
        elif op == "duplicate":
            lines.insert(k, lines[k])
        elif op == "truncate":
            lines[k] = lines[k][:draw(st.integers(0, max(0, len(lines[k]) - 1)))]
        elif op == "insert":
            lines.insert(k, draw(st.sampled_from(tokens)))
        else:
            line = lines[k]
            found = list(re.finditer(r"[-+]?[0-9.]+(?:[eEdD][-+]?[0-9]+)?", line))
            if found:
                m = draw(st.sampled_from(found))
                lines[k] = line[:m.start()] + draw(st.sampled_from(tokens)) + line[m.end():]
    return "\n".join(lines)


TOML_TOKENS = EDGE_NUMBERS + EDGE_TEXT + ["colour = 3", "[module]", "[[joints]]", "index = 99",
                                          'kind = "welded"', "modules = 0", "draft = 99"]
TEXT_TOKENS = EDGE_NUMBERS + EDGE_TOKENS

# --- command-line options ---------------------------------------------------------------------

@st.composite
def solve_options(draw, beams_possible: bool = True) -> list[str]:
    opts = []
    if draw(chance(0.4)):
        opts += ["--formulation", draw(st.sampled_from(["rigid-modules", "beams"] if beams_possible
                                                        else ["rigid-modules"]))]
    if draw(chance(0.2)):
        opts += ["--coefficients", draw(st.sampled_from(["printed", "derived"]))]
    if draw(chance(0.1)):
        opts += ["--rules", draw(st.sampled_from(["physical", "pontoon"]))]
    return opts


@st.composite
def output_options(draw, n: int) -> list[tuple[str, str]]:
    """(option, path relative to the run's folder); a folder that is missing now and then.
    The text outputs of a long chain are left out (they hold every step, which is the output
    engineer's part of issue 12: finding 7)."""
    outs = []
    if n <= 200:
        for opt in ("--json", "--report"):
            if draw(chance(0.4)):
                outs.append((opt, draw(st.sampled_from([f"out{opt[2:]}.txt", f"missing/{opt}.txt",
                                                        f"sub/{opt[2:]}.txt"]))))
    return outs
