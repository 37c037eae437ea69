"""Field-by-field comparison of a port's output with a case's expected output.

Each comparison returns a list of ``Check`` (one per field or field group): its status, the
largest error and the tolerance it was held to, and where the worst difference is.  Tolerances
come from the case (``case.json`` "tolerances", each with its reason); nothing here has a bare
default of its own except the scales they name.
"""
from __future__ import annotations

import math
import re
from dataclasses import asdict, dataclass

NUMBER = re.compile(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[EeDd][-+]?\d+)?")


@dataclass
class Check:
    """One compared field: ``status`` 'pass' or 'fail', the largest ``error`` found and the
    ``tolerance`` it was held to (None where the rule is equality), ``where`` the worst entry is,
    and the ``expected`` and ``got`` values there."""

    field: str
    status: str
    error: float | None = None
    tolerance: float | None = None
    where: str = ""
    expected: object = None
    got: object = None
    note: str = ""

    def as_dict(self) -> dict:
        return {k: v for k, v in asdict(self).items() if v not in (None, "")}


def _num(text: str) -> float:
    return float(text.replace("D", "E").replace("d", "e"))


def compare_bytes(name: str, expected: bytes, got: bytes | None) -> list[Check]:
    """Byte equality; on a difference: how many lines differ, the first one, and how far apart
    the numbers on the differing lines are (relative), to tell arithmetic from logic."""
    if got is None:
        return [Check(name, "fail", note="the port wrote no such output")]
    if got == expected:
        return [Check(name, "pass", note=f"{len(expected)} bytes identical")]
    a = expected.decode("latin-1").splitlines()
    b = got.decode("latin-1").splitlines()
    bad = [i for i in range(max(len(a), len(b))) if i >= len(a) or i >= len(b) or a[i] != b[i]]
    first = bad[0]
    worst, numeric = 0.0, True
    for i in bad:
        if i >= len(a) or i >= len(b):
            numeric = False
            continue
        na, nb = NUMBER.findall(a[i]), NUMBER.findall(b[i])
        if len(na) != len(nb) or NUMBER.sub("#", a[i]).split() != NUMBER.sub("#", b[i]).split():
            numeric = False
            continue
        for x, y in zip(na, nb):
            try:
                fx, fy = _num(x), _num(y)
            except ValueError:
                numeric = False
                continue
            if fx != fy:
                worst = max(worst, abs(fx - fy) / max(abs(fx), abs(fy), 1e-300))
    note = (f"{len(bad)} of {len(a)} lines differ"
            + (f"; only in their numbers, the largest relative difference {worst:.3g}" if numeric
               else "; the text differs, not only the numbers"))
    return [Check(name, "fail", error=worst if numeric else None, where=f"line {first + 1}",
                  expected=a[first] if first < len(a) else "<end of file>",
                  got=b[first] if first < len(b) else "<end of file>", note=note)]


def _scale(exp: dict, keys: list[tuple[str, str]]) -> float:
    vals = []
    for group, key in keys:
        for row in exp.get(group, []):
            v = row.get(key)
            if isinstance(v, list):
                vals += [abs(x) for x in v]
            elif isinstance(v, (int, float)):
                vals.append(abs(v))
    return max(vals, default=0.0)


def _numeric(field: str, exp_rows, got_rows, key, atol, label) -> Check:
    worst, where, e_w, g_w = 0.0, "", None, None
    for i, (er, gr) in enumerate(zip(exp_rows, got_rows)):
        ev, gv = er.get(key), gr.get(key)
        ev_l = ev if isinstance(ev, list) else [ev]
        gv_l = gv if isinstance(gv, list) else [gv]
        if ev is None and gv is None:
            continue
        if gv is None or len(ev_l) != len(gv_l):
            return Check(field, "fail", where=f"{label} {er.get('index', i + 1)}", expected=ev,
                         got=gv, note="missing or of another length")
        for x, y in zip(ev_l, gv_l):
            if not isinstance(y, (int, float)) or isinstance(y, bool) or not math.isfinite(y):
                return Check(field, "fail", where=f"{label} {er.get('index', i + 1)}",
                             expected=ev, got=gv, note="not a finite number")
            d = abs(x - y)
            if d > worst:
                worst, where, e_w, g_w = d, f"{label} {er.get('index', i + 1)}", x, y
    return Check(field, "pass" if worst <= atol else "fail", worst, atol, where, e_w, g_w)


def _events(expected: list[dict], got: list[dict], atol: float) -> list[Check]:
    if not isinstance(got, list) or len(got) != len(expected):
        return [Check("events", "fail", expected=len(expected),
                      got=len(got) if isinstance(got, list) else got,
                      note="a different number of events")]
    worst, where = 0.0, ""
    for i, (e, g) in enumerate(zip(expected, got)):
        d = abs(e["load_factor"] - g.get("load_factor", math.inf))
        if d > worst:
            worst, where = d, f"event {i + 1}"
    lf = Check("events[].load_factor", "pass" if worst <= atol else "fail", worst, atol, where)

    def groups(evs):       # events within the tie tolerance form one simultaneous set
        out, cur, last = [], [], None
        for e in evs:
            if last is not None and e["load_factor"] - last > 1e-8:
                out.append(sorted(cur))
                cur = []
            cur.append((e.get("joint"), e.get("change")))
            last = e["load_factor"]
        return out + ([sorted(cur)] if cur else [])

    ge, gg = groups(expected), groups(got)
    bad = next((k for k, (a, b) in enumerate(zip(ge, gg)) if a != b), None)
    if bad is None and len(ge) == len(gg):
        which = Check("events[].joint/change", "pass", note=f"{len(expected)} events")
    else:
        k = bad if bad is not None else min(len(ge), len(gg))
        which = Check("events[].joint/change", "fail", where=f"event set {k + 1}",
                      expected=ge[k] if k < len(ge) else None, got=gg[k] if k < len(gg) else None)
    return [lf, which]


