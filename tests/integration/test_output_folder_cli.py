"""Where results cannot go, and two scenarios of one name: exit status 2 with one line, before
anything runs, nothing written (issue 13, items 5 and 6), for ``ocl run`` (one after the other
and as a batch), ``ocl sweep`` and ``ocl certify``. Nothing here runs a simulation."""

import os
import re
from pathlib import Path

import pytest
from typer.testing import CliRunner

from ocl_sim.cli import app
from ocl_sim.results.atomic import output_folder_problem

runner = CliRunner()
ROOT = Path(__file__).resolve().parents[2]


def _bad_outputs(tmp_path: Path) -> dict[str, Path]:
    afile = tmp_path / "afile"
    afile.write_text("keep me\n", encoding="utf-8")
    bad = {
        "an existing file": afile,
        "a path under a file": afile / "sub" / "out",
        "/dev/null": Path("/dev/null"),
        "a read-only folder": Path("/proc/sys/ocl-out"),  # read-only, also for root
        "a pseudo file system": Path("/proc/ocl-out"),  # the bits say yes, mkdir says no
    }
    return bad


CASES = [
    "an existing file",
    "a path under a file",
    "/dev/null",
    "a read-only folder",
    "a pseudo file system",
]


def _entries(tmp_path: Path) -> set[str]:
    return {str(p.relative_to(tmp_path)) for p in tmp_path.rglob("*")}


def _assert_refused(result, out: Path) -> None:
    assert result.exit_code == 2, result.output
    lines = result.output.strip().splitlines()
    assert len(lines) == 1, result.output
    assert lines[0].startswith(f"{out}: "), lines[0]
    assert lines[0].endswith(", expected a folder you can write"), lines[0]
    assert "Traceback" not in result.output


@pytest.fixture
def short(tmp_path, short_scenario_factory):
    def make(name: str = "short_id1", file: str | None = None) -> Path:
        path = tmp_path / (file or f"{name}.yaml")
        path.write_text(short_scenario_factory(name), encoding="utf-8")
        return path

    return make


@pytest.mark.parametrize("what", CASES)
@pytest.mark.parametrize(
    "command",
    [["run"], ["run", "--jobs", "2"], ["sweep"], ["certify"]],
    ids=["run", "run-batch", "sweep", "certify"],
)
def test_an_output_folder_that_cannot_be_written_is_refused_first(tmp_path, short, command, what):
    scenario = short()
    if command[0] == "sweep":
        base = os.path.relpath(scenario, tmp_path)
        scenario = tmp_path / "study.yaml"
        scenario.write_text(
            "# yaml-language-server: $schema=../../schemas/sweep.schema.json\n"
            f"sweep:\n  name: s\n  base: {base}\n  grid:\n    operation.speed_kmh: [250, 300]\n",
            encoding="utf-8",
        )
    out = _bad_outputs(tmp_path)[what]
    before = _entries(tmp_path)
    result = runner.invoke(app, [command[0], str(scenario), *command[1:], "-o", str(out)])
    _assert_refused(result, out)
    assert _entries(tmp_path) == before  # nothing written
    assert (tmp_path / "afile").read_text(encoding="utf-8") == "keep me\n"


def test_a_folder_without_write_permission_is_refused(tmp_path, short):
    ro = tmp_path / "ro"
    ro.mkdir()
    ro.chmod(0o555)
    for out in (ro, ro / "new"):
        if os.geteuid() == 0:  # root writes there: the permission bits do not bind it
            assert output_folder_problem(out) is None
            continue
        result = runner.invoke(app, ["run", str(short()), "-o", str(out)])
        _assert_refused(result, out)
        assert "without write permission" in result.output
    assert list(ro.iterdir()) == []


def test_a_results_folder_that_is_a_file_is_refused(tmp_path, short):
    scenario = short("short_id1")
    out = tmp_path / "out"
    out.mkdir()
    (out / "short_id1").write_text("not a folder\n", encoding="utf-8")
    result = runner.invoke(app, ["run", str(scenario), "-o", str(out)])
    assert result.exit_code == 2, result.output
    assert (
        result.output.strip() == f"{out / 'short_id1'}: is a file, expected a folder you can write"
    )
    assert sorted(p.name for p in out.iterdir()) == ["short_id1"]


@pytest.mark.parametrize("batch", [[], ["--jobs", "2"]], ids=["sequential", "batch"])
def test_two_scenarios_of_one_name_are_refused_before_running(tmp_path, short, batch):
    a = short("same", "a.yaml")
    b = short("same", "b.yaml")
    c = short("other", "c.yaml")
    out = tmp_path / "out"
    result = runner.invoke(app, ["run", str(a), str(c), str(b), "-o", str(out), "-q", *batch])
    assert result.exit_code == 2, result.output
    (line,) = result.output.strip().splitlines()
    assert re.match(rf"^{re.escape(str(b))}:1:1: name: 'same' is also the name of .*a\.yaml", line)
    assert "expected distinct names" in line
    assert not out.exists()
    again = runner.invoke(app, ["run", str(a), str(a), "-o", str(out), "-q", *batch])
    assert again.exit_code == 2, again.output
    assert "a.yaml is given twice" in again.output
    assert not out.exists()


def test_certify_refuses_a_certificate_name_taken_by_a_folder(tmp_path, short):
    out = tmp_path / "cert"
    (out / "certificate.json").mkdir(parents=True)
    result = runner.invoke(app, ["certify", str(short()), "-o", str(out)])
    assert result.exit_code == 2, result.output
    assert "certificate.json: is a folder" in result.output
    assert sorted(p.name for p in out.iterdir()) == ["certificate.json"]
