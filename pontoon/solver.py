"""One entry point: ``solve(structure, formulation, coefficients)`` -> pontoon.model.results.Result.

Linear connections (hinged, elastic, rigid) take one banded solve; hinged-rigid joints follow
the event-driven load path (pontoon.path.loadpath) in either formulation.
"""
from __future__ import annotations

import numpy as np

from pontoon.formulations.beams import BeamModules
from pontoon.errors import ValidationError
from pontoon.model.chain import joint_connections, joint_modes
from pontoon.path.loadpath import Path, load_path, rule_notes
from pontoon.model import Kind, Structure
from pontoon.model.results import MatResult, MatState, Result, State
from pontoon.formulations.mat_statics import connector_forces
from pontoon.formulations.rigid_mat import RigidMat
from pontoon.formulations.rigid import RigidModules
from pontoon.model.states import FREE
from pontoon.model.mat import Mat

FORMULATIONS = ("rigid-modules", "beams")
COEFFICIENTS = ("printed", "derived")
PATHS = ("auto", "fast", "full")
#: what ``path='auto'`` takes on a structure with a hinged-rigid joint; 'full' lets
#: benchmarks/compare_paths.py run a whole ``pontoon reproduce`` on the full path
AUTO = "fast"

def build(structure: Structure, formulation: str = "rigid-modules",
          coefficients: str = "derived"):
    """The formulation object (RigidModules or BeamModules) for ``structure``."""
    if formulation not in FORMULATIONS:
        raise ValidationError("formulation", formulation, f"must be one of {FORMULATIONS}")
    if coefficients not in COEFFICIENTS:
        raise ValidationError("coefficients", coefficients, f"must be one of {COEFFICIENTS}")
    if formulation == "rigid-modules":
        return RigidModules(structure)
    return BeamModules(structure, coefficients)


def solve(structure: Structure, formulation: str = "rigid-modules", coefficients: str = "derived",
          keep_steps: bool = True, max_events: int | None = None,
          rules: str = "physical", progress=None, path: str = "auto") -> Result:
    """Solve ``structure`` from load factor 0 to 1; see pontoon.path.loadpath for the events.

    A pontoon.model.mat.Mat gives a pontoon.model.results.MatResult (rigid modules only).

    ``rules='pontoon'`` (beam formulation only) follows PONTOON's own event rules instead
    (pontoon.path.pontoon_rules: chord rotations, unlocking on them, its tolerances): for comparison
    with the program, not for design.  ``progress(events, load_factor)``, if given, is called
    as the load path advances (pontoon.path.loadpath.Progress).

    ``path='fast'`` follows the load by local updates (pontoon.path.fast: the same events and
    end state as the full path, to round-off, at a cost per event that does not grow with the
    structure) wherever the formulation supports it; printed beam coefficients (their global
    matrix depends on the order of past events) take the full path; a mat takes its own fast
    path (pontoon.path.mat_fast, not the default there: see ``solve_mat``).  ``path='full'`` re-solves the whole structure at every increment
    (pontoon.path.loadpath).  ``path='auto'`` (the default) is 'fast' wherever the structure
    has a hinged-rigid joint (without one the path is a single banded solve, the full path's);
    the fast path runs its kernels compiled (numba) where that pays (from 200 joints, or once
    they are loaded, or once interpreting has cost this process as much as loading them) and
    interpreted otherwise: the same source and the same result bit for bit, without loading
    numba (pontoon.path.interpreted.compiled_pays); beams below COMPILED_FROM joints take the
    full path (measured slower interpreted on every case; ``_fast_or``).  The paths' human-readable
    outputs are the same bytes (pontoon.io.report, docs/user-guide.md)."""
    if path not in PATHS:
        raise ValidationError("path", path, f"must be one of {PATHS}")
    if isinstance(structure, Mat):
        return solve_mat(structure, formulation, keep_steps, max_events, rules, progress, path)
    model = build(structure, formulation, coefficients)
    if rules == "pontoon":
        if formulation != "beams":
            raise ValidationError("rules", rules, "'pontoon' applies to the beam formulation only")
        from pontoon.path.pontoon_rules import pontoon_path
        result = to_result(model, pontoon_path(model), formulation, coefficients, held_rule=False)
        result.notes.append("PONTOON's event rules (chord rotations; quirks 3, 4, 11, 12): "
                            "chord_rotation is the rotation these rules compare with the lock "
                            "angles (PONTOON's T(I), appendix G line 176)")
        return result
    if rules != "physical":
        raise ValidationError("rules", rules, "must be 'physical' or 'pontoon'")
    follow = _fast_or(load_path, model, path == "auto") if _wants_fast(path, structure) \
        else load_path
    steps = follow(model, keep_steps=keep_steps, max_events=max_events, progress=progress)
    return to_result(model, steps, formulation, coefficients)


def _wants_fast(path: str, structure: Structure) -> bool:
    """'fast', or 'auto' on a structure with a hinged-rigid joint (without one the path is a
    single solve, which the full path does at no extra cost)."""
    if path != "auto":
        return path == "fast"
    return AUTO == "fast" and any(c.kind == Kind.HINGED_RIGID for c in structure.connections)


