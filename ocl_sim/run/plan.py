"""The plan of a run: where the pantographs start, how long it lasts, what the solver gets.

:func:`plan_run` places the train so that the analysis section sees no start-up transient
(docs/dynamic.md); :func:`pantograph_inputs`, :func:`aerodynamic_ramp_forces_N` and
:func:`dynamic_settings` turn the scenario's train, its speed profile and ``solver`` into the
solver's inputs. The target force
(:func:`ocl_sim.assess.quantities.target_mean_forces_N`) and the tail after the section
(:data:`ocl_sim.post.filters.TAIL_S`) are defined once in the lower stages, which judge the
input with the same numbers.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ocl_sim.assess.acceptance import acceptance_advisories
from ocl_sim.assess.discretisation import discretisation_advisories, window_advisories
from ocl_sim.assess.plausibility import plan_advisories
from ocl_sim.assess.quantities import target_mean_forces_N
from ocl_sim.errors import ModelError
from ocl_sim.model.kinematics import SpeedProfile
from ocl_sim.model.model import Model
from ocl_sim.model.pantograph import pantograph_chain, pantograph_matrices, uplift_force_for_mean
from ocl_sim.post.filters import TAIL_S, settling_steps
from ocl_sim.run.geometry import analysis_section_m, line_spans, longest_contact_element_m
from ocl_sim.solve.settings import DynamicSettings, PantographInput, WindowSettings
from ocl_sim.spec.scenario import Scenario
from ocl_sim.spec.solver import WindowSpec

__all__ = [
    "ADVISORY_RUN_IN_SPANS",
    "END_CLEARANCE_SPANS",
    "MIN_RUN_IN_SPANS",
    "RunPlan",
    "aerodynamic_ramp_forces_N",
    "dynamic_settings",
    "history_margin_steps",
    "pantograph_inputs",
    "plan_run",
    "ramp_distance_m",
]

#: Shortest run-in of every pantograph before the analysis section [spans] (see docs/dynamic.md).
MIN_RUN_IN_SPANS = 3.0
#: Run-in below which a run gets an advisory (clause 8) [spans of the longest span]: on the Annex A
#: stitched line a run-in of 4.5 / 6.5 spans raised the leading pantograph's σ by 4 / 3 %,
#: 11.5 spans left it within 1 % of a line twice as long (docs/validation.md, section 2.3).
ADVISORY_RUN_IN_SPANS = 10.0
#: Clearance of the leading pantograph from the last anchor when the run ends [spans].
END_CLEARANCE_SPANS = 1.0


@dataclass(frozen=True)
class RunPlan:
    """Where the pantographs start and how long the run lasts (see docs/dynamic.md).

    Attributes
    ----------
    speed_m_s
        Train speed [m/s].
    distances_m
        Distance of each pantograph behind the leading one [m].
    leading_x0_m
        Chainage of the leading pantograph at ``t = 0`` [m].
    duration_s
        Simulated time [s].
    section_m
        Analysis section [m].
    run_in_m
        Distance each pantograph runs before the analysis section [m], the ramp included.
    end_clearance_m
        Distance of the leading pantograph from the end of the line when the run stops [m].
    advisories
        Notes on the plan that are not errors (a short run-in, clause 8; a time step too
        coarse for the mesh or for 0–20 Hz,
        :func:`~ocl_sim.assess.discretisation.discretisation_advisories`).
    ramp_distance_m
        Distance of the start from standstill (``operation.speed_profile: {kind: ramp}``) [m];
        0 at constant speed. It ends before the analysis section.
    """

    speed_m_s: float
    distances_m: tuple[float, ...]
    leading_x0_m: float
    duration_s: float
    section_m: tuple[float, float]
    run_in_m: tuple[float, ...]
    end_clearance_m: float
    advisories: tuple[str, ...] = ()
    ramp_distance_m: float = 0.0

    @property
    def x0_m(self) -> tuple[float, ...]:
        """Start chainage of each pantograph [m]."""
        return tuple(self.leading_x0_m - d for d in self.distances_m)

    @property
    def profile(self) -> SpeedProfile:
        """The train's motion (:class:`~ocl_sim.model.kinematics.SpeedProfile`)."""
        return SpeedProfile(self.speed_m_s, self.ramp_distance_m)

    @property
    def full_speed_run_in_m(self) -> tuple[float, ...]:
        """Distance each pantograph runs at full speed before the analysis section [m]."""
        return tuple(r - self.ramp_distance_m for r in self.run_in_m)


