"""The contact wire's position across the track and on the pantograph head (kinematic, plan).

The vertical dynamics stay 2-D; this is geometry only (source 003 §4.2, eqs. (4.1)–(4.2),
citing Kiessling et al. 2018). Conventions: chainage ``s`` along the track; lateral offsets
positive to the left looking towards increasing chainage; curvature ``κ`` positive for a curve to
the left; signed cant ``D`` positive where the left rail is the lower (a left curve).

* Track: ``κ(s)`` and ``D(s)`` piecewise linear (:class:`TrackAlignment`); heading
  ``ψ(s) = ∫κ`` and lateral position ``Y(s) = ∫ψ`` integrated exactly, in the small-angle
  (linearised) plan geometry that eq. (4.1) also uses.
* Wire: straight in plan between registration points at stagger ``b_i`` from the track centre
  line (:func:`wire_offset_m`); its offset from the curved axis is the stagger interpolated plus
  the versine, ``κ u (L − u)/2`` on a circular curve (``L²/(8R)`` at mid-span).
* Sweep ``d e/ds`` (eq. (4.1)) and the radial force at a support ``F = T·α``, ``α`` the
  change of direction of the wire there (eq. (4.2) for equal spans and ``b_{i+2} = b_i``).
* Head: cant tilts the vehicle by ``sin θ = D/g``; the head at height ``h`` above the rail plane
  shifts towards the inside of the curve by ``h·D/g`` (:func:`head_shift_m`); the contact point
  lies at ``e − h·D/g`` from the head's centre (``cos θ ≥ 0.989`` up to 200 mm of cant on
  1435 mm gauge, neglected along the tilted head).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ocl_sim.spec.track import CircularElement, TrackSpec

__all__ = [
    "TrackAlignment",
    "head_shift_m",
    "lateral_forces_N",
    "low_sweep_pct",
    "sweep_mm_m",
    "track_alignment",
    "wire_offset_m",
]

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class TrackAlignment:
    """Piecewise-linear curvature and cant along the chainage.

    Attributes
    ----------
    start_m, length_m
        Start chainage and length of each segment [m].
    curvature_1_m
        ``(κ_start, κ_end)`` of each segment [1/m] (``+1/R`` for a curve to the left).
    cant_m
        ``(D_start, D_end)`` of each segment, signed as the curvature [m].
    gauge_m
        Base of the cant angle [m].
    """

    start_m: FloatArray
    length_m: FloatArray
    curvature_1_m: FloatArray
    cant_m: FloatArray
    gauge_m: float

    def _locate(self, s: ArrayLike) -> tuple[FloatArray, NDArray[np.int64], FloatArray]:
        s = np.asarray(s, dtype=float)
        k = np.clip(np.searchsorted(self.start_m, s, side="right") - 1, 0, len(self.start_m) - 1)
        u = np.clip(s - self.start_m[k], 0.0, self.length_m[k])
        return s, k, u

    def _linear(self, table: FloatArray, s: ArrayLike) -> FloatArray:
        s, k, u = self._locate(s)
        a, b = table[k, 0], table[k, 1]
        out = a + (b - a) * u / self.length_m[k]
        inside = (s >= self.start_m[0]) & (s <= self.start_m[-1] + self.length_m[-1])
        return np.where(inside, out, 0.0)

    def curvature(self, s: ArrayLike) -> FloatArray:
        """Curvature ``κ(s)`` [1/m] (0 outside the elements)."""
        return self._linear(self.curvature_1_m, s)

    def cant(self, s: ArrayLike) -> FloatArray:
        """Signed cant ``D(s)`` [m] (0 outside the elements)."""
        return self._linear(self.cant_m, s)

    def _integrals(self) -> tuple[FloatArray, FloatArray]:
        k0, k1, ell = self.curvature_1_m[:, 0], self.curvature_1_m[:, 1], self.length_m
        dpsi = (k0 + k1) * ell / 2.0
        psi0 = np.concatenate([[0.0], np.cumsum(dpsi)])
        dy = psi0[:-1] * ell + k0 * ell**2 / 2.0 + (k1 - k0) * ell**2 / 6.0
        y0 = np.concatenate([[0.0], np.cumsum(dy)])
        return psi0, y0

    def heading_rad(self, s: ArrayLike) -> FloatArray:
        """Heading ``ψ(s) = ∫κ ds`` from the start (0 there) [rad], small angles."""
        s, k, u = self._locate(s)
        psi0, _ = self._integrals()
        k0, k1, ell = self.curvature_1_m[k, 0], self.curvature_1_m[k, 1], self.length_m[k]
        return np.where(s < self.start_m[0], 0.0, psi0[k] + k0 * u + (k1 - k0) * u**2 / (2.0 * ell))

    def lateral_m(self, s: ArrayLike) -> FloatArray:
        """Lateral position ``Y(s) = ∫ψ ds`` of the centre line from the start tangent [m]."""
        s, k, u = self._locate(s)
        psi0, y0 = self._integrals()
        k0, k1, ell = self.curvature_1_m[k, 0], self.curvature_1_m[k, 1], self.length_m[k]
        y = y0[k] + psi0[k] * u + k0 * u**2 / 2.0 + (k1 - k0) * u**3 / (6.0 * ell)
        end = self.start_m[-1] + self.length_m[-1]
        y = np.where(s > end, y + psi0[-1] * (s - end), y)
        return np.where(s < self.start_m[0], 0.0, y)


def _end_values(e: object) -> tuple[float, float]:
    if isinstance(e, CircularElement):
        sign = 1.0 if e.direction == "left" else -1.0
        return sign / e.radius_m, sign * e.cant_mm / 1000.0
    return 0.0, 0.0


def track_alignment(track: TrackSpec | None) -> TrackAlignment:
    """The alignment of a track spec (a straight track where none is given).

    A transition takes the curvature and cant of the element before at its start and of the
    element after at its end (straight, or the track's ends: none): a clothoid.
    """
    if track is None:
        one = np.array([[0.0, 0.0]])
        return TrackAlignment(np.array([0.0]), np.array([1.0]), one, one, 1.435)
    els = track.elements
    ends = [_end_values(e) for e in els]
    starts, lengths, kap, cant = [], [], [], []
    x = track.start_x_m
    for i, e in enumerate(els):
        if e.kind == "transition":
            before = ends[i - 1] if i > 0 else (0.0, 0.0)
            after = ends[i + 1] if i + 1 < len(els) else (0.0, 0.0)
        else:
            before = after = ends[i]
        starts.append(x)
        lengths.append(e.length_m)
        kap.append((before[0], after[0]))
        cant.append((before[1], after[1]))
        x += e.length_m
    return TrackAlignment(
        np.array(starts), np.array(lengths), np.array(kap), np.array(cant), track.gauge_m
    )


def _span_terms(
    al: TrackAlignment, x_sup: FloatArray, b_sup: FloatArray, s: FloatArray, span: NDArray
) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Chord slope relative to the tangent at the span's left support, its local ``y``, ``ψ``."""
    xl, xr = x_sup[span], x_sup[span + 1]
    psi_l = al.heading_rad(xl)
    y_l = al.lateral_m(xl)

    def y_loc(t: FloatArray) -> FloatArray:
        return al.lateral_m(t) - y_l - psi_l * (t - xl)

    slope = (b_sup[span + 1] - b_sup[span] + y_loc(xr)) / (xr - xl)
    return slope, y_loc(s), al.heading_rad(s) - psi_l


def _spans_of(x_sup: FloatArray, s: FloatArray) -> tuple[NDArray[np.int64], NDArray[np.bool_]]:
    span = np.clip(np.searchsorted(x_sup, s, side="right") - 1, 0, len(x_sup) - 2)
    inside = (s >= x_sup[0]) & (s <= x_sup[-1])
    return span, inside


def wire_offset_m(
    al: TrackAlignment, x_sup: ArrayLike, b_sup: ArrayLike, s: ArrayLike
) -> FloatArray:
    """Lateral offset ``e(s)`` of the contact wire from the track centre line [m].

    The wire is straight in plan between the registration points ``(x_i, b_i)``:
    ``e = b_i + (b_{i+1} − b_i + y_i(x_{i+1})) u/L − y_i(s)``, ``y_i`` the centre line's offset
    from its tangent at ``x_i``, ``u = s − x_i`` (source 003 eq. (4.1) integrated).

    Parameters
    ----------
    al
        The track alignment.
    x_sup, b_sup
        Chainage and stagger of the supports of one tension length [m] (increasing chainage;
        ``nan`` stagger where not given: the spans beside it give ``nan``).
    s
        Chainages [m].

    Returns
    -------
    ndarray
        Offset [m], positive to the left; ``nan`` outside the supports.
    """
    x_sup, b_sup, s = (np.asarray(a, dtype=float) for a in (x_sup, b_sup, s))
    span, inside = _spans_of(x_sup, s)
    slope, y, _ = _span_terms(al, x_sup, b_sup, s, span)
    e = b_sup[span] + slope * (s - x_sup[span]) - y
    return np.where(inside, e, np.nan)


def sweep_mm_m(al: TrackAlignment, x_sup: ArrayLike, b_sup: ArrayLike, s: ArrayLike) -> FloatArray:
    """Sweep ``Δb_m = d e/ds`` of the contact wire across the strip [mm/m] (eq. (4.1)).

    At a support it is the value in the span of larger chainage (the last support: the span
    before). Parameters as :func:`wire_offset_m`.
    """
    x_sup, b_sup, s = (np.asarray(a, dtype=float) for a in (x_sup, b_sup, s))
    span, inside = _spans_of(x_sup, s)
    slope, _, dpsi = _span_terms(al, x_sup, b_sup, s, span)
    return np.where(inside, 1000.0 * (slope - dpsi), np.nan)


def lateral_forces_N(
    al: TrackAlignment, x_sup: ArrayLike, b_sup: ArrayLike, tension_N: float
) -> FloatArray:
    """Radial force on the registration at each support, ``F_i = T·α_i`` [N] (eq. (4.2)).

    ``α_i = e'(x_i⁺) − e'(x_i⁻)``, the change of direction of the wire in plan at support
    ``i``; for equal spans ``L`` on a radius ``R`` with ``b_{i+1} = b_{i−1}`` it is
    ``L/R + 2(b_{i+1} − b_i)/L``, source 003 eq. (4.2). Positive: the wire pulls the support to
    the left. ``nan`` at the first and last support (anchored wire) and beside a missing stagger.

    Parameters
    ----------
    al
        The track alignment.
    x_sup, b_sup
        Supports of one tension length, as :func:`wire_offset_m`.
    tension_N
        Tension of one contact wire [N] (``H`` of eq. (4.2)).
    """
    x_sup, b_sup = np.asarray(x_sup, dtype=float), np.asarray(b_sup, dtype=float)
    out = np.full(len(x_sup), np.nan)
    if len(x_sup) < 3:
        return out
    inner = np.arange(1, len(x_sup) - 1)
    after, _, _ = _span_terms(al, x_sup, b_sup, x_sup[inner], inner)
    before, _, dpsi = _span_terms(al, x_sup, b_sup, x_sup[inner], inner - 1)
    out[inner] = tension_N * (after - (before - dpsi))
    return out


def head_shift_m(al: TrackAlignment, height_above_rail_m: float, s: ArrayLike) -> FloatArray:
    """Lateral shift of the head's centre from the track centre line by the cant [m].

    ``h·sin θ = h·D/g`` towards the inside of the curve (the lower rail), the vehicle tilted
    with the rail plane (its suspension's own roll neglected).
    """
    return height_above_rail_m * al.cant(s) / al.gauge_m


def low_sweep_pct(
    al: TrackAlignment, x_sup: ArrayLike, b_sup: ArrayLike, min_sweep_mm_m: float, step_m: float
) -> FloatArray:
    """Share of each span's length where the sweep ``|d e/ds|`` is below ``min_sweep_mm_m`` [%].

    Source 003 Table 4.2 "%bad_s". Evaluated at the midpoints of ``⌈L/step_m⌉`` equal parts of
    each span: the share is exact to one part per crossing of the limit (``step_m/L``).

    Returns
    -------
    ndarray
        One value a span; ``nan`` for a span beside a missing stagger.
    """
    x_sup, b_sup = np.asarray(x_sup, dtype=float), np.asarray(b_sup, dtype=float)
    out = np.full(len(x_sup) - 1, np.nan)
    for i in range(len(x_sup) - 1):
        n = max(int(np.ceil((x_sup[i + 1] - x_sup[i]) / step_m)), 1)
        mid = x_sup[i] + (np.arange(n) + 0.5) * (x_sup[i + 1] - x_sup[i]) / n
        d = np.abs(sweep_mm_m(al, x_sup, b_sup, mid))
        if np.isfinite(d).all():
            out[i] = 100.0 * float(np.mean(d < min_sweep_mm_m))
    return out
