"""The static check of the overhead contact line model (EN 50318:2018, 7.3, Table 1).

``run_static_check(scenario)`` compiles the line, solves the initial equilibrium and the static
uplift, and compares one span (the middle span of a uniform line, or the spans the scenario
names) with a reference table (A.2, A.3, A.4 or B.46) using the tolerances of Table 1. Every
number from the standard comes from :mod:`ocl_sim.standards.static_tables`. The design outputs
that ``ocl static`` writes for every line, with or without a table, are
:mod:`ocl_sim.assess.design_outputs`.
"""

from __future__ import annotations

import numpy as np

from ocl_sim.errors import ModelError, SolverError
from ocl_sim.model.compile import compile_model
from ocl_sim.solve.equilibrium import Equilibrium, solve_equilibrium
from ocl_sim.solve.static import SpanPoint, SpanStatics, span_statics
from ocl_sim.spec.scenario import Scenario
from ocl_sim.standards.static_tables import (
    StaticPoint,
    StaticSpan,
    elasticity_tolerance_mm_N,
    static_reference,
    static_tolerances,
)

__all__ = ["POSITION_MATCH_M", "run_static_check", "solve_line", "statics_result"]

#: A computed point and a reference point are the same point if this close [m] (the tables
#: print positions to the millimetre).
POSITION_MATCH_M = 5e-3
#: Round-off allowance when comparing a deviation with its tolerance.
_ROUNDING = 1e-9


