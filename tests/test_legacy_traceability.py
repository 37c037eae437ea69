"""Traceability of the line-by-line ports in ``legacy/`` to the transcribed originals.

Issue 3 ("each statement of a port says which original statement or label it translates"),
issue 4 ("each line says which BASIC line it translates") and ``/work/shared/STYLE.md``
("legacy/": quote the original statement, ``# QUIRK n:`` for a quirk) make claims that this
module checks by reading the files only (nothing is run), for each port:

(a) every statement of the original is referenced by at least one annotation of the port; a
    Fortran statement is every line of the ``.f`` file that is not blank, not a comment (``C``,
    ``*`` in column 1) and not a continuation line (column 6); a BASIC statement is every
    numbered line of the ``.BAS`` file (``16 '`` and ``53 REM`` included);
(b) every annotation points at a line that exists in the original; and where it quotes the
    statement too, the quote is the statement on the line or label it names;
(c) every ``QUIRK n`` of the port names an entry n of its ``legacy/quirks/<PROGRAM>.md``, and
    every entry there is marked by a ``# QUIRK n`` comment of the port, unless the entry says
    it is about the listing only (dead code, unused declarations, a restored line:
    ``LISTING_ONLY``, each with the entry's own words).

The annotation conventions differ per author; read off the ports, they are:

* quoted statements (HINGE, ELASTIC, RIGID, partly RIGID1): the comment repeats the Fortran
  statement, with its label if it has one (``# 25    CALL COND(A,F,...)``), perhaps followed by
  a remark (after two blanks, in parentheses, or in lower case). Statements are joined with
  `` / ``, ``; `` or nothing (``ELSE GO TO 67``), and ``...`` abbreviates
  (``# READ(10,*) L ... READ(10,*) RO`` for the ten READs, ``# DO 192 ... E(I,J)=A(I,J)`` for the
  DO 192 nest). RIGID1 also writes ``# DO 102 E1(I,J)=RIG(I,J)`` for a DO nest and its body. A
  quote found on several lines of the original (``RETURN``, the bodies of DO 40 and DO 41) is
  the first of them after the previous annotation, in the port's order. A labelled quote that
  paraphrases (``# 25 CALL COND(K,F,...) ... IF(II.LE.N-3) GO TO 25``) references the labelled
  statement only;
* Fortran line numbers (RIGID1, RIGID2): ``# L30``, ``# L18-27``. A range counts for each of
  its lines only in a comment inside a routine, where it annotates the statements under it; a
  module-level heading (``# the main program   L5-184``) names a routine, not its statements;
* BASIC line numbers (PONTINPUT1, PONTOON): a comment that starts with the number and then the
  line's text, or nothing, or a remark (``# 57 F(1) = AF(1): ...``, ``# line 2: ...``,
  ``# 5-8 PRINT ...``, ``# 36, 37 PRINT ...``), or a number followed by the start of that
  line's text anywhere in a comment (``64 GOTO 16: never reached``).

Docstrings are not annotations, with one exception: a routine named with its lines, in a
docstring or heading (``SUBROUTINE COND (HINGE.f 78-123)``, ``# SUBROUTINE MAXS(...)
L264-287``, ``Lines 234-247: pinned-pinned element``), references what the ``def`` itself
translates: the routine's frame (its SUBROUTINE statement, the specification statements after
it, its final RETURN and END), or in BASIC the REM lines that head the subroutine. A DO statement
referenced references its terminal CONTINUE. Every other statement needs its own annotation.

A ``QUIRK n`` in a file means the list of the file's own program (``legacy/hinge.py``: HINGE's),
unless it names another (``QUIRK 12 of HINGE.md``, ``QUIRK 1 (PONTINP1)``); it marks entry n of
a port that shares the entry (ELASTIC's and RIGID's 3-10 are HINGE's, RIGID2's 2-17 RIGID1's).

A port that does not (yet) meet a claim is listed in ``KNOWN_GAPS``, and its case is skipped with
that reason instead of failing: the port's author fixes the port, then deletes the entry.
``python tests/test_legacy_traceability.py`` prints every gap of every port.
"""
from __future__ import annotations

import ast
import io
import re
import tokenize
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
SOURCES = ROOT / "legacy" / "sources"
QUIRKS = ROOT / "legacy" / "quirks"


# --------------------------------------------------------------------------------------------
# the ports and their conventions

@dataclass(frozen=True)
class Port:
    """One original and the Python that translates it.

    ``files``: (path, functions) pairs; ``functions`` None means the whole file, else only the
    comments inside those functions count (ELASTIC and RIGID import HINGE's COND, GAUSS, DEF,
    WR1, WR2 from ``legacy/hinge.py``; RIGID2 runs ``legacy/rigid1.py``).
    ``conventions``: which kinds of annotation the port's authors use (see the module docstring).
    """

    program: str
    source: str
    files: tuple[tuple[str, frozenset[str] | None], ...]
    conventions: frozenset[str]
    quirks: str

    @property
    def basic(self) -> bool:
        return self.source.endswith(".BAS")


def _port(program, source, files, conventions, quirks=None) -> Port:
    return Port(program, source,
                tuple((p, None if f is None else frozenset(f)) for p, f in files),
                frozenset(conventions), quirks or f"{program}.md")


