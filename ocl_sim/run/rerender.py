"""Re-render the HTML report of a finished run folder (``ocl report RUN_DIR``).

In ``run/``, not ``report/``: it prepares the run again (:func:`ocl_sim.run.prepare.prepare`)
before it renders.

A run folder (docs/results.md) holds everything the report is made of: the resolved scenario,
``summary.json`` and ``timeseries.h5``. Rendering again needs no simulation — only the compiled
model and its static equilibrium, which are cheap and deterministic — so a report can be
refreshed after a change of the template or the plots, or rendered for a run whose report
was deleted. The folder must be one run's, unchanged
(:func:`ocl_sim.run.folder.read_run_folder`):
every file has the SHA-256 that ``manifest.json`` records, ``summary.json`` has the structure
of docs/results.md and the resolved scenario's SHA-256 is its ``input_sha256``. The new
``report.html`` replaces the old one in one rename; on any error nothing is written.
With ``--pdf``, :func:`report_pdf` prints it to ``report.pdf`` beside it.
"""

from __future__ import annotations

from pathlib import Path

import jinja2

from ocl_sim.errors import ScenarioError
from ocl_sim.report.pdf import html_to_pdf
from ocl_sim.report.run import render_run_report
from ocl_sim.results.atomic import write_text_atomic
from ocl_sim.results.manifest import BOUND_FILES
from ocl_sim.run.folder import read_run_folder
from ocl_sim.run.prepare import prepare

__all__ = [
    "RUN_FILES",
    "render_folder_report",
    "report_pdf",
    "rerender_report",
    "verify_run_folder",
]

#: Files a run folder must hold to re-render its report (besides ``manifest.json``).
RUN_FILES = BOUND_FILES


def verify_run_folder(run_dir: Path) -> None:
    """Check that ``run_dir`` is an unchanged run folder, without reading its time series
    into memory (``ocl report`` checks every folder before it writes into any).

    Raises
    ------
    ScenarioError
        As :func:`ocl_sim.run.folder.read_run_folder` (exit status 2).
    """
    read_run_folder(Path(run_dir), series=False)


def render_folder_report(run_dir: Path, date: str | None = None) -> str:
    """The ``report.html`` text of a verified run folder (nothing is written).

    Raises
    ------
    ScenarioError
        The folder's files do not belong together, were edited or cannot be read, or
        ``summary.json`` cannot be rendered (exit status 2).
    """
    run = read_run_folder(Path(run_dir))
    prep = prepare(run.loaded.scenario)
    try:
        return render_run_report(
            run.loaded, prep, run.summary, run.series, date=date, rerendered=True
        )
    except (
        KeyError,
        TypeError,
        ValueError,
        IndexError,
        AttributeError,
        jinja2.UndefinedError,
    ) as exc:
        # the contract (Summary) admits what ocl run writes; this is only a last guard
        raise ScenarioError(
            f"{Path(run_dir) / 'summary.json'}: cannot be rendered ({type(exc).__name__}: "
            f"{exc}), expected the summary.json that ocl run writes"
        ) from None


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
        The folder is not a complete run folder, its files cannot be read, do not match
        ``manifest.json`` (edited, or of different runs) or are malformed, or the resolved
        scenario is not the one ``summary.json`` was computed from (exit status 2).
    """
    html = render_folder_report(run_dir, date=date)
    target = Path(run_dir) / "report.html"
    write_text_atomic(target, html)
    return target


def report_pdf(run_dir: Path) -> Path:
    """Print ``run_dir/report.html`` to ``run_dir/report.pdf`` (headless Chromium,
    :func:`ocl_sim.report.pdf.html_to_pdf`; written through a temporary file and one rename).

    Raises
    ------
    PdfError
        No Chromium, or it failed (exit status 2); an existing PDF stays as it was.
    """
    return html_to_pdf(Path(run_dir) / "report.html", Path(run_dir) / "report.pdf")
