"""One run: compile → static equilibrium → dynamic passage → clause-9 post-processing → assess →
write ``DIR/<name>/`` (design notes §1).

Every stage is a plain function; :func:`run_scenario` only calls them in order. What each stage
decides and why is documented in ``docs/dynamic.md`` (start positions, run-in, mean force) and
``docs/results.md`` (what is written).
"""

from __future__ import annotations

import sys
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import numpy as np

from ocl_sim import __version__
from ocl_sim.assess.plausibility import plan_advisories, result_sanity_reasons
from ocl_sim.errors import ModelError, SolverError
from ocl_sim.model.compile import compile_model
from ocl_sim.model.model import Model
from ocl_sim.model.options import apply_dynamic_options
from ocl_sim.model.pantograph import pantograph_chain, pantograph_matrices, uplift_force_for_mean
from ocl_sim.post.bands import band_std
from ocl_sim.post.filters import butterworth_lowpass, filter_info
from ocl_sim.post.statistics import contact_force_statistics
from ocl_sim.post.uplift import (
    contact_point_ranges_m,
    longest_plain_span,
    max_uplift_at_supports,
    passage_times_s,
)
from ocl_sim.results.atomic import atomic_folder
from ocl_sim.results.files import TimeSeries, write_manifest, write_summary, write_timeseries
from ocl_sim.solve.banded import ColumnCacheFullError
from ocl_sim.solve.dynamic import DynamicSettings, PantographInput, Simulation, simulate
from ocl_sim.solve.equilibrium import Equilibrium, solve_equilibrium
from ocl_sim.spec.files import LoadedScenario, input_sha256, resolved_yaml
from ocl_sim.spec.scenario import Scenario

__all__ = [
    "MEAN_FORCE_TOLERANCE_N",
    "ADVISORY_FREQUENCY_HZ",
    "ADVISORY_PERIOD_ERROR",
    "ADVISORY_RUN_IN_SPANS",
    "ADVISORY_TRAVEL_PER_STEP_ELEMENTS",
    "PRECISION_RULE",
    "UNTRUSTWORTHY",
    "MIN_RUN_IN_SPANS",
    "Prepared",
    "RunPlan",
    "RunResult",
    "analysis_section_m",
    "assess",
    "build_summary",
    "check_counts",
    "compare_reference",
    "discretisation_advisories",
    "dynamic_settings",
    "pantograph_inputs",
    "period_error_coefficient",
    "plan_run",
    "postprocess",
    "prepare",
    "report_text",
    "run_scenario",
    "shown_decimals",
    "simulate_scenario",
    "support_points",
    "target_mean_forces_N",
    "verdict",
    "with_strict",
]

#: Shortest run-in of every pantograph before the analysis section [spans] (see docs/dynamic.md).
MIN_RUN_IN_SPANS = 3.0
#: Run-in below which a run gets an advisory (clause 8) [spans of the longest span]: on the Annex A
#: stitched line a run-in of 4.5 / 6.5 spans raised the leading pantograph's σ by 4 / 3 %,
#: 11.5 spans left it within 1 % of a line twice as long (docs/validation.md, section 2.3).
ADVISORY_RUN_IN_SPANS = 10.0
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
#: Clearance of the leading pantograph from the last anchor when the run ends [spans].
END_CLEARANCE_SPANS = 1.0
#: Simulated time after the last pantograph leaves the analysis section [s] (end transients
#: of the zero-phase filter: a few n/(2π f_c) = 0.05 s for n = 6, f_c = 20 Hz).
TAIL_S = 0.25
#: Mean contact force accepted without re-running with a corrected uplift [N].
MEAN_FORCE_TOLERANCE_N = 0.2
#: Runs at most (the first plus corrections of the uplift).
MAX_MEAN_FORCE_PASSES = 3
#: The standard bands of 9.2 written into summary.json.
STANDARD_BANDS_HZ = {"std_0_5_N": (0.0, 5.0), "std_5_20_N": (5.0, 20.0), "std_0_20_N": (0.0, 20.0)}


# -- geometry of the run ----------------------------------------------------------------------
def _spans(model: Model) -> list[tuple[float, float, int]]:
    out = []
    for itl, tl in enumerate(model.tension_lengths):
        for a, L in zip(tl.span_start_m, tl.span_length_m, strict=True):
            out.append((float(a), float(a + L), itl))
    return sorted(out)


def analysis_section_m(model: Model, scenario: Scenario) -> tuple[float, float]:
    """Chainage of the analysis section (clauses 8, 10.2, 11.3).

    ``middle_spans``: the middle ``n`` spans of the line (distinct support chainages of all
    tension lengths), boundary supports included; ``supports``: from one named support to
    another; ``chainage``: as given.

    Returns
    -------
    start_m, end_m
    """
    sec = scenario.analysis.section
    if sec.kind == "chainage":
        return float(sec.start_m), float(sec.end_m)
    if sec.kind == "supports":

        def where(ref) -> float:
            try:
                itl = model.tension_length_index(ref.tension_length)
            except KeyError:
                raise ModelError(
                    f"analysis.section: no tension length {ref.tension_length!r}"
                ) from None
            sup = model.tension_lengths[itl].supports
            if not 1 <= ref.support <= sup.size:
                raise ModelError(
                    f"analysis.section: tension length {ref.tension_length!r} has {sup.size} "
                    f"supports, not {ref.support}"
                )
            return float(model.supports.x_m[sup[ref.support - 1]])

        a, b = where(sec.start), where(sec.end)
        if b <= a:
            raise ModelError("analysis.section: the end support lies before the start support")
        return a, b
    xs = np.unique(np.round(model.supports.x_m, 6))
    n_spans = xs.size - 1
    if sec.n_spans > n_spans:
        raise ModelError(
            f"analysis.section: {sec.n_spans} middle spans asked, the line has {n_spans}"
        )
    first = (n_spans - sec.n_spans) // 2
    return float(xs[first]), float(xs[first + sec.n_spans])


