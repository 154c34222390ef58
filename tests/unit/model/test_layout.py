"""Generated tension lengths (``layout``): the same line as written support by support."""

import dataclasses
from pathlib import Path

import numpy as np
import pytest
import scipy.sparse as sp
from typer.testing import CliRunner

from ocl_sim.assess.inputs import load_scenario
from ocl_sim.cli import app
from ocl_sim.model.compile import compile_model
from ocl_sim.model.layout import expand_layouts, layout_cw_heights_m, layout_heights_m
from ocl_sim.spec.catenary import TensionLengthLayoutSpec
from ocl_sim.spec.files import check_document, resolved_yaml
from ocl_sim.spec.loader import load_document

runner = CliRunner()

TABLE = """  dropper_tables:
    d:
      positions_m: [4.5, 15.0, 25.0, 35.5]
      presag_mm: [0, 30, 30, 0]
"""


def scenario_text(tension_length: str) -> str:
    """A 6-span line of the AC simple wires with one tension length written as given."""
    return f"""name: layout_test
catenary:
  include: ocl:catenaries/annexA_ac_simple
  uniform: null
  dropper: {{stiffness_tension_N_m: 200000}}
{TABLE}  tension_lengths:
{tension_length}pantographs:
  AC: {{include: ocl:pantographs/annexA_ac}}
operation:
  speed_kmh: 200
  train:
    - {{pantograph: AC, distance_m: 0, force: {{kind: mean, mean_contact_force_N: 120}}}}
solver: {{include: ocl:solver/default}}
analysis:
  section:
    kind: supports
    start: {{tension_length: T, support: 2}}
    end: {{tension_length: T, support: 6}}
"""


LAYOUT = """    - name: T
      layout:
        span_lengths_m: [40.0, 40.0, 40.0, 40.0, 40.0, 40.0]
        start_x_m: 100.0
        contact_wire_height_m: 5.5
        encumbrance_m: 1.25
        cw_stagger_m: 0.25
        droppers: d
"""

SUPPORTS = "".join(
    f"        - {{x_m: {100.0 + 40.0 * i}, cw_height_m: 5.5, mw_height_m: 6.75, "
    f"cw_stagger_m: {0.25 if i % 2 == 0 else -0.25}}}\n"
    for i in range(7)
)
TYPED = (
    "    - name: T\n      supports:\n"
    + SUPPORTS
    + "      spans:\n"
    + "".join("        - {length_m: 40.0, droppers: d}\n" for _ in range(6))
)


def write(tmp_path: Path, name: str, text: str) -> Path:
    path = tmp_path / name
    path.write_text(text)
    return path


def same(a, b) -> bool:
    """Exact equality of two models: every array, matrix and field."""
    if dataclasses.is_dataclass(a):
        return type(a) is type(b) and all(
            same(getattr(a, f.name), getattr(b, f.name)) for f in dataclasses.fields(a)
        )
    if sp.issparse(a):
        return a.shape == b.shape and (a != b).nnz == 0
    if isinstance(a, np.ndarray):
        return a.dtype == b.dtype and np.array_equal(a, b, equal_nan=a.dtype.kind == "f")
    if isinstance(a, (tuple, list)):
        return len(a) == len(b) and all(same(x, y) for x, y in zip(a, b, strict=True))
    return a == b


def test_layout_compiles_to_the_model_of_the_typed_line(tmp_path):
    generated = write(tmp_path, "layout.yaml", scenario_text(LAYOUT))
    typed = write(tmp_path, "typed.yaml", scenario_text(TYPED))
    # check_document keeps the layout: the compilation expands it (model/compile.py)
    compact = check_document(load_document(generated))
    assert compact.catenary.tension_lengths[0].layout is not None
    a = compile_model(compact)
    b = compile_model(check_document(load_document(typed)))
    assert a.droppers.x_m.size == 24 and a.supports.x_m.size == 7
    assert same(a, b)


def test_loaded_layout_is_the_typed_line(tmp_path):
    generated = load_scenario(write(tmp_path, "layout.yaml", scenario_text(LAYOUT))).scenario
    typed = load_scenario(write(tmp_path, "typed.yaml", scenario_text(TYPED))).scenario
    assert generated.catenary.tension_lengths[0].layout is None
    assert resolved_yaml(generated) == resolved_yaml(typed)


def test_repeated_spans_equal_the_span_list(tmp_path):
    repeated = LAYOUT.replace(
        "span_lengths_m: [40.0, 40.0, 40.0, 40.0, 40.0, 40.0]", "spans: {length_m: 40.0, count: 6}"
    )
    a = load_scenario(write(tmp_path, "a.yaml", scenario_text(repeated))).scenario
    b = load_scenario(write(tmp_path, "b.yaml", scenario_text(LAYOUT))).scenario
    assert a == b


