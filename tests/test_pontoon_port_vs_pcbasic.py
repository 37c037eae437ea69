"""legacy.pontoon against pcbasic running the transcribed PONTOON.BAS, on generated cases.

Issue 4, second "Must show": on generated PONT.DAT cases (tests/pontdat_cases.py: structure types
1, 2 and 3; N up to the array bound 75; constant and variable I, K and member loads; joint loads
and moments; lock angles that make several joints lock and unlock) the port's pont.out agrees
with pcbasic's field by field, and wherever it differs the difference is a last-digit effect of
the arithmetic, never a different joint state, event or cycle count.

Golden: the recordings in tests/recordings/pcbasic_pontoon/ (legacy/sources/PONTOON.BAS under
pcbasic 2.0.8, made by ``python scripts/record_pcbasic_pontoon.py``), plus a few live pcbasic runs.

Three pairings, each the fair one (legacy/quirks/PCBASIC-vs-QB.md):

* ``mbf`` port vs pcbasic as it runs by default (GW-BASIC: MBF doubles, SQR and ^ in single
  precision): the same arithmetic, so the same bytes -- pont.out and screen identical.
* ``mbf-double`` port vs pcbasic with PCBASIC.INI ``double=True`` (GW-BASIC /D): identical.
* ``x87`` port (QuickBASIC on an x87, what produced Appendix H) vs pcbasic /D (recorded for
  N <= 12): the arithmetic difference left is how each rounds a double (MBF: 56-bit
  significand; x87: 64-bit intermediates stored to 53 bits). "A last-digit effect of the
  arithmetic" is then, precisely (:func:`x87_problems`):

  - the same outcome, the same input header text in pont.out, the same number of cycles, the
    same joint states (COND.) in every cycle, the same screen line for line, the same joint
    messages in every cycle (as a set: see the tie rule);
  - every printed number within one unit of its last printed digit plus :data:`EPS_X87` times
    its scale of the other (:func:`numbers_agree`);
  - and the dialect rules of legacy/quirks/PCBASIC-vs-QB.md: where pcbasic printed "Division by
    zero" and went on, the x87 port stops there (compared up to that point); pcbasic's
    "Illegal function call" for a negative subscript is QuickBASIC's "Subscript out of range"
    (compared up to the error); pcbasic's ".1" for a double just below 1 is 1; and when the
    first difference is a tie between two neighbouring joints announced in the other order,
    the runs are compared through that cycle only (item 11 there).
"""
from __future__ import annotations

import json
import os
import re
from decimal import Decimal
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings

import pontdat_cases as pc
from golden.appendix_h import parse_report

ROOT = Path(__file__).resolve().parents[1]
RECORDINGS = ROOT / "tests" / "recordings" / "pcbasic_pontoon"
SOURCE = ROOT / "legacy" / "sources" / "PONTOON.BAS"
REGENERATE = "python scripts/record_pcbasic_pontoon.py"
CI = bool(os.environ.get("CI"))

#: Relative agreement of the x87 port and pcbasic /D, as a fraction of each quantity's scale
#: (the largest magnitude of its column in that cycle; for an R value, the value itself).
#:
#: Why this size. Both evaluate the same expressions in the same order and differ only in how
#: they round: one rounding costs at most 2**-53 = 1.1e-16 relative (the IEEE double store; MBF
#: doubles carry a 56-bit significand, 2**-56 = 1.4e-17; x87 intermediates 64 bits). PONTOON
#: amplifies that in two places, both measured on the recorded cases:
#:
#: * the last cycle finds no event, so XJ stays 10**6 (line 174) and line 196 computes
#:   R(S) - (R - 1) with R about 10**6: 20 bits cancel, and the final R is 1 to within
#:   2**-53 * 2**20 = 1.2e-10 (measured 5.8e-11 = 2**-34 on several cases);
#: * P1 = (T1 - T(I)) / TT(I) (line 177) for a joint whose accumulated rotation T(I) is already
#:   close to T1 cancels too (measured up to 2.3e-10 in an R value).
#:
#: Everything else stays below 1e-12. 1e-8 is 40 times the largest measured deviation and
#: still six orders of magnitude below what one different event moves (a lock changes K by
#: EI/L**3 against K*L: an O(1) relative change, R values by percents).
#: The printed digits are the other half of the rule (:func:`numbers_agree`): PRINT USING
#: "#####.#####" shows 1e-5, so a value lying within the deviation of a rounding boundary
#: prints one unit apart; R is printed with 16 significant digits, so it may differ in its
#: last few digits.
EPS_X87 = 1e-8


