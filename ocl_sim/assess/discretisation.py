"""Time step against mesh and frequency range: the numerical advisories of a run (5.1, 8, 9.2).

Two rules from the numerical analysis of the scheme (:func:`discretisation_advisories`), none
from a measured result; a run that breaks one still runs. :func:`ocl_sim.run.plan.plan_run`
adds their lines to ``RunPlan.advisories`` with the plan's speed, the settings' time step and
integrator and the mesh's longest contact-wire element — plain numbers, so this module needs
nothing of the run.

The input errors beside these (a time step that cannot carry 0–20 Hz, the filter or the speed;
a step longer than a dropper bay) are :func:`ocl_sim.assess.plausibility.time_step_problems`.
"""

from __future__ import annotations

import numpy as np

from ocl_sim.solve.settings import WindowSettings

__all__ = [
    "ADVISORY_FREQUENCY_HZ",
    "ADVISORY_PERIOD_ERROR",
    "ADVISORY_TRAVEL_PER_STEP_ELEMENTS",
    "discretisation_advisories",
    "period_error_coefficient",
    "window_advisories",
]

#: Travel of the contact point per time step above which a run gets an advisory [element
#: lengths] (5.1, 9.2): the force moving over the mesh excites the line at the element-passing
#: frequency ``v/l_e``, a mesh artefact; travel ``v·Δt`` up to ``l_e/2`` keeps that frequency
#: at or below the Nyquist frequency ``1/(2Δt)`` of the step (every element carries the load
#: at two steps or more), beyond it the excitation aliases to ``|v/l_e − k/Δt|``, which can
#: fall into 0–20 Hz, and beyond ``l_e`` whole elements are skipped
#: (:func:`discretisation_advisories`).
ADVISORY_TRAVEL_PER_STEP_ELEMENTS = 0.5
#: Highest frequency of interest [Hz] (9.2, 11.3: results in 0–20 Hz).
ADVISORY_FREQUENCY_HZ = 20.0
#: Relative period error of the time integration at :data:`ADVISORY_FREQUENCY_HZ` above which a
#: run gets an advisory [-]: Newmark average acceleration, ``ΔT/T ≈ (ωΔt)²/12``, needs
#: ``2π/√(12·0.01)`` = 18.1 steps per 20 Hz period (Δt ≤ 2.76 ms); HHT-α with α = −1/3
#: ``ΔT/T ≈ (ωΔt)²/8``, 22.2 steps (Δt ≤ 2.25 ms); see :func:`period_error_coefficient`.
ADVISORY_PERIOD_ERROR = 0.01


def period_error_coefficient(hht_alpha: float = 0.0) -> float:
    """Leading coefficient ``c`` of the relative period error ``ΔT/T ≈ c·(ωΔt)²`` of the solver.

    The solver integrates with HHT-α (:mod:`ocl_sim.solve.dynamic`; ``β = (1 − α)²/4``,
    ``γ = 1/2 − α``); ``α = 0`` is Newmark's average acceleration (``solver.integrator:
    newmark``). For the undamped oscillator its recurrence turns by ``Ω̄`` per step instead of
    ``Ω = ωΔt``, and ``ΔT/T = Ω/Ω̄ − 1``:

    * ``α = 0``: ``cos Ω̄ = 1 − Ω²/(2(1 + Ω²/4))``, so ``ΔT/T = Ω²/12 + O(Ω⁴)`` (the
      trapezoidal rule's period elongation; Hughes, *The Finite Element Method*, 9.3);
    * ``α ∈ [−1/3, 0]``: the leading term of the period error from the phase of the
      amplification matrix's complex eigenvalues, ``c = 1/12 − α/4 − 3α²/8`` (1/8 at
      ``α = −1/3``). This quadratic was read off the eigenvalues computed at small ``Ω``, not
      taken from a reference: ``tests/unit/assess/test_discretisation_advisory.py`` checks it
      against them to 0.1 % at six values of ``α`` (at ``α = 0`` it is the exact 1/12).

    Parameters
    ----------
    hht_alpha
        HHT-α parameter in ``[−1/3, 0]`` (0: Newmark average acceleration).

    Returns
    -------
    float
        ``c`` [-].
    """
    a = float(hht_alpha)
    return 1.0 / 12.0 - a / 4.0 - 3.0 * a * a / 8.0