#: What ELASTIC and RIGID import from legacy/hinge.py (and so translate with HINGE's comments):
#: COND, GAUSS, DEF; RIGID also WR1, WR2 and the FORMATs 6, 7 (the constants FMT6, FMT7 under
#: their comment), ELASTIC FORMAT 7.
SHARED_WITH_HINGE = ("cond", "gauss", "def_")
PORTS = {p.program: p for p in (
    _port("HINGE", "HINGE.f", [("legacy/hinge.py", None)], {"quote"}),
    _port("ELASTIC", "ELASTIC.f",
          [("legacy/elastic.py", None), ("legacy/hinge.py", SHARED_WITH_HINGE + ("FMT7",))],
          {"quote"}),
    _port("RIGID", "RIGID.f",
          [("legacy/rigid.py", None),
           ("legacy/hinge.py", SHARED_WITH_HINGE + ("wr1", "wr2", "FMT6", "FMT7"))],
          {"quote"}),
    _port("RIGID1", "RIGID1.f", [("legacy/rigid1.py", None)], {"quote", "lnum"}),
    _port("RIGID2", "RIGID2.f", [("legacy/rigid2.py", None), ("legacy/rigid1.py", None)],
          {"quote", "lnum"}),
    _port("PONTINP1", "PONTINP1.BAS", [("legacy/pontinput1.py", None)], {"basic"}),
    _port("PONTOON", "PONTOON.BAS", [("legacy/pontoon.py", None)], {"basic"}),
)}
FORTRAN_SOURCES = ("HINGE.f", "ELASTIC.f", "RIGID.f", "RIGID1.f", "RIGID2.f")


# --------------------------------------------------------------------------------------------
# the originals

@dataclass(frozen=True)
class Statement:
    """One statement of an original: ``line`` is its (first) line in the file, ``label`` the
    Fortran label or BASIC line number ('' if none), ``text`` the statement (continuations
    joined), ``lines`` all file lines it occupies."""

    line: int
    label: str
    text: str
    lines: tuple[int, ...]


@dataclass(frozen=True)
class Original:
    name: str
    statements: tuple[Statement, ...]
    nonblank: frozenset[int]      # every line that holds something (comments included)
    comments: frozenset[int]

    def by_line(self) -> dict[int, Statement]:
        return {s.line: s for s in self.statements}


@lru_cache(maxsize=None)
def original(name: str) -> Original:
    """Parse ``legacy/sources/<name>``: fixed-form Fortran or numbered BASIC lines."""
    raw = (SOURCES / name).read_bytes().decode("latin-1").splitlines()
    statements: list[Statement] = []
    nonblank, comments = set(), set()
    if name.endswith(".BAS"):
        for i, text in enumerate(raw, 1):
            if not text.strip():
                continue
            nonblank.add(i)
            m = re.match(r"(\d+) ?(.*)$", text)
            assert m, f"{name}:{i}: a BASIC line without a line number: {text!r}"
            statements.append(Statement(int(m.group(1)), m.group(1), m.group(2), (i,)))
        return Original(name, tuple(statements), frozenset(nonblank), frozenset())
    for i, text in enumerate(raw, 1):
        if not text.strip():
            continue
        nonblank.add(i)
        if text[0] in "Cc*!":
            comments.add(i)
        elif len(text) > 5 and text[5] not in " 0" and not text[:5].strip():
            assert statements, f"{name}:{i}: a continuation line before any statement"
            last = statements[-1]
            statements[-1] = Statement(last.line, last.label, last.text + text[6:],
                                       last.lines + (i,))
        else:
            statements.append(Statement(i, text[:5].strip(), text[6:].strip(), (i,)))
    return Original(name, tuple(statements), frozenset(nonblank), frozenset(comments))


def norm(text: str) -> str:
    """A statement as compared: upper case, no blanks (Fortran ignores them; so does a quote)."""
    return re.sub(r"\s+", "", text).upper()


# --------------------------------------------------------------------------------------------
# the ports' comments

@dataclass(frozen=True)
class Comment:
    path: str
    line: int           # line in the Python file
    text: str           # without the leading '#' (or '#:')
    module_level: bool  # outside every def and class


@dataclass(frozen=True)
class Docstring:
    path: str
    line: int
    text: str


def _function_spans(tree: ast.Module, src: list[str]) -> list[tuple[str, int, int, bool]]:
    """(name, first, last, is_def) of each def and class, and of each module-level constant with
    the comment lines just above it (``FMT6 = "(X,E12.5)"`` under ``#: 6 FORMAT(X,E12.5) ...``);
    a comment is inside a span when first < its line <= last."""
    spans = [(n.name, n.lineno, n.end_lineno, True) for n in _definitions(tree)]
    for n in tree.body:
        if isinstance(n, ast.Assign) and len(n.targets) == 1 and isinstance(n.targets[0], ast.Name):
            first = n.lineno
            # the comment above a block of constants is the block's: '#: 6 FORMAT... and 7 FORMAT'
            while first > 1 and (src[first - 2].lstrip().startswith("#")
                                 or re.match(r"[A-Z_][A-Z0-9_]* = ", src[first - 2])):
                first -= 1
            spans.append((n.targets[0].id, first - 1, n.end_lineno, False))
    return spans


def _definitions(node: ast.AST):
    """Every def and class, nested ones included (statements only: faster than ast.walk)."""
    for child in getattr(node, "body", []) + getattr(node, "orelse", []) + [
            h for h in getattr(node, "handlers", [])] + getattr(node, "finalbody", []):
        if isinstance(child, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)):
            yield child
        if isinstance(child, ast.stmt) or isinstance(child, ast.excepthandler):
            yield from _definitions(child)


