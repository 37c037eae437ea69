"""The ports legacy.hinge, legacy.elastic, legacy.rigid against the compiled originals
HINGE.f, ELASTIC.f, RIGID.f (thesis appendices A-C): the same stdout, the same fort.1 byte for
byte, the same gfortran run-time errors, on the Table 1 case and on generated inputs.

The expected output always comes from running the transcribed original under gfortran
(fixture ``run_fortran``), never from the port.
"""
from __future__ import annotations

import re
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from legacy import elastic, fortran, hinge, oracle, rigid

ROOT = Path(__file__).resolve().parents[1]
CASE = ROOT / "legacy" / "cases" / "table1"
PORTS = {"HINGE": hinge, "ELASTIC": elastic, "RIGID": rigid}
#: the largest NP each original takes without leaving its arrays (legacy/quirks/*.md, QUIRK 3, 11)
NPMAX = {"HINGE": 25, "ELASTIC": 25, "RIGID": 24}


def dialogue(prog: str, param: str, np_: object, load: str, ke: str = "100") -> str:
    """The stdin of one run: parameter file name, NP, load file name (and KE for ELASTIC)."""
    text = f"{param}\n{np_}\n{load}\n"
    return text + (f"{ke}\n" if prog == "ELASTIC" else "")


def run_port(prog: str, inputs: dict[str, str], stdin: str, tmp: Path) -> fortran.ProgramResult:
    tmp.mkdir(parents=True, exist_ok=True)
    for name, text in inputs.items():
        (tmp / name).write_text(text, encoding="latin-1")
    return PORTS[prog].run_in(tmp, stdin)


def error_line(stderr: str) -> str:
    """The 'Fortran runtime error: ...' line of a gfortran (or port) error report."""
    found = re.search(r"^Fortran runtime error: .*$", stderr, re.M)
    return found.group(0) if found else ""


def assert_same(prog: str, inputs: dict[str, str], stdin: str, run_fortran, tmp: Path) -> oracle.OracleRun:
    """Run original and port on the same inputs; everything they show must be identical."""
    orig = run_fortran(prog, inputs, stdin)
    port = run_port(prog, inputs, stdin, tmp)
    assert port.stdout == orig.stdout
    assert port.returncode == orig.returncode, (orig.stderr, port.stderr)
    assert error_line(port.stderr) == error_line(orig.stderr)
    assert port.files.get("fort.1") == orig.files.get("fort.1")
    return orig


# ---------------------------------------------------------------------------------------------
# the three sources share their subroutines: the ports share them too

def _routine(prog: str, name: str) -> list[str]:
    lines = (ROOT / "legacy" / "sources" / f"{prog}.f").read_text().splitlines()
    start = next(i for i, l in enumerate(lines) if re.match(rf"\s+SUBROUTINE\s*{name}\b", l))
    end = next(i for i in range(start, len(lines)) if lines[i].strip() == "END")
    # fixed form: any continuation mark (& or !) in column 6 means the same, and blanks outside
    # character constants do not count (none of these routines has a blank inside a constant)
    return [l[:5].strip() + ("&" if l[5:6] not in ("", " ") else "") + l[6:].replace(" ", "")
            for l in lines[start:end + 1]]


@pytest.mark.parametrize("name", ["COND", "GAUSS", "DEF"])
def test_shared_subroutines_are_the_same_text(name):
    """legacy.elastic and legacy.rigid import COND, GAUSS, DEF from legacy.hinge: their sources
    must hold the same statements."""
    assert _routine("ELASTIC", name) == _routine("HINGE", name) == _routine("RIGID", name)


@pytest.mark.parametrize("name", ["WR1", "WR2"])
def test_rigid_writes_with_hinges_subroutines(name):
    assert _routine("RIGID", name) == _routine("HINGE", name)


# ---------------------------------------------------------------------------------------------
# Table 1

def table1() -> dict[str, str]:
    return {name: (CASE / name).read_text() for name in ("T1PARAM", "T1LOAD")}


@pytest.mark.parametrize("prog", ["HINGE", "ELASTIC", "RIGID"])
def test_port_table1_byte_identical_to_original(prog, run_fortran, tmp_path):
    orig = assert_same(prog, table1(), dialogue(prog, "T1PARAM", 9, "T1LOAD"), run_fortran, tmp_path)
    assert orig.returncode == 0 and orig.text("fort.1").endswith(" *****END*****\n")