def plan_run(model: Model, scenario: Scenario, settings: DynamicSettings | None = None) -> RunPlan:
    """Start positions and duration so that the analysis section sees no start-up transient.

    Default (``operation.start_chainage_m`` not given): the rearmost pantograph starts at the
    middle of the first span, the others ahead of it by the train's spacing. Every pantograph
    must then run at least :data:`MIN_RUN_IN_SPANS` longest spans before the section; the run
    ends :data:`TAIL_S` after the rearmost pantograph left the section, and by then the leading
    one must still be :data:`END_CLEARANCE_SPANS` spans from the end of the line.

    With ``operation.speed_profile: {kind: ramp, distance_m: D}`` the train starts at
    standstill and reaches its speed after ``D`` (:mod:`ocl_sim.model.kinematics`): the ramp
    must end before the leading pantograph reaches the section, the run lasts ``D/V`` longer
    (the lag of the ramp behind a train at constant speed), and the run-in advisory counts the
    run-in at full speed, after the ramp.

    Advisories (not errors): a run-in shorter than :data:`ADVISORY_RUN_IN_SPANS`, a time
    step too coarse for the mesh or for 0–20 Hz
    (:func:`~ocl_sim.assess.discretisation.discretisation_advisories`, with the time step and
    integrator of ``settings``, default the scenario's), and the physical plausibility
    advisories of :func:`ocl_sim.assess.plausibility.plan_advisories` (v/c above 0.7, an
    estimated uplift above the system height, droppers far softer than the wires).

    Raises
    ------
    ModelError
        If the line is too short for that, or the ramp does not end before the section (with
        what to change).
    """
    op = scenario.operation
    v = op.speed_kmh / 3.6
    ramp_m = ramp_distance_m(scenario)
    dist = tuple(float(p.distance_m) for p in op.train)
    d_max = max(dist)
    start, end = analysis_section_m(model, scenario)
    spans = line_spans(model)
    span_max = max(b - a for a, b, _ in spans)
    cws = [w for w in model.wires if w.role == "contact"]
    x_min = min(float(w.x_m[0]) for w in cws)
    x_max = max(float(w.x_m[-1]) for w in cws)
    if op.start_chainage_m is not None:
        lead0 = float(op.start_chainage_m)
    else:
        first = min((s for s in spans if s[0] <= x_min + 1e-6), key=lambda s: s[0])
        lead0 = 0.5 * (first[0] + first[1]) + d_max
    run_in = tuple(start - (lead0 - d) for d in dist)
    if lead0 - d_max < x_min:
        raise ModelError(
            f"operation: the rearmost pantograph would start at {lead0 - d_max:.1f} m, before "
            f"the line begins ({x_min:.1f} m); move operation.start_chainage_m"
        )
    if op.start_chainage_m is None and min(run_in) < MIN_RUN_IN_SPANS * span_max:
        raise ModelError(
            f"the line is too short: the leading pantograph runs only {min(run_in):.0f} m "
            f"before the analysis section, {MIN_RUN_IN_SPANS:g} spans "
            f"({MIN_RUN_IN_SPANS * span_max:.0f} m) are needed; add spans before the section"
        )
    if min(run_in) <= 0.0:
        raise ModelError("operation.start_chainage_m puts a pantograph inside the analysis section")
    if ramp_m >= min(run_in):
        raise ModelError(
            f"operation.speed_profile: the ramp of {ramp_m:g} m ends at {lead0 + ramp_m:.1f} m, "
            f"not before the analysis section begins ({start:.1f} m), where the speed must be "
            f"constant; use a ramp shorter than {min(run_in):.0f} m "
            f"(operation.speed_profile.distance_m) or a later section (more spans before it, or "
            f"an earlier operation.start_chainage_m)"
        )
    duration = (end - (lead0 - d_max)) / v + TAIL_S
    if ramp_m:
        duration += ramp_m / v  # the ramp's lag behind the constant speed (kinematics)
        lead_end = lead0 + float(SpeedProfile(v, ramp_m).distance_m(duration))
    else:
        lead_end = lead0 + v * duration
    clearance = x_max - lead_end
    if clearance < END_CLEARANCE_SPANS * span_max:
        raise ModelError(
            f"the line is too short: when the last pantograph leaves the analysis section the "
            f"leading one is {clearance:.0f} m from the end of the line, at least "
            f"{END_CLEARANCE_SPANS * span_max:.0f} m are needed; add spans after the section"
        )
    advisories = []
    full = min(run_in) - ramp_m
    if full < ADVISORY_RUN_IN_SPANS * span_max:
        after = f" at full speed, after the ramp of {ramp_m:g} m," if ramp_m else ""
        advisories.append(
            f"short run-in: the leading pantograph runs {full:.0f} m "
            f"({full / span_max:.1f} spans of {span_max:g} m){after} before the analysis "
            f"section; clause 8 asks for a section free of start-up transients (measured on "
            f"the Annex A stitched line: +4 % sigma at 4.5 spans, within 1 % from 11.5; "
            f"docs/validation.md 2.3). Check with a longer run-in (more spans before the "
            f"section or an earlier operation.start_chainage_m)"
        )
    s = dynamic_settings(scenario) if settings is None else settings
    advisories += discretisation_advisories(
        v, s.time_step_s, longest_contact_element_m(model), s.hht_alpha
    )
    advisories += window_advisories(s.method, s.window)
    advisories += plan_advisories(model, scenario)
    if scenario.validation.dynamic.kind == "acceptance":
        advisories += acceptance_advisories(scenario)
    return RunPlan(
        speed_m_s=v,
        distances_m=dist,
        leading_x0_m=lead0,
        duration_s=duration,
        section_m=(start, end),
        run_in_m=run_in,
        end_clearance_m=clearance,
        advisories=tuple(advisories),
        ramp_distance_m=ramp_m,
    )


