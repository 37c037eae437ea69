"""Build legacy/sources/REPAIRS.md, legacy/QUIRKS.md and legacy/sources/README.md from their parts.

Each program's repairs (``legacy/sources/repairs/<PROGRAM>.md``), quirks
(``legacy/quirks/<PROGRAM>.md``) and how-to-run notes (``legacy/sources/repairs/run-*.md``) are
written beside the program's port; this script joins them, in program order, into the three files
a reader opens. ``tests/test_legacy_docs.py`` fails when a joined file is out of date.

    python scripts/build_legacy_docs.py          # rewrite the three files
    python scripts/build_legacy_docs.py --check  # exit 1 if any is out of date
"""
from __future__ import annotations

import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PROGRAMS = ("HINGE", "ELASTIC", "RIGID", "RIGID1", "RIGID2", "PONTINP1", "PONTOON")

HEADERS = {
    "legacy/sources/REPAIRS.md": (
        "# Repairs to the transcribed originals\n\n"
        "Every change made to the printed text of appendices A-G so that gfortran (`-std=legacy`)\n"
        "and pcbasic run it: only OCR damage is repaired; bugs and quirks of the originals stay\n"
        "(they are listed in [../QUIRKS.md](../QUIRKS.md)). One section per program, each a table of\n"
        "program line, printed text, repaired text and reason. Generated from\n"
        "`legacy/sources/repairs/*.md` by `python scripts/build_legacy_docs.py`; edit those files.\n"),
    "legacy/QUIRKS.md": (
        "# Quirks of the original programs\n\n"
        "Every bug and oddity of the seven programs, kept in the transcribed sources and in the\n"
        "line-by-line ports (which mark each with a `# QUIRK n:` comment), with what it does to the\n"
        "results. The clean solver `pontoon` fixes them. One section per program; numbers restart\n"
        "in each section (\"RIGID1 quirk 13\"). Generated from `legacy/quirks/*.md` by\n"
        "`python scripts/build_legacy_docs.py`; edit those files.\n"),
    "legacy/sources/README.md": (
        "# The transcribed originals and how each is run\n\n"
        "| program | appendix | source | run with |\n|---|---|---|---|\n"
        "| HINGE | A | `HINGE.f` | gfortran -std=legacy -O0 -ffixed-form |\n"
        "| ELASTIC | B | `ELASTIC.f` | gfortran -std=legacy -O0 -ffixed-form |\n"
        "| RIGID | C | `RIGID.f` | gfortran -std=legacy -O0 -ffixed-form |\n"
        "| RIGID1 | D | `RIGID1.f` | gfortran -std=legacy -O0 -ffixed-form |\n"
        "| RIGID2 | E | `RIGID2.f` | gfortran -std=legacy -O0 -ffixed-form |\n"
        "| PONTINPUT1 | F | `PONTINP1.BAS` | pcbasic PONTINP1.BAS --interface=none |\n"
        "| PONTOON | G | `PONTOON.BAS` | pcbasic PONTOON.BAS --interface=none |\n\n"
        "`legacy/oracle.py` compiles and runs them in a fresh folder (`compile_fortran`,\n"
        "`run_fortran`, `run_basic`); the repairs are in [REPAIRS.md](REPAIRS.md). The sections\n"
        "below are generated from `legacy/sources/repairs/run-*.md` by\n"
        "`python scripts/build_legacy_docs.py`; edit those files.\n"),
}


def _demote(text: str) -> str:
    """Shift every Markdown heading of a part one level down (its '#' title becomes '##')."""
    out = []
    fence = False
    for line in text.rstrip("\n").splitlines():
        if line.startswith("```"):
            fence = not fence
        out.append("#" + line if line.startswith("#") and not fence else line)
    return "\n".join(out) + "\n"


def _ordered(folder: Path, names: list[str]) -> list[Path]:
    parts = [folder / f"{p}.md" for p in PROGRAMS if (folder / f"{p}.md").exists()]
    rest = sorted(p for p in folder.glob("*.md") if p not in parts and p.name in names)
    return parts + rest


def parts() -> dict[str, list[Path]]:
    repairs = ROOT / "legacy" / "sources" / "repairs"
    quirks = ROOT / "legacy" / "quirks"
    other_repairs = [p.name for p in repairs.glob("*.md") if not p.name.startswith("run-")]
    return {
        "legacy/sources/REPAIRS.md": _ordered(repairs, other_repairs),
        "legacy/QUIRKS.md": _ordered(quirks, [p.name for p in quirks.glob("*.md")]),
        "legacy/sources/README.md": sorted(repairs.glob("run-*.md")),
    }


def build() -> dict[str, str]:
    """The text of each joined file."""
    return {target: HEADERS[target] + "".join("\n" + _demote(p.read_text()) for p in files)
            for target, files in parts().items()}


def main(argv: list[str]) -> int:
    stale = []
    for target, text in build().items():
        path = ROOT / target
        if path.exists() and path.read_text() == text:
            continue
        if "--check" in argv:
            stale.append(target)
        else:
            path.write_text(text)
            print(f"wrote {target}")
    if stale:
        print("out of date: " + ", ".join(stale) + " (run python scripts/build_legacy_docs.py)")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
