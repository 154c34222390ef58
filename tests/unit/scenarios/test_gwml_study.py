"""The GWML study's shipped files (scenarios/realistic/gwml_study, docs/realistic_lines.md):
what source 003 gives is what the files say, and each step of realism adds what its section 5
says and nothing else. Nothing here runs a simulation."""

import re

import pytest
from builders import SCENARIOS

from ocl_sim.assess.inputs import load_scenario
from ocl_sim.batch.plan import load_sweep

STUDY = SCENARIOS / "realistic" / "gwml_study"


@pytest.fixture(scope="module")
def cases():
    sweep = load_sweep(STUDY / "study.yaml")
    return {c.id: c.scenario for c in sweep.cases}


def test_the_study_is_four_lines_at_100_and_110_percent_of_the_design_speed(cases):
    # source 003 Table 5.2: 225 and 247.5 km/h; the mean force of eq. (3.1)
    assert sorted(cases) == sorted(
        f"{line}_v{v}"
        for line in (
            "S2-two-straight-sections",
            "S4-seven-sections-curves",
            "S5-with-gradients",
            "S6-with-defects",
        )
        for v in ("225", "247.5")
    )
    for sc in cases.values():
        lead, trail = sc.operation.train
        assert (lead.distance_m, trail.distance_m) == (0, 100)  # section 5: 100 m apart
        assert sc.operation.start_chainage_m == 218.25  # Table 5.2
        f = lead.force
        v = sc.operation.speed_kmh
        assert f.static_force_N + f.coefficient_N_h2_km2 * v**2 == pytest.approx(
            {225: 119.1063, 247.5: 129.4186}[v], abs=1e-4
        )


def test_each_step_adds_what_the_source_says_and_nothing_else(cases):
    s2, s4, s5, s6 = (
        cases[f"{n}_v225"]
        for n in (
            "S2-two-straight-sections",
            "S4-seven-sections-curves",
            "S5-with-gradients",
            "S6-with-defects",
        )
    )
    spans = [sum(len(tl.spans) for tl in sc.catenary.tension_lengths) for sc in (s2, s4)]
    assert spans == [46, 6 * 23 + 25]  # section 4.1: 23 spans a section, 25 in section 7
    # S2 -> S4: the curves of Table 4.1 (S2's track is straight)
    assert [e.kind for e in s2.track.elements] == ["straight"]
    assert sum(e.length_m for e in s4.track.elements) == pytest.approx(8000.0)
    # S4 -> S5: only the contact-wire heights of sections 4 and 7 change (the gradient zones)
    for a, b in zip(s4.catenary.tension_lengths, s5.catenary.tension_lengths, strict=True):
        heights = [p.cw_height_m for p in a.supports], [p.cw_height_m for p in b.supports]
        assert (heights[0] != heights[1]) == (a.name in ("SC4", "SC7")), a.name
    assert min(p.cw_height_m for p in s5.catenary.tension_lengths[3].supports) < 4.5
    # S5 -> S6: the defects, nothing else of the line
    assert s5.catenary.defects is None and s6.catenary.defects.seed == 1
    assert s5.catenary.model_copy(update={"defects": None}) == s6.catenary.model_copy(
        update={"defects": None, "name": s5.catenary.name, "description": s5.catenary.description}
    )


def test_the_8km_scenario_is_the_study_s6_at_100_percent(cases):
    s6 = cases["S6-with-defects_v225"]
    shipped = load_scenario(SCENARIOS / "realistic" / "gwml_8km.yaml").scenario
    assert shipped.catenary == s6.catenary
    assert shipped.track == s6.track


def test_the_sensitivity_sweep_changes_one_assumption_a_row():
    sweep = load_sweep(STUDY / "sensitivity.yaml")
    assert len(sweep.cases) == 18
    by_id = {c.id: c for c in sweep.cases}
    base = by_id["as-assumed_v225"]
    study_s2 = load_sweep(STUDY / "study.yaml").cases[0].scenario
    assert base.scenario.catenary == study_s2.catenary
    assert base.scenario.solver == study_s2.solver

    def kind(path: str) -> str:  # both tension lengths' layouts, both ends of the overlap
        path = re.sub(r"tension_lengths\[\d\]", "tension_lengths[*]", path)
        return re.sub(r"lift_(start|end)_m", "lift_m", path)

    for case_id, case in by_id.items():
        if case_id.startswith("as-assumed") or not case_id.endswith("_v225"):
            continue
        changed = {
            kind(p)
            for p, v in case.values.items()
            if p not in ("description", "operation.speed_kmh") and v != base.values[p]
        }
        assert len(changed) == 1, (case_id, changed)
