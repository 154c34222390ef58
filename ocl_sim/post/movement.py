"""Movements of the contact wire and the contact point for the height checks of 9.3 and 9.4
(IEC 60913, 5.10.4: minimum and maximum contact-wire height at special locations).

Plain numpy: the largest upward movement of the contact point from the wire's rest position
(9.4) and the lowest point of a displacement envelope kept during the run (9.3).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

__all__ = ["Extreme", "lowest_point", "max_upward_movement"]


@dataclass(frozen=True)
class Extreme:
    """An extreme movement and where it occurs.

    Attributes
    ----------
    movement_m
        The movement [m] (upwards for 9.4, downwards positive for 9.3); NaN without samples.
    x_m
        Chainage where it occurs [m].
    index
        Sample (or node) index where it occurs; -1 without samples.
    """

    movement_m: float
    x_m: float
    index: int


def max_upward_movement(
    x_m: NDArray[np.float64], height_m: NDArray[np.float64], rest_height_m: NDArray[np.float64]
) -> Extreme:
    """Maximum upward movement of the contact point (9.4): ``max(height − rest height)``.

    Parameters
    ----------
    x_m
        Contact-point chainage at each sample [m].
    height_m
        Contact-point height at each sample [m] (filtered as the other outputs, 9.1).
    rest_height_m
        Height at rest of the contact wire at the same chainage [m].

    Returns
    -------
    Extreme
        The movement [m] and its chainage.
    """
    up = np.asarray(height_m, dtype=float) - np.asarray(rest_height_m, dtype=float)
    if up.size == 0 or not np.isfinite(up).any():
        return Extreme(float("nan"), float("nan"), -1)
    i = int(np.nanargmax(up))
    return Extreme(float(up[i]), float(x_m[i]), i)


def lowest_point(x_m: NDArray[np.float64], min_displacement_m: NDArray[np.float64]) -> Extreme:
    """Maximum downward movement (9.3) from an envelope of the lowest displacement per node.

    Parameters
    ----------
    x_m
        Chainage of each node [m].
    min_displacement_m
        Lowest displacement from rest of each node during the run [m] (upwards positive).

    Returns
    -------
    Extreme
        ``movement_m`` positive downwards (``−min``), the node's chainage and index.
    """
    w = np.asarray(min_displacement_m, dtype=float)
    if w.size == 0:
        return Extreme(float("nan"), float("nan"), -1)
    i = int(np.argmin(w))
    return Extreme(float(-w[i]), float(x_m[i]), i)