@lru_cache(maxsize=None)
def _python(path: str) -> tuple[tuple[Comment, ...], tuple[Docstring, ...], tuple]:
    src = (ROOT / path).read_text(encoding="utf-8")
    tree = ast.parse(src)
    spans = _function_spans(tree, src.splitlines())
    defs = [(a, b) for _, a, b, is_def in spans if is_def]
    comments = []
    for tok in tokenize.generate_tokens(io.StringIO(src).readline):
        if tok.type == tokenize.COMMENT:
            line = tok.start[0]
            text = re.sub(r"^#:?", "", tok.string)
            inside = any(a < line <= b for a, b in defs)
            comments.append(Comment(path, line, text, not inside))
    docstrings = []
    for node in [tree, *_definitions(tree)]:
        doc = ast.get_docstring(node, clean=False)
        if doc is not None:
            docstrings.append(Docstring(path, node.body[0].lineno, doc))
    return tuple(comments), tuple(docstrings), tuple(spans)


def port_comments(port: Port) -> list[Comment]:
    """The comments that count for ``port``, in the order of its files."""
    out: list[Comment] = []
    for path, functions in port.files:
        comments, _, spans = _python(path)
        if functions is None:
            out.extend(comments)
            continue
        wanted = [(a, b) for name, a, b, _ in spans if name in functions]
        missing = set(functions) - {name for name, *_ in spans}
        assert not missing, f"{path} has no function {sorted(missing)} (Port.files of {port.program})"
        out.extend(c for c in comments if any(a < c.line <= b for a, b in wanted))
    return out


def port_docstrings(port: Port) -> list[Docstring]:
    return [d for path, functions in port.files if functions is None for d in _python(path)[1]]


# --------------------------------------------------------------------------------------------
# finding the references

@dataclass
class Trace:
    """What the annotations of one port reference.

    ``covered``: original line -> the Python lines that reference it; ``bad``: annotations that
    name no line of the original (claim b); ``disagree``: annotations that name a line but quote
    another statement than the one on it.
    """

    covered: dict[int, list[str]] = field(default_factory=dict)
    bad: list[str] = field(default_factory=list)
    disagree: list[str] = field(default_factory=list)

    def add(self, line: int, where: str) -> None:
        self.covered.setdefault(line, []).append(where)


_SPECIFICATION = re.compile(r"(DIMENSION|INTEGER|REAL|CHARACTER|LOGICAL|DOUBLEPRECISION|COMMON|"
                            r"DATA|EXTERNAL|IMPLICIT|PARAMETER|SAVE|EQUIVALENCE|DOUBLE\s*PRECISION)\b")


def fortran_units(orig: Original) -> list[tuple[int, int]]:
    """(first, last) statement indices of each program unit (the main program, each SUBROUTINE)."""
    units, first = [], 0
    for k, s in enumerate(orig.statements):
        if norm(s.text) == "END":
            units.append((first, k))
            first = k + 1
    return units


def fortran_frame(orig: Original, unit: tuple[int, int]) -> list[int]:
    """The lines a routine's ``def`` and its end translate: the SUBROUTINE statement, the
    specification statements after it (DIMENSION, INTEGER, REAL, CHARACTER...), the RETURN just
    before END, and END."""
    first, last = unit
    st = orig.statements
    k = first
    out = []
    if norm(st[k].text).startswith(("SUBROUTINE", "FUNCTION", "PROGRAM")):
        out.append(st[k].line)
        k += 1
    while k < last and _SPECIFICATION.match(st[k].text.strip().upper()):
        out.append(st[k].line)
        k += 1
    if last - 1 >= k and norm(st[last - 1].text) == "RETURN":
        out.append(st[last - 1].line)
    out.append(st[last].line)
    return out