def support_labels(scenario: Scenario) -> dict[str, str]:
    """Source labels of the supports (``SupportSpec.label``, e.g. ``"M13"``) by support name.

    Names as :func:`support_points` (``"<tension length>/<support number>"``, without the
    ``"/cw2"`` suffix); supports without a label are not in the mapping.
    """
    from ocl_sim.model.compile import catenary_layouts

    return {
        f"{tl.name}/{i + 1}": s.label
        for tl in catenary_layouts(scenario.catenary)
        for i, s in enumerate(tl.supports)
        if s.label
    }


def _label_of(name: str, labels: dict[str, str]) -> str | None:
    base = name.rsplit("/cw", 1)[0] if "/cw" in name else name
    return labels.get(base)


def support_points(model: Model) -> list[tuple[str, int, float]]:
    """Every steady arm (intermediate support × contact wire): ``(name, wire, x_m)``.

    Names are ``"<tension length>/<support number>"`` (1-based, as Tables B.8–B.10), with
    ``"/cw2"`` for the second of twin contact wires.
    """
    sa, sup = model.steady_arms, model.supports
    out = []
    for k in range(sa.support.size):
        s = int(sa.support[k])
        tl = model.tension_lengths[int(sup.tension_length[s])].name
        wire = model.wires[int(sa.wire[k])]
        suffix = "" if not wire.contact_index else f"/cw{wire.contact_index + 1}"
        out.append((f"{tl}/{int(sup.index[s]) + 1}{suffix}", int(sa.wire[k]), float(sa.x_m[k])))
    return out


@dataclass(frozen=True)
class RunPlan:
    """Where the pantographs start and how long the run lasts (see docs/dynamic.md).

    Attributes
    ----------
    speed_m_s
        Train speed [m/s].
    distances_m
        Distance of each pantograph behind the leading one [m].
    leading_x0_m
        Chainage of the leading pantograph at ``t = 0`` [m].
    duration_s
        Simulated time [s].
    section_m
        Analysis section [m].
    run_in_m
        Distance each pantograph runs before the analysis section [m].
    end_clearance_m
        Distance of the leading pantograph from the end of the line when the run stops [m].
    advisories
        Notes on the plan that are not errors (a short run-in, clause 8; a time step too
        coarse for the mesh or for 0–20 Hz, :func:`discretisation_advisories`).
    """

    speed_m_s: float
    distances_m: tuple[float, ...]
    leading_x0_m: float
    duration_s: float
    section_m: tuple[float, float]
    run_in_m: tuple[float, ...]
    end_clearance_m: float
    advisories: tuple[str, ...] = ()

    @property
    def x0_m(self) -> tuple[float, ...]:
        """Start chainage of each pantograph [m]."""
        return tuple(self.leading_x0_m - d for d in self.distances_m)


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
      taken from a reference: ``tests/unit/solve/test_discretisation_advisory.py`` checks it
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


def _longest_contact_element_m(model: Model) -> float:
    return max(float(np.max(w.element_length_m)) for w in model.wires if w.role == "contact")


def plan_run(model: Model, scenario: Scenario, settings: DynamicSettings | None = None) -> RunPlan:
    """Start positions and duration so that the analysis section sees no start-up transient.

    Default (``operation.start_chainage_m`` not given): the rearmost pantograph starts at the
    middle of the first span, the others ahead of it by the train's spacing. Every pantograph
    must then run at least :data:`MIN_RUN_IN_SPANS` longest spans before the section; the run
    ends :data:`TAIL_S` after the rearmost pantograph left the section, and by then the leading
    one must still be :data:`END_CLEARANCE_SPANS` spans from the end of the line.

    Advisories (not errors): a run-in shorter than :data:`ADVISORY_RUN_IN_SPANS`, a time
    step too coarse for the mesh or for 0–20 Hz (:func:`discretisation_advisories`, with the
    time step and integrator of ``settings``, default the scenario's), and the physical
    plausibility advisories of :func:`ocl_sim.assess.plausibility.plan_advisories`
    (v/c above 0.7, an
    estimated uplift above the system height, droppers far softer than the wires).

    Raises
    ------
    ModelError
        If the line is too short for that (with what to change).
    """
    op = scenario.operation
    v = op.speed_kmh / 3.6
    dist = tuple(float(p.distance_m) for p in op.train)
    d_max = max(dist)
    start, end = analysis_section_m(model, scenario)
    spans = _spans(model)
    span_max = max(b - a for a, b, _ in spans)
    cws = [w for w in model.wires if w.role == "contact"]
    x_min = min(float(w.x_m[0]) for w in cws)
    x_max = max(float(w.x_m[-1]) for w in cws)
    if op.start_chainage_m is not None:
        lead0 = float(op.start_chainage_m)
    else:
        first = min((s for s in spans if s[0] <= x_min + 1e-6), key=lambda s: s[0])
        lead0 = 0.5 * (first[0] + first[1]) + d_max
    run_in = tuple(start - (lead0 - d) for d in dist)
    if lead0 - d_max < x_min:
        raise ModelError(
            f"operation: the rearmost pantograph would start at {lead0 - d_max:.1f} m, before "
            f"the line begins ({x_min:.1f} m); move operation.start_chainage_m"
        )
    if op.start_chainage_m is None and min(run_in) < MIN_RUN_IN_SPANS * span_max:
        raise ModelError(
            f"the line is too short: the leading pantograph runs only {min(run_in):.0f} m "
            f"before the analysis section, {MIN_RUN_IN_SPANS:g} spans "
            f"({MIN_RUN_IN_SPANS * span_max:.0f} m) are needed; add spans before the section"
        )
    if min(run_in) <= 0.0:
        raise ModelError("operation.start_chainage_m puts a pantograph inside the analysis section")
    duration = (end - (lead0 - d_max)) / v + TAIL_S
    lead_end = lead0 + v * duration
    clearance = x_max - lead_end
    if clearance < END_CLEARANCE_SPANS * span_max:
        raise ModelError(
            f"the line is too short: when the last pantograph leaves the analysis section the "
            f"leading one is {clearance:.0f} m from the end of the line, at least "
            f"{END_CLEARANCE_SPANS * span_max:.0f} m are needed; add spans after the section"
        )
    advisories = []
    if min(run_in) < ADVISORY_RUN_IN_SPANS * span_max:
        advisories.append(
            f"short run-in: the leading pantograph runs {min(run_in):.0f} m "
            f"({min(run_in) / span_max:.1f} spans of {span_max:g} m) before the analysis "
            f"section; clause 8 asks for a section free of start-up transients (measured on "
            f"the Annex A stitched line: +4 % sigma at 4.5 spans, within 1 % from 11.5; "
            f"docs/validation.md 2.3). Check with a longer run-in (more spans before the "
            f"section or an earlier operation.start_chainage_m)"
        )
    s = dynamic_settings(scenario) if settings is None else settings
    advisories += discretisation_advisories(
        v, s.time_step_s, _longest_contact_element_m(model), s.hht_alpha
    )
    advisories += plan_advisories(model, scenario)
    return RunPlan(
        speed_m_s=v,
        distances_m=dist,
        leading_x0_m=lead0,
        duration_s=duration,
        section_m=(start, end),
        run_in_m=run_in,
        end_clearance_m=clearance,
        advisories=tuple(advisories),
    )


