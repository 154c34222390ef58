"""Contact-force statistics per span (9.2, resolved along the line): where a line is weak.

Plain numpy on the filtered force and the contact-point chainage of one pantograph.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

__all__ = ["SpanForceStatistics", "span_force_statistics"]


@dataclass(frozen=True)
class SpanForceStatistics:
    """Statistics of the force while the contact point is in one span ``[x_start_m, x_end_m)``.

    Attributes
    ----------
    x_start_m, x_end_m
        Chainage of the span's supports [m].
    mean_N, std_N, max_N, min_N
        Mean, standard deviation (divisor n − 1, as 9.2 over the section), maximum and minimum
        of the force samples in the span [N]; NaN where the span holds fewer than two samples.
    n_samples
        Samples in the span.
    """

    x_start_m: float
    x_end_m: float
    mean_N: float
    std_N: float
    max_N: float
    min_N: float
    n_samples: int


def span_force_statistics(
    x_m: NDArray[np.float64],
    force_N: NDArray[np.float64],
    span_start_m: NDArray[np.float64],
    span_end_m: NDArray[np.float64],
) -> list[SpanForceStatistics]:
    """Statistics of ``force_N`` per span: each sample counts in the span whose half-open
    interval ``[start, end)`` holds its chainage (the last span also takes its end point).

    Parameters
    ----------
    x_m, force_N
        Contact-point chainage [m] and the (filtered) contact force [N] at the same samples.
    span_start_m, span_end_m
        Chainage of the first and second support of each span [m].

    Returns
    -------
    list of SpanForceStatistics
        One per span, in the order given.
    """
    x = np.asarray(x_m, dtype=float)
    F = np.asarray(force_N, dtype=float)
    out = []
    last = len(span_start_m) - 1
    for i, (a, b) in enumerate(zip(span_start_m, span_end_m, strict=True)):
        sel = (x >= a) & ((x < b) if i < last else (x <= b))
        f = F[sel]
        n = int(f.size)
        if n < 2:
            mean = std = fmax = fmin = float("nan")
        else:
            mean, std = float(f.mean()), float(f.std(ddof=1))
            fmax, fmin = float(f.max()), float(f.min())
        out.append(SpanForceStatistics(float(a), float(b), mean, std, fmax, fmin, n))
    return out
