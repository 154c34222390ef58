"""The HTML report of a run: ``report.html`` in every run folder ("Assessment report" for the
acceptance of a line, "Validation report" for the standard's cases).

One self-contained file rendered with Jinja2 from ``templates/report.html``: inline CSS, plots
as inline SVG (:mod:`ocl_sim.report.figures`, drawn by :mod:`ocl_sim.report.plots`), no
external resources and no JavaScript, printable on A4. What it contains and why is described
in ``docs/report.md``.

:func:`render_run_report` is called by :func:`ocl_sim.run.run.run_scenario` inside the atomic
write of the run folder; everything it needs is what the run already computed (the summary,
the time histories, the compiled model and its equilibrium); the static check of clause 7.3
(elasticity curve) is computed here (:func:`ocl_sim.report.static.static_for_report`), the
height of the wire at rest read off the equilibrium (:func:`ocl_sim.solve.design.rest_height`).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from ocl_sim.assess.acceptance import ACCEPTANCE_NOTE
from ocl_sim.assess.checks import shown_decimals
from ocl_sim.model.summary import model_summary
from ocl_sim.report.defects import defects_section
from ocl_sim.report.figures import report_figures
from ocl_sim.report.identity import now_utc, tool_identity
from ocl_sim.report.lateral import lateral_section
from ocl_sim.report.static import static_for_report
from ocl_sim.report.templating import environment
from ocl_sim.report.text import INFORMATIVE_NOTE, report_title
from ocl_sim.results.contract import Check, Summary
from ocl_sim.solve.design import rest_height

__all__ = [
    "MOVEMENT_ROWS",
    "QUANTITY_LABELS",
    "STATISTICS_ROWS",
    "limits_text",
    "render_run_report",
    "report_context",
]

#: Rows of the statistics table: summary key, label, format.
STATISTICS_ROWS = (
    ("mean_N", "mean contact force F<sub>m</sub> [N]", "%.1f"),
    ("median_N", "median contact force [N]", "%.1f"),
    ("std_N", "standard deviation σ [N]", "%.2f"),
    ("std_0_5_N", "σ 0–5 Hz (FFT) [N]", "%.2f"),
    ("std_5_20_N", "σ 5–20 Hz (FFT) [N]", "%.2f"),
    ("std_0_20_N", "σ 0–20 Hz (FFT) [N]", "%.2f"),
    ("max_N", "actual maximum F<sub>max</sub> [N]", "%.1f"),
    ("min_N", "actual minimum F<sub>min</sub> [N]", "%.1f"),
    ("stat_max_N", "statistical maximum F<sub>m</sub> + 3σ [N]", "%.1f"),
    ("stat_min_N", "statistical minimum F<sub>m</sub> − 3σ [N]", "%.1f"),
    ("skewness", "skewness [–]", "%.3f"),
    ("excess_kurtosis", "excess kurtosis [–]", "%.3f"),
    ("contact_loss_pct", "contact loss, 0–20 Hz force [%]", "%.2f"),
    ("contact_loss_unfiltered_pct", "contact loss, unfiltered force (informative) [%]", "%.2f"),
    ("contact_point_range_mm", "range of the contact point, longest span [mm]", "%.1f"),
    ("max_uplift_support_mm", "maximum uplift at a support [mm]", "%.1f"),
)

#: Rows of the movements of clause 9.4 (shown where the summary has them): key, label, format.
#: The downward movement of the contact wire (9.3) is one for the run: ``Summary.contact_wire``.
MOVEMENT_ROWS = (
    ("max_contact_point_upward_mm", "maximum upward movement of the contact point [mm]", "%.1f"),
    ("max_contact_point_upward_x_m", "… at chainage [m]", "%.1f"),
)

#: Readable names of the quantities of the checks.
QUANTITY_LABELS = {
    "mean_force_N": "mean contact force F<sub>m</sub> [N]",
    "sigma_N": "standard deviation σ [N]",
    "sigma_0_5Hz_N": "σ 0–5 Hz [N]",
    "sigma_5_20Hz_N": "σ 5–20 Hz [N]",
    "sigma_0_20Hz_N": "σ 0–20 Hz [N]",
    "max_force_N": "actual maximum F<sub>max</sub> [N]",
    "min_force_N": "actual minimum F<sub>min</sub> [N]",
    "contact_point_range_mm": "range of the contact point [mm]",
    "max_uplift_support_mm": "maximum uplift at a support [mm]",
    "max_uplift_mm": "maximum uplift at a support [mm]",
    "contact_loss_pct": "contact loss [%]",
    "stat_min_force_N": "statistical minimum F<sub>m</sub> − 3σ [N]",
    "contact_wire_position": "contact wire position (pre-sag) [mm]",
    "elasticity": "elasticity [mm/N]",
    "dropper_length": "dropper length [m]",
}


# -- the report --------------------------------------------------------------------------------
def _wire_rows(wires, ms) -> list[dict[str, Any]]:
    """The wires' table of the model section (tension, mass, wave speed)."""
    n_cw = wires.contact.count
    wire_rows = [
        {
            "role": "contact wire" + (f" (×{n_cw})" if n_cw > 1 else ""),
            "tension_N": wires.contact.tension_N,
            "mass_kg_m": wires.contact.mass_per_length_kg_m,
            "wave_m_s": ms.waves.contact_wave_speed_m_s,
        },
        {
            "role": "messenger wire",
            "tension_N": wires.messenger.tension_N,
            "mass_kg_m": wires.messenger.mass_per_length_kg_m,
            "wave_m_s": ms.waves.messenger_wave_speed_m_s,
        },
    ]
    if wires.stitch is not None:
        wire_rows.append(
            {
                "role": "stitch wire",
                "tension_N": wires.stitch.tension_N,
                "mass_kg_m": wires.stitch.mass_per_length_kg_m,
                "wave_m_s": ms.waves.stitch_wave_speed_m_s,
            }
        )
    return wire_rows


