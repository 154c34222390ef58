"""The loader's bounds (ocl_sim/spec/budget.py): each reproducer is a located error, fast, never
a traceback."""

import os
import re
import time
from pathlib import Path

import pytest
from builders import COMPONENTS, ERROR_LINE, SCENARIOS, short_scenario_text

from ocl_sim.assess.inputs import load_scenario, validate_file
from ocl_sim.errors import ScenarioError
from ocl_sim.spec import budget, includes, reading, safe_yaml
from ocl_sim.spec.loader import load_document


def _error(path: Path, seconds: float = 2.0) -> re.Match:
    start = time.perf_counter()
    with pytest.raises(ScenarioError) as info:
        load_document(path)
    assert time.perf_counter() - start < seconds
    (line,) = info.value.messages
    match = ERROR_LINE.match(line)
    assert match, line
    return match


def _write(path: Path, text: str) -> Path:
    path.write_text(text, encoding="utf-8")
    return path


def test_limits_are_far_above_what_the_shipped_library_needs():
    worst = {"files": 0, "bytes": 0, "values": 0}
    for path in sorted(SCENARIOS.glob("*.yaml")):
        doc = load_document(path)
        worst["files"] = max(worst["files"], len(doc.files))
        worst["bytes"] = max(worst["bytes"], sum(p.stat().st_size for p in doc.files))
        worst["values"] = max(worst["values"], len(doc.marks))
    assert worst["files"] - 1 <= budget.MAX_INCLUDES / 50
    assert worst["bytes"] <= budget.MAX_TOTAL_BYTES / 100
    assert max(p.stat().st_size for p in SCENARIOS.rglob("*.yaml")) <= budget.MAX_FILE_BYTES / 100
    assert worst["values"] <= budget.MAX_NODES / 50


def test_billion_laughs_is_stopped_at_once(tmp_path):
    lines = ["a0: &a0 [x, x, x, x, x, x, x, x, x]"]
    lines += [f"a{i}: &a{i} [" + ", ".join([f"*a{i - 1}"] * 9) + "]" for i in range(1, 10)]
    m = _error(_write(tmp_path / "bomb.yaml", "\n".join(lines) + "\n"), seconds=0.5)
    assert "more than 250,000 values once aliases are expanded" in m["msg"]
    assert m["path"].startswith("a5")  # the first level past the budget


def test_recursive_alias(tmp_path):
    m = _error(_write(tmp_path / "r.yaml", "x: &r [*r]\n"))
    assert (m["line"], m["col"], m["path"]) == ("1", "8", "x[0]")
    assert "recursive alias *r" in m["msg"]


def test_too_many_aliases(tmp_path):
    text = "m: &m 1\nmany: [" + ", ".join(["*m"] * (budget.MAX_ALIASES + 1)) + "]\n"
    m = _error(_write(tmp_path / "a.yaml", text))
    assert "aliases" in m["msg"] and m["path"].startswith("many[")


@pytest.mark.parametrize("depth", [100, 1000, 100_000])
def test_deep_nesting(tmp_path, depth):
    m = _error(_write(tmp_path / "deep.yaml", "x: " + "[" * depth + "]" * depth + "\n"))
    assert "nesting" in m["msg"]


def test_deep_nesting_through_includes(tmp_path):
    for i in range(40):
        _write(tmp_path / f"n{i}.yaml", f"a: {{b: {{include: n{i + 1}.yaml}}}}\n")
    _write(tmp_path / "n40.yaml", "z: 1\n")
    m = _error(tmp_path / "n0.yaml")
    assert "nesting deeper than 64 levels (includes counted)" in m["msg"]


def test_exponential_include_fan_out(tmp_path):
    for i in range(25):
        _write(
            tmp_path / f"f{i}.yaml",
            f"a: {{include: f{i + 1}.yaml}}\nb: {{include: f{i + 1}.yaml}}\n",
        )
    _write(tmp_path / "f25.yaml", "z: 1\n")
    m = _error(tmp_path / "f0.yaml")
    assert "more than 256 includes" in m["msg"] and m["path"].endswith(".include")


def test_total_bytes_are_bounded(tmp_path, monkeypatch):
    monkeypatch.setattr(reading, "MAX_TOTAL_BYTES", 3000)
    _write(tmp_path / "leaf.yaml", "x: " + "y" * 1000 + "\n")
    _write(tmp_path / "top.yaml", "".join(f"k{i}: {{include: leaf.yaml}}\n" for i in range(5)))
    m = _error(tmp_path / "top.yaml")
    assert "more than 3,000 bytes read" in m["msg"] and m["line"] == "3"


