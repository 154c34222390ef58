"""`ocl certify`: certificate files of a short case, in a real browser.

The default suite itself is run and compared with the pinned results in
``test_validation_reference.py``.
"""

import json
import shutil
import subprocess
from pathlib import Path

import pytest
from typer.testing import CliRunner

from ocl_sim.batch.certify import CERTIFICATE_KEYS
from ocl_sim.cli import app

runner = CliRunner()


@pytest.fixture(scope="module")
def certified(tmp_path_factory, short_scenario_factory):
    base = tmp_path_factory.mktemp("certify")
    scenario = base / "short_cert.yaml"
    scenario.write_text(short_scenario_factory("short_cert"), encoding="utf-8")
    out = base / "out"
    result = runner.invoke(app, ["certify", str(scenario), "-o", str(out)])
    return result, out


def test_writes_both_files_and_exit_status_follows_the_verdict(certified):
    result, out = certified
    assert result.exit_code in (0, 1), result.output
    cert = json.loads((out / "certificate.json").read_text(encoding="utf-8"))
    assert set(CERTIFICATE_KEYS) <= set(cert)
    assert (cert["verdict"] == "pass") == (result.exit_code == 0)
    assert cert["verdict"] == ("pass" if all(c["passed"] for c in cert["cases"]) else "fail")
    assert [c["id"] for c in cert["cases"]] == ["static-short_cert", "short_cert"]
    assert cert["tool"]["name"] == "ocl-sim" and cert["tool"]["python"]
    assert "numpy" in cert["tool"]["libraries"]
    assert cert["machine"]["cpu_count"] >= 1
    static, run = cert["cases"]
    assert static["kind"] == "static" and static["clause"] == "7.3"
    assert static["verdict"] == "pass" and static["checks_total"] > 20
    assert run["kind"] == "reference_model" and run["clause"] == "11"
    assert run["checks_total"] == 9 and "Table A.6" in run["table"]
    assert (out / run["report"]).is_file() and (out / static["report"]).is_file()
    assert len(cert["inputs"]["files"]) == 4
    assert not cert["coverage"]["validated"]  # no line test in this certificate
    html = (out / "certificate.html").read_text(encoding="utf-8")
    assert "OVERALL VERDICT" in html and run["report"] in html
    assert not list(out.glob(".*"))


def test_bad_scenario_exits_2_before_running(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: [", encoding="utf-8")
    result = runner.invoke(app, ["certify", str(bad), "-o", str(tmp_path / "out")])
    assert result.exit_code == 2
    assert not (tmp_path / "out" / "certificate.json").exists()


# -- in a real browser -------------------------------------------------------------------------
def _chromium() -> str | None:
    for name in ("chromium", "chromium-browser", "google-chrome", "chrome"):
        path = shutil.which(name)
        if path:
            return path
    return None


CHROMIUM = _chromium()
needs_chromium = pytest.mark.skipif(
    CHROMIUM is None,
    reason="chromium is not installed (apt-get install -y chromium): browser tests skipped "
    "(under CI this is a failure, tests/conftest.py)",
)


def _browse(page: Path, tmp_path: Path, *args: str) -> subprocess.CompletedProcess:
    profile = tmp_path / f"profile-{len(list(tmp_path.iterdir()))}"
    profile.mkdir()
    cmd = [
        CHROMIUM,
        "--headless",
        "--no-sandbox",
        "--disable-gpu",
        "--disable-quic",
        "--no-first-run",
        "--disable-background-networking",
        "--disable-component-update",
        "--disable-sync",
        "--enable-logging=stderr",
        f"--user-data-dir={profile}",
        *args,
        page.resolve().as_uri(),
    ]
    return subprocess.run(cmd, capture_output=True, text=True, timeout=120)


def _no_page_errors(proc: subprocess.CompletedProcess) -> None:
    assert proc.returncode == 0, proc.stderr[-2000:]
    for bad in ("net::ERR", "Uncaught", "Failed to load resource"):
        assert bad not in proc.stderr, proc.stderr[-2000:]


@needs_chromium
@pytest.mark.parametrize("which", ["report", "certificate"])
def test_renders_in_headless_chromium(certified, tmp_path, which):
    _, out = certified
    cert = json.loads((out / "certificate.json").read_text(encoding="utf-8"))
    page = out / (cert["cases"][1]["report"] if which == "report" else "certificate.html")
    dom = _browse(page, tmp_path, "--dump-dom")
    _no_page_errors(dom)
    sections = (
        ["header", "verdict", "model", "settings", "plots", "statistics", "checks", "static"]
        if which == "report"
        else ["header", "verdict", "tool", "process", "coverage", "inputs"]
    )
    for s in sections:
        assert f'id="{s}"' in dom.stdout, s
    assert "</html>" in dom.stdout
    if which == "report":
        assert dom.stdout.count("<svg") >= 6
    shot = tmp_path / f"{which}.png"
    proc = _browse(page, tmp_path, f"--screenshot={shot}", "--window-size=1000,2400")
    _no_page_errors(proc)
    data = shot.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 20_000


def test_a_case_that_cannot_run_is_an_error_not_a_pass(tmp_path, short_scenario_factory):
    scenario = tmp_path / "too_short.yaml"
    text = short_scenario_factory("too_short", static=False).replace(
        "section: {kind: middle_spans, n_spans: 2}", "section: {kind: middle_spans, n_spans: 6}"
    )
    scenario.write_text(text, encoding="utf-8")
    out = tmp_path / "out"
    result = runner.invoke(app, ["certify", str(scenario), "-o", str(out), "--jobs", "1"])
    assert result.exit_code == 1, result.output
    cert = json.loads((out / "certificate.json").read_text(encoding="utf-8"))
    (case,) = cert["cases"]
    assert case["verdict"] == "error" and not case["passed"]
    assert "too short" in case["error"]
    assert cert["verdict"] == "fail"
    assert "error" in (out / "certificate.html").read_text(encoding="utf-8")
