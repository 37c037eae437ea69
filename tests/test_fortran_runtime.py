"""legacy/fortran.py against the real gfortran (``-std=legacy -O0 -ffixed-form``).

The probes in tests/fortran_runtime/ are compiled once per session; each hypothesis example
hands one probe hundreds of values in one file, and the Python runtime must give the same bytes.
Golden values are what the compiled probes print, never what legacy/fortran.py computes.
"""
from __future__ import annotations

import os
import subprocess
import tempfile
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from legacy import fortran as ft
from legacy import oracle
from tests.conftest import require_tool

PROBES = Path(__file__).resolve().parent / "fortran_runtime"
r32 = np.float32
#: FORTRAN_RUNTIME_SOAK=k runs k times the examples, with fresh random seeds; by default the
#: examples are derandomized, so that CI sees the same cases every run.
SOAK = int(os.environ.get("FORTRAN_RUNTIME_SOAK", "0"))


def budget(n: int):
    """Hypothesis settings for a test that runs one gfortran process per example."""
    return settings(max_examples=n * max(SOAK, 1), derandomize=not SOAK)


@pytest.fixture(scope="session")
def probes(tmp_path_factory) -> dict[str, Path]:
    """The probe programs compiled with the flags of the originals (legacy/oracle.py)."""
    gfortran = require_tool("gfortran")
    outdir = tmp_path_factory.mktemp("fortran_runtime")
    exes = {}
    for src in sorted(PROBES.glob("*.f")):
        exe = outdir / src.stem
        subprocess.run([gfortran, *oracle.GFORTRAN_FLAGS, "-o", str(exe), str(src)],
                       check=True, capture_output=True)
        exes[src.stem] = exe
    return exes


def bits(x: np.float32) -> int:
    return int(np.array(x, dtype=np.float32).view(np.int32))


def from_bits(n: int) -> np.float32:
    return np.array(n, dtype=np.int32).view(np.float32)[()]


#: Values where a rule changes: F/E boundaries of list-directed output (0.1 and 1e9), the
#: neighbours of powers of ten, subnormals, signed zeros, infinities, NaN, 5-digit ties.
EDGES = [r32(v) for v in (0.0, -0.0, 1.0, -1.0, 0.5, 0.1, -0.1, 1e9, 999999936.0, 1e8, 99999992.0,
                          3.4028235e38, -3.4028235e38, 1.17549435e-38, 1e-45, -1e-45, 1e-40,
                          np.inf, -np.inf, np.nan, 1.03125, 100005.0, 123455.0, 999995.0,
                          9.99995e-7, 0.099999994, 0.9999999, 9.9999999, 1e-10, 1e10, 123456789.0)]
EDGES += [np.nextafter(r32(10.0) ** k, r32(0)) for k in range(-9, 10)]
EDGES += [r32(10.0) ** k for k in range(-9, 10)]

float32s = st.one_of(
    st.floats(width=32).map(r32),
    st.integers(-2**31, 2**31 - 1).map(from_bits),
    st.sampled_from(EDGES),
    st.integers(-10**6, 10**6).map(lambda n: r32(n) / r32(1000)),
)
int32s = st.one_of(st.integers(-2**31, 2**31 - 1), st.integers(-1000, 1000))


def values_file(xs: list, js: list) -> str:
    lines = [str(len(xs))] + [str(bits(x)) for x in xs] + [str(len(js))] + [str(j) for j in js]
    return "\n".join(lines) + "\n"


def expected_probe_out(xs: list, js: list) -> tuple[str, str]:
    """fort.1 and stdout of PROBE_OUT, statement by statement (tests/fortran_runtime/probe_out.f)."""
    out = []
    for i, x in enumerate(xs, 1):
        out.append(ft.list_directed(x))                                  # WRITE(1,*) X(I)
        out.append(ft.formatted("(X,E12.5)", [x]))                       # WRITE(1,6) X(I)
        out.append(ft.list_directed("V", x, i, "A", "B", -x))           # WRITE(1,*) 'V',...
        out.append(ft.formatted("(E10.3,'|',E15.7,'|',F12.4,'|',F8.2)", [x] * 4))  # WRITE(1,9)
    out.append(ft.list_directed(*xs))                                     # WRITE(1,*) (X(I),I=1,N)
    for k in range(0, min(len(xs), 12) + 1):
        out.append(ft.formatted("(5(X,E12.5))", xs[:k]))
        out.append(ft.formatted("(X,E12.5)", xs[:k]))
        out.append(ft.formatted("(2(X,E12.5))", xs[:k]))
        out.append(ft.formatted("(1(X,E12.5))", xs[:k]))
    for j in js:
        out.append(ft.list_directed(j))
        out.append(ft.formatted("(I12,1X,I5,' I=',I3.2)", [j, j, j]))
    out.append(ft.list_directed(*js))
    stdout = ft.list_directed(*xs) + ft.list_directed("DONE", len(js))
    return "".join(out), stdout


