"""Appendix H of the thesis: PONTOON's printed output for the full-scale example (golden data).

Appendix H (thesis text lines 4967-5191) is the report ``pont.out`` that the GW-BASIC program
PONTOON (appendix G, lines 4328-4966) wrote for section 4.1.10.2's example with the load on
pontoon unit 8: a symmetric half structure of 9 joints and 8 members, E = 21000000000, I = 3.2,
K = 12000, locking rotations +/-0.01, member length 12, P(8) = 12000.  It prints five load cycles;
each gives R, every joint's DEFL.Y, ROTN.Z and COND., and every member end's SHEAR.Y and MOMENT.Z:
5 x (1 + 9 x 3 + 16 x 2) = 300 printed fields.

The fields live in ``appendix_h.txt`` (printed text verbatim, with its thesis line) and the input
header in ``appendix_h_input.txt``.  This module loads them, parses a real ``pont.out`` into the
same field list (:func:`parse_report`) and counts which printed fields another report reproduces
(:func:`compare`).

What PONTOON writes (appendix G), per cycle S::

    97  PRINT #1, "CYCLE LOADS;"
    98  PRINT #1, "R("; S; ")="; R(S)                 -> 'R( 1 )= .1074984088234942'
    99  PRINT #1, " ": PRINT #1, "  DISPLACEMENTS OF ALL JOINTS:"
    100 PRINT #1, "  JNT  DEFL.Y    ROTN.Z    COND."
    101 PRINT #1, USING "#####"; I; : PRINT #1, USING "#####.#####"; Y(I); RT(I); :
        PRINT #1, "    "; J$(J(I) + 1)                -> '    1   -0.00002    0.00000    pin'
    102 PRINT #1, " ": PRINT #1, " FORCES AT END OF MEMBERS"
    103 PRINT #1, " MBR JNT  SHEAR.Y    MOMENT.Z"
    105 USING "#####"; I  then TL(I), ML(I) with "#####.#####"   (member number only)
    106 USING "#####"; I + 1 then TR(I), MR(I)                  (joint number only)
    107 PRINT #1, "*****"

so the real program prints 5 decimals everywhere, one integer per force line, and ``%`` before a
number too wide for its mask; the thesis prints 6 decimals for joints, 4 for forces, and
"MBR JNT" pairs on the first line of each member.  The masks of lines 101, 105 and 106 therefore
cannot have produced Appendix H's layout (see golden/README.md).
"""
from __future__ import annotations

import re
from dataclasses import dataclass, field
from decimal import ROUND_DOWN, ROUND_HALF_UP, Decimal, InvalidOperation
from importlib import resources

KINDS = ("R", "DEFL.Y", "ROTN.Z", "COND.", "SHEAR.Y", "MOMENT.Z")
NUMERIC_KINDS = frozenset(KINDS) - {"COND."}
N_CYCLES = 5
N_JOINTS = 9
N_FIELDS = N_CYCLES * (1 + N_JOINTS * 3 + (N_JOINTS - 1) * 2 * 2)  # 300
THESIS_LINES = (4967, 5191)  # first and last thesis text line of Appendix H


@dataclass(frozen=True)
class Field:
    """One printed field of a PONTOON report.

    ``cycle`` is the load cycle S (1-based); ``kind`` one of :data:`KINDS`; ``joint`` the joint
    number (None for R); ``member`` the member number (only for SHEAR.Y and MOMENT.Z); ``text`` the
    printed text verbatim; ``line`` the thesis text line for golden fields, None for parsed reports.
    """

    cycle: int
    kind: str
    joint: int | None
    member: int | None
    text: str
    line: int | None

    @property
    def key(self) -> tuple[int, str, int | None, int | None]:
        """(cycle, kind, joint, member): what the field is, independent of how it was printed."""
        return (self.cycle, self.kind, self.joint, self.member)

    @property
    def value(self) -> Decimal | None:
        """The exact decimal the printed text stands for (None for COND.).

        A leading ``%`` (GW-BASIC's PRINT USING overflow mark) and a BASIC ``D`` exponent are
        layout, not digits: ``'%-52117.72100'`` is -52117.721, ``'1.5D-03'`` is 0.0015.
        """
        if self.kind not in NUMERIC_KINDS:
            return None
        return _decimal(self.text)

    @property
    def places(self) -> int:
        """Number of digits printed after the decimal point (0 for an integer or COND.)."""
        if self.kind not in NUMERIC_KINDS:
            return 0
        exp = _decimal(self.text).as_tuple().exponent
        return max(0, -int(exp))


