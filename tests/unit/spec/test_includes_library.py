"""``include: ocl:NAME``: shipped components by name, from a scenario in any folder."""

from pathlib import Path

import pytest
from builders import COMPONENTS, ROOT, line_of, located_errors, short_scenario_text
from typer.testing import CliRunner

from ocl_sim.assess.inputs import load_scenario
from ocl_sim.cli import app
from ocl_sim.spec.library import component_names, components_listing, shipped_components
from ocl_sim.spec.loader import load_document

runner = CliRunner()


def by_name(text: str) -> str:
    """``short_scenario_text`` with every absolute include replaced by its library name."""
    for kind, name in [
        ("catenaries", "annexA_ac_simple"),
        ("pantographs", "annexA_ac"),
        ("solver", "default"),
    ]:
        text = text.replace(str(COMPONENTS / kind / f"{name}.yaml"), f"ocl:{kind}/{name}")
    return text


def test_library_names_load_the_same_scenario_as_paths(tmp_path):
    assert not tmp_path.is_relative_to(ROOT)  # a folder outside the checkout
    (tmp_path / "paths.yaml").write_text(short_scenario_text())
    named = by_name(short_scenario_text())
    assert "ocl:pantographs/annexA_ac" in named and str(COMPONENTS) not in named
    (tmp_path / "named.yaml").write_text(named)
    a = load_scenario(tmp_path / "paths.yaml")
    b = load_scenario(tmp_path / "named.yaml")
    assert a.scenario == b.scenario
    assert COMPONENTS / "pantographs" / "annexA_ac.yaml" in b.files


def test_yaml_suffix_is_optional(tmp_path):
    path = tmp_path / "c.yaml"
    path.write_text("wrapper: {include: ocl:pantographs/annexA_ac.yaml}\n")
    with_suffix = load_document(path).data
    path.write_text("wrapper: {include: ocl:pantographs/annexA_ac}\n")
    assert load_document(path).data == with_suffix
    assert with_suffix["wrapper"]["name"] == "AC reference pantograph (Table A.5)"


def test_unknown_name_lists_the_nearest(tmp_path):
    path = tmp_path / "x.yaml"
    path.write_text(by_name(short_scenario_text()).replace("annexA_ac}", "annexB9}"))
    (err,) = located_errors(load_scenario, path)
    assert err["path"] == "pantographs.AC.include"
    assert int(err["line"]) == line_of(path, "annexB9")
    assert err["msg"].startswith("no shipped component 'pantographs/annexB9', expected one of: ")
    assert "pantographs/annexB1" in err["msg"]
    assert err["msg"].endswith("(ocl list --components)")


@pytest.mark.parametrize(
    "target", ["ocl:../annexA_id1", "ocl:../../pyproject.toml", "ocl:/etc/hostname"]
)
def test_names_cannot_leave_the_library(tmp_path, target):
    path = tmp_path / "x.yaml"
    path.write_text(f"wrapper: {{include: {target!r}}}\n")
    (err,) = located_errors(load_document, path)
    assert err["path"] == "wrapper.include"
    assert "is outside the shipped component library" in err["msg"]


def test_empty_name_is_an_error(tmp_path):
    path = tmp_path / "x.yaml"
    path.write_text("wrapper: {include: 'ocl:'}\n")
    (err,) = located_errors(load_document, path)
    assert err["msg"].startswith("no shipped component ''")


def test_every_shipped_component_is_listed_by_kind():
    files = sorted(p for p in COMPONENTS.rglob("*.yaml"))
    assert [c.path for c in shipped_components()] == [
        COMPONENTS / f"{n}.yaml" for n in component_names()
    ]
    assert len(component_names()) == len(files)
    text = components_listing()
    for kind in ("catenaries", "pantographs", "solver"):
        assert f"\n{kind}:\n" in f"\n{text}"
    for path in files:
        assert f"ocl:{path.relative_to(COMPONENTS).with_suffix('').as_posix()} " in text


def test_listing_shows_a_one_line_description():
    (ac,) = [c for c in shipped_components() if c.name == "catenaries/annexA_ac_simple"]
    assert ac.kind == "catenaries"
    assert ac.description == (
        "Simple catenary, single contact wire, 55 m spans, messenger wire on spring–damper "
        "supports."
    )


def test_ocl_list_components():
    result = runner.invoke(app, ["list", "--components"])
    assert result.exit_code == 0, result.output
    assert result.stdout == components_listing()
    assert "ocl:pantographs/annexB1" in result.stdout


def test_every_listed_name_includes(tmp_path: Path):
    for name in component_names():
        path = tmp_path / "c.yaml"
        path.write_text(f"wrapper: {{include: ocl:{name}}}\n")
        assert isinstance(load_document(path).data["wrapper"], dict), name