def history_margin_steps(scenario: Scenario, time_step_s: float) -> int:
    """Steps kept beyond ``analysis.history_window_m`` on each side of a history, so that the
    low-pass filter of 9.1 gives within the window the values of the whole record (to
    :data:`~ocl_sim.post.filters.EDGE_TOLERANCE`, :func:`~ocl_sim.post.filters.settling_steps`)."""
    flt = scenario.analysis.filter
    return settling_steps(flt.order, flt.cutoff_Hz, time_step_s, zero_phase=flt.zero_phase)


def ramp_distance_m(scenario: Scenario) -> float:
    """Distance of the start from standstill of ``operation.speed_profile`` [m]; 0 for a
    constant speed (the profile absent or ``{kind: constant}``)."""
    prof = scenario.operation.speed_profile
    return float(prof.distance_m) if prof is not None and prof.kind == "ramp" else 0.0


def _speed_dependent_force_N(scenario: Scenario) -> list[float]:
    """The part of each pantograph's head force that grows with the speed, at full speed [N]:
    ``coefficient_N_h2_km2 · v²`` for ``kind: aerodynamic``, 0 for ``kind: mean`` (whose
    target's uplift stays constant)."""
    v = scenario.operation.speed_kmh
    return [
        float(p.force.coefficient_N_h2_km2 * v**2) if p.force.kind == "aerodynamic" else 0.0
        for p in scenario.operation.train
    ]


def aerodynamic_ramp_forces_N(
    scenario: Scenario, plan: RunPlan, t_s: NDArray[np.float64]
) -> NDArray[np.float64] | None:
    """The aerodynamic force ``c·v(t)²`` at the head of each pantograph during a ramp [N].

    Shape ``(t_s.size, n_pantographs)`` (the solver's ``extra_head_force_N``); ``c·V²`` from
    the end of the ramp on, 0 at standstill. Applied at the head, like the static force in this
    formulation (the roof spring neutral at the working position): its static effect on the
    contact force is the same wherever on the chain it acts (docs/dynamic.md). None at constant
    speed (the force is part of the static head force then, :func:`pantograph_inputs`), and
    where no pantograph has an aerodynamic part (``kind: mean`` only).
    """
    parts = _speed_dependent_force_N(scenario)
    if not plan.ramp_distance_m or not any(parts):
        return None
    ratio = plan.profile.velocity_m_s(t_s) / plan.speed_m_s
    return ratio[:, None] ** 2 * np.array(parts)[None, :]


def pantograph_inputs(
    scenario: Scenario, plan: RunPlan, forces_N: list[float] | None = None
) -> list[PantographInput]:
    """The train as the solver sees it: chain matrices, static head force, start chainage.

    The uplift is :func:`~ocl_sim.model.pantograph.uplift_force_for_mean` of the target force
    (roof spring neutral at the working position, weights part of the static force); at
    standstill the head carries exactly that force. With a ramp (``plan.ramp_distance_m``)
    the train starts at standstill: the uplift is that of the force at ``v = 0`` — the given
    force less its aerodynamic part ``c·V²`` (``static_force_N`` for the target of
    ``kind: aerodynamic``; the whole force for ``kind: mean``) — and
    :func:`aerodynamic_ramp_forces_N` adds ``c·v(t)²`` step by step. Bump stops and friction
    elements of the chain go with it (:mod:`ocl_sim.solve.chain`).
    """
    forces = target_mean_forces_N(scenario) if forces_N is None else forces_N
    if plan.ramp_distance_m:
        forces = [f - a for f, a in zip(forces, _speed_dependent_force_N(scenario), strict=True)]
    out = []
    for tp, f, x0 in zip(scenario.operation.train, forces, plan.x0_m, strict=True):
        spec = scenario.pantographs[tp.pantograph]
        M, C, K = pantograph_matrices(spec)  # a transfer function: its realisation (6.2.4)
        stops, friction = (), None
        if not spec.is_transfer_function:
            chain = pantograph_chain(spec)
            stops = chain.bump_stops
            friction = chain.friction_N if chain.has_friction else None
        out.append(
            PantographInput(
                tp.pantograph,
                M,
                C,
                K,
                uplift_force_for_mean(spec, f),
                x0,
                bump_stops=stops,
                friction_N=friction,
            )
        )
    return out


def dynamic_settings(scenario: Scenario, **overrides: Any) -> DynamicSettings:
    """Solver settings of the scenario (``overrides`` for sensitivity studies)."""
    s = scenario.solver
    kw = dict(
        time_step_s=s.time_step_s,
        contact_stiffness_N_m=s.contact_stiffness_N_m,
        rayleigh_alpha_per_s=s.damping.alpha_per_s,
        rayleigh_beta_s=s.damping.beta_s,
        hht_alpha=s.hht_alpha if s.integrator == "hht" else 0.0,
        rayleigh_on=s.rayleigh_on,
        method=s.method or "direct",
        window=WindowSettings(**(s.window or WindowSpec()).model_dump()),
    )
    kw.update(overrides)
    return DynamicSettings(**kw)
