"""Run another implementation on every case of the conformance suite and compare its outputs.

The implementation is a command template or a Python callable.  For each case the runner makes a
fresh folder holding the case's input files and a ``job.json`` (what the case asks for), then runs
the template with these placeholders filled in (each shell-quoted):

    {input}    the main input file (TOML case, PONT.DAT, the Fortran PARAMS file), or the folder
    {output}   where to write the result (clean cases: the result JSON; bad input: the same path,
               which must then stay absent)
    {workdir}  the run folder (also the current folder of the command)
    {job}      job.json: id, kind, program, format, input, output, inputs (name -> path),
               stdin (path or null), options
    {program} {kind} {format} {id}

and the case's console dialogue on its standard input.  Legacy programs write their files
(``fort.1``, ``PONT.OUT``, ``PONT.DAT``) in the run folder, as the originals do; their stdout is
compared too where the case has an expected ``stdout``.  A callable gets the job dict and returns
``(exit_status, stdout, stderr)``.
"""
from __future__ import annotations

import json
import shlex
import subprocess
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable

from pontoon.conformance import compare
from pontoon.conformance.suite import Case

Runner = Callable[[dict], tuple[int, str, str]]


@dataclass
class CaseResult:
    """A case's outcome: 'pass' or 'fail', its checks, and the known difference (a variant:
    an erratum, a quirk, another arithmetic) that the port's output matches where it fails."""

    case: Case
    status: str
    checks: list[compare.Check] = field(default_factory=list)
    explained_by: list[dict] = field(default_factory=list)
    seconds: float = 0.0
    error: str = ""

    def as_dict(self) -> dict:
        return {"id": self.case.id, "kind": self.case.kind, "program": self.case.program,
                "status": self.status, "seconds": round(self.seconds, 3),
                "failed_fields": [c.field for c in self.checks if c.status == "fail"],
                "checks": [c.as_dict() for c in self.checks],
                "explained_by": self.explained_by, **({"error": self.error} if self.error else {})}


def _job(case: Case, work: Path) -> dict:
    for name, rel in case.inputs.items():
        (work / name).write_bytes(case.path(rel).read_bytes())
    main = Path(case.main_input).name if case.main_input else None
    job = {"id": case.id, "kind": case.kind, "program": case.program, "format": case.format,
           "workdir": str(work), "input": str(work / main) if main else str(work),
           "output": str(work / "output" / "result.json"),
           "inputs": {n: str(work / n) for n in case.inputs},
           "stdin": str(case.path(case.stdin)) if case.stdin else None, "options": case.options}
    (work / "output").mkdir()
    (work / "job.json").write_text(json.dumps(job, indent=1))
    return job


def command_runner(template: str, timeout: float = 300.0) -> Runner:
    """A Runner that runs ``template`` (see the module docstring) in the job's folder."""
    def run(job: dict) -> tuple[int, str, str]:
        values = {k: shlex.quote(str(job.get(k, ""))) for k in
                  ("input", "output", "workdir", "program", "kind", "format", "id")}
        values["job"] = shlex.quote(str(Path(job["workdir"]) / "job.json"))
        argv = shlex.split(template.format(**values))
        stdin = Path(job["stdin"]).read_bytes() if job["stdin"] else b""
        try:
            done = subprocess.run(argv, cwd=job["workdir"], input=stdin, capture_output=True,
                                  timeout=timeout)
        except subprocess.TimeoutExpired:
            return -1, "", f"timed out after {timeout} s"
        return done.returncode, done.stdout.decode("latin-1"), done.stderr.decode("latin-1")
    return run


def _find(work: Path, name: str) -> bytes | None:
    for p in work.iterdir():        # GW-BASIC upper-cases the names of the files it creates
        if p.is_file() and p.name.upper() == name.upper():
            return p.read_bytes()
    return None


