"""Histories kept over a window of the record around each point's passage.

A run keeps the contact-wire displacement at every support, and the forces of the section's
droppers and steady arms, for clause 9.3 and for ``timeseries.h5``. Kept whole, they grow as the
number of points times the number of steps — with the square of a whole-line section's length.
:func:`history_windows` chooses, for each point, the steps while a pantograph is within
``analysis.history_window_m`` of it (plus the filter's settling); :class:`WindowedRows` holds
them (docs/postprocessing.md "Uplift at the supports", docs/results.md).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

__all__ = ["WindowedRows", "history_windows"]


def history_windows(
    x_m: NDArray[np.float64],
    contact_x_m: NDArray[np.float64],
    half_width_m: float | None,
    margin_steps: int = 0,
) -> tuple[NDArray[np.intp], int]:
    """The steps of the record kept for the history of each point of the line.

    A point at ``x`` is kept from the step at which the leading pantograph reaches ``x − D``
    to the step at which the last one is past ``x + D`` (``D = half_width_m``), widened by
    ``margin_steps`` on each side (the filter's settling,
    :func:`~ocl_sim.post.filters.settling_steps`): every point gets the same number of steps,
    the longest such window, so that the histories are one 2-D array.

    Parameters
    ----------
    x_m
        Chainage of each point [m], shape ``(n,)``.
    contact_x_m
        Chainage of each pantograph's contact point at every step [m], shape
        ``(n_steps + 1, n_p)``, not decreasing in time.
    half_width_m
        ``D`` [m]; ``None``: the whole record for every point.
    margin_steps
        Steps added on each side.

    Returns
    -------
    first_step : ndarray of int, shape (n,)
        First step kept of each point.
    n_cols : int
        Steps kept of each point (all of them: ``n_steps + 1``, ``first_step`` all 0).
    """
    x = np.asarray(x_m, dtype=float)
    xs = np.asarray(contact_x_m, dtype=float)
    n_t = xs.shape[0]
    whole = np.zeros(x.size, dtype=np.intp), n_t
    if half_width_m is None or x.size == 0 or xs.shape[1] == 0:
        return whole
    lead, rear = xs.max(axis=1), xs.min(axis=1)
    if np.any(np.diff(lead) < 0.0) or np.any(np.diff(rear) < 0.0):
        return whole  # a train that runs back: every step may matter
    start = np.searchsorted(lead, x - half_width_m, side="left") - margin_steps
    stop = np.searchsorted(rear, x + half_width_m, side="right") + margin_steps
    start, stop = np.clip(start, 0, n_t), np.clip(stop, 0, n_t)
    n_cols = int(max(1, (stop - start).max()))
    if n_cols >= n_t:
        return whole
    return np.minimum(start, n_t - n_cols).astype(np.intp), n_cols


class WindowedRows:
    """Histories of several points, each kept over its own window of ``n_cols`` steps.

    Row ``j`` of :attr:`data` holds the steps ``first_step[j] … first_step[j] + n_cols − 1``
    (:func:`history_windows`); a whole-record window is the plain ``(n, n_steps + 1)`` array.
    ``order`` lists the rows by first step, ``first_sorted`` and ``end_sorted`` their first and
    end steps in that order (:meth:`rows_at`; read by the compiled recorder,
    :func:`~ocl_sim.solve.compiled_step.put_differences`).
    """

    def __init__(self, first_step: NDArray[np.intp], n_cols: int, n_steps: int) -> None:
        self.first_step = np.asarray(first_step, dtype=np.intp)
        self.n_cols = int(n_cols)
        self.whole = self.n_cols == n_steps + 1
        self.data = np.zeros((self.first_step.size, self.n_cols))
        self.order = np.argsort(self.first_step, kind="stable")
        self.first_sorted = self.first_step[self.order]
        self.end_sorted = self.first_sorted + self.n_cols
        self._all = np.arange(self.first_step.size)

    def rows_at(self, i: int) -> NDArray[np.intp]:
        """The rows whose window holds step ``i``."""
        if self.whole:
            return self._all
        a = int(np.searchsorted(self.end_sorted, i, side="right"))
        b = int(np.searchsorted(self.first_sorted, i, side="right"))
        return self.order[a:b]

    def put(self, i: int, rows: NDArray[np.intp], values: NDArray[np.float64]) -> None:
        """Step ``i`` of the given rows (``rows_at(i)``)."""
        if self.whole:
            self.data[:, i] = values
        else:
            self.data[rows, i - self.first_step[rows]] = values
