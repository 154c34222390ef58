"""report.html shows an ``untrustworthy`` verdict with its reasons (issue 13, item 2)."""

from ocl_sim.assess.inputs import load_scenario
from ocl_sim.results.contract import Summary
from ocl_sim.run.prepare import prepare


def test_a_real_short_run_is_trustworthy(short_run):
    s = short_run.summary
    assert s.trustworthy is True and s.untrustworthy_reasons == []
    assert s.verdict in ("pass", "fail") and short_run.exit_code in (0, 1)
    html = (short_run.folder / "report.html").read_text(encoding="utf-8")
    assert "UNTRUSTWORTHY" not in html


def test_untrustworthy_verdict_and_reasons_in_the_report(short_run, short_scenario_file):
    from ocl_sim.report.run import render_run_report

    reason = "pantograph 1: uplift 7197 mm at support uniform/5 <b>"
    summary = Summary.model_validate(
        {
            **short_run.summary.model_dump(mode="json"),
            "verdict": "untrustworthy",
            "verdict_strict": "untrustworthy",
            "trustworthy": False,
            "untrustworthy_reasons": [reason],
        }
    )
    loaded = load_scenario(short_scenario_file)
    html = render_run_report(loaded, prepare(loaded.scenario), summary, short_run.series)
    block = html.split('id="verdict"', 1)[1].split("</section>", 1)[0]
    assert "VERDICT: UNTRUSTWORTHY" in block and "VERDICT: PASS" not in block
    assert "uplift 7197 mm at support uniform/5 &lt;b&gt;" in block  # escaped
    assert 'class="verdict untrustworthy"' in html and ".verdict.untrustworthy" in html
