"""The ports legacy/rigid1.py and legacy/rigid2.py against the compiled originals RIGID1.f and
RIGID2.f (thesis appendices D, E): fort.1 byte for byte, on the Table 1 case and on generated
inputs, and the inputs the originals cannot take (legacy/quirks/RIGID1.md).

The oracle is the transcribed source compiled with gfortran -std=legacy -O0 (fixture
``run_fortran``); nothing here compares a port with its own earlier output.
"""
from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, event, given, note, settings
from hypothesis import strategies as st

from legacy import oracle, rigid1, rigid2
from legacy.fortran import FortranError, FortranProgram, NonTermination

CASE = Path(__file__).resolve().parents[1] / "legacy" / "cases" / "table1"
PORTS = {"RIGID1": rigid1, "RIGID2": rigid2}


def table1(load: str = "T1LOAD") -> dict[str, bytes]:
    return {name: (CASE / name).read_bytes() for name in ("T1PARAM", load)}


def param_text(values) -> str:
    return "".join(f"{v}\n" for v in values)


T1 = ["0.6", "0.28", "0.2", "0.03", "0.0061765", "0.005", "0.01", "0.2", "9.81", "1000."]


def load_text(np_: int, v9: str, others: dict[int, str] | None = None) -> str:
    v = ["0."] * (2 * np_)
    for i, x in (others or {}).items():
        v[i - 1] = x
    if 2 * np_ >= 9:
        v[8] = v9
    return param_text(v)


# ------------------------------------------------------------------------------------------
# Table 1

@pytest.mark.parametrize("load", ["T1LOAD", "T1LOADUP"])
@pytest.mark.parametrize("prog", ["RIGID1", "RIGID2"])
def test_port_writes_the_originals_fort1_on_table1(prog, load, run_fortran):
    stdin = f"T1PARAM\n9\n{load}\n"
    orig = run_fortran(prog, table1(load), stdin)
    assert orig.returncode == 0, orig.stderr
    assert PORTS[prog].run(stdin, table1(load)) == orig.text("fort.1")


@pytest.mark.parametrize("prog", ["RIGID1", "RIGID2"])
def test_python_m_port_has_the_originals_dialogue_and_fort1(prog, run_fortran, tmp_path):
    """``python -m legacy.rigidN`` in a folder: same prompts on stdout, same ./fort.1."""
    import subprocess
    import sys
    for name, data in table1("T1LOADUP").items():
        (tmp_path / name).write_bytes(data)
    stdin = "T1PARAM\n9\nT1LOADUP\n"
    done = subprocess.run([sys.executable, "-m", f"legacy.{prog.lower()}"], cwd=tmp_path,
                          input=stdin, capture_output=True, text=True, timeout=60)
    orig = run_fortran(prog, table1("T1LOADUP"), stdin)
    assert done.returncode == 0, done.stderr
    assert done.stdout == orig.stdout
    assert (tmp_path / "fort.1").read_bytes() == orig.files["fort.1"]


# ------------------------------------------------------------------------------------------
# generated inputs

def _num(x: float) -> str:
    return repr(float(x))