def check_probe_out(probes, xs: list, js: list) -> None:
    run = oracle.run_fortran(probes["probe_out"], {"VALUES": values_file(xs, js)}, "")
    assert run.returncode == 0, run.stderr
    fort1, stdout = expected_probe_out(xs, js)
    assert run.stdout == stdout
    got = run.text("fort.1").splitlines(keepends=True)
    want = fort1.splitlines(keepends=True)
    for n, (g, w) in enumerate(zip(got, want), 1):
        assert g == w, f"fort.1 record {n}"
    assert len(got) == len(want)


def test_edge_values_list_directed_and_formatted_match_gfortran(probes):
    check_probe_out(probes, EDGES, [0, 1, -1, 99, -99, 999, 12345, -12345, 2**31 - 1, -2**31])


@budget(60)
@given(xs=st.lists(float32s, min_size=1, max_size=400), js=st.lists(int32s, max_size=50))
def test_random_float32_output_is_byte_identical_to_gfortran(probes, xs, js):
    check_probe_out(probes, xs, js)


def test_hinge_matrix_record_is_one_unwrapped_line(probes):
    """WRITE(1,*)((A(I,J),J=1,N),I=1,N) with N=50 (HINGE, appendix A): 2500 values, one record."""
    xs = [r32(i) / r32(7) for i in range(2500)]
    check_probe_out(probes, xs, [])
    assert ft.list_directed(*xs).count("\n") == 1


# ------------------------------------------------------------------------------------------
# arithmetic

def expected_arith(xs: list, pairs: list) -> str:
    out = []
    with np.errstate(all="ignore"):
        for x in xs:
            ys = [ft.powi(x, 2), ft.powi(x, 3), ft.powi(x, 5), ft.powi(x, -2), ft.powi(x, -1),
                  ft.powi(x, 4), ft.powi(x, 7)]
            out.append(ft.list_directed(*[bits(y) for y in ys], ft.ifix(x),
                                        ft.ifix(ft.f32("1E6") * x)))
    for a, b in pairs:
        out.append(ft.list_directed(ft.idiv(a, b), ft.imod(a, b), ft.wrap32(ft.wrap32(a * a) * b)))
    return "".join(out)


def canon_nan(text: str) -> str:
    """NaN payloads from x86 arithmetic are not specified by IEEE; map every NaN pattern of a
    bit-pattern record to one token (a NaN result must still be a NaN)."""
    words = []
    for w in text.split():
        n = int(w)
        f = from_bits(n)
        words.append("NaN" if np.isnan(f) else w)
    return " ".join(words)


@budget(30)
@given(xs=st.lists(float32s, min_size=1, max_size=300),
       pairs=st.lists(st.tuples(st.integers(-10**6, 10**6), st.integers(-50, 50).filter(bool)),
                      max_size=50))
def test_powers_int_conversion_and_integer_division_match_gfortran(probes, xs, pairs):
    body = values_file(xs, []).rsplit("\n", 2)[0] + f"\n{len(pairs)}\n"
    body += "".join(f"{a} {b}\n" for a, b in pairs)
    run = oracle.run_fortran(probes["probe_arith"], {"VALUES": body}, "")
    assert run.returncode == 0, run.stderr
    got = run.text("fort.1").splitlines()
    want = expected_arith(xs, pairs).splitlines()
    assert len(got) == len(want)
    for n, (g, w) in enumerate(zip(got, want), 1):
        if n <= len(xs):
            # the seven powers are bit patterns (NaN payload free), the two INTs exact
            gw, ww = g.split(), w.split()
            assert canon_nan(" ".join(gw[:7])) == canon_nan(" ".join(ww[:7])), f"record {n}, x={xs[n-1]!r}"
            assert gw[7:] == ww[7:], f"record {n}, x={xs[n-1]!r}"
        else:
            assert g == w, f"record {n}"


def test_null_value_without_known_old_value_is_a_clear_error():
    u = ft.InputUnit.from_text("/\n,\n", 10, "T1PARAM")
    with pytest.raises(ft.UndefinedValue, match="null value or a slash"):
        u.read_real()
    assert u.read_integer(old=3) == 3