class _Resolver:
    """Quoted Fortran statements -> statements of the original (see the module docstring)."""

    def __init__(self, orig: Original):
        self.stmts = orig.statements
        self.bare = [norm(s.text) for s in self.stmts]
        self.full = [norm(s.label + s.text) for s in self.stmts]
        self.cursor = 0     # index after the last statement resolved
        self.by_head: dict[str, set[int]] = {}
        for k in range(len(self.stmts)):
            for text in (self.bare[k], self.full[k]):
                self.by_head.setdefault(text[:3], set()).add(k)

    def _pick(self, hits: list[tuple[int, int]]) -> tuple[int, int]:
        n = len(self.stmts)
        k = min((a for a, _ in hits), key=lambda a: (a - self.cursor) % n)
        e = min(b for a, b in hits if a == k)
        self.cursor = e + 1
        return k, e

    def match(self, quote: str, label: str) -> list[tuple[int, int]]:
        """Runs k..e of statements that ``quote`` quotes: their texts one after the other
        (labels of the later ones optional), ``...`` standing for anything; a quote of 12 or more
        characters may also be the start of one long statement."""
        parts = [norm(p) for p in re.split(r"\.{3}|\.\.(?=\s|$)", quote)]
        head = parts[0]
        if not head:
            return []
        rx = re.compile(".*".join(re.escape(p) for p in parts), re.S)
        hits = []
        near = self.by_head.get(head[:3], set()) if len(head) >= 3 else range(len(self.stmts))
        for k in sorted(near):
            if label and self.stmts[k].label != label:
                continue
            firsts = [self.bare[k]] if label else [self.bare[k], self.full[k]]
            firsts = [f for f in firsts if f.startswith(head) or head.startswith(f)]
            if not firsts:
                continue
            if len(parts) == 1 and len(head) >= 12 and any(f.startswith(head) for f in firsts):
                hits.append((k, k))
                continue
            found = False
            for e in range(k, min(k + 40, len(self.stmts))):
                for f in firsts:
                    for rest in (self.bare, self.full):
                        subject = f + "".join(rest[j] for j in range(k + 1, e + 1))
                        if rx.fullmatch(subject):
                            found = True
                if found:
                    hits.append((k, e))
                    break
                if len(parts) == 1 and len(firsts[0]) + sum(
                        len(self.bare[j]) for j in range(k + 1, e + 1)) > len(head):
                    break
        return hits

    def resolve(self, fragment: str, within: range | None = None) -> tuple[list[int], str]:
        """Original lines quoted by one fragment of a comment (empty if none), and its label."""
        frag = fragment.strip()
        label = ""
        m = re.match(r"(\d{1,5})\s+(?=\S)", frag)
        if m:
            label, frag = m.group(1), frag[m.end():]
        # the quote, then perhaps a remark: after two blanks, or '(...)' or lower-case words
        cuts = {frag}
        cuts.update(frag[:m.start()] for m in re.finditer(r"\s{2,}|\s+(?=[(a-z])", frag))
        for quote in sorted((c.strip() for c in cuts if c.strip()), key=len, reverse=True):
            hits = self.match(quote, label)
            if within is not None:
                hits = [(a, b) for a, b in hits if self.stmts[a].line in within]
            if hits:
                k, e = self._pick(hits)
                return [self.stmts[j].line for j in range(k, e + 1)], label
        return [], label

    def do_shorthand(self, fragment: str) -> list[int]:
        """``DO 102 E1(I,J)=RIG(I,J)``, ``DO 50: RIG(I,J)=A(I,J)``, ``DO 140 I=1,N/2: DIS(I)=...``
        (RIGID1): the DO statements with label n, their terminal CONTINUE, and the statement of
        the loop quoted after them."""
        m = re.match(r"\s*DO\s*(\d+)\b:?\s*(?:[A-Z]\w*\s*=\s*[^\s:]+\s*:?)?\s*(.*)$", fragment)
        if not m:
            return []
        n = m.group(1)
        starts = [k for k, b in enumerate(self.bare) if re.match(rf"DO{n}(?!\d)", b)
                  and not (k and re.match(rf"DO{n}(?!\d)", self.bare[k - 1]))]
        if not starts:
            return []
        k, _ = self._pick([(a, a) for a in starts])
        e = k
        while e + 1 < len(self.stmts) and re.match(rf"DO{n}(?!\d)", self.bare[e + 1]):
            e += 1
        t = next((j for j in range(e + 1, len(self.stmts)) if self.stmts[j].label == n), None)
        if t is None:
            return []
        lines = [self.stmts[j].line for j in range(k, e + 1)]
        if self.bare[t] == "CONTINUE":
            lines.append(self.stmts[t].line)
        self.cursor = e + 1
        body = m.group(2).strip()
        if body:
            got, _ = self.resolve(body, range(self.stmts[k].line, self.stmts[t].line + 1))
            lines += got
        return lines


def _looks_like_statement(text: str) -> bool:
    return bool(re.match(r"(CALL|DO|IF|GO ?TO|READ|WRITE|PRINT|FORMAT|CONTINUE|RETURN|END|OPEN|"
                         r"CLOSE)\b|[A-Z][A-Z0-9]*(\([^)]*\))?\s*=", text))


_FRAGMENT_SPLIT = re.compile(r"\s+/\s+|;\s+")
_LNUM = re.compile(r"(?<!\S)L(\d+)(?:\s*-\s*L?(\d+))?(?![\w(])")
_SOURCE_REF = re.compile(r"\b([A-Z][A-Z0-9]*\.(?:f|BAS))\b[\s,:(]*(?:lines?\s+|L)?(\d+)"
                         r"(?:\s*-\s*L?(\d+))?((?:\s*(?:,|and)\s*L?\d+(?:\s*-\s*L?\d+)?)*)")
_BASIC_LINES = re.compile(r"(?<!text\s)\b[Ll]ines?\s+(\d+)(?:\s*-\s*(\d+))?")


def source_ranges(text: str) -> list[tuple[str, int, int, str]]:
    """(file, a, b, as written) for each 'HINGE.f 78-123', 'RIGID.f lines 81-165 and 191-220'."""
    out = []
    for m in _SOURCE_REF.finditer(text):
        out.append((m.group(1), int(m.group(2)), int(m.group(3) or m.group(2)), m.group(0)))
        for a, b in re.findall(r"L?(\d+)(?:\s*-\s*L?(\d+))?", m.group(4) or ""):
            out.append((m.group(1), int(a), int(b or a), m.group(0)))
    return out


def _texts(port: Port, comments: list[Comment] | None = None) -> list[tuple[str, str, bool]]:
    """(where, text, is_docstring) of every docstring and comment of the port."""
    out = [(f"{d.path}:{d.line}", d.text, True) for d in port_docstrings(port)]
    out += [(f"{c.path}:{c.line}", c.text, False)
            for c in (port_comments(port) if comments is None else comments)]
    return out


def _frames(port: Port, comments: list[Comment], trace: Trace) -> None:
    """A docstring or heading that names a routine with its lines ('SUBROUTINE COND (HINGE.f
    78-123)', '# SUBROUTINE MAXS(...)  L264-287', 'Lines 234-247: ...') references what the def
    itself translates: the routine's frame (Fortran) or its heading REM lines (BASIC)."""
    orig = original(port.source)
    ranges = []
    for where, text, is_doc in _texts(port, comments):
        ranges += [(a, b, where) for name, a, b, _ in source_ranges(text) if name == port.source]
        if "lnum" in port.conventions and not is_doc:
            ranges += [(int(m.group(1)), int(m.group(2)), where)
                       for m in _LNUM.finditer(text) if m.group(2)]
        if port.basic and is_doc:
            ranges += [(int(m.group(1)), int(m.group(2) or m.group(1)), where)
                       for m in _BASIC_LINES.finditer(text)]
    if port.basic:
        lines = orig.by_line()
        for a, _, where in ranges:
            n = a
            while n in lines and re.match(r"(REM\b|')", lines[n].text.strip()):
                trace.add(n, where)
                n += 1
        return
    st = orig.statements
    for unit in fortran_units(orig):
        lo, hi = st[unit[0]].line, st[unit[1]].line
        for a, b, where in ranges:
            if a <= lo and hi <= b:
                for ln in fortran_frame(orig, unit):
                    trace.add(ln, where)


