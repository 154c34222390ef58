"""The progress bar of ``ocl run`` and ``--check-convergence`` (stderr, plain text)."""

from __future__ import annotations

import sys
import time

__all__ = ["Progress"]


class Progress:
    """A plain-text progress bar on stderr that appears only for runs longer than a second.

    Called with the fraction done (``0…1``), as the solver's ``progress`` callback;
    ``prefix`` goes before the bar (``"pass 2 "`` on a corrected pass of the mean force).
    """

    def __init__(self, label: str, enabled: bool, stream=None) -> None:
        self.label = label
        self.enabled = enabled
        self.stream = stream or sys.stderr
        self.t0 = time.perf_counter()
        self.shown = False
        self.prefix = ""

    def __call__(self, fraction: float) -> None:
        if not self.enabled or time.perf_counter() - self.t0 < 1.0:
            return
        n = int(30 * fraction)
        self.stream.write(
            f"\r{self.label} {self.prefix}[{'#' * n}{'.' * (30 - n)}] {100 * fraction:3.0f}%"
        )
        self.stream.flush()
        self.shown = True

    def close(self) -> None:
        """End the bar's line (only if it was shown)."""
        if self.shown:
            self.stream.write("\n")
            self.stream.flush()