@st.composite
def cases(draw):
    """A pontoon chain (NP 2..25, the most the arrays A(50,50), DIS(25) allow; below 5 the
    hard-coded load V(9) is not even read, so those are drawn one time in three), its joint
    geometry and a load file with a few loads of either sign anywhere plus, mostly, the load
    V(9) that the programs use: upward (negative), the direction in which they lock joints,
    two times in three.  The lock angle EP is drawn relative to the joint rotation a unit load
    gives, about 1/(RO*L*L*B) rad (0.0099 for Table 1, where it is 0.0082), from 1/100 to 30
    times that (below 1/2 about half the time), so that up to 25 load steps lock anything from no joint to every joint."""
    np_ = draw(st.sampled_from([*range(5, 26), 2, 3, 4]))
    l = draw(st.floats(0.2, 5.0))
    b = draw(st.floats(0.1, 3.0))
    d = draw(st.floats(0.1, 2.0))
    t = d * draw(st.floats(0.05, 0.95))
    h = draw(st.floats(0.05, 1.0))
    d2 = draw(st.floats(0.0, 0.1))
    ro = draw(st.floats(800.0, 1100.0))
    ep = 10 ** draw(st.one_of(st.floats(-2.0, -0.3), st.floats(-0.3, 1.5))) / (ro * l * l * b)
    d1 = d2 + ep * h / 2
    l1 = draw(st.floats(0.0, 0.3))
    g = draw(st.sampled_from([9.81, 9.80665, 1.0]))
    v = ["0."] * (2 * np_)
    for _ in range(draw(st.integers(0, 3))):
        i = draw(st.integers(1, 2 * np_))
        v[i - 1] = _num(draw(st.floats(-30.0, 30.0)))
    if 2 * np_ >= 9 and draw(st.sampled_from([True] * 9 + [False])):
        sign = draw(st.sampled_from([-1, -1, 1]))
        size = draw(st.one_of(st.integers(3, 25).map(float), st.floats(0.1, 25.0)))
        v[8] = _num(sign * size)
    par = param_text(_num(x) for x in (l, b, d, t, d1, d2, l1, h, g, ro))
    return np_, par, param_text(v)


def _most_locked(locks) -> int:
    return max((len(q) for _, q in locks), default=0)


def _check_against_original(prog: str, case, run_fortran) -> int:
    np_, par, load = case
    inputs = {"PAR": par, "LOADS": load}
    stdin = f"PAR\n{np_}\nLOADS\n"
    locks: list = []
    try:
        port = PORTS[prog].run(stdin, inputs, locks=locks)
    except NonTermination:
        event("original would not terminate")
        with pytest.raises(oracle.OracleTimeout):
            run_fortran(prog, inputs, stdin, timeout=1.0)
        return -1
    except rigid1.OutsideArrays:
        # only NP = 25 with a lock at joint 24 (COND at row N+1 = 51): the original then reads
        # and writes past K1(50,50) and FT(50) (QUIRK 6); it is not compared
        event("outside the arrays")
        assert np_ == 25 and 24 in locks[-1][1]
        return -1
    orig = run_fortran(prog, inputs, stdin)
    assert orig.returncode == 0, orig.stderr
    assert port == orig.text("fort.1")
    most = _most_locked(locks)
    event(f"joints locked at once: {min(most, 3)}{'+' if most >= 3 else ''}")
    return most


@settings(suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])
@given(case=cases())
def test_rigid1_port_matches_original_on_generated_inputs(case, run_fortran):
    note(repr(case))
    _check_against_original("RIGID1", case, run_fortran)


@settings(suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])
@given(case=cases())
def test_rigid2_port_matches_original_on_generated_inputs(case, run_fortran):
    note(repr(case))
    _check_against_original("RIGID2", case, run_fortran)


def test_generated_inputs_reach_multi_joint_locks():
    """The strategy above really makes the programs lock several joints at once: count it on
    60 derandomized draws (the port only: the lock lists it follows are the original's, which
    the two tests above check record by record)."""
    counts = {"none": 0, "one": 0, "several": 0, "four or more": 0}

    @settings(max_examples=60, derandomize=True, database=None,
              suppress_health_check=[HealthCheck.too_slow])
    @given(case=cases())
    def probe(case):
        np_, par, load = case
        locks: list = []
        try:
            rigid1.run(f"PAR\n{np_}\nLOADS\n", {"PAR": par, "LOADS": load}, locks=locks)
        except (NonTermination, rigid1.OutsideArrays):
            pass
        most = _most_locked(locks)
        counts["none" if most == 0 else "one" if most == 1 else "several"] += 1
        counts["four or more"] += most >= 4

    probe()
    assert counts["several"] >= 12, counts
    assert counts["four or more"] >= 5, counts


