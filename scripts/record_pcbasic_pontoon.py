#!/usr/bin/env python
"""Record pcbasic running the transcribed PONTOON.BAS on the generated PONT.DAT cases.

    python scripts/record_pcbasic_pontoon.py              # all cases (about an hour)
    python scripts/record_pcbasic_pontoon.py --resume     # keep recordings that are still current
    python scripts/record_pcbasic_pontoon.py --only case003,case017
    python scripts/record_pcbasic_pontoon.py --measure    # the port against the recordings

For every case of ``tests/pontdat_cases.py:fixed_cases()`` it writes
``tests/recordings/pcbasic_pontoon/<name>.txt``: a header (source, pcbasic version, PONTOON.BAS
git blob, the case), then the sections ``PONT.DAT``, ``pcbasic.pont.out``, ``pcbasic.screen``
(legacy.oracle.run_basic('PONTOON', {'PONT.DAT': text}): GW-BASIC as pcbasic runs it by default)
and, for the cases with N <= 12 (``pontdat_cases.DOUBLE_MAX_N``; the others would double a
long recording), ``pcbasic-double.pont.out``, ``pcbasic-double.screen`` (the same run folder
with a PCBASIC.INI saying ``double=True``: GW-BASIC's /D, SQR and ^ in double precision). Then
``MANIFEST.json``: PONTOON.BAS's git blob hash, pcbasic's version, the generator's seed, and per
case its outcome, cycles, events and the sha256 of every section.

Before recording it checks, in one pcbasic run, that the comparison is fair
(legacy/quirks/PCBASIC-vs-QB.md): PONTINPUT1's own lines 93-107, fed every case's values, write
exactly the text of :meth:`PontDat.text`, and PONTOON's own lines 6-22 read back exactly the
intended numbers (the MBF bytes of every variable, through ``MKD$``). It stops if not.

pcbasic takes seconds per run; at most two runs go at once (``--jobs``, default 2).
"""
from __future__ import annotations

import argparse
import concurrent.futures as cf
import hashlib
import json
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))
sys.path.insert(0, str(ROOT))

import pontdat_cases as pc  # noqa: E402
from legacy import oracle  # noqa: E402

OUT = ROOT / "tests" / "recordings" / "pcbasic_pontoon"
SOURCE = ROOT / "legacy" / "sources" / "PONTOON.BAS"
PCBASIC_INI_DOUBLE = "[pcbasic]\r\ndouble=True\r\n"
TIMEOUT = 900.0


def pcbasic_version() -> str:
    import pcbasic
    return pcbasic.__version__


# ------------------------------------------------------------------------------------------
# the fairness check: PONTINPUT1 lines 93-107 write, PONTOON lines 6-22 read, under pcbasic
# ------------------------------------------------------------------------------------------

