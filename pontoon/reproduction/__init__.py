"""``pontoon reproduce``: rerun every example the thesis text allows and write a side-by-side report.

The report is built from independent sections (``pontoon.reproduction.sections``); each one runs
its example through the golden data, the legacy ports, the originals (where their compiler or
emulator is installed) and the clean solver, and returns a :class:`~.report.Section`.
:mod:`.report` writes the whole report (Markdown, HTML, PNG, CSV, summary.json) at once.
"""
