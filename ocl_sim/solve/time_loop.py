"""The loops over a passage's time steps: from Python one step at a time, or in compiled chunks.

:func:`time_loop` runs the steps on the whole line, :func:`window_loop` on the window that
follows the train (:mod:`ocl_sim.solve.window`, moving it on as the train goes). Where the whole
step is compiled (:class:`~ocl_sim.solve.compiled_loop.CompiledLoop`) the steps run in chunks
up to the next progress checkpoint; a step that needs Python (a column wider than the column
cache's slots, a failing small system) and every step of a run with a monitor (the
apparent-mass rig) run one by one (:func:`~ocl_sim.solve.stepper.advance`, then
:meth:`~ocl_sim.solve.recording.Recorder.record`). Every checkpoint (a hundredth of the steps)
stops a diverging run and reports the progress.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
from numpy.typing import NDArray

from ocl_sim.errors import SolverError
from ocl_sim.solve.compiled_loop import CompiledLoop, record_map
from ocl_sim.solve.recording import Recorder
from ocl_sim.solve.step_state import StepConstants, StepState
from ocl_sim.solve.stepper import advance
from ocl_sim.solve.window import WindowRun

__all__ = ["DIVERGENCE_M", "time_loop", "window_loop"]

#: Head or wire displacement [m] taken as divergence.
DIVERGENCE_M = 5.0


def _checkpoint(s: StepState, t_s: float, done: float, progress) -> None:
    """Stop on divergence (a NaN or a displacement over :data:`DIVERGENCE_M`); report."""
    if not (np.isfinite(s.u[::97]).all() and np.all(np.abs(s.z) < DIVERGENCE_M)):
        raise SolverError(
            f"the solution diverged at t = {t_s:.3f} s (a NaN or a displacement over "
            f"{DIVERGENCE_M} m); reduce solver.time_step_s or the contact stiffness, "
            "or check the pantograph data"
        )
    if progress is not None:
        progress(done)


def time_loop(
    c: StepConstants,
    s: StepState,
    rec: Recorder,
    t: NDArray[np.float64],
    progress: Callable[[float], None] | None,
    monitor: Callable[..., None] | None,
) -> None:
    """Steps ``1 … n_steps`` of ``t`` on the whole line from the state ``s`` (in place),
    recorded by ``rec``; ``monitor(i, u, v, z, zv, F, dofs, coef)`` after each step where
    given."""
    n_steps = t.size - 1
    report_every = max(1, n_steps // 100)
    fast = CompiledLoop.build(c, rec) if monitor is None else None
    i = 1
    while i <= n_steps:
        if fast is not None:  # compiled up to the next checkpoint or a step that needs Python
            end = min(n_steps, -(-i // report_every) * report_every)
            i, _ = fast.run(s, i, end + 1)
            if i > end:
                if end % report_every == 0:
                    _checkpoint(s, t[end], end / n_steps, progress)
                continue
        advance(c, s, i)
        rec.record(i, s.u_full, s.F, s.z, s.slack.size)
        if monitor is not None:
            monitor(i, s.u, s.v, s.z, s.zv, s.F, s.prev_dofs, c.w * s.prev_coef)
        if i % report_every == 0:
            _checkpoint(s, t[i], i / n_steps, progress)
        i += 1


def window_loop(
    run: WindowRun,
    s: StepState,
    u_rec: NDArray[np.float64],
    rec: Recorder,
    t: NDArray[np.float64],
    xs: NDArray[np.float64],
    progress: Callable[[float], None] | None,
) -> StepState:
    """The time loop on the moving window (:mod:`ocl_sim.solve.window`); ``u_rec`` the whole
    line's displacement the recorder reads (the window's part updated each step, the DOFs the
    window has left at rest)."""
    n_steps = t.size - 1
    report_every = max(1, n_steps // 100)
    lead, rear = xs.max(axis=1).tolist(), xs.min(axis=1).tolist()
    lo = run.window.lo
    rec.section.moving_part(lo, run.window.hi)
    fast = CompiledLoop.build(run.window.const, rec)
    read = rec.read_indices()
    rmap = record_map(read, lo, run.window.hi, run.window.reduction)
    lead_all = np.asarray(lead)
    i = 1
    while i <= n_steps:
        win = run.window
        if lead[i] > win.front_m:
            s = run.move(s, rear[i - 1], lead[i - 1])
            win = run.window
            u_rec[lo : win.lo] = 0.0
            lo = win.lo
            rec.section.moving_part(win.lo, win.hi)
            fast = CompiledLoop.build(win.const, rec)
            rmap = record_map(read, win.lo, win.hi, win.reduction)
        if fast is not None:  # compiled up to a checkpoint, a move or a step that needs Python
            end = min(n_steps, -(-i // report_every) * report_every)
            i, status = fast.run(s, i, end + 1, lead_all, win.front_m, u_rec, win.lo, rmap)
            if i > end:
                if end % report_every == 0:
                    _checkpoint(s, t[end], end / n_steps, progress)
                continue
            if status == 0:  # the window moves first
                continue
        advance(win.const, s, i)
        win.write(u_rec, s.u)
        rec.record(i, u_rec, s.F, s.z, s.slack.size)
        if i % report_every == 0:
            _checkpoint(s, t[i], i / n_steps, progress)
        i += 1
    run.finish()
    return s