def target_mean_forces_N(scenario: Scenario) -> list[float]:
    """Mean contact force of each pantograph (Table 3; or static + aerodynamic law) [N]."""
    v = scenario.operation.speed_kmh
    out = []
    for p in scenario.operation.train:
        f = p.force
        if f.kind == "mean":
            out.append(float(f.mean_contact_force_N))
        else:
            out.append(float(f.static_force_N + f.coefficient_N_h2_km2 * v**2))
    return out


def pantograph_inputs(
    scenario: Scenario, plan: RunPlan, forces_N: list[float] | None = None
) -> list[PantographInput]:
    """The train as the solver sees it: chain matrices, static head force, start chainage.

    The uplift is :func:`~ocl_sim.model.pantograph.uplift_force_for_mean` of the target force
    (roof spring neutral at the working position, weights part of the static force); at
    standstill the head carries exactly that force. Bump stops and friction elements of the
    chain go with it (:mod:`ocl_sim.solve.chain`).
    """
    forces = target_mean_forces_N(scenario) if forces_N is None else forces_N
    out = []
    for tp, f, x0 in zip(scenario.operation.train, forces, plan.x0_m, strict=True):
        spec = scenario.pantographs[tp.pantograph]
        chain = pantograph_chain(spec)
        M, C, K = pantograph_matrices(spec)
        out.append(
            PantographInput(
                tp.pantograph,
                M,
                C,
                K,
                uplift_force_for_mean(spec, f),
                x0,
                bump_stops=chain.bump_stops,
                friction_N=chain.friction_N if chain.has_friction else None,
            )
        )
    return out


def dynamic_settings(scenario: Scenario, **overrides: Any) -> DynamicSettings:
    """Solver settings of the scenario (``overrides`` for sensitivity studies)."""
    s = scenario.solver
    kw = dict(
        time_step_s=s.time_step_s,
        contact_stiffness_N_m=s.contact_stiffness_N_m,
        rayleigh_alpha_per_s=s.damping.alpha_per_s,
        rayleigh_beta_s=s.damping.beta_s,
        hht_alpha=s.hht_alpha if s.integrator == "hht" else 0.0,
        rayleigh_on=s.rayleigh_on,
    )
    kw.update(overrides)
    return DynamicSettings(**kw)


def _probes(model: Model, scenario: Scenario) -> list[tuple[str, int, float]]:
    out = []
    for pr in scenario.analysis.probes:
        cands = [
            i
            for i, w in enumerate(model.wires)
            if w.role == "contact"
            and w.contact_index in (0, None)
            and (pr.tension_length is None or w.tension_length == pr.tension_length)
            and w.x_m[0] <= pr.x_m <= w.x_m[-1]
        ]
        if not cands:
            raise ModelError(f"analysis.probes: {pr.name!r} at {pr.x_m} m is on no contact wire")
        out.append((pr.name, cands[0], float(pr.x_m)))
    return out


# -- compile → equilibrium → dynamics ---------------------------------------------------------
@dataclass
class Prepared:
    """A compiled scenario ready to run."""

    scenario: Scenario
    equilibrium: Equilibrium
    plan: RunPlan
    settings: DynamicSettings
    supports: list[tuple[str, int, float]]
    probes: list[tuple[str, int, float]]


def prepare(scenario: Scenario, **setting_overrides: Any) -> Prepared:
    """Compile the model, solve the static equilibrium and plan the run."""
    model = compile_model(scenario)
    try:
        eq = solve_equilibrium(model)
    except (RuntimeError, ValueError) as exc:
        raise ModelError(f"static equilibrium: {exc}") from exc
    eq = replace(eq, model=apply_dynamic_options(eq.model, scenario))
    settings = dynamic_settings(scenario, **setting_overrides)
    plan = plan_run(eq.model, scenario, settings)
    return Prepared(
        scenario=scenario,
        equilibrium=eq,
        plan=plan,
        settings=settings,
        supports=support_points(eq.model),
        probes=_probes(eq.model, scenario),
    )