def _fast_or(full, model, auto: bool = False):
    """The fast path where ``model`` supports it, else ``full``; ``auto``: also ``full`` for
    beams below COMPILED_FROM slots, where the fast path's kernels would run interpreted
    (pontoon.path.interpreted): their windows' band LU in Python was 1.5-6x slower than the full
    path's LAPACK solves on every golden beams case, and in ``pontoon reproduce``
    (benchmarks/README.md).  The choice depends on the structure alone, never on what the
    process ran before (compiled_pays' loaded kernels and rent): for beams the two paths agree
    only to round-off, so a choice by history made the same case's JSON differ in its last
    digits between a fresh process and a test run (the conformance suite's regeneration)."""
    from pontoon.path.fast import fast_load_path, supports
    if not supports(model):
        return full
    if auto and isinstance(model, BeamModules):
        from pontoon.path.interpreted import COMPILED_FROM
        if model.slots.size < COMPILED_FROM:
            return full
    return fast_load_path


def to_result(model, path: Path, formulation: str, coefficients: str,
              held_rule: bool = True) -> Result:
    """The Result of ``path``; ``held_rule``: label a locked joint whose stop pulls 'held'
    (the physical path's rule, pontoon.path.loadpath._resolve; PONTOON's rules have none)."""
    states = [state_of(model, s) for s in path.steps]
    connection = joint_connections(model.structure)
    hr = connection == "hinged-rigid"
    for s in states:
        s.connection = connection
        if held_rule:
            pull = s.states * s.moment
            s.held = hr & (pull < -1e-9 * max(np.abs(s.moment).max(initial=0.0), 1e-300))
    held = joint_modes(model.structure, np.zeros(model.n + 1, int), model.slots)[0] != FREE
    rot = np.zeros(model.n + 1)
    prev_rot, prev_states = np.zeros(model.n + 1), np.zeros(model.n + 1, int)
    for s in states:       # ROTN.Z: increments of the rotation while the joint was locked
        locked = held | (prev_states != 0)
        rot = rot + np.where(locked, s.rotation - prev_rot, 0.0)
        s.dof_rotation = rot
        prev_rot, prev_states = s.rotation, s.states
    heave = pitch = None
    notes = []
    if isinstance(model, RigidModules):
        sol = model.unpack(path.final.vector, path.final.mu)
        heave, pitch = sol.z, sol.theta
        coefficients = "n/a"
        notes.append("rigid modules: the element coefficients do not apply")
    elif model.structure.gap:
        notes.append(f"beams: the gap {model.structure.gap} between modules is not modelled")
    notes += rule_notes(path)
    return Result(formulation, coefficients, path.events, states, path.solves,
                  model.structure.symmetric_half, heave, pitch, notes)


def state_of(model, step) -> State:
    n = model.n
    if isinstance(model, RigidModules):
        sol = model.unpack(step.vector, step.mu)
        slope = np.zeros((n + 1, 2))
        slope[1:, 0], slope[:-1, 1] = sol.theta, sol.theta
        return State(step.load_factor, step.states, sol.w, slope, step.phi, step.mu,
                     np.stack([sol.shear[:, 0], -sol.shear[:, 1]], 1), sol.moment, model.half)
    sol = model.unpack(step.vector, step.mu, step.phi)
    return State(step.load_factor, step.states, sol.y, sol.slope, step.phi, step.mu,
                 sol.forces[:, [0, 2]], sol.forces[:, [1, 3]], model.half,
                 chord_rotation=getattr(step, "chord", None))


def solve_mat(mat: Mat, formulation: str = "rigid-modules", keep_steps: bool = True,
              max_events: int | None = None, rules: str = "physical",
              progress=None, path: str = "auto") -> MatResult:
    """The load path of a mat of rigid modules (pontoon.formulations.rigid_mat); at every
    reported state the connector moments are the minimum-norm choice with the displacements
    (pontoon.formulations.mat_statics), flagged where locked loops leave them indeterminate.
    ``path``: pontoon.path.mat_fast.mat_load_path ('fast': a factorization kept across events,
    'full' and 'auto': one per solve)."""
    if formulation != "rigid-modules":
        raise ValidationError("formulation", formulation,
                              "a mat is solved with 'rigid-modules' (the beam formulation is for chains)")
    if rules != "physical":
        raise ValidationError("rules", rules, "a mat follows the 'physical' rules only")
    if path not in PATHS:
        raise ValidationError("path", path, f"must be one of {PATHS}")
    from pontoon.path.mat_fast import mat_load_path
    model, path = mat_load_path(mat, path, keep_steps, max_events, progress)
    steps = [mat_state(model, s) for s in _changed(path.steps)]
    e = mat.edges
    notes = list(mat.notes)
    if steps[-1].indeterminate:
        notes.append(f"{int((~steps[-1].determined).sum())} connector moments are statically "
                     "indeterminate (locked loops): the minimum-norm choice is reported; "
                     "resultants across cuts are unique")
    return MatResult(formulation, path.events, steps, path.solves, mat.row, mat.column,
                     e.a, e.b, e.direction, notes)


def _changed(steps: list) -> list:
    """The steps after which some slot changed state, and the last: an event at which every
    critical slot kept its state (a locked loop's moments re-chosen, RigidMat.keep_first) is no
    event of the result."""
    out, before = [], np.zeros_like(steps[0].states)
    for k, s in enumerate(steps):
        if k == len(steps) - 1 or not np.array_equal(s.states, before):
            out.append(s)
            before = s.states
    return out


def mat_state(model: RigidMat, step) -> MatState:
    """The MatState of one load-path step, its moments the minimum-norm choice."""
    sol = model.unpack(step.vector, step.mu)
    u = step.vector[:3 * model.n]
    mode, comp = model.slots.modes(step.states)
    moment, shear, determined, _ = connector_forces(model, u, mode, comp, step.load_factor)
    return MatState(step.load_factor, step.states, sol.heave, sol.pitch, sol.roll, sol.rotation,
                    moment, shear, determined)
