"""A PDF of a report, printed from its HTML by headless Chromium (``ocl report RUN_DIR --pdf``).

The report's own print rules (``@page { size: A4 }`` and the page breaks of
``templates/_style.css``) lay the pages out; Chromium is only the printer. The PDF is written
beside the HTML through a temporary file in the same folder and one rename
(:func:`ocl_sim.results.locks.temp_name`, as :func:`ocl_sim.results.atomic.write_text_atomic`
writes text), so a reader sees the old PDF or the new one, never a part (docs/report.md).
"""

from __future__ import annotations

import os
import shutil
import subprocess
import tempfile
from pathlib import Path

from ocl_sim.errors import OclError
from ocl_sim.results.locks import temp_name

__all__ = ["BROWSERS", "PdfError", "find_chromium", "html_to_pdf", "require_chromium"]

#: Executables tried, in order, to find a Chromium.
BROWSERS = ("chromium", "chromium-browser", "google-chrome")
#: Longest a print may take [s] (a report prints in a few seconds).
TIMEOUT_S = 180


class PdfError(OclError):
    """The PDF cannot be made: no Chromium, or Chromium failed (exit status 2: the command
    cannot do what was asked with this machine's set-up; nothing is written)."""

    exit_code = 2


def find_chromium() -> str | None:
    """The path of the first of :data:`BROWSERS` on ``PATH``, or None."""
    for name in BROWSERS:
        if path := shutil.which(name):
            return path
    return None


def require_chromium() -> str:
    """The Chromium :func:`html_to_pdf` uses; :class:`PdfError` where there is none (a command
    calls it before it writes anything)."""
    browser = find_chromium()
    if browser is None:
        raise PdfError(
            f"--pdf: no Chromium found (looked for {', '.join(BROWSERS)} on PATH), expected a "
            "headless Chromium to print the report (e.g. apt-get install chromium)"
        )
    return browser


def html_to_pdf(html: Path, pdf: Path | None = None) -> Path:
    """Print ``html`` to ``pdf`` (default: beside it, ``.pdf`` for ``.html``) with headless
    Chromium.

    Raises
    ------
    PdfError
        No Chromium on ``PATH`` (none of :data:`BROWSERS`), or it failed or wrote no PDF; an
        existing PDF is left as it was.
    """
    html = Path(html).resolve()
    pdf = Path(pdf) if pdf is not None else html.with_suffix(".pdf")
    browser = require_chromium()
    tmp = pdf.parent / (temp_name(pdf.name) + ".pdf")
    try:
        with tempfile.TemporaryDirectory(prefix="ocl-chromium-") as profile:
            cmd = [
                browser,
                "--headless",
                "--no-sandbox",
                "--disable-gpu",
                "--no-first-run",
                "--disable-background-networking",
                "--disable-component-update",
                "--disable-sync",
                "--no-pdf-header-footer",
                f"--user-data-dir={profile}",
                f"--print-to-pdf={tmp}",
                html.as_uri(),
            ]
            try:
                proc = subprocess.run(cmd, capture_output=True, text=True, timeout=TIMEOUT_S)
            except (OSError, subprocess.TimeoutExpired) as exc:
                raise PdfError(f"{pdf}: cannot be written: {browser} failed ({exc})") from None
        if proc.returncode != 0 or not tmp.is_file() or tmp.read_bytes()[:4] != b"%PDF":
            last = (proc.stderr.strip().splitlines() or ["no message"])[-1]
            raise PdfError(
                f"{pdf}: cannot be written: {browser} exited with {proc.returncode} ({last})"
            )
        os.replace(tmp, pdf)
    finally:
        tmp.unlink(missing_ok=True)
    return pdf
