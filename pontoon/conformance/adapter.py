"""This project as an implementation under test: ``python -m pontoon.conformance.adapter JOB``.

Reads the runner's ``job.json`` and runs what the case asks for with this project's own
programs, in the job's folder: the legacy ports (``python -m legacy.<program>``) for legacy
cases, ``pontoon solve`` for clean and bad-input cases.  Its exit status, stdout and stderr are
the program's.  The template to give ``pontoon conformance --exe`` is::

    python -m pontoon.conformance.adapter {job}
"""
from __future__ import annotations

import json
import sys


def _legacy(job: dict) -> int:
    prog = job["program"]
    sys.argv = [f"legacy.{prog.lower()}"]      # the ports read no arguments but their own
    if prog == "PONTOON":
        from legacy import pontoon
        o = job["options"]
        return pontoon.main(["--masks", o.get("masks", "printed"),
                             "--arithmetic", o.get("arithmetic", "x87")]) or 0
    if prog == "PONTINPUT1":
        from legacy import pontinput1
        return pontinput1.main(["--arithmetic", job["options"].get("arithmetic", "x87")]) or 0
    import importlib
    return importlib.import_module(f"legacy.{prog.lower()}").main() or 0


def _solve_argv(job: dict) -> list[str]:
    fmt, out = job["format"], job["output"]
    if fmt == "toml":
        return ["solve", job["input"], "--json", out]
    if fmt == "pont-dat":
        return ["solve", "--pont-dat", job["input"], "--json", out]
    if fmt == "fortran-files":
        argv = ["solve", "--fortran", job["inputs"]["PARAMS"], job["inputs"]["LOADS"]]
        for key, value in job["options"].get("fortran", {}).items():
            argv += [f"--{key}", str(value)]
        return argv + ["--json", out]
    raise SystemExit(f"adapter: format {fmt!r} is not one this project reads")


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    if len(argv) != 1:
        print("usage: python -m pontoon.conformance.adapter JOB.json", file=sys.stderr)
        return 2
    with open(argv[0]) as fh:
        job = json.load(fh)
    if job["kind"] == "legacy":
        return _legacy(job)
    from pontoon.cli import main as cli
    return cli(_solve_argv(job))


if __name__ == "__main__":
    sys.exit(main())
