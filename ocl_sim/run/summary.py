"""``summary.json``: the contract of docs/results.md, built from one run's parts.

:func:`build_summary` puts together the plan and settings of :class:`~ocl_sim.run.prepare.Prepared`,
the clause-9 results, the checks and the result sanity check; it computes nothing of its own.
"""

from __future__ import annotations

from dataclasses import asdict
from typing import Any

import numpy as np

from ocl_sim import __version__
from ocl_sim.assess.checks import check_counts, verdict
from ocl_sim.assess.plausibility import result_sanity_reasons
from ocl_sim.post.filters import filter_info
from ocl_sim.results.contract import (
    Check,
    EquilibriumInfo,
    FilterInfo,
    PantographResult,
    RunInfo,
    SolverSettings,
    Summary,
)
from ocl_sim.results.pantograph_results import ContactWireMovement
from ocl_sim.run.prepare import Prepared
from ocl_sim.solve.equilibrium import Equilibrium
from ocl_sim.spec.files import LoadedScenario, input_sha256

__all__ = ["build_summary", "equilibrium_summary", "solver_summary"]


def equilibrium_summary(eq: Equilibrium) -> EquilibriumInfo:
    """The static state the run starts from: dropper count and the droppers slack at rest.

    A dropper is slack at rest when its given length exceeds the wires' distance
    (``dropper_lengths`` form finding, docs/static.md section 3); each is listed with its
    tension length, span (1-based, as in the tables), chainage and gap.
    """
    d = eq.model.droppers
    gap = np.zeros(d.count) if eq.dropper_gap_m is None else eq.dropper_gap_m
    slack = np.flatnonzero(gap > 0.0)
    names = [tl.name for tl in eq.model.tension_lengths]
    return EquilibriumInfo.model_validate(
        {
            "droppers": int(d.count),
            "slack_at_rest": [
                {
                    "tension_length": names[int(d.tension_length[i])],
                    "span": int(d.span[i]) + 1,
                    "x_m": float(d.x_m[i]),
                    "gap_mm": float(gap[i] * 1e3),
                }
                for i in slack
            ],
        }
    )


def solver_summary(prep: Prepared) -> SolverSettings:
    """``summary.json`` ``solver``: the settings the run used, ``Prepared.settings``.

    Time step, contact stiffness, HHT-α and the Rayleigh extent come from the settings the
    solver got (the scenario's ``solver`` with the overrides of
    :func:`~ocl_sim.run.prepare.prepare`), not from the scenario; ``integrator`` is ``"hht"``
    wherever the settings' α is not 0. The element length is the scenario's: the mesh is
    compiled from it, no override reaches it.
    """
    s, sc = prep.settings, prep.scenario.solver
    return SolverSettings(
        element_length_m=float(sc.element_length_m),
        time_step_s=float(s.time_step_s),
        integrator="hht" if s.hht_alpha != 0.0 else sc.integrator,
        contact_stiffness_N_m=float(s.contact_stiffness_N_m),
        hht_alpha=float(s.hht_alpha),
        rayleigh_on=s.rayleigh_on,
        method=s.method,
        window=asdict(s.window) if s.method == "window" else None,
    )


def build_summary(
    loaded: LoadedScenario,
    prep: Prepared,
    results: list[dict[str, Any]],
    checks: list[dict[str, Any]],
    forces: list[float],
    passes: int,
    contact_wire: dict[str, Any] | None = None,
    prepass_time_step_s: float | None = None,
) -> Summary:
    """The ``summary.json`` of a run: a :class:`~ocl_sim.results.contract.Summary`.

    ``results`` are the ``pantographs`` entries of :func:`~ocl_sim.run.postprocess.postprocess`,
    ``checks`` those of :func:`~ocl_sim.assess.checks.assess`: both validated here against the
    contract (a key missing, renamed or of the wrong type is an error of the run, not a file
    that ``ocl report`` refuses later). ``trustworthy`` / ``untrustworthy_reasons``: the result
    sanity check (:func:`ocl_sim.assess.plausibility.result_sanity_reasons`); with a reason the
    verdicts are ``"untrustworthy"`` (:func:`~ocl_sim.assess.checks.verdict`), never
    ``"pass"``. ``solver``: the settings the run used (:func:`solver_summary`).
    """
    sc = prep.scenario
    reasons = result_sanity_reasons(results, prep.equilibrium.model)
    flt = sc.analysis.filter
    plan = prep.plan
    return Summary(
        scenario=sc.name,
        ocl_sim_version=__version__,
        input_sha256=input_sha256(sc),
        input_files=loaded.input_hashes(),
        speed_kmh=float(sc.operation.speed_kmh),
        filter=FilterInfo.model_validate(
            filter_info(flt.order, flt.cutoff_Hz, flt.zero_phase) | {"kind": flt.kind}
        ),
        analysis_section_m=list(plan.section_m),
        solver=solver_summary(prep),
        run=RunInfo(
            leading_x0_m=plan.leading_x0_m,
            start_x_m=list(plan.x0_m),
            run_in_m=list(plan.run_in_m),
            duration_s=plan.duration_s,
            end_clearance_m=plan.end_clearance_m,
            uplift_force_N=list(forces),
            passes=passes,
            prepass_time_step_s=prepass_time_step_s,
            advisories=list(plan.advisories),
        ),
        equilibrium=equilibrium_summary(prep.equilibrium),
        pantographs=[PantographResult.model_validate(r) for r in results],
        contact_wire=None if contact_wire is None else ContactWireMovement(**contact_wire),
        target=sc.validation.dynamic.kind,
        checks=[Check.model_validate(c) for c in checks],
        **check_counts(checks),
        trustworthy=not reasons,
        untrustworthy_reasons=reasons,
        verdict=verdict(checks, reasons=reasons),
        verdict_strict=verdict(checks, strict=True, reasons=reasons),
    )
