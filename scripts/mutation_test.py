"""Sampled mutation testing of pontoon/ and symbolic/: does the test suite notice a wrong line?

    nice python scripts/mutation_test.py --package pontoon --package symbolic --sample 60 --seed 15

Every mutation site of the package's sources is listed from their syntax trees (``ast``):

* ``binop``: an arithmetic operator swapped (+ -, * /, ** *, // /), also in ``+=`` and the like;
* ``compare``: a comparison moved across its boundary or negated (< <=, > >=, == !=, in / not in,
  is / is not);
* ``constant``: a number changed (an int n to n+1, a float x to 1.5 x, 0.0 to 1.0) or True/False
  swapped;
* ``boolop``: ``and`` / ``or`` swapped; ``unary``: a minus sign or a ``not`` removed;
* ``delete``: a statement (assignment, expression, return, raise, ``if`` block) replaced by ``pass``.

Docstrings, other strings and lines marked ``# pragma: no mutate`` are left alone.  A sample of
``--sample`` sites per package is drawn with ``random.Random(seed)`` from the sorted list, so a
seed and a commit name a sample.  The tree is copied to a temporary folder once (no .git, no
caches, ``PYTHONDONTWRITEBYTECODE``); each mutant is written there, the tests that
scripts/mutation.toml maps to its file run with ``pytest -x`` under the hypothesis profile
``mutation`` (fixed draws, tests/conftest.py) and a timeout, and the file is restored with its
stamp (a mutant of a numba file, or of a module one imports from, runs with an empty
``NUMBA_CACHE_DIR``: see ``numba_family``).  Each map
entry has two stages: ``tests`` (the tests that exercise the module most directly) and
``confirm`` (the rest of the tests that exercise it, slow ones among them), run only when the
mutant survives the first, so that a kill is cheap and a survivor has met every test mapped to
its file.  A stage's timeout is 3 x the entry's unmutated ``seconds`` + 60 s (``--timeout``
overrides it).  A mutant is *killed* when a stage fails or times out, *survives* when both pass.
A kill counts only when the test that failed passes on the unmutated tree (run once per failing
test; otherwise the verdict is 'baseline-fails' and the mutant is not counted), which costs far
less than a baseline run of every selection; a stage pytest could not run ('error N': the
mutant broke an import, so nothing collected) counts only if the unmutated selection collects.
The packages' samples run interleaved (the first
mutant of each, then the second, ...), so that a run cut short leaves a prefix of every sample.
With ``--coverage MAP`` (scripts/coverage_map.py: the tests that execute each line) a mutant
first runs only the tests of its entry that execute its statement (stage 0; for a ``def`` line
the function's body): a failure there, by a test that passes unmutated, is a kill; anything else
runs the entry's stages as without the map, so that a survivor has met every mapped test.  A
mutant whose statement no test of the map executes is recorded as surviving at once ('executed':
false), if the map ran every test of its entry on these very bytes (the file's sha256);
otherwise it runs the stages too.  ``--quick`` (training runs) stops after stage 0.
Results go line by line to ``--out`` (JSON lines: a rerun with the same file skips mutants
already there); the summary lists the survivors, which docs/verification.md classifies
(equivalent, or the test that now kills it).
"""
from __future__ import annotations

import argparse
import ast
import fnmatch
import hashlib
import itertools
import json
import os
import random
import shutil
import subprocess
import sys
import tempfile
import time
import tomllib
from dataclasses import asdict, dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
CONFIG = ROOT / "scripts" / "mutation.toml"

BINOPS = {ast.Add: ("+", "-"), ast.Sub: ("-", "+"), ast.Mult: ("*", "/"), ast.Div: ("/", "*"),
          ast.Pow: ("**", "*"), ast.FloorDiv: ("//", "/"), ast.Mod: ("%", "//")}
COMPARES = {ast.Lt: ("<", "<="), ast.LtE: ("<=", "<"), ast.Gt: (">", ">="), ast.GtE: (">=", ">"),
            ast.Eq: ("==", "!="), ast.NotEq: ("!=", "=="), ast.In: ("in", "not in"),
            ast.NotIn: ("not in", "in"), ast.Is: ("is", "is not"), ast.IsNot: ("is not", "is")}
