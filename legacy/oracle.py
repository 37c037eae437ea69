"""Run the transcribed originals as oracles: the Fortran under gfortran, the BASIC under pcbasic.

The sources live in ``legacy/sources/``. Each run happens in a fresh temporary folder holding only
the input files it is given; the result is the program's standard output and every file it left
in that folder (``fort.1`` for the Fortran, ``PONT.OUT``/``PONT.DAT`` for the BASIC).

Used by the tests (``tests/conftest.py``), by the commands that record regression files, and by
``pontoon reproduce``. Nothing here translates or imitates the originals: it only runs them.
"""
from __future__ import annotations

import os
import shutil
import subprocess
import sys
import tempfile
import threading
from dataclasses import dataclass, field
from pathlib import Path

SOURCES = Path(__file__).resolve().parent / "sources"
FORTRAN_PROGRAMS = ("HINGE", "ELASTIC", "RIGID", "RIGID1", "RIGID2")
BASIC_PROGRAMS = ("PONTINP1", "PONTOON")

#: gfortran flags: fixed form, legacy extensions, no optimisation (one rounding per operation).
GFORTRAN_FLAGS = ("-std=legacy", "-O0", "-ffixed-form")

INSTALL_HINT = {
    "gfortran": "install it with `apt-get install gfortran` (Debian/Ubuntu)",
    "pcbasic": "install it with `pip install pcbasic==2.0.8` (or `pip install -e '.[test]'`)",
}


class OracleUnavailable(RuntimeError):
    """The compiler or interpreter an oracle needs is not installed."""


class OracleTimeout(RuntimeError):
    """The original ran past its time limit (for example a load-step loop that never ends)."""


@dataclass
class OracleRun:
    """What one run of an original produced: its stdout and every file in its folder afterwards
    (the input files included, as the run left them)."""

    program: str
    returncode: int
    stdout: str
    stderr: str
    files: dict[str, bytes] = field(default_factory=dict)

    def text(self, name: str) -> str:
        """The file ``name`` that the run wrote, decoded as Latin-1 (the originals write ASCII)."""
        for key, data in self.files.items():
            if key.upper() == name.upper():
                return data.decode("latin-1")
        raise KeyError(f"{self.program} wrote no file {name!r}; it wrote {sorted(self.files)}")


def tool_path(tool: str) -> str:
    """The path of ``tool`` ('gfortran' or 'pcbasic'), or OracleUnavailable naming how to install it."""
    found = shutil.which(tool)
    if found is None and tool == "pcbasic":
        candidate = Path(sys.executable).with_name("pcbasic")
        found = str(candidate) if candidate.exists() else None
    if found is None:
        raise OracleUnavailable(f"{tool} is not installed: {INSTALL_HINT[tool]}")
    return found


def compile_fortran(program: str, outdir: Path) -> Path:
    """Compile ``legacy/sources/<program>.f`` with gfortran -std=legacy -O0 into ``outdir``."""
    if program not in FORTRAN_PROGRAMS:
        raise ValueError(f"program: {program!r} is not one of {FORTRAN_PROGRAMS}")
    source = SOURCES / f"{program}.f"
    exe = Path(outdir) / program.lower()
    cmd = [tool_path("gfortran"), *GFORTRAN_FLAGS, "-o", str(exe), str(source)]
    done = subprocess.run(cmd, capture_output=True, text=True)
    if done.returncode != 0:
        raise RuntimeError(f"gfortran failed on {source.name}:\n{done.stderr}")
    return exe


def _run_in_folder(program: str, cmd: list[str], inputs: dict[str, str | bytes], stdin: str,
                   timeout: float, env: dict[str, str] | None = None) -> OracleRun:
    with tempfile.TemporaryDirectory(prefix=f"oracle-{program.lower()}-") as tmp:
        folder = Path(tmp)
        for name, content in inputs.items():
            data = content.encode("latin-1") if isinstance(content, str) else content
            (folder / name).write_bytes(data)
        try:
            done = subprocess.run(cmd, cwd=folder, input=stdin.encode("latin-1"),
                                  capture_output=True, timeout=timeout, env=env)
        except subprocess.TimeoutExpired as exc:
            raise OracleTimeout(f"{program} did not finish within {timeout} s") from exc
        files = {p.name: p.read_bytes() for p in folder.iterdir() if p.is_file()}
        return OracleRun(program, done.returncode, done.stdout.decode("latin-1"),
                         done.stderr.decode("latin-1"), files)