# --------------------------------------------------------------------------------------------
# comparison
# --------------------------------------------------------------------------------------------

_NUM_TOKEN = re.compile(r"[-+]?(?:\d+\.\d*|\.\d+|\d+)(?:[ED][-+]\d+)?")


def _dec(text: str) -> Decimal:
    return Decimal(text.strip().lstrip("%").replace("D", "E"))


def _unit(text: str) -> Decimal:
    """One unit of the last printed digit of a number's text ('-0.00002' -> 1E-5,
    '7.133216548201471D-02' -> 1E-17)."""
    t = text.strip().lstrip("%").upper()
    mant, _, exp = t.replace("D", "E").partition("E")
    places = len(mant.split(".")[1]) if "." in mant else 0
    return Decimal(1).scaleb(-places + (int(exp) if exp else 0))


def numbers_agree(a: str, b: str, scale: float, eps: float) -> bool:
    """Two printed numbers agree when they are roundings, to their printed digits, of two values
    that differ by at most ``eps * scale``: ``|a - b| <= (u_a + u_b) / 2 + eps * scale`` with u
    one unit of each text's last printed digit. eps = 0 asks for the same printed value."""
    if eps == 0:
        return _dec(a) == _dec(b)
    da, db = _dec(a), _dec(b)
    for x, y in ((a, db), (b, da)):
        # pcbasic prints a double in [1 - 5e-17, 1) as ".1" (PCBASIC-vs-QB.md item 9)
        if x.strip() == ".1" and abs(y - 1) <= Decimal(eps) + Decimal("1e-15"):
            return True
    return abs(da - db) <= (_unit(a) + _unit(b)) / 2 + Decimal(eps * scale)


def _split_report(text: str) -> tuple[str, str]:
    """(the input header before the first cycle, the rest) of a pont.out."""
    head, sep, rest = text.partition("CYCLE LOADS;")
    return head, sep + rest


def compare_reports(expected: str, actual: str, eps: float) -> list[str]:
    """Problems between two pont.out texts (empty when they agree).

    The header (lines 24-52: the echoed input) must be the same text; the fields (golden.
    appendix_h.parse_report) the same list: same cycles, joints and member ends, the same COND.
    text, and every number agreeing by :func:`numbers_agree`, with the scale of a column value
    the largest magnitude in its column in that cycle (both reports) and of R the value itself.
    """
    problems = []
    he, _ = _split_report(expected.rstrip("\x1a"))
    ha, _ = _split_report(actual.rstrip("\x1a"))
    if he != ha:
        problems.append(f"input header differs:\n{he!r}\n{ha!r}")
    fe, fa = parse_report(expected), parse_report(actual)
    ke, ka = [f.key for f in fe], [f.key for f in fa]
    if ke != ka:
        ce = max((f.cycle for f in fe), default=0)
        ca = max((f.cycle for f in fa), default=0)
        problems.append(f"different fields: {len(fe)} fields in {ce} cycles vs {len(fa)} in {ca}")
        return problems
    scale: dict[tuple[int, str], float] = {}
    for f in fe + fa:
        if f.kind not in ("COND.", "R"):
            k = (f.cycle, f.kind)
            scale[k] = max(scale.get(k, 0.0), abs(float(_dec(f.text))))
    for e, a in zip(fe, fa):
        if e.kind == "COND.":
            if e.text != a.text:
                problems.append(f"cycle {e.cycle} joint {e.joint}: state {e.text!r} vs {a.text!r}")
            continue
        s = abs(float(_dec(e.text))) if e.kind == "R" else scale[(e.cycle, e.kind)]
        if not numbers_agree(e.text, a.text, s, eps):
            where = f"cycle {e.cycle} {e.kind} joint {e.joint}" + (
                f" member {e.member}" if e.member else "")
            problems.append(f"{where}: {e.text!r} vs {a.text!r} (scale {s:.3g})")
    return problems


