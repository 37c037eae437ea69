"""Golden numbers transcribed from the thesis text "Articulations in floating arrays".

Golden values come only from the thesis text (../shared/seed/articulations-in-floating-arrays.txt);
each data file here names the thesis lines it was transcribed from and keeps the printed text
beside the parsed value.  See golden/README.md.

- :mod:`golden.appendix_h`: Appendix H, PONTOON's printed output (300 fields), its input header,
  a parser for pont.out reports and the digit-by-digit comparison.
- :mod:`golden.section_4_1_10_1`: the load-factor events of section 4.1.10.1.
- :mod:`golden.section_4_1_10_2`: the printed facts of the full-size example (Appendix H's case).
- :mod:`golden.tables`: the pontoon parameters of Tables 1-4.
"""
from golden import appendix_h, section_4_1_10_1, section_4_1_10_2, tables

__all__ = ["appendix_h", "section_4_1_10_1", "section_4_1_10_2", "tables"]
