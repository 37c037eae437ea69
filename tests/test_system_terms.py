"""pontoon.formulations.system's conditional terms with entries the formulations' fixed data never
combine (session 7, degenerate-data sweep): an entry under two conditions that hold apart, a
duplicate entry summed, parts of different condition widths concatenated, a condition array
broadcast along a block's leading axis, a banded evaluation off the diagonal, the default
right-hand side.  Expected matrices written by hand from the Terms docstring (an entry is present
while every one of its conditions holds; duplicates summed).
"""
import numpy as np

from pontoon.formulations.system import (ALWAYS, BUILT_IN, IF_FREE, IF_LOCKED, IF_SPRING,
                                         SystemTerms, Terms)
from pontoon.model.states import FREE, LOCKED, SPRING

SHAPE = (3, 3)


def _terms() -> Terms:
    return Terms.concat([
        Terms.of(0, 0, 2.0, SHAPE),                                          # always
        Terms.of(0, 0, 1.0, SHAPE, [(0, IF_FREE)]),                          # summed with it
        Terms.of(1, 1, 3.0, SHAPE, [(1, BUILT_IN), (2, IF_FREE)]),           # both required
        Terms.of(2, 2, 5.0, SHAPE, [(2, IF_LOCKED)]),
        Terms.of(1, 0, 7.0, SHAPE, [(0, IF_SPRING)]),
    ])


def test_an_entry_is_present_while_every_one_of_its_conditions_holds():
    t = _terms()
    assert t.slot.shape == (5, 2) and t.shape == SHAPE
    assert t.slot[0].tolist() == [-1, -1] and t.mask[0].tolist() == [ALWAYS, ALWAYS]
    cases = {
        (FREE, LOCKED, FREE): [[3, 0, 0], [0, 3, 0], [0, 0, 0]],
        (SPRING, FREE, LOCKED): [[2, 0, 0], [7, 0, 0], [0, 0, 5]],
        (FREE, SPRING, LOCKED): [[3, 0, 0], [0, 0, 0], [0, 0, 5]],    # 1 built in, 2 not free
        (LOCKED, FREE, FREE): [[2, 0, 0], [0, 0, 0], [0, 0, 0]],      # 2 free, 1 not built in
    }
    for mode, expected in cases.items():
        np.testing.assert_array_equal(t.matrix(np.array(mode)).toarray(), expected, err_msg=str(mode))
        np.testing.assert_array_equal(t.active(np.array(mode)),
                                      [True, mode[0] == FREE, mode[1] != FREE and mode[2] == FREE,
                                       mode[2] == LOCKED, mode[0] == SPRING])


def test_a_condition_array_conditions_each_row_of_a_block_on_its_own_slot():
    t = Terms.of([[0, 0], [2, 2]], [[0, 1], [0, 1]], [[1.0, 2.0], [3.0, 4.0]], SHAPE,
                 [(np.array([0, 2]), IF_LOCKED)])
    assert t.slot[:, 0].tolist() == [0, 0, 2, 2]
    np.testing.assert_array_equal(t.matrix(np.array([LOCKED, FREE, FREE])).toarray(),
                                  [[1, 2, 0], [0, 0, 0], [0, 0, 0]])
    np.testing.assert_array_equal(t.matrix(np.array([FREE, FREE, LOCKED])).toarray(),
                                  [[0, 0, 0], [0, 0, 0], [3, 4, 0]])


def test_a_conditional_vector_sums_its_repeated_entries():
    v = Terms.vector([0, 2, 0], [1.0, 2.0, 4.0], 3, [(1, IF_FREE)])
    np.testing.assert_array_equal(v.dense_vector(np.array([LOCKED, FREE, LOCKED])), [5, 0, 2])
    np.testing.assert_array_equal(v.dense_vector(np.array([FREE, LOCKED, FREE])), [0, 0, 0])


def test_an_evaluated_banded_system_stores_and_solves_its_off_diagonal_entries():
    """A tridiagonal 3 x 3 under band (1, 2) (lower 1, upper 2: not equal, so that the two are not
    confused; the top row stays empty): banded[2 + i - j, j] = A[i, j]; solved for the
    default right-hand side (the whole load) x = A^-1 b by hand: A = [[2, 1, 0], [1, 3, 1],
    [0, 1, 2]], b = (3, 5, 3) gives x = (1, 1, 1); phi = phi_map x + phi0, counted solves."""
    A = Terms.of([0, 0, 1, 1, 1, 2, 2], [0, 1, 0, 1, 2, 1, 2], [2.0, 1, 1, 3, 1, 1, 2], SHAPE)
    b = Terms.vector([0, 1, 2], [3.0, 5.0, 3.0], 3)
    phi = Terms.of([0, 1], [0, 2], [1.0, -2.0], (2, 3))
    phi0 = Terms.vector([1], [0.5], 2)
    zero = Terms.vector([], [], 3)
    st = SystemTerms(A, b, phi, phi0, phi, phi0, Terms.of([0], [1], [4.0], (1, 3)),
                     Terms.vector([], [], 1), band=(1, 2), name="hand")
    ls = st.evaluate(np.array([FREE, FREE, FREE]))
    np.testing.assert_array_equal(ls.banded, [[0, 0, 0], [0, 1, 1], [2, 3, 2], [1, 1, 0]])
    np.testing.assert_allclose(ls.solve(), [1, 1, 1], rtol=1e-15)
    inc = ls.increment()
    assert ls.solves == 2
    np.testing.assert_allclose(inc.phi, [1.0, -1.5], rtol=1e-15)
    np.testing.assert_allclose(inc.vector, [4.0], rtol=1e-15)
    np.testing.assert_allclose(ls.solve(np.array([2.0, 0.0, -2.0])), [1.0, 0.0, -1.0], atol=1e-15)
    assert zero.dense_vector(np.zeros(3, int)).tolist() == [0, 0, 0]
