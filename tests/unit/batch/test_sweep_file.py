"""Sweep files: strict validation with file:line:col errors (exit 2), field paths checked against
the base scenario, expansion into cases, case ids and cache keys. Nothing here runs a simulation.
"""

import os
import re
from pathlib import Path

import pytest
from builders import SCENARIOS, line_of, located_errors
from typer.testing import CliRunner

from ocl_sim.batch.cases import cache_key
from ocl_sim.batch.executors import complete_result
from ocl_sim.batch.plan import load_sweep
from ocl_sim.cli import app
from ocl_sim.errors import ScenarioError
from ocl_sim.spec.locations import format_loc
from ocl_sim.spec.sweep import parse_field_path

BASE = SCENARIOS / "annexA_id1.yaml"
HEADER = "# yaml-language-server: $schema=../../schemas/sweep.schema.json\n"
runner = CliRunner()


def _write(tmp_path: Path, body: str, name: str = "study.yaml") -> Path:
    path = tmp_path / name
    base = os.path.relpath(BASE, tmp_path)
    path.write_text(HEADER + body.replace("BASE", base), encoding="utf-8")
    return path


def _errors(path: Path) -> list[re.Match]:
    return located_errors(load_sweep, path)


@pytest.mark.parametrize(
    "text",
    [
        "operation.speed_kmh",
        "operation.train[1].distance_m",
        'catenary.dropper_tables["B.11"].lengths_m',
        "pantographs.AC.masses_kg[0]",
    ],
)
def test_field_paths_round_trip_with_format_loc(text):
    assert format_loc(parse_field_path(text)) == text


@pytest.mark.parametrize("text", ["", "a..b", "a.", ".a", "a[x]", "[0]", "a[0]b", "a.1", "a b"])
def test_bad_field_paths_are_rejected(text):
    with pytest.raises(ValueError):
        parse_field_path(text)


def test_grid_expands_to_the_product_and_zip_varies_together(tmp_path):
    path = _write(
        tmp_path,
        "sweep:\n  name: s\n  base: BASE\n  grid:\n    operation.speed_kmh: [250, 300]\n"
        "  zip:\n    operation.train[1].distance_m: [150, 200, 250]\n"
        "    solver.time_step_s: [0.001, 0.0005, 0.00025]\n",
    )
    sweep = load_sweep(path)
    assert len(sweep.cases) == 6
    assert sweep.varied == (
        "operation.speed_kmh",
        "operation.train[1].distance_m",
        "solver.time_step_s",
    )
    pairs = {
        (c.scenario.operation.train[1].distance_m, c.scenario.solver.time_step_s)
        for c in sweep.cases
    }
    assert pairs == {(150, 0.001), (200, 0.0005), (250, 0.00025)}
    first = sweep.cases[0]
    assert first.id == "speed_kmh-250_distance_m-150_time_step_s-0.001"
    assert first.scenario.name == first.id
    assert first.scenario.operation.speed_kmh == 250
    assert len({c.id for c in sweep.cases}) == 6
    assert len({c.key for c in sweep.cases}) == 6


def test_single_values_override_without_naming_the_cases(tmp_path):
    path = _write(
        tmp_path,
        "sweep:\n  name: s\n  base: BASE\n  grid:\n    operation.speed_kmh: [250, 300]\n"
        "    catenary.uniform.n_spans: [12]\n    operation.start_chainage_m: [260]\n"
        "    validation.dynamic: [{kind: none}]\n",
    )
    sweep = load_sweep(path)
    assert [c.id for c in sweep.cases] == ["speed_kmh-250", "speed_kmh-300"]
    sc = sweep.cases[1].scenario
    assert sc.catenary.uniform.n_spans == 12
    assert sc.operation.start_chainage_m == 260  # not set in the base: a field of the schema
    assert sc.validation.dynamic.kind == "none"
    assert sweep.cases[0].values["catenary.uniform.n_spans"] == 12


def test_no_varied_field_gives_one_case_named_base(tmp_path):
    path = _write(tmp_path, "sweep:\n  name: s\n  base: BASE\n  grid: {}\n")
    sweep = load_sweep(path)
    assert [c.id for c in sweep.cases] == ["base"]


def test_cache_key_is_the_resolved_scenario_and_the_version(tmp_path):
    body = "sweep:\n  name: s\n  base: BASE\n  grid:\n    operation.speed_kmh: [250, 300]\n"
    a = load_sweep(_write(tmp_path, body, "a.yaml"))
    b = load_sweep(_write(tmp_path, body.replace("name: s", "name: other"), "b.yaml"))
    assert [c.key for c in a.cases] == [c.key for c in b.cases]  # the study name is not input
    c = a.cases[0]
    assert c.key == cache_key(c.resolved)
    assert cache_key(c.resolved, "0.0.0") != c.key


