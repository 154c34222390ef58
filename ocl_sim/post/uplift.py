"""Uplift at supports and range of the contact point (EN 50318:2018, 9.3, 9.4, 10.2).

Clause 9.3 asks for "the maximum uplift of the contact wire at all supports of the analysis
section for each pantograph separately"; 10.2 compares it, and "the range of vertical position
of the point of contact for the span with maximum length (excluding overlaps)".

Attribution of uplift to a pantograph
-------------------------------------
With several pantographs the contact wire at a support moves under all of them. The uplift
*caused by* pantograph ``k`` at support ``j`` is taken as the maximum of the support's
displacement over the window ``[a_kj, b_kj]`` around the time ``t_kj`` at which ``k`` passes
``j``:

- between two consecutive pantographs the boundary is the midpoint of their passage times,
  ``(t_{k−1,j} + t_kj)/2``; at constant speed this is the instant when the two are equally far
  from the support, i.e. the window runs from half the pantograph spacing before the support
  to half the spacing after it (a train that started from standstill,
  ``operation.speed_profile: {kind: ramp}``, runs at constant speed over the whole analysis
  section: its passage times there are those of :meth:`SpeedProfile.time_at_distance_s
  <ocl_sim.model.kinematics.SpeedProfile.time_at_distance_s>`);
- the first and the last pantograph get a symmetric window: the same half-gap on the free side;
- a lone pantograph gets the whole record, or ``±half_window_s`` when given (which also
  overrides the midpoint rule for all pantographs);
- ``limit_s`` (``analysis.history_window_m`` over the speed) bounds every window to
  ``t_kj ± limit_s``: the part of a support's history that the run keeps (a history may hold
  only a window of the record, ``first_step``).

Displacements are upwards positive and relative to the static position (9.3: uplift).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ocl_sim.model.kinematics import SpeedProfile

__all__ = [
    "SupportUplift",
    "attribution_windows_s",
    "contact_point_ranges_m",
    "longest_plain_span",
    "max_uplift_at_supports",
    "passage_times_s",
]


def passage_times_s(
    support_x_m: ArrayLike,
    pantograph_distance_m: ArrayLike,
    speed_m_s: float,
    *,
    leading_x0_m: float = 0.0,
    ramp_distance_m: float = 0.0,
) -> NDArray[np.float64]:
    """Times at which each pantograph passes each support, at constant speed (after a ramp).

    Parameters
    ----------
    support_x_m
        Chainages of the supports [m], shape ``(n_s,)``.
    pantograph_distance_m
        Distance of each pantograph behind the leading one [m], shape ``(n_p,)``
        (``OperationSpec.train[k].distance_m``).
    speed_m_s
        Train speed [m/s], positive (running towards increasing chainage).
    leading_x0_m
        Chainage of the leading pantograph at ``t = 0`` [m].
    ramp_distance_m
        Distance ``D`` over which the train accelerated from standstill [m]
        (:class:`~ocl_sim.model.kinematics.SpeedProfile`); 0: constant speed from ``t = 0``.

    Returns
    -------
    ndarray, shape (n_p, n_s)
        ``t_kj = (x_j − x0 + d_k)/v`` [s]; after a ramp ``(x_j − x0 + d_k + D)/v``.

    Raises
    ------
    ValueError
        For a support that a pantograph passes during the ramp (the speed is not constant
        there; the plan keeps the ramp out of the analysis section).
    """
    if not speed_m_s > 0.0:
        raise ValueError(f"speed must be positive, got {speed_m_s!r} m/s")
    x = np.atleast_1d(np.asarray(support_x_m, dtype=float))
    d = np.atleast_1d(np.asarray(pantograph_distance_m, dtype=float))
    travelled = x[None, :] - leading_x0_m + d[:, None]
    return SpeedProfile(speed_m_s, ramp_distance_m).time_at_distance_s(travelled)


def attribution_windows_s(
    passage_time_s: ArrayLike,
    *,
    half_window_s: float | None = None,
    limit_s: float | None = None,
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Time windows attributing support uplift to each pantograph (see the module notes).

    Parameters
    ----------
    passage_time_s
        Passage times ``t_kj`` [s], shape ``(n_p, n_s)``, pantographs in running order
        (leading first, so ``t_kj`` increases with ``k``).
    half_window_s
        Fixed half-width of every window [s]; default: the midpoint rule.
    limit_s
        Largest half-width of every window [s] (each window is cut to ``t_kj ± limit_s``);
        ``None``: no limit.

    Returns
    -------
    start_s, end_s : ndarray, shape (n_p, n_s)
        Window limits [s]; ``∓inf`` for a lone pantograph without ``half_window_s`` or
        ``limit_s``.
    """
    t = np.atleast_2d(np.asarray(passage_time_s, dtype=float))
    if limit_s is not None:
        if not limit_s > 0.0:
            raise ValueError(f"limit_s must be positive, got {limit_s!r}")
        start, end = attribution_windows_s(t, half_window_s=half_window_s)
        return np.maximum(start, t - limit_s), np.minimum(end, t + limit_s)
    if half_window_s is not None:
        if not half_window_s > 0.0:
            raise ValueError(f"half_window_s must be positive, got {half_window_s!r}")
        return t - half_window_s, t + half_window_s
    if t.shape[0] == 1:
        return np.full_like(t, -np.inf), np.full_like(t, np.inf)
    gap = np.diff(t, axis=0)
    if np.any(gap <= 0.0):
        raise ValueError("passage times must increase strictly from the leading pantograph")
    half_gap = 0.5 * np.concatenate([gap[:1], gap, gap[-1:]], axis=0)
    return t - half_gap[:-1], t + half_gap[1:]


