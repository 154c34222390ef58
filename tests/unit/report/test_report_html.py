"""report.html of a run: the sections of issue 6, self-contained, hashes, filter, citations."""

import json
import re

import pytest

from ocl_sim.results.contract import Summary

#: Keys of summary.json that follow from the checks (derived by the contract where absent).
DERIVED = ("checks_total", "checks_passed", "checks_passed_strict", "verdict_strict")


@pytest.fixture(scope="module")
def html(short_run) -> str:
    return (short_run.folder / "report.html").read_text(encoding="utf-8")


@pytest.fixture(scope="module")
def summary(short_run) -> dict:
    """The run's summary.json as plain data, to edit (Summary.model_validate to render)."""
    return json.loads((short_run.folder / "summary.json").read_text(encoding="utf-8"))


def _with_checks(summary: dict, checks: list[dict]) -> Summary:
    """``summary`` with other checks: counts and verdicts derived again (the contract refuses
    counts that do not follow from the checks)."""
    d = {k: v for k, v in summary.items() if k not in DERIVED}
    passed = [c["passed"] for c in checks]
    verdict = "none" if not passed else "pass" if all(passed) else "fail"
    return Summary.model_validate({**d, "checks": checks, "verdict": verdict})


def test_written_in_the_run_folder_beside_the_results(short_run):
    names = sorted(p.name for p in short_run.folder.iterdir())
    assert "report.html" in names and "summary.json" in names and "timeseries.h5" in names
    assert not [p for p in short_run.folder.parent.iterdir() if p.name.startswith(".tmp-")]


@pytest.mark.parametrize(
    "section", ["header", "verdict", "model", "settings", "plots", "statistics", "checks", "static"]
)
def test_has_every_section(html, section):
    assert f'id="{section}"' in html


def test_at_least_four_inline_svg_plots(html):
    assert html.count("<svg") >= 6  # force, histogram, spectrum, uplift, contact point, elasticity
    for fig in ("contact-force", "histogram", "spectrum", "uplift", "contact-point-height"):
        block = html.split(f'id="plot-{fig}"', 1)[1].split("</figure>", 1)[0]
        assert "<svg" in block, fig


def test_self_contained_no_script_no_external_resources(html):
    assert "<script" not in html.lower()
    assert "<link" not in html.lower()
    assert "@import" not in html
    assert not re.search(r"\ssrc\s*=", html)
    assert not re.search(r"url\(\s*['\"]?(https?:)?//", html)
    for href in re.findall(r'href="([^"]*)"', html):
        assert href.startswith("#"), href
    assert "<style>" in html and "@page" in html and "A4" in html


def test_header_has_tool_date_and_every_hash(html, summary):
    assert summary["scenario"] in html
    assert "ocl-sim" in html
    assert re.search(r"\d{4}-\d{2}-\d{2} \d{2}:\d{2}:\d{2} UTC", html)
    assert summary["input_sha256"] in html
    assert len(summary["input_files"]) >= 4
    for path, digest in summary["input_files"].items():
        assert digest in html
        assert path in html


def test_filter_stated(html):
    assert "Filter: butterworth low-pass, order 6, cut-off 20 Hz" in html
    assert "zero phase" in html


def test_model_summary_and_settings(html):
    for text in (
        "22000",
        "16000",
        "v/c",
        "Doppler",
        "reflection",
        "amplification",
        "γ",
        "element length",
        "time step",
        "newmark",
        "contact stiffness",
        "Rayleigh",
        "analysis section",
        "220.0 m to 330.0 m",
    ):
        assert text in html, text


def test_checks_cite_the_table_and_state_every_result(html, summary):
    assert "Table A.6" in html
    assert "Table A.2" in html  # static check
    block = html.split('id="checks"', 1)[1].split("</section>", 1)[0]
    assert block.count("<tr") == len(summary["checks"]) + 1
    # two verdict columns: at printed precision (the verdict's basis) and strict
    assert block.count(">PASS<") + block.count(">FAIL<") == 2 * len(summary["checks"])
    assert "<th>at printed precision</th><th>strict</th>" in block
    assert "<th>compared</th>" in block
    assert "precision the table prints" in block and "unrounded value" in block


