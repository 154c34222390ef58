"""scenario.track in the scenario language: what loads, and where the errors point."""

from pathlib import Path

import pytest
from builders import line_of, located_errors, short_scenario_text

from ocl_sim.assess.inputs import load_scenario

CURVE = (
    "track:\n"
    "  elements:\n"
    "    - {kind: straight, length_m: 100}\n"
    "    - {kind: transition, length_m: 50}\n"
    "    - {kind: circular, length_m: 200, radius_m: RADIUS, direction: left, cant_mm: CANT}\n"
    "  head: {working_half_width_m: 0.6, height_above_rail_m: 5.3}\n"
)


def text(track: str) -> str:
    return short_scenario_text(static=False) + track


def curve(radius: str = "2400", cant: str = "150") -> str:
    return CURVE.replace("RADIUS", radius).replace("CANT", cant)


def test_a_track_block_loads(tmp_path):
    path = tmp_path / "s.yaml"
    path.write_text(text(curve()))
    t = load_scenario(path).scenario.track
    assert [e.kind for e in t.elements] == ["straight", "transition", "circular"]
    assert (t.gauge_m, t.start_x_m, t.stagger_reference) == (1.435, 0.0, "vertical")
    assert (t.elements[2].radius_m, t.elements[2].cant_mm) == (2400.0, 150.0)


def test_no_track_by_default(tmp_path):
    path = tmp_path / "s.yaml"
    path.write_text(text(""))
    assert load_scenario(path).scenario.track is None


@pytest.mark.parametrize(
    ("track", "path_suffix", "needle", "words"),
    [
        (curve(radius="0"), "track.elements[2].radius_m", "radius_m", "greater than 0"),
        (curve(radius="-4700"), "track.elements[2].radius_m", "radius_m", "greater than 0"),
        (curve(cant="250"), "track.elements[2].cant_mm", "cant_mm", "less than or equal to 200"),
        (curve(cant="-150"), "track.elements[2].cant_mm", "cant_mm", "greater than or equal"),
        (
            curve().replace(
                "working_half_width_m: 0.6, height_above_rail_m: 5.3", "working_half_width_m: 0.6"
            ),
            "track",
            "track:",
            "height_above_rail_m is needed",
        ),
        (
            curve().replace("{kind: straight, length_m: 100}", "{kind: transition, length_m: 100}"),
            "track",
            "track:",
            "both transitions",
        ),
        (
            curve().replace("direction: left", "direction: up"),
            "track.elements[2].direction",
            "direction",
            "left",
        ),
    ],
)
def test_located_errors(tmp_path: Path, track, path_suffix, needle, words):
    path = tmp_path / "s.yaml"
    path.write_text(text(track))
    (m,) = located_errors(load_scenario, path)
    assert m["path"] == path_suffix
    assert words in m["msg"]
    assert int(m["line"]) == line_of(path, needle)
