"""``analysis.history_window_m`` (docs/postprocessing.md "Uplift at the supports"): the supports'
and droppers' histories kept only while the pantograph is near them give the values of the
whole record where they are kept, the same clause-9 results, and the uplift of the whole
record's filtered histories within ±D of the passage."""

import json

import numpy as np
from builders import run_short_variants

from ocl_sim.post.filters import EDGE_TOLERANCE, butterworth_lowpass
from ocl_sim.results.timeseries import read_timeseries

WINDOW_M = 60.0


def test_a_windowed_history_gives_the_whole_record_s_values_and_uplift(tmp_path):
    out = run_short_variants(
        tmp_path,
        {"whole": "history_window_m: null", "part": f"history_window_m: {WINDOW_M}"},
    )
    a, b = (json.loads((out / n / "summary.json").read_text()) for n in ("whole", "part"))
    ta, tb = (read_timeseries(out / n / "timeseries.h5") for n in ("whole", "part"))
    n_t = ta.time_s.size
    # the windowed run keeps fewer steps of each support, and exactly the whole record's values
    first, n_c = tb.first_step("support"), tb.support_displacement_m.shape[1]
    assert n_c < n_t and not ta.first_step("support").any()
    for j, f in enumerate(first):
        assert np.array_equal(
            tb.support_displacement_m[j], ta.support_displacement_m[j, f : f + n_c]
        )
    fd = tb.first_step("dropper")
    assert tb.dropper_force_N.shape[1] < n_t
    for j, f in enumerate(fd):
        assert np.array_equal(
            tb.dropper_force_N[j], ta.dropper_force_N[j, f : f + tb.dropper_force_N.shape[1]]
        )
    fa = tb.first_step("steady_arm")
    for j, f in enumerate(fa):
        assert np.array_equal(tb.steady_arm_force_N[j], ta.steady_arm_force_N[j, f : f + n_c])
    # every result but the uplift is the same to the bit
    pa, pb = a["pantographs"][0], b["pantographs"][0]
    for key in pa:
        if key not in ("uplift_at_supports", "max_uplift_support_mm"):
            assert pa[key] == pb[key], key
    # the uplift: the maximum of the whole record's filtered history within ±D of the passage,
    # to the filter's edge tolerance (settling_steps) relative to the displacement
    flt = dict(order=6, cutoff_Hz=20.0, zero_phase=True)
    x_p = ta.contact_x_m[0]
    names = list(ta.support_names)
    for u in pb["uplift_at_supports"]:
        j = names.index(u["support"])
        w = butterworth_lowpass(
            ta.support_displacement_m[j], ta.dt_s, flt["order"], flt["cutoff_Hz"]
        )
        near = np.abs(x_p - u["x_m"]) <= WINDOW_M + 1e-9
        expected_m = w[near].max()
        # (10x: the two ends and two passes of the zero-phase filter)
        tol_m = 10 * EDGE_TOLERANCE * np.abs(w).max()
        assert abs(1e-3 * u["uplift_mm"] - expected_m) <= tol_m, u