@pytest.mark.parametrize("prog", ["HINGE", "ELASTIC", "RIGID"])
def test_run_returns_fort1_text(prog, run_fortran):
    """The terminal-free entry point ``run(param_text, load_text, np_, ...)``."""
    orig = run_fortran(prog, table1(), dialogue(prog, "T1PARAM", 9, "T1LOAD"))
    text = PORTS[prog].run(table1()["T1PARAM"], table1()["T1LOAD"], 9)
    assert text == orig.text("fort.1")


def test_python_m_legacy_hinge_runs_like_the_original(run_fortran, tmp_path):
    import subprocess
    import sys
    for name, text in table1().items():
        (tmp_path / name).write_text(text)
    stdin = dialogue("HINGE", "T1PARAM", 9, "T1LOAD")
    done = subprocess.run([sys.executable, "-m", "legacy.hinge"], cwd=tmp_path, input=stdin,
                          capture_output=True, text=True, timeout=60)
    orig = run_fortran("HINGE", table1(), stdin)
    assert done.returncode == 0 and done.stdout == orig.stdout
    assert (tmp_path / "fort.1").read_bytes() == orig.files["fort.1"]


# ---------------------------------------------------------------------------------------------
# generated inputs

def type_real(x: float, style: str, sig: int) -> str:
    """x as a person would type it in a list-directed input file: 'g', 'f', 'E' or 'D' style."""
    if style == "g":
        return f"{x:.{sig}g}"
    if style == "f":
        return f"{x:.{sig}f}"
    text = f"{x:.{sig - 1}E}"
    return text.replace("E", "D") if style == "D" else text


STYLES = st.sampled_from(["g", "f", "E", "D"])


@st.composite
def real_text(draw, lo: float, hi: float) -> str:
    """A REAL in [lo, hi], typed in one of the styles of :func:`type_real`."""
    x = draw(st.floats(lo, hi, allow_nan=False, allow_infinity=False))
    return type_real(x, draw(STYLES), draw(st.integers(1, 8)))


@st.composite
def param_file(draw) -> str:
    d = draw(st.floats(0.05, 10))
    values = [
        draw(real_text(0.05, 50)),           # L
        draw(real_text(0.05, 20)),           # B
        f"{d:.6g}",                          # D
        draw(real_text(0.005, d)),           # T, draft below the height
        draw(real_text(0, 0.1)),             # D1
        draw(real_text(0, 0.1)),             # D2
        draw(real_text(0, 1)),               # L1, gap
        draw(real_text(0.01, 2)),            # H
        draw(st.sampled_from(["9.81", "9.80665", "10", "1.", "32.2"])),  # G
        draw(real_text(500, 1100)),          # RO
    ]
    # list-directed records: a second value on a record is skipped by READ(10,*)
    lines = [v + (draw(st.sampled_from(["", "", "", " 7.5", ",  comment"]))) for v in values]
    return "\n".join(lines) + "\n"


@st.composite
def load_file(draw, n: int) -> str:
    """2*NP loads F(I): a few point loads and moments at chosen places, or all entries set."""
    if draw(st.booleans()):
        f = ["0."] * n
        for i in draw(st.lists(st.integers(0, n - 1), min_size=1, max_size=4)):
            sign = draw(st.sampled_from(["", "-"]))
            f[i] = sign + draw(real_text(0.01, 1000))
    else:  # every entry set: one style for the file keeps the example cheap to generate
        style, sig = draw(STYLES), draw(st.integers(1, 8))
        xs = draw(st.lists(st.floats(-500, 500, allow_nan=False), min_size=n, max_size=n))
        f = [type_real(x, style, sig) for x in xs]
    blank = draw(st.sampled_from(["", "", "\n"]))  # blank records are skipped by READ(11,*)
    return blank.join(v + "\n" for v in f)


@st.composite
def case(draw, prog: str):
    np_ = draw(st.one_of(st.integers(1, NPMAX[prog]), st.just(NPMAX[prog]), st.just(2)))
    ke = draw(st.one_of(real_text(0, 1e5), st.just("0"), st.just("-20.5"), real_text(1e5, 1e8)))
    return draw(param_file()), np_, draw(load_file(2 * np_)), ke