def _checked_spans(scenario: Scenario, model) -> tuple[str, list[int]]:
    target = scenario.validation.static
    if target.spans:
        names = {r.tension_length for r in target.spans}
        if len(names) != 1:
            raise ModelError("validation.static.spans must all lie in one tension length")
        return names.pop(), sorted(r.span - 1 for r in target.spans)
    tl = model.tension_lengths[0]
    if scenario.catenary.uniform is None:
        raise ModelError("validation.static.spans: name the span(s) to check of this line")
    return tl.name, [tl.span_length_m.size // 2]


def statics_result(
    scenario_name: str, force_N: float, tension_length: str, first_span: int, res: SpanStatics
) -> dict:
    """The JSON-able description of solved span statics, without checks.

    ``scenario``, ``force_N``, ``span`` (``tension_length``, ``index`` from 1 of
    ``first_span``, ``start_m``, ``length_m``), ``points`` and ``elasticity_curve`` as in
    :func:`run_static_check`, which adds ``checks`` and ``verdict``; the report's elasticity
    without a reference table shows the same fields.
    """
    return {
        "scenario": scenario_name,
        "force_N": force_N,
        "span": {
            "tension_length": tension_length,
            "index": first_span + 1,
            "start_m": res.start_m,
            "length_m": res.length_m,
        },
        "points": [
            {
                "kind": p.kind,
                "index": p.index,
                "cw": p.cw,
                "x_m": p.x_m,
                "presag_mm": p.presag_mm,
                "elasticity_mm_N": p.elasticity_mm_N,
                "dropper_length_m": p.dropper_length_m,
            }
            for p in res.points
        ],
        "elasticity_curve": [[float(x), float(e)] for x, e in res.curve],
    }


def _check(quantity: str, x_m: float, value: float, ref: float, tol: float, text: str) -> dict:
    return {
        "quantity": quantity,
        "x_m": x_m,
        "value": value,
        "reference": ref,
        "tolerance": text,
        "passed": bool(abs(value - ref) <= tol + _ROUNDING),
        "clause": "7.3, Table 1",
    }


def _span_checks(points: list[SpanPoint], ref: StaticSpan, table: str) -> list[dict]:
    if len(points) != len(ref.points):
        raise ModelError(
            f"the checked span has {len(points) - 2} droppers, Table {table} has "
            f"{len(ref.points) - 2}"
        )
    tol = static_tolerances()
    x0 = points[0].x_m
    out = []
    for p, r in zip(points, ref.points, strict=True):
        _match(p, r, x0, table)
        if r.presag_mm is not None:
            out.append(
                _check(
                    "contact_wire_position",
                    p.x_m,
                    p.presag_mm,
                    r.presag_mm,
                    tol.contact_wire_position_mm,
                    f"±{tol.contact_wire_position_mm:g} mm",
                )
            )
        e_tol = elasticity_tolerance_mm_N(r.elasticity_mm_N)
        out.append(
            _check(
                "elasticity",
                p.x_m,
                p.elasticity_mm_N,
                r.elasticity_mm_N,
                e_tol,
                f"±{e_tol:.3g} mm/N",
            )
        )
        if r.dropper_length_m is not None and p.dropper_length_m is not None:
            out.append(
                _check(
                    "dropper_length",
                    p.x_m,
                    p.dropper_length_m,
                    r.dropper_length_m,
                    1e-3 * tol.dropper_length_mm,
                    f"±{tol.dropper_length_mm:g} mm",
                )
            )
    return out


def _match(p: SpanPoint, r: StaticPoint, x0: float, table: str) -> None:
    if p.kind == "support" and not r.is_support:
        raise ModelError(f"a support at {p.x_m:.3f} m is dropper {r.label} in Table {table}")
    if abs((p.x_m - x0) - r.x_m) > POSITION_MATCH_M:
        raise ModelError(
            f"the point at {p.x_m - x0:.3f} m of the span is at {r.x_m:.3f} m in Table {table}"
        )
    if r.contact_wire is not None and p.cw is not None and r.contact_wire != p.cw:
        raise ModelError(
            f"dropper at {r.x_m} m is on contact wire {r.contact_wire} in Table {table}"
        )


def solve_line(scenario: Scenario) -> Equilibrium:
    """Compile the scenario's line and solve its initial equilibrium (7.3, Annex B.1).

    Raises
    ------
    ModelError
        If the data the form finding needs are missing.
    SolverError
        If the equilibrium cannot be solved (e.g. a dropper in compression).
    """
    try:
        return solve_equilibrium(compile_model(scenario))
    except ValueError as exc:
        raise ModelError(f"static equilibrium of {scenario.name}: {exc}") from exc
    except (RuntimeError, np.linalg.LinAlgError) as exc:
        raise SolverError(f"static solve of {scenario.name}: {exc}") from exc


def run_static_check(scenario: Scenario, equilibrium: Equilibrium | None = None) -> dict:
    """Static check of clause 7.3 against Table 1 and the scenario's reference table.

    Parameters
    ----------
    scenario
        A validated scenario with ``validation.static`` set.
    equilibrium
        The initial equilibrium of the scenario's model (:func:`solve_line`); solved here
        where not given.

    Returns
    -------
    dict
        JSON-able: ``scenario``, ``force_N``, ``span`` (``tension_length``, ``index`` from 1,
        ``start_m``, ``length_m``), ``points`` (supports and droppers with ``x_m`` from the
        span's left support, ``presag_mm``, ``elasticity_mm_N``, ``dropper_length_m``),
        ``elasticity_curve`` (``[x_m, elasticity_mm_N]`` every 0.5 m or finer), ``checks``
        (``quantity``, ``x_m``, ``value``, ``reference``, ``tolerance``, ``passed``,
        ``clause``) and ``verdict`` (``"pass"`` if every check passes). With several spans
        named, ``span`` describes the stretch from the first to the last, and every span's
        points (both its supports included) follow in order. Where the table prescribes the
        uplift instead of the force (Table B.46, 100 mm), ``force_N`` is the mean of the forces
        found at the points.

    Raises
    ------
    ModelError
        If the scenario has no static target or its spans do not match the table.
    SolverError
        If the equilibrium or the uplift cannot be solved.
    """
    target = scenario.validation.static
    if target is None:
        raise ModelError(
            "validation.static is not set, expected a reference table (A.2, A.3, A.4 or B.46)"
        )
    ref = static_reference(target.table)
    eq = solve_line(scenario) if equilibrium is None else equilibrium
    model = eq.model
    tl_name, spans = _checked_spans(scenario, model)
    if len(ref.spans) not in (1, len(spans)):
        raise ModelError(
            f"Table {target.table} has {len(ref.spans)} spans, validation.static.spans names "
            f"{len(spans)}"
        )
    try:
        res = span_statics(
            model,
            tl_name,
            spans,
            force_N=ref.force_N,
            uplift_m=None if ref.uplift_mm is None else 1e-3 * ref.uplift_mm,
            equilibrium=eq,
        )
    except ValueError as exc:
        raise ModelError(f"static check of {scenario.name}: {exc}") from exc
    except (RuntimeError, np.linalg.LinAlgError) as exc:
        raise SolverError(f"static solve of {scenario.name}: {exc}") from exc
    checks: list[dict] = []
    for k, s in enumerate(spans):
        pts = [p for p in res.points if p.span == s]
        checks += _span_checks(pts, ref.spans[k if len(ref.spans) > 1 else 0], target.table)
    forces = [p.force_N for p in res.points]
    force = ref.force_N if ref.force_N is not None else sum(forces) / len(forces)
    return {
        **statics_result(scenario.name, float(force), tl_name, spans[0], res),
        "checks": checks,
        "verdict": "pass" if all(c["passed"] for c in checks) else "fail",
    }