def trace_fortran(port: Port, comments: list[Comment]) -> Trace:
    orig = original(port.source)
    res = _Resolver(orig)
    trace = Trace()
    for c in comments:
        where = f"{c.path}:{c.line}"
        text = c.text
        lnums = list(_LNUM.finditer(text)) if "lnum" in port.conventions else []
        for m in lnums:
            a = int(m.group(1))
            b = int(m.group(2) or a)
            if not (a <= b and a in orig.nonblank and b in orig.nonblank
                    and a not in orig.comments and b not in orig.comments):
                trace.bad.append(f"{where}: {m.group(0)} is no statement line of {port.source}")
                continue
            if a == b or not c.module_level:
                for s in orig.statements:
                    if a <= s.line <= b:
                        trace.add(s.line, where)
        within, body = None, text
        if lnums and lnums[0].start() == len(text) - len(text.lstrip()):
            m = lnums[0]
            within = range(int(m.group(1)), int(m.group(2) or m.group(1)) + 1)
            body = text[m.end():].lstrip(" :")
        for frag in _FRAGMENT_SPLIT.split(body):
            got, label = res.resolve(frag, within)
            if not got and within is not None:
                saved = res.cursor
                if res.resolve(frag)[0]:
                    trace.disagree.append(f"{where}: {lnums[0].group(0)} quotes a statement "
                                          f"outside that range: {frag.strip()!r}")
                res.cursor = saved
            if not got:
                got = res.do_shorthand(frag)
            rest = frag.strip()[len(label):].strip()
            if not got and label and _looks_like_statement(rest):
                with_label = [k for k, s in enumerate(orig.statements) if s.label == label]
                if not with_label:
                    trace.bad.append(f"{where}: label {label} does not exist in {port.source}")
                else:
                    k, _ = res._pick([(a, a) for a in with_label])
                    got = [orig.statements[k].line]
                    if res.bare[k][:4] != norm(rest)[:4]:
                        trace.disagree.append(f"{where}: label {label} is "
                                              f"{orig.statements[k].text!r}, quoted as {rest!r}")
            for ln in got:
                trace.add(ln, where)
        # a label named inside a remark: '... and 7 FORMAT(2(X,E12.5)) of WR2'
        for m in re.finditer(r"(?<![\w,.*+-])(\d{1,5})\s+(?=[A-Z])", text):
            rest = norm(text[m.end():])
            for s in orig.statements:
                if s.label == m.group(1) and rest.startswith(norm(s.text)):
                    trace.add(s.line, where)
    _frames(port, comments, trace)
    # a DO loop referenced references its terminal CONTINUE
    st = orig.statements
    for k, s in enumerate(st):
        m = re.match(r"DO(\d+)(?!\d)", norm(s.text))
        if m and s.line in trace.covered:
            t = next((j for j in range(k + 1, len(st)) if st[j].label == m.group(1)), None)
            if t is not None and norm(st[t].text) == "CONTINUE":
                trace.add(st[t].line, trace.covered[s.line][0])
    return trace


_BASIC_LEAD = re.compile(r"^\s*(line\s+)?(\()?(\d+)((?:\s*(?:-|,)\s*\d+)*)(?=[\s:)]|$)")


def trace_basic(port: Port, comments: list[Comment]) -> Trace:
    orig = original(port.source)
    lines = orig.by_line()
    trace = Trace()
    for c in comments:
        where = f"{c.path}:{c.line}"
        m = _BASIC_LEAD.match(c.text)
        after = c.text[m.end():] if m else ""
        if m and (m.group(1) or not after.strip() or re.match(r"[\s:]*[A-Z'\"]", after)):
            nums = [int(m.group(3))]
            for op, v in re.findall(r"\s*(-|,)\s*(\d+)", m.group(4)):
                nums.extend(range(nums[-1] + 1, int(v) + 1) if op == "-" else [int(v)])
            for n in nums:
                if n in lines:
                    trace.add(n, where)
                else:
                    trace.bad.append(f"{where}: BASIC line {n} does not exist in {port.source}")
            quoted = after.lstrip(" :")
            if (len(nums) == 1 and nums[0] in lines and re.match(r"[A-Z'\"]", quoted)
                    and not _basic_text_agrees(quoted, lines[nums[0]].text)):
                trace.disagree.append(f"{where}: line {nums[0]} is quoted as {quoted.strip()!r}; "
                                      f"legacy/sources/{port.source} has "
                                      f"{lines[nums[0]].text.strip()!r}")
        # '(63 LOCATE ...   64 GOTO 16: never reached)': a number and the start of its line
        for m2 in re.finditer(r"(?<![\w.(,$#+*/-])(\d+)\s+(?=\S)", c.text):
            n = int(m2.group(1))
            if n in lines and lines[n].text.strip():
                head = norm(lines[n].text)[:12]
                if norm(c.text[m2.end():]).startswith(head):
                    trace.add(n, where)
    _frames(port, comments, trace)
    return trace


def _basic_text_agrees(quoted: str, line_text: str) -> bool:
    """The comment's text after the line number is that line's text, or its start; ``..`` and
    ``...`` abbreviate, and a remark in parentheses may follow."""
    q = norm(re.split(r"\s+\(", quoted)[0])
    q = re.split(r"\.{2,}", q)[0]
    t = norm(line_text)
    return not q or t.startswith(q) or q.startswith(t)