DELETABLE = (ast.Assign, ast.AugAssign, ast.AnnAssign, ast.Expr, ast.Return, ast.Raise, ast.If)


@dataclass
class Mutant:
    """One change: in ``path`` (relative to the root), bytes ``start``..``end`` of the source
    become ``new``; ``kind``, ``line`` and ``what`` describe it."""

    path: str
    line: int
    kind: str
    start: int
    end: int
    new: str
    what: str

    @property
    def key(self) -> str:
        return f"{self.path}:{self.line}:{self.start}:{self.kind}:{self.what}"


def _offsets(src: bytes) -> list[int]:
    out, pos = [0], 0
    for line in src.split(b"\n"):
        pos += len(line) + 1
        out.append(pos)
    return out


def _docstrings(tree: ast.AST) -> set[int]:
    ids = set()
    for node in ast.walk(tree):
        if isinstance(node, (ast.Module, ast.ClassDef, ast.FunctionDef, ast.AsyncFunctionDef)):
            body = node.body
            if body and isinstance(body[0], ast.Expr) and isinstance(body[0].value, ast.Constant) \
                    and isinstance(body[0].value.value, str):
                ids.add(id(body[0]))
    return ids


def sites(path: Path, rel: str) -> list[Mutant]:
    """Every mutation site of one source file (see the module docstring)."""
    src = path.read_bytes()
    tree = ast.parse(src)
    off = _offsets(src)
    lines = src.split(b"\n")
    pos = lambda ln, col: off[ln - 1] + col          # noqa: E731 - ast columns are UTF-8 bytes
    skip_lines = {i + 1 for i, t in enumerate(lines) if b"pragma: no mutate" in t}
    docs = _docstrings(tree)
    in_fstring = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.JoinedStr):
            in_fstring.update(id(n) for n in ast.walk(node))
    out: list[Mutant] = []

    def between(a: ast.AST, b: ast.AST, token: str, new: str, kind: str, line: int) -> None:
        lo, hi = pos(a.end_lineno, a.end_col_offset), pos(b.lineno, b.col_offset)
        seg = src[lo:hi].decode()
        i = seg.find(token)
        if i < 0 or line in skip_lines:
            return
        s = lo + len(seg[:i].encode())
        out.append(Mutant(rel, line, kind, s, s + len(token.encode()), new, f"{token} -> {new}"))

    for node in ast.walk(tree):
        line = getattr(node, "lineno", 0)
        if line in skip_lines:
            continue
        if isinstance(node, ast.BinOp) and type(node.op) in BINOPS:
            between(node.left, node.right, *BINOPS[type(node.op)], "binop", line)
        elif isinstance(node, ast.AugAssign) and type(node.op) in BINOPS:
            t, n = BINOPS[type(node.op)]
            between(node.target, node.value, t + "=", n + "=", "binop", line)
        elif isinstance(node, ast.Compare) and type(node.ops[0]) in COMPARES:
            between(node.left, node.comparators[0], *COMPARES[type(node.ops[0])], "compare", line)
        elif isinstance(node, ast.BoolOp):
            t, n = ("and", "or") if isinstance(node.op, ast.And) else ("or", "and")
            between(node.values[0], node.values[1], t, n, "boolop", line)
        elif isinstance(node, ast.UnaryOp) and isinstance(node.op, (ast.USub, ast.Not)):
            s, e = pos(node.lineno, node.col_offset), pos(node.operand.lineno, node.operand.col_offset)
            text = src[s:e].decode()
            out.append(Mutant(rel, line, "unary", s, e, "", f"{text.strip()} removed"))
        elif isinstance(node, ast.Constant) and id(node) not in in_fstring:
            v = node.value
            if isinstance(v, bool):
                new = repr(not v)
            elif isinstance(v, int):
                new = repr(v + 1)
            elif isinstance(v, float):
                new = repr(1.0 if v == 0 else v * 1.5)
            else:
                continue
            s, e = pos(node.lineno, node.col_offset), pos(node.end_lineno, node.end_col_offset)
            out.append(Mutant(rel, line, "constant", s, e, new, f"{src[s:e].decode()} -> {new}"))
        if isinstance(node, DELETABLE) and id(node) not in docs:
            s, e = pos(node.lineno, node.col_offset), pos(node.end_lineno, node.end_col_offset)
            first = src[s:e].decode().splitlines()[0]
            if first.startswith(("from __future__", "__all__")):
                continue
            out.append(Mutant(rel, line, "delete", s, e, "pass", f"deleted: {first[:60]}"))
    return out


