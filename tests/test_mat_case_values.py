"""pontoon.io.mat_case: values the reader carries that tests/test_mat_case.py's case leaves
degenerate: an override given as [later, earlier] module (the pair is unordered), two load
tables on one module (they add), at = [row, column] on a mat of 2 rows x 4 columns (row-major,
module (r - 1) x columns + c), a point load's y and a pitch moment (not compared there).
Expected values are placed by hand from the module docstring's numbering."""
from __future__ import annotations

import numpy as np

from pontoon.io.inputs import load_case

CASE = """[mat]
rows = 2
columns = 4
[module]
length = 0.6
breadth = 0.28
height = 0.2
draft = 0.03
[connection.row]
kind = "hinged"
[connection.column]
kind = "hinged"
[[connections]]
modules = [7, 3]
kind = "rigid"
[[loads.module]]
at = [2, 3]
force = 10.0
pitch_moment = 0.25
[[loads.module]]
module = 7
force = 5.5
[[loads.point]]
at = [1, 4]
x = -0.2
y = 0.07
force = 3.0
"""


def test_an_unordered_override_summed_loads_and_row_major_at(tmp_path):
    p = tmp_path / "mat.toml"
    p.write_text(CASE)
    mat, _ = load_case(p)
    # at = [2, 3]: module (2 - 1) x 4 + 3 = 7, the same as module = 7: the forces add
    want = np.zeros(8)
    want[6] = 15.5
    np.testing.assert_array_equal(mat.loads.force, want)
    want[6] = 0.25
    np.testing.assert_array_equal(mat.loads.pitch_moment, want)
    # at = [1, 4]: module 4 (0-based 3)
    assert mat.loads.point_module.tolist() == [3]
    assert (list(mat.loads.point_x), list(mat.loads.point_y)) == ([-0.2], [0.07])
    # modules 3 and 7 are column neighbours (rows 1 and 2, column 3): that connector is rigid
    pairs = list(zip(mat.edges.a.tolist(), mat.edges.b.tolist()))
    k = pairs.index((2, 6))
    assert mat.edges.kind[k] == 2                 # Kind.RIGID
    assert [int(mat.edges.kind[i]) for i in range(len(pairs)) if i != k] == [0] * (len(pairs) - 1)


def test_the_same_pair_in_either_order_is_an_override_given_twice(tmp_path):
    import pytest

    from pontoon.errors import ValidationError
    p = tmp_path / "mat.toml"
    p.write_text(CASE.replace('[[loads.module]]', '[[connections]]\nmodules = [3, 7]\n'
                              'kind = "hinged"\n[[loads.module]]', 1))
    with pytest.raises(ValidationError) as err:
        load_case(p)
    assert str(err.value) == "connections[2].modules = [3, 7]: is overridden twice"


def test_the_mat_check_states_its_moment_residual_relative_to_the_load_times_the_mat_s_size():
    """solve_mat.checks: a 1 x 2 hinged mat (L = 0.6, b = 0.28, no gap: centres x = 0.3, 0.9,
    y = 0.14; size = max(0.9 + 0.6, 0.14 + 0.28) = 1.5) under F = 20 on module 1, its answer
    with module 1's pitch raised by 1e-4: the moments about y then miss B_1 1e-4, and the check
    states that over F x size (B_1 = A d GM_L, eq 3.42, from the mat's own hydrostatics)."""
    from pontoon.commands.solve_mat import checks
    from pontoon.model import Module
    from pontoon.model.mat import Mat, MatConnection
    from pontoon.model.mat_loads import MatLoads
    from pontoon.solver import solve
    mat = Mat.grid(1, 2, Module(0.6, 0.28, 0.2, 0.03), MatConnection("hinged"), MatConnection("hinged"),
                   loads=MatLoads(2, force=[20.0, 0.0]))
    result = solve(mat)
    lines, ok = checks(mat, result)
    assert ok and lines[0].endswith("relative (ok)")
    result.final.pitch = result.final.pitch + [1e-4, 0.0]
    lines, ok = checks(mat, result)
    B = mat.hydrostatics()[1][0]
    assert not ok
    assert lines[0] == (f"check equilibrium (force, moments about y and x): worst "
                        f"{B * 1e-4 / (20.0 * 1.5):.2e} relative (FAILED)")


def test_the_mat_check_states_its_roll_moment_residual_relative_to_the_load_times_the_mat_s_size():
    """The same 1 x 2 mat and load, its answer with module 1's roll raised by 1e-4: the moments
    about x then miss C_1 1e-4, C_1 = rho g L b d GM_T (eqs 3.40 and 3.44, GM_T = d/2 + b^2/(12 d)
    - D/2, by hand), and the check states that over F x size, size 1.5 as above (sample B's
    survivor solve_mat.py:59, the roll term's scale * size as scale / size)."""
    from pontoon.commands.solve_mat import checks
    from pontoon.model import Module
    from pontoon.model.mat import Mat, MatConnection
    from pontoon.model.mat_loads import MatLoads
    from pontoon.solver import solve
    mat = Mat.grid(1, 2, Module(0.6, 0.28, 0.2, 0.03), MatConnection("hinged"), MatConnection("hinged"),
                   loads=MatLoads(2, force=[20.0, 0.0]))
    result = solve(mat)
    result.final.roll = result.final.roll + [1e-4, 0.0]
    lines, ok = checks(mat, result)
    L, b, D, d = 0.6, 0.28, 0.2, 0.03
    C = mat.water.weight_density * L * b * d * (d / 2 + b ** 2 / (12 * d) - D / 2)
    assert not ok
    assert lines[0] == (f"check equilibrium (force, moments about y and x): worst "
                        f"{C * 1e-4 / (20.0 * 1.5):.2e} relative (FAILED)")