def _check_generated(prog, data, run_fortran, tmp_path_factory):
    param, np_, load, ke = data
    inputs = {"PARAM": param, "LOADS": load}
    orig = assert_same(prog, inputs, dialogue(prog, "PARAM", np_, "LOADS", ke), run_fortran,
                       tmp_path_factory.mktemp(prog.lower()))
    assert orig.returncode == 0, orig.stderr


@settings()
@given(data=case("HINGE"))
def test_hinge_port_byte_identical_on_generated_inputs(data, run_fortran, tmp_path_factory):
    _check_generated("HINGE", data, run_fortran, tmp_path_factory)


@settings()
@given(data=case("ELASTIC"))
def test_elastic_port_byte_identical_on_generated_inputs(data, run_fortran, tmp_path_factory):
    _check_generated("ELASTIC", data, run_fortran, tmp_path_factory)


@settings()
@given(data=case("RIGID"))
def test_rigid_port_byte_identical_on_generated_inputs(data, run_fortran, tmp_path_factory):
    _check_generated("RIGID", data, run_fortran, tmp_path_factory)


# ---------------------------------------------------------------------------------------------
# inputs the originals cannot take

@pytest.mark.parametrize("prog", ["HINGE", "ELASTIC", "RIGID"])
def test_zero_density_gives_the_originals_nan(prog, run_fortran, tmp_path):
    """RO = 0: AA = BB = 0, GAUSS divides 0 by -0 (no pivoting, QUIRK 5): NaN, as printed."""
    param = table1()["T1PARAM"].replace("1000.", "0.")
    orig = assert_same(prog, {"T1PARAM": param, "T1LOAD": table1()["T1LOAD"]},
                       dialogue(prog, "T1PARAM", 9, "T1LOAD"), run_fortran, tmp_path)
    assert "NaN" in orig.text("fort.1")


@pytest.mark.parametrize("prog", ["HINGE", "ELASTIC", "RIGID"])
def test_missing_file_is_the_originals_error(prog, run_fortran, tmp_path):
    orig = assert_same(prog, table1(), dialogue(prog, "NOFILE", 9, "T1LOAD"), run_fortran, tmp_path / "a")
    assert "Cannot open file 'NOFILE'" in orig.stderr and "fort.1" not in orig.files
    assert_same(prog, table1(), dialogue(prog, "T1PARAM", 9, "NOLOAD"), run_fortran, tmp_path / "b")


@pytest.mark.parametrize("prog", ["HINGE", "ELASTIC", "RIGID"])
def test_file_name_is_cut_at_8_characters(prog, run_fortran, tmp_path):
    """READ(*,8) FILNAM with FORMAT(A8): 'T1PARAMXYZ' opens T1PARAMX (QUIRK 10)."""
    inputs = {"T1PARAMX": table1()["T1PARAM"], "T1LOAD": table1()["T1LOAD"]}
    orig = assert_same(prog, inputs, dialogue(prog, "T1PARAMXYZ", 9, "T1LOAD"), run_fortran, tmp_path / "a")
    assert orig.returncode == 0
    inputs = {"LONGNAME9": table1()["T1PARAM"], "T1LOAD": table1()["T1LOAD"]}
    orig = assert_same(prog, inputs, dialogue(prog, "LONGNAME9", 9, "T1LOAD"), run_fortran, tmp_path / "b")
    assert "Cannot open file 'LONGNAME'" in orig.stderr


@pytest.mark.parametrize("prog", ["HINGE", "ELASTIC", "RIGID"])
def test_short_load_file_and_bad_np_are_the_originals_errors(prog, run_fortran, tmp_path):
    orig = assert_same(prog, table1(), dialogue(prog, "T1PARAM", 10, "T1LOAD"), run_fortran, tmp_path / "a")
    assert error_line(orig.stderr) == "Fortran runtime error: End of file"
    orig = assert_same(prog, table1(), dialogue(prog, "T1PARAM", "9.5", "T1LOAD"), run_fortran, tmp_path / "b")
    assert "Bad integer" in orig.stderr


def _loads(n: int) -> str:
    return "".join("1.5\n" for _ in range(n))


