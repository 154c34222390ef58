"""Statistics per section of the line (ocl_sim/run/postprocess.py, ``summary.json``
``pantographs[].sections``; issue 18 item 3): each section's stretch within the analysis section,
a point in an overlap counted in both, the numbers those of the samples there."""

from types import SimpleNamespace

import numpy as np
import pytest

from ocl_sim.run.postprocess import MIN_SECTION_SAMPLES, _section_statistics


def _tl(name, start_m, spans_m):
    return SimpleNamespace(
        name=name,
        span_start_m=start_m + np.concatenate([[0.0], np.cumsum(spans_m[:-1])]),
        span_length_m=np.asarray(spans_m, dtype=float),
    )


# two tension lengths of 5 × 50 m overlapping over 200–250 m, a third that the section misses
MODEL = SimpleNamespace(
    tension_lengths=[
        _tl("TL1", 0.0, [50.0] * 5),
        _tl("TL2", 200.0, [50.0] * 5),
        _tl("TL3", 900.0, [50.0]),
    ]
)
X = np.linspace(0.0, 450.0, 4501)  # 0.1 m apart
F = 100.0 + 20.0 * np.sin(X / 7.0)
F[(X > 300.0) & (X < 301.0)] = -5.0  # a contact loss in TL2 only


def test_each_section_within_the_analysis_section_with_the_overlap_in_both():
    section = (100.0, 400.0)
    sel = (X >= section[0]) & (X <= section[1])
    out = _section_statistics(MODEL, section, X, F, sel, 1e-3)
    assert [s["name"] for s in out] == ["TL1", "TL2"]  # TL3 lies outside
    assert (out[0]["x_start_m"], out[0]["x_end_m"]) == (100.0, 250.0)  # clipped to the section
    assert (out[1]["x_start_m"], out[1]["x_end_m"]) == (200.0, 400.0)
    for s in out:
        inside = sel & (X >= s["x_start_m"]) & (X <= s["x_end_m"])
        f = F[inside]
        assert s["n_samples"] == f.size
        assert s["mean_N"] == pytest.approx(f.mean(), rel=1e-12)
        assert s["std_N"] == pytest.approx(f.std(ddof=1), rel=1e-12)
        assert (s["max_N"], s["min_N"]) == (f.max(), f.min())
        assert s["stat_max_N"] == pytest.approx(f.mean() + 3 * f.std(ddof=1), rel=1e-12)
        assert s["contact_loss_pct"] == pytest.approx(100.0 * np.mean(f <= 0.0), rel=1e-12)
    assert out[0]["contact_loss_pct"] == 0.0 and out[1]["contact_loss_pct"] > 0.0
    # the overlap's samples count in both
    both = sel & (X >= 200.0) & (X <= 250.0)
    assert out[0]["n_samples"] + out[1]["n_samples"] == sel.sum() + both.sum()


def test_a_section_with_too_few_samples_is_left_out():
    section = (0.0, 200.0 + 0.1 * (MIN_SECTION_SAMPLES - 2))  # TL2 gets fewer than the minimum
    sel = (X >= section[0]) & (X <= section[1])
    out = _section_statistics(MODEL, section, X, F, sel, 1e-3)
    assert [s["name"] for s in out] == ["TL1"]