def test_a_file_over_the_size_limit_is_not_read(tmp_path):
    big = tmp_path / "big.yaml"
    with big.open("wb") as fh:
        fh.truncate(budget.MAX_FILE_BYTES + 1)
    m = _error(big)
    assert "larger than 4,194,304 bytes" in m["msg"]


def test_a_fifo_is_refused_without_blocking(tmp_path):
    os.mkfifo(tmp_path / "pipe.yaml")
    _write(tmp_path / "s.yaml", "catenary: {include: pipe.yaml}\n")
    m = _error(tmp_path / "s.yaml")
    assert "FIFO" in m["msg"] and m["path"] == "catenary.include" and m["line"] == "1"
    m = _error(tmp_path / "pipe.yaml")  # named on the command line
    assert "FIFO" in m["msg"] and validate_file  # kind_of_file does not block either
    with pytest.raises(ScenarioError):
        validate_file(tmp_path / "pipe.yaml")


@pytest.mark.parametrize("device", ["/dev/zero", "/dev/urandom", "/dev/null"])
def test_devices_are_refused(tmp_path, device, monkeypatch):
    if not Path(device).exists():
        pytest.skip(f"no {device}")
    monkeypatch.setenv(includes.INCLUDE_PATH_ENV, "/dev")  # past the confinement: the type check
    m = _error(_write(tmp_path / "s.yaml", f"x: {{include: {device}}}\n"))
    assert "is a device, expected a regular YAML file" in m["msg"]
    m = _error(Path(device))
    assert "is a device" in m["msg"]


def test_a_folder_is_refused(tmp_path):
    (tmp_path / "sub").mkdir()
    m = _error(_write(tmp_path / "s.yaml", "x: {include: sub}\n"))
    assert "is a folder" in m["msg"]


def test_symlink_loop(tmp_path):
    (tmp_path / "a.yaml").symlink_to("b.yaml")
    (tmp_path / "b.yaml").symlink_to("a.yaml")
    m = _error(_write(tmp_path / "s.yaml", "x: {include: a.yaml}\n"))
    assert "loop of symbolic links" in m["msg"] and m["path"] == "x.include"
    m = _error(tmp_path / "a.yaml")
    assert "loop of symbolic links" in m["msg"]


@pytest.mark.parametrize("target", ['"a\\0b"', '"a\\nb"', "''", "12", "[a]", "{a: b}", "null"])
def test_include_must_be_a_plain_path(tmp_path, target):
    m = _error(_write(tmp_path / "s.yaml", f"x: {{include: {target}}}\n"))
    assert m["path"] == "x.include" and m["line"] == "1"


@pytest.mark.parametrize("target", ["/etc/hostname", "../outside/c.yaml", "../../../../etc/passwd"])
def test_includes_are_confined(tmp_path, target):
    (tmp_path / "outside").mkdir()
    _write(tmp_path / "outside" / "c.yaml", "z: 1\n")
    case = tmp_path / "case"
    case.mkdir()
    m = _error(_write(case / "s.yaml", f"x: {{include: {target}}}\n"))
    assert "is outside the scenario's folder" in m["msg"] and includes.INCLUDE_PATH_ENV in m["msg"]


def test_a_symlink_out_of_the_tree_is_confined_too(tmp_path):
    (tmp_path / "outside").mkdir()
    _write(tmp_path / "outside" / "c.yaml", "z: 1\n")
    (tmp_path / "case").mkdir()
    (tmp_path / "case" / "c.yaml").symlink_to(tmp_path / "outside" / "c.yaml")
    m = _error(_write(tmp_path / "case" / "s.yaml", "x: {include: c.yaml}\n"))
    assert "outside" in m["msg"]


def test_the_include_path_setting_widens_the_tree(tmp_path, monkeypatch):
    (tmp_path / "lib").mkdir()
    _write(tmp_path / "lib" / "c.yaml", "z: 1\n")
    (tmp_path / "case").mkdir()
    case = _write(tmp_path / "case" / "s.yaml", "x: {include: ../lib/c.yaml}\n")
    with pytest.raises(ScenarioError):
        load_document(case)
    monkeypatch.setenv(
        includes.INCLUDE_PATH_ENV, os.pathsep.join(["/nonexistent", str(tmp_path / "lib")])
    )
    assert load_document(case).data == {"x": {"z": 1}}
    monkeypatch.delenv(includes.INCLUDE_PATH_ENV)
    assert load_document(case, include_path=[tmp_path / "lib"]).data == {"x": {"z": 1}}