@dataclass(frozen=True)
class SupportUplift:
    """Maximum uplift at each support caused by each pantograph (9.3)."""

    max_uplift_m: NDArray[np.float64]
    """Maximum displacement in the window [m], shape ``(n_p, n_s)``; NaN if no sample."""
    time_of_max_s: NDArray[np.float64]
    """Time of that maximum [s], shape ``(n_p, n_s)``."""
    window_start_s: NDArray[np.float64]
    """Start of the attribution window [s]."""
    window_end_s: NDArray[np.float64]
    """End of the attribution window [s]."""


def max_uplift_at_supports(
    time_s: ArrayLike,
    uplift_m: ArrayLike,
    passage_time_s: ArrayLike,
    *,
    half_window_s: float | None = None,
    limit_s: float | None = None,
    first_step: ArrayLike | None = None,
) -> SupportUplift:
    """Maximum uplift of the contact wire at each support for each pantograph (9.3, 10.2).

    Parameters
    ----------
    time_s
        Sample times [s], shape ``(n_t,)``, increasing.
    uplift_m
        Vertical displacement of the contact wire at each support relative to its static
        position [m], upwards positive, shape ``(n_s, n_t)``, or ``(n_s, n_c)`` with
        ``first_step``.
    passage_time_s
        Passage times [s], shape ``(n_p, n_s)`` (:func:`passage_times_s`).
    half_window_s, limit_s
        See :func:`attribution_windows_s`.
    first_step
        Row ``j`` of ``uplift_m`` holds the samples ``first_step[j] … first_step[j] + n_c − 1``
        of ``time_s`` (a history kept over a window, ``TimeSeries.support_first_step``);
        ``None``: every row the whole record. A window reaching outside a row sees only the
        row's samples.

    Returns
    -------
    SupportUplift
    """
    t = np.asarray(time_s, dtype=float)
    w = np.atleast_2d(np.asarray(uplift_m, dtype=float))
    passage = np.atleast_2d(np.asarray(passage_time_s, dtype=float))
    first = np.zeros(w.shape[0], dtype=np.intp) if first_step is None else np.asarray(first_step)
    if t.ndim != 1 or (first_step is None and w.shape[1] != t.size):
        raise ValueError(f"uplift_m must have shape (n_s, {t.size}), got {w.shape}")
    if first.shape != (w.shape[0],):
        raise ValueError(f"first_step must have shape ({w.shape[0]},), got {first.shape}")
    if np.any(first < 0) or np.any(first + w.shape[1] > t.size):
        raise ValueError(f"rows of {w.shape[1]} samples from first_step must lie in the record")
    if passage.shape[1] != w.shape[0]:
        raise ValueError(
            f"passage_time_s has {passage.shape[1]} supports, uplift_m has {w.shape[0]}"
        )
    if np.any(np.diff(t) <= 0.0):
        raise ValueError("time_s must increase strictly")
    start, end = attribution_windows_s(passage, half_window_s=half_window_s, limit_s=limit_s)
    n_c = w.shape[1]
    lo = np.clip(np.searchsorted(t, start, side="left") - first[None, :], 0, n_c)
    hi = np.clip(np.searchsorted(t, end, side="right") - first[None, :], 0, n_c)
    peak = np.full(start.shape, np.nan)
    when = np.full(start.shape, np.nan)
    for k, j in np.ndindex(*start.shape):
        if hi[k, j] > lo[k, j]:
            i = lo[k, j] + int(np.argmax(w[j, lo[k, j] : hi[k, j]]))
            peak[k, j], when[k, j] = w[j, i], t[first[j] + i]
    return SupportUplift(
        max_uplift_m=peak, time_of_max_s=when, window_start_s=start, window_end_s=end
    )