def apply(src: bytes, m: Mutant) -> bytes:
    return src[:m.start] + m.new.encode() + src[m.end:]


def replayed(record: Path, package: str, every: list[Mutant]) -> list[Mutant]:
    """The mutants of ``record`` (a --out file, maybe of another commit) of ``package`` that this
    tree still has: the same file, kind and change, and the same mutated line (byte offsets
    move when a file changes), in the record's order."""
    out = []
    for line in record.read_text().splitlines():
        rec = json.loads(line)
        if rec["package"] != package:
            continue
        for m in every:
            if (m.path, m.kind, m.what) == (rec["path"], rec["kind"], rec["what"]):
                src = (ROOT / m.path).read_bytes()
                text = apply(src, m).split(b"\n")[m.line - 1].decode(errors="replace").strip()
                if text == rec["mutated_line"]:
                    out.append(m)
                    break
    return out


def load_config(path: Path = CONFIG) -> dict:
    with open(path, "rb") as fh:
        return tomllib.load(fh)


def entry_for(rel: str, config: dict) -> dict:
    """The scripts/mutation.toml entry for source file ``rel`` (the first whose globs match)."""
    for entry in config["map"]:
        if any(fnmatch.fnmatch(rel, pat) for pat in entry["source"]):
            return entry
    raise SystemExit(f"scripts/mutation.toml maps no tests to {rel}")


def tests_for(rel: str, config: dict) -> list[str]:
    """The tests of both stages that scripts/mutation.toml maps to source file ``rel``."""
    entry = entry_for(rel, config)
    return list(entry["tests"]) + list(entry.get("confirm", []))


def check_map(config: dict, packages: list[str]) -> None:
    """Every source file of ``packages`` has an entry, and every entry its ``seconds``: refuse
    to start a run that would stop at a file the map forgot."""
    for package in packages:
        for rel in sources(package, config):
            if "seconds" not in entry_for(rel, config):
                raise SystemExit(f"scripts/mutation.toml: the entry for {rel} has no seconds")


def sources(package: str, config: dict) -> list[str]:
    skip = config.get("exclude", [])
    out = []
    for p in sorted((ROOT / package).rglob("*.py")):
        rel = p.relative_to(ROOT).as_posix()
        if not any(fnmatch.fnmatch(rel, pat) for pat in skip):
            out.append(rel)
    return out


def numba_family(tree: Path) -> set[str]:
    """The sources whose mutants numba's on-disk cache could hide: the files that compile
    functions (``njit``) and the project modules they import names from.  numba keys a cached
    function on its own file's stamp only, freezes the globals it reads and links in the jitted
    functions it calls (numba's "Notes on Caching": its known limitations), so a mutant of
    ``pontoon/path/twisted.py`` or of ``loadpath.TIE`` would run the cached, unmutated machine
    code of ``fast_kernel.run``.  Their mutants run with an empty ``NUMBA_CACHE_DIR`` (everything
    compiled afresh, about a minute of CPU)."""
    out = set()
    for p in sorted(q for package in ("pontoon", "symbolic") for q in (tree / package).rglob("*.py")):
        text = p.read_text(errors="replace")
        if "njit" not in text or "from numba import" not in text:
            continue
        out.add(p.relative_to(tree).as_posix())
        for node in ast.walk(ast.parse(text)):
            if isinstance(node, ast.ImportFrom) and node.module and \
                    node.module.split(".")[0] in ("pontoon", "symbolic"):
                out.add(node.module.replace(".", "/") + ".py")
    return out