def discretisation_advisories(
    speed_m_s: float, time_step_s: float, element_length_m: float, hht_alpha: float = 0.0
) -> tuple[str, ...]:
    """Advisories for a time step too coarse for the mesh or for 0–20 Hz (5.1, 8, 9.2, 11.3).

    Two rules from the numerical analysis of the scheme, none from a measured result; a run
    that breaks one still runs (the results may be unconverged, not wrong in kind):

    a. **Travel per step.** The contact force enters the wire as the consistent load of the
       element that holds the contact point (:mod:`ocl_sim.solve.contact`) and moves on at
       every step by ``v·Δt``. Crossing the mesh excites the line at the element-passing
       frequency ``f_e = v/l_e``, a mesh artefact far above 20 Hz at the defaults (153 Hz at
       275 km/h, 0.5 m). The time step samples it at ``1/Δt``: it stays resolved while
       ``f_e ≤ 1/(2Δt)``, i.e. ``v·Δt ≤ l_e/2`` (:data:`ADVISORY_TRAVEL_PER_STEP_ELEMENTS`;
       every element then carries the load at two steps or more); beyond, it aliases to
       ``|f_e − k/Δt|``, which can fall into 0–20 Hz, and above ``v·Δt = l_e`` the load skips
       whole elements. ``l_e`` is the longest contact-wire element (the mesh's resolution;
       the short elements the mesh adds beside droppers and supports resolve the bending
       boundary layer of a point load, not the waves).
    b. **Steps per period at 20 Hz.** The highest frequency of interest is
       :data:`ADVISORY_FREQUENCY_HZ` (9.2, 11.3). The scheme's relative period error there,
       ``c(α)·(2π f Δt)²`` (:func:`period_error_coefficient`), must not exceed
       :data:`ADVISORY_PERIOD_ERROR` (1 %): at least ``2π √(c/0.01)`` steps per period, 18.1
       for Newmark average acceleration (Δt ≤ 2.76 ms), 22.2 for HHT α = −1/3 (2.25 ms).

    The defaults (0.5 m, 1 ms) at 320 km/h travel 0.18 element per step with a period error
    of 0.13 % at 20 Hz: no advisory.

    Parameters
    ----------
    speed_m_s
        Train speed [m/s].
    time_step_s
        Time step [s].
    element_length_m
        Longest contact-wire element [m].
    hht_alpha
        HHT-α parameter (0: Newmark average acceleration).

    Returns
    -------
    tuple of str
        One line per rule broken (none when both hold); each says what to change.
    """
    v, dt, le = float(speed_m_s), float(time_step_s), float(element_length_m)
    out = []
    travel = v * dt
    if travel > ADVISORY_TRAVEL_PER_STEP_ELEMENTS * le:
        dt_max = ADVISORY_TRAVEL_PER_STEP_ELEMENTS * le / v
        out.append(
            f"coarse time step for the mesh: the contact point travels {travel:.3g} m per time "
            f"step, {travel / le:.2f} of the longest contact-wire element ({le:.3g} m); advised "
            f"at most {ADVISORY_TRAVEL_PER_STEP_ELEMENTS:g}, so that the element-passing "
            f"frequency v/l_e ({v / le:.0f} Hz) stays below the step's Nyquist frequency "
            f"1/(2 dt) ({0.5 / dt:.0f} Hz) and does not alias into 0-20 Hz (clauses 5.1, 9.2). "
            f"Use solver.time_step_s <= {dt_max:.3g} s and check with ocl run "
            f"--check-convergence"
        )
    f = ADVISORY_FREQUENCY_HZ
    c = period_error_coefficient(hht_alpha)
    error = c * (2.0 * np.pi * f * dt) ** 2
    if error > ADVISORY_PERIOD_ERROR:
        steps_min = 2.0 * np.pi * np.sqrt(c / ADVISORY_PERIOD_ERROR)
        scheme = "Newmark average acceleration" if hht_alpha == 0.0 else f"HHT-a={hht_alpha:g}"
        out.append(
            f"coarse time step for {f:g} Hz: {1.0 / (f * dt):.1f} steps per period at {f:g} Hz "
            f"(the top of the 0-{f:g} Hz range, clauses 9.2, 11.3), where the period error of "
            f"{scheme} is {100 * error:.1f} %; advised at most "
            f"{100 * ADVISORY_PERIOD_ERROR:g} %, i.e. {steps_min:.1f} steps or more. Use "
            f"solver.time_step_s <= {1.0 / (f * steps_min):.3g} s and check with ocl run "
            f"--check-convergence"
        )
    return tuple(out)


#: The coarsest condensation of the absorbing zones whose accuracy was measured on the seven
#: cases of the suite (``solver.window.condense_every``, docs/dynamic.md "The window method").
CONDENSE_MEASURED = 8


def window_advisories(method: str, window: WindowSettings) -> tuple[str, ...]:
    """An advisory for a window smaller than the one whose accuracy was measured.

    ``solver.method: window`` with the defaults of :class:`~ocl_sim.solve.settings.
    WindowSettings` reproduces the direct method's clause-9 values on all seven dynamic cases
    of the validation suite within the tolerances of issue 19 (docs/dynamic.md "The window
    method"); a shorter margin ahead or behind, a shorter absorbing zone, or a weaker one
    (``sponge_damping_per_s · sponge_m``) was measured to depart more, and so does a zone
    condensed coarser than :data:`CONDENSE_MEASURED` or from nearer its inner edge than
    ``condense_from``'s default. The run still runs.
    """
    if method != "window":
        return ()
    d = WindowSettings()
    short = [
        f"{name} {getattr(window, name):g} < {getattr(d, name):g}"
        for name in ("ahead_m", "behind_m", "sponge_m")
        if getattr(window, name) < getattr(d, name)
    ]
    strength, strength_d = (w.sponge_damping_per_s * w.sponge_m for w in (window, d))
    if strength < strength_d:
        short.append(f"sponge_damping_per_s x sponge_m {strength:g} < {strength_d:g} m/s")
    if window.condense_every > max(d.condense_every, CONDENSE_MEASURED):
        short.append(f"condense_every {window.condense_every} > {CONDENSE_MEASURED}")
    if window.condense_every > 1 and window.condense_from < d.condense_from:
        short.append(f"condense_from {window.condense_from:g} < {d.condense_from:g}")
    if not short:
        return ()
    return (
        "solver.window smaller than the window whose accuracy was measured ("
        + ", ".join(short)
        + "; with the defaults every value of the validation suite is within issue 19's "
        "tolerances of the direct method, docs/dynamic.md): compare one case with "
        "solver.method direct",
    )
