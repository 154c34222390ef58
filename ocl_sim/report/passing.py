"""The passing frequencies the spectrum of the report marks: a pantograph at speed v passes
spans of length L at f = v / L and droppers spaced d apart at f = v / d (docs/report.md).

The excitation of the contact wire repeats with the spans (the elasticity varies along each)
and with the droppers (their masses and stiffnesses are points along the wire), so peaks of the
contact-force spectrum are expected near these frequencies and their harmonics.
"""

from __future__ import annotations

import numpy as np

__all__ = ["mean_dropper_spacing_m", "passing_frequencies", "section_span_lengths_m"]

#: Tolerance of a span end on the section's bounds [m] (chainages are given to the mm).
_TOL_M = 1e-3


def section_span_lengths_m(model, section_m: tuple[float, float]) -> list[float]:
    """Lengths of the spans lying inside the analysis section [m], every tension length.

    Parameters
    ----------
    model
        The compiled :class:`~ocl_sim.model.model.Model` (its ``tension_lengths``).
    section_m
        Start and end chainage of the analysis section [m].
    """
    lo, hi = section_m
    out = []
    for tl in model.tension_lengths:
        for start, length in zip(tl.span_start_m, tl.span_length_m, strict=True):
            if start >= lo - _TOL_M and start + length <= hi + _TOL_M:
                out.append(float(length))
    return out


def mean_dropper_spacing_m(droppers, section_m: tuple[float, float]) -> float | None:
    """Mean distance between neighbouring droppers of the same span, over the droppers of the
    first contact wire inside the analysis section [m]; None with fewer than two in a span.

    Parameters
    ----------
    droppers
        The model's :class:`~ocl_sim.model.arrays.Droppers` (``x_m``, ``tension_length``,
        ``span``, ``cw``).
    section_m
        Start and end chainage of the analysis section [m].
    """
    x = np.asarray(droppers.x_m, dtype=float)
    sel = (x >= section_m[0] - _TOL_M) & (x <= section_m[1] + _TOL_M)
    sel &= np.asarray(droppers.cw) == 0
    gaps = []
    keys = np.stack([np.asarray(droppers.tension_length), np.asarray(droppers.span)], axis=1)
    for key in np.unique(keys[sel], axis=0):
        in_span = sel & (keys[:, 0] == key[0]) & (keys[:, 1] == key[1])
        gaps.extend(np.diff(np.sort(x[in_span])).tolist())
    gaps = [g for g in gaps if g > _TOL_M]
    return float(np.mean(gaps)) if gaps else None


def passing_frequencies(
    speed_kmh: float, span_lengths_m: list[float], dropper_spacing_m: float | None
) -> list[dict]:
    """The span-passing frequency of every distinct span length and the dropper-passing
    frequency of the mean dropper spacing, as marks of the spectrum.

    Returns
    -------
    list of dict
        ``f_Hz``, ``label`` (with the formula and the length), ``gid`` (``span-passing-1``,
        …, ``dropper-passing``) and ``length_m``.
    """
    v_m_s = speed_kmh / 3.6
    out = []
    for k, length in enumerate(sorted({round(v, 3) for v in span_lengths_m}), start=1):
        out.append(
            {
                "f_Hz": v_m_s / length,
                "label": f"span passing v/L = {v_m_s / length:.2f} Hz (L = {length:g} m)",
                "gid": f"span-passing-{k}",
                "length_m": length,
            }
        )
    if dropper_spacing_m:
        f = v_m_s / dropper_spacing_m
        out.append(
            {
                "f_Hz": f,
                "label": f"dropper passing v/d = {f:.2f} Hz (d = {dropper_spacing_m:.2f} m, mean)",
                "gid": "dropper-passing",
                "length_m": dropper_spacing_m,
            }
        )
    return out