CHECK_BAS = r"""
10 DEFDBL A-Z: DEFINT I-J
11 DIM AI(299), KK(299), P(299), AF(300), M(300)
12 OPEN "I", 2, "VALS.TXT": INPUT #2, NC
13 FOR JC = 1 TO NC
14 INPUT #2, M0, N, EE, M2
15 IF M2 = 1 THEN INPUT #2, AI ELSE FOR I = 1 TO N - 1: INPUT #2, AI(I): NEXT I
16 INPUT #2, M3: IF M3 = 1 THEN INPUT #2, KK ELSE FOR I = 1 TO N - 1: INPUT #2, KK(I): NEXT I
17 INPUT #2, T1, T2, L, M6, M7, M8, M9, M10, M5
18 IF M6 = 1 THEN IF M5 = 1 THEN INPUT #2, P ELSE FOR I = 1 TO N - 1: INPUT #2, P(I): NEXT I
19 IF M7 = 1 THEN FOR I = 1 TO N: INPUT #2, AF(I): NEXT I
20 IF M8 = 1 THEN FOR I = 1 TO N: INPUT #2, M(I): NEXT I
21 OPEN "O", 1, "C" + MID$(STR$(JC), 2) + ".DAT"
93 PRINT #1, M0, "; Structure type"
94 PRINT #1, N, "; Number of Nodes"
95 PRINT #1, EE, "; Modulus of Elasticity"
96 PRINT #1, M2, "; IF=1 Constant I ELSE variable I"
97 IF M2 = 1 THEN PRINT #1, AI ELSE FOR I = 1 TO N - 1: PRINT #1, AI (I): NEXT I
98 PRINT #1, M3, "; IF=1 Constant K ELSE variable I"
99 IF M3 = 1 THEN PRINT #1, KK ELSE FOR I = 1 TO N - 1: PRINT #1, KK (I): NEXT I
100 PRINT #1, T1, "; Positive Rigid Rotation"
101 PRINT #1, T2, "; Negative Rigid Rotation"
102 PRINT #1, L, "; Member Lengths"
103 PRINT #1, M6, M7, M8, M9, M10
104 PRINT #1, "; Load-Codes: Distributed; joint-Moment-& Forces"
105 IF M6 = 1 THEN IF M5 = 1 THEN PRINT #1, P ELSE FOR I = 1 TO N - 1: PRINT #1, P(I): NEXT I
106 IF M7 = 1 THEN FOR I = 1 TO N: PRINT #1, AF (I): NEXT I
107 IF M8 = 1 THEN FOR I = 1 TO N: PRINT #1, M (I): NEXT I
108 CLOSE 1: NEXT JC: CLOSE 2
200 OPEN "O", 3, "HEX.TXT"
201 FOR JC = 1 TO NC: PRINT #3, "CASE"; JC
202 OPEN "I", 1, "C" + MID$(STR$(JC), 2) + ".DAT"
207 LINE INPUT #1, D$: M0 = VAL(D$)
208 LINE INPUT #1, D$: N = VAL(D$)
209 LINE INPUT #1, D$: EE = VAL(D$)
210 LINE INPUT #1, D$: M2 = VAL(D$)
211 IF M2 = 1 THEN INPUT #1, AI: FOR I = 1 TO N - 1: AI(I) = AI: NEXT ELSE FOR I = 1 TO N - 1: INPUT #1, AI(I): NEXT I
212 LINE INPUT #1, D$: M3 = VAL(D$)
213 IF M3 = 1 THEN INPUT #1, KK: FOR I = 1 TO N - 1: KK(I) = KK: NEXT ELSE FOR I = 1 TO N - 1: INPUT #1, KK(I): NEXT
214 LINE INPUT #1, D$: T1 = ABS(VAL(D$))
215 LINE INPUT #1, D$: T2 = -ABS(VAL(D$))
216 LINE INPUT #1, D$: L = ABS(VAL(D$))
217 INPUT #1, M6, M7, M8, M9, M10
218 LINE INPUT #1, D$
219 IF M9 = 1 THEN INPUT #1, P: FOR I = 1 TO N - 1: P(I) = P: NEXT
220 IF M10 = 1 THEN FOR I = 1 TO N - 1: INPUT #1, P(I): NEXT I
221 IF M7 = 1 THEN FOR I = 1 TO N: INPUT #1, AF(I): NEXT I
222 IF M8 = 1 THEN FOR I = 1 TO N: INPUT #1, M(I): NEXT I
223 CLOSE 1
230 X = M0: GOSUB 900: X = N: GOSUB 900: X = EE: GOSUB 900: X = M2: GOSUB 900
231 IF M2 = 1 THEN X = AI: GOSUB 900 ELSE FOR I = 1 TO N - 1: X = AI(I): GOSUB 900: NEXT I
232 X = M3: GOSUB 900
233 IF M3 = 1 THEN X = KK: GOSUB 900 ELSE FOR I = 1 TO N - 1: X = KK(I): GOSUB 900: NEXT I
234 X = T1: GOSUB 900: X = T2: GOSUB 900: X = L: GOSUB 900
235 X = M6: GOSUB 900: X = M7: GOSUB 900: X = M8: GOSUB 900: X = M9: GOSUB 900: X = M10: GOSUB 900
236 IF M9 = 1 THEN X = P: GOSUB 900
237 IF M10 = 1 THEN FOR I = 1 TO N - 1: X = P(I): GOSUB 900: NEXT I
238 IF M7 = 1 THEN FOR I = 1 TO N: X = AF(I): GOSUB 900: NEXT I
239 IF M8 = 1 THEN FOR I = 1 TO N: X = M(I): GOSUB 900: NEXT I
240 NEXT JC: CLOSE 3: END
900 H$ = "": FOR JB = 1 TO 8: H$ = H$ + RIGHT$("0" + HEX$(ASC(MID$(MKD$(X), JB, 1))), 2): NEXT JB
901 PRINT #3, H$: RETURN
"""


