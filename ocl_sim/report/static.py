"""The static check of clause 7.3 in the results: the static check's own results folder
(``static.json`` and ``static.html``, ``ocl static``: the design outputs of any line and, with a
reference table, the checks of Table 1) and the static result shown in a run's report
(:func:`static_for_report`)."""

from __future__ import annotations

import datetime as dt
import json
from pathlib import Path

import numpy as np

from ocl_sim import __version__
from ocl_sim.assess.static_check import run_static_check, statics_result
from ocl_sim.errors import OclError
from ocl_sim.model.compile import compile_model
from ocl_sim.report.plots import elasticity_svg
from ocl_sim.report.static_plots import rest_height_svg, section_elasticity_svg
from ocl_sim.report.templating import environment
from ocl_sim.results.atomic import atomic_folder
from ocl_sim.solve.equilibrium import Equilibrium, solve_equilibrium
from ocl_sim.solve.static import span_statics
from ocl_sim.spec.scenario import Scenario

__all__ = [
    "DEFAULT_ELASTICITY_FORCE_N",
    "render_static_html",
    "static_for_report",
    "static_table_text",
    "write_static_results",
]

#: Force of the elasticity curve where the scenario names no static reference table [N]
#: (the force of Tables A.2–A.4).
DEFAULT_ELASTICITY_FORCE_N = 200.0


def render_static_html(result: dict, table: str | None) -> str:
    """Render ``static.html`` from ``static.json``'s content (:mod:`ocl_sim.run.static`).

    The checks of Table 1 and the checked span's points where a reference table was named;
    the design outputs (dropper schedule, rest height, elasticity along the analysis section
    and the spans' uniformity) where the result has them (docs/static.md §10).
    """
    references = [
        (c["x_m"], c["reference"]) for c in result["checks"] if c["quantity"] == "elasticity"
    ]
    plot = None
    if "points" in result:
        plot = elasticity_svg(result["elasticity_curve"], result["points"], references or None)
    design = {}
    if "elasticity" in result:
        section = result["elasticity"]["section_m"]
        design = {
            "rest_plot": rest_height_svg(result["rest_height"], result["droppers"], section),
            "section_plot": section_elasticity_svg(result["elasticity"], result["spans"]),
        }
    return (
        environment()
        .get_template("static.html")
        .render(
            result=result,
            table=table or "—",
            plot=plot,
            design=design,
            passed=sum(1 for c in result["checks"] if c["passed"]),
            tool=f"ocl-sim {__version__}",
            date=dt.datetime.now(dt.UTC).strftime("%Y-%m-%d %H:%M UTC"),
        )
    )


def write_static_results(result: dict, table: str | None, output_dir: Path) -> Path:
    """Write ``output_dir/<scenario>/static.json`` and ``static.html`` atomically.

    Returns
    -------
    Path
        The scenario's results folder.
    """
    final = output_dir / result["scenario"]
    html = render_static_html(result, table)
    with atomic_folder(final) as work:
        (work / "static.json").write_text(json.dumps(result, indent=2) + "\n", encoding="utf-8")
        (work / "static.html").write_text(html, encoding="utf-8")
    return final


def static_table_text(result: dict) -> str:
    """The static result as plain text for the terminal: the checks of Table 1 (where a
    reference table was named) and the design outputs' summary per span."""
    lines = []
    if result["checks"]:
        lines += [
            f"{result['scenario']}: static check (7.3, Table 1), force {result['force_N']:.0f} N, "
            f"span {result['span']['index']} of {result['span']['tension_length']}",
            f"{'quantity':<22}{'x [m]':>9}{'value':>10}{'reference':>11}  {'tolerance':<22}result",
        ]
        for c in result["checks"]:
            lines.append(
                f"{c['quantity']:<22}{c['x_m']:>9.3f}{c['value']:>10.4g}{c['reference']:>11.4g}  "
                f"{c['tolerance']:<22}{'pass' if c['passed'] else 'FAIL'}"
            )
    if "spans" in result:
        lines += _design_text(result)
    if result["checks"]:
        passed = sum(1 for c in result["checks"] if c["passed"])
        lines.append(
            f"verdict: {result['verdict'].upper()} ({passed}/{len(result['checks'])} passed)"
        )
    else:
        lines.append("verdict: NOT ASSESSED (no reference table: validation.static is not set)")
    return "\n".join(lines)


def _design_text(result: dict) -> list[str]:
    e = result["elasticity"]
    load = f"{e['force_N']:.0f} N" if e["force_N"] is not None else f"{1e3 * e['uplift_m']:g} mm"
    lines = [
        f"{result['scenario']}: {len(result['droppers'])} droppers; elasticity at {load} along "
        f"the analysis section {e['section_m'][0]:.1f}–{e['section_m'][1]:.1f} m",
        f"{'tension length':<16}{'span':>5}{'from [m]':>10}{'to [m]':>10}{'e_max [mm/N]':>14}"
        f"{'e_min [mm/N]':>14}{'uniformity [%]':>16}",
    ]
    for s in result["spans"]:
        lines.append(
            f"{s['tension_length']:<16}{s['span']:>5}{s['x_start_m']:>10.2f}"
            f"{s['x_end_m']:>10.2f}{s['elasticity_max_mm_N']:>14.4f}"
            f"{s['elasticity_min_mm_N']:>14.4f}{s['uniformity_pct']:>16.1f}"
        )
    return lines


def static_for_report(
    scenario: Scenario, equilibrium: Equilibrium | None = None
) -> tuple[dict | None, str]:
    """The static check (7.3) shown in the report, and a sentence saying what it is.

    With ``validation.static`` set: :func:`ocl_sim.assess.static_check.run_static_check` (the
    checks against the reference table). Otherwise the elasticity of the middle span of the first
    tension length at :data:`DEFAULT_ELASTICITY_FORCE_N` (no checks). ``None`` where neither
    can be computed (the reason is in the sentence).

    ``equilibrium``: a solved equilibrium of the scenario's model (the run's,
    ``Prepared.equilibrium``), used for the elasticity without a reference table; solved here
    where not given. The check against a reference table always compiles and solves its own
    (:func:`~ocl_sim.assess.static_check.run_static_check` takes no equilibrium).
    """
    target = scenario.validation.static
    if target is not None:
        try:
            result = run_static_check(scenario)
        except OclError as exc:
            return None, f"The static check against Table {target.table} failed to run: {exc}"
        result["table"] = target.table
        return result, (
            f"Static check of clause 7.3 against Table {target.table} with the tolerances of "
            "Table 1."
        )
    try:
        if equilibrium is None:
            equilibrium = solve_equilibrium(compile_model(scenario))
        model = equilibrium.model
        tl = model.tension_lengths[0]
        span = int(tl.span_length_m.size // 2)
        res = span_statics(
            model,
            tl.name,
            [span],
            force_N=DEFAULT_ELASTICITY_FORCE_N,
            equilibrium=equilibrium,
        )
    except (OclError, ValueError, RuntimeError, np.linalg.LinAlgError) as exc:
        return None, f"The elasticity could not be computed: {exc}"
    result = statics_result(scenario.name, DEFAULT_ELASTICITY_FORCE_N, tl.name, span, res) | {
        "checks": [],
        "verdict": "none",
        "table": None,
    }
    return result, (
        "The scenario names no static reference table: elasticity of span "
        f"{span + 1} of tension length {tl.name} at {DEFAULT_ELASTICITY_FORCE_N:g} N, "
        "without checks."
    )
