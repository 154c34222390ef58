"""Shared fixtures (what they build lives in tests/builders.py), markers by folder, and no
passing by skipping under CI."""

import os
import shutil
from pathlib import Path

import pytest
from builders import ROOT, SCENARIOS, short_scenario_text


@pytest.fixture
def scenario_copy(tmp_path: Path):
    """Copy the shipped scenario library into tmp_path and return a function to edit one file."""
    target = tmp_path / "scenarios"
    shutil.copytree(SCENARIOS, target)

    def _copy(relative: str) -> Path:
        return target / relative

    return _copy


@pytest.fixture(scope="session")
def short_scenario_factory():
    """:func:`builders.short_scenario_text` as a fixture: (name, static) -> YAML text."""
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
