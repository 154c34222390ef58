"""Accuracy Q of a pantograph model (ocl_sim.assess.pantograph_accuracy, EN 50318:2018 6.3,
eq. (5), NOTE 2) and the 6.3 numbers of the standards' data file."""

import math

import numpy as np
import pytest
import yaml
from builders import COMPONENTS

from ocl_sim.assess.pantograph_accuracy import (
    PantographAccuracy,
    accuracy_Q_pct,
    pantograph_accuracy,
)
from ocl_sim.model.pantograph import pantograph_matrices
from ocl_sim.solve.rig import apparent_mass_linear
from ocl_sim.spec.pantograph import PantographSpec
from ocl_sim.standards.pantograph_validation import pantograph_validation

RULES = pantograph_validation()


def _ac() -> PantographSpec:
    text = (COMPONENTS / "pantographs" / "annexA_ac.yaml").read_text()
    return PantographSpec.model_validate(yaml.safe_load(text))


def _q_by_hand(f, model, meas, lo, hi):
    """Eq. (5) as a plain loop: the points of [lo, hi] with |m_meas| ≥ 2 kg, re-indexed."""
    pts = [(fi, abs(a), abs(b)) for fi, a, b in zip(f, model, meas, strict=True)]
    pts = [p for p in pts if lo <= p[0] <= hi and p[2] >= 2.0]
    total = 0.0
    for i in range(len(pts) - 1):
        total += (pts[i + 1][0] - pts[i][0]) * abs(1 - math.log(pts[i][1]) / math.log(pts[i][2]))
    return (1 - total / (pts[-1][0] - pts[0][0])) * 100


def test_the_6_3_numbers():
    assert RULES.frequency_range_Hz == (0.5, 20.0)
    assert RULES.low_band_Hz == (0.5, 5.0)
    assert RULES.min_accuracy_pct == 90.0
    assert RULES.min_measured_apparent_mass_kg == 2.0
    f = RULES.frequencies_Hz()
    assert f.size == 40 and f[0] == 0.5 and f[-1] == 20.0
    np.testing.assert_allclose(np.diff(f), 0.5)
    assert RULES.amplitude_N(143.0) == pytest.approx(21.45)  # 15 % of F_m governs
    assert RULES.amplitude_N(100.0) == 20.0  # 20 N governs


def test_identical_curves_give_100():
    f = RULES.frequencies_Hz()
    m = apparent_mass_linear(*pantograph_matrices(_ac()), f)
    assert accuracy_Q_pct(f, m, m) == 100.0
    assert accuracy_Q_pct(f, m, m, RULES.low_band_Hz) == 100.0


def test_four_points_by_hand():
    # f = 0.5, 1, 2, 4 Hz; deviations |1 − ln m/ln M| at the first three points (the last
    # point's value does not enter eq. (5)):
    #   |1 − ln 12/ln 10| = 0.0791812, 0, |1 − ln 2.5/ln 3| = 0.1659562
    # Q = (1 − (0.5·0.0791812 + 1·0 + 2·0.1659562)/3.5)·100 = 89.38563 %
    f = [0.5, 1.0, 2.0, 4.0]
    model = [12.0, 5.0, 2.5, 1.0]
    meas = [10.0, 5.0, 3.0, 20.0]
    assert accuracy_Q_pct(f, model, meas) == pytest.approx(89.38563, abs=1e-5)
    # the log base does not matter, complex inputs count by their magnitude
    phase = np.exp(1j * np.array([0.1, 2.0, -1.0, 3.0]))
    assert accuracy_Q_pct(f, np.array(model) * phase, meas) == pytest.approx(89.38563, abs=1e-5)


