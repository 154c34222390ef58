"""The static check of clause 7.3 on the Annex A reference lines (Tables A.2–A.4, Table 1)."""

import json
import math
from pathlib import Path

import pytest

from ocl_sim.assess.inputs import load_scenario
from ocl_sim.assess.static_check import run_static_check
from ocl_sim.standards.static_tables import static_reference

SCENARIOS = Path(__file__).resolve().parents[2] / "scenarios"
CASES = {"annexA_id1": "A.2", "annexA_id3": "A.3", "annexA_id5": "A.4"}
POINT_KEYS = {"kind", "index", "cw", "x_m", "presag_mm", "elasticity_mm_N", "dropper_length_m"}
CHECK_KEYS = {"quantity", "x_m", "value", "reference", "tolerance", "passed", "clause"}


@pytest.fixture(scope="module", params=sorted(CASES))
def result(request):
    scenario = load_scenario(SCENARIOS / f"{request.param}.yaml").scenario
    return request.param, run_static_check(scenario)


def test_every_table_1_check_passes(result):
    name, res = result
    failed = [c for c in res["checks"] if not c["passed"]]
    assert not failed, failed
    assert res["verdict"] == "pass"


def test_all_points_of_the_table_are_checked(result):
    name, res = result
    ref = static_reference(CASES[name])
    n = len(ref.points)
    quantities = [c["quantity"] for c in res["checks"]]
    assert quantities.count("elasticity") == n
    assert quantities.count("contact_wire_position") == n
    assert quantities.count("dropper_length") == n - 2
    assert all(c["clause"] == "7.3, Table 1" for c in res["checks"])


def test_result_format(result):
    name, res = result
    assert set(res) == {
        "scenario",
        "force_N",
        "span",
        "points",
        "elasticity_curve",
        "checks",
        "verdict",
    }
    assert res["scenario"] == name and res["force_N"] == 200.0
    assert set(res["span"]) == {"tension_length", "index", "start_m", "length_m"}
    ref = static_reference(CASES[name])
    assert res["span"]["length_m"] == pytest.approx(ref.span_length_m)
    for p in res["points"]:
        assert set(p) == POINT_KEYS
        assert (p["dropper_length_m"] is None) == (p["kind"] == "support")
    for c in res["checks"]:
        assert set(c) == CHECK_KEYS
    xs = [x for x, _ in res["elasticity_curve"]]
    assert xs[0] == 0.0 and xs[-1] == pytest.approx(ref.span_length_m)
    assert max(b - a for a, b in zip(xs, xs[1:], strict=False)) <= 0.5 + 1e-9
    assert all(math.isfinite(e) and e > 0 for _, e in res["elasticity_curve"])
    json.dumps(res, allow_nan=False)


def test_middle_span_of_the_uniform_line(result):
    name, res = result
    scenario = load_scenario(SCENARIOS / f"{name}.yaml").scenario
    n = scenario.catenary.uniform.n_spans
    assert res["span"]["index"] == n // 2 + 1
    assert res["span"]["start_m"] == pytest.approx(n // 2 * scenario.catenary.uniform.span_length_m)
