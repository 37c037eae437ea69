"""REPAIRS.md, QUIRKS.md and legacy/sources/README.md are the joined per-program parts, up to date."""
from __future__ import annotations

import importlib.util
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def _builder():
    spec = importlib.util.spec_from_file_location("build_legacy_docs", ROOT / "scripts" / "build_legacy_docs.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_joined_legacy_docs_are_up_to_date():
    for target, text in _builder().build().items():
        assert (ROOT / target).read_text() == text, (
            f"{target} is out of date: run python scripts/build_legacy_docs.py")


def test_every_program_has_its_repairs_and_quirks():
    b = _builder()
    for program in b.PROGRAMS:
        for folder in (ROOT / "legacy" / "sources" / "repairs", ROOT / "legacy" / "quirks"):
            assert (folder / f"{program}.md").exists(), f"{folder / program}.md is missing"