def _vals_file(cases: list[pc.PontDat]) -> str:
    """The answers PONTINPUT1 would have been given, one number a line, for CHECK_BAS."""
    rows = [str(len(cases))]
    for c in cases:
        f = c.flags
        s = lambda q: pc.basic_str(q).strip()  # noqa: E731
        rows += [str(c.m0), str(c.n), s(c.ee), str(f["M2"])] + [s(v) for v in c.ai]
        rows += [str(f["M3"])] + [s(v) for v in c.kk]
        rows += [s(abs(c.t1)), s(abs(c.t2)), s(c.l)]
        rows += [str(f[k]) for k in ("M6", "M7", "M8", "M9", "M10", "M5")]
        for vals in (c.p, c.af, c.m):
            if vals is not None:
                rows += [s(v) for v in vals]
    return "\r\n".join(rows) + "\r\n"


def check_fairness(named: list[tuple[str, pc.PontDat]]) -> dict:
    """Run CHECK_BAS under pcbasic on all cases; raise SystemExit naming the first difference."""
    cases = [c for _, c in named]
    program = "\r\n".join(ln for ln in CHECK_BAS.strip().splitlines()) + "\r\n"
    with_src = {"VALS.TXT": _vals_file(cases)}
    # run_basic only runs the two transcribed programs: run CHECK_BAS through the same folder
    # mechanics (a fresh temporary folder, headless pcbasic)
    import subprocess
    import tempfile
    t0 = time.time()
    with tempfile.TemporaryDirectory(prefix="pontdat-check-") as tmp:
        folder = Path(tmp)
        (folder / "CHECK.BAS").write_bytes(program.encode("latin-1"))
        for name, text in with_src.items():
            (folder / name).write_bytes(text.encode("latin-1"))
        done = subprocess.run([oracle.tool_path("pcbasic"), "CHECK.BAS", "--interface=none",
                               "--quit=True"], cwd=folder, input=b"", capture_output=True,
                              timeout=3600)
        screen = done.stdout.decode("latin-1")
        if not (folder / "HEX.TXT").exists():
            raise SystemExit(f"fairness check: CHECK.BAS wrote no HEX.TXT; screen:\n{screen}")
        written = {k: (folder / f"C{k + 1}.DAT").read_bytes().decode("latin-1")
                   for k in range(len(cases))}
        hexes = (folder / "HEX.TXT").read_bytes().decode("latin-1")
    blocks: list[list[str]] = []
    for ln in hexes.replace("\x1a", "").splitlines():
        if ln.startswith("CASE"):
            blocks.append([])
        elif ln.strip():
            blocks[-1].append(ln.strip())
    n_values = 0
    for k, ((name, case), block) in enumerate(zip(named, blocks)):
        if written[k] != case.text():
            raise SystemExit(f"fairness check: PONTINPUT1 lines 93-107 under pcbasic write "
                             f"{name} as\n{written[k]!r}\nnot\n{case.text()!r}")
        expect = case.values()
        if len(block) != len(expect):
            raise SystemExit(f"fairness check: {name}: {len(block)} values read, "
                             f"expected {len(expect)}")
        for (var, q), got in zip(expect, block):
            want = pc.mbf_double_bytes(q).hex().upper()
            if got != want:
                raise SystemExit(f"fairness check: {name}: PONTOON reads {var} as MBF {got}, "
                                 f"not {want} = {pc.decimal_text(q)}")
            n_values += 1
    if len(blocks) != len(named):
        raise SystemExit(f"fairness check: {len(blocks)} cases read back, expected {len(named)}")
    return {"cases": len(named), "values_read_exactly": n_values,
            "pont_dat_written_identically": len(named), "seconds": round(time.time() - t0, 1)}


