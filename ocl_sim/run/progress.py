"""The progress bar of ``ocl run`` and ``--check-convergence`` (stderr, plain text).

One bar across every pass of a run, with the time elapsed and an estimate of the time left.
The mean-force loop (:mod:`ocl_sim.run.mean_force`) runs a second pass only when the first
one's mean contact force misses its tolerance, so the number of passes is not known in
advance: the bar takes the pass under way as the last one. Pass ``k``
at fraction ``f`` of its own time steps is ``(k − 1 + f)/k`` of the run; when a corrected pass
starts, the bar is rescaled to the passes now known (the start of pass 2 is 50 %) and says so,
and the estimate of the time left counts the whole new pass. It never restarts at 0 %. A
pre-pass at a coarser time step (``on_pass(0)``) takes the first :data:`PREPASS_SHARE` of the
bar, the passes the rest.

On a terminal the bar is redrawn in place (``\\r``); otherwise (a log file, a pipe, CI) one line
is written each time the run crosses another 10 %, and one when a corrected pass starts.
"""

from __future__ import annotations

import math
import sys
import time
from collections.abc import Callable

__all__ = ["Progress", "format_duration"]

#: A run shorter than this shows no progress at all [s].
QUIET_FOR_S = 1.0
#: Width of the bar [characters].
BAR_WIDTH = 30
#: Steps of the line-per-step output when the stream is not a terminal [fraction of the run].
LINE_STEP = 0.1
#: Share of the bar for the mean-force loop's pre-pass [-]: at 4x the time step it costs about a
#: quarter of a passage, a fifth of a run of one pre-pass and one passage.
PREPASS_SHARE = 0.2


def format_duration(seconds: float) -> str:
    """``m:ss`` below an hour, ``h:mm:ss`` above (``--:--`` for an unknown duration)."""
    if not math.isfinite(seconds) or seconds < 0.0:
        return "--:--"
    s = int(round(seconds))
    h, rest = divmod(s, 3600)
    m, s = divmod(rest, 60)
    return f"{h}:{m:02d}:{s:02d}" if h else f"{m}:{s:02d}"


class Progress:
    """A plain-text progress bar on stderr that appears only for runs longer than a second.

    Called with the fraction done of the current pass (``0…1``), as the solver's ``progress``
    callback; :meth:`start_pass` (the mean-force loop's ``on_pass``) tells it that pass
    ``n`` begins.

    Parameters
    ----------
    label
        Written before the bar (the scenario's name).
    enabled
        False: write nothing (``--quiet``, batch workers).
    stream
        Where to write (stderr by default); redrawn in place only if ``stream.isatty()``.
    clock
        Seconds of a monotonic clock (:func:`time.perf_counter` by default; tests pass a fake).
    """

    def __init__(
        self,
        label: str,
        enabled: bool,
        stream=None,
        clock: Callable[[], float] = time.perf_counter,
    ) -> None:
        self.label = label
        self.enabled = enabled
        self.stream = stream or sys.stderr
        self.clock = clock
        self.t0 = clock()
        self.shown = False
        self.prefix = ""
        self.passes = 1
        self.offset, self.scale = 0.0, 1.0
        self.in_prepass = False
        self.fraction = 0.0
        isatty = getattr(self.stream, "isatty", None)
        self.terminal = bool(isatty()) if callable(isatty) else False
        self._last_step = -1
        self._width = 0

    # -- what the bar shows -------------------------------------------------------------------
    def overall(self, fraction: float) -> float:
        """Fraction of the whole run done at ``fraction`` of the current pass."""
        f = min(max(float(fraction), 0.0), 1.0)
        return self.offset + self.scale * (self.passes - 1 + f) / self.passes

    def elapsed_s(self) -> float:
        """Seconds since the bar was made."""
        return self.clock() - self.t0

    def remaining_s(self, overall: float) -> float:
        """Estimated seconds left at ``overall`` of the run done (``nan`` before any progress):
        the time so far times the part left over the part done."""
        if overall <= 0.0:
            return math.nan
        return self.elapsed_s() * (1.0 - overall) / overall

    def text(self, fraction: float) -> str:
        """The bar's text at ``fraction`` of the current pass (no ``\\r``, no newline)."""
        p = self.overall(fraction)
        n = int(BAR_WIDTH * p)
        bar = "#" * n + "." * (BAR_WIDTH - n)
        times = (
            f"elapsed {format_duration(self.elapsed_s())}, "
            f"left {format_duration(self.remaining_s(p))}"
        )
        return f"{self.label} {self.prefix}[{bar}] {100 * p:3.0f}%  {times}"

    # -- calls ----------------------------------------------------------------------------------
    def start_pass(self, n: int) -> None:
        """Pass ``n`` (from 1) begins: a corrected pass of the mean force when ``n > 1``; 0: the
        pre-pass, which takes the first :data:`PREPASS_SHARE` of the bar."""
        if n == 0:
            self.offset, self.scale, self.prefix = 0.0, PREPASS_SHARE, "pre-pass "
            self.in_prepass = True
            return
        if self.in_prepass:
            self.offset, self.scale = PREPASS_SHARE, 1.0 - PREPASS_SHARE
            self.in_prepass = False
        self.passes = max(int(n), 1)
        self.prefix = f"pass {self.passes} " if self.passes > 1 else ""
        self.fraction = 0.0
        if self.passes > 1:
            self._last_step = int(self.overall(0.0) / LINE_STEP + 1e-9)
            if self._visible() and not self.terminal:
                self._line(f"{self.label}: pass {self.passes} (mean force corrected)")

    def __call__(self, fraction: float) -> None:
        self.fraction = float(fraction)
        if not self._visible():
            return
        if self.terminal:
            frame = self.text(fraction)
            pad = " " * max(self._width - len(frame), 0)
            self._width = len(frame)
            self.stream.write(f"\r{frame}{pad}")
            self.stream.flush()
            self.shown = True
            return
        step = int(self.overall(fraction) / LINE_STEP + 1e-9)
        if step > self._last_step:
            self._last_step = step
            self._line(self.text(fraction))

    def close(self) -> None:
        """End the bar's line (only if it was shown on a terminal)."""
        if self.shown and self.terminal:
            self.stream.write("\n")
            self.stream.flush()

    # -- helpers --------------------------------------------------------------------------------
    def _visible(self) -> bool:
        return self.enabled and self.elapsed_s() >= QUIET_FOR_S

    def _line(self, text: str) -> None:
        self.stream.write(text + "\n")
        self.stream.flush()
        self.shown = True