def compare_result(expected: dict, got: object, tolerances: dict) -> list[Check]:
    """The clean JSON result, field group by field group, under the case's tolerances."""
    if not isinstance(got, dict):
        return [Check("result.json", "fail", note="not a JSON object")]
    out: list[Check] = []
    ej, gj = expected["joints"], got.get("joints")
    em, gm = expected["members"], got.get("members")
    if not isinstance(gj, list) or len(gj) != len(ej):
        return [Check("joints", "fail", expected=len(ej), got=len(gj) if isinstance(gj, list)
                      else gj, note="a different number of joints")]
    if not isinstance(gm, list) or len(gm) != len(em):
        return [Check("members", "fail", expected=len(em), got=len(gm) if isinstance(gm, list)
                      else gm, note="a different number of members")]
    rel = lambda name: tolerances[name]["value"]  # noqa: E731
    s_disp = _scale(expected, [("joints", "displacement")])
    s_slope = _scale(expected, [("joints", "slope_left"), ("joints", "slope_right"),
                                ("joints", "relative_rotation")])
    s_mom = _scale(expected, [("joints", "moment"), ("members", "end_moments")])
    s_shear = _scale(expected, [("members", "end_shears")])
    # where every slope is round-off (a rigid chain under a central load), 1e-9 of the largest
    # slope would hold round-off to round-off: the floor is the displacement scale per unit length
    s_slope = max(s_slope, s_disp)
    t_slope = "joints[].slope_left/slope_right/rotation/relative_rotation"
    out.append(_numeric("joints[].displacement", ej, gj, "displacement",
                        rel("joints[].displacement") * s_disp, "joint"))
    for key in ("slope_left", "slope_right", "rotation", "relative_rotation"):
        out.append(_numeric(f"joints[].{key}", ej, gj, key, rel(t_slope) * s_slope, "joint"))
    out.append(_numeric("joints[].moment", ej, gj, "moment", rel("joints[].moment") * s_mom,
                        "joint"))
    states = [(e.get("state"), g.get("state")) for e, g in zip(ej, gj)]
    bad = next((i for i, (a, b) in enumerate(states) if a != b), None)
    out.append(Check("joints[].state", "pass" if bad is None else "fail",
                     where="" if bad is None else f"joint {bad + 1}",
                     expected=None if bad is None else states[bad][0],
                     got=None if bad is None else states[bad][1]))
    out.append(_numeric("members[].end_shears", em, gm, "end_shears",
                        rel("members[].end_shears") * s_shear, "member"))
    out.append(_numeric("members[].end_moments", em, gm, "end_moments",
                        rel("members[].end_moments") * s_mom, "member"))
    if "heave" in em[0]:
        s_heave = _scale(expected, [("members", "heave")])
        s_pitch = _scale(expected, [("members", "pitch")])
        out.append(_numeric("members[].heave", em, gm, "heave",
                            rel("members[].heave/pitch") * max(s_heave, s_disp), "member"))
        out.append(_numeric("members[].pitch", em, gm, "pitch",
                            rel("members[].heave/pitch") * max(s_pitch, s_slope), "member"))
    out += _events(expected["events"], got.get("events"), 1e-9)
    return out


def compare_error(expect: dict, status: int | None, stderr: str, wrote: bool) -> list[Check]:
    """A bad input: exit status 2, one line on stderr (no traceback), no output written."""
    lines = [ln for ln in stderr.splitlines() if ln.strip()]
    named = expect.get("field") and expect["field"].split(" = ")[0] in stderr
    return [Check("exit_status", "pass" if status == expect["exit_status"] else "fail",
                  expected=expect["exit_status"], got=status),
            Check("stderr", "pass" if len(lines) == 1 and "Traceback" not in stderr else "fail",
                  expected="one line", got=f"{len(lines)} lines" if len(lines) != 1 else lines[0]),
            Check("output", "fail" if wrote else "pass", expected="no output file",
                  got="an output file" if wrote else "none"),
            Check("field named", "pass", note=("names " if named else "does not name ")
                  + repr(expect.get("field")) + " as this project does (informational: a port "
                  "words its message its own way)")]


def compare_appendix_h(got: bytes | None) -> list[Check]:
    """A PONTOON report against the 300 fields Appendix H prints (golden.appendix_h.compare:
    every printed digit; the layout is not compared)."""
    from golden import appendix_h
    if got is None:
        return [Check("appendix-h-fields", "fail", note="the port wrote no PONT.OUT")]
    try:
        actual = appendix_h.parse_report(got.decode("latin-1"))
    except ValueError as exc:
        return [Check("appendix-h-fields", "fail", note=f"cannot be read as a PONTOON report: {exc}")]
    cmp = appendix_h.compare(appendix_h.load(), actual)
    first = cmp.mismatches[0] if cmp.mismatches else None
    return [Check("appendix-h-fields", "pass" if cmp.matched == cmp.total else "fail",
                  error=float(cmp.total - cmp.matched), tolerance=0.0,
                  where="" if first is None else f"cycle {first[0].cycle} {first[0].kind} "
                  f"(thesis line {first[0].line})",
                  expected=None if first is None else first[0].text,
                  got=None if first is None or first[1] is None else first[1].text,
                  note=f"{cmp.matched} of {cmp.total} printed fields reproduced")]
