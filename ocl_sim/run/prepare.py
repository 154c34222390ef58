"""Compile → static equilibrium → plan, and one dynamic passage of the train.

:func:`prepare` does everything before the time integration once; :func:`simulate_scenario`
runs one passage with given head forces (:mod:`ocl_sim.run.mean_force` repeats it until the
mean contact force meets its target). The :class:`Prepared` carries the solver settings
actually used, so that ``summary.json`` reports those (:func:`ocl_sim.run.summary.build_summary`),
also where ``prepare(scenario, **setting_overrides)`` changed them.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, replace
from typing import Any

import numpy as np

from ocl_sim.errors import ModelError, SolverError
from ocl_sim.model.compile import compile_model
from ocl_sim.model.options import apply_dynamic_options
from ocl_sim.run.geometry import probe_points, support_points
from ocl_sim.run.plan import (
    RunPlan,
    aerodynamic_ramp_forces_N,
    dynamic_settings,
    history_margin_steps,
    pantograph_inputs,
    plan_run,
)
from ocl_sim.solve.banded import ColumnCacheFullError
from ocl_sim.solve.dynamic import Simulation, simulate, step_times_s
from ocl_sim.solve.equilibrium import Equilibrium, solve_equilibrium
from ocl_sim.solve.settings import DynamicSettings
from ocl_sim.spec.scenario import Scenario

__all__ = ["Prepared", "prepare", "simulate_scenario"]


@dataclass
class Prepared:
    """A compiled scenario ready to run.

    Attributes
    ----------
    scenario
        The scenario as loaded.
    equilibrium
        Static equilibrium of the compiled model (the model with its dynamic options).
    plan
        Start positions, duration and advisories (:func:`~ocl_sim.run.plan.plan_run`).
    settings
        The solver settings of the run: the scenario's ``solver`` with the overrides given to
        :func:`prepare` (what ``summary.json`` reports).
    supports, probes
        Points whose displacement the solver records, ``(name, wire, x_m)``.
    """

    scenario: Scenario
    equilibrium: Equilibrium
    plan: RunPlan
    settings: DynamicSettings
    supports: list[tuple[str, int, float]]
    probes: list[tuple[str, int, float]]


def prepare(scenario: Scenario, **setting_overrides: Any) -> Prepared:
    """Compile the model, solve the static equilibrium and plan the run.

    ``setting_overrides``: fields of :class:`~ocl_sim.solve.dynamic.DynamicSettings` that
    replace the scenario's (sensitivity studies); they go into ``Prepared.settings`` and into
    the plan's advisories.
    """
    model = compile_model(scenario)
    try:
        eq = solve_equilibrium(model)
    except (RuntimeError, ValueError) as exc:
        raise ModelError(f"static equilibrium: {exc}") from exc
    eq = replace(eq, model=apply_dynamic_options(eq.model, scenario))
    settings = dynamic_settings(scenario, **setting_overrides)
    plan = plan_run(eq.model, scenario, settings)
    return Prepared(
        scenario=scenario,
        equilibrium=eq,
        plan=plan,
        settings=settings,
        supports=support_points(eq.model),
        probes=probe_points(eq.model, scenario),
    )


def simulate_scenario(
    prep: Prepared,
    forces_N: list[float] | None = None,
    progress: Callable[[float], None] | None = None,
    keep_system: bool = False,
) -> Simulation:
    """One passage of the train with the given head forces (default: the targets).

    At constant speed the solver moves the train at ``plan.speed_m_s`` with constant head
    forces (the path of every run without ``operation.speed_profile``); with a ramp it gets
    the positions of :attr:`RunPlan.profile` and the aerodynamic force ``c·v(t)²`` per step
    (:func:`~ocl_sim.run.plan.aerodynamic_ramp_forces_N`).

    Raises
    ------
    SolverError
        Also for a numerical failure inside the solver (a singular small system, an
        overflow), with what to change.
    """
    eq, plan = prep.equilibrium, prep.plan
    motion = {}
    if plan.ramp_distance_m:
        t = step_times_s(plan.duration_s, prep.settings.time_step_s)
        motion = dict(
            travel_m=plan.profile.distance_m,
            extra_head_force_N=aerodynamic_ramp_forces_N(prep.scenario, plan, t),
        )
    try:
        return simulate(
            eq.model,
            eq.dropper_reference_tension_N,
            eq.w_m,
            pantograph_inputs(prep.scenario, prep.plan, forces_N),
            prep.plan.speed_m_s,
            prep.plan.duration_s,
            prep.settings,
            support_points=prep.supports,
            probes=prep.probes,
            section_m=prep.plan.section_m,
            record_droppers=prep.scenario.analysis.dropper_histories,
            history_window_m=prep.scenario.analysis.history_window_m,
            history_margin_steps=history_margin_steps(prep.scenario, prep.settings.time_step_s),
            steady_arm_force_N=eq.steady_arm_force_N,
            progress=progress,
            keep_system=keep_system,
            **motion,
        )
    except ColumnCacheFullError as exc:
        raise SolverError(
            f"{exc}: the contact force lifts the contact wire off so many droppers at once that "
            "the solver cannot hold them; check operation.train[].force (Table 3: 143-169 N) "
            "and the dropper and wire data"
        ) from exc
    except (np.linalg.LinAlgError, FloatingPointError, OverflowError) as exc:
        raise SolverError(
            f"numerical failure in the dynamic solver ({exc}); reduce solver.time_step_s or "
            "solver.contact_stiffness_N_m, or check the pantograph and line data"
        ) from exc