@pytest.mark.parametrize("field, value", [
    (4, "0.005"),      # D1 = D2: EP = 0, every rotation below 1e-6 reads as locked
    (4, "0.004"),      # D1 < D2: EP < 0
    (6, "-0.01"),      # negative gap
    (9, "0."),         # RO = 0: AA = BB = 0, zero pivots, NaN everywhere
    (3, "0."),         # T = 0: L**2/(12*T) = Infinity
    (7, "inf"),        # H = Infinity: EP = 0
])
@pytest.mark.parametrize("v9", ["15.", "-15."])
def test_degenerate_parameters_give_the_originals_fort1_or_its_endless_loop(field, value, v9, run_fortran):
    """Physically meaningless parameters are run as the original runs them (no validation in
    legacy/): same fort.1, Infinity and NaN included, or the same endless loop."""
    par = param_text(T1[:field - 1] + [value] + T1[field:])
    inputs = {"PAR": par, "LOADS": load_text(9, v9)}
    stdin = "PAR\n9\nLOADS\n"
    try:
        port = rigid1.run(stdin, inputs)
    except NonTermination:
        with pytest.raises(oracle.OracleTimeout):
            run_fortran("RIGID1", inputs, stdin, timeout=1.0)
        return
    assert port == run_fortran("RIGID1", inputs, stdin).text("fort.1")


# ------------------------------------------------------------------------------------------
# inputs on which the original never ends, or cannot run

#: T1PARAM with D1 = 0.0061703: EP = 0.0117029995 in float32, 1E6*EP = 11702.999 truncates to
#: 11702, while a locked joint computes to 0.011703 (one ulp above EP): 11703.  The locked joint
#: is not recognised as locked, is the largest rotation >= EP, and is locked again, forever.
LOOPING_PARAM = param_text(T1[:4] + ["0.0061703"] + T1[5:])


@pytest.mark.parametrize("prog", ["RIGID1", "RIGID2"])
def test_lock_loop_that_never_ends_stops_the_port_and_times_out_the_original(prog, run_fortran):
    inputs = {"T1PARAM": LOOPING_PARAM, "T1LOADUP": (CASE / "T1LOADUP").read_bytes()}
    stdin = "T1PARAM\n9\nT1LOADUP\n"
    with pytest.raises(NonTermination, match=r"would not terminate.*joints \[4, 5\]"):
        PORTS[prog].run(stdin, inputs)
    with pytest.raises(oracle.OracleTimeout):
        run_fortran(prog, inputs, stdin, timeout=1.0)


@pytest.mark.parametrize("v9", ["nan", "3E9"])
def test_load_loop_that_never_ends_stops_the_port_and_times_out_the_original(v9, run_fortran):
    """V(9) = NaN never compares; |V(9)| = 3E9 is beyond what 1+REAL(S) reaches before the
    INTEGER S wraps (QUIRK 9)."""
    inputs = {"T1PARAM": param_text(T1), "LOADS": load_text(9, v9)}
    stdin = "T1PARAM\n9\nLOADS\n"
    with pytest.raises(NonTermination, match="would not terminate"):
        rigid1.run(stdin, inputs)
    with pytest.raises(oracle.OracleTimeout):
        run_fortran("RIGID1", inputs, stdin, timeout=1.0)


def test_np_5_takes_its_direction_from_a_rotation_never_computed(run_fortran):
    """NP = 5 has joints 1-4 only: C2 = EP/DTE(5) = EP/0 = Infinity, so C > 0 and even the
    downward Table 1 load locks (QUIRK 4); at 12 kg the lock loop then never ends (QUIRK 13)."""
    inputs = {"T1PARAM": param_text(T1), "LOADS": load_text(5, "15.")}
    stdin = "T1PARAM\n5\nLOADS\n"
    locks: list = []
    with pytest.raises(NonTermination, match=r"F\(9\) = 12 the joints \[3\]"):
        rigid1.run(stdin, inputs, locks=locks)
    assert (11.0, (1, 2, 3, 4)) in locks
    with pytest.raises(oracle.OracleTimeout):
        run_fortran("RIGID1", inputs, stdin, timeout=1.0)