def run_fortran(exe: Path, inputs: dict[str, str | bytes], stdin: str, timeout: float = 20.0) -> OracleRun:
    """Run a compiled Fortran original in a fresh folder holding ``inputs``, answering ``stdin``.

    Unit 1 is written by gfortran as ``fort.1``; it is in ``OracleRun.files``.
    """
    env = dict(os.environ, GFORTRAN_UNBUFFERED_ALL="y")
    return _run_in_folder(Path(exe).stem.upper(), [str(exe)], inputs, stdin, timeout, env)


#: PRINT USING mask of PONTOON.BAS lines 101, 105 and 106 as printed in appendix G, and the masks
#: that Appendix H's layout implies (6 decimals for joints, 4 for forces): see
#: legacy/sources/repairs/PONTOON-mismatches.md. PONTOON.BAS keeps the printed ones.
PRINTED_MASK = '"#####.#####"'
APPENDIX_H_MASKS = {"101": '"#####.######"', "105": '"#####.####"', "106": '"#####.####"'}


def pontoon_source(masks: str = "printed") -> str:
    """The text of PONTOON.BAS, or with ``masks="appendix-h"`` the copy in which only the PRINT
    USING masks of lines 101, 105 and 106 are Appendix H's (nothing else changes)."""
    source = (SOURCES / "PONTOON.BAS").read_bytes().decode("ascii")
    if masks == "printed":
        return source
    if masks != "appendix-h":
        raise ValueError(f"masks: {masks!r} must be 'printed' or 'appendix-h'")
    out = []
    for line in source.split("\r\n"):
        number = line.split(" ", 1)[0]
        if number in APPENDIX_H_MASKS:
            if PRINTED_MASK not in line:
                raise RuntimeError(f"PONTOON.BAS line {number} has no mask {PRINTED_MASK}")
            line = line.replace(PRINTED_MASK, APPENDIX_H_MASKS[number])
        out.append(line)
    return "\r\n".join(out)


_PCBASIC_READY = False
_PCBASIC_INIT = threading.Lock()


def prepare_pcbasic(timeout: float = 120.0) -> None:
    """Let pcbasic create its state folders (``~/.local/share/pcbasic-2.0`` with its bundled
    programs, ``~/.config/pcbasic-2.0/PCBASIC.INI``) once, before any run, by one run of it
    under an exclusive lock.  pcbasic 2.0.8 creates them with an unguarded "if not exists:
    makedirs" (pcbasic/config.py, Settings.__init__), so that the first runs on a fresh machine,
    started at once (tests/test_basic_originals.py runs three in threads), race and one fails
    with FileExistsError (issue 12, finding 11).  The lock is a thread lock within this process
    and ``fcntl.flock`` on a file in the temporary folder across processes."""
    global _PCBASIC_READY
    if _PCBASIC_READY:
        return
    with _PCBASIC_INIT:
        if _PCBASIC_READY:
            return
        import fcntl
        lock = Path(tempfile.gettempdir()) / f"pontoon-pcbasic-init-{os.getuid()}.lock"
        with open(lock, "a") as fh:
            fcntl.flock(fh, fcntl.LOCK_EX)
            try:
                with tempfile.TemporaryDirectory(prefix="oracle-pcbasic-init-") as tmp:
                    subprocess.run([tool_path("pcbasic"), "--interface=none", "--quit=True"],
                                   cwd=tmp, input=b"", capture_output=True, timeout=timeout)
            finally:
                fcntl.flock(fh, fcntl.LOCK_UN)
        _PCBASIC_READY = True


def run_basic(program: str, inputs: dict[str, str | bytes], stdin: str = "", timeout: float = 120.0,
              source: str | None = None) -> OracleRun:
    """Run ``legacy/sources/<program>.BAS`` under pcbasic, headless, in a fresh folder.

    ``source`` replaces the program's text (e.g. :func:`pontoon_source` with other masks). Pass a
    ``PCBASIC.INI`` among ``inputs`` for pcbasic options (``double=True`` is GW-BASIC's /D, which
    Appendix H needs: legacy/cases/appendix_h/README.md). pcbasic upper-cases the names of the
    files a program creates (PONT.OUT, PONT.DAT).
    """
    if program not in BASIC_PROGRAMS:
        raise ValueError(f"program: {program!r} is not one of {BASIC_PROGRAMS}")
    prepare_pcbasic()
    path = SOURCES / f"{program}.BAS"
    inputs = dict(inputs)
    inputs[path.name] = path.read_bytes() if source is None else source.encode("ascii")
    cmd = [tool_path("pcbasic"), path.name, "--interface=none", "--quit=True"]
    run = _run_in_folder(program, cmd, inputs, stdin, timeout)
    run.files.pop(path.name, None)
    return run