def x87_deviation(expected: str, actual: str) -> float:
    """The largest difference of two reports' numbers beyond their printed digits, as a fraction
    of the scale :func:`compare_reports` uses: max(0, |a - b| - (u_a + u_b) / 2) / scale over
    all numeric fields (inf when the fields differ). What EPS_X87 bounds."""
    fe, fa = parse_report(expected), parse_report(actual)
    if [f.key for f in fe] != [f.key for f in fa]:
        return float("inf")
    scale: dict[tuple[int, str], float] = {}
    for f in fe + fa:
        if f.kind not in ("COND.", "R"):
            k = (f.cycle, f.kind)
            scale[k] = max(scale.get(k, 0.0), abs(float(_dec(f.text))))
    worst = 0.0
    for e, a in zip(fe, fa):
        if e.kind == "COND.":
            continue
        s = abs(float(_dec(e.text))) if e.kind == "R" else scale[(e.cycle, e.kind)]
        if numbers_agree(e.text, a.text, 0.0, 1e-300) and ".1" in (e.text.strip(),
                                                                     a.text.strip()):
            continue                          # pcbasic's ".1" for a double just below 1
        beyond = abs(_dec(e.text) - _dec(a.text)) - (_unit(e.text) + _unit(a.text)) / 2
        if beyond > 0:
            worst = max(worst, float(beyond) / s if s else float("inf"))
    return worst


def _events_sorted(screen: str) -> list[str]:
    """Screen lines with each run of joint messages sorted: the joints that change state in one
    cycle (lines 187-205) are compared as a set. Their order is decided by which of two joints
    locking at the same load factor comes first in line 178's strict comparison, a last-bit
    matter when the structure is mirror symmetric."""
    lines = screen.replace("\r\n", "\n").split("\n")
    out: list[str] = []
    run: list[str] = []
    for ln in lines + [""]:
        if pc.EVENT_RE.match(ln.strip()):
            run.append(ln)
            continue
        out += sorted(run)
        run = []
        out.append(ln)
    return out[:-1]


def compare_screens(expected: str, actual: str, eps: float) -> list[str]:
    """Problems between two screens: line by line the same text apart from the numbers in it;
    integers the same, other numbers agreeing by :func:`numbers_agree` with their own magnitude
    as scale (the screen prints R and R(S) with 16 digits). The joint messages ("JOINT 4 IS
    LOCKED IN NEGATIVE ROTATION") and cycle headers are thereby compared exactly."""
    le, la = _events_sorted(expected), _events_sorted(actual)
    problems = []
    if len(le) != len(la):
        ee, ea = pc.screen_events(expected), pc.screen_events(actual)
        problems.append(f"screens have {len(le)} and {len(la)} lines; events {ee} vs {ea}")
        return problems
    for k, (x, y) in enumerate(zip(le, la)):
        if x == y:
            continue
        tx, ty = _NUM_TOKEN.split(x), _NUM_TOKEN.split(y)
        nx, ny = _NUM_TOKEN.findall(x), _NUM_TOKEN.findall(y)
        ok = len(nx) == len(ny) and [t.strip() for t in tx] == [t.strip() for t in ty]
        for a, b in zip(nx, ny) if ok else ():
            integer = not re.search(r"[.ED]", a + b)
            if integer and a != b or not numbers_agree(a, b, abs(float(_dec(a))), eps):
                ok = False
        if not ok:
            problems.append(f"screen line {k + 1}: {x!r} vs {y!r}")
    return problems


# --------------------------------------------------------------------------------------------
# recordings
# --------------------------------------------------------------------------------------------

def _manifest() -> dict:
    path = RECORDINGS / "MANIFEST.json"
    if not path.exists():
        pytest.fail(f"{path.relative_to(ROOT)} is missing: regenerate with {REGENERATE}")
    return json.loads(path.read_text())