def test_measured_below_2_kg_is_excluded():
    f = [0.5, 1.0, 2.0, 4.0, 8.0]
    model = [12.0, 5.0, 9.0, 2.5, 3.0]
    meas = [10.0, 5.0, 1.99, 3.0, 2.0]  # 1.99 kg excluded, exactly 2 kg kept
    kept = [0, 1, 3, 4]
    expected = _q_by_hand([f[i] for i in kept], [model[i] for i in kept],
                          [meas[i] for i in kept], 0.5, 20.0)  # fmt: skip
    assert accuracy_Q_pct(f, model, meas) == pytest.approx(expected, rel=1e-12)
    # the first point excluded: f_1 becomes 1 Hz in the normalisation 1/(f_n − f_1)
    meas_first = [1.0, 5.0, 4.0, 3.0, 2.5]
    expected = _q_by_hand(f[1:], model[1:], meas_first[1:], 0.5, 20.0)
    assert accuracy_Q_pct(f, model, meas_first) == pytest.approx(expected, rel=1e-12)
    with pytest.raises(ValueError, match="fewer than 2"):
        accuracy_Q_pct(f, model, [1.0, 1.0, 1.0, 1.0, 3.0])


def test_band_selects_its_points():
    f = RULES.frequencies_Hz()
    rng = np.random.default_rng(5)
    meas = 2.5 + 30 * rng.random(f.size)
    model = meas * (1 + 0.3 * rng.standard_normal(f.size)) ** 2 + 0.1
    for lo, hi in (RULES.frequency_range_Hz, RULES.low_band_Hz, (5.0, 20.0)):
        got = accuracy_Q_pct(f, model, meas, (lo, hi))
        assert got == pytest.approx(_q_by_hand(f, model, meas, lo, hi), rel=1e-12)


def test_done_when_ac_pantograph_against_its_head_mass_changed_by_20_pct():
    """m_3 of Figure A.4 / Table A.5 is the head (NOTE 4: "mass of pantograph head"); our
    chain lists stages head first, so it is stage 0 (label "m3")."""
    spec = _ac()
    assert spec.stages[0].label == "m3"
    data = spec.model_dump()
    data["stages"][0]["mass_kg"] *= 1.2
    changed = PantographSpec.model_validate(data)
    f = RULES.frequencies_Hz()
    model = apparent_mass_linear(*pantograph_matrices(spec), f)
    rig = apparent_mass_linear(*pantograph_matrices(changed), f)
    result = pantograph_accuracy(f, model, rig)
    assert result.q_full_pct == pytest.approx(_q_by_hand(f, model, rig, 0.5, 20.0), rel=1e-12)
    assert result.q_low_pct == pytest.approx(_q_by_hand(f, model, rig, 0.5, 5.0), rel=1e-12)
    assert result.q_full_pct < 100.0
    assert result.passed == (result.q_full_pct > 90.0 and result.q_low_pct > 90.0)


@pytest.mark.parametrize(("power", "q", "passed"), [(1.05, 95.0, True), (1.15, 85.0, False)])
def test_verdict_by_the_90_pct_criterion(power, q, passed):
    # model = meas^p: ln m_model/ln m_meas = p at every point, so Q = (1 − |1 − p|)·100
    f = RULES.frequencies_Hz()
    meas = np.linspace(3.0, 40.0, f.size)
    result = pantograph_accuracy(f, meas**power, meas)
    assert isinstance(result, PantographAccuracy)
    assert result.q_full_pct == pytest.approx(q, abs=1e-9)
    assert result.q_low_pct == pytest.approx(q, abs=1e-9)
    assert result.passed is passed


def test_rejects_bad_inputs():
    with pytest.raises(ValueError, match="equal length"):
        accuracy_Q_pct([1.0, 2.0], [3.0], [3.0, 4.0])
    with pytest.raises(ValueError, match="increasing"):
        accuracy_Q_pct([2.0, 1.0], [3.0, 3.0], [3.0, 4.0])
    with pytest.raises(ValueError, match="non-zero"):
        accuracy_Q_pct([1.0, 2.0], [0.0, 3.0], [3.0, 4.0])