class CoverageMap:
    """scripts/coverage_map.py's record: per source file its sha256 and, per executed line, the
    tests (node ids without parameters) that executed it; '' is code run outside a test."""

    def __init__(self, path: Path) -> None:
        record = json.loads(path.read_text())
        self.commit = record["commit"]
        self.contexts = record["contexts"]
        self.files = record["files"]
        self.selection = set(record["selection"])
        self.left_out = set(record.get("left_out", []))

    def complete_for(self, stages: list[list[str]]) -> bool:
        """Whether the map ran every test of these stages (each file or node id named, none of
        them left out): only then does 'no mapped test executes the line' hold for the stages."""
        names = [a for sel in stages for i, a in enumerate(sel)
                 if not a.startswith("-") and not (i and sel[i - 1] in ("-k", "--deselect"))]
        return all((a in self.selection or a.split("::")[0] in self.selection)
                   and a not in self.left_out for a in names)

    def tests_for(self, rel: str, src: bytes, m: "Mutant") -> set[str] | None:
        """The tests that execute the statement holding mutant ``m`` of ``rel`` (whose unmutated
        bytes are ``src``): None when the map does not describe these bytes (another commit's
        file), an empty set when no mapped test executes it.  A mutant in a ``def`` line (a
        default, an annotation) is executed by the function's callers: the tests of its body."""
        entry = self.files.get(rel)
        if entry is None:
            return set()                    # never imported by any mapped test
        if entry["sha256"] != hashlib.sha256(src).hexdigest():
            return None
        lines = entry["lines"]
        lo, hi = statement_lines(src, m.start)
        out: set[str] = set()
        for ln in range(lo, hi + 1):
            out.update(self.contexts[i] for i in lines.get(str(ln), []))
        return out - {""} if out - {""} else out


def statement_lines(src: bytes, offset: int) -> tuple[int, int]:
    """The lines a line tracer reports for the innermost statement holding byte ``offset``: its
    own lines (a compound statement's header only); for a ``def`` or ``class`` line, the body."""
    tree = ast.parse(src)
    off = _offsets(src)
    best: ast.stmt | None = None
    best_start = -1
    for node in ast.walk(tree):
        if isinstance(node, ast.stmt):
            first = min([node] + getattr(node, "decorator_list", []), key=lambda n: n.lineno)
            s = off[first.lineno - 1] + first.col_offset
            e = off[node.end_lineno - 1] + node.end_col_offset
            if s <= offset < e and s >= best_start:
                best, best_start = node, s
    if best is None:
        return 1, 0
    if offset < off[best.lineno - 1] + best.col_offset:
        return best.decorator_list[0].lineno, best.lineno    # in a decorator
    body = getattr(best, "body", None)
    if isinstance(best, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)) and body \
            and offset < off[body[0].lineno - 1]:
        return body[0].lineno, best.end_lineno
    if isinstance(body, list) and body:
        return best.lineno, body[0].lineno - 1
    return best.lineno, best.end_lineno


def within(stages: list[list[str]], covering: set[str]) -> list[str]:
    """The covering tests that the entry's ``stages`` name (a test under a file or node id of a
    stage), as one pytest selection with that stage's own options (``-k``, ``--deselect``)
    appended, so that pytest keeps exactly the tests the stage would run; [] if none."""
    out: list[str] = []
    for sel in stages:
        names = [a for i, a in enumerate(sel)
                 if not a.startswith("-") and not (i and sel[i - 1] in ("-k", "--deselect"))]
        options = [a for i, a in enumerate(sel) if a.startswith("-")
                   or (i and sel[i - 1] in ("-k", "--deselect"))]
        mine = sorted(t for t in covering
                      if any(t == n or t.startswith(n + "::") or t.split("::")[0] == n
                             for n in names))
        if mine and ("-k" in options) and ("-k" in out):
            continue                   # two stages' -k cannot share a run: keep the first's
        out += [t for t in mine if t not in out] + [o for o in options if mine]
    return out


