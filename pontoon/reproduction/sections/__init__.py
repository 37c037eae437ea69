"""The sections of ``pontoon reproduce``, in report order: key -> (title, builder).

Each builder takes no argument and returns a :class:`pontoon.reproduction.report.Section`. A
section whose ingredient is missing on this machine (pcbasic not installed, say) says so in its
text and in its summary instead of failing the whole report.
"""
from __future__ import annotations

from importlib import import_module


def _lazy(module: str, title: str):
    def build():
        return import_module(f"pontoon.reproduction.sections.{module}").build()
    return title, build


SECTIONS = {
    "appendix_h": _lazy("appendix_h", "Appendix H: PONTOON on the full-scale example, field by field"),
    "section_4_1_10_1": _lazy("section_4_1_10_1", "Section 4.1.10.1: load-factor events of the experimental example"),
    "moving_load": _lazy("moving_load", "Section 4.1.10.2: the load moved across the 15 units (figures 4.13-4.17)"),
    "chapter3": _lazy("chapter3", "Chapter 3 programs on the Table 1 pontoons (figures 3.4, 3.5)"),
    "clean_solver": _lazy("clean_solver", "The clean solver on the thesis's examples"),
    "mat_arrays": _lazy("mat_arrays", "Mat arrays: the 3 x 5 experiments, the thesis's methods 3.4.3 a-c, the 4 x 15 mat"),
    "errata": _lazy("errata", "Errata: the printed formulas against their exact derivation"),
}