def test_real_constants_round_like_gfortran():
    # exact decimal -> float32, not via double; gfortran flushes a subnormal constant to 0
    assert ft.f32("0.1") == r32(0.1)
    assert bits(ft.f32("1.4E-45")) == 0 and bits(ft.f32("-1.4E-45")) == bits(r32(-0.0))
    assert bits(ft.f32("1E-39")) == 713624            # measured: subnormal constants round
    with pytest.raises(ValueError):
        ft.f32("3.40282357E38")                        # gfortran: "Real constant overflows its kind"
    # 2**-24 + 2**-48 + tiny: double rounding would give 1+2**-23 ... check one hard case
    hard = "1.000000059604644775390625000000000001"   # just above the midpoint 1 + 2**-24
    assert ft.f32(hard) == np.nextafter(r32(1), r32(2))
    assert ft.f32("1.000000059604644775390625") == r32(1)     # the midpoint itself: ties to even
    with pytest.raises(TypeError):
        ft.f32(0.1)


def _midpoint_text(c: np.float32, nudge: str) -> str:
    """The exact decimal of the midpoint between c > 0 and the next float32, nudged by appending
    digits ('' keeps the exact tie, '1' goes just above it)."""
    from decimal import Context
    from fractions import Fraction
    m = (Fraction(float(c)) + Fraction(float(np.nextafter(c, r32(np.inf))))) / 2
    ctx = Context(prec=400)
    text = format(ctx.divide(ctx.create_decimal(m.numerator), ctx.create_decimal(m.denominator)), "f")
    if "." not in text:
        text += "."
    return text + nudge


constant_texts = st.one_of(
    st.builds(lambda ip, fp, e: f"{ip}.{fp}E{e}", st.integers(0, 99999), st.integers(0, 10**12),
              st.integers(-52, 33)),
    st.builds(lambda ip: f"{ip}.", st.integers(0, 10**12)),
    st.builds(lambda fp: f".{fp}", st.integers(0, 10**15)),
    st.builds(lambda n, e: f"{n}E{e}", st.integers(1, 999), st.integers(-47, 35)),
    st.builds(_midpoint_text,
              st.integers(-20, 20).flatmap(lambda e: st.integers(0, 2**23 - 1).map(
                  lambda m: r32((1 + m / 2**23) * 2.0 ** e))),
              st.sampled_from(["", "1", "0000001"])),
    st.builds(_midpoint_text, st.integers(1, 2**10).map(from_bits), st.sampled_from(["", "1"])),
    st.sampled_from(["1.4E-45", "1.5E-45", "7.1E-46", "2.1019476E-45", "2.1019477E-45",
                     "1E-39", "1.1754943E-38", "3.40282356E38", "0.1", "0.6", "9.81", "0.0061765"]),
)


def _fixed_form(statement: str) -> str:
    """A statement in fixed form: columns 7-72, continuation lines marked in column 6."""
    chunks = [statement[i:i + 66] for i in range(0, len(statement), 66)]
    return "".join(("      " if k == 0 else "     &") + c + "\n" for k, c in enumerate(chunks))


@budget(5)
@given(texts=st.lists(constant_texts, min_size=1, max_size=200))
def test_real_constants_convert_like_gfortran(probes, texts):
    """REAL constants in a generated program, compiled by gfortran, against f32(text)."""
    n = len(texts)
    src = ("C     generated by tests/test_fortran_runtime.py: REAL constants\n"
           + _fixed_form(f"REAL X({n})") + _fixed_form(f"INTEGER IX({n}), I")
           + _fixed_form("EQUIVALENCE (X, IX)")
           + "".join(_fixed_form(f"X({i})={t}") for i, t in enumerate(texts, 1))
           + _fixed_form(f"WRITE(1,*) (IX(I),I=1,{n})") + _fixed_form("END"))
    with tempfile.TemporaryDirectory() as tmp:
        (Path(tmp) / "consts.f").write_text(src)
        done = subprocess.run([require_tool("gfortran"), *oracle.GFORTRAN_FLAGS, "-o", "consts",
                               "consts.f"], cwd=tmp, capture_output=True, text=True)
        assert done.returncode == 0, done.stderr
        run = oracle.run_fortran(Path(tmp) / "consts", {}, "")
    got = [int(w) for w in run.text("fort.1").split()]
    want = [bits(ft.f32(t)) for t in texts]
    assert got == want


