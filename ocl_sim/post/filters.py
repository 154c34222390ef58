"""Low-pass filtering of output time histories (EN 50318:2018, 9.1, 10.1, A.4).

Clause 9.1 asks that outputs be filtered to the frequency range of interest and that the filter
information be given with the results; A.4 (after IEC 62846) asks for a filter order of at least
6; 10.1 asks that simulated values be filtered like the measured ones. The order and the cut-off
are parameters chosen by the caller from the scenario — nothing here is taken from a table.

Meaning of ``order`` and ``cutoff_Hz``
--------------------------------------
``order`` is always the *design* order ``n`` of the Butterworth prototype passed to
:func:`scipy.signal.butter`. ``cutoff_Hz`` is the cut-off ``fc`` of the response *as applied*:
the frequency where the applied filter's gain is 1/√2 (−3 dB), the usual meaning of a filter's
cut-off frequency and what "a 6th order filter and a cut off frequency of 20 Hz" (B.1.3,
B.2.5) and the frequency range 0–20 Hz (9.2) state.

* Applied causally (``zero_phase=False``) the magnitude response is ``|H(f)|`` with
  ``|H|² = 1/(1 + (f/fd)^(2n))``, designed at ``fd = fc``.
* Applied forwards and backwards (``zero_phase=True``, :func:`scipy.signal.sosfiltfilt`) the
  phase cancels and the magnitude is ``|H(f)|²``: the roll-off is that of order ``2n``. For the
  applied gain to be 1/√2 at ``fc`` the prototype is designed at
  ``fd = fc·(√2 − 1)^(−1/(2n))`` (21.52 Hz for ``n = 6``, ``fc = 20 Hz``). A prototype designed
  at ``fc`` itself would put −6 dB at ``fc`` and −3 dB at 18.6 Hz, i.e. filter more than the
  stated range (docs/validation.md, section 2.5).

Both statements hold exactly for the digital filter with ``f/fd`` replaced by
``tan(π f Δt)/tan(π fd Δt)`` (bilinear transform with pre-warping; the digital design frequency
solves ``tan(π fd Δt) = tan(π fc Δt)·(√2 − 1)^(−1/(2n))``).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy import signal

__all__ = [
    "EDGE_TOLERANCE",
    "TAIL_S",
    "butterworth_gain",
    "butterworth_lowpass",
    "butterworth_sos",
    "design_cutoff_Hz",
    "filter_info",
    "settling_steps",
]

#: Simulated time after the rearmost pantograph leaves the analysis section [s], so that the end
#: transient of the zero-phase filter (a few n/(2π f_c) = 0.05 s for n = 6, f_c = 20 Hz) stays
#: outside the section. The run's duration adds it (:func:`ocl_sim.run.plan.plan_run`), and so
#: does the memory estimate's step count (:func:`ocl_sim.assess.memory.memory_estimate`).
TAIL_S = 0.25

#: Relative size of the edge transient accepted where a history is kept over a window of the
#: record (:func:`settling_steps`, ``analysis.history_window_m``) [-]: 1e-12 of the signal,
#: below the rounding of every value written.
EDGE_TOLERANCE = 1e-12


def _check(order: int, cutoff_Hz: float, dt_s: float) -> None:
    if int(order) != order or order < 1:
        raise ValueError(f"filter order must be a positive integer, got {order!r}")
    if not dt_s > 0.0:
        raise ValueError(f"time step must be positive, got {dt_s!r} s")
    nyquist_Hz = 0.5 / dt_s
    if not 0.0 < cutoff_Hz < nyquist_Hz:
        raise ValueError(
            f"cut-off {cutoff_Hz!r} Hz must lie between 0 and the Nyquist frequency "
            f"{nyquist_Hz:g} Hz"
        )


def design_cutoff_Hz(
    order: int, cutoff_Hz: float, *, zero_phase: bool, dt_s: float | None = None
) -> float:
    """Design frequency ``fd`` of the prototype whose applied response is −3 dB at ``fc``.

    Parameters
    ----------
    order
        Design order ``n`` [-].
    cutoff_Hz
        Cut-off ``fc`` of the applied response [Hz] (see the module notes).
    zero_phase
        Forwards and backwards (the applied gain is ``|H|²``) or one causal pass.
    dt_s
        Sampling interval [s] for the digital filter; ``None`` for the analog prototype.

    Returns
    -------
    float
        ``fc`` for a causal pass; ``fc·(√2 − 1)^(−1/(2n))`` (analog) or the pre-warped digital
        equivalent for a zero-phase pass [Hz].
    """
    if not zero_phase:
        return float(cutoff_Hz)
    widen = (np.sqrt(2.0) - 1.0) ** (-1.0 / (2 * int(order)))
    if dt_s is None:
        return float(cutoff_Hz * widen)
    _check(order, cutoff_Hz, dt_s)
    return float(np.arctan(np.tan(np.pi * cutoff_Hz * dt_s) * widen) / (np.pi * dt_s))


def butterworth_sos(order: int, cutoff_Hz: float, dt_s: float) -> NDArray[np.float64]:
    """Second-order sections of a digital low-pass Butterworth filter.

    Parameters
    ----------
    order
        Design order ``n`` of the Butterworth prototype [-] (see the module notes).
    cutoff_Hz
        Design frequency of the prototype (−3 dB of one pass) [Hz], ``0 < f < 1/(2 Δt)``.
    dt_s
        Sampling interval ``Δt`` [s].

    Returns
    -------
    ndarray, shape (ceil(n/2), 6)
        Second-order sections for :func:`scipy.signal.sosfilt`.
    """
    _check(order, cutoff_Hz, dt_s)
    return signal.butter(int(order), cutoff_Hz, btype="lowpass", output="sos", fs=1.0 / dt_s)


def butterworth_lowpass(
    x: ArrayLike,
    dt_s: float,
    order: int,
    cutoff_Hz: float,
    *,
    zero_phase: bool = True,
    axis: int = -1,
) -> NDArray[np.float64]:
    """Low-pass filter a uniformly sampled signal (EN 50318:2018, 9.1, A.4).

    Parameters
    ----------
    x
        Signal, e.g. a contact force [N] or a displacement [m]; any unit, returned in the same.
    dt_s
        Sampling interval [s] (uniform).
    order
        Design order ``n`` of the Butterworth filter [-]. With ``zero_phase=True`` the effective
        magnitude roll-off is that of order ``2n``.
    cutoff_Hz
        Cut-off frequency of the applied response (−3 dB) [Hz].
    zero_phase
        ``True``: forward–backward filtering (:func:`scipy.signal.sosfiltfilt`, odd extension of
        the ends), no phase lag, magnitude ``|H|²``. ``False``: causal filtering
        (:func:`scipy.signal.sosfilt`), magnitude ``|H|`` with the group delay of the filter —
        the behaviour of a real-time measurement filter. Its initial state is the steady state
        for the first sample (as if the signal had been constant before the record), so a
        large mean (e.g. ``F_m``) starts no step transient.
    axis
        Time axis of ``x``.

    Returns
    -------
    ndarray
        The filtered signal, same shape as ``x``.

    Notes
    -----
    Both variants have end transients lasting a few ``n/(2π fc)``: filter the whole record and
    cut the analysis section afterwards (9.1: the outputs are analysed over the analysis
    section, which by 8 excludes initial transients).
    """
    _check(order, cutoff_Hz, dt_s)
    fd = design_cutoff_Hz(order, cutoff_Hz, zero_phase=zero_phase, dt_s=dt_s)
    sos = butterworth_sos(order, fd, dt_s)
    data = np.asarray(x, dtype=float)
    if zero_phase:
        return signal.sosfiltfilt(sos, data, axis=axis)
    moved = np.moveaxis(data, axis, -1)
    batch = (1,) * (moved.ndim - 1)
    zi = signal.sosfilt_zi(sos).reshape(sos.shape[0], *batch, 2) * moved[None, ..., :1]
    y, _ = signal.sosfilt(sos, moved, axis=-1, zi=zi)
    return np.moveaxis(y, -1, axis)


def settling_steps(
    order: int,
    cutoff_Hz: float,
    dt_s: float,
    *,
    zero_phase: bool = True,
    tolerance: float = EDGE_TOLERANCE,
) -> int:
    """Samples after which a start or an end of the record no longer changes the filtered
    signal, relative to the signal's amplitude, by more than ``tolerance``.

    A record cut at some sample starts the recursion of :func:`butterworth_lowpass` from an
    assumed state (the odd extension of :func:`scipy.signal.sosfiltfilt`, or the steady state
    of the first sample); the difference from the filter run over the longer record is a free
    response of the filter, which decays as ``r^k`` after ``k`` samples, ``r`` the largest
    modulus of the digital filter's poles. This returns ``ceil(ln(tolerance) / ln(r))``: the
    samples to keep on each side of the part of a history whose filtered values are used
    (``analysis.history_window_m``, docs/postprocessing.md).

    Parameters
    ----------
    order, cutoff_Hz, zero_phase
        As in :func:`butterworth_lowpass`.
    dt_s
        Sampling interval [s].
    tolerance
        Relative size of the edge transient that is accepted [-], ``0 < tolerance < 1``.

    Returns
    -------
    int
        Number of samples, ≥ 1.
    """
    if not 0.0 < tolerance < 1.0:
        raise ValueError(f"tolerance must lie between 0 and 1, got {tolerance!r}")
    _check(order, cutoff_Hz, dt_s)
    fd = design_cutoff_Hz(order, cutoff_Hz, zero_phase=zero_phase, dt_s=dt_s)
    _z, poles, _k = signal.butter(int(order), fd, btype="lowpass", output="zpk", fs=1.0 / dt_s)
    r = float(np.max(np.abs(poles)))
    return max(1, int(np.ceil(np.log(tolerance) / np.log(r))))


def butterworth_gain(
    frequency_Hz: ArrayLike,
    order: int,
    cutoff_Hz: float,
    *,
    zero_phase: bool = True,
    dt_s: float | None = None,
) -> NDArray[np.float64]:
    """Magnitude response of :func:`butterworth_lowpass` [-].

    Parameters
    ----------
    frequency_Hz
        Frequencies [Hz].
    order, cutoff_Hz, zero_phase
        As in :func:`butterworth_lowpass`.
    dt_s
        Sampling interval [s]. ``None``: the analog prototype, ``1/√(1 + (f/fd)^(2n))``.
        Given: the digital filter actually applied, with ``f/fd`` replaced by
        ``tan(π f Δt)/tan(π fd Δt)`` (``fd`` from :func:`design_cutoff_Hz`).

    Returns
    -------
    ndarray
        ``|H(f)|`` for a causal pass, ``|H(f)|²`` for a zero-phase (forward–backward) pass;
        1/√2 at ``cutoff_Hz`` in both cases.
    """
    f = np.asarray(frequency_Hz, dtype=float)
    fd = design_cutoff_Hz(order, cutoff_Hz, zero_phase=zero_phase, dt_s=dt_s)
    if dt_s is None:
        ratio = f / fd
    else:
        ratio = np.tan(np.pi * f * dt_s) / np.tan(np.pi * fd * dt_s)
    gain = 1.0 / np.sqrt(1.0 + np.abs(ratio) ** (2 * int(order)))
    return gain**2 if zero_phase else gain


def filter_info(order: int, cutoff_Hz: float, zero_phase: bool) -> dict[str, object]:
    """Description of the filter to be given with the results (EN 50318:2018, 9.1).

    Parameters
    ----------
    order
        Design order ``n`` of the Butterworth filter [-].
    cutoff_Hz
        Cut-off frequency of the applied response (−3 dB) [Hz].
    zero_phase
        Whether the filter was applied forwards and backwards.

    Returns
    -------
    dict
        ``{"kind": "butterworth", "order", "cutoff_Hz", "design_cutoff_Hz", "zero_phase",
        "effective_order", "note"}``; ``effective_order`` is ``2n`` for a zero-phase pass, else
        ``n``; ``design_cutoff_Hz`` the analog prototype's frequency (:func:`design_cutoff_Hz`).
    """
    order = int(order)
    fd = design_cutoff_Hz(order, cutoff_Hz, zero_phase=zero_phase)
    if zero_phase:
        note = (
            f"low-pass Butterworth of design order {order} at {fd:.2f} Hz, applied forwards "
            f"and backwards (zero phase): magnitude |H|^2, roll-off of order {2 * order}, "
            f"-3 dB at the cut-off {cutoff_Hz:g} Hz"
        )
    else:
        note = (
            f"low-pass Butterworth of order {order}, causal: -3 dB at the cut-off "
            f"{cutoff_Hz:g} Hz, phase lag"
        )
    return {
        "kind": "butterworth",
        "order": order,
        "cutoff_Hz": float(cutoff_Hz),
        "design_cutoff_Hz": fd,
        "zero_phase": bool(zero_phase),
        "effective_order": 2 * order if zero_phase else order,
        "note": note,
    }
