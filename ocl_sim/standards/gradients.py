"""Limits of the contact-wire gradient and of its change between spans, by speed (informative).

The numbers are read from ``contact_wire_gradients.yaml`` (:mod:`ocl_sim.standards.source`):
source 003 §4.3, citing Furrer+Frey 2014, gives 1 ‰ and 0.5 ‰ at 225 km/h, and nothing at any
other speed (EN 50119's table of gradients against speed is not held). docs/realistic_lines.md
"Gradient zones".
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ocl_sim.standards.source import load, record

__all__ = [
    "GRADIENTS_FILE",
    "GradientLimit",
    "GradientLimits",
    "gradient_limits",
]

GRADIENTS_FILE = "contact_wire_gradients.yaml"


@dataclass(frozen=True)
class GradientLimit:
    """The limits at one sourced speed.

    Attributes
    ----------
    speed_kmh
        Speed [km/h].
    max_gradient_permille
        Largest contact-wire gradient of a span [‰].
    max_gradient_change_permille
        Largest change of the gradient between consecutive spans [‰].
    """

    speed_kmh: float
    max_gradient_permille: float
    max_gradient_change_permille: float


@dataclass(frozen=True)
class GradientLimits:
    """The sourced rows, in increasing speed, with where they come from.

    Attributes
    ----------
    rows
        One :class:`GradientLimit` a sourced speed.
    citation
        Source and location, for the advisory text.
    """

    rows: tuple[GradientLimit, ...]
    citation: str

    @property
    def speed_range_kmh(self) -> tuple[float, float]:
        """Lowest and highest sourced speed [km/h]."""
        return self.rows[0].speed_kmh, self.rows[-1].speed_kmh

    def at(self, speed_kmh: float) -> GradientLimit | None:
        """The limits at ``speed_kmh`` [km/h]: linear between two sourced speeds, None outside.

        Parameters
        ----------
        speed_kmh
            Operation speed [km/h].

        Returns
        -------
        GradientLimit or None
            None where the speed lies outside the sourced range (the gradients are then not
            checked: no source says what holds there).
        """
        lo, hi = self.speed_range_kmh
        if not lo <= speed_kmh <= hi:
            return None
        v = np.array([r.speed_kmh for r in self.rows])
        g = np.array([r.max_gradient_permille for r in self.rows])
        c = np.array([r.max_gradient_change_permille for r in self.rows])
        return GradientLimit(
            speed_kmh=float(speed_kmh),
            max_gradient_permille=float(np.interp(speed_kmh, v, g)),
            max_gradient_change_permille=float(np.interp(speed_kmh, v, c)),
        )


def gradient_limits() -> GradientLimits:
    """The limits of ``contact_wire_gradients.yaml`` (rows sorted by speed)."""
    data = load(GRADIENTS_FILE)
    entry = data["gradient_limits"]
    source = data["meta"]["sources"][entry["source"]]
    rows = tuple(
        sorted((record(GradientLimit, row) for row in entry["rows"]), key=lambda r: r.speed_kmh)
    )
    citation = (
        f"source {entry['source']} ({source['file']}) {entry['location']}, citing "
        + ", ".join(source["cites"])
    )
    return GradientLimits(rows=rows, citation=citation)