MANIFEST = json.loads((RECORDINGS / "MANIFEST.json").read_text()) \
    if (RECORDINGS / "MANIFEST.json").exists() else {"cases": []}
ENTRIES = {c["name"]: c for c in MANIFEST["cases"]}


def _load(name: str) -> dict[str, str]:
    _, sections = pc.decode_recording((RECORDINGS / f"{name}.txt").read_bytes().decode("latin-1"))
    return sections


def _cost(entry: dict) -> int:
    """A proxy for the port's run time on a case: joints x cycles."""
    return entry["n"] * max(1, entry["pcbasic"]["cycles"])


#: how many cases each comparison takes in CI (the cheapest ones; all of them locally): the
#: byte-for-byte mbf comparison and the x87 one on 100 or more, mbf-double on fewer (it runs the
#: same statements as mbf), within the 60 s this file may take under CI=true
CI_COUNTS = {"mbf": 120, "x87": 104, "mbf-double": 50}
_by_cost = sorted(ENTRIES.values(), key=lambda e: (_cost(e), e["name"]))
_with_double = [e for e in _by_cost if "pcbasic-double" in e]


def _compared(entries: list[dict], key: str) -> list[str]:
    return sorted(e["name"] for e in (entries[:CI_COUNTS[key]] if CI else entries))


COMPARED = _compared(_by_cost, "mbf")
#: the compared cases that have a pcbasic /D recording (N <= pontdat_cases.DOUBLE_MAX_N)
COMPARED_X87 = _compared(_with_double, "x87")
COMPARED_DOUBLE = _compared(_with_double, "mbf-double")


# --------------------------------------------------------------------------------------------
# the recordings are current and consistent
# --------------------------------------------------------------------------------------------

def test_recordings_are_current():
    """The recordings were made from today's PONTOON.BAS (its git blob), by the installed
    pcbasic, from today's generator (every recorded PONT.DAT is fixed_cases()' text), and each
    file still holds what the manifest hashed."""
    m = _manifest()
    blob = pc.git_blob_hash(SOURCE.read_bytes())
    assert m["pontoon_bas_git_blob"] == blob, (
        f"the pcbasic recordings are stale: legacy/sources/PONTOON.BAS is now git blob {blob}, "
        f"the recordings were made from {m['pontoon_bas_git_blob']}; regenerate them with "
        f"`{REGENERATE}` (about half an hour) and commit tests/recordings/pcbasic_pontoon/")
    try:
        import pcbasic
        assert pcbasic.__version__ == m["pcbasic"], (
            f"the recordings were made by pcbasic {m['pcbasic']}, pcbasic {pcbasic.__version__} "
            f"is installed: regenerate with `{REGENERATE}`")
    except ImportError:
        pass
    named = pc.fixed_cases()
    assert m["seed"] == pc.SEED and m["n_cases"] == len(named) == len(m["cases"]), (
        f"the manifest lists {len(m['cases'])} of {m['n_cases']} cases, the generator makes "
        f"{len(named)}: regenerate with `{REGENERATE}`")
    for (name, case), entry in zip(named, m["cases"]):
        assert entry["name"] == name
        sections = _load(name)
        assert sections["PONT.DAT"] == case.text(), (
            f"{name}: tests/pontdat_cases.py now generates another PONT.DAT than the recorded "
            f"one: regenerate with `{REGENERATE}`")
        assert [v for v in pc.VARIANTS if v in entry] == pc.variants_for(case)
        for variant in pc.variants_for(case):
            for key, sec in (("pont_out_sha256", "pont.out"), ("screen_sha256", "screen")):
                got = pc.hashlib_sha256(sections[f"{variant}.{sec}"])
                assert got == entry[variant][key], f"{name}: {variant}.{sec} was edited"
    fair = m["fairness"]
    assert fair["pont_dat_written_identically"] == len(named) and fair["values_read_exactly"] > 0