@pytest.mark.parametrize("prog", ["HINGE", "ELASTIC", "RIGID"])
def test_np_26_original_never_terminates_port_stops(prog, run_fortran, tmp_path):
    """NP = 26: the original writes past a 50x50 matrix while zeroing it (DO 80; ELASTIC: DO 82)
    and clears its own loop variable; it runs forever (a normal run takes milliseconds). The port
    stops with NonTermination."""
    inputs = {"T1PARAM": table1()["T1PARAM"], "LD": _loads(52)}
    stdin = dialogue(prog, "T1PARAM", 26, "LD")
    with pytest.raises(oracle.OracleTimeout):
        run_fortran(prog, inputs, stdin, timeout=1.5)
    with pytest.raises(fortran.NonTermination, match="never terminate"):
        PORTS[prog].run(inputs["T1PARAM"], inputs["LD"], 26, param_name="T1PARAM", load_name="LD")


def test_rigid_np_25_original_crashes_port_refuses(run_fortran):
    """RIGID, NP = 25: its second COND loop writes A(51,S), A(S,51), F(51) (QUIRK 11); the
    original writes fort.1 to its end and then dies (SIGSEGV, measured: the writes past A
    reach the stack frame of MAIN__); the port says why it refuses."""
    inputs = {"T1PARAM": table1()["T1PARAM"], "LD": _loads(50)}
    orig = run_fortran("RIGID", inputs, dialogue("RIGID", "T1PARAM", 25, "LD"))
    assert orig.returncode != 0
    with pytest.raises(ValueError, match="past the ends of A"):
        rigid.run(inputs["T1PARAM"], inputs["LD"], 25, param_name="T1PARAM", load_name="LD")


@pytest.mark.parametrize("prog", ["HINGE", "ELASTIC", "RIGID"])
def test_np_below_1_port_refuses(prog, run_fortran):
    """NP = 0: the original writes X(0) outside X and prints empty blocks; the port refuses."""
    orig = run_fortran(prog, table1(), dialogue(prog, "T1PARAM", 0, "T1LOAD"))
    assert orig.returncode == 0  # measured: it ends normally, with empty blocks
    with pytest.raises(ValueError, match="not a positive number"):
        PORTS[prog].run(table1()["T1PARAM"], table1()["T1LOAD"], 0)


def _dis(fort1: str) -> list[str]:
    """The printed DIS(I) of a fort.1 (first column of the DIS(I),TE(I) block)."""
    return fort1.split(" *****DIS(I),TE(I)*****\n")[1].split(" *****")[0].split()[0::2]


def test_elastic_quirk1_effect_of_accumulating_the_springs(fortran_exes, run_fortran, tmp_path):
    """legacy/quirks/ELASTIC.md QUIRK 1: the same source with the two diagonal spring terms
    accumulated (AG(2*I,2*I)=AG(2*I,2*I)+CE*KE, ...) moves DIS(5) at KE = 100 from 0.046785 m
    to 0.041178 m; both numbers are those of compiled sources."""
    import subprocess
    src = (ROOT / "legacy" / "sources" / "ELASTIC.f").read_text()
    fixed = (src.replace("      AG(2*I,2*I)=CE*KE\n", "      AG(2*I,2*I)=AG(2*I,2*I)+CE*KE\n")
                .replace("      AG(2*I+2,2*I+2)=CE*KE\n", "      AG(2*I+2,2*I+2)=AG(2*I+2,2*I+2)+CE*KE\n"))
    assert fixed.count("+CE*KE") == 2
    (tmp_path / "ELASTICX.f").write_text(fixed)
    exe = tmp_path / "elasticx"
    subprocess.run([oracle.tool_path("gfortran"), *oracle.GFORTRAN_FLAGS, "-o", str(exe),
                    str(tmp_path / "ELASTICX.f")], check=True, capture_output=True)
    stdin = dialogue("ELASTIC", "T1PARAM", 9, "T1LOAD", "100")
    as_printed = run_fortran("ELASTIC", table1(), stdin).text("fort.1")
    accumulated = oracle.run_fortran(exe, table1(), stdin).text("fort.1")
    assert _dis(as_printed)[4] == "0.46785E-01"
    assert _dis(accumulated)[4] == "0.41178E-01"
    # KE = 0: no springs, ELASTIC's solution is HINGE's
    stdin0 = dialogue("ELASTIC", "T1PARAM", 9, "T1LOAD", "0")
    hinge_x = run_fortran("HINGE", table1(), dialogue("HINGE", "T1PARAM", 9, "T1LOAD")).text("fort.1")
    assert _dis(run_fortran("ELASTIC", table1(), stdin0).text("fort.1")) == _dis(hinge_x)
