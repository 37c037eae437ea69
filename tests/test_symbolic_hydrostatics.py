"""symbolic.hydrostatics read against itself where the physics ties its parts (thesis 3.3.1,
3.4.1): the waterplane-integral matrix of a rectangle centred under G is diagonal, its entries
the heave, pitch and roll stiffnesses; each rotational stiffness is rho g V GM; and Table 1's
module by hand (0.6 x 0.28 x 0.2 m at draft 0.03 m in fresh water, kgf: g = 1)."""
from __future__ import annotations

import sympy as sp

from symbolic import hydrostatics as H

TABLE_1 = {H.rho: 1000, H.g: 1, H.L: sp.Rational(6, 10), H.b: sp.Rational(28, 100),
           H.D: sp.Rational(2, 10), H.d: sp.Rational(3, 100)}


def test_the_waterplane_matrix_is_diagonal_with_heave_pitch_and_roll():
    K3 = H.stiffness_matrix(3)
    want = sp.diag(H.heave_stiffness(), H.pitch_stiffness(), H.roll_stiffness())
    assert (K3 - want).applyfunc(sp.simplify) == sp.zeros(3, 3)
    assert H.stiffness_matrix() == K3[:2, :2]


def test_each_rotational_stiffness_is_rho_g_v_gm():
    V = H.volume()
    assert sp.simplify(V - H.L * H.b * H.d) == 0
    assert sp.simplify(H.rho * H.g * V * H.metacentric_height_longitudinal() - H.pitch_stiffness()) == 0
    assert sp.simplify(H.rho * H.g * V * H.metacentric_height_transverse() - H.roll_stiffness()) == 0


def test_table_1_module_by_hand():
    # V = 0.6 * 0.28 * 0.03 = 0.00504 m^3; A = 1000 * 0.6 * 0.28 = 168 kgf/m
    assert H.volume().subs(TABLE_1) == sp.Rational(504, 100000)
    assert H.heave_stiffness().subs(TABLE_1) == 168
    # GM_l = 0.015 + 0.36/0.36 - 0.1 = 0.915 m; GM_t = 0.015 + 0.0784/0.36 - 0.1 = 0.13277... m
    assert H.metacentric_height_longitudinal().subs(TABLE_1) == sp.Rational(915, 1000)
    assert H.metacentric_height_transverse().subs(TABLE_1) == \
        sp.Rational(15, 1000) + sp.Rational(784, 3600) - sp.Rational(1, 10)