def _model_section(scenario, model, summary: Summary) -> dict[str, Any]:
    ms = model_summary(model, scenario)
    if scenario.catenary is None:
        wire_rows = [
            {
                "role": "rigid rail (profile and contact wire as one beam)",
                "tension_N": 0.0,
                "mass_kg_m": model.wires[0].mass_per_length_kg_m,
                "wave_m_s": None,
            }
        ]
    else:
        wire_rows = _wire_rows(scenario.catenary.wires, ms)
    tls = []
    for tl in model.tension_lengths:
        lengths = np.asarray(tl.span_length_m, dtype=float)
        distinct = sorted({round(float(v), 3) for v in lengths})
        tls.append(
            {
                "name": tl.name,
                "spans": int(lengths.size),
                "length_m": float(lengths.sum()),
                "start_m": float(tl.span_start_m[0]) if lengths.size else float("nan"),
                "span_lengths": ", ".join(f"{v:g}" for v in distinct),
            }
        )
    forces = summary.run.uplift_force_N
    train = []
    for i, tp in enumerate(scenario.operation.train):
        spec = scenario.pantographs[tp.pantograph]
        f = tp.force
        target = (
            f"mean {f.mean_contact_force_N:g} N"
            if f.kind == "mean"
            else f"{f.static_force_N:g} N + {f.coefficient_N_h2_km2:g}·v²"
        )
        train.append(
            {
                "index": i + 1,
                "key": tp.pantograph,
                "name": spec.name,
                "stages": (
                    len(spec.stages) if spec.stages is not None else "transfer function (6.2.4)"
                ),
                "distance_m": tp.distance_m,
                "force": target,
                "uplift_N": forces[i] if i < len(forces) else None,
            }
        )
    return {
        "catenary_name": scenario.line_name,
        "rigid_rail": scenario.catenary is None,
        "counts": ms,
        "wires": wire_rows,
        "tension_lengths": tls,
        "train": train,
        "waves": ms.waves,
        "speed_kmh": scenario.operation.speed_kmh,
        "warning": ms.lines()[3] if len(ms.lines()) > 3 else None,
    }


def report_context(
    summary: Summary,
    series,
    scenario,
    model,
    static: dict | None = None,
    static_note: str = "",
    date: str | None = None,
    rest: tuple | None = None,
) -> dict[str, Any]:
    """Everything ``templates/report.html`` shows (plain data and inline SVG strings).

    ``rest``: ``(x_m, height_m)`` of the contact wire at rest, drawn under the contact-point
    height (:func:`ocl_sim.solve.design.rest_height`); None draws none.

    ``summary`` is handed to the template as it is (``s.pantographs``, ``p[key]`` for the keys of
    :data:`STATISTICS_ROWS`: Jinja reads attributes); the rows of the checks table are dicts,
    a check's fields with its label, limits and print format, made here in one place.
    """
    check_rows = []
    for c in summary.checks:
        check_rows.append(
            {
                **c.model_dump(),
                "label": QUANTITY_LABELS.get(c.quantity, c.quantity),
                "limits": limits_text(c),
                "shown_format": f"%.{shown_decimals(c)}f",
                "rounded_only": c.passed and not c.passed_strict,
                "informative": c.informative,
            }
        )
    static_rows = []
    if static is not None:
        for c in static.get("checks", []):
            static_rows.append({**c, "label": QUANTITY_LABELS.get(c["quantity"], c["quantity"])})
    tables = sorted({c.clause for c in summary.checks})
    if summary.target == "acceptance":  # one source for all: its clauses are in the table
        tables = ["acceptance values of EN 50367 as quoted by our sources, informative"]
    target = scenario.validation.dynamic
    plots = report_figures(summary, series, scenario, static, model=model, rest=rest)
    return {
        "title": report_title(summary.target),
        "summary": summary,
        "scenario": scenario,
        "description": scenario.description or "",
        "tool": tool_identity(),
        "date": date or now_utc(),
        "model": _model_section(scenario, model, summary),
        "solver": scenario.solver,
        "filter": summary.filter,
        "bands": scenario.analysis.bands,
        "section_kind": scenario.analysis.section.kind,
        "plots": plots,
        "passing": plots["passing"],
        "clearance": plots["clearance"],
        "statistics_rows": STATISTICS_ROWS,
        "movement_rows": _movement_rows(summary),
        "contact_wire": summary.contact_wire,
        "span_tables": _span_tables(summary),
        "section_tables": _section_tables(summary),
        "informative": [c for c in check_rows if c["informative"]],
        "informative_note": INFORMATIVE_NOTE,
        "acceptance_note": ACCEPTANCE_NOTE,
        "checks": check_rows,
        "checks_passed": summary.checks_passed,
        "checks_passed_strict": summary.checks_passed_strict,
        "verdict_strict": summary.verdict_strict,
        "rounded_only": [c for c in check_rows if c["rounded_only"]],
        "check_clauses": tables,
        "target": target,
        "static": static,
        "static_note": static_note,
        "static_rows": static_rows,
        "static_passed": sum(1 for c in static_rows if c["passed"]),
        "verdict": summary.verdict,
        "failed": [c for c in check_rows if not c["passed"]],
    }