def simulate_scenario(
    prep: Prepared,
    forces_N: list[float] | None = None,
    progress: Callable[[float], None] | None = None,
    keep_system: bool = False,
) -> Simulation:
    """One passage of the train with the given head forces (default: the targets).

    Raises
    ------
    SolverError
        Also for a numerical failure inside the solver (a singular small system, an
        overflow), with what to change.
    """
    eq = prep.equilibrium
    try:
        return _simulate(prep, eq, forces_N, progress, keep_system)
    except ColumnCacheFullError as exc:
        raise SolverError(
            f"{exc}: the contact force lifts the contact wire off so many droppers at once that "
            "the solver cannot hold them; check operation.train[].force (Table 3: 143-169 N) "
            "and the dropper and wire data"
        ) from exc
    except (np.linalg.LinAlgError, FloatingPointError, OverflowError) as exc:
        raise SolverError(
            f"numerical failure in the dynamic solver ({exc}); reduce solver.time_step_s or "
            "solver.contact_stiffness_N_m, or check the pantograph and line data"
        ) from exc


def _simulate(prep, eq, forces_N, progress, keep_system) -> Simulation:
    return simulate(
        eq.model,
        eq.dropper_reference_tension_N,
        eq.w_m,
        pantograph_inputs(prep.scenario, prep.plan, forces_N),
        prep.plan.speed_m_s,
        prep.plan.duration_s,
        prep.settings,
        support_points=prep.supports,
        probes=prep.probes,
        progress=progress,
        keep_system=keep_system,
    )


# -- post-processing --------------------------------------------------------------------------
def _section_mask(x: np.ndarray, section: tuple[float, float]) -> np.ndarray:
    return (x >= section[0] - 1e-9) & (x <= section[1] + 1e-9)


def _span_table(model: Model, section: tuple[float, float]):
    spans = [s for s in _spans(model) if s[0] >= section[0] - 1e-6 and s[1] <= section[1] + 1e-6]
    a = np.array([s[0] for s in spans])
    b = np.array([s[1] for s in spans])
    overlap = np.zeros(a.size, dtype=bool)
    allspans = _spans(model)
    for i, (sa, sb, itl) in enumerate(spans):
        overlap[i] = any(t != itl and min(sb, ob) - max(sa, oa) > 1e-6 for oa, ob, t in allspans)
    return a, b, overlap


def postprocess(
    series: TimeSeries, scenario: Scenario, model: Model, plan: RunPlan
) -> list[dict[str, Any]]:
    """Clause-9 results of each pantograph over the analysis section (9.2–9.4, 10.2, 11.4).

    * Time-domain values (mean, σ, max, min, statistics) from the contact force low-pass
      filtered by ``analysis.filter`` over the whole record, then cut to the section.
    * Band σ (0–5, 5–20, 0–20 Hz) by FFT of the unfiltered force over the section (11.4).
    * Contact loss from the 0–20 Hz force (9.1, the checked value); the share of the raw force
      beside it, informative (it depends on the contact stiffness, docs/validation.md 2.2a).
    * Contact-point height and support displacements filtered like the force (9.1); range of
      the contact point over the longest span of the section, overlaps excluded (10.2);
      maximum uplift at each support of the section attributed to each pantograph
      (:func:`ocl_sim.post.uplift.max_uplift_at_supports`). Where several spans share the
      maximum length (a uniform line) the largest of their ranges is taken, so that the result
      does not depend on which of identical spans comes first.
    """
    flt = scenario.analysis.filter
    dt = series.dt_s

    def lowpass(x: np.ndarray) -> np.ndarray:
        return butterworth_lowpass(x, dt, flt.order, flt.cutoff_Hz, zero_phase=flt.zero_phase)

    section = plan.section_m
    a, b, overlap = _span_table(model, section)
    span_i = longest_plain_span(a, b, overlap) if a.size else None
    sup_in = _section_mask(series.support_x_m, section)
    names = [n for n, keep in zip(series.support_names, sup_in, strict=True) if keep]
    sup_x = series.support_x_m[sup_in]
    sup_w = lowpass(series.support_displacement_m[sup_in]) if sup_in.any() else None
    uplift = None
    if sup_w is not None:
        passage = passage_times_s(
            sup_x, plan.distances_m, plan.speed_m_s, leading_x0_m=plan.leading_x0_m
        )
        uplift = max_uplift_at_supports(series.time_s, sup_w, passage)
    labels = support_labels(scenario)
    bands = scenario.analysis.bands
    out = []
    for p in range(series.n_pantographs):
        F = series.contact_force_N[p]
        sel = _section_mask(series.contact_x_m[p], section)
        if sel.sum() < 16:
            raise SolverError(f"pantograph {p + 1} has almost no samples in the analysis section")
        Ff = lowpass(F)
        st = contact_force_statistics(Ff[sel], dt, raw_force_N=F[sel])
        std = band_std(F[sel], dt, list(STANDARD_BANDS_HZ.values()))
        extra = band_std(F[sel], dt, [(bd.low_Hz, bd.high_Hz) for bd in bands])
        h = lowpass(series.contact_point_height_m[p])
        cp_range, per_span = np.nan, np.zeros(0)
        if span_i is not None:
            per_span = contact_point_ranges_m(series.contact_x_m[p][sel], h[sel], a, b)
            longest = (~overlap) & (b - a >= (b[span_i] - a[span_i]) * (1.0 - 1e-9))
            cp_range = float(np.nanmax(per_span[longest]))
        ups = []
        if uplift is not None:
            ups = [
                {"support": n, "x_m": float(x), "uplift_mm": 1e3 * float(u)}
                | ({"label": lab} if (lab := _label_of(n, labels)) else {})
                for n, x, u in zip(names, sup_x, uplift.max_uplift_m[p], strict=True)
            ]
        finite = [u["uplift_mm"] for u in ups if np.isfinite(u["uplift_mm"])]
        out.append(
            {
                "index": p + 1,
                "name": series.pantograph_names[p],
                "mean_N": st.mean_N,
                "std_N": st.std_N,
                **{k: float(s) for k, s in zip(STANDARD_BANDS_HZ, std, strict=True)},
                "max_N": st.max_N,
                "min_N": st.min_N,
                "stat_max_N": st.statistical_max_N,
                "stat_min_N": st.statistical_min_N,
                "skewness": st.skewness,
                "excess_kurtosis": st.excess_kurtosis,
                "contact_loss_pct": st.contact_loss_percent,
                "contact_loss_unfiltered_pct": st.contact_loss_unfiltered_percent,
                "contact_point_range_mm": 1e3 * cp_range,
                "max_uplift_support_mm": max(finite) if finite else float("nan"),
                "contact_point_range_per_span_mm": (1e3 * per_span).tolist(),
                "uplift_at_supports": ups,
                "bands": [
                    {"low_Hz": bd.low_Hz, "high_Hz": bd.high_Hz, "std_N": float(s)}
                    for bd, s in zip(bands, extra, strict=True)
                ],
                "histogram": {
                    "edges_N": st.histogram_edges_N.tolist(),
                    "counts": st.histogram_counts.tolist(),
                },
                "n_samples": st.n_samples,
                "mean_lowest_stage_mm": 1e3
                * float(series.pantograph_displacement_m[p][-1][sel].mean()),
            }
        )
    return out