# ------------------------------------------------------------------------------------------
# recording
# ------------------------------------------------------------------------------------------

def _sha(text: str) -> str:
    return hashlib.sha256(text.encode("latin-1")).hexdigest()


def run_variant(text: str, variant: str) -> tuple[str, str, float]:
    """(pont.out or "", screen, seconds) of one pcbasic run of PONTOON.BAS."""
    inputs = {"PONT.DAT": text}
    if variant == "pcbasic-double":
        inputs["PCBASIC.INI"] = PCBASIC_INI_DOUBLE
    t0 = time.time()
    try:
        run = oracle.run_basic("PONTOON", inputs, timeout=TIMEOUT)
    except oracle.OracleTimeout:
        return "", f"(no screen: pcbasic did not finish within {TIMEOUT} s)", time.time() - t0
    out = next((v.decode("latin-1") for k, v in run.files.items() if k.upper() == "PONT.OUT"), "")
    return out, run.stdout, time.time() - t0


def run_info(out: str, screen: str) -> dict:
    """The manifest's summary of one recorded run."""
    events = pc.screen_events(screen)
    return {"outcome": pc.screen_outcome(screen) if "did not finish" not in screen else "timeout",
            "cycles": out.count("CYCLE LOADS;"), "events": len(events),
            "unlocks": sum(1 for e in events if "OPENED" in e[2]),
            "warnings": sorted(set(pc.screen_warnings(screen))),
            "pont_out_sha256": _sha(out), "screen_sha256": _sha(screen)}


def reindex(entries: dict, named: list) -> None:
    """Recompute every entry's summary from its recording file (no pcbasic run)."""
    for name, case in named:
        if name not in entries or not (OUT / f"{name}.txt").exists():
            continue
        _, sections = pc.decode_recording((OUT / f"{name}.txt").read_bytes().decode("latin-1"))
        for variant in pc.variants_for(case):
            secs = entries[name][variant].get("seconds")
            entries[name][variant] = run_info(sections[f"{variant}.pont.out"],
                                              sections[f"{variant}.screen"])
            entries[name][variant]["seconds"] = secs


def entry_from_file(name: str, case: pc.PontDat, blob: str) -> dict | None:
    """A manifest entry rebuilt from a recording file that the manifest does not list yet (a
    run stopped between two manifest writes); None unless it is of this case and this blob."""
    path = OUT / f"{name}.txt"
    if not path.exists():
        return None
    header, sections = pc.decode_recording(path.read_bytes().decode("latin-1"))
    if sections.get("PONT.DAT") != case.text() or not any(blob in h for h in header):
        return None
    entry = {"name": name, "file": f"{name}.txt", "describe": pc.describe(case), "n": case.n,
             "m0": case.m0, "pont_dat_sha256": _sha(case.text())}
    for variant in pc.VARIANTS:
        if f"{variant}.screen" in sections:
            entry[variant] = run_info(sections[f"{variant}.pont.out"],
                                      sections[f"{variant}.screen"])
            entry[variant]["seconds"] = None
    return entry