def test_numpy_float32_scalar_arithmetic_stays_single():
    """numpy >= 2 (NEP 50): float32 op Python int / float stays float32; float64 does not."""
    x = ft.f32("0.6")
    assert isinstance(x * 2, np.float32) and isinstance(x / 12, np.float32)
    assert isinstance(x + 0.5, np.float32)
    assert not isinstance(x * np.float64(2), np.float32)
    with pytest.raises(TypeError):
        ft.list_directed(np.float64(1.0))


# ------------------------------------------------------------------------------------------
# input

midpoints = st.builds(_midpoint_text,
                      st.one_of(st.integers(1, 2**23).map(from_bits),
                                st.integers(0x3f000000, 0x3f800000).map(from_bits)),
                      st.sampled_from(["", "1", "00001"]))
real_texts = st.one_of(
    midpoints,
    st.floats(width=32, allow_nan=False, allow_infinity=False).map(lambda v: repr(v)),
    st.builds(lambda a, b, e, s: f"{s}{a}.{b}{e}", st.integers(0, 10**9), st.sampled_from(["", "5", "0001", "25"]),
              st.sampled_from(["", "e3", "E-2", "d0", "D+01", "e-40", "e-46", "q2", "+3", "-3"]),
              st.sampled_from(["", "+", "-"])),
    st.builds(lambda n: f"{n}.", st.integers(-10**6, 10**6)),
    st.sampled_from(["15.", "1e3", "1,", " 0.6 ", "1.5D0", "+.5", "-.5e1", "2*3.0", "3*", "/",
                     "7 8", ",", "  0.28,  9", "1e39", "-1e39", "inf", "-Infinity", "NaN",
                     "0.0061765", "9.81", "1000.", "1.17549435E-38", "3.4028235677973366e38"]),
)
int_texts = st.one_of(st.integers(-2**31, 2**31 - 1).map(str),
                      st.sampled_from(["9", " 9", "+9", "9,", "2*4", "/", ",", "3 4", "-0"]))


@budget(60)
@given(rows=st.lists(st.tuples(real_texts, int_texts, st.booleans()), min_size=1, max_size=200))
def test_list_directed_read_matches_gfortran(probes, rows):
    reals, ints = [], []
    for rt, it, blank_first in rows:
        if blank_first:       # a blank record before the value: list input skips it
            reals.append("   ")
        reals.append(rt)
        ints.append(it)
    files = {"REALS": "\n".join(reals) + "\n", "INTS": "\n".join(ints) + "\n"}
    with tempfile.TemporaryDirectory() as tmp:
        compare_probe_in(probes, Path(tmp), files, f"{len(rows)}\n")


def probe_in_port(p: ft.FortranProgram) -> None:
    """tests/fortran_runtime/probe_in.f, statement by statement."""
    (n,) = p.read("*", ft.INTEGER, line=9)           # READ(*,*) N
    p.open(10, "REALS", line=10)                      # OPEN(UNIT=10,FILE='REALS',STATUS='OLD')
    p.open(11, "INTS", line=11)                       # OPEN(UNIT=11,FILE='INTS',STATUS='OLD')
    for _ in range(n):                                # DO 10 I=1,N
        x = ft.f32("-7.")                             # X=-7.
        k = -7                                        # K=-7
        x = p.read_real(10, x, line=15)               # READ(10,*) X
        k = p.read_integer(11, k, line=16)            # READ(11,*) K
        p.write(1, bits(x), k)                        # WRITE(1,*) IX, K


