"""Contact-force statistics over the analysis section (EN 50318:2018, 3.5–3.11, 9.2, A.4).

Definitions (EN 50318:2018 clause 3; the statistical extremes from the draft prEN 50318, 3.9 and
3.10):

- mean contact force ``F_m``: arithmetic mean of the samples (3.5);
- standard deviation ``σ``: ``√(Σ(F − F_m)²/(n − 1))`` (3.6);
- skewness ``sk = (Σ(F − F_m)³/n) / (Σ(F − F_m)²/n)^{3/2}`` (3.7, eq. 1);
- excess of kurtosis ``ek = (Σ(F − F_m)⁴/n) / (Σ(F − F_m)²/n)² − 3`` (3.8, eq. 2) — note that
  eqs. 1 and 2 use the biased moments (divisor ``n``) while σ of 3.6 uses ``n − 1``;
- median: the middle sample in value (the mean of the two middle ones for an even count) — not a
  quantity of EN 50318; the box plots of the rigid-rail study of seed 004 (Figure 8) draw it
  beside the mean;
- actual minimum and maximum: the extreme samples (3.9, 3.10);
- statistical minimum and maximum ``F_m ∓ 3σ`` (draft 3.9, 3.10);
- contact loss: contact force zero (3.11). The percentage of contact loss is the percentage of
  the *time* of the analysis section with ``F ≤ threshold`` (threshold 0 N by default). The
  samples are uniform in time, so each sample stands for one interval ``Δt`` and the time
  fraction is the fraction of samples — this is the rectangle rule, exact to one ``Δt`` per
  loss event. A penalty contact law returns exactly 0 N during a loss, which is why ``≤`` and
  not ``<`` is used. The checked value is counted on the 0–20 Hz filtered force (9.1: outputs
  are filtered to the frequency range of interest; ``contact_loss_percent`` of the summary).
  On the unfiltered force (``raw_force_N``) the share is informative only: a low-pass filter
  smooths zero plateaus shorter than about one period of the cut-off away, and the short
  separations it then hides depend on the penalty contact stiffness and do not converge
  (docs/validation.md 2.2a).

All statistics are computed over the samples passed in: the caller cuts the analysis section
(9.1) and passes one pantograph at a time (9.1: output for each pantograph).
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = [
    "ContactForceStatistics",
    "contact_force_statistics",
    "contact_loss_percent",
    "excess_kurtosis",
    "histogram_edges",
    "median_force_N",
    "skewness",
]


def _samples(force_N: ArrayLike, name: str = "force_N") -> NDArray[np.float64]:
    data = np.asarray(force_N, dtype=float)
    if data.ndim != 1:
        raise ValueError(f"{name} must be 1-D, got shape {data.shape}")
    if data.size < 2:
        raise ValueError(f"{name} needs at least 2 samples")
    if not np.all(np.isfinite(data)):
        raise ValueError(f"{name} contains non-finite values")
    return data


def _central_moment_ratio(force_N: NDArray[np.float64], power: int) -> float:
    deviation = force_N - force_N.mean()
    m2 = np.mean(deviation**2)
    if m2 == 0.0:
        return float("nan")
    return float(np.mean(deviation**power) / m2 ** (power / 2))


def skewness(force_N: ArrayLike) -> float:
    """Skewness of the contact force, EN 50318:2018 eq. (1) [-].

    Parameters
    ----------
    force_N
        Contact-force samples [N].

    Returns
    -------
    float
        ``(Σ(F − F_m)³/n) / (Σ(F − F_m)²/n)^{3/2}``; NaN for a constant signal.
    """
    return _central_moment_ratio(_samples(force_N), 3)


def excess_kurtosis(force_N: ArrayLike) -> float:
    """Excess of kurtosis of the contact force, EN 50318:2018 eq. (2) [-].

    Parameters
    ----------
    force_N
        Contact-force samples [N].

    Returns
    -------
    float
        ``(Σ(F − F_m)⁴/n) / (Σ(F − F_m)²/n)² − 3`` (0 for a Gaussian); NaN for a constant signal.
    """
    return _central_moment_ratio(_samples(force_N), 4) - 3.0


def median_force_N(force_N: ArrayLike) -> float:
    """Median of the contact force [N]: the middle sample in value, the mean of the two middle
    samples for an even count (``numpy.median``; seed 004, Figure 8, draws it in its box plots).

    Parameters
    ----------
    force_N
        Contact force samples [N].

    Returns
    -------
    float
    """
    return float(np.median(_samples(force_N)))


def contact_loss_percent(force_N: ArrayLike, *, threshold_N: float = 0.0) -> float:
    """Percentage of contact loss: share of the time with ``F ≤ threshold`` (3.11) [%].

    Parameters
    ----------
    force_N
        Uniformly sampled contact force over the analysis section [N] (the 0–20 Hz force for
        the checked value, 9.1; the raw force for the informative share).
    threshold_N
        Force at or below which contact counts as lost [N].

    Returns
    -------
    float
        ``100 · #{F ≤ threshold} / n`` — the time fraction by the rectangle rule.
    """
    data = _samples(force_N)
    return float(100.0 * np.count_nonzero(data <= threshold_N) / data.size)


def histogram_edges(
    force_N: ArrayLike,
    *,
    bin_width_N: float | None = None,
    bin_edges_N: ArrayLike | None = None,
) -> NDArray[np.float64]:
    """Bin edges for the contact-force histogram (9.2) [N].

    Parameters
    ----------
    force_N
        Contact-force samples [N].
    bin_width_N
        Width of the bins [N]; edges are multiples of the width covering all samples.
    bin_edges_N
        Explicit, increasing bin edges [N] (takes precedence).

    Returns
    -------
    ndarray
        Bin edges [N]; with neither argument, :func:`numpy.histogram_bin_edges` ``"auto"``.
    """
    data = _samples(force_N)
    if bin_edges_N is not None:
        edges = np.asarray(bin_edges_N, dtype=float)
        if edges.ndim != 1 or edges.size < 2 or np.any(np.diff(edges) <= 0.0):
            raise ValueError("bin_edges_N must be a strictly increasing 1-D array of >= 2 edges")
        return edges
    if bin_width_N is not None:
        if not bin_width_N > 0.0:
            raise ValueError(f"bin_width_N must be positive, got {bin_width_N!r}")
        first = np.floor(data.min() / bin_width_N)
        last = np.floor(data.max() / bin_width_N) + 1.0
        return np.arange(first, last + 0.5) * bin_width_N
    return np.histogram_bin_edges(data, bins="auto")


@dataclass(frozen=True)
class ContactForceStatistics:
    """Clause 9.2 outputs for one pantograph over the analysis section."""

    n_samples: int
    """Number of samples in the analysis section [-]."""
    duration_s: float
    """``n · Δt`` [s]."""
    mean_N: float
    """Mean contact force ``F_m`` [N] (3.5)."""
    median_N: float
    """Median of the samples [N] (:func:`median_force_N`)."""
    std_N: float
    """Standard deviation ``σ`` with divisor ``n − 1`` [N] (3.6)."""
    max_N: float
    """Actual maximum [N] (3.10)."""
    min_N: float
    """Actual minimum [N] (3.9)."""
    statistical_max_N: float
    """``F_m + 3σ`` [N] (draft 3.10)."""
    statistical_min_N: float
    """``F_m − 3σ`` [N] (draft 3.9)."""
    skewness: float
    """Eq. (1) [-]."""
    excess_kurtosis: float
    """Eq. (2) [-]."""
    histogram_edges_N: NDArray[np.float64]
    """Histogram bin edges [N]."""
    histogram_counts: NDArray[np.int64]
    """Number of samples per bin [-]."""
    contact_loss_percent: float
    """Share of the time with ``F ≤ contact_loss_threshold_N`` [%] (3.11), counted on the
    force of the frequency range of interest (``force_N``; 9.1: the output parameters are
    filtered to exclude frequencies outside that range)."""
    contact_loss_unfiltered_percent: float
    """The same share counted on the unfiltered force (``raw_force_N``) [%]: informative, it
    includes separations faster than the frequency range of interest, and those shorter than
    about 5 ms depend on the penalty contact stiffness without converging (docs/validation.md
    2.2a)."""
    contact_loss_threshold_N: float
    """Threshold used for contact loss [N]."""

    def as_dict(self) -> dict[str, object]:
        """Plain-Python values (lists for the histogram) for a JSON summary."""
        out = asdict(self)
        out["histogram_edges_N"] = self.histogram_edges_N.tolist()
        out["histogram_counts"] = self.histogram_counts.tolist()
        return out


def contact_force_statistics(
    force_N: ArrayLike,
    dt_s: float,
    *,
    raw_force_N: ArrayLike | None = None,
    contact_loss_threshold_N: float = 0.0,
    bin_width_N: float | None = None,
    bin_edges_N: ArrayLike | None = None,
) -> ContactForceStatistics:
    """Statistics of the contact force of one pantograph over the analysis section (9.2).

    Parameters
    ----------
    force_N
        Contact force [N], uniformly sampled, cut to the analysis section; for the
        time-domain values of Tables A.6–A.8 (footnote a) low-pass filtered beforehand
        (:func:`ocl_sim.post.filters.butterworth_lowpass`).
    dt_s
        Sampling interval [s].
    raw_force_N
        Unfiltered contact force over the same samples [N], for the informative
        ``contact_loss_unfiltered_percent``; default ``force_N``.
    contact_loss_threshold_N
        Force at or below which contact counts as lost [N].
    bin_width_N, bin_edges_N
        Histogram bins, see :func:`histogram_edges`.

    Returns
    -------
    ContactForceStatistics
    """
    data = _samples(force_N)
    if not dt_s > 0.0:
        raise ValueError(f"time step must be positive, got {dt_s!r} s")
    raw = data if raw_force_N is None else _samples(raw_force_N, "raw_force_N")
    if raw.shape != data.shape:
        raise ValueError(f"raw_force_N has shape {raw.shape}, force_N {data.shape}")
    mean_N = float(data.mean())
    std_N = float(data.std(ddof=1))
    edges = histogram_edges(data, bin_width_N=bin_width_N, bin_edges_N=bin_edges_N)
    counts, _ = np.histogram(data, bins=edges)
    return ContactForceStatistics(
        n_samples=int(data.size),
        duration_s=float(data.size * dt_s),
        mean_N=mean_N,
        median_N=median_force_N(data),
        std_N=std_N,
        max_N=float(data.max()),
        min_N=float(data.min()),
        statistical_max_N=mean_N + 3.0 * std_N,
        statistical_min_N=mean_N - 3.0 * std_N,
        skewness=_central_moment_ratio(data, 3),
        excess_kurtosis=_central_moment_ratio(data, 4) - 3.0,
        histogram_edges_N=edges,
        histogram_counts=counts.astype(np.int64),
        contact_loss_percent=contact_loss_percent(data, threshold_N=contact_loss_threshold_N),
        contact_loss_unfiltered_percent=contact_loss_percent(
            raw, threshold_N=contact_loss_threshold_N
        ),
        contact_loss_threshold_N=float(contact_loss_threshold_N),
    )
