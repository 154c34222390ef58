"""Time integration of the pantographs passing the line (EN 50318:2018, 5.1, 8, 9; docs/dynamic.md).

Formulation
-----------
* Line: small displacements ``u`` about the static equilibrium without pantographs (constant
  tensions, A.2.1). Linear part ``M ü + C u̇ + K u`` with ``K`` the stiffness with every dropper
  taut (:attr:`Model.K`) and ``C = α M_w + β K_w + C_supports`` — Rayleigh damping of the *wires*
  (A.2.1, eq. A.1: "the mass and stiffness matrices of the overhead contact line (contact wire
  and messenger wire terms)"; stitch wires are wires too) plus the messenger-support dampers
  (Table A.1). The dropper springs, the clamp, dropper and steady-arm masses and the support
  springs are not in the Rayleigh term (``rayleigh_on="wires"``, the default);
  ``rayleigh_on="wires_and_droppers"`` adds ``β K_droppers`` and ``"line"`` uses the line's whole
  ``M`` and ``K``, for the sensitivity study of ``docs/dynamic.md``.
* Droppers are tension-only: dropper ``i`` of static tension ``R_i`` carries
  ``T_i = R_i + k_t·δ_i`` while that is positive, else ``ρ_i·T_i`` (``ρ = k_comp/k_t``, 0 in
  Annex A). Relative to the all-taut ``K`` a slack dropper adds the force ``B_i λ_i`` with
  ``λ_i = (1 − ρ_i) T_i`` — a rank-one correction. A dropper slack in the equilibrium
  (``dropper_lengths`` form finding) has ``R_i = −k_t·gap_i``: it stays slack until stretched
  by its gap, and a constant load cancels its correction at rest (``_slack_at_rest_load``).
* Pantographs: lumped chains (``ocl_sim.model.pantograph``) about their static working position
  at standstill, where the head carries the static force ``F0`` (uplift at working height:
  the roof spring is neutral there). They are kept out of the line's matrix: each chain is
  integrated with its own small effective matrix and coupled to the line only through the
  contact forces, which are unknowns of the same small system as the slack droppers. The line's
  matrix stays banded and is factorised once, whatever the number and position of pantographs.
  Bump stops and Coulomb friction inside a chain: :mod:`ocl_sim.solve.chain`.
* Contact: unilateral penalty spring per (pantograph, contact wire) pair, see
  :mod:`ocl_sim.solve.contact`; solved each step with the slack droppers,
  :mod:`ocl_sim.solve.active_set`.

Time stepping
-------------
HHT-α (``α ∈ [−1/3, 0]``; ``α = 0`` is Newmark's average acceleration, ``β = 1/4``, ``γ = 1/2``)
with a fixed step. The effective matrix ``A = M/(β Δt²) + (1+α) γ/(β Δt) C + (1+α) K`` of the
line is factorised once (banded Cholesky, :mod:`ocl_sim.solve.banded`). Each step:

1. predictor ``u_lin = A⁻¹ r`` with everything known (one back-substitution) and ``z_lin`` of
   the pantographs;
2. the contact forces ``F`` and the slack-dropper corrections ``λ`` at the *end* of the step
   solve a small dense system (Woodbury: ``u = u_lin + (1+α) A⁻¹ P [F; λ]``, ``P`` the contact
   vectors and dropper columns), for a trial active set (pairs in contact, slack droppers);
   the set is updated from the resulting state until it is consistent — no one-step lag and no
   large dense solve. The columns ``A⁻¹ e_k`` come from :class:`~ocl_sim.solve.banded.ColumnCache`;
3. Newmark update (for average acceleration the predictor vectors ``M``- and ``C``-parts recur
   directly, without velocity and acceleration vectors).

With ``solver.method: window`` the same steps run on a window of the line that follows the
train, with absorbing ends (:mod:`ocl_sim.solve.window`). One step is
:func:`ocl_sim.solve.stepper.advance`, on the constants and state of
:mod:`ocl_sim.solve.step_state`; the settings and inputs are in :mod:`ocl_sim.solve.settings`,
the line's and the pantographs' matrices in :mod:`ocl_sim.solve.line_system`, what is kept of
each step in :mod:`ocl_sim.solve.recording`.

Initial state: the static equilibrium of line and pantographs raised at standstill (the same
active-set solution with the static stiffness ``K`` and the head forces ``F0``, plus the extra
head force of ``t = 0`` where one is given), with zero velocities and accelerations; then the
train runs at constant speed, or along the distances ``travel_m(t)`` it is given (a start from
standstill, :mod:`ocl_sim.model.kinematics`), with an extra head force per step where given (the
aerodynamic force ``c·v(t)²`` during such a start; weighted like every force of HHT-α).
"""