def test_gradient_changes_heights_linearly_over_its_spans():
    layout = TensionLengthLayoutSpec(
        span_lengths_m=[50.0, 40.0, 40.0, 60.0, 50.0],
        contact_wire_height_m=5.3,
        gradient={"permille": 2.5, "first_span": 2, "last_span": 4},
        encumbrance_m=1.2,
    )
    got = layout_cw_heights_m(layout)
    # spans 2–4 (40, 40, 60 m) rise 2.5 ‰ of their length: 0.1, 0.1, 0.15 m
    want = [5.3, 5.3, 5.4, 5.5, 5.65, 5.65]
    assert got == pytest.approx(want, abs=1e-12)  # float rounding of the running sum


def test_gradient_keeps_the_system_height_and_places_droppers_on_the_chord(tmp_path):
    graded = LAYOUT.replace(
        "        droppers: d\n",
        "        droppers: d\n        gradient: {permille: -5.0, first_span: 3, last_span: 3}\n",
    )
    sc = load_scenario(write(tmp_path, "g.yaml", scenario_text(graded))).scenario
    sup = sc.catenary.tension_lengths[0].supports
    cw = [s.cw_height_m for s in sup]
    assert cw[:3] == [5.5, 5.5, 5.5]
    assert cw[3:] == pytest.approx([5.3] * 4, abs=1e-12)
    assert all(s.mw_height_m - s.cw_height_m == pytest.approx(1.25, abs=1e-12) for s in sup)
    model = compile_model(sc)
    # a dropper with zero pre-sag sits on the chord of its span's contact-wire heights
    span3 = model.droppers.x_m == 180.0 + 4.5
    assert np.count_nonzero(span3) == 1
    chord = 5.5 + (5.3 - 5.5) * 4.5 / 40.0
    assert model.droppers.design_cw_height_m[span3][0] == pytest.approx(chord, abs=1e-12)


def test_expand_layouts_leaves_a_written_out_line_alone(tmp_path):
    sc = load_scenario(write(tmp_path, "typed.yaml", scenario_text(TYPED))).scenario
    assert expand_layouts(sc) is sc


def test_show_prints_the_generated_supports(tmp_path):
    path = write(tmp_path, "layout.yaml", scenario_text(LAYOUT))
    result = runner.invoke(app, ["show", str(path)])
    assert result.exit_code == 0, result.output
    assert "layout:" not in result.stdout
    assert "{x_m: 340.0, cw_height_m: 5.5, mw_height_m: 6.75, cw_stagger_m: 0.25}" in result.stdout
    assert result.stdout.count("{length_m: 40.0, droppers: d}") == 6


def test_ends_out_of_running_raise_both_wires_at_their_supports():
    layout = TensionLengthLayoutSpec(
        spans={"length_m": 55.0, "count": 6},
        contact_wire_height_m=4.7,
        encumbrance_m=1.2,
        lift_start_m=[0.5, 0.2],
        lift_end_m=[0.2, 0.5],
    )
    heights = layout_heights_m(layout)
    lift = [0.5, 0.2, 0.0, 0.0, 0.0, 0.2, 0.5]
    assert [cw for cw, _ in heights] == pytest.approx([4.7 + d for d in lift], abs=1e-12)
    assert [mw - cw for cw, mw in heights] == pytest.approx([1.2] * 7, abs=1e-12)


def test_lifts_longer_than_the_tension_length_are_refused():
    with pytest.raises(ValueError, match="expected at most 4 together"):
        TensionLengthLayoutSpec(
            spans={"length_m": 55.0, "count": 3},
            encumbrance_m=1.2,
            lift_start_m=[0.5, 0.2, 0.1],
            lift_end_m=[0.2, 0.5],
        )


OVERLAP = """    - name: T
      layout:
        spans: {length_m: 40.0, count: 6}
        start_x_m: 100.0
        contact_wire_height_m: 5.5
        encumbrance_m: 1.25
        droppers: d
        lift_end_m: [0.0, 0.5]
    - name: U
      layout:
        spans: {length_m: 40.0, count: 6}
        start_x_m: 220.0
        contact_wire_height_m: 5.5
        encumbrance_m: 1.25
        droppers: d
        lift_start_m: [0.5, 0.0]
"""


def test_an_overlap_of_two_generated_tension_lengths(tmp_path):
    # T runs 100–340 m, U 220–460 m: three shared spans (supports 220, 260, 300, 340 m). U comes
    # down from its anchor (220 m, +0.5 m) to the running height at 260 m; both wires run at
    # 5.5 m over the middle span 260–300 m; T rises to its anchor (340 m, +0.5 m) after it.
    sc = load_scenario(write(tmp_path, "ov.yaml", scenario_text(OVERLAP))).scenario
    t, u = sc.catenary.tension_lengths
    at = {s.x_m: s.cw_height_m for s in t.supports}
    au = {s.x_m: s.cw_height_m for s in u.supports}
    assert [at[x] for x in (220.0, 260.0, 300.0, 340.0)] == pytest.approx([5.5, 5.5, 5.5, 6.0])
    assert [au[x] for x in (220.0, 260.0, 300.0, 340.0)] == pytest.approx([6.0, 5.5, 5.5, 5.5])
    assert all(s.mw_height_m - s.cw_height_m == pytest.approx(1.25) for s in t.supports)
    model = compile_model(sc)
    assert [tl.name for tl in model.tension_lengths] == ["T", "U"]