def _replay_states(case: pc.PontDat, screen: str, cycles: int) -> list[list[str]]:
    """The joint states after each cycle, replaying the screen's joint messages from the
    initial states (lines 58-60: all hinged; symmetric: joint N locked positive)."""
    names = {"IS LOCKED IN POSITIVE ROTATION": "fixed (+)", "IS LOCKED IN NEGATIVE ROTATION":
             "fixed (-)", "IS POSITIVE OPENED": "pin", "IS NEGATIVE OPENED": "pin"}
    state = ["pin"] * (case.n + 1)
    if case.m0 == 1:
        state[case.n] = "fixed (+)"
    events = pc.screen_events(screen)
    out = []
    for s in range(1, cycles + 1):
        for cyc, joint, what in events:
            if cyc == s and 1 <= joint <= case.n:
                state[joint] = names[what]
        out.append(state[1:])
    return out


def test_recordings_are_self_consistent():
    """Every recorded pont.out parses (golden.appendix_h.parse_report) into N joints and N-1
    members per cycle; a run that ended normally reached a total load factor of 1; the joint
    states it prints are those its screen's lock/open messages give; and the list is what the
    brief asks for: >= 150 cases, all three structure types, N up to the bound, constant and
    variable I, K and member loads, joint loads and moments, many with >= 3 events."""
    m = _manifest()
    named = dict(pc.fixed_cases())
    stats = {"ok": 0, "events>=3": 0, "unlocks": 0, "m0": set(), "n_max": 0, "flags": set()}
    for entry in m["cases"]:
        name = entry["name"]
        case, sections = named[name], _load(name)
        for variant in pc.variants_for(case):
            info, out, screen = entry[variant], sections[f"{variant}.pont.out"], \
                sections[f"{variant}.screen"]
            assert info["outcome"] == pc.screen_outcome(screen)
            if info["outcome"] != "ok":
                continue
            fields = parse_report(out)
            cycles = max(f.cycle for f in fields)
            assert cycles == info["cycles"] == out.count("CYCLE LOADS;")
            assert len(fields) == cycles * (1 + 3 * case.n + 4 * (case.n - 1)), name
            last_r = [f for f in fields if f.kind == "R"][-1].text.strip()
            # ".1" is how pcbasic prints a double just below 1 (PCBASIC-vs-QB.md item 9)
            assert last_r == ".1" or abs(float(_dec(last_r)) - 1) < 1e-9, \
                f"{name}: total load factor {last_r}"
            if case.m0 != 3:
                conds = [[f.text for f in fields if f.kind == "COND." and f.cycle == s]
                         for s in range(1, cycles + 1)]
                assert conds == _replay_states(case, screen, cycles), (
                    f"{name} ({variant}): printed joint states are not those of the screen's "
                    "messages")
        d = entry["pcbasic"]
        stats["ok"] += d["outcome"] == "ok"
        stats["events>=3"] += d["events"] >= 3
        stats["unlocks"] += d["unlocks"] > 0
        stats["m0"].add(case.m0)
        stats["n_max"] = max(stats["n_max"], case.n)
        stats["flags"] |= {k for k, v in case.flags.items() if k not in ("M2", "M3", "M5") and v}
        stats["flags"] |= {f"{k}={v}" for k, v in case.flags.items() if k in ("M2", "M3")}
    print(f"\n{len(m['cases'])} recorded cases: {stats}")
    assert len(m["cases"]) >= 150 and stats["ok"] >= 100
    assert stats["m0"] == {1, 2, 3} and stats["n_max"] >= 70
    assert stats["flags"] >= {"M2=1", "M2=2", "M3=1", "M3=2", "M6", "M7", "M8", "M9", "M10"}
    assert stats["events>=3"] >= 0.4 * len(m["cases"]) and stats["unlocks"] >= 10


# --------------------------------------------------------------------------------------------
# the port against the recordings
# --------------------------------------------------------------------------------------------

def _port(text: str, arithmetic: str) -> tuple[str, str, str]:
    """(outcome, pont.out, screen) of the port; a BASIC run-time error gives what it had
    printed and "error: <message> in <line>" as pcbasic's screen shows it."""
    from legacy import pontoon
    try:
        out, screen = pontoon.run(text, arithmetic=arithmetic, dim=150)
    except pontoon.PontoonError as exc:
        return f"error: {exc}", exc.pont_out, exc.screen
    return pc.screen_outcome(screen), out, screen


