"""Case ids from a template (``sweep.case_id``, docs/sweeps.md) and the plot fields of a sweep
file (``sweep.plot_x``, ``sweep.plot_panels``): checked when the sweep loads, located errors with
exit status 2. Nothing here runs a simulation."""

import os
from pathlib import Path

import pytest
from builders import SCENARIOS, line_of, located_errors
from typer.testing import CliRunner

from ocl_sim.batch.plan import load_sweep, plan_sweep
from ocl_sim.cli import app
from ocl_sim.spec.sweep import template_fields

BASE = SCENARIOS / "annexA_id1.yaml"
HEADER = "# yaml-language-server: $schema=../../schemas/sweep.schema.json\n"
FORCE = "operation.train[0].force.mean_contact_force_N"
#: Three varied fields (one a name) and a template naming all of them, as the 144-case study
#: of seed 004 does (pantograph, speed, preload; there also the span length).
TEMPLATE = f"P{{operation.train[0].pantograph}}_{{operation.speed_kmh}}_{{{FORCE}}}"
runner = CliRunner()


def _write(tmp_path: Path, case_id: str | None, extra: str = "") -> Path:
    path = tmp_path / "study.yaml"
    base = os.path.relpath(BASE, tmp_path)
    text = f"sweep:\n  name: s\n  base: {base}\n"
    if case_id is not None:
        text += f"  case_id: {case_id!r}\n"
    text += (
        "  grid:\n"
        "    operation.train[0].pantograph: [AC]\n"  # one value: named, not varied
        "    operation.speed_kmh: [250, 300.0]\n"
        f"    {FORCE}: [130.0, 143.5]\n" + extra
    )
    path.write_text(HEADER + text, encoding="utf-8")
    return path


def test_the_template_gives_the_ids_and_names_the_scenarios(tmp_path):
    sweep = load_sweep(_write(tmp_path, TEMPLATE))
    ids = ["PAC_250_130", "PAC_250_143.5", "PAC_300_130", "PAC_300_143.5"]  # 300.0 -> 300
    assert [c.id for c in sweep.cases] == ids
    assert [c.scenario.name for c in sweep.cases] == ids
    assert sweep.cases[3].scenario.operation.speed_kmh == 300
    # without a template, the ids of the varied fields as before
    plain = load_sweep(_write(tmp_path, None))
    assert plain.cases[0].id == "speed_kmh-250_mean_contact_force_N-130"


def test_template_fields_are_parsed():
    assert template_fields(TEMPLATE) == [
        "operation.train[0].pantograph",
        "operation.speed_kmh",
        FORCE,
    ]
    for bad in ("P{", "P}", "P{}", "plain", "{a..b}"):
        with pytest.raises(ValueError):
            template_fields(bad)


@pytest.mark.parametrize(
    ("template", "needle"),
    [
        # a field the sweep does not set
        ("v{operation.speed_kmh}_{operation.train[1].distance_m}", "not a grid or zip field"),
        # the force left out: two cases per id
        ("v{operation.speed_kmh}", "cases 1 and 2 both get the id 'v250'"),
        # a space is no folder name
        ("v {operation.speed_kmh}_{" + FORCE + "}", "expected a folder name"),
        ("{" + FORCE + "}x" + "y" * 100 + "{operation.speed_kmh}", "at most 100 characters"),
        ("v{operation.speed_kmh", "unmatched brace"),  # the schema's check
    ],
)
def test_a_bad_template_is_a_located_error(tmp_path, template, needle):
    path = _write(tmp_path, template)
    (m,) = located_errors(plan_sweep, path)
    assert int(m["line"]) == line_of(path, "case_id:"), m.group(0)
    assert "sweep.case_id" in m.group(0) and needle in m["msg"], m.group(0)


def test_a_duplicate_names_the_fields_that_tell_the_cases_apart(tmp_path):
    (m,) = located_errors(plan_sweep, _write(tmp_path, "v{operation.speed_kmh}"))
    assert f"add {{{FORCE}}} to the template" in m["msg"]


def test_cli_exit_2_for_a_bad_template_before_anything_runs(tmp_path):
    path = _write(tmp_path, "v{operation.speed_kmh}")
    for args in (
        ["sweep", str(path), "-o", str(tmp_path / "out")],
        ["sweep", str(path), "--dry-run"],
    ):
        result = runner.invoke(app, args)
        assert result.exit_code == 2, result.output
        assert f"study.yaml:{line_of(path, 'case_id:')}:" in result.output
    assert not (tmp_path / "out").exists()
    result = runner.invoke(app, ["sweep", str(_write(tmp_path, TEMPLATE)), "--dry-run"])
    assert result.exit_code == 0 and "PAC_300_143.5" in result.output, result.output


@pytest.mark.parametrize(
    ("extra", "key", "needle"),
    [
        ("  plot_x: operation.train[0].pantograph\n", "plot_x:", "not a varied field"),
        ("  plot_x: solver.time_step_s\n", "plot_x:", "not a varied field"),
        (
            "  plot_panels: [operation.speed_kmh]\n  plot_x: operation.speed_kmh\n",
            "plot_panels:",
            "is plot_x",
        ),
        ("  plot_panels: [operation.x]\n", "plot_panels:", "not a varied field"),
    ],
)
def test_plot_fields_must_be_varied_fields(tmp_path, extra, key, needle):
    path = _write(tmp_path, None, extra)
    (m,) = located_errors(plan_sweep, path)
    assert int(m["line"]) == line_of(path, key) and needle in m["msg"], m.group(0)


def test_plot_x_takes_numbers_only(tmp_path):
    extra = (
        "    operation.train[1].pantograph: [AC, AC2]\n  plot_x: operation.train[1].pantograph\n"
    )
    path = _write(tmp_path, None, extra)
    (m,) = located_errors(plan_sweep, path)
    assert "not numbers" in m["msg"] and int(m["line"]) == line_of(path, "plot_x:")
