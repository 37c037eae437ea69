"""JSON text laid out for people and for ``grep``/``diff``: one top-level key per line, and one
entry per line inside lists of rows (joints, members, modules, connectors, events, steps).

Shared by the chain result (pontoon.io.result_json) and the mat result (pontoon.io.mat_json);
written in linear time by one call of ``json``'s C encoder per list.
"""
from __future__ import annotations

import json

#: one encoder for every value: the C encoder of ``json`` (no indent), NaN refused
_ENCODER = json.JSONEncoder(allow_nan=False, separators=(", ", ": "))


def _rows(rows: list[dict]) -> str:
    """A list of rows, one per line, encoded in one call of the C encoder.  The rows hold
    numbers, lists of numbers, words from fixed vocabularies and dicts of those (a mat
    connector's rotations), never a list of dicts, so '}, {' occurs only between rows."""
    return _ENCODER.encode(rows)[1:-1].replace("}, {", "},\n  {")


def dumps(data: dict) -> str:
    """``data`` as JSON text: one key per line, one row per line inside lists of dicts."""
    parts = []
    for key, value in data.items():
        name = _ENCODER.encode(key)
        if isinstance(value, list) and value and isinstance(value[0], dict):
            parts.append(f" {name}: [\n  {_rows(value)}\n ]")
        else:
            parts.append(f" {name}: {_ENCODER.encode(value)}")
    return "{\n" + ",\n".join(parts) + "\n}\n"


__all__ = ["dumps"]