def _outputs(case: Case, work: Path, job: dict, stdout: str) -> dict[str, object]:
    got: dict[str, object] = {}
    for name, spec in case.outputs.items():
        if name == "stdout":
            got[name] = stdout.encode("latin-1")
        elif spec["compare"] == "result-json":
            path = Path(job["output"])
            try:
                got[name] = json.loads(path.read_text()) if path.exists() else None
            except ValueError:
                got[name] = "not JSON"
        else:
            got[name] = _find(work, name)
    return got


def _checks(case: Case, got: dict[str, object], expected: dict[str, object]) -> list[compare.Check]:
    out: list[compare.Check] = []
    for name, spec in case.outputs.items():
        if spec["compare"] == "result-json":
            out += compare.compare_result(expected[name], got.get(name), case.tolerances)
        elif spec["compare"] == "appendix-h-fields":
            out += compare.compare_appendix_h(got.get(name))
        else:
            out += compare.compare_bytes(name, expected[name], got.get(name))
    return out


def _expected(case: Case, file: str, compare_as: str):
    data = case.path(file).read_bytes()
    return json.loads(data) if compare_as == "result-json" else data


def run_case(case: Case, runner: Runner) -> CaseResult:
    """Run one case with ``runner`` and compare (see the module docstring)."""
    t0 = time.perf_counter()
    with tempfile.TemporaryDirectory(prefix=f"conformance-{case.id}-") as tmp:
        work = Path(tmp)
        job = _job(case, work)
        try:
            status, stdout, stderr = runner(job)
        except Exception as exc:          # a callable that raises: the case fails, the run goes on
            return CaseResult(case, "fail", error=f"{type(exc).__name__}: {exc}",
                              seconds=time.perf_counter() - t0)
        if case.kind == "bad-input":
            wrote = any((work / "output").iterdir())
            checks = compare.compare_error(case.expect_error, status, stderr, wrote)
            ok = all(c.status == "pass" for c in checks)
            return CaseResult(case, "pass" if ok else "fail", checks,
                              seconds=time.perf_counter() - t0)
        got = _outputs(case, work, job, stdout)
    expected = {n: _expected(case, s["file"], s["compare"]) for n, s in case.outputs.items()}
    checks = _checks(case, got, expected)
    if status != 0:
        checks.insert(0, compare.Check("exit_status", "fail", expected=0, got=status,
                                       note=stderr.strip().splitlines()[-1] if stderr.strip() else ""))
    ok = all(c.status == "pass" for c in checks)
    result = CaseResult(case, "pass" if ok else "fail", checks, seconds=time.perf_counter() - t0)
    if not ok:
        result.explained_by = explain(case, got, expected)
    return result


def explain(case: Case, got: dict, expected: dict) -> list[dict]:
    """The case's variants (known differences) that the port's failing outputs match."""
    found = []
    for v in case.variants:
        alt = dict(expected)
        alt[v["output"]] = _expected(case, v["file"], case.outputs[v["output"]]["compare"])
        if all(c.status == "pass" for c in _checks(case, got, alt)):
            found.append({k: v[k] for k in ("name", "explains", "reference") if k in v})
    return found


def run_suite(cases: list[Case], runner: Runner, progress=None, jobs: int = 1) -> list[CaseResult]:
    """Every case, ``jobs`` at a time (threads: each case is its own process or callable); the
    results in the order of ``cases``."""
    from concurrent.futures import ThreadPoolExecutor, as_completed
    out: dict[int, CaseResult] = {}
    with ThreadPoolExecutor(max_workers=max(1, jobs)) as pool:
        futures = {pool.submit(run_case, case, runner): i for i, case in enumerate(cases)}
        for done, fut in enumerate(as_completed(futures), 1):
            r = out[futures[fut]] = fut.result()
            if progress:
                progress(f"[{done}/{len(cases)}] {r.case.id}: {r.status}"
                         + (f" (explained: {r.explained_by[0]['name']})" if r.explained_by else ""))
    return [out[i] for i in range(len(cases))]