def test_the_shipped_library_is_allowed_from_anywhere(tmp_path):
    """Absolute and ``../`` paths into the shipped library work from any folder (tests use them)."""
    case = _write(tmp_path / "short.yaml", short_scenario_text())
    assert load_scenario(case).scenario.name == "short_id1"
    relative = os.path.relpath(COMPONENTS / "solver" / "default.yaml", tmp_path)
    doc = load_document(_write(tmp_path / "s.yaml", f"solver: {{include: {relative}}}\n"))
    assert doc.data["solver"]["integrator"] == "newmark"


def test_control_character_is_located_with_its_field(tmp_path):
    m = _error(_write(tmp_path / "c.yaml", "name: x\noperation:\n  speed_kmh: 2\x0175\n"))
    assert (m["line"], m["col"], m["path"]) == ("3", "15", "operation.speed_kmh")
    assert "U+0001" in m["msg"]


def test_utf8_error_is_located_with_its_field(tmp_path):
    path = tmp_path / "u.yaml"
    path.write_bytes(b"name: x\ncatenary:\n  name: caf\xe9\n")
    m = _error(path)
    assert (m["line"], m["col"], m["path"]) == ("3", "12", "catenary.name")
    assert "not UTF-8" in m["msg"]


def test_syntax_error_names_the_field(tmp_path):
    m = _error(_write(tmp_path / "y.yaml", "name: x\noperation:\n  speed_kmh: [275\n  other: 1\n"))
    assert m["path"].startswith("operation.speed_kmh")


@pytest.mark.parametrize(
    "text, expect",
    [
        ("a: !!python/object/apply:os.system [ls]\n", "not supported"),
        ("a: !!python/name:os.system\n", "could not determine a constructor"),
        ("a: !!set {x, y}\n", "not supported"),
        ("b: &b {x: 1}\nc: {<<: *b}\n", "merge keys"),
        ("a: " + "1" * 5000 + "\n", "cannot be read as int"),
        ("a: 2020-13-45\n", "cannot be read as timestamp"),
        ("? [a]\n: 1\n", "key is a list"),
        ("a: 1\n---\nb: 2\n", "second document"),
    ],
)
def test_values_that_are_not_plain_yaml(tmp_path, text, expect):
    m = _error(_write(tmp_path / "t.yaml", text))
    assert expect in m["msg"]


def test_messages_stay_on_one_line(tmp_path):
    path = _write(tmp_path / "s.yaml", 'x: {include: "no\\nsuch.yaml"}\n"a\\nb": 1\n')
    with pytest.raises(ScenarioError) as info:
        load_document(path)
    assert all("\n" not in m for m in info.value.messages)


def test_the_pure_python_parser_gives_the_same_result(tmp_path, monkeypatch):
    """Where PyYAML lacks libyaml the loader falls back to PyYAML's own parser."""
    fast = {p.name: load_document(p).data for p in sorted(SCENARIOS.glob("*.yaml"))}
    monkeypatch.setattr(safe_yaml, "LIBYAML_PARSER", None)
    assert {p.name: load_document(p).data for p in sorted(SCENARIOS.glob("*.yaml"))} == fast
    m = _error(_write(tmp_path / "y.yaml", "name: x\noperation:\n  speed_kmh: [275\n"))
    assert "YAML syntax error" in m["msg"] and m["path"].startswith("operation.speed_kmh")
    m = _error(_write(tmp_path / "r.yaml", "x: &r [*r]\n"))
    assert "recursive alias" in m["msg"]
    m = _error(_write(tmp_path / "d.yaml", "x: " + "[" * 5000 + "]" * 5000 + "\n"))
    assert "nesting" in m["msg"]
    (tmp_path / "n.yaml").write_bytes(b"a: 1\nb: \x00\xff\n")  # PyYAML's reader rejects the NUL
    m = _error(tmp_path / "n.yaml")
    assert "byte 0xff is not UTF-8" in m["msg"] and (m["line"], m["col"]) == ("2", "5")


def test_a_long_include_chain_is_stopped(tmp_path):
    for i in range(300):
        _write(tmp_path / f"c{i}.yaml", f"include: c{i + 1}.yaml\n")
    _write(tmp_path / "c300.yaml", "z: 1\n")
    m = _error(tmp_path / "c0.yaml")
    assert "includes nested more than 64 files deep" in m["msg"]