def record_case(name: str, case: pc.PontDat, blob: str, version: str) -> dict:
    """Run both variants on one case, write its recording file, return its manifest entry."""
    text = case.text()
    parts = [pc.RECORDING_HEADER.format(pcbasic=version),
             f"# legacy/sources/PONTOON.BAS git blob {blob}",
             f"# case {name} ({case.note}): {pc.describe(case)}",
             "# sections: PONT.DAT (input, as PONTINPUT1 lines 93-107 write it), then per variant "
             "its pont.out (PONT.OUT) and screen (stdout)"]
    entry: dict = {"name": name, "file": f"{name}.txt", "describe": pc.describe(case),
                   "n": case.n, "m0": case.m0, "pont_dat_sha256": _sha(text)}
    body = pc.encode_section("PONT.DAT", text)
    for variant in pc.variants_for(case):
        what = pc.VARIANTS[variant]
        out, screen, secs = run_variant(text, variant)
        info = run_info(out, screen)
        info["seconds"] = round(secs, 1)
        entry[variant] = info
        parts.append(f"# {variant}: {what}; outcome {info['outcome']}, {info['cycles']} cycles, "
                     f"{info['events']} joint events")
        body += pc.encode_section(f"{variant}.pont.out", out)
        body += pc.encode_section(f"{variant}.screen", screen)
    (OUT / f"{name}.txt").write_bytes(("\n".join(parts) + "\n" + body).encode("latin-1"))
    return entry


