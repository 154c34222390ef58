"""Accuracy Q of a pantograph model against a test-rig measurement (EN 50318:2018 / IEC 63453,
6.3, eq. (5)).

``Q = (1 − 1/(f_n − f_1) · Σ_{i=1}^{n−1} (f_{i+1} − f_i) |1 − log|m_model,i| / log|m_meas,i||)
× 100 %`` over the frequencies of a band, on the magnitudes of the apparent masses; frequencies
whose measured apparent mass is below 2 kg are excluded (NOTE 2: the denominator ``log|m_meas|``
would approach zero) before the sum, so ``f_1 … f_n`` are the frequencies that remain. The
model is valid when Q is greater than 90 % over 0.5–20 Hz and over 0.5–5 Hz (6.3). The numbers
are those of :func:`ocl_sim.standards.pantograph_validation.pantograph_validation`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ocl_sim.standards.pantograph_validation import pantograph_validation

__all__ = ["PantographAccuracy", "accuracy_Q_pct", "pantograph_accuracy"]

_RULES = pantograph_validation()


def accuracy_Q_pct(
    frequency_Hz: ArrayLike,
    m_model_kg: ArrayLike,
    m_measured_kg: ArrayLike,
    band_Hz: tuple[float, float] = _RULES.frequency_range_Hz,
) -> float:
    """Accuracy ``Q`` of eq. (5) over one band [%] (6.3).

    Parameters
    ----------
    frequency_Hz
        Excitation frequencies, strictly increasing [Hz].
    m_model_kg, m_measured_kg
        Apparent masses of the model and of the rig at those frequencies (real or complex;
        only the magnitudes count) [kg].
    band_Hz
        ``(lower, upper)``: the points with ``lower ≤ f ≤ upper`` are used (default 0.5–20 Hz).

    Returns
    -------
    float
        ``Q`` [%]; 100 for identical magnitudes, negative for a model far off.

    Raises
    ------
    ValueError
        For arrays of different lengths, frequencies not strictly increasing or not finite, a
        non-finite or zero magnitude, or fewer than 2 points left in the band once the measured
        apparent masses below 2 kg are excluded (NOTE 2).
    """
    f = np.asarray(frequency_Hz, dtype=float)
    model = np.abs(np.asarray(m_model_kg))
    meas = np.abs(np.asarray(m_measured_kg))
    if f.ndim != 1 or model.shape != f.shape or meas.shape != f.shape:
        raise ValueError("frequency and apparent masses must be 1-D arrays of equal length")
    if not np.all(np.isfinite(f)) or np.any(np.diff(f) <= 0.0):
        raise ValueError("frequencies must be finite and strictly increasing")
    lo, hi = band_Hz
    span = max(abs(lo), abs(hi), 1.0) * 1e-9  # a band edge equal to a grid frequency is inside
    keep = (f >= lo - span) & (f <= hi + span) & (meas >= _RULES.min_measured_apparent_mass_kg)
    f, model, meas = f[keep], model[keep], meas[keep]
    if f.size < 2:
        raise ValueError(
            f"fewer than 2 frequencies in {lo:g}-{hi:g} Hz with a measured apparent mass of at "
            f"least {_RULES.min_measured_apparent_mass_kg:g} kg (6.3 NOTE 2)"
        )
    if not (np.all(np.isfinite(model)) and np.all(model > 0.0) and np.all(np.isfinite(meas))):
        raise ValueError("apparent masses must be finite and non-zero")
    deviation = np.abs(1.0 - np.log(model[:-1]) / np.log(meas[:-1]))
    return float((1.0 - np.sum(np.diff(f) * deviation) / (f[-1] - f[0])) * 100.0)


@dataclass(frozen=True, eq=False)
class PantographAccuracy:
    """The comparison of 6.3 of a pantograph model with a rig measurement.

    Attributes
    ----------
    frequency_Hz
        Excitation frequencies [Hz].
    model_kg, measured_kg
        Apparent masses of the model and of the rig (complex where the phase is known) [kg].
    q_full_pct
        Q over 0.5–20 Hz [%] (eq. (5)).
    q_low_pct
        Q over 0.5–5 Hz [%].
    passed
        Both Q greater than 90 % (6.3).
    """

    frequency_Hz: NDArray[np.float64]
    model_kg: NDArray
    measured_kg: NDArray
    q_full_pct: float
    q_low_pct: float
    passed: bool


def pantograph_accuracy(
    frequency_Hz: ArrayLike, m_model: ArrayLike, m_measured: ArrayLike
) -> PantographAccuracy:
    """Q of a model over both bands of 6.3 and the 90 % criterion.

    Parameters
    ----------
    frequency_Hz
        Excitation frequencies, strictly increasing [Hz].
    m_model, m_measured
        Apparent masses of model and rig [kg].

    Returns
    -------
    PantographAccuracy
    """
    f = np.asarray(frequency_Hz, dtype=float)
    model, meas = np.asarray(m_model), np.asarray(m_measured)
    q_full = accuracy_Q_pct(f, model, meas, _RULES.frequency_range_Hz)
    q_low = accuracy_Q_pct(f, model, meas, _RULES.low_band_Hz)
    limit = _RULES.min_accuracy_pct
    return PantographAccuracy(
        frequency_Hz=f,
        model_kg=model,
        measured_kg=meas,
        q_full_pct=q_full,
        q_low_pct=q_low,
        passed=bool(q_full > limit and q_low > limit),
    )
