"""Element derivations (one module per element kind) and the numeric API for the solver.

* :mod:`symbolic.elements.pinned_pinned`, ``builtin_builtin``, ``pinned_builtin``,
  ``builtin_pinned``: each opens with its source and holds its ``DEFINITION`` (ansatz and dofs);
* :mod:`symbolic.elements.derive`: shape functions, A, B, P, fixed-end forces, transitions, exact;
* :mod:`symbolic.elements.api`: ``element_matrices`` and ``assembly_increment``, numeric, with
  ``coefficients='derived' | 'printed'``; the docstring there states the dof order and signs.
"""
from symbolic.elements.api import ElementFunction, assembly_increment, element_matrices, side_by_side
from symbolic.elements.derive import (bending_matrix, fixed_end_forces, foundation_matrix,
                                      load_vector, member_end_load_terms, shape_functions,
                                      stiffness_matrix, transition)
from symbolic.ends import Ends

__all__ = ["Ends", "ElementFunction", "element_matrices", "assembly_increment", "side_by_side",
           "shape_functions",
           "bending_matrix", "foundation_matrix", "load_vector", "fixed_end_forces",
           "member_end_load_terms", "stiffness_matrix", "transition"]