def _decimal(text: str) -> Decimal:
    """Exact decimal of a printed number; raises ValueError naming the text when it is not one."""
    t = text.strip().lstrip("%").replace("D", "E").replace("d", "E")
    try:
        d = Decimal(t)
    except InvalidOperation:
        raise ValueError(f"printed field {text!r} is not a number") from None
    if not d.is_finite():
        raise ValueError(f"printed field {text!r} is not a finite number")
    return d


def _read_table(name: str) -> list[list[str]]:
    """Rows of a tab-separated golden file, comment lines ('#') and blank lines skipped."""
    text = resources.files("golden").joinpath(name).read_text(encoding="utf-8")
    return [ln.split("\t") for ln in text.splitlines() if ln.strip() and not ln.startswith("#")]


def _opt_int(s: str) -> int | None:
    return None if s == "-" else int(s)


def load() -> list[Field]:
    """The 300 golden fields of Appendix H in printed order (from golden/appendix_h.txt)."""
    out = []
    for row in _read_table("appendix_h.txt"):
        if len(row) != 6:
            raise ValueError(f"golden/appendix_h.txt: row {row!r} does not have 6 columns")
        line, cycle, kind, joint, member, text = row
        if kind not in KINDS:
            raise ValueError(f"golden/appendix_h.txt: kind {kind!r} is not one of {KINDS}")
        out.append(Field(int(cycle), kind, _opt_int(joint), _opt_int(member), text, int(line)))
    return out


@dataclass(frozen=True)
class HeaderItem:
    """One printed input value of Appendix H's header: its key, text, thesis line and note."""

    key: str
    text: str
    line: int
    note: str


def header_items() -> list[HeaderItem]:
    """The printed input header of Appendix H (from golden/appendix_h_input.txt)."""
    return [HeaderItem(key, text, int(line), note)
            for line, key, text, note in _read_table("appendix_h_input.txt")]


def header() -> dict:
    """The input of Appendix H as values (Decimals for numbers; units kgf and m).

    Keys: ``structure`` (printed text), ``M0`` (1 = symmetric, PONTOON's S$(M0)), ``joints`` (N),
    ``members`` (N - 1), ``E`` (kgf/m^2), ``I`` (m^4, one value for all members), ``K``
    (foundation modulus, kgf/m per m, all members), ``positive_rotation`` (T1, rad),
    ``negative_rotation`` (T2, rad), ``length`` (L, m), ``member_loads`` ({member: kgf/m}, the
    printed P(J); PONTOON prints only the non-zero ones), ``joint_loads`` and ``joint_moments``
    (empty: the report prints no "JOINT LOADS:" / "JOINT MOMENTS:" header), ``flags``
    (M2, M3, M6, M7, M8, M9, M10 of PONT.DAT as inferred from which PRINT lines of appendix G
    appear), and ``lines`` ({key: thesis line}).
    """
    items = {h.key: h for h in header_items()}
    structures = {"SYMMETRIC STRUCTURE": 1, "ANTISYMMETRIC STRUCTURE": 2,
                  "BEAM ON ELASTIC FOUNDATION": 3}
    loads = {int(k[2:-1]): _decimal(h.text) for k, h in items.items() if k.startswith("P(")}
    return {
        "structure": items["structure"].text,
        "M0": structures[items["structure"].text],
        "joints": int(items["joints"].text),
        "members": int(items["members"].text),
        "E": _decimal(items["E"].text),
        "I": _decimal(items["I"].text),
        "K": _decimal(items["K"].text),
        "positive_rotation": _decimal(items["positive_rotation"].text),
        "negative_rotation": _decimal(items["negative_rotation"].text),
        "length": _decimal(items["length"].text),
        "member_loads": loads,
        "joint_loads": {},
        "joint_moments": {},
        # "CONSTANT I ... ALL" (M2=1), "CONSTANT K ... ALL" (M3=1), "MEMBERS LOADS:" (M6=1),
        # no "JOINT LOADS:" (M7<>1), no "JOINT MOMENTS:" (M8<>1), no "CONSTANT DISTRIBUTED"
        # (M9<>1), "P( 8 )=" from line 45 (M10=1).
        "flags": {"M2": 1, "M3": 1, "M6": 1, "M7": 0, "M8": 0, "M9": 0, "M10": 1},
        "lines": {k: h.line for k, h in items.items()},
    }