# -- assessment -------------------------------------------------------------------------------
#: How a check's value is compared (report.txt, report.html, ``ocl run``).
PRECISION_RULE = (
    "Values are compared with the ranges of Tables A.6-A.8 at the precision the table prints "
    "them (a range printed \"71 to 86\" holds values that round to 71...86); 'strict' compares "
    "the unrounded value. The verdict is the comparison at printed precision; the contact loss "
    "and line-test checks (measured value +- Table 2 tolerance) are not rounded."
)
#: Summary key of each quantity of Tables A.6–A.8 (``ocl_sim.standards.tables``).
_REFERENCE_KEYS = {
    "mean_force_N": "mean_N",
    "sigma_N": "std_N",
    "sigma_0_5Hz_N": "std_0_5_N",
    "sigma_5_20Hz_N": "std_5_20_N",
    "max_force_N": "max_N",
    "min_force_N": "min_N",
    "contact_point_range_mm": "contact_point_range_mm",
    "max_uplift_support_mm": "max_uplift_support_mm",
    "contact_loss_pct": "contact_loss_pct",
}


def _printed_decimals(*values: float) -> int:
    for d in range(4):
        if all(abs(round(v, d) - v) < 1e-9 for v in values):
            return d
    return 4


def compare_reference(quantity: str, value: float, lower: float, upper: float) -> dict[str, Any]:
    """One value against its range of Tables A.6–A.8, at the printed precision and strictly.

    ``shown``: the value at the precision the table prints the range with (86.32 against
    "71 to 86" shows as 86); ``passed``: ``lower ≤ shown ≤ upper``, the verdict's basis (a range
    printed to whole newtons states the value to that precision); ``passed_strict``:
    ``lower ≤ value ≤ upper`` without rounding. The contact loss is not rounded: it must not
    exceed the printed value (``shown`` = value, both verdicts the same).
    """
    finite = bool(np.isfinite(value))
    if quantity == "contact_loss_pct":
        passed = bool(finite and value <= upper)
        return {"shown": value, "passed": passed, "passed_strict": passed}
    shown = round(value, _printed_decimals(lower, upper)) if finite else value
    return {
        "shown": shown,
        "passed": bool(finite and lower <= shown <= upper),
        "passed_strict": bool(finite and lower <= value <= upper),
    }


def with_strict(check: dict[str, Any]) -> dict[str, Any]:
    """A check with ``shown`` and ``passed_strict``, also one of an older ``summary.json``.

    Checks written before these keys existed get them from ``value``/``lower``/``upper``: a
    reference-model check (clause "…, Table A.6–A.8") is rounded as in :func:`assess`, a
    contact loss or line-test check is compared without rounding (``passed_strict`` =
    ``passed``). ``value`` ``None`` (NaN written as ``null``) fails strictly.
    """
    if "shown" in check and "passed_strict" in check:
        return check
    value, lo, hi = check.get("value"), check.get("lower"), check.get("upper")
    rounded = check.get("quantity") != "contact_loss_pct" and "Table A." in str(
        check.get("clause", "")
    )
    if value is None or lo is None or hi is None or not rounded:
        extra = {"shown": value, "passed_strict": bool(check.get("passed"))}
    else:
        cmp = compare_reference(str(check["quantity"]), float(value), float(lo), float(hi))
        extra = {"shown": cmp["shown"], "passed_strict": cmp["passed_strict"]}
    return {**check, **{k: check.get(k, v) for k, v in extra.items()}}


def shown_decimals(check: dict[str, Any]) -> int:
    """Decimals to print ``shown`` with: the range's (Tables A.6–A.8), else 2."""
    if check.get("quantity") != "contact_loss_pct" and "Table A." in str(check.get("clause", "")):
        lo, hi = check.get("lower"), check.get("upper")
        if lo is not None and hi is not None:
            return _printed_decimals(float(lo), float(hi))
    return 2


