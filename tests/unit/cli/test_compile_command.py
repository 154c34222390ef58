"""`ocl compile` prints the model size and the wave characteristics, and warns above 0.7·c."""

from pathlib import Path

from typer.testing import CliRunner

from ocl_sim.cli import app

ROOT = Path(__file__).resolve().parents[3]
runner = CliRunner()


def test_compile_summary_annexA_id1():
    result = runner.invoke(app, ["compile", str(ROOT / "scenarios" / "annexA_id1.yaml")])
    assert result.exit_code == 0, result.output
    assert "DOFs" in result.stdout and "droppers 450" in result.stdout  # 50 spans × 9 droppers
    assert "contact wire 127.7 m/s" in result.stdout  # √(22000/1.35)
    assert "WARNING" not in result.stdout


def test_compile_warns_above_seventy_percent_of_wave_speed(scenario_copy):
    path = scenario_copy("annexA_id1.yaml")
    path.write_text(path.read_text().replace("speed_kmh: 275", "speed_kmh: 340"))
    result = runner.invoke(app, ["compile", str(path)])
    assert result.exit_code == 0, result.output
    assert "WARNING" in result.stdout  # 94.4 m/s > 0.7 · 127.7 m/s


def test_compile_bad_input_exits_2(scenario_copy):
    path = scenario_copy("annexA_id1.yaml")
    path.write_text(path.read_text().replace("speed_kmh: 275", "speed_kmh: -1"))
    result = runner.invoke(app, ["compile", str(path)])
    assert result.exit_code == 2