def _identical(name: str, variant: str, arithmetic: str) -> None:
    sections = _load(name)
    entry = ENTRIES[name][variant]
    outcome, out, screen = _port(sections["PONT.DAT"], arithmetic)
    assert outcome == entry["outcome"], f"{name}: port {outcome!r}, pcbasic {entry['outcome']!r}"
    want_out, want_screen = sections[f"{variant}.pont.out"], sections[f"{variant}.screen"]
    # also after a run-time error or "NOT POSITIVE DEFINITE": what was written until then
    assert out == want_out, "\n".join(
        [f"{name}: pont.out differs from {variant}'s"] + compare_reports(want_out, out, 0)[:20])
    assert screen == want_screen, "\n".join(
        [f"{name}: screen differs from {variant}'s"]
        + compare_screens(want_screen, screen, 0)[:20])


@pytest.mark.parametrize("name", COMPARED)
def test_port_mbf_is_pcbasic_byte_for_byte(name):
    """arithmetic="mbf" (MBF doubles through pcbasic's own number classes, SQR and ^ single):
    the same pont.out and the same screen as pcbasic, byte for byte."""
    _identical(name, "pcbasic", "mbf")


@pytest.mark.parametrize("name", COMPARED_DOUBLE)
def test_port_mbf_double_is_pcbasic_double_byte_for_byte(name):
    """arithmetic="mbf-double" against pcbasic with PCBASIC.INI double=True (GW-BASIC /D)."""
    _identical(name, "pcbasic-double", "mbf-double")


def _before(screen: str, marker: str) -> str:
    """The screen's lines before the first one that starts with ``marker``."""
    lines = screen.replace("\r\n", "\n").split("\n")
    for k, ln in enumerate(lines):
        if ln.strip().startswith(marker):
            return "\n".join(lines[:k])
    return "\n".join(lines)


#: a negative subscript (J(SS - 1) with SS = 0, line 213): GW-BASIC's message, QuickBASIC's
NEGATIVE_SUBSCRIPT = {"Illegal function call": "Subscript out of range"}


def _tie_cycle(want_screen: str, got_screen: str) -> int | None:
    """The first cycle whose joint messages differ, if they are the same set announced in
    another order and two of those joints are neighbours; else None.

    Two neighbouring joints that lock at the same load factor (a mirror-symmetric structure)
    are announced in an order the last bits decide (line 178), and PONTOON then updates the
    element between them by subroutine 16 then 15, or 14 then 17, whose rounded decimal
    coefficients (.1524 vs .1357, .0274 vs .0107, ...) do not give the same stiffness: from the
    next cycle on the two runs may take different paths, legitimately."""
    def by_cycle(screen: str) -> dict[int, list[tuple[int, str]]]:
        out: dict[int, list[tuple[int, str]]] = {}
        for cyc, joint, what in pc.screen_events(screen):
            out.setdefault(cyc, []).append((joint, what))
        return out
    w, g = by_cycle(want_screen), by_cycle(got_screen)
    for cyc in sorted(set(w) | set(g)):
        a, b = w.get(cyc, []), g.get(cyc, [])
        if a == b:
            continue
        joints = [j for j, _ in a]
        if sorted(a) == sorted(b) and any(abs(x - y) == 1 for x in joints for y in joints):
            return cyc
        return None
    return None


def _through_cycle_screen(screen: str, cycle: int) -> str:
    """The screen up to the start of cycle ``cycle + 1``."""
    return screen.replace("\r\n", "\n").split(f"BEGINNING THE CYCLE( {cycle + 1} )")[0]


def _through_cycle_report(text: str, cycle: int) -> str:
    """The input header and the first ``cycle`` cycles of a pont.out."""
    return "CYCLE LOADS;".join(text.split("CYCLE LOADS;")[:cycle + 1])