# --------------------------------------------------------------------------------------------
# Parsing a pont.out
# --------------------------------------------------------------------------------------------

_NUM = r"%?[-+]?(?:\d+\.\d*|\.\d+|\d+)(?:[EeDd][-+]?\d+)?"
_NUM_RE = re.compile(rf"^{_NUM}$")
_R_RE = re.compile(rf"^R\s*\(\s*(\d+)\s*\)\s*=\s*({_NUM})$")
_INT_FIELD = re.compile(r"^ +\d+$")  # PRINT USING "#####": exactly 5 characters, right-justified


def _split_run_together(token: str) -> list[str]:
    """Split a whitespace token into numbers, e.g. PRINT USING's '-737.1422011519.64180'.

    PRINT USING puts consecutive fields side by side with no separator when a number fills its
    mask, so one token may hold several numbers.  They come from the same mask, hence share the
    count of decimals, which is read off the last number (the digits after the last point).
    A token that cannot be split that way raises ValueError: digits are never guessed.
    """
    if _NUM_RE.match(token) and token.count(".") <= 1 and token.count("%") <= 1 \
            and not re.search(r"\d[-+%]", token):
        return [token]
    last = token.rsplit(".", 1)
    places = len(last[1]) if len(last) == 2 and last[1].isdigit() else None
    if places is None:
        raise ValueError(f"cannot split printed token {token!r} into numbers")
    pat = re.compile(rf"%?[-+]?\d*\.\d{{{places}}}")
    parts, pos = [], 0
    while pos < len(token):
        m = pat.match(token, pos)
        if not m:
            raise ValueError(f"cannot split printed token {token!r} into numbers")
        parts.append(m.group())
        pos = m.end()
    return parts


def _clean(line: str) -> str:
    """A report line without its markdown ('##' headers), surrounding whitespace and the DOS
    end-of-file mark Ctrl-Z that GW-BASIC (and pcbasic) writes after the last line."""
    return line.strip().strip("\x1a").lstrip("#").strip()


def _data_line(raw: str) -> tuple[list[int], list[str], str]:
    """Split a joint or force line into (leading integers, numbers, trailing text).

    The real program's line starts with a 5-character integer field; the thesis's print has one
    or two integers separated by blanks or tabs.  The numbers follow; anything after them (the
    joint condition) is returned as text.
    """
    s = raw.rstrip()
    ints: list[int] = []
    if _INT_FIELD.match(s[:5]):
        ints.append(int(s[:5]))
        s = s[5:]
    tokens = s.split()
    while tokens and tokens[0].isdigit() and len(ints) < 2:
        ints.append(int(tokens.pop(0)))
    nums: list[str] = []
    while tokens and re.match(r"^%?[-+]?[\d.]", tokens[0]):
        nums.extend(_split_run_together(tokens.pop(0)))
    return ints, nums, " ".join(tokens)


