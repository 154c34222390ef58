"""The CLI's read-only commands: validate, show (round trip), schema (never stale), list."""

import json
from pathlib import Path

import pytest
import yaml
from typer.testing import CliRunner

from ocl_sim.assess.inputs import load_scenario
from ocl_sim.cli import app
from ocl_sim.spec.files import resolved_yaml
from ocl_sim.spec.kinds import KINDS, schema_filename
from ocl_sim.spec.schema_export import schema_text

ROOT = Path(__file__).resolve().parents[3]
runner = CliRunner()
SHIPPED = sorted((ROOT / "scenarios").glob("*.yaml"))


def test_validate_shipped_library_exits_0():
    result = runner.invoke(app, ["validate", str(ROOT / "scenarios")])
    assert result.exit_code == 0, result.output
    assert result.output.count("ok  ") == len(list((ROOT / "scenarios").rglob("*.yaml")))


@pytest.mark.parametrize("path", SHIPPED, ids=lambda p: p.stem)
def test_show_output_validates_unchanged(path, tmp_path):
    result = runner.invoke(app, ["show", str(path)])
    assert result.exit_code == 0, result.output
    resolved = tmp_path / "resolved.yaml"
    resolved.write_text(result.stdout)
    again = load_scenario(resolved).scenario
    assert again == load_scenario(path).scenario
    assert resolved_yaml(again) == result.stdout


@pytest.mark.parametrize("kind", list(KINDS))
def test_committed_schema_is_not_stale(kind):
    committed = (ROOT / "schemas" / schema_filename(kind)).read_text()
    assert committed == schema_text(kind), "run `ocl schema` and commit schemas/"


def test_schema_command_writes_valid_json(tmp_path):
    result = runner.invoke(app, ["schema", "-o", str(tmp_path)])
    assert result.exit_code == 0
    data = json.loads((tmp_path / "scenario.schema.json").read_text())
    assert "catenary" in data["properties"]


def test_shipped_scenarios_name_their_schema():
    for path in (ROOT / "scenarios").rglob("*.yaml"):
        first = path.read_text().splitlines()[0]
        assert first.startswith("# yaml-language-server: $schema="), path
        target = (path.parent / first.split("=", 1)[1]).resolve()
        assert target.is_file(), f"{path}: schema {target} missing"


def test_list_names_every_shipped_scenario():
    result = runner.invoke(app, ["list"])
    assert result.exit_code == 0
    for path in SHIPPED:
        assert path.stem in result.stdout
        assert yaml.safe_load(path.read_text())["name"] == path.stem


def test_every_command_has_help():
    for command in ["validate", "show", "schema", "list"]:
        result = runner.invoke(app, [command, "--help"])
        assert result.exit_code == 0 and "Usage" in result.output
