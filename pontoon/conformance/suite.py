"""The conformance suite as data: its cases, their inputs, expected outputs, sources and tolerances.

The suite lives in the top-level folder ``conformance/`` (language-neutral: JSON manifests and
the input and output files themselves; ``conformance/README.md`` describes the format).  Each
case is a folder ``conformance/cases/<id>/`` with a ``case.json``:

    id, kind ("legacy" | "clean" | "bad-input"), program, format, description,
    inputs        {file name: file in the case folder}   (copied into the run folder)
    stdin         file of the console dialogue, or null
    main_input    the file a port is given as {input}
    outputs       {output name: {"file": expected file, "source": where it comes from,
                                 "arithmetic": ..., "compare": "bytes" | "result-json" | ...}}
    variants      [{"name", "file", "explains", "reference"}]: other expected outputs that a
                  known difference (an erratum, a quirk, another arithmetic) produces
    tolerances    {field: {"rule": ..., "value": ..., "reason": ...}}
    expect_error  (bad-input) {"exit_status": 2, "field": ..., "class": ...}
    options       what else the program is told (arithmetic, masks, --fortran options)
"""
from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path

#: the suite shipped with this repository
SUITE = Path(__file__).resolve().parents[2] / "conformance"
KINDS = ("legacy", "clean", "bad-input")


@dataclass
class Case:
    """One case of the suite, as its ``case.json`` describes it (see the module docstring)."""

    id: str
    kind: str
    program: str
    format: str
    description: str
    folder: Path
    inputs: dict[str, str] = field(default_factory=dict)
    stdin: str | None = None
    main_input: str | None = None
    outputs: dict[str, dict] = field(default_factory=dict)
    variants: list[dict] = field(default_factory=list)
    tolerances: dict[str, dict] = field(default_factory=dict)
    expect_error: dict | None = None
    options: dict = field(default_factory=dict)

    def path(self, name: str) -> Path:
        return self.folder / name


def load_case(folder: Path) -> Case:
    data = json.loads((folder / "case.json").read_text())
    known = set(Case.__dataclass_fields__) - {"folder"}
    return Case(folder=folder, **{k: v for k, v in data.items() if k in known})


def load_suite(root: Path = SUITE, kinds: tuple[str, ...] = KINDS,
               select: str | None = None) -> list[Case]:
    """Every case under ``root/cases`` of the given ``kinds`` whose id contains ``select``."""
    index = json.loads((root / "suite.json").read_text())
    cases = [load_case(root / "cases" / cid) for cid in index["cases"]]
    return [c for c in cases if c.kind in kinds and (select is None or select in c.id)]