def check_counts(checks: list[dict[str, Any]]) -> dict[str, int]:
    """``checks_total``, ``checks_passed`` (at printed precision) and ``checks_passed_strict``."""
    full = [with_strict(c) for c in checks]
    return {
        "checks_total": len(full),
        "checks_passed": sum(1 for c in full if c["passed"]),
        "checks_passed_strict": sum(1 for c in full if c["passed_strict"]),
    }


def assess(results: list[dict[str, Any]], scenario: Scenario) -> list[dict[str, Any]]:
    """Checks of the results against the scenario's dynamic validation target.

    Reference models (Table 3 → Tables A.6–A.8, clause 11.4): each quantity of each pantograph
    must lie within the range; the value is compared at the precision the table prints (a
    range printed "169" holds 168.5 ≤ F_m < 169.5), except the contact loss, which must not
    exceed the printed value; the strict comparison without rounding is kept beside it
    (:func:`compare_reference`). Line tests (Tables B.40, B.47 with the tolerances of Table 2,
    clause 10.2): see :func:`_assess_line_test`. No target: ``[]``.

    Returns
    -------
    list of dict
        ``{"quantity", "pantograph", "value", "shown", "lower", "upper", "passed",
        "passed_strict", "clause"}``: ``shown`` is the value compared (at the printed
        precision), ``passed`` the verdict's basis, ``passed_strict`` the comparison of
        ``value`` itself.
    """
    target = scenario.validation.dynamic
    if target.kind == "line_test":
        return _assess_line_test(results, target.table)
    if target.kind != "reference_model":
        return []
    from ocl_sim.standards.tables import reference_ranges, reference_ranges_header

    ranges = reference_ranges(target.combination_id)
    header = reference_ranges_header(target.combination_id)
    checks = []
    for res in results:
        rng = ranges.get(res["index"])
        if rng is None:
            continue
        for quantity, (lo, hi) in rng.items():
            key = _REFERENCE_KEYS.get(quantity)
            if key is None:
                continue
            value = float(res[key])
            cmp = compare_reference(quantity, value, lo, hi)
            checks.append(
                {
                    "quantity": quantity,
                    "pantograph": res["index"],
                    "value": value,
                    "shown": cmp["shown"],
                    "lower": lo,
                    "upper": hi,
                    "passed": cmp["passed"],
                    "passed_strict": cmp["passed_strict"],
                    "clause": f"{header.clause}, Table {header.table}",
                }
            )
    return checks


#: Summary key of each line-test quantity that Table 2 gives a tolerance for.
_LINE_TEST_SIGMA_KEYS = {
    "sigma_N": "std_N",
    "sigma_0_5Hz_N": "std_0_5_N",
    "sigma_5_20Hz_N": "std_5_20_N",
    "sigma_0_20Hz_N": "std_0_20_N",
}


def _assess_line_test(results: list[dict[str, Any]], table: str) -> list[dict[str, Any]]:
    """Checks against measured values (10.2): ``lower``/``upper`` = measured ± Table 2.

    F_m ± 2.5 N; σ (time domain and the three FFT bands) ± 20 %; maximum uplift at the
    support −10/+20 mm (B.40 ``max_uplift_mm``: the largest over the section's supports;
    B.47 ``uplift_M13_mm``, ``uplift_M14_mm``: at the supports labelled ``M13``, ``M14`` in
    the scenario, ``SupportSpec.label``). Rows the table marks "not used for validation"
    (extremes, contact loss) are not checked.
    """
    from ocl_sim.standards.tables import dynamic_accuracy, line_test

    lt = line_test(table)
    tol = dynamic_accuracy()
    clause = f"{tol.clause}, Table {tol.table} (measured: Table {lt.table})"
    checks = []
    for res in results:
        p = res["index"]
        rows: list[tuple[str, str, float, float]] = []
        for quantity, q in lt.quantities.items():
            if not q.used_for_validation or p > len(q.values):
                continue
            measured = q.values[p - 1]
            if quantity == "mean_force_N":
                rows.append(
                    (quantity, "mean_N", measured - tol.mean_force_N, measured + tol.mean_force_N)
                )
            elif quantity in _LINE_TEST_SIGMA_KEYS:
                d = tol.sigma_relative * measured
                rows.append((quantity, _LINE_TEST_SIGMA_KEYS[quantity], measured - d, measured + d))
            elif quantity == "max_uplift_mm":
                lo, hi = tol.max_uplift_at_support_mm
                rows.append((quantity, "max_uplift_support_mm", measured + lo, measured + hi))
            elif quantity.startswith("uplift_") and quantity.endswith("_mm"):
                lo, hi = tol.max_uplift_at_support_mm
                rows.append((quantity, quantity, measured + lo, measured + hi))
        for quantity, key, lo, hi in rows:
            value = float(res[key]) if key in res else _labelled_uplift_mm(res, key)
            passed = bool(np.isfinite(value) and lo <= value <= hi)
            checks.append(
                {
                    "quantity": quantity,
                    "pantograph": p,
                    "value": value,
                    "shown": value,  # not rounded: the limits are measured ± tolerance
                    "lower": lo,
                    "upper": hi,
                    "passed": passed,
                    "passed_strict": passed,
                    "clause": clause,
                }
            )
    return checks


def _labelled_uplift_mm(res: dict[str, Any], quantity: str) -> float:
    """Largest uplift at the support(s) labelled as in ``uplift_<label>_mm`` (NaN if none).

    A label on no support of the analysis section gives NaN, so its check fails visibly.
    """
    label = quantity[len("uplift_") : -len("_mm")]
    vals = [u["uplift_mm"] for u in res.get("uplift_at_supports", []) if u.get("label") == label]
    return max(vals) if vals else float("nan")