def x87_problems(sections: dict[str, str], entry: dict) -> tuple[list[str], str]:
    """What separates the x87 port from pcbasic /D on one recorded case (empty: they agree in
    the sense of :func:`compare_reports` / :func:`compare_screens` with :data:`EPS_X87`), and
    how far they were compared ("all", "to the Division by zero", "to the tie in cycle s",
    "to the error")."""
    want_out, want_screen = sections["pcbasic-double.pont.out"], sections["pcbasic-double.screen"]
    want = entry["pcbasic-double"]["outcome"]
    outcome, out, screen = _port(sections["PONT.DAT"], "x87")
    if "Division by zero" in entry["pcbasic-double"]["warnings"]:
        # GW-BASIC prints the message and goes on; QuickBASIC stops there (PCBASIC-vs-QB.md)
        if not outcome.startswith("error: Division by zero in "):
            return [f"pcbasic printed 'Division by zero'; the x87 port ended {outcome!r}"], ""
        return compare_screens(_before(want_screen, "Division by zero"),
                               _before(screen, "Division by zero"), EPS_X87), \
            "to the Division by zero"
    if want.startswith("error: "):
        msg, _, line = want[len("error: "):].rpartition(" in ")
        qb = f"error: {NEGATIVE_SUBSCRIPT.get(msg, msg)} in {line}"
        if outcome != qb:
            return [f"outcome: port {outcome!r}, pcbasic {want!r} (QuickBASIC: {qb!r})"], ""
        cut = lambda t: t.replace("\r\n", "\n").rstrip("\n\xff").rsplit("\n", 1)[0]  # noqa: E731
        return compare_screens(cut(want_screen), cut(screen), EPS_X87) + compare_reports(
            want_out, out, EPS_X87), "to the error"
    if outcome != want:
        return [f"outcome: port {outcome!r}, pcbasic {want!r}"], ""
    scope = "all"
    tie = _tie_cycle(want_screen, screen)
    if tie is not None:
        want_screen, screen = (_through_cycle_screen(t, tie) for t in (want_screen, screen))
        want_out, out = (_through_cycle_report(t, tie) for t in (want_out, out))
        scope = f"to the tie in cycle {tie}"
    problems = compare_screens(want_screen, screen, EPS_X87)
    problems += compare_reports(want_out, out, EPS_X87)
    return problems, scope


@pytest.mark.parametrize("name", COMPARED_X87)
def test_port_x87_agrees_with_pcbasic_double(name):
    """arithmetic="x87" (QuickBASIC, the dialect of Appendix H) against pcbasic /D: the same
    input header, cycles, joint states and events; numbers to their last printed digit within
    EPS_X87 of their scale; a "Division by zero" that pcbasic survives stops the port there."""
    problems, scope = x87_problems(_load(name), ENTRIES[name])
    assert not problems, "\n".join([f"{name}: x87 port vs pcbasic /D ({scope})"] + problems[:20])


# --------------------------------------------------------------------------------------------
# live pcbasic: the recordings are what pcbasic prints today, and fresh cases agree too
# --------------------------------------------------------------------------------------------

LIVE_RECORDED = [e["name"] for e in _by_cost if e["pcbasic"]["outcome"] == "ok"][:1]


@pytest.mark.parametrize("name", LIVE_RECORDED)
def test_live_pcbasic_reproduces_recording(run_basic, name):
    """pcbasic run now on a recorded case prints exactly the recorded pont.out and screen."""
    sections = _load(name)
    run = run_basic("PONTOON", {"PONT.DAT": sections["PONT.DAT"]})
    assert run.text("PONT.OUT") == sections["pcbasic.pont.out"], (
        f"{name}: pcbasic now writes another pont.out than recorded: regenerate with `{REGENERATE}`")
    assert run.stdout == sections["pcbasic.screen"]


def _live(run_basic, text: str, double: bool) -> tuple[str, str]:
    """(pont.out, screen) of PONTOON.BAS run now under pcbasic (with /D through PCBASIC.INI)."""
    inputs = {"PONT.DAT": text}
    if double:
        inputs["PCBASIC.INI"] = "[pcbasic]\r\ndouble=True\r\n"
    run = run_basic("PONTOON", inputs)
    out = next((v.decode("latin-1") for k, v in run.files.items() if k.upper() == "PONT.OUT"), "")
    return out, run.stdout


