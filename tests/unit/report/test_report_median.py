"""The run report's statistics table shows the median of the contact force (``median_N``) of the
summary, and a dash for a summary written before it existed."""

import json

from ocl_sim.results.contract import Summary


def _statistics_block(short_run, summary: Summary) -> str:
    from ocl_sim.assess.inputs import load_scenario
    from ocl_sim.model.compile import compile_model
    from ocl_sim.report.run import report_context
    from ocl_sim.report.templating import environment

    scenario = load_scenario(short_run.folder / "scenario.resolved.yaml").scenario
    ctx = report_context(summary, short_run.series, scenario, compile_model(scenario))
    html = environment().get_template("report.html").render(**ctx)
    return html.split('id="statistics"', 1)[1].split("</table>", 1)[0]


def _median_row(block: str) -> str:
    return next(r for r in block.split("<tr>") if "median contact force" in r)


def test_the_run_writes_the_median_and_the_report_shows_it(short_run):
    data = json.loads((short_run.folder / "summary.json").read_text(encoding="utf-8"))
    for p in data["pantographs"]:
        keys = list(p)
        assert keys[keys.index("mean_N") + 1] == "median_N"
        assert p["min_N"] <= p["median_N"] <= p["max_N"]
    html = (short_run.folder / "report.html").read_text(encoding="utf-8")
    block = html.split('id="statistics"', 1)[1].split("</table>", 1)[0]
    shown = [f"<td>{p['median_N']:.1f}</td>" for p in data["pantographs"]]
    assert all(cell in _median_row(block) for cell in shown)


def test_an_older_summary_without_the_median_shows_a_dash(short_run):
    data = json.loads((short_run.folder / "summary.json").read_text(encoding="utf-8"))
    for p in data["pantographs"]:
        del p["median_N"]
    old = Summary.model_validate(data)
    assert all(p.median_N is None for p in old.pantographs)
    assert "<td>–</td>" in _median_row(_statistics_block(short_run, old))