def _movement_rows(summary: Summary) -> list[tuple[str, list[Any], str]]:
    """The rows of :data:`MOVEMENT_ROWS` that some pantograph has: label, values, format."""
    rows = []
    for key, label, spec in MOVEMENT_ROWS:
        values = [getattr(p, key) for p in summary.pantographs]
        if any(v is not None for v in values):
            rows.append((label, values, spec))
    return rows


def _span_tables(summary: Summary) -> list[dict[str, Any]]:
    """Per pantograph with statistics per span: its index and rows (``x_start_m``, …)."""
    out = []
    for p in summary.pantographs:
        if p.spans:
            out.append({"index": p.index, "rows": [s.model_dump() for s in p.spans]})
    return out


def _section_tables(summary: Summary) -> list[dict[str, Any]]:
    """Per pantograph whose analysis section covers more than one section of the line: its
    index and the statistics per section (``name``, ``x_start_m``, …)."""
    return [
        {"index": p.index, "rows": [s.model_dump() for s in p.sections]}
        for p in summary.pantographs
        if len(p.sections) > 1
    ]


def limits_text(c: Check) -> str:
    """The range of a check as the report prints it: ``31.9 to 34.8``, ``≤ 0``, ``143``.

    Limits of the validation tables print as the tables give them; the computed limits of the
    acceptance checks (``informative``: 0.3·F_m, the mean-force law) to four significant digits.
    """
    lo, hi = c.lower, c.upper
    f = ".4g" if c.informative else "g"
    if c.quantity == "contact_loss_pct" and lo is not None and lo == hi:
        return f"≤ {hi:{f}}"
    if lo is None and hi is not None:
        return f"≤ {hi:{f}}"
    if c.quantity == "stat_min_force_N" and hi is None and lo is not None:
        return f"> {lo:{f}}"  # F_m − 3σ > 0: the acceptance check is strict
    if hi is None and lo is not None:
        return f"≥ {lo:{f}}"
    if lo == hi:
        return f"{lo:{f}}"
    return f"{lo:{f}} to {hi:{f}}"


def render_run_report(
    loaded,
    prep,
    summary: Summary,
    series,
    date: str | None = None,
    rerendered: bool = False,
) -> str:
    """Render ``report.html`` of a run.

    Parameters
    ----------
    loaded
        The :class:`~ocl_sim.spec.files.LoadedScenario` that was run.
    prep
        The run's :class:`~ocl_sim.run.prepare.Prepared` (compiled model and equilibrium).
    summary
        The run's ``summary.json``.
    series
        The run's :class:`~ocl_sim.results.timeseries.TimeSeries`.
    date
        Date printed in the header (default: now, UTC).
    rerendered
        The report is rendered again from a run folder (``ocl report``), not by the run: the
        header says so beside the version that computed the results.
    """
    scenario = loaded.scenario
    static, note = static_for_report(scenario, prep.equilibrium)
    rest = rest_height(prep.equilibrium)
    ctx = report_context(
        summary,
        series,
        scenario,
        prep.equilibrium.model,
        static=static,
        static_note=note,
        date=date,
        rest=rest,
    )
    ctx["rerendered"] = rerendered
    ctx["defects"] = defects_section(prep.equilibrium.model)  # catenary.defects
    ctx["lateral"] = lateral_section(scenario)  # scenario.track, staggers
    return environment().get_template("report.html").render(**ctx)
