"""Which tests execute which line of pontoon/ and symbolic/: the coverage map that
scripts/mutation_test.py --coverage uses to run a mutant's covering tests first.

    nice -n 10 python scripts/coverage_map.py --out docs/mutation/coverage-<commit>.json

runs, once, the union of the tests that scripts/mutation.toml maps to any source (both stages,
every entry; the options ``-k`` and ``--deselect`` are the entries' own and are not applied
here, the map being a superset) under coverage.py with one context per test
(scripts/coverage_contexts.py: the node id, also in the ``pontoon`` processes a test starts),
hypothesis profile ``mutation`` as in a mutant's run, and writes per source file its sha256 and,
per executed line, the tests that executed it (node ids without parameters; '' for code run
outside any test, such as a module's import).  Left out (``SLOW``): the
conformance tests that run the whole suite through the command line (> 10 min each under
coverage); the lines only they execute are absent from the map, which scripts/mutation_test.py
allows for (a mutant the map's tests do not kill still runs its entry's whole lists).
"""
from __future__ import annotations

import argparse
import hashlib
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import mutation_test  # noqa: E402 - the map's own reader

ROOT = mutation_test.ROOT
SLOW = ["tests/test_conformance.py::test_the_projects_own_command_line_passes_the_whole_suite",
        "tests/test_conformance.py::test_regenerating_the_suite_from_the_originals_reproduces_it",
        "tests/test_conformance.py::test_a_planted_erratum_fails_and_the_report_names_cases_fields_and_the_erratum",
        "tests/test_conformance.py::test_a_changed_coefficient_that_no_erratum_explains_fails_unexplained"]
RC = """[run]
source = pontoon, symbolic
data_file = {data}
parallel = true
patch = subprocess
plugins = coverage_contexts
"""


def selection(config: dict) -> list[str]:
    """The union of every entry's test files and node ids, without the entries' options."""
    out: list[str] = []
    for entry in config["map"]:
        args = list(entry["tests"]) + list(entry.get("confirm", []))
        skip = False
        for a in args:
            if skip:
                skip = False
            elif a in ("-k", "--deselect"):
                skip = True
            elif a not in out:
                out.append(a)
    files = {a for a in out if "::" not in a}
    return [a for a in out if a.split("::")[0] not in files or "::" not in a]


def function_id(context: str) -> str:
    """A test's node id without its parameters (``tests/t.py::test_f[2]`` -> ``tests/t.py::test_f``):
    the unit the map records ('' is code run outside any test: imports, collection)."""
    head, sep, rest = context.partition("::")
    return head + sep + rest.split("[", 1)[0] if sep else context


def build(tree: Path, out: Path, tests: list[str] | None = None) -> dict:
    config = mutation_test.load_config(tree / "scripts" / "mutation.toml")
    tests = tests or selection(config)
    with tempfile.TemporaryDirectory(prefix="coverage-map-") as tmp:
        rc = Path(tmp) / "coveragerc"
        rc.write_text(RC.format(data=Path(tmp) / "cov"))
        env = dict(os.environ, HYPOTHESIS_PROFILE="mutation", PYTHONDONTWRITEBYTECODE="1",
                   PYTHONPATH=f"{tree}{os.pathsep}{tree / 'scripts'}", COVERAGE_RCFILE=str(rc))
        env.pop("CI", None)
        cmd = [sys.executable, "-m", "coverage", "run", "-m", "pytest", "-q", "-p",
               "no:cacheprovider", "-p", "no:randomly", *tests,
               *[x for t in SLOW for x in ("--deselect", t)]]
        t0 = time.monotonic()
        proc = subprocess.run(cmd, cwd=tree, env=env)
        wall = time.monotonic() - t0
        subprocess.run([sys.executable, "-m", "coverage", "combine", "-q"], cwd=tree, env=env,
                       check=True)
        import coverage
        data = coverage.CoverageData(basename=str(Path(tmp) / "cov"))
        data.read()
        names: dict[str, int] = {}
        files = {}
        for filename in sorted(data.measured_files()):
            rel = Path(filename).resolve().relative_to(tree.resolve()).as_posix()
            by_line = data.contexts_by_lineno(filename)
            lines = {}
            for line, contexts in sorted(by_line.items()):
                ids = sorted({names.setdefault(function_id(c), len(names)) for c in contexts})
                lines[str(line)] = ids
            files[rel] = {"sha256": hashlib.sha256((tree / rel).read_bytes()).hexdigest(),
                          "lines": lines}
    commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=tree,
                            capture_output=True, text=True).stdout.strip()
    record = {"commit": commit, "command": "nice -n 10 python scripts/coverage_map.py --out "
              f"{out.as_posix()}", "pytest_exit": proc.returncode, "wall_seconds": round(wall),
              "selection": tests, "left_out": SLOW,
              "contexts": [c for c, _ in sorted(names.items(), key=lambda kv: kv[1])],
              "files": files}
    return record


def merge(old: dict, new: dict) -> dict:
    """``old`` with ``new``'s tests added, e.g. the tests written after the map was made; a file
    whose sha256 differs from the map's is left as the map has it (listed in ``added``)."""
    names = {c: i for i, c in enumerate(old["contexts"])}
    skipped = []
    for rel, entry in new["files"].items():
        mine = old["files"].setdefault(rel, {"sha256": entry["sha256"], "lines": {}})
        if mine["sha256"] != entry["sha256"]:
            skipped.append(rel)     # changed since the map: its lines there no longer apply
            continue
        for line, ids in entry["lines"].items():
            got = set(mine["lines"].get(line, []))
            got.update(names.setdefault(new["contexts"][i], len(names)) for i in ids)
            mine["lines"][line] = sorted(got)
    old["contexts"] = [c for c, _ in sorted(names.items(), key=lambda kv: kv[1])]
    old["selection"] = old["selection"] + [t for t in new["selection"] if t not in old["selection"]]
    old["added"] = old.get("added", []) + [{"commit": new["commit"], "tests": new["selection"],
                                            "wall_seconds": new["wall_seconds"],
                                            "pytest_exit": new["pytest_exit"],
                                            "files_changed_since_the_map": skipped}]
    return old


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", type=Path, required=True)
    ap.add_argument("--add", nargs="+", metavar="TEST", default=None,
                    help="run only these tests and add them to the map --out already holds")
    args = ap.parse_args(argv)
    record = build(ROOT, args.out, args.add)
    if args.add:
        record = merge(json.loads((ROOT / args.out).read_text()), record)
    (ROOT / args.out).write_text(json.dumps(record, separators=(",", ":")) + "\n")
    print(f"{len(record['files'])} files, {len(record['contexts'])} contexts, "
          f"pytest exit {record['pytest_exit']}, {record['wall_seconds']} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
