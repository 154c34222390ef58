"""Shared fixtures: the checkout's folders and a helper to copy scenarios into tmp_path."""

import os
import shutil
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
SCENARIOS = ROOT / "scenarios"
COMPONENTS = SCENARIOS / "components"


@pytest.fixture
def scenario_copy(tmp_path: Path):
    """Copy the shipped scenario library into tmp_path and return a function to edit one file."""
    target = tmp_path / "scenarios"
    shutil.copytree(SCENARIOS, target)

    def _copy(relative: str) -> Path:
        return target / relative

    return _copy


def short_scenario_text(name: str = "short_id1", static: bool = True) -> str:
    """A copy of annexA_id1 that runs in seconds (checks against Table A.6 still made)."""
    static_line = "  static: {table: A.2}\n" if static else ""
    return f"""name: {name}
description: Short copy of annexA_id1 for the report tests.
catenary:
  include: {COMPONENTS / "catenaries" / "annexA_ac_simple.yaml"}
  uniform: {{n_spans: 10}}
pantographs:
  AC: {{include: {COMPONENTS / "pantographs" / "annexA_ac.yaml"}}}
operation:
  speed_kmh: 275
  train:
    - {{pantograph: AC, distance_m: 0, force: {{kind: mean, mean_contact_force_N: 143}}}}
solver: {{include: {COMPONENTS / "solver" / "default.yaml"}}}
analysis:
  section: {{kind: middle_spans, n_spans: 2}}
  filter: {{kind: butterworth, order: 6, cutoff_Hz: 20, zero_phase: true}}
validation:
{static_line}  dynamic: {{kind: reference_model, combination_id: 1}}
"""


@pytest.fixture(scope="session")
def short_scenario_factory():
    """``short_scenario_text`` as a fixture (name, static) -> YAML text."""
    return short_scenario_text


def pytest_collection_modifyitems(config, items):
    """Markers by folder: ``unit`` for ``tests/unit/``, ``integration`` for ``tests/integration/``.

    ``pytest -m unit`` runs the fast, isolated tests of one function or module;
    ``pytest -m integration`` those that drive the command line or a whole run. ``slow`` stays a
    per-test marker: it says what a test costs, not what it tests.
    """
    for item in items:
        parts = Path(str(item.fspath)).resolve().relative_to(ROOT / "tests").parts
        if parts[0] in ("unit", "integration"):
            item.add_marker(getattr(pytest.mark, parts[0]))


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_makereport(item, call):
    """Under CI (``CI`` set, as `.ci/run` does) a skipped test is a failure.

    Tests skip where something is absent on a developer's machine (headless Chromium, the source
    texts of ``shared/seeds``); CI has them all, so a skip there would let it pass without the
    test having run.
    """
    outcome = yield
    rep = outcome.get_result()
    if os.environ.get("CI") and rep.skipped and not hasattr(rep, "wasxfail"):
        rep.outcome = "failed"
        reason = rep.longrepr[-1] if isinstance(rep.longrepr, tuple) else rep.longrepr
        rep.longrepr = f"skipped under CI, which must not pass by skipping: {reason}"