def trace(port: Port, comments: list[Comment] | None = None) -> Trace:
    """What the port's annotations (or ``comments`` in their place) reference."""
    if comments is None:
        return _trace_of(port.program)
    return trace_basic(port, comments) if port.basic else trace_fortran(port, comments)


@lru_cache(maxsize=None)
def _trace_of(program: str) -> Trace:
    port = PORTS[program]
    return trace(port, port_comments(port))


def untranslated(port: Port, comments: list[Comment] | None = None) -> list[Statement]:
    """Statements of the original that no annotation of the port references."""
    covered = trace(port, comments).covered
    return [s for s in original(port.source).statements if s.line not in covered]


def bad_source_refs(port: Port) -> list[str]:
    """References 'HINGE.f 78-123' / 'Lines 234-247' in docstrings and comments that name lines
    outside the file."""
    out = []
    for where, text, is_doc in _texts(port):
        refs = source_ranges(text)
        if port.basic and is_doc:
            refs += [(port.source, int(m.group(1)), int(m.group(2) or m.group(1)), m.group(0))
                     for m in _BASIC_LINES.finditer(text)]
        for name, a, b, written in refs:
            if not (SOURCES / name).exists():
                continue
            orig = original(name)
            have = set(orig.by_line()) if name.endswith(".BAS") else orig.nonblank
            if not (a <= b and a in have and b in have):
                out.append(f"{where}: {written!r} names lines that {name} does not have")
    return out


# --------------------------------------------------------------------------------------------
# quirks

@dataclass(frozen=True)
class QuirkEntry:
    number: int
    text: str
    origin: str     # the list it is written in: RIGID2's 2-17 are RIGID1's entries


@lru_cache(maxsize=None)
def quirk_entries(md: str) -> tuple[QuirkEntry, ...]:
    """The numbered entries of ``legacy/quirks/<md>``: the rows ``| n | ... |`` of the table
    headed ``| # |`` (``| 2-17 | every quirk of RIGID1 ...`` stands for RIGID1's entries 2-17),
    or else the list items ``n. ...`` of the file (with their indented continuation)."""
    entries: list[QuirkEntry] = []
    lines = (QUIRKS / md).read_text(encoding="utf-8").splitlines()
    in_table = False
    for line in lines:
        if re.match(r"\|\s*#\s*\|", line):
            in_table = True
            continue
        if not line.startswith("|"):
            in_table = False
            continue
        m = re.match(r"\|\s*(\d+)(?:\s*-\s*(\d+))?\s*\|(.*)$", line)
        if in_table and m:
            other = re.search(r"every quirk of ([A-Z][A-Z0-9]+)", m.group(3))
            for n in range(int(m.group(1)), int(m.group(2) or m.group(1)) + 1):
                if other:
                    entries += [e for e in quirk_entries(f"{other.group(1)}.md") if e.number == n]
                else:
                    entries.append(QuirkEntry(n, m.group(3), md))
    if entries:
        return tuple(entries)
    i = 0
    while i < len(lines):
        m = re.match(r"(\d+)\.\s+(.*)$", lines[i])
        i += 1
        if m:
            text = [m.group(2)]
            while i < len(lines) and lines[i].startswith("   ") and lines[i].strip():
                text.append(lines[i].strip())
                i += 1
            entries.append(QuirkEntry(int(m.group(1)), " ".join(text), md))
    return tuple(entries)


#: Quirk entries that are about the listing only, so that no statement of the port can carry
#: their marker; each with the words of the entry that say so (checked to be there).
LISTING_ONLY = {
    ("HINGE.md", 13): "declared and never used",
    ("HINGE.md", 14): "restored in the transcription",
    ("ELASTIC.md", 15): "declare some 50 names that ELASTIC never uses",
    ("RIGID.md", 12): "SUBROUTINE MAX is never called",
    ("RIGID.md", 13): "Unused names",
    ("RIGID1.md", 17): "Dead code.",
}

_QUIRK_REF = re.compile(
    r"(?:\b([A-Z][A-Z0-9]+)'s\s+)?QUIRKS?\s+(\d+)(?:\s*\(([A-Z][A-Z0-9]+)\))?"
    r"(?:\s+of\s+(?:legacy/quirks/)?([A-Z][A-Z0-9]+)\.md)?")


def owner(path: str) -> str:
    """The program whose quirk list a file's ``QUIRK n`` means: ``legacy/hinge.py`` -> HINGE."""
    return next(p.program for p in PORTS.values() if p.files[0][0] == path)


@lru_cache(maxsize=None)
def shared_numbers(program: str) -> tuple[str, range] | None:
    """'Entries 3-10 are the shared ones of `HINGE.md` (same numbers ...)' (ELASTIC.md, RIGID.md)."""
    text = re.sub(r"\s+", " ", (QUIRKS / PORTS[program].quirks).read_text(encoding="utf-8"))
    m = re.search(r"Entries (\d+)-(\d+) (?:are|describe) the shared ones of `([A-Z0-9]+)\.md`", text)
    return (m.group(3), range(int(m.group(1)), int(m.group(2)) + 1)) if m else None


