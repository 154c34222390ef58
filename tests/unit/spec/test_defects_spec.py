"""catenary.defects in the scenario language: what loads, and where the errors point."""

from pathlib import Path

import pytest
from builders import line_of, located_errors, short_scenario_text

from ocl_sim.assess.inputs import load_scenario


def text(defects: str) -> str:
    return short_scenario_text(static=False).replace(
        "  uniform: {n_spans: 10}\n", "  uniform: {n_spans: 10}\n" + defects
    )


def test_a_defects_block_loads(tmp_path):
    path = tmp_path / "s.yaml"
    path.write_text(
        text(
            "  defects:\n    seed: 4\n    cw_height_supports_mm: 15\n    cw_stagger_mm: 30\n"
            "    zones: [{from_m: 100, to_m: 200, cw_height_supports_mm: 10, label: bridge}]\n"
        )
    )
    d = load_scenario(path).scenario.catenary.defects
    assert (d.seed, d.distribution, d.cw_height_supports_mm) == (4, "uniform", 15.0)
    assert d.cw_height_droppers_mm is None and d.zones[0].label == "bridge"


@pytest.mark.parametrize(
    ("block", "path_suffix", "needle", "words"),
    [
        (
            "  defects: {seed: 1, dropper_length_mm: 5}\n",
            "catenary.defects.dropper_length_mm",
            "dropper_length_mm",
            "expected cw_height_droppers_mm",
        ),
        (
            "  defects: {seed: 1, cw_height_supports_mm: 15,"
            " zones: [{from_m: 0, to_m: 50, dropper_length_mm: 2}]}\n",
            "catenary.defects.zones[0].dropper_length_mm",
            "dropper_length_mm",
            "expected cw_height_droppers_mm",
        ),
        ("  defects: {seed: 1}\n", "catenary.defects", "defects:", "no tolerance given"),
        (
            "  defects: {seed: 1, cw_stagger_mm: 30, zones: [{from_m: 50, to_m: 50}]}\n",
            "catenary.defects.zones[0]",
            "zones",
            "is not after from_m",
        ),
        (
            "  defects: {seed: -1, cw_stagger_mm: 30}\n",
            "catenary.defects.seed",
            "seed",
            "greater than or equal to 0",
        ),
        (
            "  defects: {seed: 1, cw_stagger_mm: -3}\n",
            "catenary.defects.cw_stagger_mm",
            "cw_stagger_mm",
            "greater than or equal to 0",
        ),
        (
            "  defects: {seed: 1, cw_stagger_mm: 3, distribution: gauss}\n",
            "catenary.defects.distribution",
            "distribution",
            "uniform",
        ),
    ],
)
def test_located_errors(tmp_path: Path, block, path_suffix, needle, words):
    path = tmp_path / "s.yaml"
    path.write_text(text(block))
    (m,) = located_errors(load_scenario, path)
    assert m["path"] == path_suffix
    assert words in m["msg"]
    assert int(m["line"]) == line_of(path, needle)
