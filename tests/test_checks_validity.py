"""pontoon.checks.validity's warnings read back against hand computations (docs/method.md
section 10): rigidly joined modules under the same uniform load heave together by
q / (rho g b) (a free body floating level: no slope), so every module breaks the same limit and
the warning names at most NAMED = 5 of them and counts the rest."""
from __future__ import annotations

import numpy as np
import pytest

from pontoon.checks.validity import SMALL_ANGLE, _modules, validity_warnings
from pontoon.model import Connection, Loads, Module, Structure, Water
from pontoon.solver import solve

RHO, G, L, B, H, D = 1000.0, 9.81, 2.0, 1.0, 0.5, 0.2


def _level(n: int, q: float) -> Structure:
    return Structure.uniform(Module(L, B, H, D), n, Connection.rigid(),
                             Loads(n, uniform=np.full(n, q)), Water(RHO, G))


def test_module_lists_name_at_most_five_and_count_the_rest():
    assert _modules(np.array([2]), "leaves", "leave") == "module 3 leaves"
    assert _modules(np.arange(5), "leaves", "leave") == "modules 1, 2, 3, 4, 5 leave"
    assert _modules(np.arange(6), "leaves", "leave") == "modules 1, 2, 3, 4, 5 and 1 more leave"
    assert _modules(np.array([0, 3, 4, 6, 7, 8, 9, 11]), "rotates", "rotate") == \
        "modules 1, 4, 5, 7, 8 and 3 more rotate"


@pytest.mark.parametrize("n", [1, 8])
def test_a_level_heave_beyond_the_freeboard_is_one_deck_warning_naming_every_module(n):
    q = 3200.0                                        # N/m: heave q / (rho g b) = 0.3262 m
    heave = q / (RHO * G * B)
    assert heave > H - D
    st = _level(n, q)
    warnings = validity_warnings(st, solve(st))
    assert len(warnings) == 1, warnings                # level: no slope, no module rises
    names = "module 1 submerges its" if n == 1 else "modules 1, 2, 3, 4, 5 and 3 more submerge their"
    assert warnings[0].startswith(f"warning: {names} deck: module ")
    assert f"sinks {heave:.4g}, more than its freeboard (height - draft) {H - D:.4g}" in warnings[0]
    # just below the freeboard: no warning; without the depths: the deck is not checked
    below = _level(n, 0.99 * (H - D) * RHO * G * B)
    assert validity_warnings(below, solve(below)) == []
    assert validity_warnings(st, solve(st), depths=False) == []


def test_an_uplift_beyond_the_draft_is_one_warning_and_a_tilt_beyond_0_1_rad_another():
    # one free module, its centre force upward: it rises F / (rho g L b)
    F = -1.2 * D * RHO * G * L * B
    st = Structure.uniform(Module(L, B, H, D), 1, Connection.rigid(),
                           Loads(1, centre_forces=np.array([F])), Water(RHO, G))
    (w,) = validity_warnings(st, solve(st))
    assert w.startswith("warning: module 1 leaves the water: module 1 rises ")
    assert f"rises {1.2 * D:.4g}, more than its draft {D:.4g}" in w
    # a pure pitch moment M on one module: theta = M / (rho g L b d GM_L) (eqs 3.3-3.5:
    # GM_L = d/2 + L^2/(12 d) - D/2); its ends move by theta L/2 = 0.15 m, inside draft and
    # freeboard, so only the slope is warned of
    gm = D / 2 + L**2 / (12 * D) - H / 2
    M = 1.5 * SMALL_ANGLE * RHO * G * L * B * D * gm
    st = Structure.uniform(Module(L, B, H, D), 1, Connection.rigid(),
                           Loads(1, centre_moments=np.array([M])), Water(RHO, G))
    (w,) = validity_warnings(st, solve(st))
    assert w.startswith("warning: module 1 rotates beyond the small-angle limit 0.1 rad: "
                        f"module 1 reaches a slope of {1.5 * SMALL_ANGLE:.4g} rad")


@pytest.mark.parametrize("length", [0.5, 2.0, 12.0])
def test_a_beam_span_s_largest_slope_is_found_at_its_inflection_point(monkeypatch, length):
    """A cubic span with level ends (s0 = s1 = 0) and a drop c L between them: z(t) = c L (3t^2 -
    2t^3), slope 6 c t (1 - t), whose largest value 1.5 c is at the inflection point t = 1/2,
    not at either end (hand computation).  With c = 0.08 the ends' slopes are 0 and the middle's
    0.12 > SMALL_ANGLE: the warning names the module and 0.12."""
    from pontoon.checks import validity
    from pontoon.model.shape import ModuleShapes

    c = 0.08
    one = np.ones(1)
    shapes = ModuleShapes(x0=0 * one, x1=length * one, z0=0 * one, z1=c * length * one,
                          s0=0 * one, s1=0 * one, share=one)
    monkeypatch.setattr(validity, "module_shapes", lambda structure, result: shapes)
    st = _level(1, 0.0)
    warnings = validity_warnings(st, result=None, depths=False)
    assert warnings == [f"warning: module 1 rotates beyond the small-angle limit {SMALL_ANGLE} rad: "
                        f"module 1 reaches a slope of {1.5 * c:.4g} rad (docs/method.md section 10)"]


def test_each_warning_names_the_module_that_breaks_its_own_limit_most(monkeypatch):
    """Three modules of different draft and height (drafts 0.1, 0.3, 0.2, freeboards 0.2, 0.2,
    0.4; the tests above use identical modules, where the module that rises most is the one
    that breaks its draft most; session-7 degenerate-data sweep), straight spans of length 1
    with ends (z0, z1), downward positive: (-0.15, 0), (-0.32, 0.28), (0.45, 0.40).  By hand:
    modules 1 and 2 rise beyond their drafts by 0.05 and 0.02, so module 1 is named though 2
    rises more; modules 2 and 3 sink beyond their freeboards by 0.08 and 0.05, so module 2 is
    named though 3 sinks more; slopes 0.15, 0.6, -0.05: modules 1 and 2 rotate, 2 the most."""
    from pontoon.checks import validity
    from pontoon.model.shape import ModuleShapes

    z0, z1 = np.array([-0.15, -0.32, 0.45]), np.array([0.0, 0.28, 0.40])
    shapes = ModuleShapes(x0=np.array([0.0, 1.0, 2.0]), x1=np.array([1.0, 2.0, 3.0]), z0=z0, z1=z1,
                          s0=z1 - z0, s1=z1 - z0, share=np.ones(3))
    monkeypatch.setattr(validity, "module_shapes", lambda structure, result: shapes)
    mods = [Module(1.0, 1.0, h, d) for h, d in ((0.3, 0.1), (0.5, 0.3), (0.6, 0.2))]
    st = Structure(mods, [Connection.rigid()] * 2, Loads(3), Water(RHO, G))
    tail = "(the model keeps the waterplane; its answer is not valid there)"
    assert validity_warnings(st, result=None) == [
        f"warning: modules 1, 2 leave the water: module 1 rises 0.15, more than its draft 0.1 {tail}",
        "warning: modules 2, 3 submerge their deck: module 2 sinks 0.28, more than its freeboard "
        f"(height - draft) 0.2 {tail}",
        f"warning: modules 1, 2 rotate beyond the small-angle limit {SMALL_ANGLE} rad: module 2 "
        "reaches a slope of 0.6 rad (docs/method.md section 10)"]