def measure() -> int:
    """Run the port on every recording and print what the test checks, with figures: byte
    identity of mbf / mbf-double, the x87 deviation from pcbasic /D (as a fraction of EPS_X87),
    how often x87 differs from pcbasic *without* /D in events or cycles, and run times."""
    import test_pontoon_port_vs_pcbasic as t
    manifest = json.loads((OUT / "MANIFEST.json").read_text())
    tally = {"mbf identical": 0, "mbf-double identical": 0, "x87 agrees with /D": 0,
             "x87 vs /D compared": 0, "x87 events/cycles differ from pcbasic without /D": 0}
    worst, times = 0.0, {a: 0.0 for a in ("x87", "mbf", "mbf-double")}
    for entry in manifest["cases"]:
        name = entry["name"]
        sections = t._load(name)
        runs = {}
        for arith in ("x87", "mbf", "mbf-double"):
            if arith == "mbf-double" and "pcbasic-double" not in entry:
                continue
            t0 = time.time()
            runs[arith] = t._port(sections["PONT.DAT"], arith)
            times[arith] += time.time() - t0
        tally["mbf identical"] += runs["mbf"][1:] == (sections["pcbasic.pont.out"],
                                                       sections["pcbasic.screen"]) or (
            runs["mbf"][0] != "ok" and runs["mbf"][2] == sections["pcbasic.screen"])
        ev0 = pc.screen_events(sections["pcbasic.screen"])
        if pc.screen_events(runs["x87"][2]) != ev0 or runs["x87"][1].count("CYCLE LOADS;") \
                != sections["pcbasic.pont.out"].count("CYCLE LOADS;"):
            tally["x87 events/cycles differ from pcbasic without /D"] += 1
        if "mbf-double" in runs:
            tally["mbf-double identical"] += runs["mbf-double"][2] == sections[
                "pcbasic-double.screen"] and (runs["mbf-double"][0] != "ok" or runs[
                    "mbf-double"][1] == sections["pcbasic-double.pont.out"])
            tally["x87 vs /D compared"] += 1
            problems, scope = t.x87_problems(sections, entry)
            tally["x87 agrees with /D"] += not problems
            tally[f"x87 compared {scope}"] = tally.get(f"x87 compared {scope}", 0) + 1
            for p in problems[:3]:
                print(f"  {name}: {p}")
            if scope == "all" and runs["x87"][0] == "ok":
                want = sections["pcbasic-double.pont.out"]
                worst = max(worst, t.x87_deviation(want, runs["x87"][1]))
                fe, fa = t.parse_report(want), t.parse_report(runs["x87"][1])
                tally["x87 fields compared"] = tally.get("x87 fields compared", 0) + len(fe)
                tally["x87 fields printed differently"] = tally.get(
                    "x87 fields printed differently", 0) + sum(
                    e.text.strip() != a.text.strip() for e, a in zip(fe, fa))
    print(json.dumps(tally, indent=1))
    print(f"largest x87 deviation from pcbasic /D beyond the printed digits: {worst:.3g} of "
          f"the column scale (EPS_X87 = {t.EPS_X87:g})")
    print("port run time over all cases: " + ", ".join(f"{a} {v:.1f} s" for a, v in times.items()))
    return 0


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--jobs", type=int, default=2, help="pcbasic runs at once (default 2)")
    ap.add_argument("--only", default="", help="comma-separated case names")
    ap.add_argument("--resume", action="store_true",
                    help="keep recordings whose PONT.DAT and PONTOON.BAS blob are unchanged")
    ap.add_argument("--skip-check", action="store_true", help="skip the fairness check")
    ap.add_argument("--manifest-only", action="store_true",
                    help="recompute MANIFEST.json from the recording files, run nothing")
    ap.add_argument("--measure", action="store_true",
                    help="run the port against the recordings and print the figures")
    args = ap.parse_args(argv)
    if args.measure:
        return measure()
    OUT.mkdir(parents=True, exist_ok=True)
    blob = pc.git_blob_hash(SOURCE.read_bytes())
    version = pcbasic_version()
    named = pc.fixed_cases()
    manifest_path = OUT / "MANIFEST.json"
    old = json.loads(manifest_path.read_text()) if manifest_path.exists() else {}
    old_cases = {c["name"]: c for c in old.get("cases", [])}
    fairness = old.get("fairness") if args.skip_check or args.manifest_only else None
    if not (args.skip_check or args.manifest_only):
        print("fairness check (PONTINPUT1 lines 93-107 write, PONTOON lines 6-22 read) ...",
              flush=True)
        fairness = check_fairness(named)
        print(f"  {fairness}", flush=True)
    only = set(filter(None, args.only.split(",")))
    todo, entries = [], {}
    for name, case in named:
        prev = old_cases.get(name) or entry_from_file(name, case, blob)
        current = (prev is not None and prev.get("pont_dat_sha256") == _sha(case.text())
                   and old.get("pontoon_bas_git_blob") == blob and (OUT / prev["file"]).exists()
                   and [v for v in pc.VARIANTS if v in prev] == pc.variants_for(case))
        if only and name not in only:
            if prev is not None:
                entries[name] = prev
        elif args.resume and current:
            entries[name] = prev
        else:
            todo.append((name, case))
    if args.manifest_only:
        entries = dict(old_cases)
        todo = []
    todo.sort(key=lambda nc: -nc[1].n)      # the long runs first: the two workers end together
    print(f"recording {len(todo)} cases with {args.jobs} pcbasic runs at once", flush=True)
    t0 = time.time()

    def write_manifest() -> None:
        manifest = {
            "produced_by": "legacy/sources/PONTOON.BAS under pcbasic " + version,
            "regenerate_with": "python scripts/record_pcbasic_pontoon.py",
            "pontoon_bas": "legacy/sources/PONTOON.BAS",
            "pontoon_bas_git_blob": blob,
            "pcbasic": version,
            "generator": "tests/pontdat_cases.py:fixed_cases",
            "seed": pc.SEED,
            "n_cases": len(named),
            "variants": pc.VARIANTS,
            "fairness": fairness,
            "cases": [entries[n] for n, _ in named if n in entries],
        }
        manifest_path.write_text(json.dumps(manifest, indent=1) + "\n")

    with cf.ThreadPoolExecutor(max_workers=max(1, min(args.jobs, 2))) as pool:
        futs = {pool.submit(record_case, name, case, blob, version): name for name, case in todo}
        for k, fut in enumerate(cf.as_completed(futs), 1):
            e = fut.result()
            entries[e["name"]] = e
            d = e["pcbasic"]
            print(f"[{k}/{len(todo)} {time.time() - t0:6.0f}s] {e['name']} {e['describe']}: "
                  f"{d['outcome']}, {d['cycles']} cycles, {d['events']} events "
                  f"({d['seconds']} s)", flush=True)
            if k % 10 == 0:
                write_manifest()
    reindex(entries, named)
    write_manifest()
    print(f"wrote {len(entries)} recordings and {manifest_path.relative_to(ROOT)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