from __future__ import annotations

import time as _time
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray
from threadpoolctl import threadpool_limits

from ocl_sim.errors import SolverError
from ocl_sim.model.model import Model
from ocl_sim.results.timeseries import TimeSeries
from ocl_sim.solve.banded import BandedCholesky, ColumnCache
from ocl_sim.solve.contact import contact_track
from ocl_sim.solve.line_system import (
    LineSystem,
    PantographStack,
    line_active_set,
    slack_at_rest_load,
)
from ocl_sim.solve.recording import Point, Recorder
from ocl_sim.solve.settings import DynamicSettings, HHTCoefficients, PantographInput
from ocl_sim.solve.start import checked_start
from ocl_sim.solve.step_state import StepConstants, StepState
from ocl_sim.solve.time_loop import DIVERGENCE_M, time_loop, window_loop
from ocl_sim.solve.window import WindowRun

__all__ = ["DIVERGENCE_M", "Simulation", "simulate", "step_times_s"]


@dataclass
class Simulation:
    """Result of :func:`simulate`: the time histories and what the run cost.

    Attributes
    ----------
    series
        Time histories (:class:`ocl_sim.results.timeseries.TimeSeries`).
    n_dof
        Unknowns of the line (free DOFs) plus pantograph DOFs.
    n_steps
        Time steps.
    wall_s, loop_s, factorise_s
        Wall time of the whole call, of the time loop and of the factorisation [s].
    columns_computed
        Columns of ``A⁻¹`` computed for the low-rank corrections.
    active_set_iterations
        Total active-set iterations (= ``n_steps`` when the set never changed within a step).
    slack_droppers
        Number of slack droppers at each step.
    line, factor
        The line system and its factorised effective matrix (``keep_system=True`` only; the
        last window's factor with ``solver.method`` window).
    windows
        Positions of the window the run took (``solver.method`` window; 1 for the direct
        method: the whole line).
    """

    series: TimeSeries
    n_dof: int
    n_steps: int
    wall_s: float
    loop_s: float
    factorise_s: float
    columns_computed: int
    active_set_iterations: int
    slack_droppers: NDArray[np.intp] | None = None
    line: LineSystem | None = None
    factor: BandedCholesky | None = None
    windows: int = 1


def step_times_s(duration_s: float, time_step_s: float) -> NDArray[np.float64]:
    """The instants of a run, ``0, Δt, …, n Δt`` with ``n = ⌈duration/Δt⌉`` [s]: the rows of
    :func:`simulate`'s ``extra_head_force_N`` and of its time histories."""
    n_steps = int(np.ceil(duration_s / time_step_s - 1e-9))
    return np.arange(n_steps + 1) * time_step_s


def _extra_head_force(extra, n_t: int, n_p: int) -> NDArray[np.float64] | None:
    """``extra_head_force_N`` checked against the run: ``(n_t, n_p)`` finite values, or None."""
    if extra is None:
        return None
    e = np.array(extra, dtype=float)
    if e.shape != (n_t, n_p) or not np.all(np.isfinite(e)):
        raise ValueError(
            f"extra_head_force_N must be {n_t} x {n_p} finite values (instants x pantographs), "
            f"got shape {e.shape}"
        )
    return e


