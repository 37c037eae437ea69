"""Bad-input cases of the conformance suite: the inputs of the project's own error tests.

Taken from tests/test_cli_errors.py (CASE_ERRORS: edits of a valid TOML case file; DAT_ERRORS:
broken PONT.DATs; FORTRAN_ERRORS: broken parameter and load files of the Fortran programs, read
by ``pontoon solve --fortran``).  What a port must do with each: exit status 2, exactly one line
on stderr, no output file.  The expected field (as this project names it) and the class of the
rule broken are given for the report; a port words its message its own way.
"""
from __future__ import annotations

import importlib
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
TESTS = ROOT / "tests"

#: rule text -> error class (the first key found in the rule)
CLASSES = [("is missing", "missing"), ("are missing", "missing"), ("is required", "missing"),
           ("needs", "missing"), ("must be finite", "not-finite"),
           ("must be a real number", "not-a-number"), ("must start with a number", "not-a-number"),
           ("must be a whole number", "not-a-whole-number"), ("positive integer", "not-a-whole-number"),
           ("true or false", "not-a-boolean"), ("is not a known key", "unknown-key"),
           ("must be one of", "not-an-allowed-value"), ("must be 0 or 1", "not-an-allowed-value"),
           ("must be 1 (symmetric)", "not-an-allowed-value"),
           ("does not exist", "out-of-range"), ("interior joint", "out-of-range"),
           ("must be positive", "out-of-range"), ("must not be negative", "out-of-range"),
           ("must not exceed", "out-of-range"), ("positive magnitude", "out-of-range"),
           ("lock angle", "out-of-range"), ("at least", "out-of-range"),
           ("metacentric height", "unstable"), ("weight density", "out-of-range"),
           ("must hold", "wrong-count"), ("must list", "wrong-count"),
           ("applies only to", "not-applicable"), ("is given twice", "duplicate"),
           ("not both", "conflicting")]


def error_class(rule: str | None) -> str:
    for key, cls in CLASSES:
        if rule and key in rule:
            return cls
    return "invalid"


def _errors_module():
    sys.path.insert(0, str(TESTS))
    try:
        return importlib.import_module("test_cli_errors")
    finally:
        sys.path.remove(str(TESTS))


def _slug(text: str) -> str:
    return "".join(c if c.isalnum() else "_" for c in text.lower()).strip("_")[:48]


def _case(cid, description, fmt, files, main, field, rule, options=None) -> tuple[dict, dict]:
    case = {"id": cid, "kind": "bad-input", "program": "pontoon-solve", "format": fmt,
            "description": description, "inputs": {n: f"input/{n}" for n in files},
            "stdin": None, "main_input": f"input/{main}",
            "outputs": {}, "variants": [], "options": options or {},
            "expect_error": {"exit_status": 2, "stderr_lines": 1, "output_written": False,
                             "field": field, "rule": rule, "class": error_class(rule),
                             "source": "tests/test_cli_errors.py (this project's error tests)"},
            "tolerances": {"exit_status": {"rule": "equal", "reason": "2 is bad input"},
                           "stderr": {"rule": "one line", "reason": "one line naming the "
                                      "field, the value and the rule; no traceback"},
                           "output": {"rule": "absent", "reason": "nothing written half"}}}
    return case, {f"input/{n}": t.encode("utf-8") for n, t in files.items()}


def build(progress=print):
    t = _errors_module()
    progress("bad-input cases (tests/test_cli_errors.py)")
    seen: set[str] = set()

    def unique(cid: str) -> str:
        base, k = cid, 2
        while cid in seen:
            cid, k = f"{base}_{k}", k + 1
        seen.add(cid)
        return cid

    for name, (old, new), field, rule in t.CASE_ERRORS:
        if field is None:
            continue
        text = t._edit(t.CASE, old, new)
        yield _case(unique(f"bad_toml_{_slug(name)}"), f"case file: {name}", "toml",
                    {"case.toml": text}, "case.toml", field, rule)
    for name, text, field, rule in t.DAT_ERRORS:
        yield _case(unique(f"bad_pontdat_{_slug(name)}"), f"PONT.DAT: {name}", "pont-dat",
                    {"PONT.DAT": text}, "PONT.DAT", field, rule)
    for name, kw, field, rule in t.FORTRAN_ERRORS:
        params = kw.get("params", t.PARAMS)
        loads = kw.get("loads", (t.T1 / "T1LOAD").read_text())
        extra = kw.get("extra", ("--pontoons", 9, "--connection", "hinged"))
        opts = {str(extra[i]).lstrip("-"): extra[i + 1] for i in range(0, len(extra) - 1, 2)}
        yield _case(unique(f"bad_fortran_{_slug(name)}"), f"Fortran inputs: {name}",
                    "fortran-files", {"PARAMS": params, "LOADS": loads}, "PARAMS", field, rule,
                    {"fortran": opts})