def parse_report(text: str) -> list[Field]:
    """Parse a PONTOON report (pont.out, or the thesis's Appendix H print) into printed fields.

    Tolerates layout: markdown '#' marks, blank lines, CR LF line ends and the final Ctrl-Z,
    tabs or blanks between fields, the real
    program's fixed-width fields (5-character integers, '%' overflow marks, numbers run together),
    one or two integers on a force line, 'R( 1 )=' or 'R (1)=' or 'R(1) ='.  Never tolerates
    digits: each field's text is kept exactly as printed, and a line inside a joint or force block
    that is not the expected joint/member end raises ValueError.  The input header before the
    first cycle is ignored (see :func:`header` for the golden one).  ``line`` is None.
    """
    fields: list[Field] = []
    cycle = 0
    section = None
    k = 0  # index of the force line within the cycle
    n_joints = 0
    for raw in text.splitlines():
        s = _clean(raw)
        if not s:
            continue
        m = _R_RE.match(s)
        if m:
            cycle = int(m.group(1))
            if fields and cycle != fields[-1].cycle + 1:
                raise ValueError(f"cycle R({cycle}) follows cycle {fields[-1].cycle}")
            fields.append(Field(cycle, "R", None, None, m.group(2), None))
            section = None
            continue
        if cycle == 0 or s.startswith("CYCLE LOADS"):
            continue
        if "DISPLACEMENTS OF ALL JOINTS" in s:
            section, n_joints = "joints", 0
            continue
        if "FORCES AT END OF MEMBERS" in s:
            section, k = "forces", 0
            continue
        if s.startswith(("JNT", "MBR")) or set(s) == {"*"}:
            if set(s) == {"*"}:
                section = None
            continue
        if section is None:
            raise ValueError(f"cycle {cycle}: unexpected line {raw!r}")
        ints, nums, rest = _data_line(s if raw.lstrip().startswith("#") else raw)
        if section == "joints":
            n_joints += 1
            if ints != [n_joints] or len(nums) != 2 or not rest:
                raise ValueError(f"cycle {cycle}: joint line {raw!r} is not joint {n_joints}"
                                 " with DEFL.Y, ROTN.Z and COND.")
            fields += [Field(cycle, "DEFL.Y", n_joints, None, nums[0], None),
                       Field(cycle, "ROTN.Z", n_joints, None, nums[1], None),
                       Field(cycle, "COND.", n_joints, None, rest, None)]
        else:
            mbr, end = k // 2 + 1, k % 2
            jnt = mbr + end
            k += 1
            # program layout: member number on the first line, joint number on the second;
            # thesis layout: 'MBR JNT' on the first line, 'JNT' on the second.
            ok = ints in ([mbr, jnt], [mbr] if end == 0 else [jnt])
            if not ok or len(nums) != 2 or rest:
                raise ValueError(f"cycle {cycle}: force line {raw!r} is not member {mbr}"
                                 f" end at joint {jnt} with SHEAR.Y and MOMENT.Z")
            fields += [Field(cycle, "SHEAR.Y", jnt, mbr, nums[0], None),
                       Field(cycle, "MOMENT.Z", jnt, mbr, nums[1], None)]
    return fields


# --------------------------------------------------------------------------------------------
# Comparing
# --------------------------------------------------------------------------------------------

def normalise_cond(text: str) -> str:
    """COND. text without blanks and case: 'fixed (-)' == 'Fixed(-)'."""
    return "".join(text.split()).lower()


def field_matches(expected: Field, actual: Field) -> bool:
    """True when ``actual`` determines every digit that ``expected`` prints (:func:`compare`).

    Same number of decimals: the same exact decimal.  More decimals in ``actual``: rounded half
    away from zero to the expected decimals it gives the expected decimal, and it is not a tie
    (its extra digits are not exactly 5, 50, ...: the unprinted value could round either way).
    Fewer decimals: never (an expected digit is not printed).
    """
    if expected.kind != actual.kind:
        return False
    if expected.kind not in NUMERIC_KINDS:
        return normalise_cond(expected.text) == normalise_cond(actual.text)
    a, e = actual.value, expected.value
    if actual.places < expected.places:
        return False
    if actual.places == expected.places:
        return a == e
    q = Decimal(1).scaleb(-expected.places)
    tie = abs(a - a.quantize(q, rounding=ROUND_DOWN)) == q / 2
    return a.quantize(q, rounding=ROUND_HALF_UP) == e and not tie


def _interval(f: Field) -> tuple[Decimal, Decimal]:
    half = Decimal(1).scaleb(-f.places) / 2
    return f.value - half, f.value + half