def run_tests(tree: Path, tests: list[str], timeout: float,
              numba_cache: str | None = None) -> tuple[str, float, str]:
    """pytest ``tests`` in ``tree``: ('survived' | 'killed' | 'timeout' | 'error N', seconds,
    the first failing test's node id or '').  ``numba_cache``: a NUMBA_CACHE_DIR to use instead
    of the tree's own ``__pycache__``."""
    env = dict(os.environ, PYTHONPATH=str(tree), PYTHONDONTWRITEBYTECODE="1",
               HYPOTHESIS_PROFILE="mutation")
    env.pop("CI", None)
    env.pop("NUMBA_CACHE_DIR", None)
    if numba_cache:
        env["NUMBA_CACHE_DIR"] = numba_cache
    t0 = time.monotonic()
    failed = ""
    try:
        proc = subprocess.run([sys.executable, "-m", "pytest", "-x", "-q", "-rfE", "-p",
                               "no:cacheprovider", "-p", "no:randomly", *tests], cwd=tree, env=env,
                              capture_output=True, text=True, timeout=timeout)
        status = "survived" if proc.returncode == 0 else ("killed" if proc.returncode == 1
                                                         else f"error {proc.returncode}")
        for line in proc.stdout.splitlines():
            # a failing test, or one whose fixture raised (ERROR): the kill is re-checked on
            # the unmutated tree under its node id either way
            for word in ("FAILED ", "ERROR "):
                if line.startswith(word):
                    failed = line[len(word):].split(" - ")[0].strip()
                    break
            if failed:
                break
    except subprocess.TimeoutExpired:
        status = "timeout"
    return status, time.monotonic() - t0, failed


def run_mutant(tree: Path, target: Path, mutated: bytes, original: bytes, stamp: os.stat_result,
               stages: list[list[str]], first: int, timeout: float, cold: bool,
               tmp: str) -> tuple[str, float, str, int]:
    """Write the mutant, run ``stages`` (numbered from ``first``: 0 is the covering tests of a
    coverage map, where only a kill decides) until one does not pass, and restore the file with
    its stamp: (status, seconds, first failing test, the stage that decided)."""
    target.write_bytes(mutated)
    status, secs, failed, stage = "survived", 0.0, "", first
    try:
        with tempfile.TemporaryDirectory(prefix="numba-", dir=tmp) as cache:
            for stage, selection in enumerate(stages, first):
                status, s, failed = run_tests(tree, selection, timeout=timeout,
                                              numba_cache=cache if cold else None)
                secs += s
                if stage == 0 and status != "killed":
                    continue
                if status != "survived":
                    break
    finally:
        # the original bytes and stamp back: the tree's numba cache stays valid
        target.write_bytes(original)
        os.utime(target, ns=(stamp.st_atime_ns, stamp.st_mtime_ns))
    return status, secs, failed, stage


