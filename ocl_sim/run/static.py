"""One static run end to end (``ocl static``): equilibrium, design outputs, Table 1 checks.

Solves the initial equilibrium of the scenario's line once, writes the design outputs of any
line along its analysis section (:mod:`ocl_sim.assess.design_outputs`) and, where
``validation.static`` names a reference table, the checks of clause 7.3 against Table 1
(:func:`~ocl_sim.assess.static_check.run_static_check`). docs/static.md §10.
"""

from __future__ import annotations

from ocl_sim.assess.design_outputs import design_force, design_outputs
from ocl_sim.assess.static_check import run_static_check, solve_line
from ocl_sim.run.geometry import analysis_section_m
from ocl_sim.spec.scenario import Scenario

__all__ = ["run_static"]


def run_static(scenario: Scenario) -> dict:
    """The content of ``static.json`` for a validated scenario.

    Parameters
    ----------
    scenario
        A validated scenario, with or without ``validation.static``.

    Returns
    -------
    dict
        With a reference table: the result of
        :func:`~ocl_sim.assess.static_check.run_static_check` (``checks``, ``verdict``
        ``"pass"``/``"fail"``) and ``table``; without one: ``scenario``, ``force_N``, ``table``
        ``None``, ``checks`` empty and ``verdict`` ``"none"`` (not assessed). Both with the
        design outputs of :func:`~ocl_sim.assess.design_outputs.design_outputs` (``droppers``,
        ``rest_height``, ``elasticity``, ``spans``).

    Raises
    ------
    ModelError
        If the line or its analysis section does not fit (e.g. spans that do not match the
        reference table).
    SolverError
        If the equilibrium or the static uplift cannot be solved.
    """
    eq = solve_line(scenario)
    section = analysis_section_m(eq.model, scenario)
    target = scenario.validation.static
    table = None if target is None else target.table
    if target is not None:
        result = run_static_check(scenario, equilibrium=eq) | {"table": table}
    else:
        force_N, _ = design_force(None)
        result = {
            "scenario": scenario.name,
            "force_N": force_N,
            "table": None,
            "checks": [],
            "verdict": "none",
        }
    return result | design_outputs(eq, section, table=table)
