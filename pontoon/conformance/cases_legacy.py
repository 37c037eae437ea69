"""Legacy cases of the conformance suite: the thesis's seven programs, run as they were.

Fortran (appendices A-E): the Table 1 pontoons (legacy/cases/table1) for every program, and a few
fixed variations (other NP, loads of both signs, other joint geometry), the expected ``fort.1``
and screen output from the compiled originals (gfortran -std=legacy -O0 -ffixed-form; REAL is
IEEE single precision, one rounding per operation).

BASIC (appendices F-G): PONTINPUT1's dialogue for Appendix H (the PONT.DAT it writes), PONTOON
on Appendix H's input under GW-BASIC ``/D`` (pcbasic with ``double=True``) and on three generated
PONT.DATs with unlocking, the expected ``PONT.OUT`` from pcbasic 2.0.8 (Microsoft Binary Format
arithmetic).  Variants: the PONTOON port's x87 model (QuickBASIC on an x87 FPU, the arithmetic
that printed Appendix H: 300 of its 300 fields) and IEEE double.
"""
from __future__ import annotations

import tempfile
from pathlib import Path

from legacy import oracle

ROOT = Path(__file__).resolve().parents[2]
TABLE1 = ROOT / "legacy" / "cases" / "table1"
APPX_H = ROOT / "legacy" / "cases" / "appendix_h"
RECORDINGS = ROOT / "tests" / "recordings" / "pcbasic_pontoon"

GFORTRAN = "compiled original legacy/sources/{p}.f, gfortran -std=legacy -O0 -ffixed-form"
PCBASIC = "original legacy/sources/{p}.BAS under pcbasic 2.0.8{d}"

BYTES = {"rule": "bytes", "reason": "the original's printed text: a faithful port writes the "
         "same bytes (numbers as the original's formatter prints them)"}


def _params(values) -> str:
    return "".join(f"{v}\n" for v in values)


T1 = (TABLE1 / "T1PARAM").read_text().split()


def _loads(np_: int, entries: dict[int, float]) -> str:
    return _params(entries.get(i, "0.") for i in range(1, 2 * np_ + 1))


def fortran_cases() -> list[tuple[str, str, dict[str, str], str, str]]:
    """(id, program, files, dialogue, description) of every Fortran case."""
    t1 = {"T1PARAM": (TABLE1 / "T1PARAM").read_text(), "T1LOAD": (TABLE1 / "T1LOAD").read_text()}
    up = {"T1PARAM": t1["T1PARAM"], "T1LOADUP": (TABLE1 / "T1LOADUP").read_text()}
    out = []
    for p in ("HINGE", "ELASTIC", "RIGID"):
        ke = "100\n" if p == "ELASTIC" else ""
        out.append((f"{p.lower()}_table1", p, t1, f"T1PARAM\n9\nT1LOAD\n{ke}",
                    f"{p} on the Table 1 pontoons, NP = 9, 15 kg on pontoon 5"
                    + (", KE = 100" if ke else "")))
        for np_, loads, what in ((3, {3: -7.5, 4: 0.4}, "NP = 3, an upward load and a moment"),
                                 (15, {9: 12.0, 17: -4.0, 29: 6.5}, "NP = 15, three loads of "
                                  "both signs")):
            files = {"PAR": _params(T1[:4] + ["0.007", "0.005", "0.02", "0.15"] + T1[8:]),
                     "LD": _loads(np_, loads)}
            out.append((f"{p.lower()}_np{np_}", p, files, f"PAR\n{np_}\nLD\n{ke}",
                        f"{p}: {what}, other joint geometry (D1 0.007, L1 0.02, H 0.15)"))
    for p in ("RIGID1", "RIGID2"):
        out.append((f"{p.lower()}_table1_down", p, t1, "T1PARAM\n9\nT1LOAD\n",
                    f"{p} on the Table 1 pontoons, 15 kg down on pontoon 5 (never locks: QUIRK)"))
        out.append((f"{p.lower()}_table1_up", p, up, "T1PARAM\n9\nT1LOADUP\n",
                    f"{p} on the Table 1 pontoons, 15 kg up on pontoon 5: joints lock"))
        files = {"PAR": _params(T1[:4] + ["0.006", "0.005", "0.01", "0.2"] + T1[8:]),
                 "LD": _loads(11, {9: -20.0})}
        out.append((f"{p.lower()}_np11_up", p, files, "PAR\n11\nLD\n",
                    f"{p}: NP = 11, 20 kg up, a smaller locking angle"))
    return out