def test_unknown_field_path_names_the_grid_entry(tmp_path):
    path = _write(
        tmp_path,
        "sweep:\n  name: s\n  base: BASE\n  grid:\n    operation.speed_kmh: [250]\n"
        "    operation.sped_kmh: [250, 300]\n",
    )
    (m,) = _errors(path)
    assert m["file"].endswith("study.yaml")
    assert int(m["line"]) == line_of(path, "sped_kmh")
    assert "sped_kmh" in m["msg"] and "speed_kmh" in m["msg"]  # what is expected


@pytest.mark.parametrize(
    ("entry", "why"),
    [
        ("operation.train[5].distance_m", "2 items"),
        ('pantographs["DC"].head_mass_kg', "no key 'DC'"),
        ("operation.speed_kmh.value", "a value"),
        ("name", "case id"),
    ],
)
def test_paths_that_are_not_in_the_base_scenario(tmp_path, entry, why):
    path = _write(tmp_path, f"sweep:\n  name: s\n  base: BASE\n  grid:\n    '{entry}': [1, 2]\n")
    (m,) = _errors(path)
    assert int(m["line"]) == line_of(path, f"'{entry}'")
    assert why in m["msg"]


def test_bad_value_is_reported_at_its_line_in_the_sweep_file(tmp_path):
    path = _write(
        tmp_path,
        "sweep:\n  name: s\n  base: BASE\n  grid:\n    operation.speed_kmh:\n"
        "      - 250\n      - -10\n      - '300'\n",
    )
    errors = _errors(path)
    assert {int(m["line"]) for m in errors} == {line_of(path, "-10"), line_of(path, "'300'")}
    assert all(m["file"].endswith("study.yaml") for m in errors)
    assert all(m["path"] == "operation.speed_kmh" for m in errors)


def test_cross_field_problem_names_the_grid_entries_of_the_case(tmp_path):
    # distance 0 for the second pantograph: the train's rule, not the value's type
    path = _write(
        tmp_path,
        "sweep:\n  name: s\n  base: BASE\n  grid:\n    operation.train[1].distance_m: [0, 200]\n",
    )
    with pytest.raises(ScenarioError) as info:
        load_sweep(path)
    text = "\n".join(info.value.messages)
    assert "distance_m" in text
    assert f"study.yaml:{line_of(path, '[0, 200]')}" in text


def test_a_zip_list_may_repeat_a_value_where_another_list_tells_the_rows_apart(tmp_path):
    # the GWML study: one track shared by three lines (scenarios/realistic/gwml_study)
    path = _write(
        tmp_path,
        "sweep:\n  name: s\n  base: BASE\n"
        "  zip:\n    operation.train[1].distance_m: [150, 200, 250]\n"
        "    solver.time_step_s: [0.001, 0.0005, 0.0005]\n",
    )
    sweep = load_sweep(path)
    pairs = [
        (c.scenario.operation.train[1].distance_m, c.scenario.solver.time_step_s)
        for c in sweep.cases
    ]
    assert pairs == [(150, 0.001), (200, 0.0005), (250, 0.0005)]
    assert len({c.id for c in sweep.cases}) == 3


def test_a_sweep_varies_the_fields_of_a_layout_and_each_case_expands_its_own(tmp_path):
    # the base as written keeps its layout; each case's layout is expanded on validation
    base = SCENARIOS / "examples" / "simple_60m_250kmh.yaml"
    path = tmp_path / "study.yaml"
    path.write_text(
        HEADER + f"sweep:\n  name: s\n  base: {os.path.relpath(base, tmp_path)}\n"
        "  grid:\n    catenary.tension_lengths[0].layout.spans.count: [24, 25]\n",
        encoding="utf-8",
    )
    sweep = load_sweep(path)
    spans = [len(c.scenario.catenary.tension_lengths[0].spans) for c in sweep.cases]
    assert spans == [24, 25]
    assert all(c.scenario.catenary.tension_lengths[0].layout is None for c in sweep.cases)


def test_zip_rows_that_are_the_same_in_every_list_are_a_located_error(tmp_path):
    path = _write(
        tmp_path,
        "sweep:\n  name: s\n  base: BASE\n"
        "  zip:\n    operation.train[1].distance_m: [150, 200, 150]\n"
        "    solver.time_step_s: [0.001, 0.0005, 0.001]\n",
    )
    (m,) = _errors(path)
    assert int(m["line"]) == line_of(path, "zip:")
    assert "values 1 and 3 are the same in every list" in m["msg"]


