"""RIGID2 (thesis appendix E, dated 17.8.1995): "hinge-rigid connection in two direction".

As printed, appendix E is appendix D again: after the layout is stripped the two listings differ
only in the heading comment and in writing BETA and PSI as ``-((L+L1)/2)`` instead of
``-(L+L1)/2`` (L34, L36), which Fortran evaluates the same way, to the bit (``legacy/sources/
repairs/RIGID2.md``).  The two transcriptions, ``legacy/sources/RIGID1.f`` and
``legacy/sources/RIGID2.f``, have the same statements on the same line numbers, so the
statement-by-statement translation of RIGID1 in ``legacy/rigid1.py`` (whose comments ``L123`` give
the line numbers of both files) is the translation of RIGID2 as well, and this module runs it.
The locking in two directions that the heading and thesis Fig 3.5 describe is not in the printed
listing (``legacy/quirks/RIGID2.md``, QUIRK 1).

Entry points, as in ``legacy.rigid1``:
  ``run(stdin, inputs) -> str``  fort.1 of a run in a fresh folder holding ``inputs``.
  ``python -m legacy.rigid2``     the console dialogue in the current folder, writing ./fort.1.
"""
from __future__ import annotations

import sys

from legacy import rigid1
from legacy.fortran import FortranProgram
from legacy.rigid1 import OutsideArrays  # noqa: F401  (re-exported: raised here as there)

__all__ = ["OutsideArrays", "SOURCE", "main", "program", "run"]

SOURCE = "RIGID2.f"


def program(prog: FortranProgram, locks: list | None = None) -> None:
    """The main program of RIGID2 (RIGID2.f L5-184): the statements of RIGID1.f L5-184
    (``locks``: see ``legacy.rigid1.program``)."""
    # L34   BETA=-((L+L1)/2)     (RIGID1.f: BETA=-(L+L1)/2; both are -((L+L1)/2.0))
    # L36   PSI=-((L+L1)/2)
    # QUIRK 1: the listing is RIGID1's, statement for statement (no joint locks at -EP, whatever
    # the heading says), so the translation of RIGID1's statements runs it.
    rigid1.program(prog, name="RIGID2", locks=locks)


def run(stdin: str, inputs: dict[str, str | bytes], locks: list | None = None) -> str:
    """fort.1 of RIGID2 run in a fresh temporary folder holding ``inputs``, answering ``stdin``
    (see ``legacy.rigid1.run`` for the errors it raises)."""
    return rigid1.run(stdin, inputs, body=program, locks=locks)


def main() -> int:
    """``python -m legacy.rigid2``."""
    return rigid1.main(body=program, source=SOURCE)


if __name__ == "__main__":
    sys.exit(main())