def test_np_25_locking_joint_24_is_refused_where_the_original_indexes_past_its_arrays(run_fortran):
    """EP = 1e-6 on 25 pontoons under 5 kg up: at 2 kg the lock list reaches joint 24, and
    COND(K1,FT,...,R=48,N=50) touches row and column 51 of K1(50,50) and FT(51).  The original
    runs on through memory it does not own; the port stops with OutsideArrays."""
    par = param_text(T1[:4] + ["0.0050001"] + T1[5:])
    inputs = {"PAR": par, "LOADS": load_text(25, "-5.")}
    stdin = "PAR\n25\nLOADS\n"
    with pytest.raises(rigid1.OutsideArrays, match="index 51"):
        rigid1.run(stdin, inputs)
    orig = run_fortran("RIGID1", inputs, stdin)
    records = orig.text("fort.1").splitlines()
    assert orig.returncode == 0 and records[-1] == " *****END*****"
    assert any(r.split()[-1:] == ["24"] and r.split()[0] != "24" for r in records)


def test_np_beyond_the_arrays_is_refused(run_fortran):
    """NP = 26 with 52 load records: READ(11,*)V(I) would store V(51), V(52) past V(50)."""
    inputs = {"T1PARAM": param_text(T1), "LOADS": load_text(26, "15.")}
    with pytest.raises(rigid1.OutsideArrays, match="V index 51"):
        rigid1.run("T1PARAM\n26\nLOADS\n", inputs)


@pytest.mark.parametrize("np_", [0, -1])
def test_np_zero_or_negative_is_refused(np_, run_fortran):
    """N = 2*NP <= 0: GAUSS computes X(N) = Y(N)/A(N,N) at index 0 or below (QUIRK 7); the
    original finishes on whatever that memory holds, the port refuses."""
    inputs = {"T1PARAM": param_text(T1), "T1LOAD": (CASE / "T1LOAD").read_bytes()}
    stdin = f"T1PARAM\n{np_}\nT1LOAD\n"
    with pytest.raises(rigid1.OutsideArrays, match="GAUSS"):
        rigid1.run(stdin, inputs)
    orig = run_fortran("RIGID1", inputs, stdin)
    assert orig.returncode == 0 and orig.text("fort.1").endswith(" *****END*****\n")


def _gfortran_message(stderr: str) -> str:
    return re.search(r"Fortran runtime error: .*", stderr).group(0)


@pytest.mark.parametrize("stdin, files", [
    ("NOFILE\n9\nT1LOAD\n", ("T1LOAD",)),                     # missing parameter file
    ("T1PARAMXYZ\n9\nT1LOAD\n", ("T1PARAMXYZ", "T1LOAD")),     # the name is cut to T1PARAMX
    ("T1PARAM\n9\nNOFILE\n", ("T1PARAM",)),                     # missing load file
    ("T1PARAM\n12\nT1LOAD\n", ("T1PARAM", "T1LOAD")),           # 18 load records, 24 read
    ("T1PARAM\n9.\nT1LOAD\n", ("T1PARAM", "T1LOAD")),           # NP must be an INTEGER
])
def test_inputs_the_original_cannot_take_fail_with_its_message(stdin, files, run_fortran):
    data = {"T1PARAMXYZ": param_text(T1), **table1()}
    inputs = {name: data[name] for name in files}
    orig = run_fortran("RIGID1", inputs, stdin)
    assert orig.returncode == 2
    assert "fort.1" not in orig.files
    with pytest.raises(FortranError) as err:
        rigid1.run(stdin, inputs)
    assert f"Fortran runtime error: {err.value.message}" == _gfortran_message(orig.stderr)


def test_null_value_in_the_parameter_file_leaves_the_zero_of_static_memory(run_fortran):
    """A null value (``,``) leaves the variable as it was: never set, 0 in gfortran's static
    main-program memory (QUIRK 5); D null gives the fort.1 of D = 0."""
    par = param_text(T1[:2] + [","] + T1[3:])
    inputs = {"PAR": par, "T1LOAD": (CASE / "T1LOAD").read_bytes()}
    orig = run_fortran("RIGID1", inputs, "PAR\n9\nT1LOAD\n")
    zero = run_fortran("RIGID1", {**inputs, "PAR": param_text(T1[:2] + ["0."] + T1[3:])},
                       "PAR\n9\nT1LOAD\n")
    assert orig.files["fort.1"] == zero.files["fort.1"]
    assert rigid1.run("PAR\n9\nT1LOAD\n", inputs) == orig.text("fort.1")