READ_CASES = [  # (REALS, INTS, stdin): what gfortran takes, refuses, and how it says so
    (".\n", "1\n", "1\n"), ("+.\n", "1\n", "1\n"), (".e5\n", "1\n", "1\n"), ("2*.\n", "1\n", "1\n"),
    ("15.x\n", "1\n", "1\n"), ("1.e\n", "1\n", "1\n"), ("e5\n", "1\n", "1\n"), ("+\n", "1\n", "1\n"),
    ("1..2\n", "1\n", "1\n"), ("0x10\n", "1\n", "1\n"), ("'a'\n", "1\n", "1\n"), ("T\n", "1\n", "1\n"),
    ("1*2*3\n", "1\n", "1\n"), ("0*5\n", "1\n", "1\n"), ("infinit\n", "1\n", "1\n"), ("1d\n", "1\n", "1\n"),
    ("1;2\n", "3;4\n", "1\n"), (";\n", ";\n", "1\n"), ("3*;\n", "2*\n", "1\n"), ("1.5\t2\n", "\t7\n", "1\n"),
    ("7\r\n", "3\r\n", "1\r\n"), ("1.5 ,\n", "9,\n", "1\n"), ("nan(0x1)\n", "1\n", "1\n"),
    ("1\n", "1.5\n", "1\n"), ("1\n", "+\n", "1\n"), ("1\n", "99999999999\n", "1\n"),
    ("1\n2\n", "1\n", "2\n"), ("1\n", "1\n", "1.\n"), ("1\n", "1\n", ""), ("1", "1", "1"),
    ("\n\n  \n4.5", "\n 6", "\n\n 1"), ("1\n/\n", "1\n/\n", "2\n"),
    ("   \n,\n", "1\n", "1\n"), ("\n,5\n", "\n,5\n", "1\n"), ("\n;5\n", "\n;5\n", "1\n"),
    (" ,5\n", " ,5\n", "1\n"), ("\n\n,,5\n", "\n\n,,5\n", "1\n"), ("\n3*,5\n", "\n2*,5\n", "1\n"),
    ("\n,\n2\n", "1\n1\n", "2\n"), ("1\n\n,\n", "1\n1\n", "2\n"), ("1\n,\n", "1\n1\n", "2\n"),
]


@pytest.mark.parametrize("reals,ints,stdin", READ_CASES)
def test_list_directed_read_edge_cases_and_errors_match_gfortran(probes, tmp_path, reals, ints, stdin):
    compare_probe_in(probes, tmp_path, {"REALS": reals, "INTS": ints}, stdin)


def compare_probe_in(probes, tmp_path: Path, files: dict, stdin: str) -> None:
    """PROBE_IN compiled and ported: same return code, fort.1 and error text."""
    orig = oracle.run_fortran(probes["probe_in"], files, stdin)
    for name, text in files.items():
        (tmp_path / name).write_bytes(text.encode("latin-1"))
    port = ft.FortranProgram.run(probe_in_port, stdin, tmp_path, source="probe_in.f")
    assert port.returncode == orig.returncode
    assert {k: canon_nan(v.decode()) for k, v in port.files.items() if k == "fort.1"} == \
        {k: canon_nan(v.decode()) for k, v in orig.files.items() if k == "fort.1"}
    want = [ln for ln in orig.stderr.splitlines() if ln.startswith(("Fortran runtime error", "At line"))]
    got = [ln for ln in port.stderr.splitlines() if ln.startswith(("Fortran runtime error", "At line"))]
    assert got == [ln.replace(str(PROBES / "probe_in.f"), "probe_in.f") for ln in want]


# ------------------------------------------------------------------------------------------
# the HINGE dialogue: stdin, OPEN, READ, PRINT, WRITE(1,...) and the errors

