"""Write the static check's results folder: ``static.json`` and ``static.html`` (clause 7.3)."""

import datetime as dt
import json
from pathlib import Path

from ocl_sim import __version__
from ocl_sim.report.plots import elasticity_svg
from ocl_sim.report.templating import environment
from ocl_sim.results.atomic import atomic_folder


def render_static_html(result: dict, table: str | None) -> str:
    """Render ``static.html`` from a static-check result (see ``ocl_sim.assess.static_check``)."""
    references = [
        (c["x_m"], c["reference"]) for c in result["checks"] if c["quantity"] == "elasticity"
    ]
    plot = elasticity_svg(result["elasticity_curve"], result["points"], references or None)
    return (
        environment()
        .get_template("static.html")
        .render(
            result=result,
            table=table or "—",
            plot=plot,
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
    """The static check as a plain-text table for the terminal."""
    lines = [
        f"{result['scenario']}: static check (7.3, Table 1), force {result['force_N']:.0f} N, "
        f"span {result['span']['index']} of {result['span']['tension_length']}",
        f"{'quantity':<22}{'x [m]':>9}{'value':>10}{'reference':>11}  {'tolerance':<22}result",
    ]
    for c in result["checks"]:
        lines.append(
            f"{c['quantity']:<22}{c['x_m']:>9.3f}{c['value']:>10.4g}{c['reference']:>11.4g}  "
            f"{c['tolerance']:<22}{'pass' if c['passed'] else 'FAIL'}"
        )
    passed = sum(1 for c in result["checks"] if c["passed"])
    lines.append(f"verdict: {result['verdict'].upper()} ({passed}/{len(result['checks'])} passed)")
    return "\n".join(lines)
