"""symbolic: what the thesis should have printed, every formula re-derived exactly with sympy.

* :mod:`symbolic.elements`  the four beam elements of chapter 4 (derivation and numeric API);
* :mod:`symbolic.printed`   the printed forms, with their locations;
* :mod:`symbolic.pontoon_code` what PONTOON's formula subroutines compute, read from their text;
* :mod:`symbolic.audit`     derived against printed, item by item: the errata.
"""
