"""The supports' histories are filtered a few rows at a time (``ocl_sim.run.postprocess.
_filtered_rows``) to bound the filter's work arrays on long lines: the result must be the whole
array's filtered rows to the bit, for every filter the scenarios offer."""

import numpy as np
import pytest

from ocl_sim.post.filters import butterworth_lowpass
from ocl_sim.run.postprocess import _FILTER_ROWS, _filtered_rows


@pytest.mark.parametrize("zero_phase", [True, False])
def test_rows_filtered_in_chunks_are_the_whole_array_filtered(zero_phase):
    rng = np.random.default_rng(3)
    n_rows = 3 * _FILTER_ROWS + 5  # chunks and a remainder
    histories = rng.standard_normal((n_rows, 4001)).cumsum(axis=1) * 1e-3
    keep = np.ones(n_rows, dtype=bool)
    keep[[0, 7, n_rows - 1]] = False

    def lowpass(x):
        return butterworth_lowpass(x, 1e-3, 6, 20.0, zero_phase=zero_phase)

    out = _filtered_rows(histories, keep, lowpass)
    np.testing.assert_array_equal(out, lowpass(histories[keep]))
    assert _filtered_rows(histories, np.zeros(n_rows, dtype=bool), lowpass) is None