#: Verdict of a run whose results fail the sanity check of
#: :func:`ocl_sim.assess.plausibility.result_sanity_reasons`
#: (exit status 3, :attr:`RunResult.exit_code`).
UNTRUSTWORTHY = "untrustworthy"


def verdict(checks: list[dict[str, Any]], strict: bool = False, reasons: Sequence[str] = ()) -> str:
    """``"untrustworthy"`` with sanity reasons, ``"none"`` without checks, else pass or fail.

    ``strict``: by ``passed_strict`` (no rounding to the printed precision) instead of
    ``passed``, the basis of the run's verdict. ``reasons``: why the results cannot be trusted
    (:func:`ocl_sim.assess.plausibility.result_sanity_reasons`); any reason makes the verdict
    :data:`UNTRUSTWORTHY` whatever the checks say — such results neither pass nor fail.
    """
    if reasons:
        return UNTRUSTWORTHY
    if not checks:
        return "none"
    if strict:
        return "pass" if all(with_strict(c)["passed_strict"] for c in checks) else "fail"
    return "pass" if all(c["passed"] for c in checks) else "fail"


# -- the whole run ----------------------------------------------------------------------------
@dataclass
class RunResult:
    """What :func:`run_scenario` produced."""

    folder: Path
    summary: dict[str, Any]
    series: TimeSeries
    simulation: Simulation
    passes: int
    forces_N: list[float] = field(default_factory=list)

    @property
    def exit_code(self) -> int:
        """0 when every check passed (or none), 1 when one failed, 3 when untrustworthy.

        Untrustworthy results (``verdict: "untrustworthy"``) are a failure of the computation
        to represent the case, not a result of the checks, so they share the solver failure's
        status 3: a script reading 1 as "the model fails validation" must not read them so.
        """
        v = self.summary["verdict"]
        return 3 if v == UNTRUSTWORTHY else 1 if v == "fail" else 0


class _Progress:
    """A plain-text progress bar on stderr that appears only for runs longer than a second."""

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
        if self.shown:
            self.stream.write("\n")
            self.stream.flush()


def run_scenario(loaded: LoadedScenario, output_dir: Path, progress: bool = True) -> RunResult:
    """Run a scenario and write ``output_dir/<name>/`` atomically.

    The uplift of each pantograph is the target mean force (roof spring neutral at the working
    position). Where a pantograph's mean contact force over the analysis section then misses
    the target by more than :data:`MEAN_FORCE_TOLERANCE_N` (the roof spring's force at the
    mean dynamic offset of the lowest stage), the run is repeated with the uplift corrected
    by the miss (at most :data:`MAX_MEAN_FORCE_PASSES` runs): Table 3 prescribes the mean
    force, not the uplift.

    Raises
    ------
    ModelError, SolverError
        Bad model (exit 2) or solver failure (exit 3); nothing is written then.
    """
    scenario = loaded.scenario
    prep = prepare(scenario)
    targets = target_mean_forces_N(scenario)
    forces = list(targets)
    bar = _Progress(scenario.name, progress)
    passes = 0
    try:
        while True:
            passes += 1
            bar.prefix = f"pass {passes} " if passes > 1 else ""
            sim = simulate_scenario(prep, forces, progress=bar)
            results = postprocess(sim.series, scenario, prep.equilibrium.model, prep.plan)
            miss = [t - r["mean_N"] for t, r in zip(targets, results, strict=True)]
            if max(abs(m) for m in miss) <= MEAN_FORCE_TOLERANCE_N:
                break
            if passes >= MAX_MEAN_FORCE_PASSES:
                break
            forces = [f + m for f, m in zip(forces, miss, strict=True)]
    finally:
        bar.close()
    checks = assess(results, scenario)
    summary = build_summary(loaded, prep, results, checks, forces, passes)
    series = sim.series
    series.attributes.update(
        scenario=scenario.name,
        ocl_sim_version=__version__,
        speed_kmh=scenario.operation.speed_kmh,
        leading_x0_m=prep.plan.leading_x0_m,
        analysis_section_m=list(prep.plan.section_m),
        uplift_force_N=forces,
    )
    folder = Path(output_dir) / scenario.name
    with atomic_folder(folder) as work:
        (work / "scenario.resolved.yaml").write_text(resolved_yaml(scenario), encoding="utf-8")
        write_summary(summary, work / "summary.json")
        write_timeseries(series, work / "timeseries.h5")
        (work / "report.txt").write_text(report_text(summary), encoding="utf-8")
        from ocl_sim.report.run import render_run_report

        (work / "report.html").write_text(
            render_run_report(loaded, prep, summary, series), encoding="utf-8"
        )
        # last: the SHA-256 of the files above, which ocl report checks (docs/results.md)
        write_manifest(work)
    return RunResult(folder, summary, series, sim, passes, forces)


def equilibrium_summary(eq: Equilibrium) -> dict[str, Any]:
    """The static state the run starts from: dropper count and the droppers slack at rest.

    A dropper is slack at rest when its given length exceeds the wires' distance
    (``dropper_lengths`` form finding, docs/static.md section 3); each is listed with its
    tension length, span (1-based, as in the tables), chainage and gap.
    """
    d = eq.model.droppers
    gap = np.zeros(d.count) if eq.dropper_gap_m is None else eq.dropper_gap_m
    slack = np.flatnonzero(gap > 0.0)
    names = [tl.name for tl in eq.model.tension_lengths]
    return {
        "droppers": int(d.count),
        "slack_at_rest": [
            {
                "tension_length": names[int(d.tension_length[i])],
                "span": int(d.span[i]) + 1,
                "x_m": float(d.x_m[i]),
                "gap_mm": float(gap[i] * 1e3),
            }
            for i in slack
        ],
    }


