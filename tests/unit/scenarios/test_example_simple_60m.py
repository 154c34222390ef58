"""The example of a user's own line, ``scenarios/examples/simple_60m_250kmh.yaml``: written with
the layout generator and library names, judged for acceptance, long enough for the run-in of
clause 8."""

import pytest
import yaml
from builders import COMPONENTS, SCENARIOS

from ocl_sim.assess.inputs import load_scenario
from ocl_sim.model.compile import compile_model
from ocl_sim.run.plan import ADVISORY_RUN_IN_SPANS, END_CLEARANCE_SPANS, plan_run
from ocl_sim.spec.files import resolved_yaml

EXAMPLE = SCENARIOS / "examples" / "simple_60m_250kmh.yaml"
SPAN_M = 60.0
N_SPANS = 25


@pytest.fixture(scope="module")
def loaded():
    return load_scenario(EXAMPLE)


def test_written_with_the_generator_and_library_names():
    raw = yaml.safe_load(EXAMPLE.read_text())
    assert raw["catenary"]["include"] == "ocl:catenaries/annexA_ac_simple"
    assert raw["pantographs"]["AC"]["include"] == "ocl:pantographs/annexA_ac"
    (tl,) = raw["catenary"]["tension_lengths"]
    assert set(tl) == {"name", "layout"}
    assert raw["validation"]["dynamic"]["kind"] == "acceptance"


def test_includes_come_from_the_library(loaded):
    assert COMPONENTS / "pantographs" / "annexA_ac.yaml" in loaded.files
    assert COMPONENTS / "catenaries" / "annexA_ac_simple.yaml" in loaded.files


def test_generated_line(loaded):
    cat = loaded.scenario.catenary
    assert cat.uniform is None
    (tl,) = cat.tension_lengths
    assert [s.x_m for s in tl.supports] == [SPAN_M * i for i in range(N_SPANS + 1)]
    assert {s.cw_height_m for s in tl.supports} == {5.3}
    assert {round(s.mw_height_m - s.cw_height_m, 9) for s in tl.supports} == {1.2}
    assert [s.cw_stagger_m for s in tl.supports[:3]] == [0.2, -0.2, 0.2]
    assert {(s.length_m, s.droppers) for s in tl.spans} == {(SPAN_M, "span60")}
    # wires of the Annex A AC simple line (Table A.1)
    assert cat.wires.contact.tension_N == 22000 and cat.wires.messenger.tension_N == 16000


def test_dropper_design(loaded):
    cat = loaded.scenario.catenary
    table = cat.dropper_tables["span60"]
    assert 5 <= len(table.positions_m) <= 7
    # pre-sag 0.1 % of the span at mid span, none at the outer droppers
    assert max(table.presag_mm) == pytest.approx(1e-3 * SPAN_M * 1000)
    assert table.presag_mm[0] == table.presag_mm[-1] == 0
    assert cat.steady_arm.uplift_clearance_mm is not None


def test_acceptance_at_250_kmh(loaded):
    sc = loaded.scenario
    assert sc.operation.speed_kmh == 250
    assert sc.validation.dynamic.kind == "acceptance" and sc.validation.dynamic.system == "AC"


def test_line_is_long_enough_for_run_in_and_anchor(loaded):
    sc = loaded.scenario
    plan = plan_run(compile_model(sc), sc)
    assert plan.section_m == (12 * SPAN_M, 22 * SPAN_M)  # supports 13 to 23: ten spans
    assert min(plan.run_in_m) >= ADVISORY_RUN_IN_SPANS * SPAN_M
    assert plan.end_clearance_m >= END_CLEARANCE_SPANS * SPAN_M
    assert not [a for a in plan.advisories if "run-in" in a]


def test_show_output_validates_unchanged(loaded, tmp_path):
    resolved = tmp_path / "resolved.yaml"
    resolved.write_text(resolved_yaml(loaded.scenario))
    assert load_scenario(resolved).scenario == loaded.scenario
