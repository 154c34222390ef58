"""Seeded geometric defects: draw the deviations and apply them to the nominal geometry.

The GWML study (``003_3637278f5abeeea4.txt``, section 4.4, Table 4.6) applies random
deviations of the contact-wire height and stagger within installation tolerances, drawn
uniformly. :func:`apply_defects` draws them from ``numpy.random.default_rng`` in a fixed order
and changes the design geometry before the form finding, so that the dropper lengths follow
the defective heights (``form_finding: design_heights``). The drawn values come back as a
:class:`Defects` table (the run writes it to ``defects.csv``).

Order of the draws (fixed; docs/realistic_lines.md "Geometric defects"). Each quantity has a
random stream of its own, ``default_rng([seed, q])`` with ``q`` its number in
:data:`QUANTITIES`, so that adding or removing one quantity's tolerance leaves the others'
values unchanged. A stream gives one standard value per element in line order (tension lengths
as the catenary lists them; supports from the first to the last; droppers span by span, in
chainage order within the span), also for elements whose tolerance is none: a zone that
changes one stretch's tolerance leaves the values elsewhere unchanged. The deviation is the
standard value times the element's tolerance: ``uniform``: ``U[−1, 1)·tol``; ``normal``:
``N(0, 1)·tol/k`` with ``k`` = :data:`~ocl_sim.spec.defects.NORMAL_TOLERANCE_SIGMAS`.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, replace
from typing import NamedTuple

import numpy as np
from numpy.typing import NDArray

from ocl_sim.model.geometry import SpanLayout, TensionLengthLayout
from ocl_sim.spec.defects import NORMAL_TOLERANCE_SIGMAS, DefectsSpec

__all__ = ["QUANTITIES", "DefectRow", "Defects", "apply_defects", "standard_draws"]

#: The quantities in the order of their random streams: (name, element, tolerance field).
QUANTITIES = (
    ("cw_height", "support", "cw_height_supports_mm"),
    ("cw_stagger", "support", "cw_stagger_mm"),
    ("cw_height", "dropper", "cw_height_droppers_mm"),
    ("dropper_length", "dropper", "dropper_length_mm"),
)


class DefectRow(NamedTuple):
    """One drawn deviation (one row of ``defects.csv``).

    ``span`` is the span number (from 1) of a dropper and 0 for a support; ``index`` the
    support number in its tension length, or the dropper number in its span (from 1).
    ``applied`` is False for a stagger deviation at a support without a nominal stagger.
    """

    tension_length: str
    element: str
    span: int
    index: int
    x_m: float
    quantity: str
    tolerance_mm: float
    deviation_mm: float
    applied: bool


@dataclass(frozen=True)
class Defects:
    """The deviations drawn for one line (``catenary.defects``).

    Attributes
    ----------
    seed, distribution
        As the scenario gives them.
    rows
        One :class:`DefectRow` per drawn value, in the order of :data:`QUANTITIES` and of the
        elements along the line.
    dropper_x_m, dropper_cw_height_change_mm
        Every dropper's chainage [m] and the change of its design contact-wire height [mm]:
        the chord's change from its supports' deviations plus its own (``nan`` in
        ``dropper_lengths`` form finding, where the heights follow from the lengths).
    """

    seed: int
    distribution: str
    rows: tuple[DefectRow, ...]
    dropper_x_m: NDArray[np.float64]
    dropper_cw_height_change_mm: NDArray[np.float64]

    def deviations_mm(self, quantity: str, element: str) -> NDArray[np.float64]:
        """The deviations of one quantity at one kind of element [mm], in line order."""
        return np.array(
            [r.deviation_mm for r in self.rows if r.quantity == quantity and r.element == element]
        )


def standard_draws(seed: int, stream: int, n: int, distribution: str) -> NDArray[np.float64]:
    """``n`` standard values of stream ``stream``: ``U[−1, 1)`` or ``N(0, 1)/k``.

    Parameters
    ----------
    seed
        ``catenary.defects.seed``.
    stream
        Number of the quantity in :data:`QUANTITIES`.
    n
        Number of elements.
    distribution
        ``"uniform"`` or ``"normal"``.

    Returns
    -------
    ndarray
        Values whose product with a tolerance is the deviation.
    """
    rng = np.random.default_rng([seed, stream])
    if distribution == "uniform":
        return rng.uniform(-1.0, 1.0, n)
    return rng.standard_normal(n) / NORMAL_TOLERANCE_SIGMAS


def _tolerances_mm(spec: DefectsSpec, field: str, x_m: Sequence[float]) -> list[float | None]:
    """The tolerance of ``field`` at each chainage: the line's, or the last zone's there."""
    out = []
    for x in x_m:
        tol = getattr(spec, field)
        for z in spec.zones:
            value = getattr(z, field)
            if value is not None and z.from_m <= x <= z.to_m:
                tol = value
        out.append(tol)
    return out


def _draw(spec: DefectsSpec, stream: int, tol: list[float | None]) -> list[float | None]:
    """Deviation [mm] (None: no tolerance) of each element of stream ``stream``."""
    if all(t is None for t in tol):
        return [None] * len(tol)
    z = standard_draws(spec.seed, stream, len(tol), spec.distribution)
    return [None if t is None else float(t * v) for t, v in zip(tol, z, strict=True)]


def _apply(tl: TensionLengthLayout, dh, ds, dd, heights: bool):
    """One tension length with its deviations [mm] (None: none) applied; and the change of
    the design contact-wire height at each of its droppers [mm] (``heights``: design heights
    given; else the lengths are, and the heights follow in the form finding: nan)."""
    supports = tuple(
        replace(
            s,
            cw_height_m=s.cw_height_m + (h or 0.0) / 1000.0,
            cw_stagger_m=None if s.cw_stagger_m is None else s.cw_stagger_m + (g or 0.0) / 1000.0,
        )
        for s, h, g in zip(tl.supports, dh, ds, strict=True)
    )
    spans, change_mm, k = [], [], 0
    for j, span in enumerate(tl.spans):
        left, right = dh[j] or 0.0, dh[j + 1] or 0.0
        droppers = []
        for d in span.droppers:
            own = dd[k] or 0.0
            k += 1
            if heights:  # the span's design between its actual supports, plus its own error
                s_frac = (d.x_m - span.start_m) / span.length_m
                total = (1.0 - s_frac) * left + s_frac * right + own
                droppers.append(replace(d, cw_height_m=d.cw_height_m + total / 1000.0))
                change_mm.append(total)
            else:
                droppers.append(replace(d, length_m=d.length_m + own / 1000.0))
                change_mm.append(float("nan"))
        spans.append(SpanLayout(span.start_m, span.length_m, tuple(droppers)))
    return TensionLengthLayout(tl.name, supports, tuple(spans)), change_mm


def apply_defects(
    layouts: Sequence[TensionLengthLayout], spec: DefectsSpec, form_finding: str
) -> tuple[list[TensionLengthLayout], Defects]:
    """The tension lengths with the drawn deviations applied, and the table of them.

    Contact-wire height at each support (steady arm): ``cw_height_m + δ_s``; stagger:
    ``cw_stagger_m + δ`` where a nominal stagger is given. At each dropper, with
    ``design_heights``: the span's design between its actual supports (the nominal design
    height, pre-sag below the chord or as tabulated, plus the chord's change
    ``(1 − s)·δ_left + s·δ_right``) plus the dropper's own ``δ_d``; the form finding then cuts
    the droppers to these heights. With ``dropper_lengths``: the length ``+ δ_L`` (the heights
    follow in the form finding).

    Parameters
    ----------
    layouts
        The nominal tension lengths (:func:`ocl_sim.model.compile.catenary_layouts`).
    spec
        ``catenary.defects``.
    form_finding
        ``catenary.form_finding``: which dropper quantity is a given of the form finding.

    Returns
    -------
    layouts, defects

    Raises
    ------
    ValueError
        For a dropper tolerance the form finding cannot apply (``spec/rules.py`` reports it as
        a located input error first).
    """
    sup = [(tl.name, 0, i + 1, s.x_m) for tl in layouts for i, s in enumerate(tl.supports)]
    drp = [
        (tl.name, j + 1, d.index, d.x_m)
        for tl in layouts
        for j, span in enumerate(tl.spans)
        for d in span.droppers
    ]
    places = [sup if element == "support" else drp for _, element, _ in QUANTITIES]
    tol = [
        _tolerances_mm(spec, f, [e[3] for e in places[q]]) for q, (*_, f) in enumerate(QUANTITIES)
    ]
    dev = [_draw(spec, q, t) for q, t in enumerate(tol)]
    heights = form_finding == "design_heights"
    dq, unused = (2, 3) if heights else (3, 2)
    if any(v is not None for v in dev[unused]):
        raise ValueError(f"form_finding {form_finding} cannot apply {QUANTITIES[unused][2]}")
    out, change, i, k = [], [], 0, 0
    for tl in layouts:
        n, m = len(tl.supports), len(tl.droppers)
        new, ch = _apply(tl, dev[0][i : i + n], dev[1][i : i + n], dev[dq][k : k + m], heights)
        out.append(new)
        change += ch
        i, k = i + n, k + m
    stagger_given = [s.cw_stagger_m is not None for tl in layouts for s in tl.supports]
    rows = [
        DefectRow(
            e[0],
            element,
            e[1],
            e[2],
            e[3],
            quantity,
            t,
            v,
            stagger_given[j] if quantity == "cw_stagger" else True,
        )
        for q, (quantity, element, _) in enumerate(QUANTITIES)
        for j, (e, t, v) in enumerate(zip(places[q], tol[q], dev[q], strict=True))
        if v is not None
    ]
    return out, Defects(
        seed=spec.seed,
        distribution=spec.distribution,
        rows=tuple(rows),
        dropper_x_m=np.array([e[3] for e in drp]),
        dropper_cw_height_change_mm=np.array(change),
    )
