"""Mast labels carried into the uplift checks of Table B.47 (M13, M14) and B.40."""

from ocl_sim.assess.checks import assess_line_test, labelled_uplift_mm
from ocl_sim.assess.inputs import load_scenario
from ocl_sim.paths import scenarios_dir
from ocl_sim.run.geometry import support_labels


def test_annexB2_labels_reach_the_support_names():
    sc = load_scenario(scenarios_dir() / "annexB2.yaml").scenario
    labels = support_labels(sc)
    assert "M13" in labels.values() and "M14" in labels.values()
    assert len(set(labels.values())) == len(labels)


def _res(index, ups):
    return {
        "index": index,
        "mean_N": 143.0,
        "std_N": 27.0,
        "std_0_5_N": 19.8,
        "std_5_20_N": 17.3,
        "std_0_20_N": 26.3,
        "max_uplift_support_mm": max(u["uplift_mm"] for u in ups),
        "uplift_at_supports": ups,
    }


def test_uplift_checked_at_the_named_masts():
    ups = [
        {"support": "TL/13", "x_m": 293.06, "uplift_mm": 50.0, "label": "M13"},
        {"support": "TL/14", "x_m": 356.04, "uplift_mm": 80.0, "label": "M14"},
        {"support": "TL/15", "x_m": 419.0, "uplift_mm": 99.0},
    ]
    assert labelled_uplift_mm({"uplift_at_supports": ups}, "uplift_M13_mm") == 50.0
    assert labelled_uplift_mm({"uplift_at_supports": ups}, "uplift_M99_mm") != 50.0  # NaN
    checks = {c["quantity"]: c for c in assess_line_test([_res(1, ups)], "B.47")}
    m13, m14 = checks["uplift_M13_mm"], checks["uplift_M14_mm"]
    # B.47 P1: 47 mm at M13, 52 mm at M14; Table 2: −10/+20 mm
    assert (m13["lower"], m13["upper"], m13["value"], m13["passed"]) == (37.0, 67.0, 50.0, True)
    assert (m14["lower"], m14["upper"], m14["value"], m14["passed"]) == (42.0, 72.0, 80.0, False)
    # B.40: the largest over the section's supports
    b40 = {c["quantity"]: c for c in assess_line_test([_res(1, ups)], "B.40")}
    assert b40["max_uplift_mm"]["value"] == 99.0
