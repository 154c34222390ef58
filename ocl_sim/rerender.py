"""Re-render the HTML report of a finished run folder (``ocl report RUN_DIR``).

A run folder (docs/results.md) holds everything the report is made of: the resolved scenario,
``summary.json`` and ``timeseries.h5``. Rendering again needs no simulation — only the compiled
model and its static equilibrium, which are cheap and deterministic — so a report can be
refreshed after a change of the template or the plots, or rendered for a run whose report
was deleted. The folder must be consistent: the resolved scenario's SHA-256 has to be the
``input_sha256`` recorded in ``summary.json``. The new ``report.html`` replaces the old one
in one rename; on any error nothing is written.
"""

from __future__ import annotations

from pathlib import Path

from ocl_sim.atomic import write_text_atomic
from ocl_sim.errors import ScenarioError

__all__ = ["RUN_FILES", "rerender_report"]

#: Files a run folder must hold to re-render its report.
RUN_FILES = ("scenario.resolved.yaml", "summary.json", "timeseries.h5")


def rerender_report(run_dir: Path, date: str | None = None) -> Path:
    """Render ``run_dir/report.html`` again from the folder's own files.

    Parameters
    ----------
    run_dir
        A folder written by ``ocl run`` (``results/<scenario name>/``).
    date
        Date printed in the report's header (default: now, UTC).

    Returns
    -------
    Path
        The written ``report.html``.

    Raises
    ------
    ScenarioError
        The folder is not a complete run folder, its files cannot be read, or the resolved
        scenario is not the one ``summary.json`` was computed from (exit status 2).
    """
    from ocl_sim.pipeline import input_sha256, prepare
    from ocl_sim.report import render_run_report
    from ocl_sim.results import read_summary, read_timeseries
    from ocl_sim.scenario_io import load_scenario

    run_dir = Path(run_dir)
    if not run_dir.is_dir():
        raise ScenarioError(f"{run_dir}: not a folder; expected a run folder written by ocl run")
    missing = [name for name in RUN_FILES if not (run_dir / name).is_file()]
    if missing:
        raise ScenarioError(
            f"{run_dir}: not a run folder: {', '.join(missing)} missing; "
            "expected the folder that ocl run wrote (results/<scenario name>/)"
        )
    loaded = load_scenario(run_dir / "scenario.resolved.yaml")
    try:
        summary = read_summary(run_dir / "summary.json")
    except ValueError as exc:
        raise ScenarioError(f"{run_dir / 'summary.json'}: not valid JSON ({exc})") from exc
    recorded = summary.get("input_sha256")
    actual = input_sha256(loaded.scenario)
    if recorded != actual:
        raise ScenarioError(
            f"{run_dir / 'scenario.resolved.yaml'}: does not match summary.json "
            f"(input_sha256 {str(recorded)[:12]}…, the file gives {actual[:12]}…); "
            "expected the files of one run — run the scenario again"
        )
    try:
        series = read_timeseries(run_dir / "timeseries.h5")
    except (OSError, KeyError, ValueError) as exc:
        raise ScenarioError(f"{run_dir / 'timeseries.h5'}: cannot be read ({exc})") from exc
    prep = prepare(loaded.scenario)
    html = render_run_report(loaded, prep, summary, series, date=date, rerendered=True)
    target = run_dir / "report.html"
    write_text_atomic(target, html)
    return target