def collects(tree: Path, tests: list[str], timeout: float) -> bool:
    """Whether pytest collects ``tests`` in ``tree`` without an error (``--collect-only``)."""
    env = dict(os.environ, PYTHONPATH=str(tree), PYTHONDONTWRITEBYTECODE="1",
               HYPOTHESIS_PROFILE="mutation")
    env.pop("CI", None)
    proc = subprocess.run([sys.executable, "-m", "pytest", "--collect-only", "-q", "-p",
                           "no:cacheprovider", *tests], cwd=tree, env=env, capture_output=True,
                          text=True, timeout=timeout)
    return proc.returncode == 0


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--package", action="append", choices=["pontoon", "symbolic"], required=True)
    ap.add_argument("--sample", type=int, default=60, help="mutants per package (default 60)")
    ap.add_argument("--seed", type=int, default=15)
    ap.add_argument("--out", type=Path, default=Path("mutation-results.jsonl"),
                    help="JSON lines, one per mutant (appended; done mutants are skipped)")
    ap.add_argument("--files", action="append", default=None, metavar="GLOB",
                    help="draw only from sources matching this glob (repeatable; e.g. "
                         "'pontoon/path/*.py'): a hunting run over one area; a score is made "
                         "only of runs over the whole packages")
    ap.add_argument("--list", action="store_true", help="print the sample and stop")
    ap.add_argument("--timeout", type=float, default=None,
                    help="seconds per stage of a mutant's tests; a run over it kills the mutant "
                         "(default: 3 x the map entry's seconds + 60)")
    ap.add_argument("--coverage", type=Path, default=None,
                    help="a map from scripts/coverage_map.py: run a mutant's covering tests first "
                         "(a kill there counts; a mutant they do not kill runs its entry's whole "
                         "lists as without the map)")
    ap.add_argument("--replay", type=Path, default=None,
                    help="rerun the mutants of this record (matched by file, kind, change and "
                         "mutated line) instead of drawing a sample; --sample caps their number "
                         "per package")
    ap.add_argument("--quick", action="store_true",
                    help="with --coverage, a training run: only the covering tests (a mutant "
                         "they do not kill is recorded 'not killed by the covering tests', "
                         "without running its entry's lists; no score is made of such a run)")
    args = ap.parse_args(argv)
    if args.quick and not args.coverage:
        raise SystemExit("--quick needs --coverage")
    config = load_config()
    check_map(config, args.package)
    cmap = CoverageMap(args.coverage) if args.coverage else None
    samples: list[list[tuple[str, Mutant]]] = []
    for package in args.package:
        every = [m for rel in sources(package, config) for m in sites(ROOT / rel, rel)
                 if not args.files or any(fnmatch.fnmatch(rel, g) for g in args.files)]
        every.sort(key=lambda m: (m.path, m.start, m.kind, m.what))
        if args.replay:
            sample = replayed(args.replay, package, every)[:args.sample]
            print(f"{package}: {len(sample)} mutants of {args.replay} found in this tree")
        else:
            sample = random.Random(args.seed).sample(every, min(args.sample, len(every)))
            print(f"{package}: {len(every)} mutation sites, {len(sample)} sampled (seed {args.seed})")
        samples.append([(package, m) for m in sample])
    plan = [pm for group in itertools.zip_longest(*samples) for pm in group if pm is not None]
    if args.list:
        for package, m in plan:
            print(f"{package}  {m.path}:{m.line}  {m.kind}  {m.what}")
        return 0
    done = {}
    if args.out.exists():
        for line in args.out.read_text().splitlines():
            rec = json.loads(line)
            done[rec["key"]] = rec
    with tempfile.TemporaryDirectory(prefix="pontoon-mutants-") as tmp:
        tree = Path(tmp) / "tree"
        shutil.copytree(ROOT, tree, ignore=shutil.ignore_patterns(
            ".git", "__pycache__", ".hypothesis", ".benchmarks", "*.pyc", "mutation-results*"))
        # tests read the thesis from ../shared beside the clone: without it they skip, and
        # their mutants survive (symbolic/printed/pontoon.py:177 in the run of seed 1517)
        if (ROOT.parent / "shared").is_dir():
            (Path(tmp) / "shared").symlink_to(ROOT.parent / "shared")
        confirmed: dict[str, bool] = {}     # failing test -> passes unmutated

        def passes_unmutated(test: str) -> bool:
            if test not in confirmed:
                confirmed[test] = run_tests(tree, [test], timeout)[0] == "survived"
            return confirmed[test]
        family = numba_family(tree)
        with open(args.out, "a") as log:
            for i, (package, m) in enumerate(plan, 1):
                if m.key in done:
                    continue
                entry = entry_for(m.path, config)
                timeout = args.timeout or 3 * entry["seconds"] + 60
                stages = [list(entry["tests"])] + ([list(entry["confirm"])]
                                                   if entry.get("confirm") else [])
                tests = tuple(tests_for(m.path, config))
                target = tree / m.path
                original = target.read_bytes()
                stamp = target.stat()
                mutated = apply(original, m)
                failed, stage = "", 0
                cold = m.path in family
                covering, executed = None, None
                if cmap is not None:
                    covering = cmap.tests_for(m.path, original, m)
                    if covering is not None:
                        executed = bool(covering)
                        if not executed and cmap.complete_for(stages):
                            # no test of the entry executes the line: it cannot fail them
                            text = apply(original, m).split(b"\n")[m.line - 1].decode(
                                errors="replace").strip()
                            rec = dict(asdict(m), key=m.key, package=package, status="survived",
                                       seconds=0.0, tests=list(tests), stage=0, killed_by="",
                                       mutated_line=text, numba_cold=cold,
                                       coverage_map=cmap.commit, executed=False,
                                       covering_tests=0)
                            log.write(json.dumps(rec) + "\n")
                            log.flush()
                            done[m.key] = rec
                            print(f"[{i}/{len(plan)}] survived     0 s  {m.path}:{m.line} "
                                  f"{m.kind}: {m.what} (not executed)", flush=True)
                            continue
                        covering = within(stages, covering)
                        if covering:
                            stages = [covering] + ([] if args.quick else stages)
                        elif args.quick:
                            stages = []
                try:
                    compile(mutated, m.path, "exec")
                except SyntaxError:
                    status, secs = "invalid", 0.0
                else:
                    first = 0 if covering else 1
                    if not stages:          # --quick: no covering test but the import
                        status, secs, failed, stage = "survived", 0.0, "", 0
                    else:
                        status, secs, failed, stage = run_mutant(
                            tree, target, mutated, original, stamp, stages, first, timeout,
                            cold, tmp)
                    if args.quick and status != "killed":
                        status = "not killed by the covering tests"
                    elif stage == 0 and stages and not (failed and passes_unmutated(failed)):
                        # a covering test that fails unmutated decides nothing: the whole lists
                        status, s, failed, stage = run_mutant(
                            tree, target, mutated, original, stamp, stages[1:], 1, timeout,
                            cold, tmp)
                        secs += s
                if status == "killed" and failed:
                    # the kill counts only if the failing test passes without the mutant
                    if not passes_unmutated(failed):
                        status = "baseline-fails"
                elif status.startswith("error"):
                    # pytest could not run the selection (exit 2: collection interrupted, 4: no
                    # collectors): a kill only if the unmutated selection collects (the mutant
                    # broke an import), not if the map names a test that does not exist
                    selection = stages[stage - (0 if covering else 1)]
                    key = "collect: " + " ".join(selection)
                    if key not in confirmed:
                        confirmed[key] = collects(tree, selection, timeout)
                    if not confirmed[key]:
                        status = "baseline-fails"
                text = mutated.split(b"\n")[m.line - 1].decode(errors="replace").strip()
                rec = dict(asdict(m), key=m.key, package=package, status=status,
                           seconds=round(secs, 1), tests=list(tests), stage=stage,
                           killed_by=failed, mutated_line=text, numba_cold=cold)
                if cmap is not None:
                    # stage 0: the covering tests; 'executed' False: no mapped test runs the line
                    rec.update(coverage_map=cmap.commit, executed=executed,
                               covering_tests=len(covering) if covering is not None else None)
                log.write(json.dumps(rec) + "\n")
                log.flush()
                done[m.key] = rec
                print(f"[{i}/{len(plan)}] {status:8s} {secs:5.0f} s  {m.path}:{m.line} {m.kind}: "
                      f"{m.what}", flush=True)
    return summarize([done[m.key] for _, m in plan if m.key in done])


def summarize(records: list[dict]) -> int:
    """Print the score per package (invalid mutants excluded) and every survivor."""
    for package in sorted({r["package"] for r in records}):
        rs = [r for r in records if r["package"] == package
              and r["status"] not in ("invalid", "baseline-fails")]
        alive = ("survived", "not killed by the covering tests")
        killed = sum(r["status"] not in alive for r in rs)
        print(f"{package}: {killed} of {len(rs)} mutants killed "
              f"({100 * killed / max(len(rs), 1):.0f} % before removing equivalent ones)")
        for r in rs:
            if r["status"] in alive:
                note = " (not executed)" if r.get("executed") is False else ""
                print(f"  {r['status']}{note}  {r['path']}:{r['line']}  {r['kind']}: {r['what']}   | "
                      f"{r['mutated_line']}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