@pytest.mark.parametrize(
    ("body", "needle", "msg"),
    [
        ("  grid:\n    operation.speed_kmh: [250, 250]\n", "[250, 250]", "twice"),
        ("  grid:\n    operation.speed_kmh: []\n", "[]", "at least 1"),
        ("  grid:\n    operation..speed_kmh: [1]\n", "operation..", "field name is missing"),
        ("  gird:\n    operation.speed_kmh: [1]\n", "gird", "unknown key"),
        (
            "  zip:\n    operation.speed_kmh: [250, 300]\n    solver.time_step_s: [0.001]\n",
            "zip:",
            "one length",
        ),
        ("  plots: [sigma]\n", "plots", "unknown metric"),
    ],
)
def test_schema_errors_have_file_line_col(tmp_path, body, needle, msg):
    path = _write(tmp_path, "sweep:\n  name: s\n  base: BASE\n" + body)
    errors = _errors(path)
    assert any(int(m["line"]) == line_of(path, needle) and msg in m["msg"] for m in errors), [
        m.string for m in errors
    ]


def test_overlapping_paths_and_missing_base(tmp_path):
    path = _write(
        tmp_path,
        "sweep:\n  name: s\n  base: BASE\n  grid:\n    operation.train: [[]]\n"
        "    operation.train[0].distance_m: [0]\n",
    )
    (m,) = _errors(path)
    assert "inside" in m["msg"]
    path = _write(tmp_path, "sweep:\n  name: s\n  base: nowhere.yaml\n  grid: {}\n")
    (m,) = _errors(path)
    assert int(m["line"]) == line_of(path, "nowhere") and "not found" in m["msg"]


def test_cli_exit_2_for_bad_sweep_and_dry_run_lists_cases(tmp_path):
    bad = _write(tmp_path, "sweep:\n  name: s\n  base: BASE\n  grid: {operation.x: [1]}\n")
    result = runner.invoke(app, ["sweep", str(bad), "-o", str(tmp_path / "out")])
    assert result.exit_code == 2
    assert "study.yaml:" in result.output
    assert not (tmp_path / "out").exists()
    good = _write(
        tmp_path, "sweep:\n  name: s\n  base: BASE\n  grid: {operation.speed_kmh: [250, 300]}\n"
    )
    result = runner.invoke(app, ["sweep", str(good), "--dry-run"])
    assert result.exit_code == 0, result.output
    assert "2 cases" in result.output and "speed_kmh-300" in result.output


def test_shipped_sweeps_validate_and_expand():
    folder = SCENARIOS / "sweeps"
    files = sorted(folder.glob("*.yaml"))
    assert files
    result = runner.invoke(app, ["validate", str(folder)])
    assert result.exit_code == 0, result.output
    assert "(sweep)" in result.output
    speed = load_sweep(folder / "speed_study_annexA_id1.yaml")
    speeds = [c.scenario.operation.speed_kmh for c in speed.cases]
    assert min(speeds) == 200 and max(speeds) == 340


def test_complete_result_needs_every_file_and_a_verified_folder(tmp_path):
    """A cached case must be a real run folder: every file, and a manifest.json they match
    (docs/sweeps.md); hand-made files are not a result (a real one:
    tests/integration/test_sweep.py)."""
    body = "sweep:\n  name: s\n  base: BASE\n  grid: {operation.speed_kmh: [250]}\n"
    case = load_sweep(_write(tmp_path, body)).cases[0]
    folder = tmp_path / "case"
    folder.mkdir()
    (folder / "scenario.resolved.yaml").write_text(case.resolved, encoding="utf-8")
    (folder / "summary.json").write_text('{"ocl_sim_version": "0.1.0"}', encoding="utf-8")
    assert not complete_result(folder, case.key)  # no timeseries.h5, report.txt
    (folder / "timeseries.h5").write_bytes(b"")
    (folder / "report.txt").write_text("", encoding="utf-8")
    from ocl_sim import __version__

    (folder / "summary.json").write_text(
        f'{{"ocl_sim_version": "{__version__}"}}', encoding="utf-8"
    )
    assert not complete_result(folder, case.key)  # every file, but no manifest.json: run again
    (folder / "summary.json").write_text("{", encoding="utf-8")
    assert not complete_result(folder, case.key)