def dialogue_port(p: ft.FortranProgram) -> None:
    """tests/fortran_runtime/dialogue.f, statement by statement."""
    p.print("INPUT FILE NAME")                     # PRINT*, 'INPUT FILE NAME'
    filnam = p.read_a("*", 8, line=8)              # READ(*,8) FILNAM / 8 FORMAT(A8)
    p.open(10, filnam, "OLD", line=10)             # OPEN(UNIT=10,FILE=FILNAM,STATUS='OLD')
    l = p.read_real(10, line=11)                   # READ(10,*) L
    b = p.read_real(10, line=12)                   # READ(10,*) B
    p.print("ENTER NO. OF PON. NP=")               # PRINT*, 'ENTER NO. OF PON. NP='
    np_ = p.read_integer("*", line=14)             # READ(*,*) NP
    n = ft.wrap32(2 * np_)                         # N=2*NP
    p.write(1, "*****EP,AA,BB*****")               # WRITE(1,*)'*****EP,AA,BB*****'
    p.write(1, l, b, l * b)                        # WRITE(1,*) L, B, L*B
    p.write(1, n)                                  # WRITE(1,*) N
    p.print("INPUT FILE NAME FOR F(I)")            # PRINT*, 'INPUT FILE NAME FOR F(I)'
    filnam = p.read_a("*", 8, line=20)             # READ(*,8) FILNAM
    p.open(11, filnam, "OLD", line=21)             # OPEN(UNIT=11,FILE=FILNAM,STATUS='OLD')
    f = [r32(0)] * 51
    for i in range(1, n + 1):                      # DO 70 I=1,N
        f[i] = p.read_real(11, f[i], line=23)      # 70 READ(11,*) F(I)
    p.close(10)
    p.close(11)
    p.write(1, "*****F(I)*****")
    p.write_fmt(1, "(X,E12.5)", f[1:n + 1])        # WRITE(1,6)(F(I),I=1,N)
    p.write_fmt(1, "(2(X,E12.5))", [v for i in range(1, n // 2 + 1) for v in (f[i], f[i])])
    p.write(1, "*****END*****")


PARAM = "0.6\n0.28\n0.2\n"
LOAD = "0.\n15.\n-3.5\n1e-3\n2*7.\n\n8.\n9.\n10.\n"
DIALOGUES = {
    "table1-like": ({"T1PARAM": PARAM, "T1LOAD": LOAD}, "T1PARAM\n3\nT1LOAD\n"),
    "name-cut-at-8": ({"T1PARAM": PARAM, "T1LOAD": LOAD}, "T1PARAMXYZ\n2\nT1LOAD\n"),
    "missing-first": ({"T1LOAD": LOAD}, "T1PARAM\n3\nT1LOAD\n"),
    "missing-second": ({"T1PARAM": PARAM}, "T1PARAM\n3\nT1LOAD\n"),
    "load-too-short": ({"T1PARAM": PARAM, "T1LOAD": LOAD}, "T1PARAM\n9\nT1LOAD\n"),
    "bad-np": ({"T1PARAM": PARAM, "T1LOAD": LOAD}, "T1PARAM\n3.\nT1LOAD\n"),
    "stdin-ends": ({"T1PARAM": PARAM, "T1LOAD": LOAD}, "T1PARAM\n"),
    "empty-name": ({"T1PARAM": PARAM, "T1LOAD": LOAD}, "\n3\nT1LOAD\n"),
    "leading-blank-name": ({"T1PARAM": PARAM, "T1LOAD": LOAD}, " T1PARAM\n3\nT1LOAD\n"),
    "tab-in-name": ({"T1PARAM": PARAM, "T1LOAD": LOAD}, "T1PARAM\t\n3\nT1LOAD\n"),
    "crlf-stdin": ({"T1PARAM": PARAM, "T1LOAD": LOAD}, "T1PARAM\r\n3\r\nT1LOAD\r\n"),
    "np-overflows": ({"T1PARAM": PARAM, "T1LOAD": LOAD}, "T1PARAM\n1073741824\nT1LOAD\n"),
    "np-then-more": ({"T1PARAM": "0.6 1\n\n0.28,\n", "T1LOAD": LOAD}, "T1PARAM\n 2 7\nT1LOAD   \n"),
}


@pytest.mark.parametrize("case", sorted(DIALOGUES))
def test_dialogue_port_matches_compiled_program(probes, tmp_path, case):
    inputs, stdin = DIALOGUES[case]
    orig = oracle.run_fortran(probes["dialogue"], inputs, stdin)
    for name, text in inputs.items():
        (tmp_path / name).write_text(text)
    port = ft.FortranProgram.run(dialogue_port, stdin, tmp_path, source="dialogue.f")
    assert port.stdout == orig.stdout
    assert port.returncode == orig.returncode
    assert port.files == orig.files
    if orig.returncode:
        # the first two lines of gfortran's report, without the source path and backtrace
        want = [ln for ln in orig.stderr.splitlines() if ln.startswith("Fortran runtime error")]
        got = [ln for ln in port.stderr.splitlines() if ln.startswith("Fortran runtime error")]
        assert got == want
        where = orig.stderr.splitlines()[0]
        assert port.stderr.splitlines()[0] == where.replace(str(PROBES / "dialogue.f"), "dialogue.f")


@pytest.mark.parametrize("case", ["table1-like", "missing-second"])
def test_main_uses_process_stdin_stdout_and_working_folder(probes, tmp_path, monkeypatch, capsys, case):
    """FortranProgram.main, as ``python -m legacy.<program>`` calls it: the same stdout, fort.1
    in the current folder and exit status as the compiled program."""
    import io
    import sys
    inputs, stdin = DIALOGUES[case]
    orig = oracle.run_fortran(probes["dialogue"], inputs, stdin)
    for name, text in inputs.items():
        (tmp_path / name).write_text(text)
    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr(sys, "stdin", io.StringIO(stdin))
    rc = ft.FortranProgram.main(dialogue_port, "dialogue.f")
    captured = capsys.readouterr()
    assert rc == orig.returncode
    assert captured.out == orig.stdout
    assert {p.name: p.read_bytes() for p in tmp_path.iterdir()} == orig.files
    if rc:
        assert "Fortran runtime error: Cannot open file 'T1LOAD': No such file or directory" in captured.err