@settings(max_examples=3, deadline=None, suppress_health_check=list(HealthCheck))
@given(case=pc.pontdat(max_n=6, first=(0.1, 0.9)))
def test_live_generated_case_port_agrees_with_pcbasic(run_basic, case):
    """A freshly drawn case (hypothesis) run live under pcbasic, by default and under /D: the
    mbf port writes the same pont.out and screen as the first, the x87 port agrees with the
    second in the sense of x87_problems."""
    text = case.text()
    want_out, want_screen = _live(run_basic, text, double=False)
    outcome, out, screen = _port(text, "mbf")
    assert outcome == pc.screen_outcome(want_screen)
    assert out == want_out, "\n".join(compare_reports(want_out, out, 0)[:20])
    assert screen == want_screen, "\n".join(compare_screens(want_screen, screen, 0)[:20])
    d_out, d_screen = _live(run_basic, text, double=True)
    entry = {"pcbasic-double": {"outcome": pc.screen_outcome(d_screen),
                                "warnings": pc.screen_warnings(d_screen)}}
    problems, scope = x87_problems({"PONT.DAT": text, "pcbasic-double.pont.out": d_out,
                                    "pcbasic-double.screen": d_screen}, entry)
    assert not problems, "\n".join([f"x87 port vs live pcbasic /D ({scope})"] + problems[:20])


# --------------------------------------------------------------------------------------------
# the comparison itself tells a last-digit effect from a different result
# --------------------------------------------------------------------------------------------

def test_comparison_tells_last_digit_effects_from_different_results():
    """compare_reports / compare_screens accept what the arithmetic can do and nothing more:
    a last digit one unit off, a 16-digit R a few units off, the other PRINT form of the same
    R; they reject a different joint state, a missing cycle, a field two units off, an R off
    by more than EPS_X87, a different joint message."""
    name = next(e["name"] for e in _by_cost if e["pcbasic"]["outcome"] == "ok"
                and e["m0"] != 3 and e["pcbasic"]["cycles"] >= 2)
    sections = _load(name)
    out, screen = sections["pcbasic.pont.out"], sections["pcbasic.screen"]
    assert compare_reports(out, out, EPS_X87) == [] and compare_screens(screen, screen, 0) == []
    lines = out.split("\r\n")
    k = next(i for i, ln in enumerate(lines) if ln.endswith("    pin"))
    field = lines[k][5:16]                                 # the joint's DEFL.Y, "#####.#####"
    shifted = {n: format_shift(field, n) for n in (1, 2)}

    def with_line(new: str) -> str:
        return "\r\n".join(lines[:k] + [new] + lines[k + 1:])
    assert compare_reports(out, with_line(lines[k][:5] + shifted[1] + lines[k][16:]),
                           EPS_X87) == []
    assert compare_reports(out, with_line(lines[k][:5] + shifted[2] + lines[k][16:]), EPS_X87)
    assert compare_reports(out, with_line(lines[k].replace("    pin", "    fixed (+)")), EPS_X87)
    last = out.rfind("CYCLE LOADS;")
    assert compare_reports(out, out[:last], EPS_X87)
    r_line = next(ln for ln in lines if ln.startswith("R( 1 )="))
    r = Decimal(r_line.split("=")[1].strip().replace("D", "E"))
    for factor, ok in ((Decimal("3e-16"), True), (Decimal(EPS_X87) * 10, False)):
        moved = f"R( 1 )= {r * (1 + factor):.16g} "
        assert (compare_reports(out, out.replace(r_line, moved), EPS_X87) == []) is ok, moved
    assert numbers_agree(".0713321654820147", "7.133216548201471D-02", 0.0713, EPS_X87)
    ev = next(ln for ln in screen.split("\r\n") if pc.EVENT_RE.match(ln.strip()))
    other = ev.replace("POSITIVE", "NEGATIVE") if "POSITIVE" in ev else ev.replace(
        "NEGATIVE", "POSITIVE")
    assert compare_screens(screen, screen.replace(ev, other), EPS_X87)


def format_shift(field: str, units: int) -> str:
    """A "#####.#####" field moved by ``units`` in its last digit, same width."""
    v = Decimal(field.strip()) + Decimal(units).scaleb(-5)
    return f"{v:11.5f}"