def _fortran_case(cid, program, files, dialogue, description, exes) -> tuple[dict, dict]:
    run = oracle.run_fortran(exes[program], files, dialogue, timeout=300.0)
    if run.returncode != 0:
        raise RuntimeError(f"{cid}: the compiled original failed: {run.stderr}")
    src = GFORTRAN.format(p=program)
    case = {"id": cid, "kind": "legacy", "program": program, "format": "fortran-dialogue",
            "description": description, "inputs": {n: f"input/{n}" for n in files},
            "stdin": "input/stdin.txt", "main_input": None,
            "outputs": {"fort.1": {"file": "expected/fort.1", "source": src, "compare": "bytes",
                                   "arithmetic": "IEEE single precision (REAL*4), gfortran -O0"},
                        "stdout": {"file": "expected/stdout.txt", "source": src,
                                   "compare": "bytes", "arithmetic": "as fort.1"}},
            "variants": [], "tolerances": {"fort.1": BYTES, "stdout": BYTES}, "options": {}}
    data = {f"input/{n}": t.encode("latin-1") for n, t in files.items()}
    data["input/stdin.txt"] = dialogue.encode("latin-1")
    data["expected/fort.1"] = run.files["fort.1"]
    data["expected/stdout.txt"] = run.stdout.encode("latin-1")
    return case, data


def _decode(name: str) -> dict[str, str]:
    import importlib.util
    import sys
    mod = sys.modules.get("pontdat_cases")
    if mod is None:
        spec = importlib.util.spec_from_file_location("pontdat_cases",
                                                      ROOT / "tests" / "pontdat_cases.py")
        mod = importlib.util.module_from_spec(spec)
        sys.modules["pontdat_cases"] = mod
        spec.loader.exec_module(mod)
    return mod.decode_recording((RECORDINGS / f"{name}.txt").read_text(encoding="latin-1"))[1]


def _pontoon_port(text: str, masks: str, arithmetic: str) -> bytes:
    from legacy import pontoon as port
    try:
        out, _ = port.run(text, masks=masks, arithmetic=arithmetic)
    except port.PontoonError as exc:      # a run-time error of the original: its output so far
        out = exc.args[1] if len(exc.args) > 1 else ""
    return out.encode("latin-1")


def _pontoon_case(cid, description, pont_dat: bytes, double: bool, masks: str) -> tuple[dict, dict]:
    inputs = {"PONT.DAT": pont_dat}
    if double:
        inputs["PCBASIC.INI"] = (APPX_H / "PCBASIC.INI").read_bytes()
    source = oracle.pontoon_source(masks) if masks != "printed" else None
    run = oracle.run_basic("PONTOON", inputs, "", source=source, timeout=900.0)
    src = PCBASIC.format(p="PONTOON", d=" with PCBASIC.INI double=True (GW-BASIC /D)" if double
                         else "") + (f", masks {masks}" if masks != "printed" else "")
    arith = "mbf-double" if double else "mbf"
    text = pont_dat.decode("latin-1")
    variants = []
    data = {f"input/{n}": b for n, b in inputs.items()}
    data["expected/PONT.OUT"] = run.files["PONT.OUT"]
    for model, why in (("x87", "QuickBASIC on an x87 FPU (80-bit intermediates): the arithmetic "
                        "that printed Appendix H (legacy/quirks/PCBASIC-vs-QB.md)"),
                       ("ieee", "IEEE double arithmetic instead of Microsoft Binary Format "
                        "(legacy/quirks/PCBASIC-vs-QB.md)")):
        out = _pontoon_port(text, masks, model)
        if out != run.files["PONT.OUT"]:
            data[f"variants/PONT.OUT.{model}"] = out
            variants.append({"name": f"arithmetic {model}", "output": "PONT.OUT",
                             "file": f"variants/PONT.OUT.{model}", "explains": why,
                             "reference": "legacy/quirks/PCBASIC-vs-QB.md",
                             "source": f"legacy.pontoon port, arithmetic={model!r}, masks={masks!r}"})
    case = {"id": cid, "kind": "legacy", "program": "PONTOON", "format": "pont-dat",
            "description": description, "inputs": {n: f"input/{n}" for n in inputs},
            "stdin": None, "main_input": "input/PONT.DAT",
            "outputs": {"PONT.OUT": {"file": "expected/PONT.OUT", "source": src,
                                     "compare": "bytes", "arithmetic": arith}},
            "variants": variants, "tolerances": {"PONT.OUT": BYTES},
            "options": {"arithmetic": arith, "masks": masks, "double": double}}
    return case, data


