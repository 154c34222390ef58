"""Bad input gets one clear line per problem, file:line:col and field path, exit status 2."""

import re
import subprocess
import sys
from pathlib import Path

from builders import ERROR_LINE, line_of, located_errors
from typer.testing import CliRunner

from ocl_sim.assess.inputs import load_scenario
from ocl_sim.cli import app

runner = CliRunner()


def _errors(path: Path) -> list[re.Match]:
    return located_errors(load_scenario, path)


def _replace(path: Path, old: str, new: str) -> None:
    text = path.read_text()
    assert old in text, f"{old!r} not in {path}"
    path.write_text(text.replace(old, new, 1))


def test_yaml_syntax_error_names_file_and_line(scenario_copy):
    path = scenario_copy("annexA_id1.yaml")
    _replace(path, "  speed_kmh: 275", "  speed_kmh: [275")
    (m,) = _errors(path)
    assert m["file"].endswith("annexA_id1.yaml")
    assert "YAML syntax error" in m["msg"]


def test_unknown_key_points_at_the_key(scenario_copy):
    path = scenario_copy("annexA_id1.yaml")
    _replace(path, "  speed_kmh: 275", "  speed_kmh: 275\n  sped_kmh: 275")
    (m,) = _errors(path)
    assert m["path"] == "operation.sped_kmh"
    assert int(m["line"]) == line_of(path, "sped_kmh")
    assert "unknown key" in m["msg"]


def test_wrong_type_in_included_component_names_the_component(scenario_copy):
    path = scenario_copy("annexA_id1.yaml")
    comp = scenario_copy("components/catenaries/annexA_ac_simple.yaml")
    _replace(comp, "tension_N: 22000,", 'tension_N: "22 kN",')
    (m,) = _errors(path)
    assert m["file"].endswith("annexA_ac_simple.yaml")
    assert m["path"] == "catenary.wires.contact.tension_N"
    assert int(m["line"]) == line_of(comp, '"22 kN"')
    assert "valid number" in m["msg"]


def test_out_of_range_value(scenario_copy):
    path = scenario_copy("annexA_id1.yaml")
    _replace(path, "speed_kmh: 275", "speed_kmh: -275")
    (m,) = _errors(path)
    assert m["path"] == "operation.speed_kmh"
    assert "greater than 0" in m["msg"] and "-275" in m["msg"]


def test_missing_field(scenario_copy):
    path = scenario_copy("annexA_id1.yaml")
    _replace(path, "  speed_kmh: 275\n", "")
    (m,) = _errors(path)
    assert m["path"] == "operation.speed_kmh"
    assert "required" in m["msg"]


def test_missing_include(scenario_copy):
    path = scenario_copy("annexA_id1.yaml")
    _replace(path, "annexA_ac_simple.yaml", "no_such_line.yaml")
    (m,) = _errors(path)
    assert m["path"] == "catenary.include"
    assert "not found" in m["msg"]
    assert int(m["line"]) == line_of(path, "no_such_line.yaml")


def test_include_cycle(scenario_copy):
    path = scenario_copy("annexA_id1.yaml")
    comp = scenario_copy("components/catenaries/annexA_ac_simple.yaml")
    comp.write_text(comp.read_text() + "\ninclude: ../../annexA_id1.yaml\n")
    (m,) = _errors(path)
    assert "include cycle" in m["msg"]


def test_duplicate_key(scenario_copy):
    path = scenario_copy("annexA_id1.yaml")
    _replace(path, "  speed_kmh: 275", "  speed_kmh: 275\n  speed_kmh: 300")
    (m,) = _errors(path)
    assert "duplicate key" in m["msg"]
    assert m["path"] == "operation.speed_kmh"


def test_cross_field_rule_dropper_outside_span(scenario_copy):
    path = scenario_copy("annexA_id1.yaml")
    comp = scenario_copy("components/catenaries/annexA_ac_simple.yaml")
    _replace(comp, "50.50]", "55.50]")
    (m,) = _errors(path)
    assert m["path"] == "catenary.uniform.droppers.positions_m[8]"
    assert "outside the span" in m["msg"]


def test_cross_field_rule_unknown_pantograph(scenario_copy):
    path = scenario_copy("annexA_id1.yaml")
    _replace(path, "- {pantograph: AC, distance_m: 200", "- {pantograph: BC, distance_m: 200")
    (m,) = _errors(path)
    assert m["path"] == "operation.train[1].pantograph"
    assert "unknown pantograph model 'BC'" in m["msg"]


def test_override_after_include_wins(scenario_copy):
    path = scenario_copy("annexA_id1.yaml")
    _replace(
        path,
        "catenary: {include: components/catenaries/annexA_ac_simple.yaml}",
        "catenary:\n  include: components/catenaries/annexA_ac_simple.yaml\n"
        "  wires: {contact: {tension_N: 25000}}",
    )
    scenario = load_scenario(path).scenario
    assert scenario.catenary.wires.contact.tension_N == 25000
    assert scenario.catenary.wires.contact.mass_per_length_kg_m == 1.35  # merged, not replaced


def test_cli_exit_2_one_line_per_error_and_nothing_written(scenario_copy, tmp_path):
    path = scenario_copy("annexA_id1.yaml")
    _replace(path, "speed_kmh: 275", "speed_kmh: fast")
    before = sorted(p.name for p in tmp_path.rglob("*"))
    result = runner.invoke(app, ["validate", str(path)])
    assert result.exit_code == 2
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and ERROR_LINE.match(lines[0])
    assert "Traceback" not in result.output
    assert sorted(p.name for p in tmp_path.rglob("*")) == before


def test_real_process_prints_no_traceback(scenario_copy):
    path = scenario_copy("annexA_id1.yaml")
    _replace(path, "speed_kmh: 275", "speed_kmh: {a: 1}")
    proc = subprocess.run(
        [sys.executable, "-m", "ocl_sim.cli", "validate", str(path)],
        capture_output=True,
        text=True,
        check=False,
    )
    assert proc.returncode == 2
    assert "Traceback" not in proc.stderr
    assert ERROR_LINE.match(proc.stderr.strip().splitlines()[0])
