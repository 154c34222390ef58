"""`ocl report RUN_DIR --pdf` and the report's new figures in headless Chromium (docs/report.md).

Skipped only where no Chromium binary is found (under CI a skip is a failure,
tests/conftest.py); the refusal without one is tested everywhere.
"""

import subprocess

import pytest
from typer.testing import CliRunner

from ocl_sim.cli import app
from ocl_sim.report.pdf import BROWSERS, find_chromium

runner = CliRunner()
CHROMIUM = find_chromium()
needs_chromium = pytest.mark.skipif(
    CHROMIUM is None,
    reason=f"no Chromium ({', '.join(BROWSERS)}) on PATH (apt-get install -y chromium)",
)


@pytest.fixture(scope="module")
def run_folder(tmp_path_factory, short_scenario_factory):
    base = tmp_path_factory.mktemp("pdf")
    scenario = base / "short_pdf.yaml"
    scenario.write_text(short_scenario_factory("short_pdf", static=False), encoding="utf-8")
    result = runner.invoke(app, ["run", str(scenario), "-o", str(base / "out"), "--quiet"])
    assert result.exit_code in (0, 1), result.output
    return base / "out" / "short_pdf"


def test_without_chromium_one_line_exit_2_and_nothing_written(run_folder, monkeypatch, tmp_path):
    monkeypatch.setenv("PATH", str(tmp_path))  # no browser on it
    before = (run_folder / "report.html").stat().st_mtime_ns
    result = runner.invoke(app, ["report", str(run_folder), "--pdf"])
    assert result.exit_code == 2
    lines = result.output.strip().splitlines()
    assert len(lines) == 1 and "no Chromium found" in lines[0], result.output
    assert "Traceback" not in result.output
    assert not (run_folder / "report.pdf").exists()
    assert (run_folder / "report.html").stat().st_mtime_ns == before


@needs_chromium
def test_pdf_is_written_beside_the_report(run_folder):
    result = runner.invoke(app, ["report", str(run_folder), "--pdf"])
    assert result.exit_code == 0, result.output
    pdf = run_folder / "report.pdf"
    assert f"wrote {pdf}" in result.output
    data = pdf.read_bytes()
    assert data[:4] == b"%PDF" and len(data) > 50_000  # seven vector plots and the tables
    assert not [p for p in run_folder.iterdir() if p.name.startswith(".tmp-")]


@needs_chromium
def test_the_new_figures_render_in_headless_chromium(run_folder, tmp_path):
    profile = tmp_path / "profile"
    profile.mkdir()
    page = (run_folder / "report.html").resolve().as_uri()
    cmd = [CHROMIUM, "--headless", "--no-sandbox", "--disable-gpu", "--no-first-run"]
    cmd += [f"--user-data-dir={profile}", "--dump-dom", page]
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr[-2000:]
    dom = proc.stdout
    assert "<h1>Validation report — short_pdf</h1>" in dom  # a reference_model target
    # force, histogram, spectrum, uplift, contact point height, spans (where the summary has
    # them), elasticity
    figures = ["contact-force", "histogram", "spectrum", "uplift", "contact-point-height"]
    for fig in figures:
        block = dom.split(f'id="plot-{fig}"', 1)[1].split("</figure>", 1)[0]
        assert "<svg" in block, fig
    assert dom.count("<svg") >= len(figures) + 1
    for gid in (
        "rest-height",
        "droppers",
        "span-passing-1",
        "dropper-passing",
        "fm-3sigma-upper-p1",
    ):
        assert f'id="{gid}"' in dom, gid