def _pontinput1_case() -> tuple[dict, dict]:
    from legacy import pontinput1
    dialogue = (APPX_H / "PONTINP1.in").read_bytes().decode("latin-1")
    run = oracle.run_basic("PONTINP1", {}, dialogue, timeout=900.0)
    data = {"input/stdin.txt": dialogue.encode("latin-1"),
            "expected/PONT.DAT": run.files["PONT.DAT"]}
    variants = []
    x87 = pontinput1.run(dialogue, "x87")[0].encode("latin-1")
    if x87 != run.files["PONT.DAT"]:
        data["variants/PONT.DAT.x87"] = x87
        variants.append({"name": "arithmetic x87", "output": "PONT.DAT",
                         "file": "variants/PONT.DAT.x87",
                         "explains": "QuickBASIC reads the typed 3.2 and .01 as doubles and "
                                     "writes them so; GW-BASIC keeps a single and writes "
                                     "3.200000047683716 (legacy/cases/appendix_h/README.md)",
                         "reference": "legacy/quirks/PCBASIC-vs-QB.md",
                         "source": "legacy.pontinput1 port, arithmetic='x87'"})
    case = {"id": "pontinput1_appendix_h", "kind": "legacy", "program": "PONTINPUT1",
            "format": "basic-dialogue", "description": "PONTINPUT1's menu dialogue answered with "
            "Appendix H's header (legacy/cases/appendix_h/README.md): the PONT.DAT it writes",
            "inputs": {}, "stdin": "input/stdin.txt", "main_input": None,
            "outputs": {"PONT.DAT": {"file": "expected/PONT.DAT", "compare": "bytes",
                                     "source": PCBASIC.format(p="PONTINP1", d=""),
                                     "arithmetic": "mbf (GW-BASIC's numbers as pcbasic keeps "
                                                   "and prints them)"}},
            "variants": variants, "tolerances": {"PONT.DAT": BYTES},
            "options": {"arithmetic": "mbf"}}
    return case, data


def _appendix_h_thesis_case() -> tuple[dict, dict]:
    """Appendix H itself: the 300 fields the thesis prints, compared to every printed digit."""
    golden = ROOT / "golden" / "appendix_h.txt"
    case = {"id": "pontoon_appendix_h_thesis", "kind": "legacy", "program": "PONTOON",
            "format": "pont-dat", "description": "PONTOON on Appendix H's input with the masks "
            "that give Appendix H's layout (the port's --masks appendix-h, legacy/pontoon.py "
            "MASKS; the printed masks cannot have produced it: golden/README.md): the 300 fields the thesis prints",
            "inputs": {"PONT.DAT": "input/PONT.DAT"}, "stdin": None,
            "main_input": "input/PONT.DAT",
            "outputs": {"PONT.OUT": {"file": "expected/appendix_h.txt", "compare": "appendix-h-fields",
                                     "source": "the thesis: Appendix H, lines 4967-5191, as "
                                               "golden/appendix_h.txt transcribes it (each field "
                                               "with its thesis line)",
                                     "arithmetic": "x87 (QuickBASIC on an x87 FPU) reproduces all "
                                                   "300 fields; pcbasic's MBF under /D 294"}},
            "variants": [], "options": {"arithmetic": "x87", "masks": "appendix-h", "double": True},
            "tolerances": {"PONT.OUT": {"rule": "every printed digit of the 300 fields "
                                        "(golden.appendix_h.compare)", "reason": "Appendix H "
                                        "prints each field to the digits its mask shows: a field "
                                        "matches when the port's text determines each of them"}}}
    return case, {"input/PONT.DAT": (APPX_H / "PONT-exact.DAT").read_bytes(),
                  "expected/appendix_h.txt": golden.read_bytes()}


def build(progress=print):
    """Every legacy case as (case.json dict, {relative path: bytes})."""
    with tempfile.TemporaryDirectory(prefix="conformance-gfortran-") as tmp:
        exes = {p: oracle.compile_fortran(p, Path(tmp)) for p in oracle.FORTRAN_PROGRAMS}
        for spec in fortran_cases():
            progress(f"legacy {spec[0]} (gfortran)")
            yield _fortran_case(*spec, exes)
    progress("legacy pontinput1_appendix_h (pcbasic)")
    yield _pontinput1_case()
    progress("legacy pontoon_appendix_h (pcbasic /D)")
    yield _pontoon_case("pontoon_appendix_h", "PONTOON as printed on Appendix H's input "
                        "(PONT-exact.DAT: 3.2# and .01# read as exact doubles), GW-BASIC /D",
                        (APPX_H / "PONT-exact.DAT").read_bytes(), True, "printed")
    yield _appendix_h_thesis_case()
    for name in ("case006", "case016", "case025"):
        progress(f"legacy pontoon_{name} (pcbasic)")
        sec = _decode(name)
        yield _pontoon_case(f"pontoon_generated_{name}", "PONTOON as printed on a generated "
                            f"PONT.DAT with locking and unlocking (tests/recordings/"
                            f"pcbasic_pontoon/{name}.txt)", sec["PONT.DAT"].encode("latin-1"),
                            False, "printed")