def _checks_block(short_run, summary):
    from ocl_sim.assess.inputs import load_scenario
    from ocl_sim.model.compile import compile_model
    from ocl_sim.report.run import report_context
    from ocl_sim.report.templating import environment

    scenario = load_scenario(short_run.folder / "scenario.resolved.yaml").scenario
    ctx = report_context(summary, short_run.series, scenario, compile_model(scenario))
    html = environment().get_template("report.html").render(**ctx)
    return html, html.split('id="checks"', 1)[1].split("</section>", 1)[0]


def _min_force_passing_only_when_rounded(summary):
    checks = [dict(c) for c in summary["checks"]]
    c = next(c for c in checks if c["quantity"] == "min_force_N")
    c.update(value=86.32, shown=86.0, lower=71.0, upper=86.0, passed=True, passed_strict=False)
    return checks


def test_a_check_passing_only_at_printed_precision_is_marked(short_run, summary):
    checks = _min_force_passing_only_when_rounded(summary)
    html, block = _checks_block(short_run, _with_checks(summary, checks))
    assert 'class="rounded"' in block and "†" in block
    assert "passes only at the printed precision" in block
    assert "86.32 shown as 86" in block
    row = next(r for r in block.split("<tr") if "86.32" in r)
    assert '<td class="pass">PASS</td>' in row and '<td class="rounded">FAIL</td>' in row
    n = len(checks)
    strict = sum(1 for c in checks if c["passed_strict"])
    assert f"{strict} of {n} strictly" in block


def test_an_older_summary_without_the_strict_keys_renders(short_run, summary):
    """ocl report on a summary.json written before "shown"/"passed_strict" existed."""
    checks = _min_force_passing_only_when_rounded(summary)
    for c in checks:
        del c["shown"], c["passed_strict"]
    html, block = _checks_block(short_run, _with_checks(summary, checks))
    assert block.count(">PASS<") + block.count(">FAIL<") == 2 * len(checks)
    row = next(r for r in block.split("<tr") if "86.32" in r)
    assert "<td>86</td>" in row and '<td class="rounded">FAIL</td>' in row


def test_verdict_matches_summary_and_cannot_be_missed(html, summary):
    word = {"pass": "VERDICT: PASS", "fail": "VERDICT: FAIL", "none": "VERDICT: NOT ASSESSED"}
    assert word[summary["verdict"]] in html
    assert f'class="verdict {summary["verdict"]}"' in html
    # before the model summary: the first thing after the header
    assert html.index('id="verdict"') < html.index('id="model"')


def test_statistics_table_has_skewness_kurtosis_and_bands(html, summary):
    block = html.split('id="statistics"', 1)[1].split("</section>", 1)[0]
    for text in ("skewness", "excess kurtosis", "σ 0–5 Hz", "σ 5–20 Hz", "contact loss"):
        assert text in block
    p = summary["pantographs"][0]
    assert f"{p['mean_N']:.1f}" in block
    assert f"{p['skewness']:.3f}" in block


def test_a_run_without_checks_is_not_assessed(short_run, short_scenario_factory, tmp_path):
    """A line-test target without comparisons yet: grey NOT ASSESSED, never a pass."""
    from ocl_sim.assess.inputs import load_scenario
    from ocl_sim.model.compile import compile_model
    from ocl_sim.report.run import report_context
    from ocl_sim.report.templating import environment

    text = short_scenario_factory("short_lt").replace(
        "dynamic: {kind: reference_model, combination_id: 1}",
        "dynamic: {kind: line_test, table: B.40}",
    )
    path = tmp_path / "short_lt.yaml"
    path.write_text(text, encoding="utf-8")
    scenario = load_scenario(path).scenario
    summary = _with_checks(short_run.summary.model_dump(mode="json"), [])
    ctx = report_context(summary, short_run.series, scenario, compile_model(scenario))
    html = environment().get_template("report.html").render(**ctx)
    assert "VERDICT: NOT ASSESSED" in html and 'class="verdict none"' in html
    assert "Table B.40" in html
    assert "VERDICT: PASS" not in html
