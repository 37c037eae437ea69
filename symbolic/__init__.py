"""symbolic: what the thesis should have printed, every formula re-derived exactly with sympy.

* :mod:`symbolic.elements`      the four beam elements of chapter 4, one module each (derivation),
  and the numeric API for the solver (``element_matrices``, ``assembly_increment``, switch
  ``coefficients='derived' | 'printed'``);
* :mod:`symbolic.element_code`  the same matrices generated as sympy-free numpy code
  (``python -m symbolic.codegen``);
* :mod:`symbolic.hydrostatics`  the hydrostatic stiffnesses of chapter 3 from first principles;
* :mod:`symbolic.constraints`   the constraint insertion of chapter 3 (thesis procedure, Fortran
  COND, plain elimination) and the modified matrices 3.27, 3.28, 3.33, 3.39;
* :mod:`symbolic.printed`       the printed forms with their locations (PONTOON lines, Fortran
  statements, equations of chapters 3 and 4);
* :mod:`symbolic.pontoon_code`  what PONTOON's formula subroutines compute, read from their text;
* :mod:`symbolic.audit`         derived against printed, item by item, classified: the errata
  (``pontoon audit``, docs/errata.md);
* :mod:`symbolic.effect`        the effect of each code erratum, measured on the legacy port.
"""