def field_consistent(expected: Field, actual: Field) -> bool:
    """True when both printed texts can be roundings of one real number (weaker than a match).

    Each printed number stands for the interval value +/- half a unit of its last printed digit;
    the two are consistent when the open intervals overlap (so '-0.000015' and '-0.000016',
    which only touch, are not).  COND. fields: same as a match.
    """
    if expected.kind != actual.kind:
        return False
    if expected.kind not in NUMERIC_KINDS:
        return field_matches(expected, actual)
    lo1, hi1 = _interval(expected)
    lo2, hi2 = _interval(actual)
    return lo1 < hi2 and lo2 < hi1


@dataclass
class Comparison:
    """Result of :func:`compare`: ``matched`` of ``total`` expected fields, and the mismatches.

    ``mismatches`` holds (expected, actual) pairs, actual None when the report lacks the field;
    ``consistent`` counts fields whose two texts could round the same real number (a superset of
    the matched ones); ``extra`` lists actual fields with no expected counterpart.
    """

    matched: int
    total: int
    mismatches: list[tuple[Field, Field | None]] = field(default_factory=list)
    consistent: int = 0
    extra: list[Field] = field(default_factory=list)

    def report(self) -> str:
        """A human-readable list of the mismatches, one per line."""
        out = [f"{self.matched}/{self.total} printed fields reproduced "
               f"({self.consistent} consistent to the printed precision)"]
        for e, a in self.mismatches:
            where = f"cycle {e.cycle} {e.kind}" + (f" joint {e.joint}" if e.joint else "") + (
                f" member {e.member}" if e.member is not None else "")
            cited = f" (thesis line {e.line})" if e.line else ""
            got = f"got {a.text!r}" if a is not None else "missing"
            out.append(f"  {where}: expected {e.text!r}{cited}, {got}")
        return "\n".join(out)


def compare(expected: list[Field], actual: list[Field]) -> Comparison:
    """Count the expected fields that ``actual`` reproduces to every printed digit.

    Fields are paired by (cycle, kind, joint, member).  A numeric field (R, DEFL.Y, ROTN.Z,
    SHEAR.Y, MOMENT.Z) matches when the actual text determines every digit of the expected one:
    with as many decimals, the two texts are the same exact decimal; with more decimals, the
    actual one rounded half away from zero to the expected decimals is the expected decimal and
    is not a tie; with fewer decimals, never.  So:

    - layout is ignored: '-0.000015' matches '-.000015', '%-52117.72100' matches '-52117.721';
    - digits are not: '-0.000015' does not match '-0.000016', nor '-0.00002' (a rounding of it
      to 5 decimals), and '0.000020' is not matched by '0.00002' (its 6th digit is not printed);
    - more digits are fine when they decide: '-1.0659' is matched by '-1.06590' and '-1.06593',
      not by '-1.06585' (the value behind it may print -1.0658 or -1.0659) nor '-1.06596';
    - the sign of zero is not a digit: '-0.0000' matches '0.0000' (both are the decimal 0).

    A COND. field matches when the texts are equal after removing blanks and case
    ('fixed (-)' == 'fixed(-)').  A field missing from ``actual`` is a mismatch with None.
    ``consistent`` also counts numeric fields whose rounding intervals overlap (see
    :func:`field_consistent`), which tells "right to the precision printed" from "wrong".
    """
    by_key: dict = {}
    for a in actual:
        if a.key in by_key:
            raise ValueError(f"actual report has field {a.key} twice")
        by_key[a.key] = a
    exp_keys = set()
    matched = consistent = 0
    mismatches: list[tuple[Field, Field | None]] = []
    for e in expected:
        exp_keys.add(e.key)
        a = by_key.get(e.key)
        if a is not None and field_matches(e, a):
            matched += 1
            consistent += 1
            continue
        if a is not None and field_consistent(e, a):
            consistent += 1
        mismatches.append((e, a))
    extra = [a for a in actual if a.key not in exp_keys]
    return Comparison(matched, len(expected), mismatches, consistent, extra)