def contact_point_ranges_m(
    x_m: ArrayLike,
    height_m: ArrayLike,
    span_start_m: ArrayLike,
    span_end_m: ArrayLike,
) -> NDArray[np.float64]:
    """Range (max − min) of the vertical position of the contact point in each span (10.2).

    Parameters
    ----------
    x_m
        Chainage of the pantograph's contact point at each sample [m], shape ``(n_t,)``.
    height_m
        Vertical position of the contact point at each sample [m], shape ``(n_t,)``.
    span_start_m, span_end_m
        Chainages of the supports bounding each span [m], shape ``(n_spans,)``; the samples
        with ``start ≤ x ≤ end`` belong to the span.

    Returns
    -------
    ndarray, shape (n_spans,)
        ``max − min`` of the height in each span [m]; NaN for a span without samples.
    """
    x = np.asarray(x_m, dtype=float)
    h = np.asarray(height_m, dtype=float)
    if x.shape != h.shape or x.ndim != 1:
        raise ValueError(f"x_m {x.shape} and height_m {h.shape} must be equal 1-D shapes")
    a = np.atleast_1d(np.asarray(span_start_m, dtype=float))
    b = np.atleast_1d(np.asarray(span_end_m, dtype=float))
    if a.shape != b.shape or np.any(b <= a):
        raise ValueError("each span needs span_start_m < span_end_m")
    inside = (x[None, :] >= a[:, None]) & (x[None, :] <= b[:, None])
    high = np.where(inside, h[None, :], -np.inf).max(axis=1)
    low = np.where(inside, h[None, :], np.inf).min(axis=1)
    return np.where(inside.any(axis=1), high - low, np.nan)


def longest_plain_span(
    span_start_m: ArrayLike,
    span_end_m: ArrayLike,
    is_overlap: ArrayLike,
    *,
    rtol: float = 1e-9,
) -> int:
    """Index of the span with maximum length, excluding overlaps (10.2).

    Parameters
    ----------
    span_start_m, span_end_m
        Chainages of the supports bounding each span of the analysis section [m].
    is_overlap
        ``True`` for the spans that belong to an overlap (two tension lengths side by side).
    rtol
        Relative tolerance under which two lengths count as equal [-]; among equal longest
        spans the first (lowest index, i.e. first passed) is chosen.

    Returns
    -------
    int
        Index into the span arrays.
    """
    a = np.atleast_1d(np.asarray(span_start_m, dtype=float))
    b = np.atleast_1d(np.asarray(span_end_m, dtype=float))
    overlap = np.atleast_1d(np.asarray(is_overlap, dtype=bool))
    if not a.shape == b.shape == overlap.shape:
        raise ValueError("span_start_m, span_end_m and is_overlap must have the same length")
    length_m = np.where(overlap, -np.inf, b - a)
    if not np.any(np.isfinite(length_m)):
        raise ValueError("every span is an overlap: there is no span to choose")
    longest = length_m.max()
    candidates = np.flatnonzero(length_m >= longest * (1.0 - rtol))
    return int(candidates[0])