def quirk_mentions(port: Port, comments: list[Comment] | None = None,
                   docstrings: bool = False) -> list[tuple[str, str, int]]:
    """(where, program, n) for each ``QUIRK n`` in the port's comments (and docstrings). The
    program is the one the file belongs to (HINGE for ``legacy/hinge.py``, whichever port
    imports it), unless the text names another: ``HINGE's QUIRK 11``, ``QUIRK 12 of HINGE.md``,
    ``QUIRK 1 (PONTINP1)``."""
    texts = [(c.path, c.line, c.text) for c in (port_comments(port) if comments is None else comments)]
    if docstrings:
        texts += [(d.path, d.line, d.text) for d in port_docstrings(port)]
    out = []
    for path, line, text in texts:
        for m in _QUIRK_REF.finditer(text):
            named = m.group(1) or m.group(3) or m.group(4)
            prog = named if named in PORTS else owner(path)
            out.append((f"{path}:{line}", prog, int(m.group(2))))
    return out


def bad_quirk_mentions(port: Port, comments: list[Comment] | None = None) -> list[str]:
    """``QUIRK n`` (comments and docstrings) for which the list it means has no entry n."""
    out = []
    for where, prog, n in quirk_mentions(port, comments, docstrings=comments is None):
        if n not in {e.number for e in quirk_entries(PORTS[prog].quirks)}:
            out.append(f"{where}: QUIRK {n} is not an entry of legacy/quirks/{PORTS[prog].quirks}")
    return out


def unmarked_quirks(port: Port, comments: list[Comment] | None = None) -> list[QuirkEntry]:
    """Entries of the port's quirk list that no ``QUIRK n`` comment marks: a mark counts for
    entry n if it means this program's list, or the list entry n comes from (RIGID2's 2-17 are
    RIGID1's), or HINGE's when n is one of the numbers ELASTIC and RIGID share with HINGE."""
    marked = set()
    shared = shared_numbers(port.program)
    entries = quirk_entries(port.quirks)
    for _, prog, n in quirk_mentions(port, comments):
        origin = next((e.origin for e in entries if e.number == n), None)
        if (prog == port.program or origin == PORTS[prog].quirks
                or (shared and prog == shared[0] and n in shared[1])):
            marked.add(n)
    return [e for e in entries
            if e.number not in marked and (e.origin, e.number) not in LISTING_ONLY]


# --------------------------------------------------------------------------------------------
# the claims

#: (claim, program) -> what the port lacks (``python tests/test_legacy_traceability.py`` lists
#: every item); the case is skipped with this reason until the port is fixed and the entry
#: deleted. Empty since 32c45f2 (13.12.2026): the gaps this guard found when it was written
#: (RIGID1/RIGID2 WR1, WR2, block-IF ELSE/END IF, the second hinge loop; RIGID's END IF in MAX;
#: PONTOON lines 3 and 6 quoted as printed, not as transcribed; quirk entries named only in
#: docstrings or nowhere) were closed by the ports' authors.
KNOWN_GAPS: dict[tuple[str, str], str] = {}

CLAIMS = ("statements", "annotations", "quotes", "quirk markers", "quirk entries")


def _cases(claim: str) -> list:
    out = []
    for program in PORTS:
        reason = KNOWN_GAPS.get((claim, program))
        marks = [pytest.mark.skip(reason=f"{program} port: {reason}")] if reason else []
        out.append(pytest.param(program, marks=marks, id=program))
    return out


def _fmt_statements(stmts: list[Statement]) -> str:
    return "\n".join(f"  line {s.line}: {(s.label + ' ').lstrip()}{s.text[:90]}" for s in stmts)


@pytest.mark.parametrize("program", _cases("statements"))
def test_every_statement_of_the_original_is_translated_in_the_port(program: str):
    port = PORTS[program]
    missing = untranslated(port)
    assert not missing, (
        f"{len(missing)} statements of legacy/sources/{port.source} are referenced by no "
        f"annotation of {', '.join(sorted({p for p, _ in port.files}))}:\n"
        f"{_fmt_statements(missing)}")


@pytest.mark.parametrize("program", _cases("annotations"))
def test_every_annotation_of_the_port_points_at_a_line_of_the_original(program: str):
    port = PORTS[program]
    bad = trace(port).bad + bad_source_refs(port)
    assert not bad, "annotations that name no line of the original:\n" + "\n".join(bad)


@pytest.mark.parametrize("program", _cases("quotes"))
def test_every_quoted_statement_is_the_one_on_the_line_it_names(program: str):
    port = PORTS[program]
    disagree = trace(port).disagree
    assert not disagree, (f"annotations whose quote is not the statement of the line or label "
                          f"they name in legacy/sources/{port.source}:\n" + "\n".join(disagree))


@pytest.mark.parametrize("program", _cases("quirk markers"))
def test_every_quirk_marker_of_the_port_names_an_entry_of_its_quirk_list(program: str):
    bad = bad_quirk_mentions(PORTS[program])
    assert not bad, "\n".join(bad)


@pytest.mark.parametrize("program", _cases("quirk entries"))
def test_every_quirk_entry_is_marked_in_the_port(program: str):
    port = PORTS[program]
    missing = unmarked_quirks(port)
    assert not missing, (
        f"entries of legacy/quirks/{port.quirks} that no '# QUIRK n' comment of the port marks "
        f"(and that do not say they are the listing's only):\n"
        + "\n".join(f"  {e.number}: {e.text.strip()[:100]}" for e in missing))


def test_known_gaps_name_real_claims_and_programs():
    assert all(c in CLAIMS and p in PORTS for c, p in KNOWN_GAPS), sorted(KNOWN_GAPS)


def test_listing_only_quirks_say_so_in_their_entry():
    for (md, n), words in LISTING_ONLY.items():
        texts = [e.text for e in quirk_entries(md) if e.number == n and e.origin == md]
        assert texts and words in texts[0], (md, n, words)


# --------------------------------------------------------------------------------------------
# the guard itself: it sees what is there, and it fails where it should