def build_summary(
    loaded: LoadedScenario,
    prep: Prepared,
    results: list[dict[str, Any]],
    checks: list[dict[str, Any]],
    forces: list[float],
    passes: int,
) -> dict[str, Any]:
    """The ``summary.json`` contract of docs/results.md.

    ``trustworthy`` / ``untrustworthy_reasons``: the result sanity check
    (:func:`ocl_sim.assess.plausibility.result_sanity_reasons`); with a reason the verdicts are
    ``"untrustworthy"`` (:func:`verdict`), never ``"pass"``.
    """
    sc = prep.scenario
    reasons = result_sanity_reasons(results, prep.equilibrium.model)
    flt = sc.analysis.filter
    info = filter_info(flt.order, flt.cutoff_Hz, flt.zero_phase)
    info["kind"] = flt.kind
    return {
        "scenario": sc.name,
        "ocl_sim_version": __version__,
        "input_sha256": input_sha256(sc),
        "input_files": loaded.input_hashes(),
        "speed_kmh": float(sc.operation.speed_kmh),
        "filter": info,
        "analysis_section_m": list(prep.plan.section_m),
        "solver": {
            "element_length_m": float(sc.solver.element_length_m),
            "time_step_s": float(sc.solver.time_step_s),
            "integrator": sc.solver.integrator,
            "contact_stiffness_N_m": float(sc.solver.contact_stiffness_N_m),
            "hht_alpha": float(prep.settings.hht_alpha),
            "rayleigh_on": prep.settings.rayleigh_on,
        },
        "run": {
            "leading_x0_m": prep.plan.leading_x0_m,
            "start_x_m": list(prep.plan.x0_m),
            "run_in_m": list(prep.plan.run_in_m),
            "duration_s": prep.plan.duration_s,
            "end_clearance_m": prep.plan.end_clearance_m,
            "uplift_force_N": list(forces),
            "passes": passes,
            "advisories": list(prep.plan.advisories),
        },
        "equilibrium": equilibrium_summary(prep.equilibrium),
        "pantographs": results,
        "checks": checks,
        **check_counts(checks),
        "trustworthy": not reasons,
        "untrustworthy_reasons": reasons,
        "verdict": verdict(checks, reasons=reasons),
        "verdict_strict": verdict(checks, strict=True, reasons=reasons),
    }


#: The clause-9 outputs of ``report.txt``, in order (summary key, label); ``convergence.py``
#: takes its labels from here.
TEXT_FIGURES: tuple[tuple[str, str], ...] = (
    ("mean_N", "F_m [N]"),
    ("std_N", "sigma [N]"),
    ("std_0_5_N", "sigma 0-5 Hz [N]"),
    ("std_5_20_N", "sigma 5-20 Hz [N]"),
    ("std_0_20_N", "sigma 0-20 Hz [N]"),
    ("max_N", "max [N]"),
    ("min_N", "min [N]"),
    ("stat_max_N", "F_m+3sigma [N]"),
    ("stat_min_N", "F_m-3sigma [N]"),
    ("skewness", "skewness"),
    ("excess_kurtosis", "excess kurtosis"),
    ("contact_loss_pct", "contact loss [%]"),
    ("contact_point_range_mm", "contact point range [mm]"),
    ("max_uplift_support_mm", "max uplift support [mm]"),
)


def report_text(summary: dict[str, Any]) -> str:
    """A plain-text table of the results and checks (the HTML report has its own issue)."""
    lines = [
        f"scenario {summary['scenario']}  speed {summary['speed_kmh']:g} km/h  "
        f"section {summary['analysis_section_m'][0]:g}-{summary['analysis_section_m'][1]:g} m",
        f"filter: {summary['filter']['note']}",
        "",
        f"{'quantity':<24}"
        + "".join(f"{'pantograph ' + str(p['index']):>16}" for p in summary["pantographs"]),
    ]
    for k, label in TEXT_FIGURES:
        lines.append(f"{label:<24}" + "".join(f"{p[k]:>16.2f}" for p in summary["pantographs"]))
    if summary["checks"]:
        lines += [
            "",
            f"{'check':<24}{'pant':>5}{'value':>10}{'compared':>10}{'range':>20}  "
            f"{'printed':<9}strict",
        ]
        for c in map(with_strict, summary["checks"]):
            rng = f"{c['lower']:g} to {c['upper']:g}"
            value = "nan" if c["value"] is None else f"{c['value']:.2f}"
            shown = "nan" if c["shown"] is None else f"{c['shown']:.{shown_decimals(c)}f}"
            rounded_only = c["passed"] and not c["passed_strict"]
            mark = "  <- passes only at printed precision" if rounded_only else ""
            lines.append(
                f"{c['quantity']:<24}{c['pantograph']:>5}{value:>10}{shown:>10}{rng:>20}  "
                f"{'pass' if c['passed'] else 'FAIL':<9}{'pass' if c['passed_strict'] else 'FAIL'}"
                + mark
            )
        lines += ["", PRECISION_RULE]
    lines += ["", f"verdict: {summary['verdict']}"]
    reasons = summary.get("untrustworthy_reasons") or []
    if reasons:
        lines[-1] += " (the results cannot be trusted; the checks above do not count)"
        lines += [f"  untrustworthy: {r}" for r in reasons]
        return "\n".join(lines) + "\n"
    counts = check_counts(summary["checks"])
    if counts["checks_passed_strict"] != counts["checks_passed"]:
        lines[-1] += (
            f" ({counts['checks_passed']}/{counts['checks_total']} checks at printed precision); "
            f"strict: {verdict(summary['checks'], strict=True)} "
            f"({counts['checks_passed_strict']}/{counts['checks_total']})"
        )
    return "\n".join(lines) + "\n"