def test_file_name_longer_than_8_characters_opens_its_first_8(run_fortran):
    """READ(*,8) FILNAM with FORMAT(A8): T1PARAMXYZ opens T1PARAMX (QUIRK 10)."""
    inputs = {"T1PARAMX": param_text(T1), "T1LOADUP": (CASE / "T1LOADUP").read_bytes()}
    stdin = "T1PARAMXYZ\n9\nT1LOADUPXYZ\n"
    orig = run_fortran("RIGID1", inputs, stdin)
    assert orig.returncode == 0
    assert rigid1.run(stdin, inputs) == orig.text("fort.1")
    assert orig.files["fort.1"] == run_fortran("RIGID1", table1("T1LOADUP"),
                                               "T1PARAM\n9\nT1LOADUP\n").files["fort.1"]


# ------------------------------------------------------------------------------------------
# single precision matters

class _PrintAsReal4:
    """Units of a float64 run that print its values as REAL(4) (what a float64 port would have
    to do to write the original's layout)."""

    def __init__(self, prog: FortranProgram):
        self._prog = prog

    def __getattr__(self, name):
        return getattr(self._prog, name)

    def write(self, unit, *items):
        self._prog.write(unit, *[np.float32(i) if isinstance(i, np.float64) else i for i in items])

    def write_fmt(self, unit, fmt, values=()):
        self._prog.write_fmt(unit, fmt, [np.float32(v) if isinstance(v, np.float64) else v
                                         for v in values])

    def read_real(self, *args, **kw):
        return np.float64(str(self._prog.read_real(*args, **kw)))


def _float64_rigid1():
    """The RIGID1 port with every REAL in float64 (same statements, same order)."""
    src = Path(rigid1.__file__).read_text()
    src = re.sub(r"\breal\(", "np.float64(", src.replace("np.float32", "np.float64"))
    src = src.replace('f32("1E6")', "np.float64(1e6)").replace('f32("2147483648.")', "np.float64(2147483648.)")
    namespace: dict = {"__name__": "rigid1_float64"}
    exec(compile(src, "rigid1_float64", "exec"), namespace)
    return namespace


def _lock_lists(fort1: str) -> list[str]:
    lines = fort1.splitlines()
    return [b for a, b in zip(lines, lines[1:]) if re.fullmatch(r" +\d+", a) and re.fullmatch(r"( +\d+)*", b)]


def test_float64_arithmetic_would_not_reproduce_the_original():
    """On Table 1 with the load reversed, the same statements in float64 print other digits and,
    with D1 = 0.0061020, other lists of joints to lock (legacy/quirks/RIGID1.md, QUIRK 14)."""
    ns = _float64_rigid1()

    def body64(prog, locks=None):
        with np.errstate(all="ignore"):
            ns["_program"](_PrintAsReal4(prog), "RIGID1", locks)

    inputs = table1("T1LOADUP")
    stdin = "T1PARAM\n9\nT1LOADUP\n"
    f32_text = rigid1.run(stdin, inputs)
    f64_text = rigid1.run(stdin, inputs, body=body64)
    differing = [a for a, b in zip(f32_text.splitlines(), f64_text.splitlines()) if a != b]
    assert len(differing) >= 5
    par = param_text(T1[:4] + ["0.0061020"] + T1[5:])
    inputs = {"PAR": par, "T1LOADUP": (CASE / "T1LOADUP").read_bytes()}
    a = rigid1.run("PAR\n9\nT1LOADUP\n", inputs)
    b = rigid1.run("PAR\n9\nT1LOADUP\n", inputs, body=body64)
    assert _lock_lists(a) != _lock_lists(b)