def test_the_guard_parses_every_original_and_quirk_list():
    """Statement counts of the originals as counted independently with awk (non-blank lines
    without C, c, *, ! in column 1 and without a continuation mark in column 6; BASIC: the
    numbered lines), and the quirk lists numbered 1..n without a hole."""
    counts = {name: len(original(name).statements) for name in
              FORTRAN_SOURCES + ("PONTINP1.BAS", "PONTOON.BAS")}
    assert counts == {"HINGE.f": 177, "ELASTIC.f": 196, "RIGID.f": 207, "RIGID1.f": 309,
                      "RIGID2.f": 309, "PONTINP1.BAS": 108, "PONTOON.BAS": 488}
    for port in PORTS.values():
        numbers = [e.number for e in quirk_entries(port.quirks)]
        assert numbers == list(range(1, len(numbers) + 1)) and len(numbers) >= 7, (
            port.quirks, numbers)
    assert shared_numbers("ELASTIC") == ("HINGE", range(3, 11))
    assert shared_numbers("RIGID") == ("HINGE", range(3, 11))
    assert fortran_frame(original("HINGE.f"), fortran_units(original("HINGE.f"))[1]) == [
        78, 79, 122, 123]


def _without(port: Port, needle: str) -> list[Comment]:
    comments = port_comments(port)
    kept = [c for c in comments if needle not in c.text]
    assert len(kept) < len(comments), needle
    return kept


@pytest.mark.parametrize("program, needle, line", [
    ("HINGE", "EP=2*2*(D1-D2)/H", 26),              # a quoted statement
    ("HINGE", "A(I+1,S)=BETA*A(I,S)+A(I+1,S)", 90),  # a quote that is on two lines of COND
    ("RIGID1", "L30 EP=2*(D1-D2)/H", 30),            # a line number
    ("RIGID1", "L188-196", 192),                     # a range inside a routine
    ("PONTOON", "57 F(1) = AF(1)", 57),              # a BASIC line number
    ("PONTINP1", "5-8 PRINT TAB(8)", 7),             # a BASIC range
])
def test_the_guard_reports_a_statement_whose_annotation_is_removed(program, needle, line):
    port = PORTS[program]
    assert line not in {s.line for s in untranslated(port)}
    assert line in {s.line for s in untranslated(port, _without(port, needle))}


def test_a_module_level_heading_range_does_not_translate_each_statement():
    """'# SUBROUTINE WR1(...)  L315-324' names WR1; its WRITE statements need their own."""
    port = PORTS["RIGID1"]
    heading = Comment("legacy/rigid1.py", 0, " the main program   L5-184", True)
    inside = Comment("legacy/rigid1.py", 0, " L5-184", False)
    assert 30 not in trace(port, [heading]).covered
    assert 30 in trace(port, [inside]).covered
    assert 184 in trace(port, [heading]).covered     # the END of the routine it names


@pytest.mark.parametrize("program, text", [
    ("RIGID1", " L999"),                    # beyond the file
    ("RIGID1", " L47"),                     # a comment line of RIGID1.f
    ("HINGE", " 77    CALL COND(A,F)"),     # a label HINGE.f does not have
    ("PONTOON", " 999 GOTO 5"),             # a BASIC line PONTOON.BAS does not have
    ("PONTINP1", " 110-112 PRINT"),
])
def test_the_guard_reports_an_annotation_to_a_line_that_does_not_exist(program, text):
    port = PORTS[program]
    path = port.files[0][0]
    assert trace(port, [Comment(path, 1, text, False)]).bad


@pytest.mark.parametrize("program, text", [
    ("RIGID1", " L30 A(I,J)=0"),                   # L30 is EP=2*(D1-D2)/H
    ("PONTOON", " 57 PRINT #1, N"),                # line 57 is F(1) = AF(1): ...
])
def test_the_guard_reports_a_quote_of_another_line(program, text):
    port = PORTS[program]
    assert trace(port, [Comment(port.files[0][0], 1, text, False)]).disagree


def test_the_guard_reports_unknown_and_unmarked_quirks():
    port = PORTS["HINGE"]
    unknown = Comment("legacy/hinge.py", 1, " QUIRK 99: no such entry", False)
    assert bad_quirk_mentions(port, [unknown])
    assert not bad_quirk_mentions(port, [Comment("legacy/hinge.py", 1, " QUIRK 7: dead", False)])
    assert 7 in {e.number for e in unmarked_quirks(port, _without(port, "QUIRK 7"))}
    # a RIGID1 mark counts for RIGID2's entries 2-17 (RIGID1's), not for its own entry 1
    rigid2 = PORTS["RIGID2"]
    one = Comment("legacy/rigid1.py", 1, " QUIRK 1: never locks", False)
    assert 1 in {e.number for e in unmarked_quirks(rigid2, [one])}
    assert 3 not in {e.number for e in unmarked_quirks(
        rigid2, [Comment("legacy/rigid1.py", 1, " QUIRK 3: III=9", False)])}


def report() -> str:
    out = []
    for program, port in PORTS.items():
        t = trace(port)
        missing = [s for s in original(port.source).statements if s.line not in t.covered]
        out.append(f"== {program} ({port.source}): {len(original(port.source).statements)} "
                   f"statements, {len(missing)} unreferenced")
        out.append(_fmt_statements(missing))
        for b in t.bad + bad_source_refs(port):
            out.append(f"  (b) {b}")
        for b in t.disagree:
            out.append(f"  (b, quote) {b}")
        for b in bad_quirk_mentions(port):
            out.append(f"  (c) {b}")
        for e in unmarked_quirks(port):
            out.append(f"  (c) unmarked quirk {e.number}: {e.text[:110]}")
    return "\n".join(out)


if __name__ == "__main__":
    print(report())