def _factorise(A) -> BandedCholesky:
    try:
        return BandedCholesky(A)
    except np.linalg.LinAlgError as exc:
        raise SolverError(
            "the effective matrix is not positive definite; check the damping and the time step"
        ) from exc


def simulate(
    model: Model,
    dropper_tension_N: NDArray[np.float64],
    static_w_m: NDArray[np.float64],
    pantographs: Sequence[PantographInput],
    speed_m_s: float,
    duration_s: float,
    settings: DynamicSettings,
    *,
    support_points: Sequence[Point] = (),
    probes: Sequence[Point] = (),
    section_m: tuple[float, float] | None = None,
    record_droppers: bool = True,
    steady_arm_force_N: NDArray[np.float64] | None = None,
    progress: Callable[[float], None] | None = None,
    keep_system: bool = False,
    monitor: Callable[..., None] | None = None,
    travel_m: Callable[[NDArray[np.float64]], NDArray[np.float64]] | None = None,
    extra_head_force_N: NDArray[np.float64] | None = None,
    history_window_m: float | None = None,
    history_margin_steps: int = 0,
) -> Simulation:
    """Run the pantographs along the line, at constant speed or along given distances.

    Parameters
    ----------
    model
        Line model with the dropper masses of the equilibrium (``Equilibrium.model``).
    dropper_tension_N
        Static dropper tensions ``R`` [N]; ``−k_t·gap`` for a dropper slack at rest
        (:attr:`~ocl_sim.solve.equilibrium.Equilibrium.dropper_reference_tension_N`).
    static_w_m
        Global equilibrium vector (heights [m] / slopes) without pantographs.
    pantographs
        The train, leading first, with their start chainages.
    speed_m_s
        Train speed [m/s] (towards increasing chainage); 0 keeps them at standstill.
    duration_s
        Simulated time [s].
    settings
        Numerical settings.
    support_points, probes
        ``(name, wire index, x_m)`` of contact-wire points whose displacement is recorded.
    section_m
        The analysis section: the forces of its droppers (and steady arms, with
        ``steady_arm_force_N``) and the envelope of its contact-wire nodes are recorded
        (:class:`~ocl_sim.solve.recording.SectionRecord`); None: nothing of it.
    record_droppers
        Whether the section's dropper forces are recorded at every step (False: none).
    steady_arm_force_N
        Vertical force of every steady arm at rest [N] (``Equilibrium.steady_arm_force_N``),
        with ``support_points`` at the steady arms (``ocl_sim.run.geometry.support_points``).
    progress
        Called with the fraction done, about a hundred times.
    keep_system
        Keep the line system and factor in the result (benchmarks).
    monitor
        Called after every step as ``monitor(i, u, v, z, zv, F, force_dofs, force)`` with the
        line state (solver numbering), the pantograph state, the pair forces and the line's
        nonlinear force ``Σ force·e_force_dofs`` (contact and slack-dropper corrections); for
        tests of the discrete energy balance. The arrays are reused: copy what you keep.
    travel_m
        Distance the train has run at the times ``t`` [m] (towards increasing chainage), a
        function of the array of :func:`step_times_s` (e.g.
        :meth:`ocl_sim.model.kinematics.SpeedProfile.distance_m`); None: ``speed_m_s · t``.
    extra_head_force_N
        Force added to each pantograph's head at each instant [N], upwards, shape
        ``(n_steps + 1, n_pantographs)`` (rows at :func:`step_times_s`): the static start
        takes row 0 with ``static_force_N``, step ``i`` weighs the rows ``i`` and ``i − 1`` like
        every force of HHT-α; None: none (the constant-force path, unchanged).
    history_window_m, history_margin_steps
        The supports', steady arms' and droppers' histories are kept while a pantograph is
        within ``history_window_m`` of them, plus ``history_margin_steps`` on each side
        (:func:`~ocl_sim.solve.history.history_windows`, ``analysis.history_window_m``);
        None: the whole record.

    Returns
    -------
    Simulation

    Raises
    ------
    SolverError
        On a non-positive-definite matrix, divergence or a NaN, with what to change.
    ValueError
        If ``travel_m`` or ``extra_head_force_N`` do not match the run's instants.
    """
    t_wall = _time.perf_counter()
    dt = settings.time_step_s
    t = step_times_s(duration_s, dt)
    n_steps = t.size - 1
    coef = HHTCoefficients.hht(dt, settings.hht_alpha)
    line = LineSystem.build(model, settings)
    pant = PantographStack(pantographs)
    x0 = np.array([p.x0_m for p in pantographs], dtype=float)
    if travel_m is None:
        xs = x0[None, :] + speed_m_s * t[:, None]
    else:
        s_m = np.asarray(travel_m(t), dtype=float)
        if s_m.shape != t.shape or not np.all(np.isfinite(s_m)):
            raise ValueError(f"travel_m must give {t.size} finite distances, got {s_m.shape}")
        xs = x0[None, :] + s_m[:, None]
    extra = _extra_head_force(extra_head_force_N, t.size, int(pant.heads.size))
    F_head = pant.F0 if extra is None else pant.F0 + extra[0]
    track = contact_track(model, static_w_m, xs, line.index, line.ground)
    kc = settings.contact_stiffness_N_m
    R = np.asarray(dropper_tension_N, dtype=float)
    u, F, H0, active, slack, Fp_start = checked_start(line, R, track, pant, kc, F_head)

    history = (history_window_m, history_margin_steps)
    rec = Recorder(
        line, track, pant.n, n_steps, support_points, probes, section_m, record_droppers, history
    )
    rec.record(0, u, F, np.zeros(pant.n), slack.size)
    # One BLAS thread for the loop: its vectors (tens of thousands of entries) and banded
    # back-substitutions are too small to share between threads, and on a machine with other
    # work the threads' waiting made each step 6x slower (docs/benchmarks.md, issue 19).
    if settings.method == "window":
        if monitor is not None:
            raise ValueError("a monitor needs solver.method 'direct' (the whole line's state)")
        run = WindowRun(
            coef, line, pant, track, R, kc, H0, False, extra, settings.window, rec.read_indices()
        )
        state = run.start(u, F, active, slack, Fp_start, xs[0].min(), xs[0].max())
        t_loop = _time.perf_counter()
        with threadpool_limits(limits=1, user_api="blas"):
            window_loop(run, state, u.copy(), rec, t, xs, progress)
        loop_s = _time.perf_counter() - t_loop
        factorise_s, columns, iterations = run.factorise_s, run.columns_computed, run.iterations
        factor, windows = run.window.const.factor, run.moves + 1
    else:
        t_fac = _time.perf_counter()
        factor = _factorise(coef.effective(line.M, line.C, line.K))
        factorise_s = _time.perf_counter() - t_fac
        aset = line_active_set(ColumnCache(factor, capacity=4096), line, R, kc, coef.w)
        f_rest = slack_at_rest_load(line, R)
        u_rest = None if f_rest is None else factor.solve(f_rest[: line.n])
        const = StepConstants.build(
            coef,
            line,
            pant,
            track,
            factor,
            aset,
            u_rest,
            H0,
            with_velocity=monitor is not None,
            head_extra=extra,
        )
        state = StepState.start(const, u, F, active, slack, Fp_start)
        t_loop = _time.perf_counter()
        with threadpool_limits(limits=1, user_api="blas"):
            time_loop(const, state, rec, t, progress, monitor)
        loop_s = _time.perf_counter() - t_loop
        columns, iterations, windows = aset.cache.computed, aset.iterations, 1
    return Simulation(
        series=rec.series(model, pantographs, pant, H0, t, xs, R, steady_arm_force_N),
        n_dof=line.n + pant.n,
        n_steps=n_steps,
        wall_s=_time.perf_counter() - t_wall,
        loop_s=loop_s,
        factorise_s=factorise_s,
        columns_computed=columns,
        active_set_iterations=iterations,
        slack_droppers=rec.n_slack,
        line=line if keep_system else None,
        factor=factor if keep_system else None,
        windows=windows,
    )
