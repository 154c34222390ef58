"""The median of the contact force (``median_N``, seed 004 Figure 8): the statistic itself, and
``summary.json`` of an older version, without it, still read."""

import numpy as np
import pytest
from builders import pantograph_dict

from ocl_sim.post.statistics import contact_force_statistics, median_force_N
from ocl_sim.results.pantograph_results import PantographResult
from ocl_sim.spec.sweep import METRICS


@pytest.mark.parametrize(
    ("samples", "median"),
    [
        ([3.0, 1.0, 2.0], 2.0),  # odd count: the middle sample in value
        ([4.0, 1.0, 3.0, 2.0], 2.5),  # even count: the mean of the two middle ones
        ([100.0, 100.0, 100.0, 180.0], 100.0),  # one peak moves the mean, not the median
    ],
)
def test_median_is_the_middle_sample_in_value(samples, median):
    assert median_force_N(samples) == median


def test_statistics_carry_the_median_of_the_same_samples():
    s = contact_force_statistics([100.0, 100.0, 100.0, 180.0], 1e-3)
    assert s.median_N == 100.0 and s.mean_N == 120.0
    assert list(s.as_dict())[2:4] == ["mean_N", "median_N"]
    with pytest.raises(ValueError, match="non-finite"):
        median_force_N([1.0, np.nan])


def test_median_is_a_metric_beside_the_mean_and_optional():
    fields = list(PantographResult.model_fields)
    assert fields[fields.index("mean_N") + 1] == "median_N"
    assert METRICS[:2] == ("mean_N", "median_N")  # summary.csv: p1.mean_N, p1.median_N
    old = pantograph_dict(1)
    del old["median_N"]  # a summary.json written before the median existed
    assert PantographResult.model_validate(old).median_N is None
    assert PantographResult.model_validate(pantograph_dict(1, median_N=97.5)).median_N == 97.5
