"""A short run shared by the report tests: annexA_id1's line with 10 spans, one pantograph and
a 2-span analysis section (seconds instead of minutes)."""

from pathlib import Path

import pytest
from builders import short_scenario_text


@pytest.fixture(scope="session")
def short_scenario_file(tmp_path_factory) -> Path:
    path = tmp_path_factory.mktemp("scenario") / "short_id1.yaml"
    path.write_text(short_scenario_text(), encoding="utf-8")
    return path


@pytest.fixture(scope="session")
def short_run(short_scenario_file, tmp_path_factory):
    """``run_scenario`` of the short scenario: the RunResult (folder with report.html)."""
    from ocl_sim.assess.inputs import load_scenario
    from ocl_sim.run.run import run_scenario

    out = tmp_path_factory.mktemp("runs")
    return run_scenario(load_scenario(short_scenario_file), out, progress=False)
